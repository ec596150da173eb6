"""Capillary bridges (§6.1) in the paper's scenes: the critical Stokes number for separation of an
isolated equal pair, St_s(Ca), and the outcome maps of figures 8 and 14 at finite Ca.  Computing
only (the figures: :mod:`stokescradle.plot_capillary`).

The bridge is the core's (``Ca`` of :func:`stokescradle.simulate_chain`): while a pair's films
overlap it pulls with 1/Ca on the force scale of §4, so an isolated equal pair obeys
St dv/dt = -(v (1 - h)^2 / h - 1/Ca) in its film.  It speeds the approach and brakes the rebound;
near St_s, where the rebound reaches the film edge slowly, the braking wins and St_s grows (after
(5.11): "a small increase in the critical Stokes number").  There is no closed form, so St_s(Ca)
is bisected on the certified outcome (FA or FS) of the pair, bracketed from the closed form (5.9)
of Ca = inf by doubling (or halving) St until the outcome differs.  A bracket whose end is not
certified is reported, not hidden: its St_s is nan and its ``below``/``above`` say
``undetermined``.
"""
from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pandas as pd

from . import pairwise as pw
from .batch import simulate_chains, simulate_many
from .figures import outcome_segments
from .result import pair_names
from .scenes import grid, scene_kwargs
from .sweep import bisect
from .validate import check, finite, number

#: doublings of St from the closed form before no boundary is declared (a factor of 2**40)
MAX_DOUBLINGS = 40
#: the per-pair keywords of an isolated pair, one value per point of a batch
PAIR_KEYS = ("h_min", "e_dry", "Ca")


def _pairs(St, kw):
    """simulate_chains of isolated equal pairs, films touching, one per St; ``kw``'s h_min, e_dry
    and Ca are scalars or one per St (the batch of :func:`stokescradle.sweep.bisect`)."""
    St = np.asarray(St, float)
    per = {k: (np.asarray(kw[k], float).reshape(-1, 1) if np.ndim(kw[k]) else kw[k]) for k in PAIR_KEYS}
    rest = {k: v for k, v in kw.items() if k not in PAIR_KEYS}
    return simulate_chains(St, N=2, **per, **rest)


def e_pair(St, h_min, e_dry, Ca, **solver):
    """e of an isolated equal pair (its final separation speed over the impact speed, 0 if it
    agglomerates) at each St, by the exact model with the bridge; (5.11) at Ca = inf."""
    df = _pairs(np.atleast_1d(np.asarray(St, float)), dict(h_min=h_min, e_dry=e_dry, Ca=Ca, **solver))
    return df[f"e{pair_names(2)[0]}"].to_numpy()


def _checked(h_min, e_dry, Ca, xtol):
    """The validated arguments of :func:`St_s_table`, broadcast to 1-D arrays."""
    h, e, c = (np.atleast_1d(np.asarray(v, float)) for v in (h_min, e_dry, Ca))
    for name, arr, ok, allowed in (("h_min", h, (h > 0) & (h < 1), "in (0, 1)"),
                                   ("e_dry", e, (e > 0) & (e <= 1), "in (0, 1]"),
                                   ("Ca", c, c > 0, "> 0 (inf: no bridge, the paper)")):
        bad = np.flatnonzero(~ok)
        if bad.size:
            check(name, float(arr[bad[0]]), False, allowed)
    xtol = number("xtol", xtol)
    check("xtol", xtol, 1e-12 <= xtol <= 0.1, "in [1e-12, 0.1] (relative)")
    try:
        return (*np.broadcast_arrays(h, e, c), xtol)
    except ValueError:
        raise ValueError(f"h_min/e_dry/Ca: arrays of {h.size}, {e.size} and {c.size} values do not broadcast") from None


