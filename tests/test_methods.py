"""Where the numerical methods fail, and that this project's integrator does not."""
import numpy as np
import pytest

from stokescradle import Collision, simulate
from stokescradle import pairwise as pw
from stokescradle.rk2 import simulate_rk2

GRID = [dict(St=St, h_min=hm, e_dry=e, hf23=hf, d23=d)
        for St in (3.0, 4.8, 6.5, 12.0) for hm in (0.01, 0.05) for e in (0.9, 1.0)
        for hf in (1.0, 2.0) for d in (0.0, 1.5)]


@pytest.mark.parametrize("kw", GRID[::3])
def test_never_misses_a_contact_and_never_reaches_zero_gap(kw):
    r = simulate(**kw)
    assert r.outcome != "undetermined"
    assert np.all(r.h12 >= kw["h_min"] * (1 - 1e-9)) and np.all(r.h23 >= kw["h_min"] * (1 - 1e-9))


@pytest.mark.parametrize("e", [0.5, 0.9, 1.0])
@pytest.mark.parametrize("side", [-1, 1])
def test_classifies_within_1e3_of_St_s(e, side):
    St = float(pw.St_s(0.05, e)) * (1 + side * 1e-3)
    r = simulate(St=St, h_min=0.05, e_dry=e, d23=1e9, t_max=1e5)
    assert (r.e12_s == r.e12_s) == (side > 0)          # separates iff above St_s


@pytest.mark.parametrize("crit,below,above,hf23",
                         [(4.755398, "FA", "NC", 1.0), (4.783442, "FA", "RNC", 2.0), (6.071618, "RNC", "FS", 2.0)])
@pytest.mark.parametrize("side", [-1, 1])
def test_classifies_within_1e3_of_the_simultaneous_critical_numbers(crit, below, above, hf23, side):
    r = simulate(St=crit * (1 + side * 1e-3), h_min=0.05, e_dry=1.0, hf23=hf23)
    assert r.outcome == (above if side > 0 else below)


@pytest.mark.parametrize("h_min", [0.005, 0.001])
def test_small_gaps_stay_accurate(h_min):
    """The force grows like 1/h: the step control must cope (closed forms to 1e-8)."""
    St = 1.5 * float(pw.St_s(h_min, 0.9))
    r = simulate(St=St, h_min=h_min, e_dry=0.9, d23=float(pw.t_s(St, h_min, 0.9)) / 2 + 5, rtol=1e-12, atol=1e-14)
    assert r.first("12", "contact") == pytest.approx(float(pw.t_c(St, h_min)), rel=1e-8)
    assert r.e12_s == pytest.approx(float(pw.e12(St, h_min, 0.9)), rel=1e-8)
    assert r.h12.min() >= h_min * (1 - 1e-12)


def test_coarse_rk2_fails_on_a_named_case():
    """Figure 6's scene at St = 6.5 (hf23 = 2) is FS; the paper's RK2 at dt = 0.01 calls it RNC."""
    kw = dict(St=6.5, h_min=0.05, e_dry=1.0, hf23=2.0)
    assert simulate(**kw).outcome == "FS"
    assert simulate_rk2(Collision(**kw), dt=0.01, T=40.0).outcome == "RNC"


def _smooth_phase_error_ratio(run, dts):
    """|y(dt) - y(dt/2)| / |y(dt/2) - y(dt/4)| on an approach without events: 2**order."""
    ys = [np.array(run(dt)) for dt in dts]
    return np.linalg.norm(ys[0] - ys[1]) / np.linalg.norm(ys[1] - ys[2])


@pytest.mark.parametrize("scheme,order", [("midpoint", 2), ("rk4", 4)])
def test_fixed_step_methods_converge_at_their_order(scheme, order):
    c = Collision(St=6.0, h_min=0.05, e_dry=1.0)        # t <= 0.5: both films, no contact yet
    ratio = _smooth_phase_error_ratio(lambda dt: simulate_rk2(c, dt=dt, T=0.5, scheme=scheme).state,
                                      (0.05, 0.025, 0.0125))
    assert np.log2(ratio) == pytest.approx(order, abs=0.1)      # measured 1.97 and 4.00
