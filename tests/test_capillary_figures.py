"""The capillary studies (stokescradle.capillary) against independent truth: St_s(Ca) against a
shooting of the pair's ODE with scipy (not the package's integrator), its approach to (5.11) as
Ca grows (as Ca^(-3/5)), the outcomes on both sides of the bisected boundary, the map at Ca = inf
against figure 8's own table, and the wet-restitution table and the CLI's --Ca."""
import math

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from stokescradle import capillary, figures, plot_capillary, simulate, simulate_chain
from stokescradle import pairwise as pw
from stokescradle.cli import main
from stokescradle.dem_table import table

from test_figure_legends import ROOT, covered

CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())


def _shoot(St, h_min, e_dry, Ca):
    """> 0 if an isolated pair with a bridge separates, < 0 if it agglomerates, continuous through
    St_s: the opening speed at the film edge, or (turned back) the turning gap minus 1.  scipy's
    DOP853 on St dv/dt = -(v (1 - h)^2 / h - 1/Ca), dh/dt = -v: the model as §6.1 and the core state it."""
    f = lambda t, y: [-y[1], -(y[1] * (1 - y[0]) ** 2 / y[0] - 1 / Ca) / St]        # noqa: E731
    contact = lambda t, y: y[0] - h_min                                                # noqa: E731
    edge = lambda t, y: y[0] - 1.0                                                     # noqa: E731
    turn = lambda t, y: y[1]                                                           # noqa: E731
    for ev, d in ((contact, -1), (edge, 1), (turn, 1)):
        ev.terminal, ev.direction = True, d
    kw = dict(method="DOP853", rtol=1e-13, atol=1e-15)
    a = solve_ivp(f, (0, 1e4), [1.0, 1.0], events=contact, **kw)
    b = solve_ivp(f, (0, 1e4), [h_min, -e_dry * a.y_events[0][0][1]], events=[edge, turn], **kw)
    return -b.y_events[0][0][1] if b.t_events[0].size else b.y_events[1][0][0] - 1.0


@pytest.mark.parametrize("e_dry, Ca", [(1.0, 4.0), (0.9, 1.0), (1.0, 1e8)])
def test_St_s_is_the_root_of_an_independent_shooting(e_dry, Ca):
    """Bisected on the package's certified outcomes, against brentq on scipy's trajectories: to
    1e-10 (measured 9e-12 at most).  At St_s the rebounding pair peaks just past its film edge and
    falls back within one sampling interval of a step; before the events tested such a turning
    point (stokescradle.integrate.events), the crossing was missed and St_s came out 3.9e-7
    (Ca = 4) and 2.8e-6 (Ca = 1, e_dry = 0.9) too high."""
    ref = brentq(lambda s: _shoot(s, 0.05, e_dry, Ca), 3.0, 8.0, xtol=1e-13, rtol=1e-14)
    assert capillary.St_s(0.05, e_dry, Ca, xtol=1e-11) == pytest.approx(ref, rel=1e-10)


def test_St_s_approaches_the_paper_as_Ca_to_the_minus_three_fifths():
    """At Ca = 1e8 St_s is still 2.0e-5 (relative) above (5.11), not 1e-6: near St_s the rebound
    reaches the film edge with a speed w that vanishes, the pull 1/Ca against the viscous s^2 (s = 1 - h)
    over an edge layer s ~ (St w)^(1/3) balances at w ~ Ca^(-3/5).  (5.11) within 1e-6 from Ca ~ 2e10."""
    Ca = np.array([1e8, 1e10, 1e12])
    df = capillary.St_s_table(0.05, 1.0, Ca, xtol=1e-12)
    excess = (df["St_s"] / pw.St_s(0.05, 1.0) - 1.0).to_numpy()
    slopes = np.diff(np.log(excess)) / np.diff(np.log(Ca))
    assert excess[0] == pytest.approx(2.01e-5, rel=0.01) and excess[-1] < 1e-7
    assert slopes == pytest.approx([-0.6, -0.6], abs=0.005)


def test_St_s_at_Ca_inf_is_the_closed_form():
    assert capillary.St_s(0.05, 0.9, math.inf) == pytest.approx(float(pw.St_s(0.05, 0.9)), rel=1e-8)


def test_St_s_at_Ca_4_has_certified_outcomes_on_both_sides():
    St_s = capillary.St_s(0.05, 1.0, 4.0)
    below, above = (simulate_chain(St_s * (1 + d), N=2, h_min=0.05, e_dry=1.0, Ca=4.0) for d in (-1e-7, 1e-7))
    assert (below.outcome, above.outcome) == ("FA", "FS")
    assert below.reason == above.reason == "certified" and 0 < above.e[0] < 1e-3


@pytest.mark.parametrize("kw, message", [
    (dict(h_min=0.0), "h_min = 0.0 is out of range: h_min must be in (0, 1)"),
    (dict(e_dry=1.5), "e_dry = 1.5 is out of range: e_dry must be in (0, 1]"),
    (dict(Ca=-4.0), "Ca = -4.0 is out of range: Ca must be > 0"),
    (dict(xtol=1.0), "xtol = 1.0 is out of range: xtol must be in [1e-12, 0.1]"),
])
def test_St_s_refuses_by_name(kw, message):
    with pytest.raises(ValueError) as err:
        capillary.St_s(**dict(dict(h_min=0.05, e_dry=1.0, Ca=4.0), **kw))
    assert str(err.value).startswith(message)


