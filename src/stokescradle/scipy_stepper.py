"""scipy's integrators as the stepper of the one phase loop, for comparison (the work-precision
study): ``method`` = "RK45", "DOP853", "Radau" or "LSODA".

:func:`run_many_for` is :func:`stokescradle.machine.machine_for` with :func:`phase_for` as its
integrated phase, not compiled: the same loop, transitions, certificates and zero rule, calling
the compiled free and 1-D phases and bookkeeping, with every phase that the compiled machine
integrates (the 1-D ones too with ``pairs="integrate"``) integrated instead by the scipy OdeSolver
on the same reduced system (the compiled right-hand side, events and certificates of
:mod:`stokescradle.phases.coupled`).

Events are located on scipy's dense output, whatever its form, as the compiled machine locates
them on its own: each step samples every armed event at ``N_SAMPLES`` points, the first crossing
is refined by ``scipy.optimize.brentq`` to ``XTOL`` of the step, an event that is zero at the
phase start takes its sign from the flow (the compiled start signs) and a return to zero within
one sampling interval is found by a geometric search.  A step on which scipy fails ends the run:
status ``step_size``.
"""
from __future__ import annotations

import functools
import math

import numpy as np
from scipy import integrate as si
from scipy.optimize import brentq

from . import machine
from .integrate.events import N_SAMPLES, XTOL
from .phases import coupled
from .phases.pair import sealed
from .phases.record import put_state
from .state import FINAL, H, LIMIT, SEALED, ST_MAX_STEPS, ST_STEP_SIZE, ST_T_MAX, V, End, State, copy_into

#: the sample points of a step, as fractions of it (the compiled machine's, N_SAMPLES of them)
SAMPLES = np.arange(1, N_SAMPLES + 1) / N_SAMPLES


def _locate(g, s_a, s_b, left):
    """Root in (s_a, s_b] of g, which has sign ``left`` just after s_a."""
    if np.sign(g(s_a)) != left:
        s = s_b
        while True:
            s = s_a + 0.5 * (s - s_a)
            if s - s_a < 1e-15:
                return s_a
            if np.sign(g(s)) == left:
                s_a = s
                break
    return brentq(g, s_a, s_b, xtol=XTOL, rtol=4 * np.finfo(float).eps)


def _first_crossing(R, armed, signs, sol, t0, t1, atol, rtol):
    """(k, t) of the first event crossed within the step [t0, t1] of ``sol``, or (-1, nan)."""
    h = t1 - t0
    ys = np.ascontiguousarray(sol(t0 + SAMPLES * h).T)
    out = np.empty((3, armed.size))
    coupled.brackets(R, t0, h, SAMPLES, ys, armed, signs, atol, rtol, out)
    value = lambda k, s: coupled.event_value(R, k, t0 + s * h, np.ascontiguousarray(sol(t0 + s * h)))  # noqa: E731
    hit, s_hit = -1, math.inf
    for k in np.nonzero(~np.isnan(out[1]))[0]:
        s_left, s, left = out[:, k]
        if s_left < s_hit:          # a root of this event lies beyond s_left
            s_root = _locate(lambda x: value(int(k), x), s_left, s, left)
            if s_root < s_hit:
                hit, s_hit = int(k), s_root
    return hit, (t0 + s_hit * h if hit >= 0 else math.nan)


def _record(R, sol, t0, t1, t_hit, now, tr, n_tr):
    for s in SAMPLES[:-1]:
        t = t0 + s * (t1 - t0)
        if not math.isnan(t_hit) and t >= t_hit:
            break
        now.x[H, :] = sol(t)
        coupled.speeds(R, float(t), now.x[H], now.x[V])
        n_tr = put_state(tr, n_tr, float(t), now.x[H], now.x[V])
    return n_tr


def phase_for(method):
    """The integrated phase (the signature of :func:`stokescradle.phases.coupled.integrated_phase`)
    with the scipy OdeSolver ``method`` as its stepper."""
    return functools.partial(_phase, method)


def _rhs(R, out, t, y):
    """The reduced system's right-hand side for scipy (a copy: scipy keeps the arrays it gets)."""
    coupled.rhs(R, float(t), np.ascontiguousarray(y), out)
    return out.copy()


def _phase(method, S, C, K, N, kin, lim, out, tr, n_tr, steps, nfev, W):
    R = coupled.reduced(S, C, K, kin, W)
    coupled.arm(R, W.armed)
    is_coupled = machine.phase_kind(kin) == machine.COUPLED or R.cap   # as integrated_phase's
    if is_coupled and lim.certify:
        coupled.clusters(R, W)
    now = copy_into(kin, out)
    fun = functools.partial(_rhs, R, W.vec[coupled.F1])
    y0 = kin.x[H].copy()
    f0 = fun(kin.t, y0)
    fire = coupled.signs_at_start(R, kin.t, y0, f0, W.armed, W.signs, W.ev)
    if fire >= 0:
        return coupled.event_end(R, kin, fire, kin.t, y0, out), n_tr, steps, nfev
    solver = getattr(si, method)(fun, kin.t, y0, lim.t_stop, rtol=N.rtol, atol=N.atol, max_step=N.max_step,
                                 first_step=None if math.isnan(N.first_step) else N.first_step)
    if lim.record:
        n_tr = put_state(tr, n_tr, kin.t, y0, kin.x[V])
    while True:
        if steps >= N.max_steps:
            return End(copy_into(kin, out), LIMIT, ST_MAX_STEPS, 0.0), n_tr, steps, nfev
        before = solver.nfev
        try:
            solver.step()
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):
            solver.status = "failed"
        nfev += solver.nfev - before
        if solver.status == "failed" or not np.all(np.isfinite(solver.y)):
            return End(copy_into(kin, out), LIMIT, ST_STEP_SIZE, 0.0), n_tr, steps, nfev
        steps += 1
        sol, t0, t1 = solver.dense_output(), solver.t_old, solver.t
        k, t_hit = _first_crossing(R, W.armed, W.signs, sol, t0, t1, N.atol, N.rtol)
        if lim.record:
            n_tr = _record(R, sol, t0, t1, t_hit, now, tr, n_tr)
        if k >= 0:
            return coupled.event_end(R, kin, k, float(t_hit), np.ascontiguousarray(sol(t_hit)), out), n_tr, steps, nfev
        y = np.ascontiguousarray(solver.y, dtype=float)
        coupled.signs_after_step(R, float(t1), y, W.armed, W.signs, N.atol, N.rtol)
        now.x[H, :] = y
        coupled.speeds(R, float(t1), now.x[H], now.x[V])
        now = State(float(t1), now.x, now.f)
        if lim.record:
            n_tr = put_state(tr, n_tr, float(t1), now.x[H], now.x[V])
        edge = coupled.at_rest(R, y, now.x[V], lim.res, W) if lim.certify and is_coupled else -1.0
        if edge >= 0.0:
            return End(now, FINAL, -1, max(edge, coupled.final_speeds(R, kin, now, lim.res, W))), n_tr, steps, nfev
        if lim.certify and not is_coupled and sealed(S, C, now):
            return End(now, SEALED, -1, 0.0), n_tr, steps, nfev
        if solver.status == "finished":
            return End(now, LIMIT, ST_T_MAX, 0.0), n_tr, steps, nfev


@functools.cache
def run_many_for(method):
    """:func:`stokescradle.machine.run_many`'s signature, with ``method`` as the stepper."""
    return machine.machine_for(phase_for(method), machine.SCIPY)
