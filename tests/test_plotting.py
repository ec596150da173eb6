"""Plotting builds Figures without pyplot and without touching the backend; the drawings read at a
glance (one seamless region per outcome, no invisible coinciding lines)."""
import subprocess
import sys

import numpy as np
import pandas as pd

from stokescradle import plotting


def test_importing_the_package_sets_no_backend_and_loads_no_pyplot():
    code = ("import sys, pkgutil, importlib, matplotlib, stokescradle\n"
            "for m in pkgutil.iter_modules(stokescradle.__path__):\n"
            "    if m.name != '__main__': importlib.import_module('stokescradle.' + m.name)\n"
            "assert matplotlib.get_backend() == 'svg', matplotlib.get_backend()\n"
            "assert 'matplotlib.pyplot' not in sys.modules\n")
    out = subprocess.run([sys.executable, "-c", code], env={"MPLBACKEND": "svg", "PATH": ""},
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_a_drawing_shows_itself_as_a_deterministic_png():
    fig = plotting.Drawing(figsize=(2, 2))
    fig.subplots().plot([0, 1], [0, 1])
    png = fig._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png == fig._repr_png_()


def _map():
    rows = []
    for y in np.linspace(0.0, 1.0, 5):
        edge = 4.0 + y
        rows += [dict(y=y, St_lo=3.0, St_hi=edge, outcome="FA"), dict(y=y, St_lo=edge, St_hi=8.0, outcome="NC")]
    rows.append(dict(y=1.2, St_lo=3.0, St_hi=8.0, outcome="FA"))         # NC ends between two lines
    return pd.DataFrame(rows), dict(kind="map", y={"name": "y"})


def test_a_map_is_one_patch_per_outcome_covering_the_whole_plane():
    df, cfg = _map()
    ax = plotting.draw(df, cfg).axes[0]
    patches = [p for p in ax.patches if p.get_label() in ("FA", "NC")]
    assert sorted(p.get_label() for p in patches) == ["FA", "NC"]
    area = 0.0
    for p in patches:
        for poly in p.get_path().to_polygons():
            x, y = poly[:, 0], poly[:, 1]
            signed = 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
            assert signed > 0                      # every piece counter-clockwise: no seams
            area += signed
    assert np.isclose(area, 5.0 * 1.2)            # St 3..8 by y 0..1.2, no gap, no overlap


def test_a_quantity_zero_on_every_curve_is_drawn_once_and_said_so():
    St = np.linspace(1, 5, 5)
    df = pd.concat([pd.DataFrame(dict(curve=c, St=St, e12=0.0, e23=St / 10 * k, outcome="NC"))
                    for k, c in enumerate(("a", "b", "c"), 1)])
    ax = plotting.draw(df, dict(kind="restitution")).axes[0]
    labels = [line.get_label() for line in ax.get_lines()]
    assert labels.count("$e_{12} = 0$ on every curve") == 1
    assert not any(lab.startswith("$e_{12}$ (") for lab in labels)


def test_stability_states_what_never_fails_instead_of_drawing_zeros():
    rows = []
    for grid in ("fig14", "fig08"):
        for m, settings in (("RK2 (paper)", (0.02, 0.01)), ("RK4 fixed", (0.02, 0.01)), ("DOP54", (1e-6, 1e-8))):
            for s in settings:
                fixed = m != "DOP54"
                bad = 0.5 if fixed and s == 0.02 else 0.0
                early = (0.4 if s == 0.02 else 0.5) if fixed and grid == "fig14" else 0.0
                rows.append(dict(grid=grid, method=m, setting=s, points=10, T=25.0 if fixed else np.inf,
                                 misclassified=bad, stopped_early=early, missed_contact=bad, gap_nonpositive=0.0,
                                 separation_missed_or_late=0.0, undetermined=0.0))
    fig = plotting.stability(pd.DataFrame(rows))
    texts = " ".join(t.get_text() for t in fig.texts)
    assert "0 failures of any kind" in texts and "gap ≤ 0" in texts
    # wrong only because the run stopped at T: stated with its range, not drawn as a step failure
    assert "read at T = 25, 40–50 % of figure 14's and 0 % of figure 8's points" in texts
    heat = fig.axes[0].images[0].get_array()
    assert heat.shape == (4, 2)                    # 2 fixed methods x 2 kinds that occur, 2 steps
    assert not any("stopped" in t.get_text() for t in fig.axes[0].get_yticklabels())
