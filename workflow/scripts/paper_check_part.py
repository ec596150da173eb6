"""Snakemake script: some entries of the paper check (converged, paper method, verdict) as JSON."""
from stokescradle.check import check_entry
from stokescradle.io import logged, write_json

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    rows = []
    for entry in sm.params.entries:
        rows.append(check_entry(dict(entry), dict(sm.params.solver), dict(sm.params.paper_method)))
        print(f"{rows[-1]['id']}: {rows[-1]['verdict']}", file=log, flush=True)
    write_json(rows, sm.output[0])
