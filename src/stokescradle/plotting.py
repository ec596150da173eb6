"""Figures from the tables of :mod:`stokescradle.figures`; drawing only, no computing."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FILL = {"FA": "#222222", "NC": "#7a9cc6", "RNC": "#9e9e9e", "FS": "#fff3c4", "FS/FA": "#5a3d2b",
        "FS/NC": "#cfe3f5", "FS/RNC": "#e3d2a5", "undetermined": "#e41a1c"}
HATCH = {"FS/FA": "//", "FS/RNC": "..", "FS/NC": "\\\\"}
HATCH_COLOR = {"FS/FA": "#d9c7b8", "FS/RNC": "#6b5a2a", "FS/NC": "#4a6f95"}
SYMBOL = {"h_min": r"$\hat h_{min}$", "d23": r"$\hat d_{23}^{\,0}$"}


def _save(fig, path, caption):
    fig.text(0.01, 0.005, caption, fontsize=7, ha="left", va="bottom", wrap=True)
    fig.savefig(path, metadata={"CreationDate": None, "ModDate": None, "Producer": None})
    plt.close(fig)


def _colors(n):
    return plt.get_cmap("viridis")(np.linspace(0.0, 0.85, max(n, 1)))


def gaptime(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    sts = list(dict.fromkeys(df["St"]))
    for c, St in zip(_colors(len(sts)), sts):
        d = df[df["St"] == St]
        out = d["outcome"].iloc[0]
        ax.plot(d["t"], d["h12"], color=c, lw=1.4, label=rf"$St={St:g}$ ({out}): $\hat h_{{12}}$")
        ax.plot(d["t"], d["h23"], color=c, lw=1.4, ls="--", label=rf"$St={St:g}$: $\hat h_{{23}}$")
    ax.axhline(1.0, color="k", lw=0.8, ls=":", label=r"separation $\hat h = 1$")
    hf23 = cfg["scenes"][0].get("hf23", 1.0)
    if hf23 != 1.0:
        ax.axhline(hf23, color="0.4", lw=0.8, ls="-.", label=rf"2-3 film edge $\hat h_{{23}}^f={hf23:g}$")
    ax.set(xlabel=r"$\hat t$", ylabel=r"$\hat h_{12}$, $\hat h_{23}$", xlim=(0, cfg["t_max"]), ylim=(0, None))
    ax.legend(fontsize=7, ncol=2, loc="upper left")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def restitution(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    curves = list(dict.fromkeys(df["curve"]))
    for c, name in zip(_colors(len(curves)), curves):
        d = df[df["curve"] == name]
        tag = "" if len(curves) == 1 else f" ({name})"
        ax.plot(d["St"], d["e12"], color=c, lw=1.5, label=rf"$e_{{12}}${tag}")
        ax.plot(d["St"], d["e23"], color=c, lw=1.5, ls="--", label=rf"$e_{{23}}${tag}")
        if cfg.get("show_e12_s"):
            ax.plot(d["St"], d["e12_s"], color=c, lw=1.0, ls=":", label=r"$e_{12}^s$ (temporary)")
            band = d[(d["outcome"] == "FA") & d["e12_s"].notna()]
            if len(band):
                ax.axvspan(band["St"].min(), band["St"].max(), color="0.85", zorder=0,
                           label="1-2 separates, then re-agglomerates")
    ax.set(xlabel=r"$St$", ylabel=r"$e_{12}$, $e_{23}$", ylim=(0, None))
    if cfg.get("experiments_note"):
        ax.plot([], [], " ", label="experimental points: not in the paper's text")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def outcome_map(df, cfg, path, caption):
    """Outcome regions between the grid lines: where two neighbouring lines cross the same
    sequence of outcomes, each region is the polygon through its bisected edges on both lines
    (so boundaries are straight between lines, not stepped); elsewhere each line's segments fill
    half the band on its side."""
    y = cfg["y"]["name"]
    lines = [(yv, g.sort_values("St_lo")) for yv, g in df.groupby(y)]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    seen = set()

    def patch(xs, ys, out):
        ax.fill(xs, ys, facecolor=FILL[out], edgecolor=FILL[out], lw=0.3, hatch=HATCH.get(out),
                hatchcolor=HATCH_COLOR.get(out, "k"), label=None if out in seen else out)
        seen.add(out)

    for (ya, a), (yb, b) in zip(lines, lines[1:]):
        if list(a["outcome"]) == list(b["outcome"]):
            for ra, rb in zip(a.itertuples(index=False), b.itertuples(index=False)):
                patch([ra.St_lo, ra.St_hi, rb.St_hi, rb.St_lo], [ya, ya, yb, yb], ra.outcome)
        else:
            ym = 0.5 * (ya + yb)
            for yv, g, y2 in ((ya, a, ym), (yb, b, ym)):
                for r in g.itertuples(index=False):
                    patch([r.St_lo, r.St_hi, r.St_hi, r.St_lo], [yv, yv, y2, y2], r.outcome)
    # the boundaries: the bisected edges, joined from line to line while the sequence is kept
    for (ya, a), (yb, b) in zip(lines, lines[1:]):
        if list(a["outcome"]) == list(b["outcome"]):
            for ea, eb in zip(a["St_lo"].iloc[1:], b["St_lo"].iloc[1:]):
                ax.plot([ea, eb], [ya, yb], color="#d95f02", lw=1.0)
    for yv, g in lines:
        ax.plot(g["St_lo"].iloc[1:], np.full(len(g) - 1, yv), "|", color="#d95f02", ms=5)
    ax.plot([], [], "|", color="#d95f02", label="bisected boundary")
    ax.set(xlabel=r"$St$", ylabel=SYMBOL.get(y, y), xlim=(df["St_lo"].min(), df["St_hi"].max()),
           ylim=(lines[0][0], lines[-1][0]))
    ax.legend(fontsize=8, loc="upper right", framealpha=0.9, edgecolor="k")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def _pair_family(df, key, keylabel, solid, dashed, path, caption, **axes):
    """Closed-form curves against St/St_s: per value of ``key`` a solid and a dashed curve
    (columns and legend labels given as (column, label) pairs)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    vals = list(dict.fromkeys(df[key]))
    for c, v in zip(_colors(len(vals)), vals):
        d = df[df[key] == v]
        for (col, lab), ls in ((solid, "-"), (dashed, "--")):
            ax.plot(d["St_over_St_s"], d[col], color=c, lw=1.4, ls=ls, label=rf"{lab}, {keylabel}$={v:g}$")
    ax.set(xlabel=r"$St/St_s$", **axes)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def closed_times(df, cfg, path, caption):
    _pair_family(df, "h_min", r"$\hat h_{min}$", ("t_c", r"$\hat t_c$"), ("t_s", r"$\hat t_s$"), path, caption,
                 ylabel=r"$\hat t_c$, $\hat t_s$", yscale="log", ylim=(0.8, 30))


