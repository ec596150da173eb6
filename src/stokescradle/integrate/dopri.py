"""One Dormand-Prince 5(4) step for an autonomous system of two components, as scipy's RK45 takes it.

``dopri_for(fun)`` compiles, for one right-hand side ``fun(args, y) -> dy/dt`` of a 2-tuple,
``step(args, y, f0, h)``, which returns the fifth-order solution, the derivative there (first same
as last) and the seven stages that the error estimate (:func:`error_norm`) and the interpolant
(:mod:`.dense`) need, and ``initial_step``, scipy's ``select_initial_step``.  With
:func:`grow` and :func:`shrink`, scipy's step-size controller, a sequence of accepted steps matches scipy's
RK45 on the same problem to round-off.
"""
import math

from ..jit import jit
from .tableau import A, B, E, ERROR_EXPONENT, MAX_FACTOR, MIN_FACTOR, SAFETY

_Z = (0.0, 0.0)
_A1, _A2, _A3, _A4, _A5 = (A[i] + (0.0,) for i in range(1, 6))     # rows zero-padded to six


@jit
def _comb(y, h, a, k0, k1, k2, k3, k4, k5):
    """y + h (a0 k0 + ... + a5 k5) for 2-tuples."""
    return (y[0] + h * (a[0] * k0[0] + a[1] * k1[0] + a[2] * k2[0] + a[3] * k3[0] + a[4] * k4[0] + a[5] * k5[0]),
            y[1] + h * (a[0] * k0[1] + a[1] * k1[1] + a[2] * k2[1] + a[3] * k3[1] + a[4] * k4[1] + a[5] * k5[1]))


@jit
def finite(y):
    return math.isfinite(y[0]) and math.isfinite(y[1])


@jit
def _rms(x0, x1, s0, s1):
    return math.sqrt(((x0 / s0) ** 2 + (x1 / s1) ** 2) / 2.0)


@jit
def error_norm(K, h, y, y_new, rtol, atol):
    """scipy's RMS norm of the embedded error estimate h K^T E, scaled by atol + rtol max|y|."""
    e0, e1 = 0.0, 0.0
    for j in range(7):
        e0 += K[j][0] * E[j]
        e1 += K[j][1] * E[j]
    s0 = atol + max(abs(y[0]), abs(y_new[0])) * rtol
    s1 = atol + max(abs(y[1]), abs(y_new[1])) * rtol
    return _rms(h * e0, h * e1, s0, s1)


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

    @jit
    def step(args, y, f0, h):
        k1 = fun(args, _comb(y, h, _A1, f0, _Z, _Z, _Z, _Z, _Z))
        k2 = fun(args, _comb(y, h, _A2, f0, k1, _Z, _Z, _Z, _Z))
        k3 = fun(args, _comb(y, h, _A3, f0, k1, k2, _Z, _Z, _Z))
        k4 = fun(args, _comb(y, h, _A4, f0, k1, k2, k3, _Z, _Z))
        k5 = fun(args, _comb(y, h, _A5, f0, k1, k2, k3, k4, _Z))
        y_new = _comb(y, h, B, f0, k1, k2, k3, k4, k5)
        f_new = fun(args, y_new)
        return y_new, f_new, (f0, k1, k2, k3, k4, k5, f_new)

    @jit
    def initial_step(args, y0, f0, interval, max_step, rtol, atol):
        if interval == 0.0:
            return 0.0
        s0, s1 = atol + abs(y0[0]) * rtol, atol + abs(y0[1]) * rtol
        d0, d1 = _rms(y0[0], y0[1], s0, s1), _rms(f0[0], f0[1], s0, s1)
        h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
        h0 = min(h0, interval)
        f1 = fun(args, (y0[0] + h0 * f0[0], y0[1] + h0 * f0[1]))
        d2 = _rms(f1[0] - f0[0], f1[1] - f0[1], s0, s1) / h0
        if d1 <= 1e-15 and d2 <= 1e-15:
            h1 = max(1e-6, h0 * 1e-3)
        else:
            h1 = (0.01 / max(d1, d2)) ** (-ERROR_EXPONENT)
        return min(100.0 * h0, h1, interval, max_step)

    return step, initial_step
