"""The event-driven solver against closed forms, invariants and limits."""
import math

import numpy as np
import pytest

from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle.system.lubrication import energy, invariants

CASES = [(St, hm, e) for hm in (0.01, 0.05, 0.1) for e in (0.5, 0.9, 1.0) for St in (1.005, 1.5, 3.0)]


@pytest.mark.parametrize("k,hm,e", CASES)
def test_isolated_12_collision_equals_closed_forms(k, hm, e):
    """Large air gap: the 1-2 collision is pairwise; (5.6), (5.10), (5.11) to 1e-8 relative."""
    St = k * float(pw.St_s(hm, e))
    d23 = float(pw.t_s(St, hm, e)) / 2 + 5.0          # (5.12): 1-2 separates before 2-3 touch
    r = simulate(St=St, h_min=hm, e_dry=e, d23=d23, rtol=1e-12, atol=1e-14)
    assert r.first("12", "contact") == pytest.approx(float(pw.t_c(St, hm)), rel=1e-8)
    assert r.first("12", "separate") == pytest.approx(float(pw.t_s(St, hm, e)), rel=1e-8)
    assert r.e12_s == pytest.approx(float(pw.e12(St, hm, e)), rel=1e-8)


def _no_catch_up(St, hm, e, hf23):
    v1s, v2s, _ = pw.sphere_velocities(St, hm, e)
    e23s = float(pw.e23(St, hm, e, hf23)) / float(v2s)
    return v1s < v2s * (1 - e23s) / 2 * (1 - 1e-3)


@pytest.mark.parametrize("St,hm,e,hf23", [(20.0, 0.05, 0.9, 2.0), (30.0, 0.05, 0.9, 3.0),
                                          (15.0, 0.1, 0.9, 1.5), (10.0, 0.05, 0.95, 2.0),
                                          (25.0, 0.02, 0.95, 2.5), (8.0, 0.1, 0.9, 3.0)])
def test_e23_equals_520b_where_sphere1_cannot_catch_up(St, hm, e, hf23):
    assert _no_catch_up(St, hm, e, hf23)
    d23 = float(pw.t_s(St, hm, e)) / 2 + 5.0
    r = simulate(St=St, h_min=hm, e_dry=e, hf23=hf23, d23=d23, rtol=1e-12, atol=1e-14)
    assert r.outcome == "FS"
    assert r.e12_s == pytest.approx(float(pw.e12(St, hm, e)), rel=1e-8)
    assert r.e23 == pytest.approx(float(pw.e23(St, hm, e, hf23)), rel=1e-8)
    # after the 2-3 collision sphere 2 moves at v2_s (1 - e23*) / 2 (momentum), sphere 1 at v1_s
    v1s, v2s, _ = pw.sphere_velocities(St, hm, e)
    assert r.e12 == pytest.approx(float(v2s - r.e23) / 2 - float(v1s), rel=1e-8)


SCENES = [dict(St=4.0, h_min=0.05), dict(St=8.0, h_min=0.05), dict(St=5.0, h_min=0.05, hf23=2.0),
          dict(St=8.0, h_min=0.05, e_dry=0.5, d23=3.0), dict(St=10.0, h_min=0.05, e_dry=0.9, d23=1.0),
          dict(St=3.0, Pg=69.4 / 3, e_dry=0.99, hf23=1534 / 412, h23_0=10 / 412, doublet=True)]


@pytest.mark.parametrize("kw", SCENES)
def test_momentum_invariants_and_energy(kw):
    r = simulate(**kw)
    St, hf23 = kw["St"], kw.get("hf23", 1.0)
    # sphere velocities: v1 - v2 = v12, v2 - v3 = v23, v1 + v2 + v3 = 1 (momentum)
    v3 = (1 - r.v12 - 2 * r.v23) / 3
    v2, v1 = v3 + r.v23, v3 + r.v23 + r.v12
    assert np.allclose(v1 + v2 + v3, 1.0, atol=1e-14)
    E = energy(r.v12, r.v23)
    assert np.all(np.diff(E) <= 1e-9)
    # K1, K2 constant between contacts (samples at contacts are where they jump)
    K1, K2 = invariants(St, r.h12, r.h23, r.v12, r.v23, hf23)
    # (the doublet's glued phase is excluded: its contact force is not a film force)
    start = np.searchsorted(r.t, r.first("12", "contact"), side="right") if kw.get("doublet") else 0
    smooth = np.diff(r.t[start:]) > 0
    for K in (K1[start:], K2[start:]):
        assert np.max(np.abs(np.diff(K))[smooth]) < 1e-7
    assert np.all(r.h12 > 0) and np.all(r.h23 > 0)


def test_dry_cradle_limit():
    """St -> infinity, e_dry = 1: spheres 1 and 2 stop, sphere 3 leaves at the striker's speed."""
    gaps = [1 - simulate(St=St, h_min=0.05, e_dry=1.0).e23 for St in (1e2, 1e4, 1e6)]
    assert gaps[0] > gaps[1] > gaps[2] > 0 and gaps[2] < 1e-5
    r = simulate(St=1e6, h_min=0.05, e_dry=1.0)
    assert r.e12 < 1e-5


