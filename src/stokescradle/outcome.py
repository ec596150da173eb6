"""The public face of one collision: :func:`simulate_chain` (any chain) and :func:`simulate` (the
paper's three spheres, a thin N = 3 call of it), both returning a :class:`stokescradle.result.Result`.

The model is that of :mod:`stokescradle.machine` (whose docstring states it, with the rule for
exact zeros and the certificates); each phase is computed by the least model that is exact for
it (:mod:`stokescradle.phases`), and :attr:`Result.phases` shows which.  ``method`` other than
"DOP54" makes a scipy OdeSolver the stepper of the integrated phases (for comparison); ``model``
other than "exact" runs an approximation a DEM code would use (:mod:`stokescradle.models`).
"""
from __future__ import annotations

import math

import numpy as np

from . import machine, runner
from .params import Chain, Collision, Settings
from .result import Result, pair_names, partition, sphere_velocities
from .state import KINDS, ST_CERTIFIED
from .validate import check, choice, finite, flag

MODELS = ("exact", "sequential", "soft")


def result(chain: Chain, s: Settings, out: dict, ev, tr, ph, params=None) -> Result:
    """The :class:`Result` of one run's outputs (row 0 of ``out``) and logs."""
    r = runner.summaries(out)
    certified = out["status"][0] == ST_CERTIFIED
    n = chain.N - 1
    names = pair_names(chain.N)
    vel = sphere_velocities(out["v"][0], chain.masses, chain.velocities) if certified else np.full(chain.N, np.nan)
    return Result(outcome=r["outcome"][0], partition=partition(out["ins"][0] == 0.0),
                  e=tuple(float(x) for x in r["e"][0]), e_s=tuple(float(x) for x in r["e_s"][0]),
                  velocities=tuple(float(x) for x in vel),
                  events=tuple((float(t), names[int(p)], KINDS[int(k)]) for t, p, k in ev),
                  phases=tuple((float(t), machine.PHASE_KINDS[int(k)], machine.MODELS[int(m)]) for t, k, m in ph),
                  t=tr[:, 0].copy(), h=tr[:, 1:1 + n].copy(), v=tr[:, 1 + n:].copy(),
                  t_end=float(r["t_end"][0]), n_contacts=int(r["n_contacts"][0]), nfev=int(r["nfev"][0]),
                  steps=int(r["steps"][0]), zero=r["zero"][0], reason=r["reason"][0],
                  params=chain if params is None else params, settings=s)


def run(chain: Chain, s: Settings, t_out=None, record=True, params=None) -> Result:
    """:func:`simulate_chain` for a validated chain and settings."""
    out, ev, tr, ph = runner.run_one(runner.pack(runner.chain_arrays([chain])), s, record=record, t_out=t_out)
    return result(chain, s, out, ev, tr, ph, params)


def _options(t_out, record, model, soft, s):
    """Validate the per-call options; returns (t_out, record, model)."""
    if t_out is not None:
        t_out = finite("t_out", t_out)
        check("t_out", t_out, t_out >= 0, ">= 0 and finite, or None")
    record = flag("record", record)
    model = choice("model", model, MODELS)
    if model != "exact" and (t_out is not None or s.method != "DOP54"):
        raise ValueError(f"t_out/method: model={model!r} records no trajectory and has its own numerics "
                         "(leave t_out None and method 'DOP54')")
    if model != "soft" and soft is not None:
        raise ValueError("soft: a contact law is for model='soft' only")
    return t_out, record, model


def simulate_chain(St, *, radii=None, masses=None, films=None, gaps=None, velocities=None, h_min=None,
                   e_dry=1.0, Pg=None, c_e=None, glued=None, Ca=math.inf, rebound="single", N=None,
                   rtol=1e-10, atol=1e-12, t_max=math.inf, max_events=10_000, max_steps=200_000, v_rest=1e-4, t_out=None,
                   record=True, method="DOP54", pairs="exact", model="exact", soft=None) -> Result:
    """Simulate a chain of N >= 2 wetted spheres in a line (the last may be a wall) to a
    certified end.

    The chain's parameters are those of :class:`stokescradle.params.Chain` (radii, masses,
    velocities per sphere; films, gaps, h_min, e_dry, glued, Ca per pair; St of the first pair), the
    numerics those of :class:`stokescradle.params.Settings`; both are validated here.  ``t_out``
    continues the recorded trajectory to that time after the end is certain (for plotting);
    ``record`` keeps the trajectory at all.  ``model``: "exact" (this package's solver of the
    paper's model), or an approximation to compare with it (:mod:`stokescradle.models`)."""
    c = Chain(St=St, radii=radii, masses=masses, films=films, gaps=gaps, velocities=velocities, h_min=h_min,
              e_dry=e_dry, Pg=Pg, c_e=c_e, glued=glued, rebound=rebound, N=N, Ca=Ca)
    s = Settings(rtol=rtol, atol=atol, method=method, pairs=pairs, t_max=t_max, max_events=max_events,
                 max_steps=max_steps, v_rest=v_rest)
    t_out, record, model = _options(t_out, record, model, soft, s)
    if model != "exact":
        from .models import run_model
        return run_model(c, s, model, soft)
    return run(c, s, t_out=t_out, record=record)


def simulate(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *, Pg=None,
             c_e=None, Ca=math.inf, rebound="single", rtol=1e-10, atol=1e-12, t_max=math.inf, max_events=10_000,
             max_steps=200_000, v_rest=1e-4, t_out=None, record=True, method="DOP54",
             pairs="exact", model="exact", soft=None) -> Result:
    """Simulate one three-sphere collision of the paper (dimensionless, §4) to a certified outcome:
    a chain of three equal spheres (:func:`simulate_chain`) with films (1, hf23), initial gaps
    (1, h23_0), the 2-3 pair glued if ``doublet`` (§6.4).

    The collision's parameters are those of :class:`stokescradle.params.Collision`, the numerics
    those of :class:`stokescradle.params.Settings`, the options those of :func:`simulate_chain`."""
    c = Collision(St=St, e_dry=e_dry, h_min=h_min, Pg=Pg, c_e=c_e, hf23=hf23, d23=d23, h23_0=h23_0,
                  doublet=doublet, rebound=rebound, Ca=Ca)
    s = Settings(rtol=rtol, atol=atol, method=method, pairs=pairs, t_max=t_max,
                 max_events=max_events, max_steps=max_steps, v_rest=v_rest)
    t_out, record, model = _options(t_out, record, model, soft, s)
    if model != "exact":
        from .models import run_model
        return run_model(c.chain(), s, model, soft, params=c)
    return run(c.chain(), s, t_out=t_out, record=record, params=c)
