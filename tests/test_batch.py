"""simulate_many against simulate and against an independent integrator; critical_St against the
closed form and the paper check's converged transitions."""
import numpy as np
import pytest

from stokescradle import critical_St, simulate, simulate_many
from stokescradle import pairwise as pw

SCENES = {
    "fig08": dict(St=np.linspace(2.5, 10, 6), y=("h_min", np.array([0.02, 0.05, 0.1])), e_dry=1.0, hf23=2.0),
    "fig14": dict(St=np.linspace(3, 10, 6), y=("d23", np.array([0.0, 1.5, 3.0])), h_min=0.05, e_dry=0.9),
    "fig15": dict(St=np.linspace(3, 10, 6), y=("d23", np.array([0.0, 1.5, 3.0])), h_min=0.05, e_dry=0.9, hf23=2.0),
}


@pytest.mark.parametrize("name", sorted(SCENES))
def test_batched_equals_scalar_on_reduced_map(name):
    sc = dict(SCENES[name])
    St, (yname, ys) = sc.pop("St"), sc.pop("y")
    S, Y = np.meshgrid(St, ys)
    df = simulate_many(St=S.ravel(), **{yname: Y.ravel()}, **sc)
    assert list(df["St"]) == list(S.ravel())               # input order
    for row in df.itertuples(index=False):
        r = simulate(St=row.St, record=False, **{yname: getattr(row, yname)}, **sc)
        assert row.outcome == r.outcome
        assert row.e12 == pytest.approx(r.e12, abs=1e-7) and row.e23 == pytest.approx(r.e23, abs=1e-7)
        assert row.n_contacts == r.n_contacts


@pytest.mark.parametrize("name", sorted(SCENES))
def test_compiled_machine_equals_scipy_dop853_on_reduced_map(name):
    """The same events and certificate driven by scipy's DOP853 (an independent Runge-Kutta
    pair and interpolant, in Python): same outcome everywhere on the grid, e within 1e-7."""
    sc = dict(SCENES[name])
    St, (yname, ys) = sc.pop("St"), sc.pop("y")
    S, Y = np.meshgrid(St[::2], ys)
    df = simulate_many(St=S.ravel(), **{yname: Y.ravel()}, **sc)
    for row in df.itertuples(index=False):
        r = simulate(St=row.St, record=False, method="DOP853", rtol=1e-12, atol=1e-14,
                     **{yname: getattr(row, yname)}, **sc)
        assert row.outcome == r.outcome
        assert row.e12 == pytest.approx(r.e12, abs=1e-7) and row.e23 == pytest.approx(r.e23, abs=1e-7)


def test_simulate_many_broadcasts_and_validates():
    df = simulate_many(St=[4.0, 8.0], h_min=0.05, hf23=2.0)
    assert list(df.columns[:9]) == ["St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0", "doublet"]
    assert list(df["outcome"]) == ["FA", "FS"]
    with pytest.raises(ValueError, match="^point 1: St"):
        simulate_many(St=[4.0, -1.0], h_min=0.05)


def test_critical_St_of_an_isolated_pair_is_St_s():
    sts = float(pw.St_s(0.05, 0.9))
    out = critical_St([3.0, 3.2], [3.5, 4.0], St_rtol=1e-6, by="separated12", h_min=0.05, e_dry=0.9, d23=1e9)
    assert np.allclose(out["St"], sts, rtol=1e-6)


@pytest.mark.parametrize("lo,hi", [(4.0, 6.0), (4.5, 5.0), (3.0, 9.0)])
def test_critical_St_does_not_depend_on_the_bracket(lo, hi):
    """Figure 5's FA/NC transition, as recorded by the paper check (converged 4.7554)."""
    out = critical_St(lo, hi, St_rtol=1e-6, h_min=0.05, e_dry=1.0, hf23=1.0)
    assert out["St"].iloc[0] == pytest.approx(4.755398, rel=2e-6)
    assert (out["below"].iloc[0], out["above"].iloc[0]) == ("FA", "NC")


def test_critical_St_returns_every_boundary_of_a_bracket():
    """The issue's case: [2, 20] holds FA/RNC at the window edge (5.19) and RNC/FS (figure 6's
    scene with e_dry 0.9); both come back, in order, each found whatever the bracket."""
    out = critical_St(2.0, 20.0, St_rtol=1e-7, h_min=0.05, e_dry=0.9, hf23=2.0)
    assert list(zip(out["below"], out["above"])) == [("FA", "RNC"), ("RNC", "FS")]
    assert list(out["bracket"]) == [0, 0]
    tight = critical_St([5.3, 6.5], [5.4, 6.6], St_rtol=1e-7, scan=1, h_min=0.05, e_dry=0.9, hf23=2.0)
    assert out["St"].to_numpy() == pytest.approx(tight["St"].to_numpy(), rel=2e-7)