def _bracket(St0, kw):
    """[lo, hi] around each point's first change of outcome from St0 (doubling up if St0
    agglomerates, halving down if it separates), with the outcomes at both ends."""
    start = _pairs(St0, kw)["outcome"].to_numpy()
    step = np.where(start == "FS", 0.5, 2.0)
    near, far = St0.copy(), St0 * step
    far_label = start.copy()
    todo = np.arange(St0.size)
    for _ in range(MAX_DOUBLINGS):
        sub = {k: (np.asarray(v)[todo] if np.ndim(v) else v) for k, v in kw.items()}
        got = _pairs(far[todo], sub)["outcome"].to_numpy()
        far_label[todo] = got
        moved = got == start[todo]
        near[todo[moved]] = far[todo[moved]]
        far[todo[moved]] *= step[todo[moved]]
        todo = todo[moved]
        if not todo.size:
            break
    if todo.size:
        j = int(todo[0])
        raise ValueError(f"Ca = {float(np.broadcast_to(kw['Ca'], St0.shape)[j])!r}: no separation boundary of the "
                         f"isolated pair between St = {St0[j]:.6g} and {near[j]:.6g} (outcome {start[j]} throughout)")
    up = step > 1
    return (np.where(up, near, far), np.where(up, far, near), np.where(up, start, far_label),
            np.where(up, far_label, start))


def St_s_table(h_min, e_dry, Ca, xtol=1e-9, **solver):
    """St_s of isolated equal pairs with bridges, one row per point of the broadcast arguments:
    h_min, e_dry, Ca, St_s (bisected to ``xtol`` relative; nan if a bracket end is not certified),
    St_s_paper ((5.9), Ca = inf), below and above (the outcomes at the final bracket's ends: FA and
    FS when certified).  ``solver``: rtol, atol, v_rest of the runs."""
    h, e, c, xtol = _checked(h_min, e_dry, Ca, xtol)
    kw = dict(h_min=h, e_dry=e, Ca=c, **solver)
    St0 = np.asarray(pw.St_s(h, e), float)
    lo, hi, la, lb = _bracket(St0, kw)
    St, below, above = bisect(lo, hi, kw, xtol, relative=True, ends=(la, lb), many=_pairs)
    ok = (below == "FA") & (above == "FS")
    return pd.DataFrame(dict(h_min=h, e_dry=e, Ca=c, St_s=np.where(ok, St, np.nan), St_s_paper=St0,
                             below=below, above=above))


def St_s(h_min, e_dry, Ca, xtol=1e-9, **solver):
    """The critical Stokes number for separation of an isolated equal pair (films touching) with
    bridges of capillary number ``Ca`` (:func:`St_s_table` for one point); nan if undetermined."""
    for name, v in (("h_min", h_min), ("e_dry", e_dry), ("Ca", Ca)):
        number(name, v)
    return float(St_s_table(h_min, e_dry, Ca, xtol, **solver)["St_s"].iloc[0])


def St_s_curve(cfg, solver):
    """The table of figure capillary_St_s: St_s against Ca (the grid ``cfg["Ca"]`` and the values
    ``cfg["quote"]``) for each e_dry of ``cfg``, at ``cfg["h_min"]``; ratio = St_s / St_s_paper."""
    Ca = np.unique(np.concatenate([grid(cfg["Ca"]), np.asarray(cfg["quote"], float)]))
    E, C = np.meshgrid(np.asarray(cfg["e_dry"], float), Ca, indexing="ij")
    df = St_s_table(finite("h_min", cfg["h_min"]), E.ravel(), C.ravel(), cfg["xtol"], **solver)
    df["ratio"] = df["St_s"] / df["St_s_paper"]
    df["quoted"] = np.isin(df["Ca"], np.asarray(cfg["quote"], float))
    return df


def _cells(fig, Ca, solver):
    """The outcome at every point of map ``fig``'s grid (St by its y) at capillary number Ca."""
    S, Y = np.meshgrid(grid(fig["St"]), grid(fig["y"]))
    y = fig["y"]["name"]
    kw = {k: v for k, v in scene_kwargs(dict(fig["scene"], Ca=Ca), solver).items() if k != y}
    df = simulate_many(S.ravel(), **kw, **{y: Y.ravel()})
    return pd.DataFrame({y: Y.ravel(), "St": S.ravel(), "outcome": df["outcome"].to_numpy()})


