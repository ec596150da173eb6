"""Snakemake script: one entry of the paper check (converged, paper method, verdict) as JSON."""
from stokescradle.check import check_entry
from stokescradle.io import write_json

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    row = check_entry(dict(sm.params.entry), dict(sm.params.solver), dict(sm.params.paper_method))
    print(row, file=log)
    write_json(row, sm.output[0])
