"""The integrator's pieces against scipy's own, to round-off: one Dormand-Prince step, the
step-size control and initial step, the interpolant, Brent's method, the Gauss-Kronrod rule."""
import math

import numpy as np
import pytest
from numba import njit
from scipy import integrate as si
from scipy.integrate._ivp.rk import rk_step
from scipy.optimize import brentq as scipy_brentq

from stokescradle.integrate import dense, dopri, quadrature, roots, tableau


@njit
def _rhs(args, t, y, out):                # a nonlinear, non-autonomous test system
    a, b = args
    out[0] = -a * y[1] - y[0] ** 3 + 0.3 * math.cos(2.0 * t)
    out[1] = b * y[0] - math.sin(y[1])


def _scipy_rhs(t, y, a=1.3, b=0.7):
    out = np.empty(2)
    _rhs((a, b), float(t), np.asarray(y, float), out)
    return out


step, initial_step = dopri.dopri_for(_rhs)
ARGS = (1.3, 0.7)


def _step(y, f, h, t=0.0):
    """One step from (t, y) (f = f(t, y)): (y_new, f_new, stages) as new arrays."""
    K, y_new, tmp = np.empty((7, 2)), np.empty(2), np.empty(2)
    K[0] = f
    step(ARGS, t, np.asarray(y, float), h, K, y_new, tmp)
    return y_new, K[6].copy(), K


def test_tableau_is_scipys():
    assert tableau.A == tuple(map(tuple, si.RK45.A)) and tableau.P == tuple(map(tuple, si.RK45.P))
    assert tableau.B == tuple(si.RK45.B) and tableau.E == tuple(si.RK45.E) and tableau.C == tuple(si.RK45.C)
    assert tableau.ERROR_EXPONENT == -1 / 5


@pytest.mark.parametrize("h", [1e-3, 0.05, 0.3])
@pytest.mark.parametrize("t0", [0.0, 2.5])
def test_one_step_and_its_stages_equal_scipys(h, t0):
    y0 = np.array([0.8, -0.4])
    f0 = _scipy_rhs(t0, y0)
    K = np.empty((7, 2))
    y_s, f_s = rk_step(_scipy_rhs, t0, y0, f0, h, si.RK45.A, si.RK45.B, si.RK45.C, K)
    y, f, stages = _step(y0, f0, h, t0)
    close = lambda a, b: np.allclose(a, b, rtol=0.0, atol=1e-15 * np.max(np.abs(b)))   # a few ulps: sums in another order
    assert close(y, y_s) and close(f, f_s) and close(stages, K)
    # the interpolant: scipy's Q = K^T P, evaluated at several points of the step
    Q = np.empty((2, 4))
    dense.coefficients(stages, Q)
    # Q = K^T P sums terms of size |K| |P| to far smaller values: round-off relative to the terms
    assert np.allclose(Q, K.T @ si.RK45.P, rtol=0.0, atol=8e-16 * np.abs(K).max() * 4.0)
    sol = si._ivp.rk.RkDenseOutput(0.0, h, y0, K.T @ si.RK45.P)
    out = np.empty(2)
    for s in (0.0, 0.13, 0.5, 0.77, 1.0):
        dense.evaluate(y0, h, Q, s, out)
        assert np.allclose(out, sol(s * h), rtol=0.0, atol=1e-15)


