"""Exact at every threshold, and certified where a run used to end `undetermined` (issue 17's
scans, in part; docs/model.md "At a threshold" has the whole scan's numbers)."""
import itertools

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from stokescradle import pairwise as pw
from stokescradle import simulate, simulate_many


def _thresholds(h, e):
    lo, hi = pw.window(h, e)
    out = {"St_c": float(pw.St_c(h)), "St_s": float(pw.St_s(h, e)), "win_lo": float(lo)}
    if np.isfinite(hi):
        out["win_hi"] = float(hi)
    return out


def _same(a, b):
    return a.outcome == b.outcome and abs(a.e12 - b.e12) < 1e-6 and abs(a.e23 - b.e23) < 1e-6


@pytest.mark.parametrize("h,e", [(0.05, 1.0), (0.05, 0.9), (0.1, 0.5), (0.01, 0.9)])
def test_each_exact_threshold_is_one_of_its_one_sided_limits(h, e):
    """St_c, St_s, the window edges (5.19), at 1 + {-1e-12, 0, 1e-12}, over d23 and hf23: all
    certified; at St_c and St_s the result is both limits, at a window edge the one from below."""
    for d, hf in itertools.product((0.0, 1.0, 10.0), (1.0, 2.0)):
        for name, St in _thresholds(h, e).items():
            below, at, above = (simulate(St=St * (1 + k), h_min=h, e_dry=e, d23=d, hf23=hf, record=False)
                                for k in (-1e-12, 0.0, 1e-12))
            assert {below.reason, at.reason, above.reason} == {"certified"}, (name, d, hf)
            assert _same(at, below) or _same(at, above), (name, d, hf, at.outcome, below.outcome, above.outcome)
            if name.startswith("win"):
                assert _same(at, below), (name, d, hf)


def test_the_issues_threshold_case_never_touches_23():
    """St = St_s(0.05, 1), h_min 0.05, d23 10: the 2-3 films never touch (the 1-2 pair leaves at
    zero speed), so the outcome is FS or FS/FA as at St_s (1 + 0.05), never NC with e23 = 0.5."""
    St = float(pw.St_s(0.05, 1.0))
    for k in (0.0, 1e-12):
        r = simulate(St=St * (1 + k), h_min=0.05, d23=10.0, record=False)
        assert r.reason == "certified" and r.outcome != "NC" and r.e23 == 0.0


def test_very_inelastic_random_points_certify():
    """The low-e_dry scan (e_dry 0.005-0.1, St 1-1000, h_min 1e-4-0.1, d23 {0, 0.04, 1}, hf23
    {0.5, 1, 2}): 849 of 30 000 ended `undetermined` (quadrature) on 2186869, none now; 600 here,
    and the issue's example, FA."""
    rng = np.random.default_rng(1)
    n = 600
    p = dict(St=np.exp(rng.uniform(0, np.log(1000), n)), h_min=np.exp(rng.uniform(np.log(1e-4), np.log(0.1), n)),
             e_dry=rng.uniform(0.005, 0.1, n), d23=rng.choice([0.0, 0.04, 1.0], n), hf23=rng.choice([0.5, 1.0, 2.0], n))
    df = simulate_many(**p)
    assert (df["reason"] == "certified").all(), df[df["reason"] != "certified"].head()
    r = simulate(St=138.338196149, h_min=0.00078595571, e_dry=0.05835407, hf23=1.0, d23=0.03873563, record=False)
    assert r.reason == "certified" and r.outcome == "FA"


def _touch_reference(St, d23, h_min, e):
    """The 2-3 touch time by DOP853 on the isolated 1-2 pair (sphere 3 at rest, sphere 2 moving at
    half the pair's closing speed until the 2-3 films touch: d23 = (t - (1 - h12)) / 2)."""
    f = lambda h: (1 - h) ** 2 / h if h < 1 else 0.0          # noqa: E731
    rhs = lambda t, y: [-y[1], -y[1] * f(y[0]) / St]          # noqa: E731
    touch = lambda t, y: t / 2 + (y[0] - 1) / 2 - d23         # noqa: E731
    touch.terminal = True
    contact = lambda t, y: y[0] - h_min                       # noqa: E731
    contact.terminal, contact.direction = True, -1
    y, t = [1.0, 1.0], 0.0
    while True:
        s = solve_ivp(rhs, (t, 1e3), y, method="DOP853", rtol=1e-13, atol=1e-15, events=[touch, contact])
        if len(s.t_events[0]):
            return s.t_events[0][0]
        t, y = s.t_events[1][0], s.y_events[1][0].copy()
        y[1] *= -e


