"""The exact 1-D phase (one pair in its film, Eq. 5.3): against the closed forms of §5.2 to
1e-12, against an independent integration for any invariant K, and its outer pair's entry."""
import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle import layout, runner
from stokescradle.phases import pair, path
from stokescradle.state import CONTACT, FINAL, H, INS, SEPARATE, TOUCH, V, Lim, new_state
from stokescradle.system.coupling import couple, new_coupling
from stokescradle.system.lubrication import f_scalar, phi_scalar

CASES = [(k, hm, e) for hm in (0.005, 0.05, 0.1) for e in (0.5, 0.9, 1.0) for k in (1.001, 1.5, 4.0)]


@pytest.mark.parametrize("k,hm,e", CASES)
def test_isolated_collision_equals_the_closed_forms_to_1e12(k, hm, e):
    """A large air gap makes the 1-2 collision pairwise: (5.6), (5.10), (5.11)."""
    St = k * float(pw.St_s(hm, e))
    r = simulate(St=St, h_min=hm, e_dry=e, d23=1e6, record=False)
    before_23 = [m for t, kind, m in r.phases if kind != "free" and t < r.first("23", "touch")]
    assert set(before_23) == {"quadrature"}
    assert r.first("12", "contact") == pytest.approx(float(pw.t_c(St, hm)), rel=1e-12)
    assert r.first("12", "separate") == pytest.approx(float(pw.t_s(St, hm, e)), rel=1e-12)
    assert r.e12_s == pytest.approx(float(pw.e12(St, hm, e)), rel=1e-12)


class _End:
    """The end of a phase, read the paper's way: t, h0 = h12, v0 = v12, h1, v1."""

    def __init__(self, end):
        self.kind, self.pair = end.kind, end.pair
        k = end.kin
        self.kin = type("Kin", (), dict(t=k.t, h0=k.x[H, 0], h1=k.x[H, 1], v0=k.x[V, 0], v1=k.x[V, 1]))


def _phase(St, hf, h0, v0, h_min=0.05, Pg=None, outer=None):
    """One exact 1-D phase of pair 0 (the 1-2 pair; the 2-3 pair far away, its final speed
    c = v23 + v12/2 zero, unless ``outer`` = (h23, v23, hf23))."""
    h1, v1, hf23 = (1e9, -0.5 * v0, hf) if outer is None else outer
    u = np.array([[v0 + v1, v1, 0.0]])
    arrays = dict(St=np.array([St]), radii=np.ones((1, 3)), masses=np.ones((1, 3)), films=np.array([[1.0, hf23]]),
                  gaps=np.array([[h0, h1]]), velocities=u, h_min=np.array([[h_min, h_min]]),
                  Pg=np.array([np.nan if Pg is None else Pg]), c_e=np.array([np.nan]), e_dry=np.ones((1, 2)),
                  glued=np.zeros((1, 2)), Ca=np.full((1, 2), np.inf))
    St_, pairs, spheres = runner.pack(arrays)
    S = layout.scene(St_[0], pairs[0], spheres[0])
    kin = layout.initial(pairs[0], new_state(2))
    kin.f[INS, 0], kin.f[INS, 1] = 1, 0
    C = new_coupling(2)
    couple(S, kin.f, C)
    end, _ = pair.pair_phase(S, C, kin, Lim(np.inf, True, False, 1e-13), new_state(2), np.empty((0, 5)),
                             np.int64(0))
    return _End(end)


def _ode(St, h0, v0, stop, direction):
    """Independent: scipy's DOP853 on (5.2) with its own events."""
    ev = lambda t, y: y[0] - stop
    ev.terminal, ev.direction = True, direction
    rhs = lambda t, y: [-y[1], -y[1] * f_scalar(y[0], 1.0) / St]
    s = solve_ivp(rhs, (0, 1e4), [h0, v0], method="DOP853", rtol=1e-13, atol=1e-15, events=ev)
    return s.t_events[0][0], s.y_events[0][0][1]


@pytest.mark.parametrize("St,h0,v0", [(3.0, 0.6, 0.8), (10.0, 0.2, 0.2), (2.0, 0.9, 0.8), (50.0, 0.3, 1.5)])
def test_any_invariant_closing_to_contact(St, h0, v0):
    """A pair in mid-film with any speed (K = St v0 - Phi(h0), not the first impact)."""
    K = St * v0 - phi_scalar(h0, 1.0)
    assert K + phi_scalar(0.05, 1.0) > 0                        # it reaches contact
    end = _phase(St, 1.0, h0, v0)
    t_quad = quad(lambda h: St / (K + phi_scalar(h, 1.0)), 0.05, h0, epsabs=0, epsrel=1e-13, limit=200)[0]
    t_ode, v_ode = _ode(St, h0, v0, 0.05, -1)
    assert end.kind == CONTACT and end.kin.h0 == 0.05
    assert end.kin.t == pytest.approx(t_quad, rel=1e-12) and end.kin.t == pytest.approx(t_ode, rel=1e-10)
    assert end.kin.v0 == pytest.approx((K + phi_scalar(0.05, 1.0)) / St, rel=1e-14)
    assert end.kin.v0 == pytest.approx(v_ode, rel=1e-10)


