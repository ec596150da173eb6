"""Deterministic outputs: tidy CSVs with fixed float format, JSON sidecars, PDFs without dates.

Files are written to a temporary name and renamed, so a failed run leaves no half-written output.
"""
from __future__ import annotations

import json
import os

from . import __version__
from .figures import table
from .plotting import draw


def _atomic(path, write):
    tmp = f"{path}.tmp"
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_csv(df, path):
    _atomic(path, lambda p: df.to_csv(p, index=False, float_format="%.12g", lineterminator="\n"))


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


def write_figure(fig, cfg, solver, csv_path, json_path, pdf_path):
    df = table(cfg, solver, label=fig)
    write_csv(df, csv_path)
    write_json(dict(figure=fig, parameters=cfg, solver=solver, package="stokescradle",
                    version=__version__, rows=len(df)), json_path)
    _atomic(pdf_path, lambda p: draw(df, cfg, p + ".pdf", cfg["caption"]) or os.replace(p + ".pdf", p))
