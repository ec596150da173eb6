"""The stability study tells a run stopped too early from a step that failed: a fixed-step run is
judged against the converged run read at the same final time (precision.read_at), and an outcome
wrong only because the run stopped is counted apart (stopped_early)."""
import math

import numpy as np
import pytest

from stokescradle import precision
from stokescradle.outcome import simulate
from stokescradle.params import Collision

SCENE = dict(h_min=0.05, e_dry=0.9, hf23=1.0)


@pytest.mark.parametrize("St, d23", [(3.0, 0.0), (6.0, 0.0), (6.0, 4 / 3), (10.0, 4 / 3), (5.0, 8 / 3), (4.0, 4.0)])
def test_the_converged_run_read_at_an_infinite_time_is_its_certified_outcome(St, d23):
    c = Collision(St=St, d23=d23, **SCENE)
    r = simulate(St=St, d23=d23, **SCENE, rtol=1e-12, atol=1e-14, record=False)
    assert precision.read_at(r, c, math.inf) == r.outcome


def test_read_at_a_fixed_time_is_what_the_paper_method_would_read_there():
    # figure 14's scene, St 8, d23 4/3: FS/NC in the end, but sphere 1 catches the 2-3 pair after
    # t = 25, so at 25 all three are apart; at t = 0.5 the 1-2 films overlap and the 2-3 ones,
    # an air gap apart, do not: read as NC, as the paper's rule reads a state (rk2)
    c = Collision(St=8.0, d23=4 / 3, **SCENE)
    r = simulate(St=8.0, d23=4 / 3, **SCENE, rtol=1e-12, atol=1e-14, record=False)
    assert (r.outcome, precision.read_at(r, c, 25.0), precision.read_at(r, c, 0.5)) == ("FS/NC", "FS", "NC")


def test_a_run_stopped_too_early_is_not_counted_as_a_failure_of_the_step(monkeypatch):
    grid = dict(St=np.array([6.0, 8.0]), y=("d23", np.array([4 / 3])), **SCENE)
    monkeypatch.setitem(precision.STABILITY_GRIDS, "two", grid)
    df = precision.stability(grids=("two",), T=25.0, steps=(0.002,)).set_index(["method", "setting"])
    rk2 = df.loc[("RK2 (paper)", 0.002)]
    assert (rk2["misclassified"], rk2["stopped_early"], rk2["T"]) == (0.0, 0.5, 25.0)
    assert (df.loc[("DOP54", 1e-8), ["misclassified", "stopped_early"]] == 0.0).all()
