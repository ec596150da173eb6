"""Many collisions at once: :func:`simulate_many` (the paper's three spheres, each keyword a
scalar or an array) and :func:`simulate_chains` (chains of N spheres), through the compiled loop
that :func:`stokescradle.simulate` calls for one point.

Every point of :func:`simulate_many` is validated by :func:`stokescradle.params.check_collisions`,
the rules of :class:`stokescradle.params.Collision` applied to whole arrays at once, and becomes a
chain of three equal spheres (:mod:`stokescradle.runner`); each chain of :func:`simulate_chains` is
validated as a :class:`stokescradle.params.Chain`.  Only summaries are kept.  A point's result
depends on that point alone, so results do not depend on how points are grouped into chunks.
"""
from __future__ import annotations

import math
import sys

import numpy as np
import pandas as pd

from . import runner
from .params import CRITERIA, Chain, Settings, check_collisions
from .result import pair_names, partition, sphere_velocities
from .state import ST_CERTIFIED
from .validate import choice, count, flag

INPUTS = ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0", "doublet", "Ca")
OUTPUTS = ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end", "zero", "reason")


def three_spheres(cols: dict, h23_0: np.ndarray) -> dict:
    """The chain arrays (:func:`stokescradle.runner.chain_arrays`) of validated three-sphere
    collisions: films (1, hf23), gaps (1, h23_0), sphere 1 at speed 1, the doublet glued."""
    m = h23_0.size
    one, zero = np.ones(m), np.zeros(m)
    pair = lambda a, b: np.column_stack([np.broadcast_to(a, (m,)), np.broadcast_to(b, (m,))])   # noqa: E731
    return dict(St=np.asarray(cols["St"], float), radii=np.ones((m, 3)), masses=np.ones((m, 3)),
                films=pair(one, cols["hf23"]), gaps=pair(one, h23_0),
                velocities=np.column_stack([one, zero, zero]), h_min=pair(cols["h_min"], cols["h_min"]),
                Pg=np.asarray(cols["Pg"], float), c_e=np.asarray(cols["c_e"], float),
                e_dry=pair(cols["e_dry"], cols["e_dry"]), glued=pair(zero, cols["doublet"]),
                Ca=pair(cols["Ca"], cols["Ca"]))


def run_many(cols: dict, h23_0: np.ndarray, s: Settings) -> dict:
    """The summaries of the validated three-sphere collisions ``cols`` (arrays, :func:`columns`)."""
    r = runner.summaries(runner.run(runner.pack(three_spheres(cols, h23_0)), s))
    e, e_s = r.pop("e"), r.pop("e_s")
    return dict(r, e12=e[:, 0], e23=e[:, 1], e12_s=e_s[:, 0])


