"""Closed forms of §5.2 against direct quadrature of their defining ODE and against the paper."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stokescradle import pairwise as pw
from stokescradle.system.lubrication import approach_integral, film_integral, force_factor


def test_film_integral_is_the_antiderivative_of_the_force():
    h, dh = np.linspace(0.01, 1.9, 400), 1e-6
    for hf in (1.0, 2.0):
        d = (film_integral(h + dh, hf) - film_integral(h - dh, hf)) / (2 * dh)
        assert np.allclose(d, force_factor(h, hf), rtol=1e-7, atol=1e-8)
    assert film_integral(1.5, 1.0) == 0.0 and approach_integral(1.0) == 0.0


def test_quoted_critical_numbers_sec52():
    assert round(float(pw.St_s(0.05, 0.5)), 2) == 4.78
    assert round(float(pw.St_s(0.05, 0.9)), 2) == 3.37
    lo, hi = pw.window(0.05, 0.9)
    assert round(float(lo), 2) == 5.14 and round(float(hi), 2) == 5.35


def test_St_s_star_equals_St_s_for_equal_films_and_eq_518():
    for e in (0.5, 0.9, 1.0):
        assert pw.St_s_star(0.05, e, 1.0) == pytest.approx(pw.St_s(0.05, e), rel=1e-15)
        St = pw.St_s(0.05, e) * (2 + e) / (1 + e)       # (5.18): St* = St_s* exactly here
        assert pw.St_star(St, 0.05, e) == pytest.approx(pw.St_s_star(0.05, e), rel=1e-12)


def test_e23_special_case_520c():
    St = np.linspace(8, 30, 7)
    for e in (0.5, 0.9):
        sts = pw.St_s(0.05, e)
        c = e / 2 * (1 + e * (1 - sts / St) - 2 * sts / St)
        assert np.allclose(pw.e23(St, 0.05, e), c, rtol=1e-13)


def _ode_collision(St, h_min, e):
    """Independent reference: scipy's DOP853 on (5.2), with its own event location."""
    rhs = lambda t, y: [-y[1], -y[1] * (1 - y[0]) ** 2 / y[0] / St]
    hit = lambda t, y: y[0] - h_min
    hit.terminal, hit.direction = True, -1
    a = solve_ivp(rhs, (0, 1e3), [1.0, 1.0], method="DOP853", rtol=1e-13, atol=1e-14, events=hit)
    tc = a.t_events[0][0]
    sep = lambda t, y: y[0] - 1.0
    sep.terminal, sep.direction = True, 1
    b = solve_ivp(rhs, (tc, 1e5), [h_min, -e * a.y_events[0][0][1]], method="DOP853", rtol=1e-13,
                  atol=1e-14, events=sep)
    return tc, b.t_events[0][0], -b.y_events[0][0][1]


@pytest.mark.parametrize("St,h_min,e", [(6.0, 0.05, 1.0), (5.0, 0.05, 0.9), (12.0, 0.01, 0.7),
                                        (3.3, 0.1, 1.0)])
def test_tc_ts_e12_against_an_independent_ode_solution(St, h_min, e):
    tc, ts, e12 = _ode_collision(St, h_min, e)
    assert pw.t_c(St, h_min) == pytest.approx(tc, rel=1e-9)
    assert pw.t_s(St, h_min, e) == pytest.approx(ts, rel=1e-9)
    assert pw.e12(St, h_min, e) == pytest.approx(e12, rel=1e-9)


def test_separation_time_singularity_is_two_thirds_power():
    """§5.2 says t_s = O(1/(St - St_s)); the integrand of (5.10) gives (St - St_s)**(-2/3)."""
    sts = float(pw.St_s(0.05, 1.0))
    d = np.array([1e-4, 1e-5, 1e-6])
    ts = pw.t_s(sts * (1 + d), 0.05, 1.0)
    slope = np.polyfit(np.log(d), np.log(ts), 1)[0]
    assert slope == pytest.approx(-2 / 3, abs=0.02)


def test_branch_curves_quoted_for_figure13():
    sts = float(pw.St_s(0.05, 0.5))
    from scipy.optimize import brentq
    b1 = brentq(lambda x: pw.branch_separated(x * sts, 0.05, 0.5) - 3.0, 1.01, 3.0)
    hi = 0.999 * float(pw.catch_up_St(0.05, 0.5)) / sts
    b2 = brentq(lambda x: pw.branch_catch_up(x * sts, 0.05, 0.5) - 3.0, 1.7, hi)
    assert round(b1, 2) == 1.50 and round(b2, 2) == 2.27


def test_glass_criterion_two_sphere_St_s_of_figure16():
    from stokescradle import PRESETS
    for name, quoted in (("fig16-chrome", 1.7), ("fig16-stainless", 1.5)):
        ph = PRESETS[name]
        st, hc = pw.glass_St_s(ph.Pg_ref, ph.e_dry)
        assert round(float(st), 1) == quoted
        # at St_s the fixed-gap theory with h_min = h_c gives the same St_s (figure 16, dashed)
        assert pw.St_s(hc, ph.e_dry) == pytest.approx(st, rel=1e-10)
        assert pw.glass_e12(st * 1.000001, ph.Pg_ref / (st * 1.000001), ph.e_dry) > 0
        assert pw.glass_e12(st * 0.999999, ph.Pg_ref / (st * 0.999999), ph.e_dry) == 0
