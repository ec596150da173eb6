"""The paper's law in LAMMPS (stokescradle.lammps): the plugin builds against the pinned wheel; a
pair in LAMMPS gives the closed form (5.11) at its own St (also unequal spheres, with momentum
conserved); three spheres give the exact model's outcome; the stock law gives its own closed form;
a written deck runs under the wheel's lmp; runs on 2 MPI ranks equal the serial ones; what the
decks do not hold is refused by name."""
import os
import subprocess
import sys

import numpy as np
import pytest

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