@pytest.mark.parametrize("kw", [dict(hf23=1.0), dict(hf23=2.0), dict(d23=1.0), dict(e_dry=0.5, d23=3.0)])
def test_below_St_c_is_full_agglomeration(kw):
    # Contacts can still occur (the 2-3 film makes sphere 2 heavier: up to 4/3 St), but no pair
    # has the energy to leave.
    St = 0.95 * float(pw.St_c(0.05))
    r = simulate(St=St, h_min=0.05, **kw)
    assert r.outcome == "FA" and r.e12 == r.e23 == 0.0


def test_isolated_pair_below_St_c_never_touches():
    """§5.3 (i): the 1-2 pair stalls without contact, then drifts on and strikes sphere 3."""
    r = simulate(St=0.99 * float(pw.St_c(0.05)), h_min=0.05, d23=100.0)
    assert r.outcome == "FA"
    assert r.first("12", "contact") > r.first("23", "touch") > 100.0


def doublet_collision(v12, e_dry):
    """Eq. (6.5a,b): sphere 1 hits the resting 2-3 doublet, two collisions (4.3) in sequence."""
    return ((1.0 + e_dry) ** 2 / 4.0 - e_dry) * v12, -e_dry * (1.0 + e_dry) * v12 / 2.0


def test_doublet_chain_is_eq_65():
    r = simulate(St=3.0, Pg=69.4 / 3, e_dry=0.99, hf23=1534 / 412, h23_0=10 / 412, doublet=True)
    i = int(np.nonzero(np.diff(r.t) == 0)[0][0])
    v12b = r.v12[i]
    a12, a23 = doublet_collision(v12b, 0.99)
    j = i + 1
    while r.t[j + 1] == r.t[i]:
        j += 1
    assert r.v12[j] == pytest.approx(a12, rel=1e-12) and r.v23[j] == pytest.approx(a23, rel=1e-12)


@pytest.mark.parametrize("kw", [dict(St=4.0, h_min=0.05, hf23=2.0), dict(St=2.0, h_min=0.03, hf23=2.0),
                                dict(St=1.5, h_min=0.05, hf23=1.0)])
def test_chatter_ends_in_resting_contact_independent_of_v_rest(kw):
    """e_dry = 1 chatter: the resting-contact threshold changes the number of bounces, not the result."""
    runs = [simulate(v_rest=v, record=False, max_events=20_000, **kw) for v in (1e-3, 1e-4, 1e-5)]
    assert {r.outcome for r in runs} == {"FA"}
    counts = [r.n_contacts for r in runs]
    assert counts[0] <= counts[1] <= counts[2] and counts[2] > 10


def test_undetermined_when_the_limit_comes_first():
    St = float(pw.St_s(0.05, 1.0)) * 1.0001
    r = simulate(St=St, h_min=0.05, hf23=1.0, t_max=3.0)
    assert r.outcome == "undetermined" and math.isnan(r.e12)


def test_three_body_events_match_an_independent_solver():
    """Figure 3, St = 8: scipy's DOP853 with its own events and (4.3) applied by hand."""
    from scipy.integrate import solve_ivp

    St, hm = 8.0, 0.05
    f = lambda h: (1 - h) ** 2 / h if h < 1 else 0.0

    def rhs(t, y):
        a, b = y[2] * f(y[0]), y[3] * f(y[1])
        return [-y[2], -y[3], (-a + b / 2) / St, (-b + a / 2) / St]
    evs = [lambda t, y: y[0] - hm, lambda t, y: y[1] - hm, lambda t, y: y[1] - 1.0]
    for ev, d in zip(evs, (-1, -1, 1)):
        ev.terminal, ev.direction = True, d
    y, t, times = [1.0, 1.0, 1.0, 0.0], 0.0, []
    for _ in range(3):
        s = solve_ivp(rhs, (t, 20), y, method="DOP853", rtol=1e-12, atol=1e-14, events=evs)
        k = next(i for i, te in enumerate(s.t_events) if len(te))
        t, y = s.t_events[k][0], s.y_events[k][0].copy()
        times.append(t)
        if k == 0:
            y[2], y[3] = -y[2], y[3] + y[2]
        elif k == 1:
            y[3], y[2] = -y[3], y[2] + y[3]
    r = simulate(St=St, h_min=hm)
    ours = [r.first("12", "contact"), r.first("23", "contact"), r.first("23", "separate")]
    assert ours == pytest.approx(times, rel=1e-9)
    # After the 2-3 separation the stalling 1-2 film still pulls on sphere 2; the reference's
    # final v23 follows from its own state by the invariants: (K2 + K1/2)/St with Phi23 = 0.
    from stokescradle.system.lubrication import phi_scalar
    K1, K2 = St * y[2] - phi_scalar(y[0], 1.0), St * y[3] + phi_scalar(y[0], 1.0) / 2
    assert r.e23 == pytest.approx(-(K2 + K1 / 2) / St, rel=1e-9)


def test_recorded_trajectory_reaches_t_out_without_gaps():
    """Figure 13 at St = 16: after the 2-3 pair leaves (t 11.6) sphere 1 catches up only after
    t = 20; the free flight in between is sampled, so the plot reaches t_out."""
    r = simulate(St=16.0, h_min=0.05, e_dry=0.5, d23=3.0, t_out=20.0)
    keep = r.t <= 20.0
    assert r.t[keep].max() > 19.9 and np.diff(r.t[keep]).max() <= 0.05
    assert np.all(np.diff(r.t) >= 0)
