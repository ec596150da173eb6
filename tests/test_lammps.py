"""The paper's law in LAMMPS (stokescradle.lammps): the plugin builds against the pinned wheel; a
pair in LAMMPS gives the closed form (5.11) at its own St (also unequal spheres, with momentum
conserved); three spheres give the exact model's outcome; the stock law gives its own closed form;
a written deck runs under the wheel's lmp; runs on 2 MPI ranks equal the serial ones; what the
decks do not hold is refused by name.  With capillary bridges: the plugin's pull is its closed form
(thin-film and Willett's), a bridged pair gives the package's e (and a scipy solve's), sticks up to
its capillary St_s, three and four spheres give the package's outcome."""
import os
import subprocess
import sys

import numpy as np
import pytest

import stokescradle
from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle.lammps import build, deck, driver, gas, run
from stokescradle.params import Chain
from stokescradle.system.geometry import pair_St, pairs


def test_the_plugin_builds_once_and_the_cli_prints_its_path():
    path = build.plugin()
    assert path.is_file() and path.stat().st_size > 10_000
    assert build.plugin() == path                      # built once: the same file, not again
    out = subprocess.run([sys.executable, "-m", "stokescradle", "lammps", "build"], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0 and out.stdout.strip() == str(path)


@pytest.mark.parametrize("St", [8.0, 20.0])
def test_a_rebounding_pair_in_lammps_gives_5_11(St):
    """50 steps per dry contact: the discrete spring-dashpot's restitution is low by 4e-4 there
    (its error is first order in the step), which the wet e carries times (1 - St_c / St)."""
    r = driver.simulate_chain(St, N=2, h_min=0.05, e_dry=0.9)
    assert r.certified and r.outcome == "FS" and r.partition == ((1,), (2,))
    assert r.e12 == pytest.approx(float(pw.e12(St, 0.05, 0.9)), abs=5e-4)
    assert r.e12 < float(pw.e12(St, 0.05, 0.9))        # the discrete contact loses, never gains


def test_a_pair_below_St_s_sticks_in_lammps():
    assert float(pw.e12(3.0, 0.05, 0.9)) == 0.0
    r = driver.simulate_chain(3.0, N=2, h_min=0.05, e_dry=0.9)
    assert r.certified and r.outcome == "FA" and r.e == (0.0,)


def test_unequal_spheres_give_5_11_at_the_pairs_own_St_and_conserve_momentum():
    """Radius ratio 2 at one density (mass ratio 8): (5.11) at the pair's own Stokes number,
    St (m_p / m_12) (a_12 / a_p)^2 = St for the first pair; the plugin's reduced radius and mass."""
    radii, masses, St = (1.0, 2.0), (1.0, 8.0), 12.0
    r = driver.simulate_chain(St, radii=radii, masses=masses, h_min=0.05, e_dry=0.9)
    g = pairs(radii, masses)
    assert float(pair_St(St, g["a"], g["m"])[0]) == St
    assert r.e12 == pytest.approx(float(pw.e12(St, 0.05, 0.9)), abs=5e-4)
    assert np.dot(masses, r.velocities) == pytest.approx(1.0, abs=1e-9)   # sphere 1 at 1, sphere 2 at rest
    assert r.velocities[1] - r.velocities[0] == pytest.approx(r.e12, abs=1e-11)


def test_a_sphere_against_a_wall_gives_5_11_at_its_own_St():
    """The wall (radius and mass inf) is an atom a million radii across that is not integrated:
    the pair's St is the sphere's own, so (5.11) at St; the wall keeps its speed, 0."""
    inf = float("inf")
    r = driver.simulate_chain(10.0, radii=(1.0, inf), masses=(1.0, inf), h_min=0.05, e_dry=0.9)
    assert r.certified and r.outcome == "FS" and r.velocities[1] == 0.0
    assert r.e12 == pytest.approx(float(pw.e12(10.0, 0.05, 0.9)), abs=5e-4) and r.velocities[0] == -r.e12
    moving = driver.simulate_chain(10.0, radii=(1.0, inf), masses=(1.0, inf), velocities=(0.5, -0.5), h_min=0.05,
                                   e_dry=0.9)
    assert moving.velocities[1] == -0.5 and moving.e12 == pytest.approx(r.e12, abs=1e-6)     # Galilean
    assert moving.velocities[0] == pytest.approx(-0.5 - moving.e12, abs=1e-11)


@pytest.mark.parametrize("St", [8.0, 20.0])
def test_three_spheres_in_lammps_give_the_exact_outcome(St):
    """The simultaneous collision (d23 = 0): the plugin's outcome is the exact model's, and e23
    agrees to the dry contact's discretisation error (about 4e-4 here)."""
    exact = simulate(St=St, d23=0.0, h_min=0.05, e_dry=0.9)
    r = driver.simulate(St, h_min=0.05, e_dry=0.9, d23=0.0)
    assert r.outcome == exact.outcome and r.partition == exact.partition
    assert r.e12 == pytest.approx(exact.e12, abs=1e-3) and r.e23 == pytest.approx(exact.e23, abs=1e-3)


def test_the_stock_law_gives_its_own_closed_form_and_the_calibrated_one_5_11():
    """The stock set-up's momentum integral from contact (h = 0) to the film is 1 + ln(1 / h_in),
    so e = e_dry (1 - G / St) - G / St with G = 1 + ln 20 at h_in = h_min = 0.05 (its lubricate
    force also acts inside the overlap, one more loss of about delta / h_in); calibrated, G = St_c."""
    St, e = 20.0, 0.9
    G = 1.0 + np.log(20.0)
    stock = driver.simulate_chain(St, N=2, h_min=0.05, e_dry=e, law="stock")
    assert stock.e12 == pytest.approx(e * (1 - G / St) - G / St, abs=2e-3)
    assert stock.e12 < float(pw.e12(St, 0.05, e)) - 0.2            # far below the paper's
    cal = driver.simulate_chain(St, N=2, h_min=0.05, e_dry=e, law="stock", inner="calibrated")
    assert 1.0 - np.log(deck.calibrated_inner(0.05)) == pytest.approx(float(pw.St_c(0.05)), rel=1e-14)
    assert cal.e12 == pytest.approx(float(pw.e12(St, 0.05, e)), abs=2e-3)


def test_the_stock_law_cannot_be_calibrated_where_the_paper_dissipates_less_than_its_least():
    assert deck.calibrated_inner(0.0997) < 1.0
    with pytest.raises(ValueError, match=r"h_min = 0.1 is out of range: the calibrated stock law needs h_min < 0.0997"):
        deck.calibrated_inner(0.1)


def test_a_run_that_max_steps_stops_is_undetermined_not_a_guess():
    r = driver.simulate(8.0, h_min=0.05, e_dry=0.9, max_steps=2000)
    assert r.outcome == "undetermined" and r.reason == "max_steps" and not r.certified and r.steps == 2000


def test_two_mpi_ranks_give_the_same_numbers():
    """Three spheres on two ranks (the box split between them): the plugin's ghost atoms carry the
    speeds (comm_modify vel yes), so the run is the serial one to the last printed digit."""
    c = Chain(St=7.0, N=3, h_min=0.05, e_dry=0.9)
    one, two = (driver.run_chain(c, ranks=n) for n in (1, 2))
    assert two.outcome == one.outcome == "NC" and two.e == one.e and two.steps == one.steps


def test_a_written_deck_runs_under_the_wheels_lmp_and_prints_e(tmp_path):
    """The recipe a user takes home: `lammps deck` writes it with the built plugin's path, the
    wheel's `lmp` runs it and prints e of each pair, the driver's numbers."""
    out = tmp_path / "in.wet"
    cmd = [sys.executable, "-m", "stokescradle", "lammps", "deck", "--St", "8", "--N", "3", "--h-min", "0.05",
           "--e-dry", "0.9", "--out", str(out)]
    assert subprocess.run(cmd, capture_output=True, text=True, timeout=120).returncode == 0
    text = out.read_text()
    assert f"variable plugin index {build.plugin()}" in text and "units lj" in text and "# units lj" in text
    prefix, env = run.lmp()
    done = subprocess.run(prefix + ["-in", str(out), "-log", "none"], capture_output=True, text=True, env=env,
                          cwd=tmp_path, timeout=300)
    printed = dict(ln.split(" = ") for ln in done.stdout.splitlines() if ln.startswith("e"))
    r = driver.simulate(8.0, h_min=0.05, e_dry=0.9)
    assert done.returncode == 0 and float(printed["e12"]) == r.e12 == 0.0 and float(printed["e23"]) == r.e23


@pytest.mark.parametrize("kw, match", [
    (dict(N=3, law="stock", radii=(1.0, 1.0, float("inf")), masses=(1.0, 1.0, float("inf"))),
     "the stock law needs equal radii"),
    (dict(N=3, Pg=2.0), "Pg/c_e"),
    (dict(N=3, glued=(False, True)), "glued: a glued pair is not supported"),
    (dict(N=3, law="stock", radii=(1.0, 2.0, 1.0)), "the stock law needs equal radii"),
    (dict(N=3, law="dem"), "law = 'dem' is out of range"),
    (dict(N=3, inner=0.5), "inner = 0.5 is out of range: inner must be None for law='paper'"),
    (dict(N=3, law="stock", inner=1.5), "inner = 1.5 is out of range"),
    (dict(N=3, steps_per_contact=5), "steps_per_contact = 5 is out of range"),
    (dict(N=3, overlap=0.9), "overlap = 0.9 is out of range"),
    (dict(N=3, ranks=0), "ranks = 0 is out of range"),
    (dict(N=3, law="stock", Ca=4.0), r"Ca = \(4.0, 4.0\) is out of range: law='stock' has no capillary force"),
    (dict(N=3, Ca=0.0), "Ca = 0.0 is out of range"),
])
def test_what_the_decks_do_not_hold_is_refused_by_name(kw, match):
    kw = dict(dict(h_min=None if "Pg" in kw else 0.05), **kw)
    with pytest.raises(ValueError, match=match):
        driver.simulate_chain(8.0, **kw)


def test_no_compiler_is_one_line_and_no_library(tmp_path):
    env = dict(os.environ, CXX=str(tmp_path / "no-such-compiler"), NUMBA_CACHE_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-m", "stokescradle", "lammps", "build", "--force"], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip().splitlines() == [
        "error: CXX: no C++ compiler found (install g++ or set CXX); the LAMMPS plugin needs one"]
    assert not list(tmp_path.rglob("*.so")) and not list(tmp_path.rglob("*.tmp"))


def test_the_gas_starts_apart_with_unit_rms_relative_speed_and_cools():
    g = gas.Gas(n_side=3, t_end=1.0, n_out=2)
    x, v = gas.initial(g)
    d = x[:, None, :] - x[None, :, :]
    d -= g.box * np.round(d / g.box)                               # the nearest periodic image
    gaps = np.sqrt((d ** 2).sum(-1))[np.triu_indices(g.N, 1)] - 2.0
    assert gaps.min() > gas.FILM                                    # no film wetted at the start
    rel = (v[:, None, :] - v[None, :, :])[np.triu_indices(g.N, 1)]
    assert np.abs(v.sum(0)).max() < 1e-12 and np.mean((rel ** 2).sum(-1)) == pytest.approx(1.0, rel=1e-12)
    series, steps, _ = gas.cool(g)
    assert series["ke"].iloc[0] == 1.0 and (np.diff(series["ke"]) <= 0).all()
    assert len(series) == g.n_out + 1 and series["t"].iloc[-1] == pytest.approx(g.t_end, rel=1e-3)
    assert gas.haff_time([1.0, 2.0], [0.25, 1 / 9]) == pytest.approx(1.0, rel=1e-12)


# --- capillary bridges (pair_coeff ... sigma S [theta DEG] [volume V]; Ca in the decks) ---


def _static(r1, r2, h, coeff):
    """The plugin's forces on two atoms at rest at gap h (x[2] > x[1]) and its pair energy: one
    force evaluation (run 0) with ``pair_coeff * * coeff``."""
    x2 = float(r1 + r2 + h)
    text = "\n".join([
        "units lj", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
        f"region box block -2 {x2 + 2!r} -2 2 -2 2", "create_box 2 box",
        "create_atoms 1 single 0 0 0", f"create_atoms 2 single {x2!r} 0 0",
        f"set atom 1 diameter {2 * r1!r} mass 1.0", f"set atom 2 diameter {2 * r2!r} mass 1.0",
        "variable plugin index wetdavisplugin.so", "plugin load ${plugin}", "pair_style wet/davis",
        f"pair_coeff * * {coeff}", "neighbor 0.5 nsq", "thermo_style custom step pe", "thermo_modify norm no",
        "run 0", 'print "RESULT f1 $(fx[1]:%.17g) f2 $(fx[2]:%.17g) pe $(pe:%.17g)"'])
    return run.run_deck(text)[0][0]


def test_the_thin_film_bridge_pulls_2_pi_a_sigma_cos_theta_while_the_films_overlap():
    """Radii 1 and 0.5 (a* = 1/3), film 0.1, h_min 0.01: the pull 2 pi a* sigma cos(theta) inside
    the film (atom 1 pulled towards atom 2), its potential -F (hf - h); in contact it holds
    against the spring, kn (h_min - h) - F; none once the films part."""
    F = 2 * np.pi / 3 * 0.7 * np.cos(np.radians(30.0))
    coeff = "0.1 0.01 0.0 1000.0 0.9 sigma 0.7 theta 30"
    film = _static(1.0, 0.5, 0.04, coeff)
    assert film["f1"] == pytest.approx(F, rel=1e-14) and film["f2"] == -film["f1"]
    assert film["pe"] == pytest.approx(-F * (0.1 - 0.04), rel=1e-12)
    shut = _static(1.0, 0.5, 0.006, coeff)
    assert shut["f1"] == pytest.approx(F - 1000.0 * 0.004, rel=1e-12)
    assert shut["pe"] == pytest.approx(0.5 * 1000.0 * 0.004 ** 2 - F * (0.1 - 0.006), rel=1e-12)
    assert _static(1.0, 0.5, 0.1001, coeff) == dict(f1=0.0, f2=0.0, pe=0.0)


def _willett(S, R, sigma, theta, V):
    s = 0.5 * S * np.sqrt(R / V)
    return 2 * np.pi * R * sigma * np.cos(theta) / (1 + 2.1 * s + 10 * s * s)


def test_the_willett_bridge_follows_its_closed_form_and_ruptures_at_S_c():
    """Equal spheres of radius 1 (R = 2 a* = 1), film 0.5, h_min 0.01, theta 20 deg, V = 1e-3:
    S_c = (1 + theta/2) V^(1/3) = 0.1175 < hf - h_min.  The pull at S = h - h_min is Willett's, its
    potential minus its integral to S_c (quadrature here), at S = 0 in contact; none beyond S_c.
    A volume whose S_c lies beyond the film ruptures at the film's edge (no pair history)."""
    from scipy.integrate import quad
    theta, V, sigma = np.radians(20.0), 1e-3, 0.3
    S_c = (1 + theta / 2) * V ** (1 / 3)
    coeff = f"0.5 0.01 0.0 1000.0 0.9 sigma {sigma} theta 20 volume {V}"
    for S in (0.0, 0.02, 0.05, 0.1, S_c * (1 - 1e-6)):
        got = _static(1.0, 1.0, 0.01 + S, coeff)
        assert got["f1"] == pytest.approx(_willett(S, 1.0, sigma, theta, V), rel=1e-12)
        work = quad(_willett, S, S_c, args=(1.0, sigma, theta, V), epsabs=0, epsrel=1e-13)[0]
        assert got["pe"] == pytest.approx(-work, rel=1e-9, abs=1e-15)
    assert _static(1.0, 1.0, 0.01 + S_c * (1 + 1e-6), coeff)["f1"] == 0.0
    shut = _static(1.0, 1.0, 0.009, coeff)
    assert shut["f1"] == pytest.approx(_willett(0.0, 1.0, sigma, theta, V) - 1000.0 * 0.001, rel=1e-12)
    wide = coeff.replace(f"volume {V}", "volume 0.5")                # S_c = 0.94 > hf - h_min = 0.49
    assert _static(1.0, 1.0, 0.5 * (1 - 1e-6), wide)["f1"] == pytest.approx(
        _willett(0.49 - 0.5e-6, 1.0, sigma, theta, 0.5), rel=1e-9)
    assert _static(1.0, 1.0, 0.5 * (1 + 1e-6), wide)["f1"] == 0.0


@pytest.mark.parametrize("extra, match", [
    ("sigma -1", r"need sigma >= 0 \(0: no bridge\)"),
    ("sigma 1 theta 90", r"need 0 <= theta < 90 \(degrees\)"),
    ("sigma 1 theta -5", r"need 0 <= theta < 90 \(degrees\)"),
    ("sigma 1 volume 0", r"need volume > 0"),
    ("theta 30", "theta and volume need sigma > 0"),
    ("volume 0.1", "theta and volume need sigma > 0"),
    ("sigma 1 colour 3", "unknown keyword colour"),
    ("sigma 1 theta", r"need I J hf h_min mu kn e_dry \[sigma S\] \[theta DEG\] \[volume V\]"),
])
def test_a_bad_bridge_is_refused_by_name(extra, match):
    with pytest.raises(RuntimeError, match="lmp: ERROR: pair(_coeff)? wet/davis: " + match):
        _static(1.0, 1.0, 0.05, "0.1 0.01 0.0 1000.0 0.9 " + extra)


def test_without_a_bridge_the_plugin_gives_its_numbers_of_before_the_bridge():
    """Recorded from the plugin before it took the bridge (the e and step count it printed): the
    law without sigma is unchanged, and ``sigma 0`` is the same law to the last printed digit."""
    r = driver.simulate_chain(8.0, N=2, h_min=0.05, e_dry=0.9)
    assert r.e == (0.52111404426,) and r.steps == 43400
    wall = driver.simulate_chain(10.0, radii=(1.0, float("inf")), masses=(1.0, float("inf")), h_min=0.05, e_dry=0.9)
    assert wall.e == (0.596810646454,) and wall.steps == 40100
    text = deck.write(Chain(St=8.0, N=2, h_min=0.05, e_dry=0.9))
    zero = "\n".join(ln + " sigma 0" if ln.startswith("pair_coeff") else ln for ln in text.splitlines())
    assert run.run_deck(zero)[0] == run.run_deck(text)[0]


def _bridged_pair(St, h_min, e_dry, Ca):
    """A third opinion: St dv/dt = -(v (1 - h)^2 / h - 1/Ca), dh/dt = -v from h = 1, v = 1, with
    v -> -e_dry v at h_min, by scipy; e the opening speed at h = 1, or 0 once the pair's energy
    St v^2 / 2 + (h - h_min) / Ca is below the bridge's barrier (1 - h_min) / Ca."""
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        return [-y[1], (-y[1] * (1 - y[0]) ** 2 / y[0] + 1 / Ca) / St]

    def shut(t, y):
        return y[0] - h_min

    def out(t, y):
        return y[0] - 1.0
    shut.terminal, shut.direction, out.terminal, out.direction = True, -1, True, 1
    t, y = 0.0, [1.0, 1.0]
    while 0.5 * St * y[1] ** 2 + (y[0] - h_min) / Ca >= (1 - h_min) / Ca:
        s = solve_ivp(rhs, (t, t + 1e4), y, events=[shut, out], rtol=1e-12, atol=1e-14, method="DOP853")
        if s.t_events[1].size:
            return -s.y_events[1][0][1]
        t, y = s.t_events[0][0], [h_min, -e_dry * s.y_events[0][0][1]]
    return 0.0


@pytest.mark.parametrize("Ca", [4.0, 30.0])
def test_a_bridged_pair_in_lammps_gives_the_package_s_e(Ca):
    """St 10, h_min 0.05, e_dry 0.9: the bridge lowers e (0.5970 without; 0.5803 at Ca 4, 0.5948
    at Ca 30), the package agrees with the scipy solve, and the plugin with both to its dry
    contact's discretisation error at 50 steps per contact (3.6e-4 at Ca 4, 2.8e-4 at Ca 30)."""
    exact = stokescradle.simulate_chain(10.0, N=2, h_min=0.05, e_dry=0.9, Ca=Ca)
    assert exact.e[0] == pytest.approx(_bridged_pair(10.0, 0.05, 0.9, Ca), abs=1e-9)
    assert exact.e[0] < float(pw.e12(10.0, 0.05, 0.9)) - 2e-3
    r = driver.simulate_chain(10.0, N=2, h_min=0.05, e_dry=0.9, Ca=Ca)
    assert r.certified and r.outcome == "FS" and r.partition == exact.partition == ((1,), (2,))
    assert exact.e[0] - 5e-4 < r.e[0] < exact.e[0]                  # the discrete contact loses, never gains
    assert r.velocities[1] - r.velocities[0] == pytest.approx(r.e[0], abs=1e-11)


def test_a_bridge_makes_a_pair_stick_up_to_its_capillary_St_s():
    """At Ca 4 the bridge holds a pair up to St_s = 4.682 (scipy, bisected), where without it the
    pair separates above 3.366: at St 4.5 the plugin's pair sticks (its energy certificate, the
    speed its centre of mass's), 1 % above St_s it separates slowly, e = 0.0648, which the plugin
    gives to 8.8e-4 at 50 steps per contact and 2.7e-4 at 200 (first order in the step)."""
    lo, hi = 4.0, 5.0
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _bridged_pair(mid, 0.05, 0.9, 4.0) > 0 else (mid, hi)
    assert 4.6819 < lo < hi < 4.6820 and float(pw.St_s(0.05, 0.9)) < 3.37
    assert float(pw.e12(4.5, 0.05, 0.9)) > 0.2
    stuck = driver.simulate_chain(4.5, N=2, h_min=0.05, e_dry=0.9, Ca=4.0)
    assert stuck.certified and stuck.outcome == "FA" and stuck.e == (0.0,)
    assert stuck.velocities == pytest.approx((0.5, 0.5), abs=1e-12)
    assert stokescradle.simulate_chain(4.5, N=2, h_min=0.05, e_dry=0.9, Ca=4.0).outcome == "FA"
    St = 1.01 * hi
    exact = stokescradle.simulate_chain(St, N=2, h_min=0.05, e_dry=0.9, Ca=4.0)
    assert exact.e[0] == pytest.approx(_bridged_pair(St, 0.05, 0.9, 4.0), abs=1e-8) and 0.06 < exact.e[0] < 0.07
    errors = [driver.simulate_chain(St, N=2, h_min=0.05, e_dry=0.9, Ca=4.0, steps_per_contact=n).e[0] - exact.e[0]
              for n in (50, 200)]
    assert -1.5e-3 < errors[0] < errors[1] < 0 and errors[1] > -4e-4


def test_three_and_four_spheres_with_bridges_give_the_package_s_outcome():
    """The simultaneous collision at St 8, Ca 4: 1-2 held, 2-3 apart (NC), e23 within 4.2e-4.  Four
    spheres at St 10, Ca 4: 1-2-3 held, e34 within 4.3e-4; its films touch at t = 0, and the
    bridges of the touching pairs pull from t = 0, in the package and in the deck (with a gap of
    1e-9 more they would not, and e34 = 0.1855)."""
    exact = stokescradle.simulate(8.0, h_min=0.05, e_dry=0.9, d23=0.0, Ca=4.0)
    r = driver.simulate(8.0, h_min=0.05, e_dry=0.9, d23=0.0, Ca=4.0)
    assert r.certified and r.outcome == exact.outcome == "NC" and r.e23 == pytest.approx(exact.e23, abs=1e-3)
    exact = stokescradle.simulate_chain(10.0, N=4, h_min=0.05, e_dry=0.9, Ca=4.0)
    r = driver.simulate_chain(10.0, N=4, h_min=0.05, e_dry=0.9, Ca=4.0)
    assert r.certified and r.partition == exact.partition == ((1, 2, 3), (4,))
    assert r.e[2] == pytest.approx(exact.e[2], abs=1e-3) and r.velocities[:3] == (r.velocities[0],) * 3
    apart = stokescradle.simulate_chain(10.0, N=4, h_min=0.05, e_dry=0.9, Ca=4.0, gaps=(1.0, 1 + 1e-9, 1 + 1e-9))
    assert abs(apart.e[2] - exact.e[2]) > 5e-3
    assert np.dot((1.0,) * 4, r.velocities) == pytest.approx(1.0, abs=1e-9)


def test_a_cluster_with_and_without_bridges_ends_at_rest_in_lammps():
    """St 5, a bridge on the 1-2 pair only: the three spheres end as one body, the bridged pair
    at rest at its spring's balance of the pull, the other at rest in its film (the package
    leaves this undetermined: its certificate needs every pair of a cluster bridged)."""
    r = driver.simulate_chain(5.0, N=3, h_min=0.05, e_dry=0.9, Ca=(4.0, float("inf")), max_steps=3_000_000)
    assert r.certified and r.outcome == "FA" and r.velocities == pytest.approx((1 / 3,) * 3, abs=1e-12)


def test_the_deck_s_sigma_gives_the_package_s_pull(tmp_path):
    """Unequal spheres (radii 1, 2, 1) with Ca (4, 8): sigma_p = 3 mu a_12 / (Ca_p h12_0) in the
    deck's units, and the plugin's pull 2 pi a*_p sigma_p is the package's (a_p / a_12) / Ca_p on
    the force scale 6 pi mu a_12^2 V / h12_0; `lammps deck --Ca 4,8` writes the same coefficients."""
    c = Chain(St=6.0, radii=(1.0, 2.0, 1.0), h_min=0.05, e_dry=0.9, Ca=(4.0, 8.0))
    lay = deck.layout(c, deck.Numerics())
    g = pairs(c.radii, c.masses)
    assert lay["sigma"] == pytest.approx(3 * lay["mu"] * g["a"][0] / (np.array([4.0, 8.0]) * lay["unit"]), rel=1e-14)
    scale = 6 * np.pi * lay["mu"] * g["a"][0] ** 2 / lay["unit"]
    assert lay["pull"] == pytest.approx(np.array([1 / 4, (g["a"][1] / g["a"][0]) / 8]) * scale, rel=1e-14)
    coeffs = [ln for ln in deck.write(c).splitlines() if ln.startswith("pair_coeff")]
    assert len(coeffs) == 3 and coeffs[2].endswith(f" sigma {deck.number_text(lay['sigma'][1])}")
    out = tmp_path / "in.wet"
    cmd = [sys.executable, "-m", "stokescradle", "lammps", "deck", "--St", "6", "--radii", "1,2,1", "--h-min", "0.05",
           "--e-dry", "0.9", "--Ca", "4,8", "--out", str(out)]
    assert subprocess.run(cmd, capture_output=True, text=True, timeout=120).returncode == 0
    assert [ln for ln in out.read_text().splitlines() if ln.startswith("pair_coeff")] == coeffs
