"""Snakemake script: one chunk of an outcome map (a scatter job)."""
from stokescradle.figures import table
from stokescradle.io import logged, write_csv

sm = snakemake  # noqa: F821
with logged(sm.log[0]):
    write_csv(table(dict(sm.params.cfg), dict(sm.params.solver), part=(int(sm.wildcards.k), int(sm.params.n))),
              sm.output[0])
