"""The approximate models of a three-sphere collision behind ``simulate(..., model=...)``: the
sequential-binary model (:mod:`stokescradle.sequential`) and the soft-sphere DEM model
(:mod:`stokescradle.soft`), each returned as a :class:`stokescradle.Result` so that they compare
field by field with the exact model (``model="exact"``, the default, :mod:`stokescradle.outcome`).
"""
from __future__ import annotations

import math

import numpy as np

from .outcome import Result
from .params import Collision, Settings
from .sequential import run_sequential
from .soft import SoftContact, simulate_soft
from .validate import choice

MODELS = ("exact", "sequential", "soft")
_EMPTY = np.empty(0)


def soft_contact(soft) -> SoftContact:
    """``soft`` (None for the defaults, or a :class:`SoftContact`) checked by type."""
    if soft is None:
        return SoftContact()
    if not isinstance(soft, SoftContact):
        raise TypeError(f"soft = {soft!r} is not a stokescradle.soft.SoftContact (or None for the defaults)")
    return soft


def run_model(c: Collision, s: Settings, model: str, soft=None) -> Result:
    """One collision by the approximate ``model`` ("sequential" or "soft")."""
    choice("model", model, MODELS[1:])
    if model == "sequential":
        outcome, e12, e23, e12_s, events, phases, t_end, n, reason = run_sequential(c, s)
        steps = n
    else:
        outcome, e12, e23, e12_s, events, phases, t_end, n, steps, reason = simulate_soft(
            c, soft_contact(soft), max_events=s.max_events)
    return Result(outcome=outcome, e12=e12, e23=e23, e12_s=e12_s, events=tuple(events), phases=tuple(phases),
                  t=_EMPTY, h12=_EMPTY, h23=_EMPTY, v12=_EMPTY, v23=_EMPTY, t_end=t_end, n_contacts=n,
                  nfev=0, steps=int(steps), zero="", reason=reason, params=c, settings=s)


def many(cols: dict, h23_0: np.ndarray, s: Settings, model: str, soft=None) -> dict:
    """:func:`run_model` over validated points (the columns of :func:`stokescradle.batch.columns`)."""
    rows = []
    for i in range(h23_0.size):
        kw = {k: (None if isinstance(v[i], float) and math.isnan(v[i]) else v[i]) for k, v in cols.items()
              if k in ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23")}
        c = Collision(**kw, h23_0=float(h23_0[i]), doublet=bool(cols["doublet"][i]))
        r = run_model(c, s, model, soft)
        rows.append((r.outcome, r.e12, r.e23, r.e12_s, r.n_contacts, r.t_end, r.zero, r.reason))
    keys = ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end", "zero", "reason")
    types = dict(outcome=object, zero=object, reason=object, n_contacts=np.int64)
    return {k: np.array([row[j] for row in rows], dtype=types.get(k, float)) for j, k in enumerate(keys)}
