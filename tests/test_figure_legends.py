"""Figures a reader can read: no legend over data (legend boxes against every drawn point, in
display coordinates of the Figure the plotting function returns), the paper's names and units in
the legends, and figures 17 and 18's thick and thin lines as their captions say (read on the PDF)."""
import pathlib
import re
import zlib

import numpy as np
import pandas as pd
import pytest
import yaml
from matplotlib.backends.backend_agg import FigureCanvasAgg

from stokescradle import closed_tables, figures, plot_chains, plotting
from stokescradle.io import write_plot

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())
FIGS = CONFIG["figures"]


def _points(line):
    """The drawn points of a line, densely along its segments (a segment can cross a box with
    both ends outside it), in display coordinates, clipped to its axes."""
    xy = line.get_transform().transform(np.asarray(line.get_xydata(), float))
    xy = xy[np.isfinite(xy).all(axis=1)]
    if len(xy) > 1 and line.get_linestyle() not in ("None", "", " "):
        s = np.linspace(0.0, 1.0, 40)[:, None, None]
        xy = (xy[:-1] * (1 - s) + xy[1:] * s).reshape(-1, 2)
    box = line.axes.bbox
    inside = (xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1) & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1)
    return xy[inside]


def covered(fig):
    """(legend's first label, artist label) for every drawn artist a legend box covers."""
    FigureCanvasAgg(fig)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()] + list(fig.legends)
    hits = []
    for leg in legends:
        box = leg.get_window_extent(renderer)
        name = leg.get_texts()[0].get_text()
        for ax in fig.axes:
            for line in ax.get_lines():
                p = _points(line)
                if ((p[:, 0] > box.x0) & (p[:, 0] < box.x1) & (p[:, 1] > box.y0) & (p[:, 1] < box.y1)).any():
                    hits.append((name, line.get_label()))
            for art in list(ax.patches) + list(ax.collections) + list(ax.images):
                ext = art.get_window_extent(renderer)
                if ext.width > 0 and ext.height > 0 and ext.overlaps(box) and ax.bbox.overlaps(box):
                    hits.append((name, art.get_label()))
    return hits


SIMULATED = ["fig03", "fig04", "fig09", "fig13"]
CLOSED = ["fig10", "fig11", "fig12", "fig16"]


@pytest.mark.parametrize("name", SIMULATED + CLOSED)
def test_no_legend_covers_data_in_the_paper_figures(name):
    cfg = FIGS[name]
    df = figures.table(cfg, CONFIG["solver"]) if name in SIMULATED else closed_tables.table(cfg)
    fig = plotting.draw(df, cfg, cfg["caption"])
    assert fig.axes[0].get_legend() is not None
    assert covered(fig) == []


def test_the_h23_curves_of_figure_13_were_covered_by_the_old_legend_place():
    """The test can fail: the legend where it was (upper left, inside) covers figure 13's curves."""
    cfg = FIGS["fig13"]
    fig = plotting.draw(figures.table(cfg, CONFIG["solver"]), cfg, cfg["caption"])
    fig.axes[0].legend(fontsize=7, ncol=2, loc="upper left")
    assert any("h_{23}" in label for _, label in covered(fig))


def _restitution(cfg):
    St = np.linspace(cfg["St"]["start"], cfg["St"]["stop"], 12)
    return pd.concat([pd.DataFrame(dict(curve=c["label"], St=St, e12=np.linspace(0.0, 0.9, 12) / (k + 1),
                                        e23=np.linspace(0.9, 0.0, 12) / (k + 1), e12_s=np.nan, outcome="NC"))
                      for k, c in enumerate(cfg["curves"])])


def _map():
    rows = []
    for y in np.linspace(0.01, 0.1, 4):
        rows += [dict(h_min=y, St_lo=2.0, St_hi=5.0 + 10 * y, outcome="FA"),
                 dict(h_min=y, St_lo=5.0 + 10 * y, St_hi=12.0, outcome="NC")]
    return pd.DataFrame(rows)


