"""Event location on a scipy.integrate OdeSolver's dense output, and the integrator settings.

The project's own integrator is the compiled Dormand-Prince 5(4) of :mod:`stokescradle.machine`.
This module drives, for comparison, any scipy OdeSolver ("RK45", "DOP853", "Radau", "LSODA"; the
baseline of the benchmarks and the work-precision study) with the same event handling: it advances
``dy/dt = fun(y)`` and stops at the first zero of any event function ``g(y)`` crossed in that
event's direction (events are plain callables with an optional ``direction`` attribute, as in
scipy's ``solve_ivp``).

Event location is exact to the interpolant: every step samples each event function at
``n_samples`` points of the dense output, brackets the first crossing and refines it with Brent's
method to ``xtol`` in time.  An event that sits at zero at the start of a segment (a pair that has
just bounced off its contact gap) takes its sign from the direction the flow moves it, and a
return to zero within the step (a bounce of any height, however small) is found by a geometric
search towards the start of the step.  A step on which the solver fails or the state is not
finite (a gap through zero) ends the run: the method failed.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from .machine import _crossed as _compiled_crossed

_crossed = _compiled_crossed.py_func   # the same rule, at Python speed for Python callers


@dataclass
class Settings:
    """Tolerances and limits of the integrator (``rtol``/``atol`` as in scipy's RK45)."""

    rtol: float = 1e-10
    atol: float = 1e-12
    xtol: float = 1e-14          # event time, relative to the step (scipy steppers; the machine: XTOL)
    n_samples: int = 8           # event-function samples per step (the machine: N_SAMPLES)
    max_steps: int = 200_000
    max_step: float = np.inf
    first_step: float | None = None  # None: scipy's automatic choice
    method: str = "DOP54"        # the compiled machine, or a scipy OdeSolver: "RK45", "DOP853", "Radau", "LSODA"


@dataclass
class Stats:
    nfev: int = 0
    steps: int = 0


@dataclass
class Stop:
    """Where :func:`advance` stopped: at an event (``event`` = its index), at ``t_end``, or on request."""

    t: float
    y: np.ndarray
    event: int | None
    reason: str                  # "event" | "t_end" | "callback" | "max_steps"
    h_next: float
    ts: list = field(default_factory=list)
    ys: list = field(default_factory=list)


def _start_sign(g, y0, f0):
    """(sign of g just after t0, whether g is zero at t0 to rounding)."""
    v = g(y0)
    if abs(v) > 1e-13 * (1.0 + np.max(np.abs(y0))):
        return np.sign(v), False
    d = 1e-7 / (1.0 + np.max(np.abs(f0)))
    return np.sign(g(y0 + d * f0) - g(y0 - d * f0)), True


def _scipy_steps(fun, y, t, t_end, settings: Settings, stats: Stats, h):
    """Accepted steps of a scipy.integrate OdeSolver (settings.method), with its dense output."""
    from scipy import integrate as si
    solver = getattr(si, settings.method)(lambda tt, yy: fun(yy), t, y, t_end, rtol=settings.rtol,
                                          atol=settings.atol, max_step=settings.max_step,
                                          first_step=h if h and np.isfinite(h) and h < t_end - t else None)
    while solver.status == "running":
        before = solver.nfev
        try:
            solver.step()
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):
            return                  # a non-finite state (a gap through zero): the method failed
        stats.nfev += solver.nfev - before
        if solver.status == "failed" or not np.all(np.isfinite(solver.y)):
            return
        stats.steps += 1
        sol, t0 = solver.dense_output(), solver.t_old
        hs = solver.t - t0
        yield t0, hs, solver.y.copy(), (lambda s, sol=sol, t0=t0, hs=hs: sol(t0 + s * hs)), \
            getattr(solver, "h_abs", hs)


def advance(fun, y0, t0, t_end, events, settings: Settings, stats: Stats, h=None, callback=None,
            record=True, just_fired=None) -> Stop:
    """Integrate from (t0, y0) until the first event, ``t_end``, or ``callback(t, y)`` is true.

    An event (other than ``just_fired``, the one handled at t0) that is zero at t0 and moving in
    its crossing direction fires at once: two events can fall within rounding of each other.
    ``settings.method`` is the name of a scipy OdeSolver ("RK45", "DOP853", "Radau", "LSODA"),
    whose dense output carries the event location.
    Returns a :class:`Stop` with the state there and, if ``record``, the accepted dense samples.
    """
    y, t = np.array(y0, float), float(t0)
    f = fun(y)
    stats.nfev += 1
    starts = [_start_sign(g, y, f) for g in events]
    signs = [sg for sg, _ in starts]
    dirs = [getattr(g, "direction", 0) for g in events]
    for k, (sg, zero) in enumerate(starts):
        if zero and k != just_fired and dirs[k] != 0 and sg == dirs[k]:
            return Stop(t, y, k, "event", h, [], [])
    samples = np.arange(1, settings.n_samples + 1) / settings.n_samples
    ts, ys = ([t], [y.copy()]) if record else ([], [])
    for t_old, hs, y_new, interp, h in _scipy_steps(fun, y, t, t_end, settings, stats, h):
        # First crossing of any event within this step.
        hit, s_hit = None, np.inf
        vals_cache = list(interp(samples).T)        # one call of the interpolant for all samples
        for k, g in enumerate(events):
            left, s_left = signs[k], 0.0
            for j, s in enumerate(samples):
                if s_left >= s_hit:
                    break
                right = np.sign(g(vals_cache[j]))
                if _crossed(left, right, dirs[k]):
                    s_root = _locate(g, interp, s_left, s, left, settings.xtol)
                    if s_root < s_hit:
                        hit, s_hit = k, s_root
                    break
                if right != 0:
                    left, s_left = right, s
        if hit is not None:
            t_e, y_e = t_old + s_hit * hs, interp(s_hit)
            if record:
                for j, s in enumerate(samples):
                    if s < s_hit:
                        ts.append(t_old + s * hs)
                        ys.append(vals_cache[j])
                ts.append(t_e)
                ys.append(y_e)
            return Stop(t_e, y_e, hit, "event", hs, ts, ys)
        for k, g in enumerate(events):
            r = np.sign(g(y_new))
            if r != 0:
                signs[k] = r
        if record:
            ts.extend(t_old + s * hs for s in samples)
            ys.extend(vals_cache)
        t, y = t_old + hs, y_new
        if callback is not None and callback(t, y):
            return Stop(t, y, None, "callback", h, ts, ys)
        if t >= t_end:
            return Stop(t, y, None, "t_end", h, ts, ys)
        if stats.steps >= settings.max_steps:
            return Stop(t, y, None, "max_steps", h, ts, ys)
    return Stop(t, y, None, "failed", h, ts, ys)


def _locate(g, interp, s_a, s_b, left_sign, xtol):
    """Root of g(interp(s)) in (s_a, s_b], g having sign ``left_sign`` just after s_a."""
    fa = g(interp(s_a))
    if np.sign(fa) != left_sign:
        # g is (numerically) zero at s_a and moves to left_sign: find a point of that sign first.
        s = s_b
        while True:
            s = s_a + 0.5 * (s - s_a)
            if s - s_a < 1e-15:
                return s_a
            if np.sign(g(interp(s))) == left_sign:
                s_a = s
                break
    return brentq(lambda s: g(interp(s)), s_a, s_b, xtol=xtol, rtol=4 * np.finfo(float).eps)
