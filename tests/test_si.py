"""SI units in and out (Physical.si), the regime report against the paper's own numbers (§6.1,
§6.3, §6.4), a RegimeWarning per failed assumption, and the refusal of impossible sizes."""
import math
import warnings
from dataclasses import asdict, replace

import pytest

from stokescradle import PRESETS, Physical, simulate
from stokescradle.regime import RegimeWarning
from stokescradle.result import describe

#: chrome spheres of figure 16 in 5.1 Pa s oil, roughness 5 % of the film (h_min = 0.05)
CHROME = Physical(radius=0.0127, mass=0.0656, viscosity=5.1, h12_0=180e-6, h_b=9e-6, e_dry=1.0)


def _run(ph):
    return simulate(**asdict(ph.collision()), record=False)


def test_si_times_and_speeds_are_the_scales_of_section_4():
    """At St = 8 with h_min = 0.05 this is figure 3: the 2-3 contact at t = 2.17 (2.16932923 converged)
    on the time scale h12_0 / v1_0, v1_0 = St 6 pi mu a^2 / m; NC, so by momentum spheres 1 and 2
    end at (1 - e23) / 3 and sphere 3 at (1 + 2 e23) / 3 of v1_0."""
    ph = CHROME.at_St(8.0)
    v = 8.0 * 6 * math.pi * 5.1 * 0.00635 ** 2 / 0.0328
    assert ph.v1_0 == pytest.approx(v, rel=1e-12)
    r = _run(ph)
    si = ph.si(r)
    assert si.time == pytest.approx(180e-6 / v, rel=1e-12)
    assert si.first("23", "contact") == pytest.approx(2.16932923 * 180e-6 / v, rel=1e-8)
    e = r.e23
    assert e == pytest.approx(0.40243828, abs=1e-7)
    assert si.velocities == pytest.approx([(1 - e) / 3 * v, (1 - e) / 3 * v, (1 + 2 * e) / 3 * v], rel=1e-9)
    assert si.separation_speeds == pytest.approx([0.0, e * v])
    s = si.summary()
    assert s["first_contact_s"]["23"] == si.first("23", "contact") and math.isnan(s["first_separation_s"]["12"])


def test_si_refuses_a_result_of_another_set():
    r = _run(CHROME.at_St(8.0))
    with pytest.raises(ValueError, match=r"^result = 'a run at St = 8.0' is out of range"):
        CHROME.at_St(4.0).si(r)


def test_si_refuses_what_is_not_a_result():
    with pytest.raises(TypeError, match="^result = 3 is not a stokescradle Result"):
        CHROME.si(3)


def test_the_rebound_lengths_of_section_6_3():
    """§6.3: h_e about 5 um, h_g from (6.4) sqrt(3 mu a v / p_gt) = 15.12 um (the paper's 18 is its
    misprint, docs), h_b 1 um: h_g applies, h_g / h_e times the next."""
    reg = PRESETS["sec63-donahue"].regime()
    h_g = math.sqrt(3 * 12.0 * 0.00635 * 0.5 / 500e6)
    theta = 2 * (1 - 0.35 ** 2) / (math.pi * 1.93e11)
    h_e = (3 * math.pi * theta * 12.0 * 0.00635 ** 1.5 * 0.5 / math.sqrt(2)) ** 0.4
    assert reg.rebound == pytest.approx(dict(h_b=1e-6, h_e=h_e, h_g=h_g), rel=1e-12)
    assert h_g == pytest.approx(15.12e-6, abs=0.01e-6) and h_e == pytest.approx(5e-6, abs=0.5e-6)
    assert reg.largest == ("h_g", pytest.approx(h_g / h_e, rel=1e-12))


def test_the_contact_times_of_section_6_4():
    """§6.4: for the Donahue et al. spheres t_h is about 1e-5 s and t_s about 1e-3 s (at ~0.3 m/s)."""
    ph = replace(PRESETS["fig17-chrome"], v1_0=0.3)
    reg = ph.regime(warn=False)
    rho = 0.0656 / (4 / 3 * math.pi * 0.0127 ** 3)
    theta = 2 * (1 - 0.28 ** 2) / (math.pi * 2.03e11)
    assert reg.t_h == pytest.approx((rho ** 2 * theta ** 2 / 0.3) ** 0.2 * 0.00635, rel=1e-12)
    assert 1e-5 / 3 < reg.t_h < 3e-5 and 1e-3 / 3 < reg.t_s < 3e-3
    assert reg.t_s == pytest.approx(412e-6 / 0.3)