SOLVER = dict(rtol=1e-10, atol=1e-12, v_rest=1e-4)
TRANSITIONS = {   # the paper check's converged values (figures/paper_check.csv; its bisection to 1e-5)
    "fig05.St_FA_NC": (dict(h_min=0.05, e_dry=1.0, hf23=1.0), "outcome", 4.7553978, [(4.0, 6.0), (4.7, 4.9)]),
    "fig06.St_FA_RNC": (dict(h_min=0.05, e_dry=1.0, hf23=2.0), "outcome", 4.78344822, [(4.0, 5.5), (4.7, 4.9)]),
    "fig06.St_RNC_FS": (dict(h_min=0.05, e_dry=1.0, hf23=2.0), "outcome", 6.07161808, [(5.5, 7.0), (6.0, 6.2)]),
    "fig14.St_FA_NC": (dict(h_min=0.05, e_dry=0.9, hf23=1.0, d23=3.0), "ultimate", 5.1896553, [(4.5, 6.5), (5.0, 5.3)]),
    # 5.3462 is the window edge (5.19), 5.34620527: just below it the 2-3 pair drifts back after
    # 1e6 to 4e6 time units, which the exact 1-D phases resolve (a t_max of 1e6 gave 5.34618473)
    "fig15.St_FA_RNC": (dict(h_min=0.05, e_dry=0.9, hf23=2.0, d23=3.0), "ultimate", 5.3462055, [(4.5, 6.0), (5.3, 5.4)]),
    "fig15.St_RNC_FS": (dict(h_min=0.05, e_dry=0.9, hf23=2.0, d23=3.0), "ultimate", 6.56907749, [(6.0, 7.5), (6.5, 6.6)]),
    "fig17.St_FA_RNC": (dict(preset="fig17-chrome", h23_0_um=10.0), "outcome", 1.78375149, [(1.0, 2.5), (1.7, 1.9)]),
    "fig17.St_RNC_FS": (dict(preset="fig17-chrome", h23_0_um=10.0), "outcome", 3.7036171, [(3.0, 5.0), (3.6, 3.8)]),
}


@pytest.mark.parametrize("name", sorted(TRANSITIONS))
def test_critical_St_gives_the_paper_checks_converged_transitions(name):
    from stokescradle.scenes import scene_kwargs
    scene, by, recorded, brackets = TRANSITIONS[name]
    kw = scene_kwargs(scene, SOLVER)
    lo, hi = np.array(brackets).T
    out = critical_St(lo, hi, St_rtol=1e-6, by=by, **kw)
    below, above = name.split(".St_")[1].split("_")
    mine = out[(out["below"] == below) & (out["above"] == above)]
    assert sorted(mine["bracket"]) == list(range(len(brackets)))      # found in every bracket
    St = mine["St"].to_numpy()
    assert St.max() - St.min() <= 2e-6 * St.min()            # whatever the starting bracket
    assert St == pytest.approx(recorded, abs=1e-5)


def test_map_lines_are_added_only_where_a_region_begins_or_ends():
    """Figure 15's scene: the RNC region ends between d23 = 1 and 2 (its edge runs along d23), the
    lines d23 = 2 and 3 cross the same outcomes.  With y_levels = 4 every such edge is bracketed by
    lines 1/16 apart, and nothing is added between 2 and 3."""
    from stokescradle.sweep import outcome_map
    segs, bounds = outcome_map(np.linspace(5.0, 7.0, 5), "d23", np.array([1.0, 2.0, 3.0]), xtol=1e-3,
                               y_levels=4, h_min=0.05, e_dry=0.9, hf23=2.0)
    lines = {y: list(g.sort_values("St_lo")["outcome"]) for y, g in segs.groupby("d23")}
    ys = sorted(lines)
    changes = [(a, b) for a, b in zip(ys, ys[1:]) if lines[a] != lines[b]]
    assert changes and all(b - a == pytest.approx(1 / 16) for a, b in changes)
    assert not [y for y in ys if 2.0 < y < 3.0]
    assert any("RNC" in lines[a] and "RNC" not in lines[b] for a, b in changes)
    assert set(bounds["d23"]) <= set(ys)
