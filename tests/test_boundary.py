"""Every input of the entry points either gives a one-line error naming the parameter, its value
and its range (within a second, never a hang), or a certified result: one case per row of the
inputs that once slipped through (numerics, types, brackets, arrays, the CLI, valid inputs that
ended undetermined)."""
import os
import subprocess
import sys
import time

import numpy as np
import pytest

from stokescradle import critical_St, simulate, simulate_chain, simulate_chains, simulate_many
from stokescradle.params import PRESETS, Physical

NAN, INF = float("nan"), float("inf")
SCENE = dict(St=8.0, h_min=0.05)


@pytest.mark.parametrize("call, exc, named", [
    (lambda: simulate(**SCENE, rtol=NAN), ValueError, "rtol = nan"),
    (lambda: simulate(**SCENE, atol=NAN), ValueError, "atol = nan"),
    (lambda: simulate(**SCENE, rtol=INF), ValueError, "rtol = inf"),
    (lambda: simulate_many(St=[8.0], h_min=0.05, rtol=NAN), ValueError, "rtol = nan"),
    (lambda: simulate(**SCENE, rtol=-1), ValueError, "rtol = -1"),
    (lambda: simulate(**SCENE, atol=-1), ValueError, "atol = -1"),
    (lambda: simulate(**SCENE, t_max=-1), ValueError, "t_max = -1"),
    (lambda: simulate(**SCENE, max_events=0), ValueError, "max_events = 0"),
    (lambda: simulate(**SCENE, max_steps=0), ValueError, "max_steps = 0"),
    (lambda: simulate(**SCENE, max_events=1.5), TypeError, "max_events = 1.5"),
    (lambda: simulate(**SCENE, v_rest=-1), ValueError, "v_rest = -1"),
    (lambda: simulate(**SCENE, method="foo"), ValueError, "method = 'foo'"),
    (lambda: simulate(**SCENE, doublet="no"), TypeError, "doublet = 'no'"),
    (lambda: simulate(**SCENE, record="yes"), TypeError, "record = 'yes'"),
    (lambda: simulate(St=True, h_min=0.05), TypeError, "St = True"),
    (lambda: critical_St(4.0, 6.0, h_min=0.05, by="foo"), ValueError, "by = 'foo'"),
    (lambda: critical_St(4.0, 4.0, h_min=0.05), ValueError, "lo/hi"),
    (lambda: critical_St(4.0, 6.0, h_min=0.05, St_rtol=0.0), ValueError, "St_rtol = 0.0"),
    (lambda: simulate_many(St=[4.0, NAN], h_min=0.05), ValueError, "point 1: St = nan"),
    (lambda: simulate_many(St=[4.0, 5.0, 6.0], h_min=[0.05, 0.04]), ValueError, "St 3, h_min 2"),
    (lambda: simulate_many(St=np.full((2, 2), 5.0), h_min=0.05), ValueError, "St: an array of shape (2, 2)"),
    (lambda: simulate(St=8.0, h_min=0.05, hf23=1e-6), ValueError, "hf23 = 1e-06"),
    # found by a fresh-clone audit: raw numpy or Python errors, or the wrong name, before
    (lambda: simulate(**SCENE, max_events=2 ** 62), ValueError, "max_events = 4611686018427387904"),
    (lambda: simulate(**SCENE, max_steps=10 ** 30), ValueError, "max_steps = 10000000000000000000000000"),
    (lambda: simulate_chain(8.0, N=10 ** 6, h_min=0.05), ValueError, "N = 1000000 is out of range"),
    (lambda: simulate_chain(8.0, N=0, h_min=0.05), ValueError, "N must be in [2, 1000]"),
    (lambda: simulate_chain(8.0, radii=(1, 1e200, 1), h_min=0.05), ValueError, "radii[1] = 1e+200"),
    (lambda: simulate_chain(8.0, radii=(1, 1, -INF), h_min=0.05), ValueError, "radii[2] = -inf"),
    (lambda: simulate_chain(8.0, masses=(1, 1e-40, 1), h_min=0.05), ValueError, "masses[1] = 1e-40"),
    (lambda: simulate_chain(8.0, N=3, h_min=0.05, e_dry=None), TypeError, "e_dry = None"),
    (lambda: simulate_chain(8.0, N=3, h_min=0.05, Ca=None), TypeError, "Ca = None"),
    (lambda: simulate_chains([8.0, 9.0], N=3, Pg=[5.0], e_dry=0.9), ValueError, "Pg: 1 values"),
    (lambda: simulate_chains([8.0, 9.0], N=3, Pg=[5.0, 6.0, 7.0], e_dry=0.9), ValueError, "Pg: 3 values"),
    (lambda: simulate_chains([8.0, 9.0], N=3, c_e=[], e_dry=0.9), ValueError, "c_e: 0 values"),
    (lambda: simulate_many(St=8.0 + 1j, h_min=0.05), TypeError, "St = (8+1j) is not a real number"),
    (lambda: simulate_many(St=None, h_min=0.05), TypeError, "St = None is not a number"),
    (lambda: critical_St(0.0, 6.0, h_min=0.05), ValueError, "lo[0] = 0.0 is out of range"),
    (lambda: critical_St([4.0, 4.0], [6.0, 6.0], h_min=[0.05] * 3), ValueError, "h_min: 3 values"),
    (lambda: critical_St([4.0, 4.0], [6.0, 6.0], h_min=[[0.05, 0.05]]), ValueError, "h_min: 2 values in 2"),
    (lambda: critical_St(4.0, 6.0, Pg_ref="x"), TypeError, "Pg_ref = 'x'"),
    (lambda: critical_St(4.0, 6.0, Pg_ref=40.0, Pg=1.0), ValueError, "Pg/Pg_ref"),
    (lambda: critical_St(4.0, 6.0, h_min=0.05, progress=True), TypeError, "progress: not a keyword of critical_St"),
    (lambda: critical_St(4.0, 6.0, h_min=0.05, St=5.0), TypeError, "St: not a keyword of critical_St"),
    (lambda: PRESETS["fig17-chrome"].at_St(-1.0), ValueError, "St = -1.0"),
    (lambda: PRESETS["fig17-chrome"].at_St("3"), TypeError, "St = '3'"),
    (lambda: PRESETS["sec63-donahue"].collision(criteria="roughness"), TypeError, "criteria = 'roughness'"),
    (lambda: Physical(radius=1e300, density=2500.0, viscosity=0.01, h12_0=20e-6, h_b=1e-6, v1_0=0.5),
     ValueError, "St = inf"),
    (lambda: Physical(radius=1e300, mass=1.0, viscosity=0.01, h12_0=20e-6, h_b=1e-6), ValueError, "= 0 kg/m3"),
    (lambda: Physical(radius=1e-3, density=2500.0, viscosity=0.01, h12_0=20e-6, h_b=1e-6, E=1e-300, nu=0.2),
     ValueError, "t_h = inf"),
    (lambda: Physical(radius=1e-3, density=2500.0, viscosity=0.01, h12_0=20e-6, h_b=1e-200), ValueError,
     "p_d = inf"),
    (lambda: Physical(radius=1e-3, density=2500.0, viscosity=0.01, h12_0=20e-6, h_b=1e-6, e_dry=0.0), ValueError,
     "e_dry = 0.0"),
    # a film of 1e14 ran St 0.5 to RNC (the isolated pair's FA; 1e12: undetermined), so bounded
    (lambda: simulate(St=0.5, h_min=0.05, hf23=1e14), ValueError, "hf23 = 100000000000000.0 is out of range"),
    (lambda: simulate(St=0.5, h_min=0.05, d23=1e14), ValueError, "d23 = 100000000000000.0 is out of range"),
    (lambda: simulate(St=0.5, h_min=0.05, h23_0=1e14), ValueError, "h23_0 = 100000000000000.0 is out of range"),
    (lambda: simulate_chain(8.0, films=(1, 1e300), h_min=0.05), ValueError, "films[1] = 1e+300"),
    (lambda: simulate_chain(8.0, gaps=(1, 1e300), h_min=0.05), ValueError, "gaps[1] = 1e+300"),
])
def test_bad_input_is_one_line_naming_the_parameter_within_a_second(call, exc, named):
    t0 = time.perf_counter()
    with pytest.raises(exc) as err:
        call()
    assert named in str(err.value) and "\n" not in str(err.value)
    assert time.perf_counter() - t0 < 1.0


