"""A figure's outputs from its table: the CSV, the JSON sidecar (parameters, tolerances, package
version) and the PDF.  The layer above tables and plots; which module computes the table (the
solver's :mod:`stokescradle.figures` or the closed forms' :mod:`stokescradle.closed_tables`) is
the caller's choice, so a closed-form figure never imports the solver."""
from __future__ import annotations

import pandas as pd

from . import __version__
from .io import write_csv, write_json, write_plot
from .plotting import draw
from .scenes import sort_segments

def gather_segments(parts, cfg):
    """An outcome map's table from its chunk CSVs (the gather of a scatter).  A chunk with no
    rows (more chunks than intervals) is left out: read back, its columns have no type, which
    would make the float columns objects and change the CSV's bytes."""
    frames = [pd.read_csv(p, keep_default_na=False) for p in parts]
    return sort_segments(pd.concat([f for f in frames if len(f)] or frames[:1], ignore_index=True), cfg)


def write_figure(fig, cfg, solver, df, csv_path, json_path, pdf_path):
    """Figure ``fig``'s table ``df``, its sidecar and its PDF (captioned from ``cfg``)."""
    write_csv(df, csv_path)
    write_json(dict(figure=fig, parameters=cfg, solver=solver, package="stokescradle",
                    version=__version__, rows=len(df)), json_path)
    write_plot(draw(df, cfg, cfg["caption"]), pdf_path)
