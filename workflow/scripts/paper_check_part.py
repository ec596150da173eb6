"""Snakemake script: some entries of the paper check (converged, paper method, verdict) as JSON."""
from stokescradle.check import check_entry
from stokescradle.io import write_json

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    rows = []
    for entry in sm.params.entries:
        rows.append(check_entry(dict(entry), dict(sm.params.solver), dict(sm.params.paper_method)))
        print(rows[-1], file=log, flush=True)
    write_json(rows, sm.output[0])
