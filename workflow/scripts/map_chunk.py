"""Snakemake script: one chunk of an outcome map (a scatter job)."""
import sys

from stokescradle.io import write_chunk

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    sys.stderr = log
    write_chunk(dict(sm.params.cfg), dict(sm.params.solver), int(sm.wildcards.k),
                int(sm.params.n), sm.output[0])