def test_no_boundary_is_refused_naming_Ca(monkeypatch):
    monkeypatch.setattr(capillary, "MAX_DOUBLINGS", 1)          # St up to 2 St_s(5.11) only
    with pytest.raises(ValueError, match=r"^Ca = 0.01: no separation boundary of the isolated pair"):
        capillary.St_s(0.05, 1.0, 0.01)


def _map(name):
    c = CONFIG["capillary"][name]
    return capillary.maps(c, CONFIG["figures"], CONFIG["solver"]), c


@pytest.fixture(scope="module")
def fig8_map():
    return _map("map")


def test_the_map_at_Ca_inf_is_figure_8(fig8_map):
    df, _ = fig8_map
    seg = df[(df["kind"] == "segment") & (df["Ca"] == math.inf)][["h_min", "St_lo", "St_hi", "outcome"]]
    fig8 = figures.table(CONFIG["figures"]["fig08"], CONFIG["solver"])
    pd.testing.assert_frame_equal(seg.reset_index(drop=True), fig8)


def test_the_cells_that_change_at_Ca_4_are_counted_from_single_runs(fig8_map):
    """The count against simulate() point by point, on the cells it says changed and on as many others."""
    df, _ = fig8_map
    n, total, _ = capillary.changes(df, 4.0)
    cells = df[(df["kind"] == "cell") & (df["Ca"] == 4.0)]
    changed = cells["changed"].astype(bool)
    assert total == 21 * 10 and n == int(changed.sum()) == 58
    pick = pd.concat([cells[changed].iloc[::6], cells[~changed].iloc[::15]])
    for r in pick.itertuples():
        at = [simulate(r.St, h_min=r.h_min, e_dry=1.0, hf23=2.0, Ca=Ca).outcome for Ca in (4.0, math.inf)]
        assert at == [r.outcome, r.outcome_paper]


def test_the_capillary_figures_keep_their_legends_off_the_data(fig8_map):
    St = CONFIG["capillary"]["St_s"]
    curve = pd.DataFrame(dict(e_dry=1.0, Ca=[0.1, 1.0, 10.0, 100.0], St_s=[9.0, 5.0, 3.5, 3.25],
                              St_s_paper=3.19, quoted=[False, True, False, True]))
    curve["ratio"] = curve["St_s"] / curve["St_s_paper"]
    assert covered(plot_capillary.draw("St_s", curve, St, caption="caption")) == []
    df, cfg = fig8_map
    assert covered(plot_capillary.draw("map", df, cfg, "h_min", "caption")) == []


def test_the_table_at_Ca_inf_is_todays():
    """Ca = inf: e_wet is (5.11) and St_s (5.9), the three-sphere columns the same runs."""
    df = table(0.05, 0.9, n=12)
    assert df.equals(table(0.05, 0.9, n=12, Ca=math.inf))
    assert np.array_equal(df["e_wet"], pw.e12(df["St"], 0.05, 0.9)) and (df["St_s"] == pw.St_s(0.05, 0.9)).all()


def test_the_table_at_Ca_4_is_the_bridged_pair():
    df = table(0.05, 0.9, n=8, St_min=2.0, St_max=30.0, Ca=4.0)
    assert df["St_s"].iloc[0] == pytest.approx(brentq(lambda s: _shoot(s, 0.05, 0.9, 4.0), 3.0, 8.0), rel=5e-6)
    assert ((df["e_wet"] > 0) == (df["St"] > df["St_s"])).all() and (df["e_wet"] > 0).sum() >= 4
    sep = df[df["e_wet"] > 0]
    assert (sep["e_wet"] < pw.e12(sep["St"], 0.05, 0.9)).all()          # the bridge brakes every rebound
    St = float(df["St"].iloc[-1])
    assert df["e_wet"].iloc[-1] == pytest.approx(_shoot(St, 0.05, 0.9, 4.0), rel=1e-8)


@pytest.mark.parametrize("value, message", [
    ("-1", "Ca = -1.0 is out of range: Ca must be > 0 (inf: no capillary force)"),
    ("0", "Ca = 0.0 is out of range: Ca must be > 0 (inf: no capillary force)"),
    ("nan", "Ca = nan is out of range: Ca must be > 0 (inf: no capillary force)"),
])
@pytest.mark.parametrize("command", ["table", "simulate"])
def test_Ca_refusals_are_one_line_naming_Ca(capsys, tmp_path, command, value, message):
    args = (["table", "--h-min", "0.05", "--e-dry", "0.9", "--out", str(tmp_path / "t.csv")] if command == "table"
            else ["simulate", "--St", "8", "--h-min", "0.05"])
    assert main(args + ["--Ca", value]) == 2
    out = capsys.readouterr()
    err = [x for x in out.err.splitlines() if not x.startswith("stokescradle: compiling")]
    assert out.out == "" and err == [f"error: {message}"] and not (tmp_path / "t.csv").exists()


def test_simulate_Ca_is_simulate_s(capsys):
    assert main(["simulate", "--St", "8", "--h-min", "0.05", "--Ca", "4"]) == 0
    r = simulate(8.0, h_min=0.05, Ca=4.0)
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].startswith("St = 8, h_min = 0.05, e_dry = 1, Ca = 4; ") and f"e23 = {r.e23:.10g}," in lines[1]