def closed_restitution(df, cfg, path, caption):
    _pair_family(df, "e_dry", r"$e_{dry}$", ("e12", r"$e_{12}$"), ("e23", r"$e_{23}$"), path, caption,
                 ylabel=r"$e_{12}$, $e_{23}$", ylim=(0, 1))


def closed_regimes(df, cfg, path, caption):
    _pair_family(df, "e_dry", r"$e_{dry}$", ("d23_branch_512", "(5.12)"), ("d23_branch_521", "(5.21)"), path,
                 caption, ylabel=r"$\hat d_{23}^{\,0}$", ylim=(0, cfg.get("d23_max", 6)))


def glass(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    names = list(dict.fromkeys(df["preset"]))
    for c, name in zip(_colors(len(names)), names):
        d = df[df["preset"] == name]
        ax.plot(d["St"], d["e12_glass"], color=c, lw=1.5, label=rf"{name}: $h_{{min}}=h_g$ (6.4), $St_s={d['St_s'].iloc[0]:.2f}$")
        ax.plot(d["St"], d["e12_fixed"], color=c, lw=1.2, ls="--", label=rf"{name}: $h_{{min}}$ fixed at its $St_s$ value")
    ax.plot([], [], " ", label="experimental points: not in the paper's text")
    ax.set(xlabel=r"$St$", ylabel=r"$e$", ylim=(0, 1))
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def draw(df, cfg, path, caption):
    {"gaptime": gaptime, "restitution": restitution, "map": outcome_map, "closed_times": closed_times,
     "closed_restitution": closed_restitution, "closed_regimes": closed_regimes,
     "glass": glass}[cfg["kind"]](df, cfg, path, caption)


MARK = {"RK2 (paper)": "s", "RK4 fixed": "D", "DOP54": "o", "DOP54, 1-D integrated": "*", "RK45": "^",
        "DOP853": "v", "LSODA": "P", "Radau": "X"}


def work_precision(df, path, caption):
    scenes = list(dict.fromkeys(df["scene"]))
    fig, axes = plt.subplots(1, len(scenes), figsize=(3.3 * len(scenes), 3.6), sharey=True)
    methods = list(dict.fromkeys(df["method"]))
    colors = dict(zip(methods, plt.get_cmap("tab10")(np.arange(len(methods)))))
    for ax, sc in zip(np.atleast_1d(axes), scenes):
        d = df[df["scene"] == sc]
        for m in methods:
            g = d[d["method"] == m]
            # a run that produced no e (the method failed) is drawn at 100 % error, ringed
            failed = g["err_e12"].isna() | (g["err_e23"].isna() & d["err_e23"].notna().any())
            err = g[["err_e12", "err_e23"]].max(axis=1).where(~failed, 1.0).clip(lower=1e-16)
            ax.loglog(err, g["wall"], marker=MARK.get(m, "o"), color=colors[m], ms=4, lw=1, label=m)
            bad = failed | ~g["outcome_right"].astype(bool)
            ax.loglog(err[bad], g["wall"][bad], "o", mfc="none", mec="r", ms=9)
        ax.set(title=sc, xlabel="relative error of e12, e23")
    np.atleast_1d(axes)[0].set_ylabel("wall time per trajectory (s)")
    np.atleast_1d(axes)[0].plot([], [], "o", mfc="none", mec="r", label="wrong outcome or failed")
    np.atleast_1d(axes)[-1].legend(fontsize=6, loc="upper right")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    _save(fig, path, caption)


def stability(df, path, caption):
    grids = list(dict.fromkeys(df["grid"]))
    fig, axes = plt.subplots(2, len(grids), figsize=(5 * len(grids), 6.4), squeeze=False)
    kinds = [("misclassified", "-", "misclassified"), ("missed_contact", "--", "step through h_min"),
             ("separation_missed_or_late", ":", "separation missed/late"),
             ("gap_nonpositive", "-.", "gap <= 0"), ("undetermined", (0, (1, 3)), "undetermined")]
    for j, gname in enumerate(grids):
        d = df[df["grid"] == gname]
        for i, (fixed, xl) in enumerate(((True, "step dt"), (False, "rtol"))):
            ax = axes[i, j]
            sel = d[d["method"].isin(["RK2 (paper)", "RK4 fixed"]) == fixed]
            for m, g in sel.groupby("method", sort=False):
                for col, ls, lab in kinds:
                    ax.semilogx(g["setting"], g[col], ls=ls, marker=MARK.get(m, "o"), ms=4,
                                label=f"{m}: {lab}")
            ax.set(xlabel=xl, ylabel="fraction of points", title=f"{gname} scene ({'fixed' if fixed else 'adaptive'} steps)",
                   ylim=(-0.02, 1.02))
            ax.legend(fontsize=5.5, ncol=2)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    _save(fig, path, caption)