def test_a_bracket_in_either_order_gives_the_same_boundary():
    a = critical_St(4.0, 6.0, h_min=0.05, e_dry=1.0)
    b = critical_St(6.0, 4.0, h_min=0.05, e_dry=1.0)
    assert a.equals(b) and list(a[["below", "above"]].iloc[0]) == ["FA", "NC"]


@pytest.mark.parametrize("e_dry", [0.001, 0.01, 0.03, 0.05, 0.06, 0.07, 0.0718, 0.08])
def test_very_inelastic_spheres_certify(e_dry):
    """The inelastic collapse (chain) and contacts that move the gap by ~1e-13 in ln h, where the
    quadrature's own round-off floor decides (once `undetermined`: reason `quadrature`)."""
    r = simulate(St=8.0, h_min=0.05, e_dry=e_dry, record=False)
    assert r.reason == "certified" and r.outcome == "FA"


@pytest.mark.parametrize("d23", [1e4, 3e4, 1e5, 2e5, 5e5])
def test_a_huge_air_gap_certifies_as_the_pairwise_collisions(d23):
    r = simulate(St=8.0, h_min=0.05, d23=d23, record=False)
    assert r.reason == "certified" and r.outcome == "FS"
    assert r.e23 == pytest.approx(simulate(St=8.0, h_min=0.05, d23=1e3, record=False).e23, rel=1e-9)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "stokescradle", "simulate", *args], capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("args, named", [
    (["--preset", "fig17-chrome", "--St", "0"], "St = 0.0"),
    (["--preset", "fig17-chrome", "--St", "3", "--h-min", "0.05"], "--h-min"),
    (["--preset", "fig17-chrome", "--St", "3", "--d23", "1"], "--d23"),
    (["--radius", "0.0127", "--mass", "0.0656", "--viscosity", "5.1", "--h12-0", "180e-6", "--v1-0", "0.1",
      "--p-gt", "21e6", "--hf23", "2"], "--hf23"),
    (["--preset", "fig16-chrome", "--St", "3", "--Pg", "2"], "--Pg"),
    (["--St", "8", "--h-min", "0.05", "--rtol", "nan"], "rtol = nan"),
    (["--radius", "1e300", "--density", "2500", "--viscosity", "0.01", "--h12-0", "20e-6", "--h-b", "1e-6",
      "--v1-0", "0.5"], "St = inf"),
    (["--preset", "fig17-chrome", "--St", "3", "--radius", "1e300"], "radius/mass"),
])
def test_cli_refuses_what_it_would_ignore_or_misname(args, named):
    out = _cli(*args)
    lines = [line for line in out.stderr.splitlines() if not line.startswith("stokescradle: compiling")]
    assert out.returncode == 2 and len(lines) == 1 and named in lines[0]