def test_capillary_number_of_section_6_1_warns():
    """§6.1's water example: mu = 1 mPa s, sigma = 73 mN/m, h/a = 0.01, v_r = 1 m/s: Ca about 4."""
    ph = Physical(radius=2e-3, density=2500.0, viscosity=1e-3, h12_0=1e-5, v1_0=1.0, h_b=1e-6, sigma=0.073)
    with pytest.warns(RegimeWarning, match=r"^Ca = 4\.11 < 10: capillary.*§6\.1"):
        reg = ph.regime()
    assert reg.Ca == pytest.approx(3e-6 / (0.073 * 1e-5), rel=1e-12)
    assert reg.h_over_a == pytest.approx(dict(h12_0=0.01))


def test_the_water_example_with_its_bridges():
    """§6.1's water example as a collision with its bridges: Ca = 4.11 (cos theta in it), the
    collision at that Ca, and a contact angle of 60 degrees doubling Ca."""
    ph = Physical(radius=2e-3, density=2500.0, viscosity=1e-3, h12_0=1e-5, v1_0=1.0, h_b=1e-6, sigma=0.073)
    assert ph.Ca == pytest.approx(3e-6 / (0.073 * 1e-5), rel=1e-12)
    assert ph.collision().Ca == math.inf and ph.collision(capillary=True).Ca == ph.Ca
    assert replace(ph, theta=60.0).Ca == pytest.approx(2 * ph.Ca, rel=1e-12)
    wet, paper = simulate(**_kw(ph.collision(capillary=True))), simulate(**_kw(ph.collision()))
    assert wet.reason == paper.reason == "certified" and wet.e23 < paper.e23
    with pytest.raises(ValueError, match="sigma: capillary=True needs the surface tension"):
        replace(ph, sigma=None).collision(capillary=True)
    with pytest.raises(ValueError, match=r"theta = 90.0 is out of range: theta must be in \[0, 90\)"):
        replace(ph, theta=90.0)


def _kw(c):
    return dict(St=c.St, h_min=c.h_min, e_dry=c.e_dry, hf23=c.hf23, d23=c.d23, Ca=c.Ca)


def test_a_thick_film_warns_with_section_2():
    ph = Physical(radius=2e-3, density=2500.0, viscosity=0.1, h12_0=2e-4, v1_0=1.0, h_b=1e-6)
    with pytest.warns(RegimeWarning, match=r"^h12_0/a = 0\.2 > 0\.1: .*§2"):
        ph.regime()


def test_a_thick_2_3_film_warns_with_section_2():
    """Figure 17's excess 2-3 film: hf23 / a = 1534 / 6350."""
    with pytest.warns(RegimeWarning, match=r"^hf23/a = 0\.242 > 0\.1: .*§2"):
        PRESETS["fig17-chrome"].at_St(3.0).regime()


def test_a_soft_solid_warns_with_section_6_4():
    """Rubber-like E = 1 MPa at 1 m/s: t_h = (rho^2 theta^2 / v)^(1/5) a is 2.7 t_s."""
    ph = Physical(radius=2e-3, density=1100.0, viscosity=0.1, h12_0=2e-5, v1_0=1.0, E=1e6, nu=0.2)
    with pytest.warns(RegimeWarning, match=r"^t_h/t_s = 2\.\d+ > 0\.1: .*§6\.4"):
        reg = ph.regime()
    assert reg.t_h_over_t_s == pytest.approx((1100 ** 2 * (2 * (1 - 0.2 ** 2) / (math.pi * 1e6)) ** 2) ** 0.2 * 1e-3 / 2e-5)


def test_the_papers_two_sphere_sets_pass_every_check_but_cavitation():
    """Donahue et al.'s oils (5.1 and 12 Pa s) make a rebound suction of 2e7 Pa, two hundred
    atmospheres: cavitation may occur (§6.2), which §6.4 names as a possible cause of the
    experiments' boundaries lying at lower St than the model's."""
    for name in ("fig16-chrome", "fig16-stainless"):
        reg = PRESETS[name].at_St(3.0).regime(warn=False)
        assert len(reg.failures) == 1 and reg.failures[0].startswith("p_d = 2.") and "(§6.2)" in reg.failures[0]
        assert reg.p_d > 100 * 101325.0


