"""Snakemake script: how many quoted numbers the paper's RK2 reproduces at one step, several T."""
import yaml

from stokescradle.check import scan_paper_method
from stokescradle.io import logged, write_csv

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    with open(sm.input.numbers) as fh:
        entries = yaml.safe_load(fh)
    df = scan_paper_method(entries, dict(sm.params.solver), [float(sm.wildcards.dt)], list(sm.params.T),
                           progress=lambda s: print(s, file=log, flush=True))
    write_csv(df, sm.output[0])