def simulate_many(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *,
                  Pg=None, c_e=None, Ca=math.inf, rebound="single", rtol=1e-10, atol=1e-12, t_max=math.inf,
                  max_events=10_000, max_steps=200_000, v_rest=1e-4, pairs="exact", chunk=4096,
                  progress=False, model="exact", soft=None) -> pd.DataFrame:
    """:func:`stokescradle.simulate` for arrays: each keyword a scalar or 1-D array (broadcast).

    Every point is validated by the rules of :class:`stokescradle.params.Collision` (the error
    names the first bad point); nan in ``h_min``, ``Pg``, ``c_e`` or ``h23_0`` means "not given"
    at that point.  Returns one row per trajectory, in input order: the inputs, then ``outcome,
    e12, e23, e12_s, n_contacts, t_end, zero, reason``.  With ``progress``, a line on stderr after
    each ``chunk`` of points (at most about ten lines).  ``model`` and ``soft`` as in
    :func:`stokescradle.simulate` (the approximate models run point by point).
    """
    s = Settings(rtol=rtol, atol=atol, pairs=pairs, t_max=t_max, max_events=max_events,
                 max_steps=max_steps, v_rest=v_rest)
    cols = columns(dict(zip(INPUTS, (St, h_min, Pg, c_e, e_dry, hf23, d23, h23_0, doublet, Ca))))
    gap = check_collisions(**{k: cols[k] for k in INPUTS}, rebound=rebound)
    n = gap.size
    chunk = count("chunk", chunk)
    if flag("progress", progress):
        chunk = max(256, min(chunk, -(-n // 10)))
    model = choice("model", model, ("exact", "sequential", "soft"))
    if model != "exact":
        from .models import many
        step = lambda part, g: many(part, g, s, model, soft)     # noqa: E731
    elif soft is not None:
        raise ValueError("soft: a contact law is for model='soft' only")
    else:
        step = lambda part, g: run_many(part, g, s)              # noqa: E731
    parts = []
    for a in range(0, n, chunk):
        parts.append(step({k: v[a:a + chunk] for k, v in cols.items()}, gap[a:a + chunk]))
        if progress:
            print(f"simulate_many: {min(a + chunk, n)}/{n} trajectories done", file=sys.stderr, flush=True)
    df = pd.DataFrame({k: cols[k] for k in INPUTS})
    df["h23_0"] = gap
    for k in OUTPUTS:
        df[k] = np.concatenate([p[k] for p in parts]) if parts else np.array([], dtype=object)
    return df


def columns(kw: dict) -> dict:
    """The keywords as 1-D arrays of one length (scalars broadcast), floats with nan for "not
    given", ``doublet`` booleans; a wrong type or shape is refused naming the keyword."""
    arrays = {}
    for k, v in kw.items():
        if v is None and k not in CRITERIA + ("h23_0",):          # (those: None is "not given")
            raise TypeError(f"{k} = None is not a number")
        raw = np.asarray(np.nan if v is None else v)
        if k == "doublet":
            if raw.dtype != bool:
                raise TypeError(f"doublet = {v!r} is not a boolean (True or False), or an array of them")
        elif raw.dtype.kind not in "iuf":          # (bool and complex too)
            raise TypeError(f"{k} = {v!r} is not a real number, or an array of them")
        if raw.ndim > 1:
            raise ValueError(f"{k}: an array of shape {raw.shape} is out of range: {k} must be a scalar or 1-D")
        arrays[k] = raw.astype(bool if k == "doublet" else float)
    sizes = {k: a.size for k, a in arrays.items() if a.ndim == 1 and a.size != 1}
    if len(set(sizes.values())) > 1:
        raise ValueError("the arrays have different lengths: " + ", ".join(f"{k} {n}" for k, n in sizes.items()))
    n = next(iter(sizes.values()), 1)
    return {k: np.broadcast_to(a, (n,)) if a.size == 1 else a for k, a in arrays.items()}


def _row(value, j, m):
    """Chain j's value of a keyword of :func:`simulate_chains`: a 2-D array gives one row per chain
    (m rows), anything else is shared."""
    if value is not None and np.ndim(value) == 2:
        if np.shape(value)[0] != m:
            raise ValueError(f"an array of {np.shape(value)[0]} rows is out of range: a per-chain array "
                             f"must have one row per St ({m})")
        return np.asarray(value)[j]
    return value


def simulate_chains(St, *, radii=None, masses=None, films=None, gaps=None, velocities=None, h_min=None,
                    e_dry=1.0, Pg=None, c_e=None, glued=None, Ca=math.inf, rebound="single", N=None,
                    rtol=1e-10, atol=1e-12, t_max=math.inf, max_events=10_000, max_steps=200_000, v_rest=1e-4,
                    pairs="exact", progress=False, model="exact", soft=None) -> pd.DataFrame:
    """:func:`stokescradle.simulate_chain` for many chains of one N: ``St`` a scalar or a 1-D array
    (one chain each); every other keyword as in :func:`stokescradle.simulate_chain`, shared by all
    chains, or a 2-D array with one row per chain (``Pg``, ``c_e``: a 1-D array, one per chain).
    Each chain is validated as a :class:`stokescradle.params.Chain` (the error names the chain).
    Returns one row per chain, in input order: St, outcome, partition, then e and e_s of each pair
    (columns ``e12``, ``e_s12``, ... by :func:`stokescradle.result.pair_names`), the final sphere
    velocities ``u1`` ... ``uN``, n_contacts, t_end, zero, reason."""
    s = Settings(rtol=rtol, atol=atol, pairs=pairs, t_max=t_max, max_events=max_events, max_steps=max_steps,
                 v_rest=v_rest)
    St = np.atleast_1d(np.asarray(St, dtype=object))
    if St.ndim != 1:
        raise ValueError(f"St: an array of shape {St.shape} is out of range: St must be a scalar or 1-D")
    m = St.size
    kw = dict(radii=radii, masses=masses, films=films, gaps=gaps, velocities=velocities, h_min=h_min,
              e_dry=e_dry, glued=glued, Ca=Ca)
    for k, x in (("Pg", Pg), ("c_e", c_e)):
        if x is not None and (np.ndim(x) > 1 or (np.ndim(x) == 1 and len(x) != m)):
            raise ValueError(f"{k}: {np.size(x)} values is out of range: {k} must be one number, or one per "
                             f"chain ({m})")
    per = lambda x, j: x[j] if x is not None and np.ndim(x) == 1 else x      # noqa: E731
    chains = []
    for j in range(m):
        try:
            chains.append(Chain(St=St[j], **{k: _row(v, j, m) for k, v in kw.items()}, Pg=per(Pg, j),
                                c_e=per(c_e, j), rebound=rebound, N=N))
        except (ValueError, TypeError) as err:
            raise type(err)(f"chain {j}: {err}") from None
    if len({c.N for c in chains}) > 1:
        raise ValueError("N: every chain of one call must have the same number of spheres")
    model = choice("model", model, ("exact", "sequential", "soft"))
    if flag("progress", progress):
        print(f"simulate_chains: {m} chains", file=sys.stderr, flush=True)
    if model != "exact":
        from .models import run_model
        results = [run_model(c, s, model, soft) for c in chains]
        return chain_frame(chains, [r.outcome for r in results], [r.partition for r in results],
                           [r.e for r in results], [r.e_s for r in results], [r.velocities for r in results],
                           [r.n_contacts for r in results], [r.t_end for r in results], [r.zero for r in results],
                           [r.reason for r in results])
    if soft is not None:
        raise ValueError("soft: a contact law is for model='soft' only")
    if not chains:
        return chain_frame([], [], [], [], [], [], [], [], [], [])
    out = runner.run(runner.pack(runner.chain_arrays(chains)), s)
    r = runner.summaries(out)
    certified = out["status"] == ST_CERTIFIED
    parts = [partition(row == 0.0) if ok else () for row, ok in zip(out["ins"], certified)]
    vel = [sphere_velocities(v, c.masses, c.velocities) if ok else np.full(c.N, np.nan)
           for v, c, ok in zip(out["v"], chains, certified)]
    return chain_frame(chains, r["outcome"], parts, r["e"], r["e_s"], vel, r["n_contacts"], r["t_end"], r["zero"],
                       r["reason"])


def chain_frame(chains, outcome, parts, e, e_s, velocities, n_contacts, t_end, zero, reason) -> pd.DataFrame:
    """The table of :func:`simulate_chains` (``parts``: each chain's partition)."""
    N = chains[0].N if chains else 2
    names = pair_names(N)
    df = pd.DataFrame(dict(St=[c.St for c in chains], outcome=list(outcome)))
    df["partition"] = [" ".join("(" + " ".join(map(str, g)) + ")" for g in part) for part in parts]
    for p, name in enumerate(names):
        df[f"e{name}"] = np.asarray(e, float).reshape(-1, N - 1)[:, p]
    for p, name in enumerate(names):
        df[f"e_s{name}"] = np.asarray(e_s, float).reshape(-1, N - 1)[:, p]
    for i in range(N):
        df[f"u{i + 1}"] = np.asarray(velocities, float).reshape(-1, N)[:, i]
    df["n_contacts"], df["t_end"], df["zero"], df["reason"] = list(n_contacts), list(t_end), list(zero), list(reason)
    return df