def maps(cfg, figures, solver):
    """The table of a capillary map figure: map ``cfg["figure"]`` of ``figures`` (its grid,
    bisection and scene) at each Ca of ``cfg["Ca"]`` and at Ca = inf (the paper), long format:
    kind "segment" (Ca, y, St_lo, St_hi, outcome: the map, as figures 8, 14, 15) and kind "cell"
    (Ca, y, St, outcome, outcome_paper, changed: the outcome at every grid point, the paper's
    there, and whether they differ)."""
    fig = figures[cfg["figure"]]
    y = fig["y"]["name"]
    paper = _cells(fig, math.inf, solver)
    parts = []
    for Ca in [float(c) for c in cfg["Ca"]] + [math.inf]:
        seg = outcome_segments(dict(fig, scene=dict(fig["scene"], Ca=Ca)), solver)
        cells = paper if math.isinf(Ca) else _cells(fig, Ca, solver)
        parts += [seg.assign(kind="segment", Ca=Ca),
                  cells.assign(kind="cell", Ca=Ca, outcome_paper=paper["outcome"].to_numpy(),
                               changed=cells["outcome"].to_numpy() != paper["outcome"].to_numpy())]
    cols = ["kind", "Ca", y, "St_lo", "St_hi", "St", "outcome", "outcome_paper", "changed"]
    return pd.concat(parts, ignore_index=True).reindex(columns=cols)


def changes(df, Ca):
    """The grid cells of a :func:`maps` table whose outcome at ``Ca`` differs from the paper's:
    (number changed, number of cells, Counter of (paper's outcome, outcome at Ca))."""
    c = df[(df["kind"] == "cell") & (df["Ca"] == Ca)]
    moved = c[c["changed"].astype(bool)]
    return len(moved), len(c), Counter(zip(moved["outcome_paper"], moved["outcome"]))


def FA_edge(df, Ca, y):
    """Per line y of a :func:`maps` table's segments at ``Ca``: the St where full agglomeration
    ends (the upper end of the FA segment that starts the line), as a Series indexed by y."""
    s = df[(df["kind"] == "segment") & (df["Ca"] == Ca)].sort_values([y, "St_lo"], kind="stable")
    first = s.groupby(y).head(1)
    return first.set_index(y)["St_hi"].where(first.set_index(y)["outcome"] == "FA")


def map_notes(df, cfg, y):
    """The numbers a map caption quotes: per finite Ca, the cells changed against the paper and
    how, and the range of the shift of the FA edge over the map's lines."""
    notes = []
    for Ca in [float(c) for c in cfg["Ca"]]:
        n, total, how = changes(df, Ca)
        shift = (FA_edge(df, Ca, y) - FA_edge(df, math.inf, y)).dropna()
        moves = ", ".join(f"{k} {a}→{b}" for (a, b), k in sorted(how.items(), key=lambda kv: (-kv[1], kv[0])))
        notes.append(dict(Ca=Ca, changed=n, cells=total, moves=moves or "none",
                          shift_lo=float(shift.min()), shift_hi=float(shift.max())))
    return notes


def caption(name, df, cfg, y=None):
    """The caption of capillary figure ``name``: ``cfg["caption"]`` with the build's numbers after
    it (which scenes move, and by how much)."""
    if name == "St_s":
        q = df[df["quoted"]]
        parts = [f"e_dry = {e:g}: " + ", ".join(f"{r.St_s:.4f} at Ca = {r.Ca:g}" for r in d.itertuples())
                 + f" ((5.11): {d['St_s_paper'].iloc[0]:.4f})" for e, d in q.groupby("e_dry", sort=False)]
        return f"{cfg['caption']} St_s: " + "; ".join(parts) + "."
    parts = [f"Ca = {n['Ca']:g}: {n['changed']} of {n['cells']} grid cells change outcome ({n['moves']}); "
             f"the FA edge moves by {n['shift_lo']:+.3f} to {n['shift_hi']:+.3f} in St"
             for n in map_notes(df, cfg, y)]
    return f"{cfg['caption']} Against Ca = inf: " + "; ".join(parts) + "."


def y_name(name, cfg, figures):
    """The other parameter of capillary figure ``name``'s map (None for St_s)."""
    return None if name == "St_s" else figures[cfg["figure"]]["y"]["name"]


def table(name, cfg, figures, solver):
    """The table of capillary figure ``name`` ("St_s", or a map: "map", "fig14")."""
    return St_s_curve(cfg, solver) if name == "St_s" else maps(cfg, figures, solver)
