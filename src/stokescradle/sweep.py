"""Sweeps over St, outcome maps and outcome boundaries found by bisection (not by finer grids).

All points of a pass are simulated together by :func:`stokescradle.batch.simulate_many`: a coarse
grid first, then every bracket between neighbouring points of different label is halved at once
until it is narrower than ``xtol``, so the cost grows with the number of boundaries, not with the
resolution.  The label is the outcome, and for sweeps also whether the 1-2 pair ever separated
(the temporary separation of figure 6 gets exact edges too).
"""
from __future__ import annotations

import inspect

import numpy as np
import pandas as pd

from .batch import simulate_many
from .params import resolve_Pg
from .validate import check, choice, count, number

COLUMNS = ["St", "outcome", "e12", "e23", "e12_s", "n_contacts", "t_end"]
LABELS = {
    "outcome": lambda df: df["outcome"].to_numpy(),
    "ultimate": lambda df: df["outcome"].str.removeprefix("FS/").to_numpy(),
    "phase": lambda df: (df["outcome"] + np.where(df["e12_s"].notna(), "+s", "")).to_numpy(),
    "separated12": lambda df: df["e12_s"].notna().to_numpy(),
}


def _many(St, kw, progress=None):
    """simulate_many at these St (scalar keywords shared, array keywords per point); a
    ``Pg_ref`` keyword means fixed spheres and liquid with varying impact speed, Pg = Pg_ref / St
    (Eq. 6.7)."""
    St = np.asarray(St, float)
    progress = St.size >= 1000 if progress is None else progress
    return simulate_many(St=St, progress=progress, **resolve_Pg(kw, St))


def bisect(lo, hi, kw, xtol, by="outcome", relative=False, keep=None, ends=None, many=_many):
    """Halve all brackets [lo, hi] (arrays; labels differ at the ends) at once.

    ``kw`` values may be arrays matching ``lo``; ``ends`` the labels at (lo, hi) if already
    known; ``many(St, kw)`` the batch that simulates them (default: the paper's three spheres by
    :func:`stokescradle.batch.simulate_many`).  Returns (St_boundary, label_below, label_above)
    arrays; rows of every simulated midpoint are appended to the list ``keep`` if given.
    """
    lo, hi = np.array(lo, float), np.array(hi, float)
    label = LABELS[by]
    if ends is None:
        ends = label(many(lo, kw)), label(many(hi, kw))
    la, lb = (np.array(x) for x in ends)
    if np.any(la == lb):
        bad = int(np.nonzero(la == lb)[0][0])
        raise ValueError(f"lo/hi: the bracket [{lo[bad]}, {hi[bad]}] has the same label {la[bad]!r} at both ends")
    while True:
        width = hi - lo
        open_ = width > (xtol * hi if relative else xtol)
        if not open_.any():
            break
        j = np.nonzero(open_)[0]
        mid = 0.5 * (lo[j] + hi[j])
        sub = {k: (np.asarray(v)[j] if np.ndim(v) else v) for k, v in kw.items()}
        df = many(mid, sub)
        if keep is not None:
            keep.append(df)
        lm = label(df)
        below = lm == la[j]
        lo[j[below]] = mid[below]
        hi[j[~below]] = mid[~below]
        lb[j[~below]] = lm[~below]
    return 0.5 * (lo + hi), la, lb