@pytest.mark.parametrize("sc", [dict(St=0.98244926928, h_min=0.0038571118, e_dry=0.48561270, d23=1.80354390399),
                                dict(St=2.0, h_min=0.05, e_dry=0.9, d23=3.0)])
def test_the_23_touch_time_after_a_stall_is_exact(sc):
    """The issue's case: touch at 4.50519762814 (2186869: 4.5051915599)."""
    r = simulate(**sc, record=False)
    assert r.first("23", "touch") == pytest.approx(_touch_reference(sc["St"], sc["d23"], sc["h_min"], sc["e_dry"]),
                                                   abs=1e-9)


def _f(h, hf):
    return (1 - h / hf) ** 2 / h if h < hf else 0.0


@pytest.mark.parametrize("sc,rtol,tol", [
    (dict(St=3.65916007771, h_min=0.00042975105, e_dry=1.0, hf23=7.7564984925, d23=547.588196759), 1e-10, 1e-9),
    (dict(St=8.0, h_min=0.05, e_dry=0.9, d23=1.0), 1e-12, 1e-9),
    (dict(St=2.5, h_min=0.01, e_dry=0.7, hf23=2.0), 1e-12, 1e-9),
])
def test_every_recorded_sample_solves_the_equations_between_events(sc, rtol, tol):
    """Integrating (2.4), (4.1) by DOP853 from each recorded sample to the next (no event in
    between, no glued pair) lands on the next sample: to 1e-9 for the exact 1-D phases at the
    default tolerance (the issue's case, where 2186869 recorded a stalled state 0.45 early), and
    for the integrated phases at rtol 1e-12 (they hold the tolerance asked for)."""
    r = simulate(**sc, rtol=rtol, atol=rtol / 100)
    St, hf = sc["St"], sc.get("hf23", 1.0)
    rhs = lambda t, y: [-y[2], -y[3], (-y[2] * _f(y[0], 1) + 0.5 * y[3] * _f(y[1], hf)) / St,   # noqa: E731
                        (-y[3] * _f(y[1], hf) + 0.5 * y[2] * _f(y[0], 1)) / St]
    events = np.array(sorted({t for t, _, _ in r.events}))
    glued = [(t, k) for t, k, _ in r.phases]
    worst, checked = 0.0, 0
    for i in range(len(r.t) - 1):
        t0, t1 = r.t[i], r.t[i + 1]
        if t1 <= t0 or np.any((events > t0 - 1e-15) & (events < t1 + 1e-15)):
            continue
        if [k for t, k in glued if t <= t0][-1] == "glued":
            continue
        y0 = [r.h12[i], r.h23[i], r.v12[i], r.v23[i]]
        y1 = solve_ivp(rhs, (t0, t1), y0, method="DOP853", rtol=1e-13, atol=1e-15).y[:, -1]
        got = np.array([r.h12[i + 1], r.h23[i + 1], r.v12[i + 1], r.v23[i + 1]])
        worst = max(worst, float(np.max(np.abs(y1 - got) / (1 + np.abs(y1)))))
        checked += 1
    assert checked > 10 and worst < tol


@pytest.mark.parametrize("h,e", [(0.05, 0.9), (0.01, 1.0), (0.1, 0.5)])
@pytest.mark.parametrize("kind", ["unequal pair", "wall"])
def test_a_pair_and_a_wall_at_their_thresholds_take_the_limit_from_below(h, e, kind):
    """At St_c and St_s exactly, N = 2 (radius ratio 2) and a sphere against a wall: certified,
    FA with e = 0 as just below; just above St_s the pair leaves, FS with e of order 1e-12."""
    import math
    from stokescradle import simulate_chain
    kw = dict(radii=(1, 2.0), masses=(1, 8.0)) if kind == "unequal pair" else dict(radii=(1, math.inf),
                                                                                    masses=(1, math.inf))
    for St in (float(pw.St_c(h)), float(pw.St_s(h, e))):
        below, at, above = (simulate_chain(St * (1 + k), h_min=h, e_dry=e, record=False, **kw)
                            for k in (-1e-12, 0.0, 1e-12))
        assert {below.reason, at.reason, above.reason} == {"certified"}
        assert (at.outcome, at.e) == (below.outcome, below.e) == ("FA", (0.0,))
        assert above.e[0] < 1e-10
    assert above.outcome == "FS" and above.e[0] > 0.0
