"""Figures of the capillary studies (:mod:`stokescradle.capillary`): drawing only, from their tables."""
from __future__ import annotations

import math

import matplotlib.lines
import matplotlib.patches
import numpy as np

from .names import SYMBOL
from .plotting import FILL, HATCH, HATCH_COLOR, colors, finish, legend_beside, map_boundaries, map_regions, new_figure

MOVED = "#e7298a"        # a cell whose outcome the bridge changes, and the paper's boundaries under it


def _Ca(Ca):
    return r"$Ca = \infty$ (the paper)" if math.isinf(Ca) else rf"$Ca = {Ca:g}$"


def St_s(df, cfg, caption=None):
    """Top: St_s against Ca per e_dry, the paper's Ca -> inf value (5.11) dashed.  Bottom: the
    relative excess St_s / St_s(5.11) - 1 on log axes, which shows the approach to the paper."""
    fig, (top, bot) = new_figure((7.4, 6.6), caption, nrows=2, sharex=True)
    for c, (e_dry, d) in zip(colors(df["e_dry"].nunique()), df.groupby("e_dry", sort=False)):
        ok = d[d["St_s"].notna()]
        top.plot(ok["Ca"], ok["St_s"], "o-", color=c, ms=3, lw=1.3, label=rf"$St_s(Ca)$, $e_{{dry}} = {e_dry:g}$")
        top.axhline(d["St_s_paper"].iloc[0], color=c, ls="--", lw=1.0,
                    label=rf"(5.11), $Ca \to \infty$: {d['St_s_paper'].iloc[0]:.4f}")
        q = ok[ok["quoted"]]
        top.plot(q["Ca"], q["St_s"], "s", mfc="none", color=c, ms=7)
        bot.loglog(ok["Ca"], ok["ratio"] - 1.0, "o-", color=c, ms=3, lw=1.3, label=rf"$e_{{dry}} = {e_dry:g}$")
        bad = d[d["St_s"].isna()]
        if len(bad):
            top.plot(bad["Ca"], bad["St_s_paper"], "x", color=FILL["undetermined"], ms=7, label="undetermined")
    top.plot([], [], "s", mfc="none", color="k", ms=7, label="quoted in the caption")
    ref = df[df["St_s"].notna()].sort_values("Ca")
    Ca = np.geomspace(ref["Ca"].iloc[len(ref) // 2], ref["Ca"].max(), 2)
    r0 = (ref["ratio"] - 1.0).iloc[-1]
    bot.loglog(Ca, r0 * (Ca / Ca[-1]) ** -0.6, "k:", lw=1.0, label=r"slope $-3/5$")
    top.set(xscale="log", ylabel=r"$St_s$ (isolated equal pair)")
    top.set_title(rf"critical Stokes number for separation, $\hat h_{{min}} = {cfg['h_min']:g}$", fontsize=9)
    bot.set(xlabel=r"$Ca = 3\mu a v_r / (\sigma h_0)$", ylabel=r"$St_s / St_s^{(5.11)} - 1$")
    legend_beside(top, fontsize=7.5)
    legend_beside(bot, fontsize=7.5)
    return finish(fig, caption)


def _moved(ax, cells, y):
    """Crosses on the grid cells whose outcome differs from the paper's."""
    m = cells[cells["outcome"] != cells["outcome_paper"]]
    ax.plot(m["St"], m[y], "x", color=MOVED, ms=3.5, mew=0.9)


def _outcome_handles(outcomes):
    return [matplotlib.patches.Patch(facecolor=FILL[o], hatch=HATCH.get(o), edgecolor=HATCH_COLOR.get(o, "k"),
                                     lw=0, label=o) for o in FILL if o in outcomes]


def maps(df, cfg, y, caption=None):
    """The map at each Ca side by side (the paper's, Ca = inf, last); crosses: the grid cells whose
    outcome the bridge changes."""
    Cas = list(dict.fromkeys(df["Ca"]))
    fig, axes = new_figure((3.0 * len(Cas) + 1.6, 4.4), caption, ncols=len(Cas), sharey=True, squeeze=False)
    for ax, Ca in zip(axes[0], Cas):
        d = df[df["Ca"] == Ca]
        map_regions(ax, d[d["kind"] == "segment"], y)
        _moved(ax, d[d["kind"] == "cell"], y)
        ax.set_title(_Ca(Ca), fontsize=9)
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    handles = _outcome_handles(set(df["outcome"].dropna()))
    handles += [matplotlib.lines.Line2D([], [], ls="", marker="|", color="#d95f02", label="bisected boundary"),
                matplotlib.lines.Line2D([], [], ls="", marker="x", color=MOVED, label="cell changed\nagainst the paper")]
    legend_beside(axes[0][-1], handles=handles, fontsize=7.5, edgecolor="k")
    return finish(fig, caption)


def overlay(df, cfg, y, caption=None):
    """The map at the one finite Ca of ``cfg``, the paper's boundaries (Ca = inf) dashed over it."""
    Ca = float(cfg["Ca"][0])
    fig, ax = new_figure((7.8, 4.8), caption)
    d = df[df["Ca"] == Ca]
    map_regions(ax, d[d["kind"] == "segment"], y)
    _moved(ax, d[d["kind"] == "cell"], y)
    paper = df[(df["Ca"] == math.inf) & (df["kind"] == "segment")]
    map_boundaries(ax, paper, y, color=MOVED, lw=1.4, ls="--")
    ax.set_title(rf"{_Ca(Ca)}; dashed: the boundaries at $Ca = \infty$", fontsize=9)
    handles = _outcome_handles(set(df["outcome"].dropna()))
    handles += [matplotlib.lines.Line2D([], [], ls="", marker="|", color="#d95f02", label=f"bisected boundary, {_Ca(Ca)}"),
                matplotlib.lines.Line2D([], [], ls="--", color=MOVED, lw=1.4, label=r"boundary at $Ca = \infty$"),
                matplotlib.lines.Line2D([], [], ls="", marker="x", color=MOVED, label="cell changed\nagainst the paper")]
    legend_beside(ax, handles=handles, fontsize=7.5, edgecolor="k")
    ax.set_ylabel(SYMBOL.get(y, y))
    return finish(fig, caption)


PLOTS = {"St_s": St_s, "map": maps, "fig14": overlay}


def draw(name, df, cfg, y=None, caption=None):
    """The capillary figure ``name`` from its table (``y``: a map's other parameter)."""
    return St_s(df, cfg, caption) if name == "St_s" else PLOTS[name](df, cfg, y, caption)
