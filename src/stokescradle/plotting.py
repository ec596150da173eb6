"""Figures from the tables of :mod:`stokescradle.figures`; drawing only, no computing.

Each function returns a :class:`Drawing` (a ``matplotlib.figure.Figure`` built without pyplot,
so importing this module changes no backend and a notebook's inline display keeps working);
:func:`stokescradle.io.write_plot` writes it without dates, so a PDF is byte-identical on a rerun.
"""
from __future__ import annotations

import io
import math

import matplotlib
import matplotlib.lines
import matplotlib.patches
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import PathPatch
from matplotlib.path import Path

from .names import SYMBOL, figure_name
from .scores import wrong_fraction

FILL = {"FA": "#222222", "NC": "#7a9cc6", "RNC": "#9e9e9e", "FS": "#fff3c4", "FS/FA": "#5a3d2b",
        "FS/NC": "#cfe3f5", "FS/RNC": "#e3d2a5", "undetermined": "#e41a1c"}
HATCH = {"FS/FA": "//", "FS/RNC": "..", "FS/NC": "\\\\"}
HATCH_COLOR = {"FS/FA": "#d9c7b8", "FS/RNC": "#6b5a2a", "FS/NC": "#4a6f95"}
CAPTION_PT = 7          # caption font size (points); DejaVu Sans averages 0.55 em a character


class Drawing(Figure):
    """A figure that shows itself as a PNG in a notebook (``_repr_png_``), with no pyplot."""

    def _repr_png_(self):
        buf = io.BytesIO()
        self.savefig(buf, format="png", dpi=110, metadata={"Software": None})
        return buf.getvalue()


def new_canvas(figsize, caption):
    """An empty figure with its caption along the bottom."""
    fig = Drawing(figsize=figsize)
    if caption:
        fig.text(0.01, 0.005, caption, fontsize=CAPTION_PT, ha="left", va="bottom", wrap=True)
    return fig


def new_figure(figsize, caption, **kw):
    fig = new_canvas(figsize, caption)
    return fig, fig.subplots(**kw)


def legend_beside(ax, **kw):
    """The legend of ``ax`` outside it, to the right: the curves of these figures cross the whole
    axes (gaps rise from 0 to past 1, maps fill the plane), so any place inside hides data."""
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kw)


def caption_room(fig, caption):
    """The fraction of the figure's height its wrapped caption takes (lines estimated from its
    length, so that a long caption never runs into the axis labels above it)."""
    if not caption:
        return 0.0
    width, height = fig.get_size_inches()
    lines = math.ceil(len(caption) * 0.55 * CAPTION_PT / 72 / (0.97 * width))
    return min(0.4, (lines * 1.25 * CAPTION_PT / 72 + 0.12) / height)


def finish(fig, caption):
    fig.tight_layout(rect=(0, caption_room(fig, caption), 1, 1))
    return fig


def colors(n):
    return matplotlib.colormaps["viridis"](np.linspace(0.0, 0.85, max(n, 1)))


def gaptime(df, cfg, caption=None):
    fig, ax = new_figure((8.2, 4.4), caption)
    sts = list(dict.fromkeys(df["St"]))
    for c, St in zip(colors(len(sts)), sts):
        d = df[df["St"] == St]
        out = d["outcome"].iloc[0]
        ax.plot(d["t"], d["h12"], color=c, lw=1.4, label=rf"$St={St:g}$ ({out}): $\hat h_{{12}}$")
        ax.plot(d["t"], d["h23"], color=c, lw=1.4, ls="--", label=rf"$St={St:g}$: $\hat h_{{23}}$")
    ax.axhline(1.0, color="k", lw=0.8, ls=":", label=r"separation $\hat h = 1$")
    hf23 = cfg["scenes"][0].get("hf23", 1.0)
    if hf23 != 1.0:
        ax.axhline(hf23, color="0.4", lw=0.8, ls="-.", label=rf"2–3 film edge $\hat h_{{23}}^f={hf23:g}$")
    ax.set(xlabel=r"$\hat t$", ylabel=r"$\hat h_{12}$, $\hat h_{23}$", xlim=(0, cfg["t_max"]), ylim=(0, None))
    legend_beside(ax, fontsize=7)
    return finish(fig, caption)


