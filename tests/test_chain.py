"""Chains of N spheres of any sizes (simulate_chain) against independent truth: the paper's three
spheres (simulate), the pair's closed form (5.11) at its own St, a sphere-coordinate integrator
(tests/reference_chain.py), the wall as the limit of a heavy sphere, mirror symmetry, energy, the
dry cradle as St -> inf."""
import math

import numpy as np
import pytest

from stokescradle import pairwise as pw
from stokescradle import simulate_chain, simulate_chains, simulate_many
from stokescradle.result import sphere_velocities
from stokescradle.system.geometry import pairs as pair_geometry

from reference_chain import collide

INF = math.inf


def _random_three(rng, n):
    return dict(St=np.exp(rng.uniform(np.log(0.5), np.log(50), n)), h_min=np.exp(rng.uniform(np.log(1e-3), np.log(0.2), n)),
                e_dry=np.where(rng.random(n) < 0.3, 1.0, rng.uniform(0.05, 1, n)),
                hf23=np.where(rng.random(n) < 0.5, 1.0, rng.uniform(0.5, 4, n)),
                d23=np.where(rng.random(n) < 0.3, 0.0, np.exp(rng.uniform(np.log(0.01), np.log(100), n))))


def test_three_equal_spheres_as_a_chain_are_simulate():
    """1000 random cases and the figure-14 grid: simulate_chains (films (1, hf23), gaps (1, hf23 +
    d23)) equals simulate_many, outcome for outcome, e to 1e-12."""
    rng = np.random.default_rng(17)
    p = _random_three(rng, 1000)
    S, D = (x.ravel() for x in np.meshgrid(np.linspace(3, 10, 15), np.linspace(0, 4, 9)))
    p = {k: np.concatenate([v, np.full(S.size, dict(h_min=0.05, e_dry=0.9, hf23=1.0).get(k, 0.0))])
         for k, v in p.items()}
    p["St"][-S.size:], p["d23"][-S.size:] = S, D
    three = simulate_many(**p)
    films = np.column_stack([np.ones_like(p["St"]), p["hf23"]])
    chain = simulate_chains(p["St"], films=films, gaps=films + np.column_stack([0 * p["St"], p["d23"]]),
                            h_min=np.column_stack([p["h_min"]] * 2), e_dry=np.column_stack([p["e_dry"]] * 2))
    assert (three["reason"] == "certified").all() and (chain["reason"] == "certified").all()
    assert list(chain["outcome"]) == list(three["outcome"])
    for name in ("e12", "e23"):
        assert np.max(np.abs(chain[name].to_numpy() - three[name].to_numpy())) <= 1e-12


@pytest.mark.parametrize("seed", range(4))
def test_a_pair_of_any_sizes_gives_5_11_at_its_own_St(seed):
    """N = 2, radius ratio 0.3-3 and mass ratio 0.1-10: St is the pair's own (reduced mass and
    radius), so e is (5.11) whatever the sizes; the sphere velocities are those of a restitution
    -e with the pair's momentum, and the final relative speed is e."""
    rng = np.random.default_rng(seed)
    for _ in range(10):
        r2, m2 = np.exp(rng.uniform(np.log(0.3), np.log(3))), np.exp(rng.uniform(np.log(0.1), np.log(10)))
        St, h, e_dry = np.exp(rng.uniform(np.log(2), np.log(100))), np.exp(rng.uniform(np.log(0.005), np.log(0.1))), \
            rng.uniform(0.5, 1.0)
        r = simulate_chain(St, radii=(1, r2), masses=(1, m2), h_min=h, e_dry=e_dry)
        closed = float(pw.e12(St, h, e_dry))
        assert r.reason == "certified"
        assert r.e[0] == pytest.approx(closed, rel=1e-10, abs=1e-12)
        assert r.partition == (((1,), (2,)) if closed > 0 else ((1, 2),))
        u1, u2 = r.velocities
        assert u2 - u1 == pytest.approx(closed, rel=1e-10, abs=1e-12)


# scenes with contacts isolated in time, for the sphere-coordinate reference
REFERENCE_SCENES = {
    "three unequal": dict(St=12.0, radii=(1, 0.6, 1.5), masses=None, films=(1, 1.5), gaps=(1, 3.0),
                          velocities=(1, 0, 0), h_min=0.05, e_dry=0.9),
    "light striker, heavy targets": dict(St=30.0, radii=(0.5, 1, 1), masses=None, films=(1, 1), gaps=(1, 2.0),
                                         velocities=(1, 0, 0), h_min=0.02, e_dry=0.95),
    "four, head-on": dict(St=25.0, radii=(1, 1.2, 0.8, 1), masses=(1, 2, 0.5, 1), films=(1, 1, 1), gaps=(1, 4, 2),
                          velocities=(1, 0, 0, -0.5), h_min=0.05, e_dry=1.0),
    "two and a wall": dict(St=15.0, radii=(1, 1, INF), masses=(1, 1, INF), films=(1, 0.5), gaps=(1, 5.0),
                           velocities=(1, 0.2, 0), h_min=0.04, e_dry=0.8),
}


