"""The paper check: every quoted number computed twice, converged and with the paper's method.

Each entry of ``config/paper_numbers.yaml`` says how its number is computed (``how.kind``):

* ``event``: time of the first event (pair, kind) of a scene;
* ``outcome``: the outcome label of a scene;
* ``transition``: the St at which a label changes, bisected between ``lo`` and ``hi`` (the label is
  the outcome, the ``ultimate`` outcome without its ``FS/`` prefix, or ``temporary`` = whether the
  1-2 pair separated at some time); or the same in d23 at fixed St (``variable: d23``);
* ``closed``: a closed form of §5.2 or §6 (St_s, the window (5.19), branch crossings, the glass-transition
  St_s of figure 16, the lengths h_e and h_g of §6.3).

The converged value uses the event-driven solver (tolerances of the config) or the closed form;
the paper-method value uses :func:`stokescradle.rk2.simulate_rk2` (closed forms have no other
method and repeat the converged value).  Verdicts: ``reproduced`` if the converged value is within
the tolerance of the quoted one; ``paper_method_only`` if only the RK2 value is; otherwise
``not_reproduced``.
"""
from __future__ import annotations

import math

import pandas as pd
from scipy.optimize import brentq

from . import pairwise as pw
from .checktable import table
from .outcome import simulate
from .params import PRESETS, Collision, resolve_Pg
from .rk2 import simulate_rk2
from .scenes import scene_kwargs


def _run(kw, method, pm):
    kw = resolve_Pg(kw, kw["St"])
    if method == "converged":
        return simulate(record=False, **kw)
    c = Collision(**{k: v for k, v in kw.items() if k not in ("rtol", "atol", "v_rest")})
    return simulate_rk2(c, dt=pm["dt"], T=pm["T"])


def _label(r, by):
    if by == "ultimate":
        return r.outcome.removeprefix("FS/")
    if by == "temporary":
        return any(p == "12" and k == "separate" for _, p, k in r.events)
    if by == "prefix":
        return r.outcome.startswith("FS/")
    return r.outcome


def _bisect(f, lo, hi, tol):
    la, lb = f(lo), f(hi)
    if la == lb:
        return math.nan
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if f(mid) == la:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _closed(how):
    expr, a = how["expr"], how.get("args", {})
    if expr == "St_s":
        return float(pw.St_s(a["h_min"], a["e_dry"]))
    if expr in ("window_lo", "window_hi"):
        lo, hi = pw.window(a["h_min"], a["e_dry"])
        return float(lo if expr == "window_lo" else hi)
    if expr == "branch_512_ratio":          # St/St_s where d23 = t_s / 2
        sts = float(pw.St_s(a["h_min"], a["e_dry"]))
        return brentq(lambda x: float(pw.branch_separated(x * sts, a["h_min"], a["e_dry"])) - a["d23"],
                      1.0 + 1e-9, 20.0, xtol=1e-12)
    if expr == "branch_521_ratio":          # St/St_s where (5.21) meets d23
        sts = float(pw.St_s(a["h_min"], a["e_dry"]))
        lo = float(pw.window(a["h_min"], a["e_dry"])[0]) / sts * (1 + 1e-9)
        g = lambda x: float(pw.branch_catch_up(x * sts, a["h_min"], a["e_dry"])) - a["d23"]
        return brentq(g, lo, 0.999999 * float(pw.catch_up_St(a["h_min"], a["e_dry"])) / sts, xtol=1e-12)
    if expr == "branch_split":              # d23 of (5.12) at the lower window edge, where (5.21) starts
        lo, _ = pw.window(a["h_min"], a["e_dry"])
        return float(pw.branch_separated(lo, a["h_min"], a["e_dry"]))
    if expr == "glass_St_s":
        ph = PRESETS[a["preset"]]
        return float(pw.glass_St_s(ph.Pg_ref, ph.e_dry)[0])
    if expr in ("h_e", "h_g"):
        ph = PRESETS[a["preset"]]
        return (ph.h_e if expr == "h_e" else ph.h_g)(a["v_r"]) * 1e6
    raise ValueError(f"how.expr = {expr!r} is not a known closed form")


def compute(how, solver, pm, method):
    kind = how["kind"]
    if kind == "closed":
        return _closed(how)
    kw = scene_kwargs(how.get("scene", {}), solver)
    if kind == "event":
        return float(_run(kw, method, pm).first(how["pair"], how["event"]))
    if kind == "outcome":
        return _run(kw, method, pm).outcome
    if kind == "transition":
        var, by = how.get("variable", "St"), how.get("by", "outcome")
        tol = how.get("xtol", 1e-5 if method == "converged" else 1e-4)
        f = lambda x: _label(_run(dict(kw, **{var: x}), method, pm), by)
        return _bisect(f, how["lo"], how["hi"], tol)
    raise ValueError(f"how.kind = {kind!r} is not one of event, outcome, transition, closed")


def _within(value, quoted, tol):
    if isinstance(quoted, str):
        return value == quoted
    return isinstance(value, float) and not math.isnan(value) and abs(value - quoted) <= tol * (1 + 1e-12)


def _fmt(v):
    return f"{v:.9g}" if isinstance(v, float) else str(v)


def check_entry(e, solver, pm):
    """One entry: its converged and paper-method values, and the verdict (strings, for the CSV)."""
    conv = compute(e["how"], solver, pm, "converged")
    paper = conv if e["how"]["kind"] == "closed" else compute(e["how"], solver, pm, "paper")
    tol = e.get("tolerance", 0.0)
    if _within(conv, e["quoted"], tol):
        verdict = "reproduced"
    elif _within(paper, e["quoted"], tol):
        verdict = "paper_method_only"
    else:
        verdict = "not_reproduced"
    note = e.get("note", "")
    if verdict == "paper_method_only" and not isinstance(conv, str):
        note = f"converged {conv:.4g} differs from the quoted value by {conv - e['quoted']:+.3g}; {note}"
    if e["how"]["kind"] == "closed":
        note = f"closed form; {note}"
    return dict(id=e["id"], source=e["source"], quoted=str(e["quoted"]), tolerance=_fmt(float(tol)),
                converged=_fmt(conv), paper_method=_fmt(paper), verdict=verdict, expect=e["expect"],
                note=note.strip().rstrip(";").strip())


def run_check(entries, solver, pm, progress=None):
    rows = []
    for i, e in enumerate(entries):
        rows.append(check_entry(e, solver, pm))
        if progress:
            progress(f"{i + 1}/{len(entries)} {e['id']}: {rows[-1]['verdict']}")
    return table(rows)


def scan_paper_method(entries, solver, dts, Ts, progress=None):
    """For each (dt, T): how many non-closed-form entries the paper's RK2 puts within tolerance.

    Returns one row per (dt, T, entry) with the RK2 value and whether it matches, so that the
    step and final time that best explain the paper can be read off (README, paper check).
    """
    rows = []
    for dt in dts:
        for T in Ts:
            pm = dict(dt=dt, T=T)
            for e in entries:
                if e["how"]["kind"] == "closed":
                    continue
                val = compute(e["how"], solver, pm, "paper")
                rows.append(dict(dt=dt, T=T, id=e["id"], quoted=e["quoted"], paper_method=val,
                                 match=_within(val, e["quoted"], e.get("tolerance", 0.0))))
            if progress:
                progress(f"dt={dt} T={T}: {sum(r['match'] for r in rows if r['dt'] == dt and r['T'] == T)} match")
    return pd.DataFrame(rows)
