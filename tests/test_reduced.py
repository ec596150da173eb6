import sys, pathlib; sys.path.insert(0, str(pathlib.Path(__file__).parent))
"""The reduced system (only the gaps integrated, the velocities from the invariants; the 1-D
phases exact) against the full 4-D system integrated independently (tests/reference_4d.py), and
the conservation laws at every contact."""
import numpy as np
import pytest

from reference_4d import collide
from stokescradle import simulate
from stokescradle.system.lubrication import energy

SCENES = {   # figures 3, 6, 9, 13, 14 and 15: points without chatter (the reference has no glue)
    "fig03": [dict(St=St, h_min=0.05) for St in (4.0, 8.0)],
    "fig06": [dict(St=St, h_min=0.05, hf23=2.0) for St in (4.7, 5.0, 6.5, 8.0)],
    "fig09": [dict(St=St, h_min=0.05, d23=1.0) for St in (4.0, 8.0)],
    "fig13": [dict(St=St, h_min=0.05, e_dry=0.5, d23=3.0) for St in (6.0, 8.0, 10.0, 12.0, 16.0)],
    "fig14": [dict(St=St, h_min=0.05, e_dry=0.9, d23=d) for St, d in ((4.0, 1.0), (5.18, 3.0), (6.0, 0.5),
                                                                       (8.0, 2.0), (9.0, 0.0))],
    "fig15": [dict(St=St, h_min=0.05, e_dry=0.9, hf23=2.0, d23=d) for St, d in ((5.0, 1.0), (6.0, 2.0),
                                                                                 (7.0, 0.5), (9.0, 3.0))],
}
CASES = [(name, kw) for name, kws in SCENES.items() for kw in kws]


@pytest.mark.parametrize("name,kw", CASES, ids=[f"{n}-{k['St']}-{k.get('d23', 0)}" for n, k in CASES])
def test_reduced_equals_the_4d_system(name, kw):
    ref = collide(**kw)
    r = simulate(**kw, record=False)
    assert ref is not None
    outcome, e12, e23, _ = ref
    assert r.outcome == outcome
    assert r.e12 == pytest.approx(e12, abs=1e-9) and r.e23 == pytest.approx(e23, abs=1e-9)


@pytest.mark.parametrize("kw", [kws[-1] for kws in SCENES.values()]
                         + [dict(St=3.0, Pg=69.4 / 3, e_dry=0.99, hf23=1534 / 412, h23_0=10 / 412, doublet=True),
                            dict(St=4.0, h_min=0.05, hf23=2.0), dict(St=8.0, h_min=0.05, e_dry=0.06)])
def test_every_contact_is_an_equal_mass_hard_sphere_collision(kw):
    """Replaying each instant's contacts (from the event log) on absolute sphere velocities with
    the hard-sphere law (momentum conserved, approach speed reversed times e_dry, or 0 for a pair
    taken to rest in contact) gives the recorded jump of the relative speeds; E, the kinetic energy
    of the relative motion, never increases, across contacts included."""
    r = simulate(**kw)
    e = kw.get("e_dry", 1.0)
    times = sorted({t for t, _, k in r.events if k == "contact"})
    assert times
    for t in times:
        pairs = [p for tt, p, k in r.events if tt == t and k == "contact"]
        i = np.nonzero(r.t == t)[0]
        before, after = (r.v12[i[0]], r.v23[i[0]]), (r.v12[i[-1]], r.v23[i[-1]])
        v = np.array([before[0] + before[1], before[1], 0.0])            # any frame will do
        momentum = v.sum()
        for p in pairs:
            a, b = (0, 1) if p == "12" else (1, 2)
            approach = v[a] - v[b]
            ep = 0.0 if approach <= 1e-4 and not kw.get("doublet") else e         # v_rest = 1e-4
            v[a], v[b] = v[a] - 0.5 * (1 + ep) * approach, v[b] + 0.5 * (1 + ep) * approach
        assert v.sum() == pytest.approx(momentum, abs=1e-15)
        assert (v[0] - v[1], v[1] - v[2]) == pytest.approx(after, abs=1e-12)
    E = energy(r.v12, r.v23)
    assert np.all(np.diff(E) <= 1e-12 * E[:-1].max())
    assert np.all(r.h12 > 0) and np.all(r.h23 > 0)
