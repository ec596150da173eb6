"""Speed against accuracy, and where the methods fail (tables for the work-precision and
stability figures).

Scenes, each with an independent reference:

1. an isolated 1-2 collision: the closed forms t_c (5.6), t_s (5.10), e12 (5.11);
2. figure 3 at St = 8 (simultaneous, NC); 3. figure 13 at St = 10 (sequential, catch-up);
4. a near-critical collision, St = St_s (1 + 1e-3), against the closed forms;
5. a small gap, h_min = 0.005 (simultaneous, NC).

For 2, 3 and 5 the reference is this project's integrator at rtol 1e-12, and the table records
how far scipy's DOP853 at rtol 1e-12 (driving the same events) is from it.

Methods: the paper's fixed-step midpoint rule and fixed-step RK4 on the 4-D system (several steps;
contact applied at the first step past the criterion, outcome read at a final time); this
project's machine with its phase models (DOP54 for the coupled phases, the 1-D phases exact), the
same with the 1-D phases integrated too ("DOP54, 1-D integrated"), and scipy's RK45, DOP853,
LSODA and Radau integrating every phase with a film (``pairs="integrate"``, the same events and
bookkeeping; several tolerances).  Errors: relative error of e12 and e23 (absolute where the
reference is 0), absolute error of the first 1-2 contact and of the first separation, and whether
the outcome is right.  Cost: median wall time of ``repeats`` runs in this process, and
right-hand-side evaluations.
"""
from __future__ import annotations

import math
import time

import numpy as np
import pandas as pd

from . import pairwise as pw
from .outcome import simulate
from .params import Collision
from .result import label
from .rk2 import simulate_rk2

H = 0.05
SCENES = {
    "isolated": dict(St=6.0, h_min=H, e_dry=1.0, d23=1e9),
    "fig03_St8": dict(St=8.0, h_min=H, e_dry=1.0),
    "fig13_St10": dict(St=10.0, h_min=H, e_dry=0.5, d23=3.0),
    "near_critical": dict(St=float(pw.St_s(H, 1.0)) * (1 + 1e-3), h_min=H, e_dry=1.0, d23=1e9),
    "small_gap": dict(St=20.0, h_min=0.005, e_dry=1.0),
}
FIXED_STEPS = (0.02, 0.01, 0.005, 0.002, 0.001)
#: label: (method, 1-D phases, tolerances)
METHODS = {"DOP54": ("DOP54", "exact", (1e-4, 1e-6, 1e-8, 1e-10, 1e-12)),
           "DOP54, 1-D integrated": ("DOP54", "integrate", (1e-4, 1e-6, 1e-8, 1e-10, 1e-12)),
           "RK45": ("RK45", "integrate", (1e-4, 1e-6, 1e-8, 1e-10)),
           "DOP853": ("DOP853", "integrate", (1e-4, 1e-6, 1e-8, 1e-10)),
           "LSODA": ("LSODA", "integrate", (1e-4, 1e-6, 1e-8)),
           "Radau": ("Radau", "integrate", (1e-4, 1e-6, 1e-8))}


def _first_sep(events):
    return next((t for t, p, k in events if k == "separate"), math.nan)


def reference(name):
    """(values dict, note) for a scene: closed forms where the paper has them, else DOP54 at 1e-12."""
    sc = SCENES[name]
    if name in ("isolated", "near_critical"):
        St, e = sc["St"], sc["e_dry"]
        ts = float(pw.t_s(St, H, e))
        vals = dict(outcome="FS", e12=float(pw.e12(St, H, e)), e23=None, t_contact12=float(pw.t_c(St, H)),
                    t_separate=ts)
        return vals, "closed forms (5.6), (5.10), (5.11)"
    r = simulate(**sc, rtol=1e-12, atol=1e-14, record=False)
    d = simulate(**sc, rtol=1e-12, atol=1e-14, record=False, method="DOP853")
    vals = dict(outcome=r.outcome, e12=r.e12, e23=r.e23, t_contact12=r.first("12", "contact"),
                t_separate=_first_sep(r.events))
    gap = max(abs(d.e12 - r.e12), abs(d.e23 - r.e23), abs(d.first("12", "contact") - vals["t_contact12"]))
    return vals, f"DOP54 at rtol 1e-12; DOP853 at rtol 1e-12 differs by {gap:.1e}"


def _errors(ref, outcome, e12, e23, tc, tsep):
    rel = lambda x, r: abs(x - r) / abs(r) if r else abs(x - r)
    isolated = ref["e23"] is None
    err = dict(err_e12=rel(e12, ref["e12"]), err_e23=math.nan if isolated else rel(e23, ref["e23"]),
               err_t_contact12=abs(tc - ref["t_contact12"]),
               err_t_separate=abs(tsep - ref["t_separate"]) if not math.isnan(ref["t_separate"]) else math.nan)
    err["outcome_right"] = True if isolated else outcome == ref["outcome"]
    return err


def _timed(fn, repeats):
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, float(np.median(times))


