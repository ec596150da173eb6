"""Chains through the compiled machine and back: arrays in, named arrays out.

Validated chains (:class:`stokescradle.params.Chain`, or the paper's three-sphere collisions
validated as arrays by :func:`stokescradle.params.check_collisions`) become the machine's rows
(:mod:`stokescradle.system.geometry`, :mod:`stokescradle.layout`); :func:`run` runs a batch of them
through :func:`stokescradle.machine.run_many`, or, for a scipy ``method``, through the same phase
loop in Python with scipy's solver as its stepper (:mod:`stokescradle.scipy_stepper`).  A batch's
result depends on each chain alone, so it does not depend on how chains are grouped.
"""
from __future__ import annotations

import math

import numpy as np

from . import jit, layout, machine
from .params import Settings
from .result import label
from .state import ST_CERTIFIED, STATUS
from .system import geometry

#: the machine's parts that :func:`stokescradle.jit.ensure_compiled` compiles in parallel
PARTS = ("pair", "coupled")


def compile_machine():
    """Compile the machine, or load it from numba's cache (once per process)."""
    jit.ensure_compiled(machine.warm, PARTS)


def numerics(s: Settings) -> machine.Numerics:
    return machine.Numerics(float(s.rtol), float(s.atol), float(s.v_rest), float(s.t_max),
                            float(s.max_events), float(s.max_steps), float(s.max_step),
                            np.nan if s.first_step is None else float(s.first_step), s.pairs == "exact", 100.0)


def chain_arrays(chains) -> dict:
    """The arrays of :func:`stokescradle.system.geometry.rows` for validated chains of one N."""
    nan = lambda x: math.nan if x is None else x          # noqa: E731
    cols = dict(St=[c.St for c in chains], radii=[c.radii for c in chains], masses=[c.masses for c in chains],
                films=[c.films for c in chains], gaps=[c.gaps for c in chains],
                velocities=[c.velocities for c in chains],
                h_min=[c.h_min if c.h_min is not None else (math.nan,) * (c.N - 1) for c in chains],
                Pg=[nan(c.Pg) for c in chains], c_e=[nan(c.c_e) for c in chains],
                e_dry=[c.e_dry for c in chains], glued=[c.glued for c in chains], Ca=[c.Ca for c in chains])
    return {k: np.asarray(v, float) for k, v in cols.items()}


def pack(arrays: dict):
    """(St, pairs, spheres) of the machine for :func:`chain_arrays`-like arrays."""
    per_pair, per_sphere = geometry.rows(**arrays)
    return layout.pack(arrays["St"], per_pair, per_sphere)


def _machine(s: Settings):
    """The compiled machine's batch loop, or for a scipy ``method`` the same loop with scipy's
    solver as its stepper."""
    if s.method == "DOP54":
        compile_machine()
        return machine.run_many
    from .scipy_stepper import run_many_for
    return run_many_for(s.method)


def run(packed, s: Settings) -> dict:
    """The named outputs (:func:`stokescradle.layout.unpack`) of the packed chains."""
    St, pairs, spheres = packed
    summ, per_pair = layout.outputs(pairs.shape[0], pairs.shape[2])
    if St.size:
        empty = np.empty((0, 3)), np.empty((0, 1 + 2 * pairs.shape[2])), np.empty((0, 3))
        _machine(s)(St, pairs, spheres, numerics(s), machine.Rec(False, math.nan), *empty, summ, per_pair)
    return layout.unpack(summ, per_pair)


def run_one(packed, s: Settings, record=True, t_out=None):
    """One packed chain with its logs: (outputs, events, states, phases).  Logs that turn out too
    small are allocated again, large enough, and the chain run once more."""
    St, pairs, spheres = packed
    n, step = pairs.shape[2], _machine(s)
    rec = machine.Rec(bool(record), math.nan if t_out is None else float(t_out))
    size = [s.max_events + 64, 4096 if record else 0, 256]
    while True:
        logs = np.empty((size[0], 3)), np.empty((size[1], 1 + 2 * n)), np.empty((size[2], 3))
        summ, per_pair = layout.outputs(1, n)
        step(St, pairs, spheres, numerics(s), rec, *logs, summ, per_pair)
        out = layout.unpack(summ, per_pair)
        want = [int(out[k][0]) for k in ("n_events", "n_states", "n_phases")]
        if all(w <= z for w, z in zip(want, size)):
            return (out,) + tuple(log[:w] for log, w in zip(logs, want))
        size = [max(w, z) for w, z in zip(want, size)]


def summaries(out: dict) -> dict:
    """The per-point columns of a run's outputs: outcome, e per pair, e_s per pair, contacts, t_end,
    zero rule, reason, and the work (integrator steps, right-hand-side evaluations)."""
    certified = out["status"] == ST_CERTIFIED
    sep = out["ins"] == 0.0
    e = np.where(certified[:, None], np.where(sep, np.abs(out["v"]), 0.0), np.nan)
    outcome = np.array([label(c, row, bool(f)) for c, row, f in zip(certified, sep, out["full_sep"])],
                       dtype=object)
    return dict(outcome=outcome, e=e, e_s=out["e_s"], n_contacts=out["n_contacts"].astype(np.int64),
                t_end=out["t_end"], zero=np.array(machine.ZERO_RULES, dtype=object)[out["zero"].astype(int)],
                reason=np.array(STATUS, dtype=object)[out["status"].astype(int)],
                nfev=out["nfev"].astype(np.int64), steps=out["steps"].astype(np.int64))
