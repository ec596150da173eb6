"""Capillary bridges (§6.1) in the core, against independent truth: the limit Ca -> inf (the
paper), a constant pull without lubrication in closed form, the sphere-by-sphere reference with
the same pull (tests/reference_chain.py), momentum, mirror symmetry, energy along the recorded
histories, and the refusals."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from reference_chain import collide
from stokescradle import layout, pairwise, runner, simulate, simulate_chain, simulate_many
from stokescradle.params import Chain, Settings
from stokescradle.system.geometry import pairs as pair_geometry
from stokescradle.system.lubrication import force_factor


@pytest.mark.parametrize("St, d23, hf23", [(8.0, 0.0, 1.0), (5.0, 1.0, 1.0), (12.0, 0.0, 2.0), (3.0, 0.0, 1.0)])
def test_a_weak_bridge_gives_the_paper(St, d23, hf23):
    """Ca = 1e8: outcome and e within 1e-6 of Ca = inf (the pull is 1e-8 of the force scale)."""
    a = simulate(St, h_min=0.05, e_dry=0.9, d23=d23, hf23=hf23)
    b = simulate(St, h_min=0.05, e_dry=0.9, d23=d23, hf23=hf23, Ca=1e8)
    assert b.reason == "certified" and b.outcome == a.outcome
    assert abs(b.e12 - a.e12) < 1e-6 and abs(b.e23 - a.e23) < 1e-6


def test_ca_inf_is_the_paper_bit_for_bit():
    a = simulate_many([3.0, 6.0, 9.0], h_min=0.05, e_dry=0.9, d23=0.5)
    b = simulate_many([3.0, 6.0, 9.0], h_min=0.05, e_dry=0.9, d23=0.5, Ca=math.inf)
    assert a.equals(b)


def _no_film_run(St, Ca, e_dry, h_min=0.05, v0=1.0):
    """An equal pair whose film exerts no force (alpha = 0 in the machine's rows), only its bridge."""
    c = Chain(St=St, N=2, h_min=h_min, e_dry=e_dry, Ca=Ca, velocities=(v0, 0.0))
    St_, pairs, spheres = runner.pack(runner.chain_arrays([c]))
    pairs[:, layout.ALPHA, :] = 0.0
    out, ev, tr, ph = runner.run_one((St_, pairs, spheres), Settings(rtol=1e-12, atol=1e-14))
    return out, ev, tr


@pytest.mark.parametrize("St, Ca, e_dry", [(2.0, 4.0, 0.9), (10.0, 1.0, 0.6), (0.5, 30.0, 1.0)])
def test_a_pull_without_film_force_against_its_closed_form(St, Ca, e_dry):
    """St dv/dt = 1/Ca: contact at T1 = St (v_i - v0) Ca, v_i = sqrt(v0^2 + 2 D / (St Ca)) over
    D = 1 - h_min; the rebound at e v_i leaves the film with sqrt(e^2 v_i^2 - 2 D / (St Ca)) at
    T1 + St Ca (e v_i - v_out), or, if e^2 v_i^2 <= 2 D / (St Ca), never (held: e = 0)."""
    h_min, v0 = 0.05, 1.0
    D, c = 1.0 - h_min, 1.0 / Ca
    v_i = math.sqrt(v0 ** 2 + 2 * c * D / St)
    T1 = St * (v_i - v0) / c
    out, ev, tr = _no_film_run(St, Ca, e_dry, h_min, v0)
    assert out["status"][0] == 0
    contact = [t for t, p, k in ev if k == 2]
    assert contact[0] == pytest.approx(T1, rel=1e-12)
    escape = (e_dry * v_i) ** 2 - 2 * c * D / St
    if escape > 0:
        v_out = math.sqrt(escape)
        leave = [t for t, p, k in ev if k == 1]
        assert leave[-1] == pytest.approx(T1 + St * (e_dry * v_i - v_out) / c, rel=1e-11)
        assert -out["v"][0, 0] == pytest.approx(v_out, rel=1e-11)
        assert out["ins"][0, 0] == 0.0
    else:
        assert out["ins"][0, 0] == 1.0 and out["v"][0, 0] == 0.0 and out["glued"][0, 0] == 1.0


def test_the_closed_form_cases_cover_both_ends():
    """The cases above: (2, 4, 0.9) escapes, (1, 1, 0.6) is held."""
    for St, Ca, e, escapes in ((2.0, 4.0, 0.9, True), (1.0, 1.0, 0.6, False)):
        v_i2 = 1.0 + 2 * 0.95 / (St * Ca)
        assert (e * e * v_i2 - 2 * 0.95 / (St * Ca) > 0) == escapes


CASES = [  # (St, radii, masses, films, gaps, velocities, Ca)
    (6.0, (1, 1), (1, 1), (1,), (1,), (1, 0), 4.0),
    (20.0, (1, 0.5), (1, 0.125), (1,), (1,), (1, 0), 2.0),
    (15.0, (1, np.inf), (1, np.inf), (1,), (1,), (1, 0), 10.0),
    (60.0, (1.5, 1, 0.7), (3.375, 1, 0.343), (1, 0.8), (1, 2.0), (1, 0, -0.3), (8.0, 20.0)),
]


@pytest.mark.parametrize("case", CASES)
def test_chains_with_bridges_equal_the_sphere_by_sphere_reference(case):
    """Scenes whose pairs all end apart (no bridge holds): final velocities to 1e-7 of an
    independent DOP853 integration of every sphere, momentum conserved to 1e-12."""
    St, R, M, hf, gaps, u, Ca = case
    r = simulate_chain(St, radii=R, masses=M, films=hf, gaps=gaps, velocities=u, h_min=0.05, e_dry=0.9, Ca=Ca)
    assert r.reason == "certified" and all(len(g) == 1 for g in r.partition)
    ref, contacts, _ = collide(St, R, M, hf, gaps, u, 0.05, 0.9, T=5e3, Ca=Ca)
    wall = math.isinf(M[-1])
    k = len(R) - 1 if wall else len(R)
    assert np.allclose(r.velocities[:k], ref[:k], rtol=0, atol=1e-7)
    finite = np.asarray(M[:k], float)
    assert abs(finite @ np.asarray(r.velocities[:k]) - finite @ np.asarray(u[:k], float)) < 1e-12 or wall


def test_a_bridge_lowers_e_and_can_hold_what_would_separate():
    """At St 6 an equal pair separates without bridges; Ca = 4 lowers its e, Ca = 0.5 holds it."""
    dry = simulate_chain(6.0, N=2, h_min=0.05, e_dry=0.9)
    weak = simulate_chain(6.0, N=2, h_min=0.05, e_dry=0.9, Ca=4.0)
    held = simulate_chain(6.0, N=2, h_min=0.05, e_dry=0.9, Ca=0.5)
    assert dry.e[0] == pytest.approx(pairwise.e12(6.0, 0.05, 0.9), rel=1e-9)
    assert 0 < weak.e[0] < dry.e[0]
    assert held.reason == "certified" and held.partition == ((1, 2),) and held.e[0] == 0.0
    # the held pair's spheres end at the centre of mass's speed, 1/2
    assert held.velocities == pytest.approx((0.5, 0.5), abs=1e-15)


def test_reversing_a_chain_with_bridges_mirrors_it():
    """The chain seen from its other end: spheres and speeds reversed, St and Ca on the new first
    pair's reduced mass and radius (Ca_p = 3 mu a_12 V / (sigma_p h0): a_12 changes)."""
    R, M, Ca = np.array([1.0, 0.8, 1.3]), np.array([1.0, 0.6, 2.0]), np.array([3.0, 12.0])
    kw = dict(gaps=(1, 1.5), h_min=0.05, e_dry=0.8)
    a = simulate_chain(25.0, radii=R, masses=M, velocities=(1, 0, -0.5), Ca=Ca, **kw)
    g, gr = pair_geometry(R, M), pair_geometry(R[::-1], M[::-1])
    St = 25.0 * (gr["m"][0] / g["m"][0]) * (g["a"][0] / gr["a"][0]) ** 2
    b = simulate_chain(St, radii=R[::-1] / R[-1], masses=M[::-1] / M[-1], velocities=(0.5, 0, -1),
                       Ca=Ca[::-1] * gr["a"][0] / g["a"][0], gaps=(1.5, 1), h_min=0.05, e_dry=0.8)
    assert a.reason == b.reason == "certified"
    assert np.allclose(a.e, b.e[::-1], rtol=1e-9, atol=1e-12)
    assert np.allclose(a.velocities, -np.array(b.velocities[::-1]), rtol=1e-9, atol=1e-12)
    assert b.partition == tuple(sorted(tuple(sorted(4 - i for i in grp)) for grp in a.partition))


def _reference_step(St, alpha, w, hf, cap, t0, h0, u0, t1):
    """Integrate the spheres of an equal-film chain from (t0, gaps h0, sphere speeds u0) to t1 with
    the dissipation sum alpha f v^2 as an extra component (no contact may happen in between)."""
    N = len(w)
    inv_m = np.asarray(w, float)

    def rhs(t, y):
        h, u = y[:N - 1], y[N - 1:2 * N - 1]
        v = u[:-1] - u[1:]
        F = alpha * force_factor(h, hf) * v - np.where(h < hf, cap, 0.0)
        net = np.concatenate([[0.0], F]) - np.concatenate([F, [0.0]])
        return np.concatenate([-v, inv_m * net / St, [np.sum(alpha * force_factor(h, hf) * v * v)]])

    y0 = np.concatenate([h0, u0, [0.0]])
    s = solve_ivp(rhs, (t0, t1), y0, method="DOP853", rtol=1e-13, atol=1e-15)
    return s.y[:N - 1, -1], s.y[N - 1:2 * N - 1, -1], s.y[-1, -1]


def test_recorded_histories_solve_the_equations_and_balance_energy():
    """Three equal spheres at St 8, Ca 4: from each recorded state to the next inside one phase,
    the full equations of motion give the next recorded gaps to 1e-9, and the relative kinetic
    energy plus the bridges' potential falls by exactly the film's dissipation (to 1e-9)."""
    St, Ca = 8.0, 4.0
    r = simulate(St, h_min=0.05, e_dry=0.9, Ca=Ca)
    w, alpha, hf, cap = np.full(3, 0.5), np.ones(2), np.ones(2), np.full(2, 1.0 / Ca)   # w = m_12 / M
    events = np.array([t for t, _, _ in r.events])
    checked = 0
    for i in range(len(r.t) - 1):
        t0, t1 = r.t[i], r.t[i + 1]
        if not t1 > t0 or np.any((events > t0 - 1e-12) & (events < t1 + 1e-12)):
            continue
        if np.all(r.h[i] >= hf):
            continue
        u0 = np.array([r.v[i, 0] + r.v[i, 1], r.v[i, 1], 0.0])   # sphere speeds, relative to sphere 3
        h1, u1, diss = _reference_step(St, alpha, w, hf, cap, t0, r.h[i], u0, t1)
        assert np.allclose(h1, r.h[i + 1], rtol=0, atol=1e-9)
        v_next = np.array([u1[0] - u1[1], u1[1] - u1[2]])
        assert np.allclose(v_next, r.v[i + 1], rtol=0, atol=1e-9)
        # energy: St/2 sum m_i u_i^2 (masses 1/w = 1/2 on m_12) + sum c h; momentum frame-free
        def energy(u, h):
            U = np.mean(u)
            return 0.5 * St * np.sum((u - U) ** 2 / w) + np.sum(np.where(h < hf, cap * h, cap * hf))
        E0, E1 = energy(u0, r.h[i]), energy(np.array([r.v[i + 1, 0] + r.v[i + 1, 1], r.v[i + 1, 1], 0.0]), r.h[i + 1])
        assert E0 - E1 == pytest.approx(diss, abs=1e-9)
        checked += 1
    assert checked >= 20


@pytest.mark.parametrize("kw, message", [
    (dict(Ca=0.0), "Ca = 0.0 is out of range: Ca must be > 0"),
    (dict(Ca=-1.0), "Ca = -1.0 is out of range"),
    (dict(Ca=math.nan), "Ca = nan is out of range"),
])
def test_bad_ca_is_refused_by_name(kw, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        simulate(8.0, h_min=0.05, **kw)
    with pytest.raises(ValueError, match="Ca"):
        simulate_chain(8.0, N=3, h_min=0.05, **kw)


def test_a_chain_takes_one_ca_per_pair_and_refuses_a_wrong_count():
    with pytest.raises(ValueError, match="N: the lengths disagree: N 3, Ca 3"):
        simulate_chain(8.0, N=3, h_min=0.05, Ca=(1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match=r"Ca\[1\] = 0.0 is out of range"):
        simulate_chain(8.0, N=3, h_min=0.05, Ca=(1.0, 0.0))


def test_approximate_models_refuse_a_bridge():
    with pytest.raises(ValueError, match="Ca = .* is out of range: model='sequential' has no capillary force"):
        simulate(8.0, h_min=0.05, Ca=4.0, model="sequential")