def work_precision(scenes=tuple(SCENES), repeats=3, batch=64, T=None):
    """One row per (scene, method, step or tolerance): errors and cost."""
    rows = []
    for name in scenes:
        sc = SCENES[name]
        ref, note = reference(name)
        isolated = ref["e23"] is None
        T_end = T or (1.2 * ref["t_separate"] + 5 if isolated else 30.0)
        c = Collision(**sc)
        for scheme, mname in (("midpoint", "RK2 (paper)"), ("rk4", "RK4 fixed")):
            for dt in FIXED_STEPS:
                r, wall = _timed(lambda: simulate_rk2(c, dt=dt, T=T_end, scheme=scheme), repeats)
                e12 = r.e12          # for the isolated pair the final speed is the separation speed
                rows.append(dict(scene=name, method=mname, setting=dt, wall=wall,
                                 nfev=(2 if scheme == "midpoint" else 4) * round(T_end / dt),
                                 **_errors(ref, r.outcome, e12, r.e23, r.first("12", "contact"), _first_sep(r.events))))
        for mname, (method, pairs, tols) in METHODS.items():
            for tol in tols:
                r, wall = _timed(lambda: simulate(**sc, rtol=tol, atol=tol / 100, method=method, pairs=pairs,
                                                  record=False), repeats)
                e12 = r.e12_s if isolated else r.e12
                rows.append(dict(scene=name, method=mname, setting=tol, wall=wall, nfev=r.nfev,
                                 **_errors(ref, r.outcome, e12, r.e23, r.first("12", "contact"), _first_sep(r.events))))
        for row in rows:
            if row["scene"] == name:
                row["reference"] = note
    return pd.DataFrame(rows)


STABILITY_GRIDS = {
    "fig14": dict(St=np.linspace(3, 10, 8), y=("d23", np.linspace(0, 4, 4)), h_min=0.05, e_dry=0.9, hf23=1.0),
    "fig08": dict(St=np.linspace(2.5, 10, 8), y=("h_min", np.array([0.02, 0.05, 0.1])), e_dry=1.0, hf23=2.0),
}


def read_at(r, c, T):
    """The outcome the paper's reading (§4, :mod:`stokescradle.rk2`) takes from the converged run
    ``r`` of collision ``c`` stopped at ``T``: a pair is separated if it is outside its film at
    ``T``, with ``FS/`` if both were outside at some time after the first contact.  Film entries
    and exits are the run's exact events, so this is the fixed-step reading without the step."""
    inside = {"12": True, "23": c.h23_0 < c.hf23}
    contacted = full = False
    for t, pair, kind in r.events:
        if t > T:
            break
        contacted = contacted or kind == "contact"
        if kind in ("touch", "separate"):
            inside[pair] = kind == "touch"
        full = full or (contacted and not any(inside.values()))
    return label(True, (not inside["12"], not inside["23"]), full)


def stability(grids=tuple(STABILITY_GRIDS), T=25.0, steps=(0.02, 0.01, 0.005, 0.002)):
    """Per (grid, method, setting): the fraction of points whose outcome is wrong, split by why.

    A fixed-step run is read at its final time ``T``; where the converged run read at the same
    ``T`` (:func:`read_at`) gives that same outcome, the fault is the stopping time
    (``stopped_early``), not the step; ``misclassified`` counts the outcomes that differ from the
    converged run read at ``T`` (the step's fault; for the adaptive methods, which run to a
    certified end, from the ultimate outcome).  The step's other failure kinds: a step through
    the contact gap (missed contact: overshoot beyond 10 % of the gap), a gap at or below zero, a
    separation missed or found late (a converged first separation before ``T`` off by more than
    0.05 or absent), and ``undetermined``."""
    rows = []
    for gname in grids:
        g = dict(STABILITY_GRIDS[gname])
        St, (yname, ys) = g.pop("St"), g.pop("y")
        S, Y = (a.ravel() for a in np.meshgrid(St, ys))
        pts = [dict(g, St=float(s), **{yname: float(y)}) for s, y in zip(S, Y)]
        refs = [simulate(**p, rtol=1e-12, atol=1e-14, record=False) for p in pts]
        at_T = [read_at(r, Collision(**p), T) for r, p in zip(refs, pts)]
        for scheme, name in (("midpoint", "RK2 (paper)"), ("rk4", "RK4 fixed")):
            for dt in steps:
                rs = [simulate_rk2(Collision(**p), dt=dt, T=T, scheme=scheme) for p in pts]
                rows.append(_stab_row(gname, name, dt, T, refs, at_T, [r.outcome for r in rs],
                                      [r.penetration > 0.1 for r in rs], [r.n_clamped > 0 for r in rs],
                                      [_first_sep(r.events) for r in rs]))
        for method, tols in (("DOP54", (1e-4, 1e-6, 1e-8)), ("RK45", (1e-4, 1e-6, 1e-8))):
            for tol in tols:
                rs = [simulate(**p, rtol=tol, atol=tol / 100, method=method, record=False,
                               pairs="exact" if method == "DOP54" else "integrate") for p in pts]
                rows.append(_stab_row(gname, method, tol, math.inf, refs, [r.outcome for r in refs],
                                      [r.outcome for r in rs], [False] * len(rs), [False] * len(rs),
                                      [_first_sep(r.events) for r in rs]))
    return pd.DataFrame(rows)


def _stab_row(grid, method, setting, T, refs, at_T, outcomes, through, clamped, seps):
    ref_sep = [_first_sep(r.events) for r in refs]
    late = [a < T and (math.isnan(b) or abs(b - a) > 0.05) for a, b in zip(ref_sep, seps)]
    n = len(refs)
    return dict(grid=grid, method=method, setting=setting, points=n, T=T,
                misclassified=sum(o != a for o, a in zip(outcomes, at_T)) / n,
                stopped_early=sum(o == a != r.outcome for o, a, r in zip(outcomes, at_T, refs)) / n,
                missed_contact=sum(through) / n, gap_nonpositive=sum(clamped) / n,
                separation_missed_or_late=sum(late) / n,
                undetermined=sum(o == "undetermined" for o in outcomes) / n)
