"""Tables behind the paper's simulated figures: one function per kind, each returning a tidy
DataFrame (one row a point, columns named after the paper's symbols).  No plotting here.

Kinds: ``gaptime`` (figures 3, 4, 9, 13), ``restitution`` (5, 6, 7, 17, 18: e12, e23, e12_s against
St with bisected outcome boundaries) and ``map`` (8, 14, 15: outcome segments along grid lines).
The pairwise figures (10, 11, 12, 16) use the closed forms only: :mod:`stokescradle.closed_tables`.
"""
from __future__ import annotations

import pandas as pd

from .outcome import simulate
from .scenes import grid, scene_kwargs, sort_segments
from .sweep import outcome_map, sweep_St

KINDS = ("gaptime", "restitution", "map")


def gaptime(cfg, solver):
    rows = []
    for sc in cfg["scenes"]:
        kw = scene_kwargs(sc, solver)
        r = simulate(t_out=cfg["t_max"], **kw)
        keep = r.t <= cfg["t_max"]
        rows.append(pd.DataFrame(dict(St=sc["St"], t=r.t[keep], h12=r.h12[keep], h23=r.h23[keep],
                                      v12=r.v12[keep], v23=r.v23[keep], outcome=r.outcome)))
    return pd.concat(rows, ignore_index=True)


def restitution(cfg, solver):
    tables = []
    for i, curve in enumerate(cfg["curves"]):
        kw = scene_kwargs(dict(cfg.get("scene", {}), **curve), solver)
        pts, _ = sweep_St(grid(cfg["St"]), xtol=cfg["xtol"], **kw)
        pts.insert(0, "curve", curve.get("label", str(i)))
        tables.append(pts)
    return pd.concat(tables, ignore_index=True)


def outcome_segments(cfg, solver, part=(0, 1)):
    """Segments of the map for part = (k, n): the k-th of n contiguous blocks of the intervals
    between grid lines (with both end lines, and the lines the y refinement adds inside).  The
    chunks of a scatter/gather; gathered by :func:`sort_segments`, which drops the end lines that
    two blocks share, they are exactly the unchunked table."""
    kw = scene_kwargs(cfg["scene"], solver)
    k, n = part
    ys = grid(cfg["y"])
    i0, i1 = k * (ys.size - 1) // n, (k + 1) * (ys.size - 1) // n
    if i1 <= i0:
        return sort_segments(pd.DataFrame(columns=[cfg["y"]["name"], "St_lo", "St_hi", "outcome"]), cfg)
    segs, _ = outcome_map(grid(cfg["St"]), cfg["y"]["name"], ys[i0:i1 + 1], xtol=cfg["xtol"],
                          y_levels=int(cfg.get("y_levels", 0)), **kw)
    return sort_segments(segs, cfg)


def table(cfg, solver, part=(0, 1)):
    """The table of a simulated figure; ``part`` = (k, n) is the k-th of n chunks of a map."""
    kind = cfg["kind"]
    if kind == "map":
        return outcome_segments(cfg, solver, part)
    return {"gaptime": gaptime, "restitution": restitution}[kind](cfg, solver)