@pytest.mark.parametrize("name", ["fig05", "fig06", "fig07", "fig17", "fig18"])
def test_no_legend_covers_the_restitution_curves(name):
    cfg = FIGS[name]
    assert covered(plotting.draw(_restitution(cfg), cfg, cfg["caption"])) == []


@pytest.mark.parametrize("name", ["fig08", "fig14"])
def test_no_legend_covers_a_map(name):
    cfg = dict(FIGS[name], y=dict(FIGS[name]["y"], name="h_min"))
    assert covered(plotting.draw(_map(), cfg, cfg["caption"])) == []


def test_no_legend_covers_the_chain_figures():
    St = np.geomspace(1.0, 100.0, 9)
    e = lambda e_dry: e_dry * (1 - 3 / St).clip(0)
    wall = pd.concat([pd.DataFrame(dict(e_dry=d, St=St, e_closed=e(d), e_sim=e(d))) for d in (1.0, 0.5)])
    assert covered(plot_chains.draw("wall", wall, {}, "caption")) == []
    striker = _map().rename(columns={"h_min": "ratio"})
    cfg = dict(CONFIG["chains"]["striker"])
    assert covered(plot_chains.draw("striker", striker, cfg, cfg["caption"])) == []


def test_legends_name_things_as_the_paper_does():
    """µm, not um; the symbol hat-h_min, not "h_min = 0.005"; the experiment, not a preset id."""
    labels = []
    for name in ("fig07", "fig17"):
        ax = plotting.draw(_restitution(FIGS[name]), FIGS[name]).axes[0]
        labels += [t.get_text() for t in ax.get_legend().get_texts()]
    ax = plotting.draw(closed_tables.table(FIGS["fig16"]), FIGS["fig16"]).axes[0]
    labels += [t.get_text() for t in ax.get_legend().get_texts()]
    text = " ".join(labels)
    assert r"($\hat h_{min} = 0.005$)" in text and r"($h_{23}^0 = 10$ µm)" in text
    assert "stainless steel, 12 Pa s oil" in text and "chrome steel, 5.1 Pa s oil" in text
    assert not re.search(r"\bum\b|h_min =|fig16-", text)


def _pdf_widths(path):
    """Stroke widths (the PDF ``w`` operator) in the page content of a matplotlib PDF."""
    raw = path.read_bytes()
    widths = []
    for stream in re.findall(rb"stream\r?\n(.*?)\r?\nendstream", raw, re.S):
        try:
            text = zlib.decompress(stream)
        except zlib.error:
            continue
        widths += [float(w) for w in re.findall(rb"(?<![\w.])(\d+(?:\.\d+)?) w\b", text)]
    return widths


@pytest.mark.parametrize("name", ["fig17", "fig18"])
def test_figures_17_and_18_draw_10_um_thick_and_20_um_thin(name, tmp_path):
    cfg = FIGS[name]
    assert "10 µm (thick lines) and 20 µm (thin lines)" in cfg["caption"]
    fig = plotting.draw(_restitution(cfg), cfg, cfg["caption"])
    width = {line.get_label(): line.get_linewidth() for line in fig.axes[0].get_lines()}
    assert width[r"$e_{12}$ ($h_{23}^0 = 10$ µm)"] == width[r"$e_{23}$ ($h_{23}^0 = 10$ µm)"] == 2.6
    assert width[r"$e_{12}$ ($h_{23}^0 = 20$ µm)"] == width[r"$e_{23}$ ($h_{23}^0 = 20$ µm)"] == 1.0
    write_plot(fig, tmp_path / "f.pdf")
    widths = _pdf_widths(tmp_path / "f.pdf")
    assert widths.count(2.6) >= 2 and widths.count(1.0) >= 2       # as drawn, on the page


def test_curves_that_differ_in_more_than_the_gap_keep_one_width():
    cfg = FIGS["fig07"]
    fig = plotting.draw(_restitution(cfg), cfg)
    assert {line.get_linewidth() for line in fig.axes[0].get_lines()} == {1.5}