def test_cli_help_gives_units_and_ranges():
    text = _cli("--help").stdout
    for phrase in ("in (0, 1)", "in (0, 1]", "Pa s", "m/s", "kg", "> 0"):
        assert phrase in text


def test_one_glued_flag_is_every_pairs():
    """``glued`` as one flag for all pairs, as the Chain's other per-pair values (was a TypeError)."""
    one, per = (simulate_chain(8.0, N=3, h_min=0.05, glued=g) for g in (False, (False, False)))
    assert one.outcome == per.outcome and one.e == per.e
    with pytest.raises(ValueError, match=r"glued\[0\]: a glued pair's spheres move as one"):
        simulate_chain(8.0, N=3, h_min=0.05, glued=True)


@pytest.mark.parametrize("hf23", [1e2, 1e4, 1e6])
def test_a_thick_far_film_leaves_the_isolated_pair(hf23):
    """Up to the bound on hf23 the 1-2 pair collides as if alone: FA without contact at St 0.5,
    RNC with the pair's own e at St 8 ((5.11): e12_s 0.521310)."""
    slow, fast = (simulate(St=St, h_min=0.05, e_dry=0.9, hf23=hf23, record=False) for St in (0.5, 8.0))
    assert (slow.outcome, slow.n_contacts, slow.reason) == ("FA", 0, "certified")
    assert (fast.outcome, fast.n_contacts) == ("RNC", 1) and fast.e12_s == pytest.approx(0.521310, abs=1e-6)


def _run(*args):
    return subprocess.run([sys.executable, "-m", "stokescradle", *args], capture_output=True, text=True,
                          timeout=300)


def test_out_is_a_regular_file_never_a_device_replaced(tmp_path):
    """``--out`` is checked before the work: a device or directory is refused (the rename of the
    atomic write once replaced /dev/null with a table), a missing directory named, a symlink
    written through to its target, and a user's own ``<out>.tmp`` left alone."""
    table = ["table", "--h-min", "0.05", "--e-dry", "0.9", "--n", "3", "--out"]
    for out, named in (("/dev/null", "must be a regular file's path"), (str(tmp_path), "regular file"),
                       (str(tmp_path / "no" / "t.csv"), "does not exist")):
        r = _run(*table, out)
        assert r.returncode == 2 and named in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not os.path.isfile("/dev/null")
    real, link, mine = tmp_path / "real.csv", tmp_path / "link.csv", tmp_path / "keep.csv.tmp"
    real.write_text("")
    link.symlink_to(real)
    mine.write_text("mine")
    assert _run(*table, str(link)).returncode == 0 and _run(*table, str(tmp_path / "keep.csv")).returncode == 0
    assert link.is_symlink() and real.read_text().startswith("# stokescradle") and mine.read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.csv", "keep.csv.tmp", "link.csv", "real.csv"]


@pytest.mark.parametrize("args", [["--h-min", "1e-300"], ["--overlap", "1e-300"], ["--velocities", "1e300,0,0"],
                                  ["--Ca", "1e-300"]])
def test_a_deck_that_would_hold_inf_is_refused(args, tmp_path):
    out = tmp_path / "d.in"
    base = ["lammps", "deck", "--St", "8", "--N", "3", "--law", "paper", "--out", str(out)]
    r = _run(*base, *(["--h-min", "0.05"] if args[0] != "--h-min" else []), *args)
    assert r.returncode == 2 and "is out of range" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()