def critical_St(lo, hi, St_rtol=1e-6, by="outcome", scan=32, **kw):
    """Every Stokes number in each bracket [lo, hi] where the label changes, bisected to
    ``St_rtol`` relative, batched over all brackets.

    ``lo``/``hi`` are scalars or arrays (one bracket each, in either order; other keywords, those
    of :func:`stokescradle.simulate_many` including its ``rtol``/``atol``, broadcast with them).
    Each bracket is first scanned at its ends and ``scan`` interior points, geometrically spaced;
    every change of label between neighbouring points is bisected (a bracket with one label
    everywhere on the scan gives no row).  So a bracket holding several boundaries returns all of
    them; two boundaries closer than the scan spacing, with the same label on both sides, are
    not seen: ``scan`` sets that resolution.  Returns a DataFrame with columns bracket (the
    bracket's index in the input), St, below, above: one row per boundary, by bracket and St.
    """
    by = choice("by", by, tuple(LABELS))
    St_rtol = number("St_rtol", St_rtol)
    check("St_rtol", St_rtol, 1e-12 <= St_rtol <= 0.1, "in [1e-12, 0.1]")
    scan = count("scan", scan)
    check("scan", scan, scan <= 10_000, "in [1, 10000]")
    lo, hi = (_bracket_end(name, v) for name, v in (("lo", lo), ("hi", hi)))
    try:
        lo, hi = np.broadcast_arrays(lo, hi)
    except ValueError:
        raise ValueError(f"lo/hi: {lo.size} and {hi.size} bracket ends do not match") from None
    same = np.nonzero(lo == hi)[0]
    if same.size:
        raise ValueError(f"lo/hi: bracket {int(same[0])} is empty (lo = hi = {lo[same[0]]})")
    lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
    n, m = lo.size, scan + 2
    kw = _keywords(kw, n)
    grid = lo[:, None] * (hi / lo)[:, None] ** (np.arange(m) / (m - 1))
    grid[:, -1] = hi
    labels = LABELS[by](_many(grid.ravel(), {k: (np.repeat(v, m) if np.ndim(v) else v)
                                             for k, v in kw.items()})).reshape(n, m)
    i, k = np.nonzero(labels[:, :-1] != labels[:, 1:])
    if not i.size:
        return pd.DataFrame(dict(bracket=np.zeros(0, int), St=np.zeros(0), below=[], above=[]))
    sub = {key: (v[i] if np.ndim(v) else v) for key, v in kw.items()}
    St, la, lb = bisect(grid[i, k], grid[i, k + 1], sub, St_rtol, by=by, relative=True,
                        ends=(labels[i, k], labels[i, k + 1]))
    return pd.DataFrame(dict(bracket=i, St=St, below=la, above=lb))


def _keywords(kw, n):
    """critical_St's keywords for :func:`stokescradle.simulate_many`, each a scalar or one value
    per bracket (then broadcast to the n brackets); ``Pg_ref`` a positive number (or one each)."""
    taken = set(inspect.signature(simulate_many).parameters) - {"St", "progress"} | {"Pg_ref"}
    for k in kw:
        if k not in taken:
            raise TypeError(f"{k}: not a keyword of critical_St (St is scanned, progress follows the size; "
                            f"the others: {', '.join(sorted(taken))})")
    if "Pg_ref" in kw and kw.get("Pg") is not None:
        raise ValueError("Pg/Pg_ref: give Pg (fixed) or Pg_ref (Pg = Pg_ref / St), not both")
    out = {}
    for k, v in kw.items():
        if np.ndim(v) and not (np.ndim(v) == 1 and len(v) in (1, n)):
            raise ValueError(f"{k}: {np.size(v)} values in {np.ndim(v)} dimensions is out of range: {k} must be "
                             f"a scalar or one per bracket ({n})")
        out[k] = np.broadcast_to(v, (n,)).copy() if np.ndim(v) else v
    if "Pg_ref" in out:
        ref = _bracket_end("Pg_ref", out["Pg_ref"])
        out["Pg_ref"] = ref if np.ndim(out["Pg_ref"]) else float(ref[0])
    return out


def _bracket_end(name, v):
    a = np.atleast_1d(np.asarray(v))
    if a.ndim != 1 or a.dtype.kind not in "iuf":
        raise TypeError(f"{name} = {v!r} is not a number or a 1-D array of numbers")
    a = a.astype(float)
    bad = np.nonzero(~(np.isfinite(a) & (a > 0)))[0]
    if bad.size:
        raise ValueError(f"{name}[{int(bad[0])}] = {float(a[bad[0]])!r} is out of range: {name} must be > 0 "
                         "and finite")
    return a


