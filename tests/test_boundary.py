"""Every input of the entry points either gives a one-line error naming the parameter, its value
and its range (within a second, never a hang), or a certified result: one case per row of the
inputs that once slipped through (numerics, types, brackets, arrays, the CLI, valid inputs that
ended undetermined)."""
import subprocess
import sys
import time

import numpy as np
import pytest

from stokescradle import critical_St, simulate, simulate_many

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
])
def test_cli_refuses_what_it_would_ignore_or_misname(args, named):
    out = _cli(*args)
    lines = [line for line in out.stderr.splitlines() if not line.startswith("stokescradle: compiling")]
    assert out.returncode == 2 and len(lines) == 1 and named in lines[0]


def test_cli_help_gives_units_and_ranges():
    text = _cli("--help").stdout
    for phrase in ("in (0, 1)", "in (0, 1]", "Pa s", "m/s", "kg", "> 0"):
        assert phrase in text
