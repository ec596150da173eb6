"""The LAMMPS plugin (pair_style wet/davis): it builds against the pinned wheel, a two-body
collision run in LAMMPS gives the closed form (5.11), and three spheres the exact model's outcome."""
import os
import subprocess
import sys

import pytest

from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle.lammps import build, run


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
    (its error is first order in the step), which the wet e carries times (1 - g / St)."""
    r = run.two_body(St, steps_per_contact=50)
    assert r["escaped"] == 1.0
    assert r["e_wet"] == pytest.approx(float(pw.e12(St, 0.05, 0.9)), abs=5e-4)


def test_a_pair_below_St_s_sticks_in_lammps():
    assert float(pw.e12(3.0, 0.05, 0.9)) == 0.0
    r = run.two_body(3.0, steps_per_contact=50)
    assert r["escaped"] == 0.0 and r["e_wet"] == 0.0


def test_no_compiler_is_one_line_and_no_library(tmp_path):
    env = dict(os.environ, CXX=str(tmp_path / "no-such-compiler"), NUMBA_CACHE_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-m", "stokescradle", "lammps", "build", "--force"], env=env,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip().splitlines() == [
        "error: CXX: no C++ compiler found (install g++ or set CXX); the LAMMPS plugin needs one"]
    assert not list(tmp_path.rglob("*.so")) and not list(tmp_path.rglob("*.tmp"))


def test_bad_steps_per_contact_is_refused_by_name():
    with pytest.raises(ValueError, match="steps_per_contact"):
        run.two_body(8.0, steps_per_contact=5)


@pytest.mark.parametrize("St", [8.0, 20.0])
def test_three_spheres_in_lammps_give_the_exact_outcome(St):
    """The simultaneous collision (d23 = 0): the plugin's outcome is the exact model's, and e23
    agrees to the dry contact's discretisation error (about 4e-4 here)."""
    exact = simulate(St=St, d23=0.0, h_min=0.05, e_dry=0.9)
    r = run.three_body(St, 0.0, steps_per_contact=50)
    assert r["outcome"] == exact.outcome.removeprefix("FS/")
    assert r["e12"] == pytest.approx(exact.e12, abs=1e-3) and r["e23"] == pytest.approx(exact.e23, abs=1e-3)


def test_two_mpi_ranks_give_the_same_numbers():
    """The two spheres on two ranks (the box split between them): the plugin's ghost atoms carry
    the speeds (comm_modify vel yes), so the run is the serial one to the last printed digit."""
    one, two = run.two_body(8.0, 50), run.two_body(8.0, 50, ranks=2)
    assert two["escaped"] == 1.0 and two["e_wet"] == one["e_wet"] and two["steps"] == one["steps"]
