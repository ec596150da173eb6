"""scipy's integrators on the same phases, for comparison (the work-precision study).

``method`` = "RK45", "DOP853", "Radau" or "LSODA": every phase that the compiled machine
integrates (:mod:`stokescradle.phases.coupled`; the 1-D phases too with ``pairs="integrate"``) is
integrated instead by that scipy OdeSolver, on the same reduced system (its right-hand side, its
events and certificates are the compiled ones of :mod:`stokescradle.phases.coupled`).  Free
flight, the exact 1-D phases, the transitions (touch, contact chain, glue, the ``FS/`` bookkeeping)
and the end of the run are the compiled machine's own (:func:`stokescradle.machine.begin`,
:func:`~stokescradle.machine.settle`, :func:`~stokescradle.machine.converged`); only the loop over
phases is restated here, in Python, because it calls scipy.

Events are located on scipy's dense output, whatever its form, as the compiled machine locates
them on its own: each step samples every armed event at ``N_SAMPLES`` points, the first crossing
is refined by ``scipy.optimize.brentq`` to ``XTOL`` of the step, an event that is zero at the
phase start takes its sign from the flow (:func:`stokescradle.integrate.events` computes these
start signs) and a return to zero within one sampling interval is found by a geometric search.
A step on which scipy fails ends the run: status ``step_size``.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import integrate as si
from scipy.optimize import brentq

from . import machine
from .integrate.events import N_SAMPLES, XTOL, crossed
from .kinematics import (FINAL, LIMIT, SEALED, ST_AMBIGUOUS, ST_CERTIFIED, ST_MAX_STEPS,
                         ST_STEP_SIZE, ST_T_MAX, End, Kin, Lim, Params)
from .outcome import machine_numerics, machine_params
from .phases import coupled, pair
from .phases.free import free_phase
from .phases.pair import pair_phase

SCIPY = machine.SCIPY


def _first_crossing(R, armed, signs, sol, t0, t1):
    """(k, t) of the first event crossed within the step [t0, t1] of ``sol``, or (-1, nan)."""
    h = t1 - t0
    ss = np.arange(1, N_SAMPLES + 1) / N_SAMPLES
    ys = sol(t0 + ss * h)
    value = lambda k, s: coupled.event_value(R, k, tuple(sol(t0 + s * h)))
    hit, s_hit = -1, math.inf
    for k in range(4):
        if armed[k] == 0:
            continue
        left, s_left = signs[k], 0.0
        for j, s in enumerate(ss):
            if s_left >= s_hit:
                break
            right = np.sign(coupled.event_value(R, k, (ys[0, j], ys[1, j])))
            if crossed(left, right, armed[k] % 10 - 2):
                s_root = _locate(lambda x: value(k, x), s_left, s, left)
                if s_root < s_hit:
                    hit, s_hit = k, s_root
                break
            if right != 0:
                left, s_left = right, s
    return hit, (t0 + s_hit * h if hit >= 0 else math.nan)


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


def scipy_phase(P, N, kin, lim, method, count, tr):
    """The phase at ``kin`` integrated by the scipy OdeSolver ``method`` (as
    :func:`stokescradle.phases.coupled.integrated_phase`); ``count`` = [steps, nfev] is updated,
    recorded states are appended to the list ``tr``.  Returns the End."""
    R = coupled.reduced(P, kin)
    armed = coupled.armed(R)
    is_coupled = kin.glued < 0 and kin.in0 and kin.in1
    fun = lambda t, y: np.array(coupled.rhs(R, (y[0], y[1])))
    y0 = np.array([kin.h0, kin.h1])
    f0 = fun(kin.t, y0)
    signs = np.empty(4)
    fire = coupled.start_signs(R, tuple(y0), tuple(f0), armed, signs)
    if fire >= 0:
        return coupled.event_end(R, kin, fire, kin.t, tuple(y0))
    first = None if math.isnan(N.first_step) else N.first_step
    solver = getattr(si, method)(fun, kin.t, y0, lim.t_stop, rtol=N.rtol, atol=N.atol,
                                 max_step=N.max_step, first_step=first)
    if lim.record:
        tr.append((kin.t, kin.h0, kin.h1, kin.v0, kin.v1))
    now = kin
    while True:
        if count[0] >= N.max_steps:
            return End(now, LIMIT, ST_MAX_STEPS, 0.0)
        before = solver.nfev
        try:
            solver.step()
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):
            solver.status = "failed"
        count[1] += solver.nfev - before
        if solver.status == "failed" or not np.all(np.isfinite(solver.y)):
            return End(now, LIMIT, ST_STEP_SIZE, 0.0)
        count[0] += 1
        sol, t0, t1 = solver.dense_output(), solver.t_old, solver.t
        k, t_hit = _first_crossing(R, armed, signs, sol, t0, t1)
        if lim.record:
            for s in np.arange(1, N_SAMPLES) / N_SAMPLES:
                if k < 0 or t0 + s * (t1 - t0) < t_hit:
                    y = sol(t0 + s * (t1 - t0))
                    tr.append((t0 + s * (t1 - t0), y[0], y[1], *coupled.velocities_at(R, y[0], y[1])))
        if k >= 0:
            return coupled.event_end(R, kin, k, t_hit, tuple(sol(t_hit)))
        y = (float(solver.y[0]), float(solver.y[1]))
        coupled.update_signs(R, y, armed, signs)
        now = Kin(t1, y[0], y[1], *coupled.velocities_at(R, *y), kin.in0, kin.in1, kin.glued)
        if lim.record:
            tr.append((t1, y[0], y[1], now.v0, now.v1))
        if lim.certify and is_coupled and coupled.at_rest(R, y[0], y[1], now.v0, now.v1):
            return End(Kin(t1, y[0], y[1], 0.0, 0.0, kin.in0, kin.in1, kin.glued), FINAL, -1, 0.0)
        if lim.certify and not is_coupled and pair.sealed(P, now):
            return End(now, SEALED, -1, 0.0)
        if solver.status == "finished":
            return End(now, LIMIT, ST_T_MAX, 0.0)


def _attempt(P, c, N, method, record, t_out):
    """One run, as :func:`stokescradle.machine._attempt` runs it, with scipy integrating."""
    ev, ph = np.empty((int(N.max_events) + 64, 3)), []
    kin, book, n_ev, status = machine.begin(P, float(c.h23_0), bool(c.doublet), N, ev)
    tr, count = [], [0, 0]
    final, first, decisive, exact = kin, kin, 0.0, N.exact_pairs
    while status == machine.RUNNING:
        res, book = machine.resolution(P, N, kin, book)
        first, n_first, kind = kin, len(tr), machine.phase_kind(kin)
        end, model = _phase(P, N, kin, Lim(N.t_max, True, record, res), kind, exact, method, count, tr)
        ph.append((kin.t, kind, model))
        exact = N.exact_pairs or end.kind == SEALED
        if end.kind == FINAL:
            final, decisive = end.kin, end.zero
            del tr[n_first:]
        elif record:
            tr.append(tuple(end.kin)[:5])
        kin, book, n_ev, status = machine.settle(P, N, end, model == SCIPY, book, ev, n_ev)
    if record and status in (ST_CERTIFIED, ST_AMBIGUOUS):
        t_stop = t_out if t_out is not None and t_out > final.t else final.t
        end, _ = _phase(P, N, first, Lim(t_stop, False, True, 0.0), machine.phase_kind(first), exact,
                        method, count, tr)
        tr.append(tuple(end.kin)[:5])
    run = machine.summary(final, kin, book, status, decisive, count[1], count[0], n_ev, len(tr), len(ph))
    return run, ev[:n_ev], np.array(tr, float).reshape(-1, 5), np.array(ph, float).reshape(-1, 3)


def _phase(P, N, kin, lim, kind, exact, method, count, tr):
    """(End, model) of one phase: compiled closed form or quadrature, else scipy."""
    if kind == machine.FREE or (kind != machine.COUPLED and exact):
        buf = np.empty((4096 if lim.record else 0, 5))
        phase = free_phase if kind == machine.FREE else pair_phase
        end, n = phase(P, kin, lim, buf, np.int64(0))
        tr.extend(map(tuple, buf[:n]))
        return end, (machine.CLOSED if kind == machine.FREE else machine.QUADRATURE)
    return scipy_phase(P, N, kin, lim, method, count, tr), SCIPY


def run_scipy(c, s, t_out=None, record=True):
    """:func:`stokescradle.outcome.run` with ``s.method`` a scipy OdeSolver."""
    from .outcome import result
    P, N = Params(*machine_params(c)), machine_numerics(s)
    r, ev, tr, ph = _attempt(P, c, N, s.method, record, t_out)
    if r.status == ST_AMBIGUOUS:
        r2, ev, tr, ph = _attempt(P, c, machine.tighter(N), s.method, record, t_out)
        r = machine.converged(r, r2)
    ints = {k: int(getattr(r, k)) for k in ("status", "sep12", "sep23", "full_sep", "n_contacts", "zero", "steps")}
    floats = {k: float(getattr(r, k)) for k in ("v12", "v23", "e12_s", "t_end", "nfev")}
    return result(c, s, ints, floats, ev, tr, ph)
