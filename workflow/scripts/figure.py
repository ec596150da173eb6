"""Snakemake script: one figure's table (computed by the module its kind names, or gathered from
the chunks of a map), its JSON sidecar and its PDF."""
import importlib

from stokescradle.build import gather_segments, write_figure
from stokescradle.io import logged

sm = snakemake  # noqa: F821  (injected by Snakemake)
with logged(sm.log[0]):
    cfg, solver = dict(sm.params.cfg), dict(sm.params.solver)
    parts = list(getattr(sm.input, "parts", []))
    if parts:
        df = gather_segments(parts, cfg)
    else:
        df = importlib.import_module(sm.params.tables).table(cfg, solver)
    write_figure(sm.params.fig, cfg, solver, df, sm.output.csv, sm.output.json, sm.output.pdf)