def _widths(curves):
    """Line width per curve: curves that differ only in the initial 2-3 gap (figures 17, 18) are
    told apart by width as the paper draws them, the nominal (smallest) gap thick, the others thin."""
    gaps = [c.get("h23_0_um") for c in curves]
    rest = {tuple(sorted((k, v) for k, v in c.items() if k not in ("label", "h23_0_um"))) for c in curves}
    if len(curves) < 2 or None in gaps or len(set(gaps)) < len(gaps) or len(rest) > 1:
        return [1.5] * len(curves)
    return [2.6 if g == min(gaps) else 1.0 for g in gaps]


def restitution(df, cfg, caption=None):
    """e12 and e23 against St per curve; a quantity that is zero on every curve is drawn once and
    said so in the legend, rather than as coinciding lines hidden under each other."""
    fig, ax = new_figure((8.2, 4.4), caption)
    curves = list(dict.fromkeys(df["curve"]))
    widths = _widths(cfg["curves"]) if len(cfg.get("curves", ())) == len(curves) else [1.5] * len(curves)
    for col, ls in (("e12", "-"), ("e23", "--")):
        if len(curves) > 1 and not df[col].any():
            ax.plot(df["St"][df["curve"] == curves[0]], np.zeros((df["curve"] == curves[0]).sum()), color="0.3",
                    lw=1.5, ls=ls, label=rf"$e_{{{col[1:]}}} = 0$ on every curve")
    for c, lw, name in zip(colors(len(curves)), widths, curves):
        d = df[df["curve"] == name]
        tag = "" if len(curves) == 1 else f" ({name})"
        for col, ls in (("e12", "-"), ("e23", "--")):
            if len(curves) == 1 or df[col].any():
                ax.plot(d["St"], d[col], color=c, lw=lw, ls=ls, label=rf"$e_{{{col[1:]}}}${tag}")
        if cfg.get("show_e12_s"):
            ax.plot(d["St"], d["e12_s"], color=c, lw=1.0, ls=":", label=r"$e_{12}^s$ (temporary)")
            band = d[(d["outcome"] == "FA") & d["e12_s"].notna()]
            if len(band):
                ax.axvspan(band["St"].min(), band["St"].max(), color="0.85", zorder=0,
                           label="1-2 separates, then re-agglomerates")
    ax.set(xlabel=r"$St$", ylabel=r"$e_{12}$, $e_{23}$", ylim=(0, None))
    if cfg.get("experiments_note"):
        ax.plot([], [], " ", label="experimental points: not in the paper's text")
    legend_beside(ax, fontsize=7)
    return finish(fig, caption)


def _runs(lines):
    """Maximal runs of consecutive grid lines that cross the same sequence of outcomes."""
    runs, start = [], 0
    for i in range(1, len(lines) + 1):
        if i == len(lines) or list(lines[i][1]["outcome"]) != list(lines[start][1]["outcome"]):
            runs.append(lines[start:i])
            start = i
    return runs


def _map_regions(lines):
    """(xs, ys, outcome) polygons: inside a run each region is one polygon through its bisected
    edges on every line of the run (no seams along grid lines, boundaries straight between
    lines); between runs, each line's segments fill half the band on its side."""
    polys = []
    runs = _runs(lines)
    for run in runs:
        ys = [y for y, _ in run]
        lo = np.array([g["St_lo"].to_numpy() for _, g in run])
        hi = np.array([g["St_hi"].to_numpy() for _, g in run])
        for k, out in enumerate(run[0][1]["outcome"]):
            polys.append((list(lo[:, k]) + list(hi[::-1, k]), ys + ys[::-1], out))
    for a, b in zip(runs, runs[1:]):
        (ya, ga), (yb, gb) = a[-1], b[0]
        ym = 0.5 * (ya + yb)
        for yv, g in ((ya, ga), (yb, gb)):
            for r in g.itertuples(index=False):
                polys.append(([r.St_lo, r.St_hi, r.St_hi, r.St_lo], [yv, yv, ym, ym], r.outcome))
    return polys, runs


def _ccw_path(xs, ys):
    v = np.column_stack([xs, ys])
    area = np.dot(v[:, 0], np.roll(v[:, 1], -1)) - np.dot(v[:, 1], np.roll(v[:, 0], -1))
    v = v if area >= 0 else v[::-1]
    return Path(np.vstack([v, v[:1]]), closed=True)


def _boundaries(ax, lines, runs, color, lw=1.0, ticks=True, ls="-"):
    """The bisected boundaries of a map: joined from line to line while the sequence is kept,
    and (``ticks``) marked on every line."""
    for run in runs:
        if len(run) > 1:
            ys = [yv for yv, _ in run]
            for k in range(1, len(run[0][1])):
                ax.plot([g["St_lo"].iloc[k] for _, g in run], ys, color=color, lw=lw, ls=ls)
    if ticks:
        for yv, g in lines:
            ax.plot(g["St_lo"].iloc[1:], np.full(len(g) - 1, yv), "|", color=color, ms=5)