def sweep_St(St_grid, xtol=1e-4, **kw):
    """Rows for every grid St plus every bisection point down to ``xtol`` at each change of the
    label ``phase`` (so curves jump exactly there).  Sorted by St; also returns the boundaries."""
    grid = _many(np.asarray(St_grid, float), kw, progress=len(St_grid) >= 1000)
    lab = LABELS["phase"](grid)
    ch = np.nonzero(lab[:-1] != lab[1:])[0]
    rows = [grid]
    bounds = pd.DataFrame(columns=["St", "below", "above"])
    if ch.size:
        St = grid["St"].to_numpy()
        b, la, lb = bisect(St[ch], St[ch + 1], kw, xtol, by="phase", keep=rows)
        bounds = pd.DataFrame(dict(St=b, below=[s.split("+")[0] for s in la], above=[s.split("+")[0] for s in lb]))
    df = pd.concat(rows, ignore_index=True)[COLUMNS].sort_values("St", kind="stable").drop_duplicates("St")
    return df.reset_index(drop=True), bounds


def outcome_map(St_grid, y_name, y_grid, xtol=1e-3, y_levels=0, many=_many, **kw):
    """Outcome segments along lines y = const: columns y, St_lo, St_hi, outcome; and the
    boundaries (y, St, below, above).

    The lines of ``y_grid`` are one batch; then the brackets of every line are bisected together
    to ``xtol`` in St.  Between two neighbouring lines whose sequences of outcomes differ (a region
    begins or ends between them, so its edge runs along y there) a line is added halfway, up to
    ``y_levels`` times: the edge is located to 2**-y_levels of the line spacing in y, at a cost that
    grows with the number of such places, not with the area.  The result depends only on the two
    lines of each interval, so a map computed in blocks of intervals is the same map.  ``many``:
    the batch, as in :func:`bisect` (the keyword ``y_name`` is one of its keywords).
    """
    y_grid = np.asarray(y_grid, float)
    lines = _map_lines(np.asarray(St_grid, float), y_name, y_grid, xtol, kw, many)
    order = sorted(lines)
    todo = [(a, b) for a, b in zip(order, order[1:]) if lines[a][0] != lines[b][0]]
    for _ in range(y_levels):
        if not todo:
            break
        mids = np.array([0.5 * (a + b) for a, b in todo])
        lines.update(_map_lines(np.asarray(St_grid, float), y_name, mids, xtol, kw, many))
        todo = [iv for (a, b), m in zip(todo, mids) for iv in ((a, m), (m, b))
                if lines[iv[0]][0] != lines[iv[1]][0]]
    segs, bounds = [], []
    for y in sorted(lines):
        labels, cuts = lines[y]
        for o, a, b in zip(labels, [St_grid[0]] + cuts, cuts + [St_grid[-1]]):
            segs.append({y_name: float(y), "St_lo": float(a), "St_hi": float(b), "outcome": o})
        for below, above, e in zip(labels, labels[1:], cuts):
            bounds.append({y_name: float(y), "St": float(e), "below": below, "above": above})
    return (pd.DataFrame(segs, columns=[y_name, "St_lo", "St_hi", "outcome"]),
            pd.DataFrame(bounds, columns=[y_name, "St", "below", "above"]))


def _map_lines(St_grid, y_name, ys, xtol, kw, many):
    """{y: (outcomes along the line, bisected St of each change)} for the lines y in ``ys``."""
    S, Y = np.meshgrid(St_grid, ys)
    grid = many(S.ravel(), dict(kw, **{y_name: Y.ravel()}))
    out = grid["outcome"].to_numpy().reshape(S.shape)
    li, ci = np.nonzero(out[:, :-1] != out[:, 1:])
    edges = np.array([])
    if li.size:
        edges, _, _ = bisect(St_grid[ci], St_grid[ci + 1], dict(kw, **{y_name: ys[li]}), xtol, many=many)
    lines = {}
    for r, y in enumerate(ys):
        sel = li == r
        lines[float(y)] = ([out[r, 0]] + [out[r, c + 1] for c in ci[sel]], [float(e) for e in edges[sel]])
    return lines
