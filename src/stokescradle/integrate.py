"""One adaptive Runge-Kutta integrator with dense output and exact event location.

Dormand-Prince 5(4) (the tableau, error estimate and quartic continuous extension of
scipy.integrate.RK45), with the event handling that an event-driven collision needs.  It knows
nothing about spheres: it advances ``dy/dt = fun(y)`` and stops at the first zero of any event
function ``g(y)`` crossed in that event's direction (events are plain callables with an optional
``direction`` attribute, as in scipy's ``solve_ivp``).

Event location is exact to the interpolant: every step samples each event function at
``n_samples`` points of the dense output, brackets the first crossing and refines it with Brent's
method to ``xtol`` in time.  An event that sits at zero at the start of a segment (a pair that has
just bounced off its contact gap) takes its sign from the direction the flow moves it, and a
return to zero within the step (a bounce of any height, however small) is found by a geometric
search towards the start of the step.  Steps on which the right-hand side is not finite are
rejected and shortened, so the state never crosses a singularity of the force law.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

_C = np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1])
_A = [np.array(r) for r in ([], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
                            [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
                            [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656])]
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E = np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
_P = np.array([
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])
ORDER = 5


@dataclass
class Settings:
    """Tolerances and limits of the integrator (``rtol``/``atol`` as in scipy's RK45)."""

    rtol: float = 1e-10
    atol: float = 1e-12
    xtol: float = 1e-14          # event time, relative to the step
    n_samples: int = 8           # event-function samples per step
    max_steps: int = 200_000
    max_step: float = np.inf
    method: str = "DOP54"        # or a scipy.integrate OdeSolver: "RK45", "DOP853", "Radau", "LSODA"


@dataclass
class Stats:
    nfev: int = 0
    steps: int = 0
    rejected: int = 0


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


def _initial_step(fun, y0, f0, rtol, atol):
    scale = atol + np.abs(y0) * rtol
    d0, d1 = np.sqrt(np.mean((y0 / scale) ** 2)), np.sqrt(np.mean((f0 / scale) ** 2))
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    f1 = fun(y0 + h0 * f0)
    d2 = np.sqrt(np.mean(((f1 - f0) / scale) ** 2)) / h0
    h1 = max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** (1 / ORDER)
    return min(100 * h0, h1)


def _dense(y0, h, K):
    Q = K.T @ _P
    return lambda s: y0 + h * (Q @ np.array([s, s * s, s ** 3, s ** 4]))


def _start_sign(g, y0, f0):
    """(sign of g just after t0, whether g is zero at t0 to rounding)."""
    v = g(y0)
    if abs(v) > 1e-13 * (1.0 + np.max(np.abs(y0))):
        return np.sign(v), False
    d = 1e-7 / (1.0 + np.max(np.abs(f0)))
    return np.sign(g(y0 + d * f0) - g(y0 - d * f0)), True


def _crossed(left, right, direction):
    if direction > 0:
        return left < 0 and right > 0
    if direction < 0:
        return left > 0 and right < 0
    return left * right < 0


def _dop54_steps(fun, y, f, h, t, t_end, settings: Settings, stats: Stats):
    """Accepted Dormand-Prince 5(4) steps: yields (t_old, h, y_new, interp, h_next)."""
    rtol, atol, n = settings.rtol, settings.atol, len(y)
    K = np.empty((7, y.size))
    while True:
        h = min(h, settings.max_step, t_end - t)
        K[0] = f
        ok = True
        for i in range(1, 6):
            K[i] = fun(y + h * (_A[i] @ K[:i]))
            if not np.all(np.isfinite(K[i])):
                ok = False
                break
        stats.nfev += i
        if ok:
            y_new = y + h * (_B @ K[:6])
            f_new = fun(y_new)
            stats.nfev += 1
            ok = np.all(np.isfinite(f_new))
        if not ok:
            h *= 0.25
            stats.rejected += 1
            continue
        K[6] = f_new
        scale = atol + np.maximum(np.abs(y), np.abs(y_new)) * rtol
        err = np.sqrt(np.sum((h * (_E @ K) / scale) ** 2) / n)
        if err > 1.0:
            h *= max(0.2, 0.9 * err ** (-1 / ORDER))
            stats.rejected += 1
            continue
        stats.steps += 1
        h_next = h * min(10.0, max(0.2, 0.9 * max(err, 1e-10) ** (-1 / ORDER)))
        yield t, h, y_new, _dense(y, h, K.copy()), h_next
        t, y, f, h = t + h, y_new, f_new, h_next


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
    ``settings.method`` is "DOP54" (this module) or the name of a scipy OdeSolver ("RK45",
    "DOP853", "Radau", "LSODA"), whose dense output then carries the same event location: the
    baseline of the benchmarks and the work-precision study.
    Returns a :class:`Stop` with the state there and, if ``record``, the accepted dense samples.
    """
    rtol, atol = settings.rtol, settings.atol
    y, t = np.array(y0, float), float(t0)
    f = fun(y)
    stats.nfev += 1
    if settings.method == "DOP54" and (h is None or not np.isfinite(h) or h <= 0):
        h = _initial_step(fun, y, f, rtol, atol)
        stats.nfev += 1
    starts = [_start_sign(g, y, f) for g in events]
    signs = [sg for sg, _ in starts]
    dirs = [getattr(g, "direction", 0) for g in events]
    for k, (sg, zero) in enumerate(starts):
        if zero and k != just_fired and dirs[k] != 0 and sg == dirs[k]:
            return Stop(t, y, k, "event", h, [], [])
    samples = np.arange(1, settings.n_samples + 1) / settings.n_samples
    ts, ys = ([t], [y.copy()]) if record else ([], [])
    steps = (_dop54_steps(fun, y, f, h, t, t_end, settings, stats) if settings.method == "DOP54"
             else _scipy_steps(fun, y, t, t_end, settings, stats, h))
    for t_old, hs, y_new, interp, h in steps:
        # First crossing of any event within this step.
        hit, s_hit = None, np.inf
        vals_cache = [interp(s) for s in samples]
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
