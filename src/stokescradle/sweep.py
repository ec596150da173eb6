"""Sweeps over St, outcome maps and outcome boundaries found by bisection (not by finer grids).

A boundary between two neighbouring grid points of different outcome is bisected on the outcome
until the bracket is below ``xtol``; the boundary is reported at the bracket's midpoint with the
outcomes on either side.  ``critical_St`` is the same search for one bracket.
"""
from __future__ import annotations

import sys
import time

import numpy as np
import pandas as pd

from .outcome import simulate

COLUMNS = ["St", "outcome", "e12", "e23", "e12_s", "n_contacts", "t_end"]


def _row(St, **kw):
    if "Pg_ref" in kw:              # fixed spheres and liquid, varying impact speed: Pg = Pg_ref / St (6.7)
        kw = dict(kw)
        kw["Pg"] = kw.pop("Pg_ref") / float(St)
    r = simulate(St=float(St), record=False, **kw)
    return dict(St=float(St), outcome=r.outcome, e12=r.e12, e23=r.e23, e12_s=r.e12_s,
                n_contacts=r.n_contacts, t_end=r.t_end)


def _label(row, by):
    return by(row) if by is not None else row["outcome"]


def critical_St(lo, hi, xtol=1e-6, by=None, **kw):
    """Bisect [lo, hi] (outcomes differ at the ends) to a bracket narrower than xtol * hi.

    ``by(row)`` may define the label bisected on (default: the outcome).  Returns
    (St_boundary, label_below, label_above).
    """
    a, b = _row(lo, **kw), _row(hi, **kw)
    la, lb = _label(a, by), _label(b, by)
    if la == lb:
        raise ValueError(f"lo/hi: the bracket [{lo}, {hi}] has the same outcome {la!r} at both ends")
    while hi - lo > xtol * hi:
        mid = 0.5 * (lo + hi)
        m = _row(mid, **kw)
        if _label(m, by) == la:
            lo = mid
        else:
            hi, lb = mid, _label(m, by)
    return 0.5 * (lo + hi), la, lb


class _Progress:
    def __init__(self, total, label):
        self.total, self.label, self.n, self.t0 = total, label, 0, time.time()

    def tick(self, k=1):
        self.n += k
        if self.n % 200 == 0 or self.n == self.total:
            print(f"[{self.label}] {self.n}/{self.total} points, {time.time() - self.t0:.1f} s",
                  file=sys.stderr, flush=True)


def _phase(row):
    """Label bisected by sweeps: the outcome, and whether the 1-2 pair ever separated (so that
    the temporary separation of figure 6 gets its own exact edges)."""
    return row["outcome"], not np.isnan(row["e12_s"])


def sweep_St(St_grid, xtol=1e-4, label="sweep", **kw):
    """Rows for every grid St plus, at each change of :func:`_phase`, the bisection points down to
    a bracket below ``xtol`` (so curves jump exactly there).  Sorted by St; also returns the
    boundaries (St, label below, label above)."""
    grid = [_row(St, **kw) for St in St_grid]
    rows = list(grid)
    bounds = []
    for a, b in zip(grid, grid[1:]):
        if _phase(a) != _phase(b):
            lo, hi, la, lb = a["St"], b["St"], _phase(a), _phase(b)
            while hi - lo > xtol:
                mid = 0.5 * (lo + hi)
                m = _row(mid, **kw)
                rows.append(m)
                if _phase(m) == la:
                    lo = mid
                else:
                    hi, lb = mid, _phase(m)
            bounds.append(dict(St=0.5 * (lo + hi), below=la[0], above=lb[0]))
    df = pd.DataFrame(rows, columns=COLUMNS).sort_values("St", kind="stable").drop_duplicates("St")
    return df.reset_index(drop=True), pd.DataFrame(bounds, columns=["St", "below", "above"])


def outcome_map(St_grid, y_name, y_grid, xtol=1e-3, label="map", **kw):
    """Outcome segments along each line y = const: columns y, St_lo, St_hi, outcome.

    Each line is a coarse St grid whose outcome changes are bisected to ``xtol``; the cost grows
    with the number of boundaries, not with the resolution.
    """
    segs, bounds = [], []
    prog = _Progress(len(y_grid) * len(St_grid), label)
    for y in y_grid:
        args = dict(kw, **{y_name: float(y)})
        grid = []
        for St in St_grid:
            grid.append(_row(St, **args))
            prog.tick()
        edges = [grid[0]["St"]]
        outs = [grid[0]["outcome"]]
        for a, b in zip(grid, grid[1:]):
            if a["outcome"] != b["outcome"]:
                lo, hi = a["St"], b["St"]
                while hi - lo > xtol:
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if _row(mid, **args)["outcome"] == a["outcome"] else (lo, mid)
                edges.append(0.5 * (lo + hi))
                outs.append(b["outcome"])
                bounds.append({y_name: float(y), "St": 0.5 * (lo + hi), "below": a["outcome"],
                               "above": b["outcome"]})
        edges.append(grid[-1]["St"])
        for o, lo, hi in zip(outs, edges, edges[1:]):
            segs.append({y_name: float(y), "St_lo": lo, "St_hi": hi, "outcome": o})
    return (pd.DataFrame(segs, columns=[y_name, "St_lo", "St_hi", "outcome"]),
            pd.DataFrame(bounds, columns=[y_name, "St", "below", "above"]))
