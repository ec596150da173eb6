"""Tables behind the paper's figures: one function per kind of figure, each returning a tidy
DataFrame (one row a point, columns named after the paper's symbols).  No plotting here.

Kinds: ``gaptime`` (figures 3, 4, 9, 13), ``restitution`` (5, 6, 7, 17, 18: e12, e23, e12_s against
St with bisected outcome boundaries), ``map`` (8, 14, 15: outcome segments along grid lines),
``closed_times`` (10), ``closed_restitution`` (11), ``closed_regimes`` (12) and ``glass`` (16).
Pairwise figures use the closed forms of §5.2 only; only three-body scenes integrate (4.1).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from . import pairwise as pw
from .outcome import simulate
from .params import PRESETS
from .sweep import outcome_map, sweep_St


def grid(spec):
    return np.linspace(spec["start"], spec["stop"], int(spec["num"]))


def scene_kwargs(scene: dict, solver: dict) -> dict:
    """simulate() keywords of a config scene; a ``preset`` expands to its dimensionless groups."""
    kw = dict(scene)
    name = kw.pop("preset", None)
    kw.pop("label", None)
    if name is not None:
        ph = PRESETS[name]
        if "h23_0_um" in kw:
            kw["h23_0"] = kw.pop("h23_0_um") * 1e-6 / ph.h12_0
        c = ph.collision(criteria=("glass",))
        kw = dict(dict(Pg_ref=ph.Pg_ref, e_dry=ph.e_dry, hf23=c.hf23, doublet=ph.doublet,
                       h23_0=c.h23_0), **kw)
    return dict(kw, rtol=solver["rtol"], atol=solver["atol"], v_rest=solver["v_rest"])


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


def sort_segments(df, cfg):
    df = df.drop_duplicates(ignore_index=True)
    return df.sort_values([cfg["y"]["name"], "St_lo"], kind="stable").reset_index(drop=True)


def closed_times(cfg):
    x = grid(cfg["St_over_St_s"])
    rows = []
    for hm in cfg["h_min"]:
        sts = float(pw.St_s(hm, 1.0))
        rows.append(pd.DataFrame(dict(h_min=hm, St_over_St_s=x, St=x * sts,
                                      t_c=pw.t_c(x * sts, hm), t_s=pw.t_s(x * sts, hm, 1.0))))
    return pd.concat(rows, ignore_index=True)


def _per_e_dry(cfg, columns):
    """Closed-form table against St/St_s for each e_dry; ``columns(St, h_min, e)`` gives the values."""
    x = grid(cfg["St_over_St_s"])
    hm = cfg["h_min"]
    rows = []
    for e in cfg["e_dry"]:
        St = x * float(pw.St_s(hm, e))
        rows.append(pd.DataFrame(dict(e_dry=e, St_over_St_s=x, **columns(St, hm, e))))
    return pd.concat(rows, ignore_index=True)


def closed_restitution(cfg):
    return _per_e_dry(cfg, lambda St, hm, e: dict(e12=pw.e12(St, hm, e), e23=pw.e23(St, hm, e, 1.0)))


def closed_regimes(cfg):
    return _per_e_dry(cfg, lambda St, hm, e: dict(d23_branch_512=pw.branch_separated(St, hm, e),
                                                  d23_branch_521=pw.branch_catch_up(St, hm, e, 1.0)))


def glass(cfg):
    St = grid(cfg["St"])
    rows = []
    for name in cfg["presets"]:
        ph = PRESETS[name]
        sts, hc = pw.glass_St_s(ph.Pg_ref, ph.e_dry)
        rows.append(pd.DataFrame(dict(preset=name, St=St, St_s=float(sts), h_min_at_St_s=float(hc),
                                      e12_glass=pw.glass_e12(St, ph.Pg_ref / St, ph.e_dry),
                                      e12_fixed=pw.e12(St, float(hc), ph.e_dry))))
    return pd.concat(rows, ignore_index=True)


def table(cfg, solver, part=(0, 1)):
    kind = cfg["kind"]
    if kind == "gaptime":
        return gaptime(cfg, solver)
    if kind == "restitution":
        return restitution(cfg, solver)
    if kind == "map":
        return outcome_segments(cfg, solver, part)
    return {"closed_times": closed_times, "closed_restitution": closed_restitution,
            "closed_regimes": closed_regimes, "glass": glass}[kind](cfg)