@pytest.mark.parametrize("name", sorted(REFERENCE_SCENES))
def test_chains_against_a_sphere_coordinate_integrator(name):
    """Final sphere velocities (hence momentum, a wall's reflection, the coupling of the pairs'
    speeds through the masses) against DOP853 on the spheres' own equations at rtol 1e-12."""
    sc = dict(REFERENCE_SCENES[name])
    r = simulate_chain(**sc, rtol=1e-12, atol=1e-14)
    N = len(sc["radii"])
    masses = sc["masses"] or tuple(x ** 3 for x in sc["radii"])
    u, contacts, gaps = collide(sc["St"], sc["radii"], masses, sc["films"], sc["gaps"], sc["velocities"],
                                sc["h_min"], sc["e_dry"], T=r.t_end + 50.0)
    assert r.reason == "certified" and r.n_contacts == contacts
    assert np.max(np.abs(np.array(r.velocities) - u)) < 1e-8
    finite = ~np.isinf(np.asarray(masses, float))
    p0 = np.dot(np.asarray(masses, float)[finite], np.asarray(sc["velocities"], float)[finite])
    if finite.all():                                   # momentum of the chain, to round-off
        assert np.dot(masses, r.velocities) == pytest.approx(p0, rel=1e-12, abs=1e-12)
    assert len(r.e) == N - 1


@pytest.mark.parametrize("St,e_dry", [(5.0, 1.0), (12.0, 0.9), (40.0, 0.5)])
def test_a_wall_is_the_limit_of_a_heavy_large_sphere(St, e_dry):
    """Sphere against a wall: (5.11) with the sphere's own mass and radius (St of the pair); and a
    sphere of mass and radius 1e9 in its place gives the same collision to 1e-8."""
    wall = simulate_chain(St, radii=(1, INF), masses=(1, INF), h_min=0.05, e_dry=e_dry)
    assert wall.e[0] == pytest.approx(float(pw.e12(St, 0.05, e_dry)), rel=1e-10, abs=1e-12)
    assert wall.velocities[1] == 0.0 and wall.velocities[0] == pytest.approx(-wall.e[0], abs=1e-12)
    g = pair_geometry((1, 1e9), (1, 1e9))
    heavy = simulate_chain(St, radii=(1, 1e9), masses=(1, 1e9), h_min=0.05, e_dry=e_dry)
    assert heavy.e[0] == pytest.approx(wall.e[0], abs=1e-8) and g["m"][0] == pytest.approx(1.0, rel=1e-8)
    three = simulate_chain(St, radii=(1, 1, INF), masses=(1, 1, INF), gaps=(1, 2), h_min=0.05, e_dry=e_dry)
    three_heavy = simulate_chain(St, radii=(1, 1, 1e9), masses=(1, 1, 1e9), gaps=(1, 2), h_min=0.05, e_dry=e_dry)
    assert three.outcome == three_heavy.outcome
    assert np.max(np.abs(np.subtract(three.e, three_heavy.e))) < 1e-7


def _reversed(sc):
    """The same chain seen from the other end: sphere order and velocities reversed, St on the new
    first pair's reduced mass and radius (films all 1, so lengths keep their unit)."""
    R, M = np.array(sc["radii"], float), np.array(sc["masses"], float)
    g, gr = pair_geometry(R, M), pair_geometry(R[::-1], M[::-1])
    St = sc["St"] * (gr["m"][0] / g["m"][0]) * (g["a"][0] / gr["a"][0]) ** 2
    return dict(St=St, radii=tuple(R[::-1] / R[-1]), masses=tuple(M[::-1] / M[-1]), gaps=sc["gaps"][::-1],
                velocities=tuple(-np.array(sc["velocities"][::-1])), h_min=sc["h_min"][::-1], e_dry=sc["e_dry"][::-1])


