"""The approximate models DEM codes use, against the exact one: the sequential-binary model is
exact where the collisions are truly pairwise, the soft-sphere model converges to the hard-sphere
closed form as its spring stiffens, and the DEM table's e_wet is (5.11)."""
import itertools
import math
import subprocess
import sys

import numpy as np
import pytest

import stokescradle
from stokescradle import simulate, simulate_many
from stokescradle.soft import SoftContact

GRID = list(itertools.product([3.0, 5.0, 8.0, 12.0, 40.0], [0.01, 0.05, 0.1], [0.5, 0.9, 1.0]))


def _St_s(h_min, e_dry):
    """(5.5), (5.9) written out here, independently of stokescradle.pairwise."""
    St_c = (1 - h_min ** 2) / 2 - 2 * (1 - h_min) + math.log(1 / h_min)
    return St_c * (1 + e_dry) / e_dry


@pytest.mark.parametrize("St, h_min, e_dry", GRID)
def test_sequential_equals_exact_on_a_truly_pairwise_scene(St, h_min, e_dry):
    kw = dict(St=St, h_min=h_min, e_dry=e_dry, d23=1000.0)
    exact, seq = simulate(**kw, record=False), simulate(**kw, model="sequential")
    assert seq.outcome == exact.outcome and seq.reason == "certified"
    assert seq.e12 == pytest.approx(exact.e12, abs=1e-6) and seq.e23 == pytest.approx(exact.e23, abs=1e-6)


def test_sequential_differs_where_both_films_act():
    """The simultaneous collision of figure 3 at St = 8 is not a series of binary collisions."""
    exact, seq = simulate(St=8.0, h_min=0.05, record=False), simulate(St=8.0, h_min=0.05, model="sequential")
    assert exact.outcome == seq.outcome == "NC" and abs(seq.e23 - exact.e23) > 1e-4


def test_soft_converges_to_the_closed_form_at_order_one_half_in_the_stiffness():
    ks = np.array([1e3, 1e4, 1e5])
    exact = 0.9 * (1 - _St_s(0.05, 0.9) / 10.0)
    err = np.array([abs(simulate(St=10.0, h_min=0.05, e_dry=0.9, d23=1000.0, model="soft",
                                 soft=SoftContact(stiffness=k)).e12_s / exact - 1) for k in ks])
    order = -np.polyfit(np.log(ks), np.log(err), 1)[0]
    assert np.all(np.diff(err) < 0) and 0.4 < order < 0.6


def test_soft_at_its_defaults_is_within_two_percent_of_the_exact_e12():
    kw = dict(St=10.0, h_min=0.05, e_dry=0.9, d23=1000.0)
    soft, exact = simulate(**kw, model="soft"), simulate(**kw, record=False)
    assert soft.reason == "certified" and soft.outcome == exact.outcome
    assert abs(soft.e12_s / exact.e12_s - 1) < 0.02


def test_models_run_in_simulate_many_with_the_same_columns():
    St = np.array([4.0, 8.0])
    frames = [simulate_many(St=St, h_min=0.05, e_dry=0.9, d23=2.0, model=m) for m in ("exact", "sequential", "soft")]
    assert all(list(f.columns) == list(frames[0].columns) for f in frames)
    assert all((f["reason"] == "certified").all() for f in frames)


@pytest.mark.parametrize("call, exc, named", [
    (lambda: simulate(St=8.0, h_min=0.05, model="dem"), ValueError, "model = 'dem'"),
    (lambda: simulate(St=8.0, Pg=10.0, model="soft"), ValueError, "h_min"),
    (lambda: simulate(St=8.0, c_e=0.1, model="sequential"), ValueError, "c_e"),
    (lambda: simulate(St=8.0, h_min=0.05, soft=SoftContact()), ValueError, "soft"),
    (lambda: simulate(St=8.0, h_min=0.05, model="soft", soft=1e6), TypeError, "soft = 1000000.0"),
    (lambda: SoftContact(stiffness=1.0), ValueError, "stiffness"),
    (lambda: SoftContact(steps_per_contact=2), ValueError, "steps_per_contact"),
    (lambda: simulate_many(St=[8.0], h_min=0.05, model="x"), ValueError, "model = 'x'"),
    (lambda: simulate(St=8.0, h_min=0.05, model="soft", t_out=5.0), ValueError, "t_out/method"),
    (lambda: simulate(St=8.0, h_min=0.05, model="sequential", method="RK45"), ValueError, "t_out/method"),
])
def test_model_arguments_are_validated(call, exc, named):
    with pytest.raises(exc) as err:
        call()
    assert named in str(err.value)


def test_the_dem_table_gives_e_wet_by_5_11_and_says_what_St_is(tmp_path):
    out = tmp_path / "wet.csv"
    run = subprocess.run([sys.executable, "-m", "stokescradle", "table", "--h-min", "0.05", "--e-dry", "0.9",
                          "--St-min", "1", "--St-max", "40", "--n", "40", "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    text = out.read_text()
    assert "REDUCED mass and radius" in text and "rho v d / (9 mu)" in text and stokescradle.__version__ in text
    import pandas as pd
    df = pd.read_csv(out, comment="#")
    St_s = _St_s(0.05, 0.9)
    want = np.where(df["St"] > St_s, 0.9 * (1 - St_s / df["St"]), 0.0)
    assert np.max(np.abs(df["e_wet"] - want)) < 1e-9
    assert set(df["outcome"]) <= {"FA", "NC", "RNC", "FS"} and len(df) == 40


def test_a_bad_table_argument_writes_nothing(tmp_path):
    out = tmp_path / "wet.csv"
    run = subprocess.run([sys.executable, "-m", "stokescradle", "table", "--h-min", "1.5", "--e-dry", "0.9",
                          "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "h_min = 1.5" in run.stderr and not out.exists()
