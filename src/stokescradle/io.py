"""Deterministic outputs: tidy CSVs with fixed float format, JSON sidecars, PDFs without dates.

Files are written to a temporary name and renamed, so a failed run leaves no half-written output.
"""
from __future__ import annotations

import json
import os

from . import __version__
import pandas as pd

from .figures import sort_segments, table
from .plotting import draw, save


def _atomic(path, write):
    tmp = f"{path}.tmp"
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_csv(df, path):
    _atomic(path, lambda p: df.to_csv(p, index=False, float_format="%.9g", lineterminator="\n"))


def write_json(obj, path):
    def w(p):
        with open(p, "w") as fh:
            json.dump(obj, fh, indent=1, sort_keys=True)
            fh.write("\n")
    _atomic(path, w)


def write_text(text, path):
    def w(p):
        with open(p, "w") as fh:
            fh.write(text)
    _atomic(path, w)


def read_table(name, start="."):
    """The workflow's table ``figures/<name>.csv``, looked up from ``start`` and its parents (so
    that a notebook finds it whether it runs from the repository root or from its own folder)."""
    return pd.read_csv(_find(name, start))


def _find(name, start):
    here = os.path.abspath(start)
    while True:
        path = os.path.join(here, "figures", f"{name}.csv")
        if os.path.exists(path):
            return path
        parent = os.path.dirname(here)
        if parent == here:
            raise FileNotFoundError(f"figures/{name}.csv: run `snakemake --cores 2` first")
        here = parent


def read_figure(name, start="."):
    """A paper figure's table and the parameters it was built with: ``(df, cfg)``, ready for
    :func:`stokescradle.plotting.draw`."""
    df = read_table(name, start)
    path = os.path.join(os.path.dirname(_find(name, start)), f"{name}.json")
    with open(path) as fh:
        return df, json.load(fh)["parameters"]


def write_chunk(cfg, solver, k, n, csv_path):
    """One chunk (the k-th of n blocks of grid intervals) of a map figure's table."""
    write_csv(table(cfg, solver, part=(k, n)), csv_path)


def write_figure(fig, cfg, solver, csv_path, json_path, pdf_path, parts=None):
    """The figure's table (computed, or gathered from chunk CSVs), its sidecar and its PDF."""
    if parts:
        df = sort_segments(pd.concat([pd.read_csv(p, keep_default_na=False) for p in parts],
                                     ignore_index=True), cfg)
    else:
        df = table(cfg, solver)
    write_csv(df, csv_path)
    write_json(dict(figure=fig, parameters=cfg, solver=solver, package="stokescradle",
                    version=__version__, rows=len(df)), json_path)
    write_plot(draw(df, cfg, cfg["caption"]), pdf_path)


def write_plot(fig, path):
    """A :class:`~stokescradle.plotting.Drawing` to ``path`` (PDF or PNG by its suffix), atomically."""
    suffix = os.path.splitext(path)[1]
    _atomic(path, lambda p: save(fig, p + suffix) or os.replace(p + suffix, p))