def map_boundaries(ax, df, y, color="k", lw=1.0, ls="-", label=None):
    """The bisected boundaries alone of a map figure's table ``df`` (other parameter ``y``), joined
    from line to line: to overlay one map's boundaries on another; ``label`` names them once."""
    lines = [(yv, g.sort_values("St_lo")) for yv, g in df.groupby(y)]
    _boundaries(ax, lines, _runs(lines), color, lw=lw, ticks=False, ls=ls)
    if label:
        ax.plot([], [], color=color, lw=lw, ls=ls, label=label)


def map_regions(ax, df, y, boundary="#d95f02", ticks=True):
    """An exact map's regions (filled, hatched, labelled) and its bisected boundaries on ``ax``,
    from a map figure's table ``df`` whose other parameter is ``y``."""
    lines = [(yv, g.sort_values("St_lo")) for yv, g in df.groupby(y)]
    polys, runs = _map_regions(lines)
    # one compound path per outcome, every piece counter-clockwise: abutting pieces of one path are
    # then filled (and hatched) as one region, so no antialiasing seam shows where they meet
    for out in dict.fromkeys(o for _, _, o in polys):
        pieces = [_ccw_path(xs, ys) for xs, ys, o in polys if o == out]
        ax.add_patch(PathPatch(Path.make_compound_path(*pieces), facecolor=FILL[out], lw=0, hatch=HATCH.get(out),
                               hatchcolor=HATCH_COLOR.get(out, "k"), label=out))
    _boundaries(ax, lines, runs, boundary, ticks=ticks)
    ax.set(xlabel=r"$St$", ylabel=SYMBOL.get(y, y), xlim=(df["St_lo"].min(), df["St_hi"].max()),
           ylim=(lines[0][0], lines[-1][0]))


def outcome_map(df, cfg, caption=None):
    fig, ax = new_figure((7.6, 4.6), caption)
    map_regions(ax, df, cfg["y"]["name"])
    ax.plot([], [], "|", color="#d95f02", label="bisected boundary")
    legend_beside(ax, fontsize=8, edgecolor="k")
    return finish(fig, caption)


def _pair_family(df, key, keylabel, solid, dashed, caption, **axes):
    """Closed-form curves against St/St_s: per value of ``key`` a solid and a dashed curve
    (columns and legend labels given as (column, label) pairs)."""
    fig, ax = new_figure((8.2, 4.4), caption)
    vals = list(dict.fromkeys(df[key]))
    for c, v in zip(colors(len(vals)), vals):
        d = df[df[key] == v]
        for (col, lab), ls in ((solid, "-"), (dashed, "--")):
            ax.plot(d["St_over_St_s"], d[col], color=c, lw=1.4, ls=ls, label=rf"{lab}, {keylabel}$={v:g}$")
    ax.set(xlabel=r"$St/St_s$", **axes)
    legend_beside(ax, fontsize=7)
    return finish(fig, caption)


def closed_times(df, cfg, caption=None):
    return _pair_family(df, "h_min", r"$\hat h_{min}$", ("t_c", r"$\hat t_c$"), ("t_s", r"$\hat t_s$"), caption,
                        ylabel=r"$\hat t_c$, $\hat t_s$", yscale="log", ylim=(0.8, 30))


def closed_restitution(df, cfg, caption=None):
    return _pair_family(df, "e_dry", r"$e_{dry}$", ("e12", r"$e_{12}$"), ("e23", r"$e_{23}$"), caption,
                        ylabel=r"$e_{12}$, $e_{23}$", ylim=(0, 1))


def closed_regimes(df, cfg, caption=None):
    return _pair_family(df, "e_dry", r"$e_{dry}$", ("d23_branch_512", "(5.12)"), ("d23_branch_521", "(5.21)"),
                        caption, ylabel=r"$\hat d_{23}^{\,0}$", ylim=(0, cfg.get("d23_max", 6)))


#: the experiments of the presets (§6.4: Donahue et al. 2010b), as the paper's captions name them
EXPERIMENT = {"fig16-stainless": "stainless steel, 12 Pa s oil", "fig16-chrome": "chrome steel, 5.1 Pa s oil",
              "fig17-chrome": "chrome steel, 12 Pa s oil", "fig18-chrome": "chrome steel, 5.1 Pa s oil"}