@pytest.mark.parametrize("sc", [
    dict(St=8.0, radii=(1, 0.7, 1.3), masses=(1, 0.5, 2.0), gaps=(1, 1.5), velocities=(1, 0, 0), h_min=(0.05, 0.03),
         e_dry=(0.9, 0.7)),
    dict(St=20.0, radii=(1, 1, 1, 1), masses=(1, 1, 1, 1), gaps=(1, 1, 1), velocities=(1, 0, 0, -1),
         h_min=(0.05,) * 3, e_dry=(0.9,) * 3),
])
def test_reversing_a_chain_mirrors_the_result(sc):
    a, b = simulate_chain(**sc), simulate_chain(**_reversed(sc))
    assert a.reason == b.reason == "certified"
    assert np.allclose(a.e, b.e[::-1], rtol=1e-9, atol=1e-12)
    assert np.allclose(a.velocities, -np.array(b.velocities[::-1]), rtol=1e-9, atol=1e-12)
    N = len(sc["radii"])
    assert b.partition == tuple(sorted(tuple(sorted(N + 1 - i for i in grp)) for grp in a.partition))


def test_contacts_at_one_instant_go_in_pair_order_the_limit_of_the_first_coming_first():
    """A tie (docs/model.md, "Hard contacts"): the symmetric chain (1, 0, -1) reaches both contact
    gaps at one t; taken lowest pair first, it equals the chain with sphere 1 faster by 1e-12, and
    the chain with sphere 3 faster is its mirror image (e_dry < 1: the order decides)."""
    kw = dict(St=8.0, N=3, h_min=0.05, e_dry=0.5)
    tie = simulate_chain(**kw, velocities=(1, 0, -1))
    first12 = simulate_chain(**kw, velocities=(1 + 1e-12, 0, -1))
    first23 = simulate_chain(**kw, velocities=(1, 0, -1 - 1e-12))
    contacts = [e for e in tie.events if e[2] == "contact"]
    assert [e[1] for e in contacts[:2]] == ["12", "23"] and contacts[0][0] == contacts[1][0]
    assert np.allclose(tie.e, first12.e, atol=1e-11) and np.allclose(tie.e, first23.e[::-1], atol=1e-11)
    assert abs(tie.e[0] - tie.e[1]) > 0.1


#: cradles whose inner pairs come to rest against glued blocks (docs/model.md, "A resting contact
#: against a glued block"): they ended at max_events before that limit was taken
BLOCKS = [dict(St=57.463163, h_min=0.05, e_dry=0.9, N=10), dict(St=3.162278, h_min=0.05, e_dry=0.9, N=7)]


@pytest.mark.parametrize("sc", [dict(St=8.0, h_min=0.05, e_dry=0.9, N=5), dict(St=3.0, h_min=0.01, e_dry=0.5, N=4),
                                dict(St=20.0, radii=(2, 1, 0.5), h_min=0.05, e_dry=1.0, gaps=(1, 0.3))] + BLOCKS)
def test_the_kinetic_energy_never_rises(sc):
    """Film forces only dissipate and contacts restitute at most elastically: the chain's kinetic
    energy, from the recorded pair speeds and the momentum, falls monotonically."""
    r = simulate_chain(**sc)
    c = r.params
    u = np.array([sphere_velocities(v, c.masses, c.velocities) for v in r.v])
    E = 0.5 * u ** 2 @ np.asarray(c.masses)
    assert r.reason == "certified" and E[0] == pytest.approx(0.5 * np.dot(c.masses, np.square(c.velocities)))
    assert np.all(np.diff(E) <= 1e-12 * E[0])


@pytest.mark.parametrize("N", [3, 5, 7])
def test_the_dry_cradle_is_the_limit_of_large_St(N):
    """St -> inf with e_dry = 1 and touching films: the collisions become the dry cradle's
    sequential elastic exchanges, sphere N leaving at the striker's speed, the rest at rest (the
    film's loss is O(1 / St))."""
    r = simulate_chain(1e6, N=N, h_min=0.05, e_dry=1.0)
    u = np.array(r.velocities)
    assert r.reason == "certified" and r.partition[-1] == (N,)
    assert u[-1] == pytest.approx(1.0, abs=1e-3) and np.max(np.abs(u[:-1])) < 1e-3


@pytest.mark.parametrize("sc", BLOCKS)
def test_a_pair_at_rest_against_a_glued_block_joins_it(sc):
    """Certified, momentum exact, and the low-St seven-sphere cradle one agglomerate at rest
    relative to itself (every sphere at the centre-of-mass speed 1/N)."""
    r = simulate_chain(**sc, record=False)
    u = np.array(r.velocities)
    assert r.reason == "certified" and r.n_contacts < 1000
    assert np.sum(u) == pytest.approx(1.0, abs=1e-12)
    if sc["N"] == 7:
        assert r.partition == (tuple(range(1, 8)),) and np.max(np.abs(u - 1 / 7)) < 1e-12
