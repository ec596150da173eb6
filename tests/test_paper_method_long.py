"""The paper check's evidence for figure 14's FA/NC boundary includes the ultimate outcome of the
paper's own method: fixed-step RK2 at dt = 0.01 run to T = 150 (config ``paper_method_scan``),
against an independent RK2 of the same model (5.356 at d23 = 0)."""
import pathlib

import pytest
import yaml

from stokescradle.params import Collision
from stokescradle.rk2 import simulate_rk2

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENE = dict(h_min=0.05, e_dry=0.9, hf23=1.0)


def ultimate(St, d23, T=150.0):
    r = simulate_rk2(Collision(St=St, d23=d23, **SCENE), dt=0.01, T=T)
    return r.outcome.removeprefix("FS/")


def test_the_scan_reads_the_paper_method_at_a_long_final_time():
    scan = yaml.safe_load((ROOT / "config/config.yaml").read_text())["paper_method_scan"]
    assert 0.01 in scan["dt"] and 150.0 in scan["T"]


def test_run_long_the_paper_method_puts_the_boundary_at_5_356_without_an_air_gap():
    lo, hi = 5.2, 5.5
    assert (ultimate(lo, 0.0), ultimate(hi, 0.0)) == ("FA", "NC")
    while hi - lo > 1e-4:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ultimate(mid, 0.0) == "FA" else (lo, mid)
    assert abs(0.5 * (lo + hi) - 5.356) < 1e-3


@pytest.mark.parametrize("St, outcome", [(5.25, "FA"), (5.30, "FA"), (5.32, "NC"), (5.34, "FA"), (5.36, "NC"),
                                         (5.38, "FA"), (5.40, "NC")])
def test_with_an_air_gap_of_3_its_long_time_outcome_alternates_around_the_quoted_5_35(St, outcome):
    assert ultimate(St, 3.0) == outcome
