"""Numbers the paper quotes that the converged model reproduces (half a unit in the last digit).

Quoted values that the converged model does NOT reproduce are not asserted here: they are the
paper check of the workflow (config/paper_numbers.yaml), which records each with its evidence.
"""
import pytest

from stokescradle import PRESETS, simulate
from stokescradle import pairwise as pw

HM = 0.05


def within(x, quoted, digits):
    return abs(x - quoted) <= 0.5 * 10.0 ** (-digits) + 1e-12


def test_figure3_contact_times_and_outcomes():
    r4, r8 = simulate(St=4.0, h_min=HM), simulate(St=8.0, h_min=HM)
    assert within(r4.first("12", "contact"), 1.01, 2) and within(r4.first("23", "contact"), 2.64, 2)
    assert within(r8.first("12", "contact"), 0.98, 2) and within(r8.first("23", "contact"), 2.17, 2)
    assert r4.outcome == "FA" and r8.outcome == "NC"


@pytest.mark.parametrize("St,outcome", [(4.0, "FA"), (5.0, "RNC"), (8.0, "FS")])
def test_figure4_outcomes(St, outcome):
    assert simulate(St=St, h_min=HM, hf23=2.0).outcome == outcome


def test_figure9_St8():
    r = simulate(St=8.0, h_min=HM, d23=1.0)
    assert within(r.first("23", "contact"), 3.42, 2) and r.outcome == "FS"
    assert r.e12 < 1e-8      # spheres 1 and 2 drift at a constant gap (docs/errata.md#fig9-drift)


def test_sec52_numbers():
    assert within(float(pw.St_s(HM, 0.5)), 4.78, 2) and within(float(pw.St_s(HM, 0.9)), 3.37, 2)
    lo, hi = pw.window(HM, 0.9)
    assert within(float(lo), 5.14, 2) and within(float(hi), 5.35, 2)


@pytest.mark.parametrize("name,quoted", [("fig16-chrome", 1.7), ("fig16-stainless", 1.5)])
def test_figure16_St_s_glass(name, quoted):
    ph = PRESETS[name]
    assert within(float(pw.glass_St_s(ph.Pg_ref, ph.e_dry)[0]), quoted, 1)


@pytest.mark.parametrize("St,outcome", [(6.0, "FA"), (8.0, "FS/FA"), (12.0, "FS/NC")])
def test_figure13_outcomes(St, outcome):
    assert simulate(St=St, h_min=HM, e_dry=0.5, d23=3.0).outcome == outcome
