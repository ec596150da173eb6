"""The approximate models of a chain's collision behind ``simulate(..., model=...)`` and
``simulate_chain(..., model=...)``: the sequential-binary model (:mod:`stokescradle.sequential`)
and the soft-sphere DEM model (:mod:`stokescradle.soft`), each returned as a
:class:`stokescradle.result.Result` so that they compare field by field with the exact model
(``model="exact"``, the default, :mod:`stokescradle.outcome`).
"""
from __future__ import annotations

import numpy as np

from .params import Chain, Collision, Settings
from .result import Result, partition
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


def run_model(c: Chain, s: Settings, model: str, soft=None, params=None) -> Result:
    """One chain by the approximate ``model`` ("sequential" or "soft")."""
    choice("model", model, MODELS[1:])
    if any(x != float("inf") for x in c.Ca):
        raise ValueError(f"Ca = {c.Ca!r} is out of range: model={model!r} has no capillary force (Ca must be inf; "
                         "the exact model takes a finite Ca)")
    r = run_sequential(c, s) if model == "sequential" else simulate_soft(c, soft_contact(soft), s.max_events)
    n = c.N - 1
    return Result(outcome=r.outcome, partition=partition(r.separated), e=r.e, e_s=r.e_s, velocities=r.velocities,
                  events=tuple(r.events), phases=tuple(r.phases), t=_EMPTY, h=np.empty((0, n)), v=np.empty((0, n)),
                  t_end=r.t_end, n_contacts=r.n_contacts, nfev=0, steps=int(r.steps), zero="", reason=r.reason,
                  params=c if params is None else params, settings=s)


def many(cols: dict, h23_0: np.ndarray, s: Settings, model: str, soft=None) -> dict:
    """:func:`run_model` over validated three-sphere points (the columns of
    :func:`stokescradle.batch.columns`)."""
    rows = []
    for i in range(h23_0.size):
        kw = {k: (None if isinstance(v[i], float) and np.isnan(v[i]) else v[i]) for k, v in cols.items()
              if k in ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "Ca")}
        c = Collision(**kw, h23_0=float(h23_0[i]), doublet=bool(cols["doublet"][i]))
        r = run_model(c.chain(), s, model, soft)
        rows.append((r.outcome, r.e12, r.e23, r.e12_s, r.n_contacts, r.t_end, r.zero, r.reason))
    keys = ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end", "zero", "reason")
    types = dict(outcome=object, zero=object, reason=object, n_contacts=np.int64)
    return {k: np.array([row[j] for row in rows], dtype=types.get(k, float)) for j, k in enumerate(keys)}