def test_the_rebound_suction_of_section_6_2_and_its_cavitation_warning():
    """§6.2's example: h = 3 um, |v_r| = 1 m/s, a = 1e-3 m (the reduced radius: spheres of 2 mm),
    water, |p_d| = 3 mu a v_r / h^2 = 3.3e5 Pa, "approximately 3 atm"; a thousand times less
    viscous, 333 Pa, no warning."""
    water = Physical(radius=2e-3, density=2500, viscosity=1e-3, h12_0=100e-6, h_b=3e-6, v1_0=1.0)
    reg = water.regime(warn=False)
    assert reg.p_d == pytest.approx(3 * 1e-3 * 1e-3 * 1.0 / 3e-6 ** 2, rel=1e-12)
    assert reg.p_d / 101325.0 == pytest.approx(3.29, abs=0.01)
    assert [f for f in reg.failures if f.startswith("p_d")] and "cavitate" in reg.failures[-1]
    light = Physical(radius=2e-3, density=2500, viscosity=1e-6, h12_0=100e-6, h_b=3e-6, v1_0=1.0)
    assert not [f for f in light.regime(warn=False).failures if f.startswith("p_d")]


def test_regime_without_warn_reports_but_warns_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        reg = PRESETS["fig17-chrome"].at_St(3.0).regime(warn=False)
    assert len(reg.failures) == 2 and reg.summary()["failures"] == list(reg.failures)


GOOD = dict(radius=2e-3, density=2500.0, viscosity=0.1, h12_0=1e-4, v1_0=1.0, h_b=1e-6)


@pytest.mark.parametrize("change, message", [
    (dict(h12_0=5e-3), r"^h12_0 = 0\.005 is out of range: h12_0 must be < radius = 0\.002 m: a film thicker"),
    (dict(hf23=2e-3), r"^hf23 = 0\.002 is out of range: hf23 must be < radius"),
    (dict(radius=12.7, density=None, mass=0.0656), r"^radius/mass: the density .* = 7\.65e-06 kg/m3 is out of "
                                                   r"range.*radius typed in mm"),
    (dict(density=1e5), r"^density = 1e\+05 kg/m3 is out of range: it must be in \[1\.2, 23000\]"),
    (dict(h_b=2e-4), r"^h_b = 0\.0002 is out of range: h_b must be < h12_0 = 0\.0001 m"),
    (dict(h_b=5e-5, h23_0=4e-5), r"^h_b = 5e-05 is out of range: h_b must be < the initial 2-3 gap 4e-05 m"),
    (dict(sigma=0.0), r"^sigma = 0\.0 is out of range: sigma must be > 0"),
    (dict(d23=-1e-5), r"^d23 = -1e-05 is out of range: d23 must be >= 0"),
])
def test_impossible_sets_are_refused_by_name(change, message):
    with pytest.raises(ValueError, match=message):
        Physical(**dict(GOOD, **change))


def test_a_doublet_may_start_closer_than_its_roughness():
    assert Physical(**dict(GOOD, h_b=5e-5, h23_0=4e-5, doublet=True)).collision().doublet


def test_first_refuses_an_unknown_kind_by_name():
    r = simulate(St=8.0, h_min=0.05, record=False)
    with pytest.raises(ValueError, match="^kind = 'contacts' is out of range: kind must be one of 'touch', "
                                         "'separate', 'contact', 'release'"):
        r.first("12", "contacts")


def test_first_refuses_an_unknown_pair_by_name():
    r = simulate(St=8.0, h_min=0.05, record=False)
    with pytest.raises(ValueError, match="^pair = '13' is out of range: pair must be one of '12', '23'"):
        r.first("13", "contact")


@pytest.mark.parametrize("groups, words", [
    (((1, 2), (3,)), "spheres 1 and 2 together, 3 apart"), (((1,), (2, 3)), "spheres 1 apart, 2 and 3 together"),
    (((1,), (2,), (3,)), "spheres 1, 2 and 3 apart"), (((1, 2, 3),), "spheres 1, 2 and 3 together"),
    (((1, 2, 3, 4), (5,)), "spheres 1, 2, 3 and 4 together, 5 apart"),
])
def test_partitions_in_words(groups, words):
    assert describe(groups) == words


def test_outcomes_in_words():
    assert simulate(St=8.0, h_min=0.05, record=False).words() == \
        "NC (Newton's cradle: spheres 1 and 2 together, 3 apart)"
    assert simulate(St=2.0, h_min=0.05, record=False).words() == \
        "FA (full agglomeration: spheres 1, 2 and 3 together)"
    assert simulate(St=8.0, h_min=0.05, t_max=1.0, record=False).words() == \
        "undetermined (the limit t_max came before a certain end)"
