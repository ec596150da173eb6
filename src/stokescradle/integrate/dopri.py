"""One Dormand-Prince 5(4) step for a system of any size, as scipy's RK45 takes it.

``dopri_for(fun)`` compiles, for one right-hand side ``fun(args, t, y, out)`` (writes dy/dt at
(t, y) into ``out``; an autonomous system ignores t), ``step(args, t, y, h, K, y_new, tmp)``: the
fifth-order solution at t + h into ``y_new`` and the
seven stages into the rows of ``K`` (row 0 must hold f(y) on entry; row 6 is then f(y_new), first
same as last), which the error estimate (:func:`error_norm`) and the interpolant (:mod:`.dense`)
need; and ``initial_step``, scipy's ``select_initial_step``.  With :func:`grow` and
:func:`shrink`, scipy's step-size controller, a sequence of accepted steps matches scipy's RK45 on
the same problem to round-off.
"""
import math

from ..jit import hot, inline, jit
from .tableau import A, B, C, E, ERROR_EXPONENT, MAX_FACTOR, MIN_FACTOR, SAFETY

#: the rows of A zero-padded to six, and B, as one tuple of rows: stage r combines rows 0..r-1
_ROWS = tuple(tuple(A[r]) + (0.0,) * (6 - len(A[r])) for r in range(1, 6)) + (tuple(B),)


@hot
def finite(y):
    for i in range(y.size):
        if not math.isfinite(y[i]):
            return False
    return True


@inline
def _combine(y, h, a, K, r, out):
    """out = y + h (a_0 K_0 + ... + a_{r-1} K_{r-1})."""
    for i in range(y.size):
        acc = 0.0
        for j in range(r):
            acc += a[j] * K[j, i]
        out[i] = y[i] + h * acc


@hot
def error_norm(K, h, y, y_new, rtol, atol):
    """scipy's RMS norm of the embedded error estimate h K^T E, scaled by atol + rtol max|y|."""
    total = 0.0
    for i in range(y.size):
        e = 0.0
        for j in range(7):
            e += K[j, i] * E[j]
        scale = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        total += (h * e / scale) ** 2
    return math.sqrt(total / y.size)


@hot
def _rms(x, y, rtol, atol):
    """RMS of x scaled by atol + |y| rtol."""
    total = 0.0
    for i in range(x.size):
        total += (x[i] / (atol + abs(y[i]) * rtol)) ** 2
    return math.sqrt(total / x.size)


@jit
def grow(err, rejections):
    """scipy's controller: the factor for the step after an accepted one of error norm err < 1
    (after ``rejections`` > 0 in the same step, the step does not grow)."""
    factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err ** ERROR_EXPONENT)
    return min(1.0, factor) if rejections > 0.0 else factor


@jit
def shrink(err):
    """The factor for retrying a step whose error norm is err >= 1."""
    return max(MIN_FACTOR, SAFETY * err ** ERROR_EXPONENT)


def dopri_for(fun):
    """(step, initial_step) compiled for the right-hand side ``fun``."""

    @hot
    def step(args, t, y, h, K, y_new, tmp):
        for r in range(5):
            _combine(y, h, _ROWS[r], K, r + 1, tmp)
            fun(args, t + C[r + 1] * h, tmp, K[r + 1])
        _combine(y, h, _ROWS[5], K, 6, y_new)
        fun(args, t + h, y_new, K[6])

    @jit
    def initial_step(args, t, y0, f0, interval, max_step, rtol, atol, tmp, f1):
        """scipy's select_initial_step; ``tmp``, ``f1``: scratch of the state's size."""
        if interval == 0.0:
            return 0.0
        d0, d1 = _rms(y0, y0, rtol, atol), _rms(f0, y0, rtol, atol)
        h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
        h0 = min(h0, interval)
        for i in range(y0.size):
            tmp[i] = y0[i] + h0 * f0[i]
        fun(args, t + h0, tmp, f1)
        for i in range(y0.size):
            f1[i] -= f0[i]
        d2 = _rms(f1, y0, rtol, atol) / h0
        if d1 <= 1e-15 and d2 <= 1e-15:
            h1 = max(1e-6, h0 * 1e-3)
        else:
            h1 = (0.01 / max(d1, d2)) ** (-ERROR_EXPONENT)
        return min(100.0 * h0, h1, interval, max_step)

    return step, initial_step