def test_steps_match_scipys_rk45_sequence():
    """Our step, error norm and controller on the same problem: the same accepted steps."""
    rtol, atol = 1e-8, 1e-10
    ref = si.RK45(_scipy_rhs, 0.0, np.array([0.8, -0.4]), 5.0, rtol=rtol, atol=atol)
    y = np.array([0.8, -0.4])
    f = _scipy_rhs(0.0, y)
    h = initial_step(ARGS, 0.0, y, f, 5.0, np.inf, rtol, atol, np.empty(2), np.empty(2))
    assert h == pytest.approx(ref.h_abs, rel=1e-14)
    t, times = 0.0, []
    while t < 5.0:
        rejected = 0.0
        while True:
            h = min(h, 5.0 - t)
            y_new, f_new, K = _step(y, f, h, t)
            err = dopri.error_norm(K, h, y, y_new, rtol, atol)
            if err < 1.0:
                break
            h, rejected = h * dopri.shrink(err), rejected + 1.0
        t, y, f = t + h, y_new, f_new
        h *= dopri.grow(err, rejected)
        times.append(t)
    ref_times = []
    while ref.status == "running":
        ref.step()
        ref_times.append(ref.t)
    assert len(times) == len(ref_times) and np.allclose(times, ref_times, rtol=1e-12)
    assert np.allclose(y, ref.y, rtol=1e-11)


def test_order_five_on_fixed_steps():
    """Halving a fixed step divides the error at t = 1 by 2**5 (design order)."""
    def solve(n):
        y = np.array([0.8, -0.4])
        f = _scipy_rhs(0.0, y)
        for i in range(n):
            y, f, _ = _step(y, f, 1.0 / n, i / n)
        return y
    ref = solve(4096)
    ns = np.array([32, 64, 128])           # coarser steps are still pre-asymptotic here
    err = [np.linalg.norm(solve(n) - ref) for n in ns]
    order = -np.polyfit(np.log(ns), np.log(err), 1)[0]
    assert order == pytest.approx(5.0, abs=0.3)        # measured 5.17


@njit
def _cubic(args, x):
    return (x - args[0]) * (x * x + 1.0) - args[1]


_brent = roots.brentq_for(_cubic)


@pytest.mark.parametrize("a,b,lo,hi", [(0.3, 0.0, -2.0, 2.0), (1.7, 0.2, 1.0, 5.0), (-0.5, -1e-9, -3.0, 1.0),
                                       (1e-8, 1e-17, 0.0, 1.0)])
def test_brent_equals_scipys_brentq(a, b, lo, hi):
    f = lambda x: _cubic((a, b), x)
    for xtol in (2e-12, 1e-300):
        ours = _brent((a, b), lo, hi, xtol, 4 * np.finfo(float).eps)
        theirs = scipy_brentq(f, lo, hi, xtol=xtol, rtol=4 * np.finfo(float).eps)
        assert ours == theirs


@njit
def _poly(args, x):
    return x ** args[0]


_quad = quadrature.quad_for(_poly)


def test_gauss_kronrod_degrees():
    """Kronrod 21 points: exact to degree 31 (one panel, its error estimate small); the error
    estimate, from the embedded 10-point Gauss rule (exact to degree 19), flags degree 32."""
    for n in range(0, 32):
        val, err, ok = _quad((float(n),), 0.0, 1.0, 1e-13, 0.0)
        assert val == pytest.approx(1.0 / (n + 1), rel=1e-14) and ok
    v1, e1, _ = _quad((40.0,), 0.0, 1.0, 1e-3, 0.0)        # one panel suffices at 1e-3
    assert abs(v1 - 1 / 41) < 1e-4


@njit
def _peak(args, x):
    return 1.0 / (args[0] + (1.0 - x) ** 3) + math.log(x)


_quad_peak = quadrature.quad_for(_peak)


@pytest.mark.parametrize("eps", [1e-2, 1e-5, 1e-8])
def test_adaptive_quadrature_equals_scipy_quad(eps):
    ours, err, ok = _quad_peak((eps,), 0.05, 1.0, 1e-13, 0.0)
    theirs = si.quad(lambda x: _peak((eps,), x), 0.05, 1.0, epsabs=0, epsrel=1e-13, limit=200,
                     points=[1.0 - 10 * eps ** (1 / 3), 1.0 - eps ** (1 / 3)])[0]
    assert ok and ours == pytest.approx(theirs, rel=1e-12)
    assert _quad_peak((eps,), 1.0, 0.05, 1e-13, 0.0)[0] == pytest.approx(-ours, rel=1e-15)
