"""Snakemake script: one figure's table (CSV + JSON sidecar) and its PDF, from the package."""
import sys

from stokescradle.io import write_figure

sm = snakemake  # noqa: F821  (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    write_figure(sm.params.fig, dict(sm.params.cfg), dict(sm.params.solver), sm.output.csv,
                 sm.output.json, sm.output.pdf, parts=list(sm.input.parts))
