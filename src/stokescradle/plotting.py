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
    y = cfg["y"]["name"]
    ys = np.sort(df[y].unique())
    dy = np.diff(ys).min() if len(ys) > 1 else 1.0
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    seen = set()
    for row in df.itertuples(index=False):
        yv, lo, hi, out = getattr(row, y), row.St_lo, row.St_hi, row.outcome
        # rows overlap by 2 % so that no viewer draws a seam between them
        ax.fill_between([lo, hi], yv - 0.51 * dy, yv + 0.51 * dy, facecolor=FILL[out], edgecolor="none",
                        hatch=HATCH.get(out), hatchcolor=HATCH_COLOR.get(out, "k"),
                        label=None if out in seen else out, lw=0)
        seen.add(out)
    # boundaries as curves through the bisected points
    b = df.sort_values([y, "St_lo"])
    edges = {}
    for yv, g in b.groupby(y):
        g = g.sort_values("St_lo")
        for a, c in zip(g.itertuples(index=False), list(g.itertuples(index=False))[1:]):
            edges.setdefault((a.outcome, c.outcome), []).append((c.St_lo, yv))
    for pts in edges.values():
        pts = np.array(sorted(pts, key=lambda p: p[1]))
        ax.plot(pts[:, 0], pts[:, 1], color="#d95f02", lw=1.0)
    ax.set(xlabel=r"$St$", ylabel=SYMBOL.get(y, y), xlim=(df["St_lo"].min(), df["St_hi"].max()),
           ylim=(ys[0] - dy / 2, ys[-1] + dy / 2))
    ax.legend(fontsize=8, loc="upper right", framealpha=0.9, edgecolor="k")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def closed_times(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    hms = list(dict.fromkeys(df["h_min"]))
    for c, hm in zip(_colors(len(hms)), hms):
        d = df[df["h_min"] == hm]
        ax.plot(d["St_over_St_s"], d["t_c"], color=c, lw=1.4, label=rf"$\hat t_c$, $\hat h_{{min}}={hm:g}$")
        ax.plot(d["St_over_St_s"], d["t_s"], color=c, lw=1.4, ls="--", label=rf"$\hat t_s$, $\hat h_{{min}}={hm:g}$")
    ax.set(xlabel=r"$St/St_s$", ylabel=r"$\hat t_c$, $\hat t_s$", yscale="log", ylim=(0.8, 30))
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def closed_restitution(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    es = list(dict.fromkeys(df["e_dry"]))
    for c, e in zip(_colors(len(es)), es):
        d = df[df["e_dry"] == e]
        ax.plot(d["St_over_St_s"], d["e12"], color=c, lw=1.4, label=rf"$e_{{12}}$, $e_{{dry}}={e:g}$")
        ax.plot(d["St_over_St_s"], d["e23"], color=c, lw=1.4, ls="--", label=rf"$e_{{23}}$, $e_{{dry}}={e:g}$")
    ax.set(xlabel=r"$St/St_s$", ylabel=r"$e_{12}$, $e_{23}$", ylim=(0, 1))
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


def closed_regimes(df, cfg, path, caption):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    es = list(dict.fromkeys(df["e_dry"]))
    for c, e in zip(_colors(len(es)), es):
        d = df[df["e_dry"] == e]
        ax.plot(d["St_over_St_s"], d["d23_branch_512"], color=c, lw=1.4, label=rf"(5.12), $e_{{dry}}={e:g}$")
        ax.plot(d["St_over_St_s"], d["d23_branch_521"], color=c, lw=1.4, ls="--", label=rf"(5.21), $e_{{dry}}={e:g}$")
    ax.set(xlabel=r"$St/St_s$", ylabel=r"$\hat d_{23}^{\,0}$", ylim=(0, cfg.get("d23_max", 6)))
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    _save(fig, path, caption)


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