def glass(df, cfg, caption=None):
    fig, ax = new_figure((8.6, 4.4), caption)
    names = list(dict.fromkeys(df["preset"]))
    for c, name in zip(colors(len(names)), names):
        d = df[df["preset"] == name]
        who = EXPERIMENT.get(name, name)
        ax.plot(d["St"], d["e12_glass"], color=c, lw=1.5,
                label=rf"{who}: $h_{{min}}=h_g$ (6.4), $St_s={d['St_s'].iloc[0]:.2f}$")
        ax.plot(d["St"], d["e12_fixed"], color=c, lw=1.2, ls="--",
                label=rf"{who}: $h_{{min}}$ fixed at its $St_s$ value")
    ax.plot([], [], " ", label="experiments of Donahue et al. (2010b): not in the paper's text")
    ax.set(xlabel=r"$St$", ylabel=r"$e$", ylim=(0, 1))
    legend_beside(ax, fontsize=7)
    return finish(fig, caption)


def draw(df, cfg, caption=None):
    """The paper figure of kind ``cfg["kind"]`` from its table."""
    return {"gaptime": gaptime, "restitution": restitution, "map": outcome_map, "closed_times": closed_times,
            "closed_restitution": closed_restitution, "closed_regimes": closed_regimes,
            "glass": glass}[cfg["kind"]](df, cfg, caption)


#: the work-precision scenes of :mod:`stokescradle.precision`, as its docstring describes them
SCENE_TITLE = {"isolated": r"isolated pair, $St = 6$", "fig03_St8": r"figure 3, $St = 8$",
               "fig13_St10": r"figure 13, $St = 10$", "near_critical": r"$St = St_s\,(1 + 10^{-3})$",
               "small_gap": r"$\hat h_{min} = 0.005$, $St = 20$"}
MARK = {"RK2 (paper)": "s", "RK4 fixed": "D", "DOP54": "o", "DOP54, 1-D integrated": "*", "RK45": "^",
        "DOP853": "v", "LSODA": "P", "Radau": "X"}