@pytest.mark.parametrize("St,h0,v0", [(3.0, 0.3, -0.5), (8.0, 0.05, -0.9)])
def test_any_invariant_opening_to_separation(St, h0, v0):
    K = St * v0 - phi_scalar(h0, 1.0)
    assert K < 0                                                # it leaves its film
    end = _phase(St, 1.0, h0, v0)
    t_ode, v_ode = _ode(St, h0, v0, 1.0, 1)
    assert end.kind == SEPARATE and end.kin.h0 == 1.0
    assert end.kin.v0 == K / St and end.kin.v0 == pytest.approx(v_ode, rel=1e-10)
    assert end.kin.t == pytest.approx(t_ode, rel=1e-10)


def test_stall_is_final_with_the_rest_gap_of_the_invariant():
    St, h0, v0 = 2.0, 0.5, 0.1
    K = St * v0 - phi_scalar(h0, 1.0)
    assert K + phi_scalar(0.05, 1.0) < 0                        # it stalls before contact
    end = _phase(St, 1.0, h0, v0)
    assert end.kind == FINAL and end.kin.v0 == 0.0
    assert K + phi_scalar(end.kin.h0, 1.0) == pytest.approx(0.0, abs=1e-14)
    # and the time to come within 1e-6 of the rest gap is the log-singular quadrature
    L = path.line(path.Crit(0.05, 0.0, 0.0), St, K, 1.0, h0, v0)
    h = L.h_star + 1e-6
    t_ode = _ode(St, h0, v0, h, -1)[0]
    assert path.time_to(L, h) == pytest.approx(t_ode, rel=1e-9)


@pytest.mark.parametrize("St,Pg", [(2.0, 30.0), (5.0, 69.4 / 5.0), (8.0, 2.0), (1.2, 150.0)])
def test_glass_contact_gap_equals_the_two_sphere_closed_form(St, Pg):
    """Figure 16's v(h) / h**2 = Pg from (5.4), found by concavity (no scan)."""
    end = _phase(St, 1.0, 1.0, 1.0, h_min=0.0, Pg=Pg)
    hc = float(pw.glass_contact_gap(St, Pg))
    if math.isnan(hc):
        assert end.kind == FINAL
    else:
        assert end.kind == CONTACT and end.kin.h0 == pytest.approx(hc, rel=1e-13)
        assert end.kin.v0 == pytest.approx(Pg * hc * hc, rel=1e-12)


def test_outer_pair_returns_after_it_left():
    """Regression: the 2-3 pair leaves its film while the 1-2 pair, still in its film, closes and
    drags sphere 2 back; the 2-3 films touch again 55.7 time units later (figure 14's scene at
    St = 5.18, d23 = 3: FS/FA, as the 4-D system has it, tests/test_reduced.py)."""
    r = simulate(St=5.18, h_min=0.05, e_dry=0.9, d23=3.0, record=False)
    t_sep = r.first("23", "separate")
    retouch = [t for t, p, k in r.events if p == "23" and k == "touch" and t > t_sep]
    assert r.outcome == "FS/FA" and retouch and retouch[0] == pytest.approx(128.74, abs=0.01)


@pytest.mark.parametrize("h1,v1", [(1.0, -0.05), (1.3, 0.2), (2.0, 0.6), (1.0, 0.0), (5.0, 0.01)])
def test_outer_entry_time_against_an_integration(h1, v1):
    """The 2-3 pair outside its film while the 1-2 pair closes: the entry time from the root of
    c T(h) - (h0 - h)/2 = D against the 4-D motion integrated (sphere 3 free, 1-2 in film)."""
    St, h0, v0 = 4.0, 0.8, 0.3
    end = _phase(St, 1.0, h0, v0, outer=(h1, v1, 1.0))

    def rhs(t, y):
        a = y[2] * f_scalar(y[0], 1.0)
        return [-y[2], -y[3], -a / St, 0.5 * a / St]
    hit = lambda t, y: y[1] - 1.0
    hit.terminal, hit.direction = True, -1
    contact = lambda t, y: y[0] - 0.05
    contact.terminal, contact.direction = True, -1
    s = solve_ivp(rhs, (0, 1e4), [h0, h1, v0, v1], method="DOP853", rtol=1e-13, atol=1e-15,
                  events=[hit, contact])
    if len(s.t_events[0]):
        assert end.kind == TOUCH and end.pair == 1 and end.kin.h1 == 1.0
        assert end.kin.t == pytest.approx(s.t_events[0][0], rel=1e-10)
        assert end.kin.h0 == pytest.approx(s.y_events[0][0][0], rel=1e-10)
    else:
        assert end.kind == CONTACT and end.kin.t == pytest.approx(s.t_events[1][0], rel=1e-10)