def work_precision(df, caption=None):
    """Wall time against error, one panel per scene on a grid of three columns; the legend takes
    the spare panel (or sits above when there is none)."""
    scenes = list(dict.fromkeys(df["scene"]))
    ncols = min(3, len(scenes))
    nrows = -(-len(scenes) // ncols)
    fig, axes = new_figure((3.4 * ncols, 3.0 * nrows + 0.6), caption, nrows=nrows, ncols=ncols, squeeze=False)
    axes = axes.ravel()
    methods = list(dict.fromkeys(df["method"]))
    palette = dict(zip(methods, matplotlib.colormaps["tab10"](np.arange(len(methods)))))
    for ax, sc in zip(axes, scenes):
        d = df[df["scene"] == sc]
        for m in methods:
            g = d[d["method"] == m]
            # a run that produced no e (the method failed) is drawn at 100 % error, ringed
            failed = g["err_e12"].isna() | (g["err_e23"].isna() & d["err_e23"].notna().any())
            err = g[["err_e12", "err_e23"]].max(axis=1).where(~failed, 1.0).clip(lower=1e-16)
            ax.loglog(err, g["wall"], marker=MARK.get(m, "o"), color=palette[m], ms=4, lw=1, label=m)
            bad = failed | ~g["outcome_right"].astype(bool)
            ax.loglog(err[bad], g["wall"][bad], "o", mfc="none", mec="r", ms=9)
        ax.set(title=SCENE_TITLE.get(sc, sc), xlabel=r"relative error of $e_{12}$, $e_{23}$",
               ylabel="wall time per trajectory (s)")
    axes[0].plot([], [], "o", mfc="none", mec="r", label="wrong outcome or failed")
    handles = axes[0].get_legend_handles_labels()
    for ax in axes[len(scenes):]:
        ax.axis("off")
    if len(axes) > len(scenes):
        axes[-1].legend(*handles, fontsize=8, loc="center", frameon=False)
    else:
        fig.legend(*handles, fontsize=7, loc="upper center", ncol=5, frameon=False)
    return finish(fig, caption)


KINDS = {"misclassified": "wrong outcome at its T", "missed_contact": r"steps through $\hat h_{min}$",
         "separation_missed_or_late": "separation missed or late", "gap_nonpositive": "gap ≤ 0",
         "undetermined": "undetermined"}
FIXED = ("RK2 (paper)", "RK4 fixed")


def _failure_matrix(d, kinds):
    """Rows (fixed-step method, failure kind), columns step sizes (large first)."""
    fixed = d[d["method"].isin(FIXED)]
    steps = sorted(fixed["setting"].unique(), reverse=True)
    rows, labels = [], []
    for m in FIXED:
        g = fixed[fixed["method"] == m].set_index("setting")
        for k in kinds:
            rows.append([g.loc[s, k] for s in steps])
            labels.append(f"{m}: {KINDS[k]}")
    return np.array(rows), labels, steps


def _stopped_note(df):
    """The fixed-step runs' outcomes that are wrong only because the run stopped at its final time
    T (the converged run read at T gives the same), per grid: stated, since the step is not at fault."""
    fixed = df[df["method"].isin(FIXED)]
    parts = []
    for gname, d in fixed.groupby("grid", sort=False):
        lo, hi = 100 * d["stopped_early"].min(), 100 * d["stopped_early"].max()
        parts.append(f"{lo:.0f}" + ("" if round(lo) == round(hi) else f"–{hi:.0f}") + f" % of {figure_name(gname)}'s")
    T = ", ".join(f"{t:g}" for t in fixed["T"].unique())
    return (f"Stopped too early (not drawn): read at T = {T}, {' and '.join(parts)} points are wrong at every step, "
            "as the converged run read at the same T is: the final time's fault, not the step's.")


def stability(df, caption=None):
    """Where each method fails, read at a glance: per grid a heat map of the fraction of points
    by (fixed-step method, failure kind) and step size; the outcomes wrong only because a run
    stops at a final time, the adaptive methods' clean record and the failure kinds that never
    occur are stated in the note instead of drawn."""
    grids = list(dict.fromkeys(df["grid"]))
    kinds = [k for k in KINDS if (df[k] > 0).any()]
    never = [KINDS[k] for k in KINDS if k not in kinds]
    fig, axes = new_figure((3.2 + 3.0 * len(grids), 5.0), caption, ncols=len(grids), squeeze=False, sharey=True)
    for ax, gname in zip(axes[0], grids):
        d = df[df["grid"] == gname]
        mat, labels, steps = _failure_matrix(d, kinds)
        im = ax.imshow(mat, cmap="Reds", vmin=0, vmax=1, aspect="auto")
        for (i, j), v in np.ndenumerate(mat):
            ax.text(j, i, f"{100 * v:.0f}%", ha="center", va="center", fontsize=7,
                    color="w" if v > 0.55 else "k")
        ax.set_xticks(range(len(steps)), [f"{s:g}" for s in steps])
        ax.set_yticks(range(len(labels)), labels, fontsize=7.5)
        ax.set(xlabel=r"fixed step $\Delta \hat t$", title=f"{figure_name(gname)} scene, {d['points'].iloc[0]} points")
    adaptive = df[~df["method"].isin(FIXED)]
    clean = not adaptive[list(KINDS)].to_numpy().any()
    note = (f"Adaptive {' and '.join(adaptive['method'].unique())} (rtol {adaptive['setting'].min():g} to "
            f"{adaptive['setting'].max():g}): " + ("0 failures of any kind on every grid." if clean
                                                  else "failures, see the table."))
    if never:
        note += f" Never for any method: {', '.join(never)}."
    fig.suptitle("Where the fixed steps fail: fraction of points, by failure kind and step", fontsize=10)
    fig.text(0.5, 0.11 if caption else 0.03, _stopped_note(df) + "\n" + note, ha="center", va="bottom",
             fontsize=7.5, wrap=True)
    fig.subplots_adjust(left=0.25, right=0.9, bottom=0.34 if caption else 0.26, top=0.9, wspace=0.08)
    fig.colorbar(im, ax=axes[0].tolist(), label="fraction of points", fraction=0.04, pad=0.02)
    return fig


MODEL_COLOR = {"exact": "#222222", "sequential": "#1b9e77", "soft": "#7570b3"}


def _model_map(ax, d, exact_map, y_name):
    """One model's outcomes on the grid (cells), wrong points crossed, exact boundaries over it."""
    St, y = np.sort(d["St"].unique()), np.sort(d["y"].unique())
    dx, dy = (St[1] - St[0]) / 2, (y[1] - y[0]) / 2
    for r in d.itertuples(index=False):
        color = FILL.get(r.outcome, "#e41a1c")
        ax.add_patch(matplotlib.patches.Rectangle((r.St - dx, r.y - dy), 2 * dx, 2 * dy, lw=0.6,
                                                  facecolor=color, edgecolor=color))
    bad = d[d["outcome"] != d["exact_outcome"]]
    ax.plot(bad["St"], bad["y"], "x", color="#e41a1c", ms=4, mew=1.2)
    lines = [(yv, g.sort_values("St_lo")) for yv, g in exact_map.groupby(y_name)]
    _boundaries(ax, lines, _runs(lines), "k", lw=1.2, ticks=False)
    ax.set(xlim=(St[0] - dx, St[-1] + dx), ylim=(y[0] - dy, y[-1] + dy))


def pairwise_models(df, exact_maps, y_names, caption=None):
    """The approximate models against the exact one: per scene and model the outcome map (exact
    boundaries in black, wrong points crossed), e12 and e23 errors along St, the cost per
    collision, and the soft model's convergence with stiffness."""
    scenes = list(exact_maps)
    fig, axes = new_figure((4.0 * len(scenes) + 1.2, 11.0), caption, nrows=3, ncols=len(scenes), squeeze=False)
    m = df[df["panel"] == "map"]
    score = wrong_fraction(df).set_index(["scene", "model"])
    for j, sc in enumerate(scenes):
        for i, model in enumerate(("sequential", "soft")):
            ax = axes[i, j]
            _model_map(ax, m[(m["scene"] == sc) & (m["model"] == model)], exact_maps[sc], y_names[sc])
            w = score.loc[(sc, model)]
            ax.set(title=f"{figure_name(sc)} scene, {model}: {100 * w['wrong']:.0f} % wrong\n"
                         f"({100 * w['wrong_ultimate']:.0f} % without the FS/ prefix)",
                   xlabel=r"$St$", ylabel=SYMBOL.get(y_names[sc], y_names[sc]))
    outs = sorted(set(m["outcome"]) | set(m["exact_outcome"]))
    handles = [matplotlib.patches.Patch(facecolor=FILL.get(o, "#e41a1c"), label=o) for o in outs]
    handles += [matplotlib.lines.Line2D([], [], color="k", label="exact boundary"),
                matplotlib.lines.Line2D([], [], ls="", marker="x", color="#e41a1c", label="outcome wrong")]
    legend_beside(axes[0, -1], handles=handles, fontsize=6.5)
    _errors_panel(axes[2, 0], df[df["panel"] == "errors"])
    _cost_panel(axes[2, 1], df[df["panel"] == "cost"])
    _convergence_panel(axes[2, 2], df[df["panel"] == "convergence"])
    return finish(fig, caption)


def _errors_panel(ax, e):
    for model, g in e.groupby("model", sort=False):
        for col, ls in (("e12", "-"), ("e23", "--")):
            ax.semilogy(g["St"], (g[col] - g[f"{col}_exact"]).abs().clip(lower=1e-16), ls=ls,
                        color=MODEL_COLOR[model], label=rf"{model}: $|e_{{{col[1:]}}}$ error$|$")
    ax.set(xlabel=r"$St$", ylabel="absolute error",
           title=f"{figure_name(e['scene'].iloc[0])}:\n$e$ against the exact model")
    ax.legend(fontsize=6.5)


def _cost_panel(ax, c):
    cost = c.groupby("model", sort=False)["seconds_per_collision"].mean()
    ax.bar(cost.index, cost.to_numpy() * 1e6, color=[MODEL_COLOR[k] for k in cost.index])
    ax.set(yscale="log", ylabel=r"wall time per collision ($\mu$s)", title="cost per collision (same run)")
    for i, v in enumerate(cost.to_numpy()):
        ax.text(i, v * 1e6, f"{v * 1e6:.3g}", ha="center", va="bottom", fontsize=7)


def _convergence_panel(ax, c):
    ax.loglog(c["stiffness"], c["error"], "o-", color=MODEL_COLOR["soft"], label=r"soft: $|e_{12}/(5.11) - 1|$")
    k = c["stiffness"].to_numpy()
    ax.loglog(k, c["error"].iloc[0] * (k / k[0]) ** -0.5, "k:", lw=0.8, label=r"slope $-1/2$")
    ax.set(xlabel=r"contact stiffness $k$", ylabel=r"relative error of $e_{12}$",
           title="soft model, isolated pair\n" r"($St = 10$, $\hat h_{min} = 0.05$, $e_{dry} = 0.9$)")
    ax.legend(fontsize=6.5)
