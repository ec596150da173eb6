"""Figures of the chain studies (:mod:`stokescradle.chains`): drawing only, from their tables."""
from __future__ import annotations

import numpy as np

from .plotting import colors, finish, legend_beside, new_figure, outcome_map


def _segments(d):
    """Runs of one outcome along St of one N: (St_lo, St_hi, outcome), edges halfway between the
    last point of a run and the first of the next (bisected, so a few 1e-4 apart)."""
    St, out = d["St"].to_numpy(), d["outcome"].to_numpy()
    cuts = np.nonzero(out[:-1] != out[1:])[0]
    edges = np.concatenate([[St[0]], np.sqrt(St[cuts] * St[cuts + 1]), [St[-1]]])
    starts = np.concatenate([[0], cuts + 1])
    return [(edges[k], edges[k + 1], out[i]) for k, i in enumerate(starts)]


def cradle(df, cfg, caption=None):
    """Top: the final partition of each chain against St (colour: number of agglomerates; text:
    the partition where there is room).  Bottom: the last sphere's final speed against St, with the
    dry cradle's (St -> inf) at the right edge."""
    fig, (top, bot) = new_figure((7.2, 6.4), caption, nrows=2, sharex=True, gridspec_kw=dict(height_ratios=(1.1, 1)))
    Ns = sorted(df["N"].unique())
    palette = colors(max(Ns))
    wet = df[df["kind"] != "dry"]
    lo, hi = wet["St"].min(), wet["St"].max()
    for N in Ns:
        d = wet[wet["N"] == N].sort_values("St")
        for a, b, out in _segments(d):
            g = d.loc[d["outcome"] == out, "groups"].iloc[0]
            ok = out != "undetermined"
            top.fill_between([a, b], N - 0.4, N + 0.4, color=palette[int(g) - 1] if ok else "#e41a1c", lw=0)
            if np.log10(b / a) > 0.28 * len(out) / 6:
                top.text(np.sqrt(a * b), N, out, ha="center", va="center", fontsize=6.5,
                         color="white" if ok and g <= max(Ns) / 2 else "black")
        last = f"u{N}"
        bot.plot(d["St"], d[last], color=palette[N - 1], lw=1.4, label=f"N = {N}")
        dry = df[(df["N"] == N) & (df["kind"] == "dry")][last].iloc[0]
        bot.plot([hi], [dry], marker="<", color=palette[N - 1], ms=7, clip_on=False)
    for g in range(1, max(Ns) + 1):
        top.fill_between([], [], color=palette[g - 1], label=str(g))
    top.fill_between([], [], color="#e41a1c", label="undetermined")
    legend_beside(top, title="agglomerates", title_fontsize=7.5, fontsize=7.5)
    top.set(xscale="log", xlim=(lo, hi), ylim=(min(Ns) - 0.6, max(Ns) + 0.6), yticks=Ns,
            ylabel="spheres in the chain, $N$")
    top.set_title(rf"final partition ($\hat h_{{min}} = {cfg['h_min']:g}$, $e_{{dry}} = {cfg['e_dry']:g}$; "
                  "colour: number of agglomerates)", fontsize=8.5)
    bot.set(xlabel=r"$St$ (first pair)", ylabel=r"final speed of sphere $N$, $u_N / V$", ylim=(0, 1))
    bot.plot([], [], "<", color="k", label=r"dry cradle ($St \to \infty$)")
    legend_beside(bot, fontsize=7.5)
    return finish(fig, caption)


def striker(df, cfg, caption=None):
    """The outcome map over (St, radius ratio), drawn as figures 8, 14, 15, legend outside."""
    fig = outcome_map(df, dict(cfg, y=dict(cfg["ratio"], name="ratio")), caption)
    ax = fig.axes[0]
    ax.set_ylabel(r"striker radius / target radius, $R_1 / R_2$")
    ax.set_xlabel(r"$St$ of the striker's pair (reduced mass and radius)")
    return finish(fig, caption)


def wall(df, cfg, caption=None):
    """e_wet against St (simulated points on the closed form (5.11)) and the difference."""
    fig, (ax, err) = new_figure((7.0, 5.8), caption, nrows=2, sharex=True, gridspec_kw=dict(height_ratios=(1.6, 1)))
    for k, (c, (e_dry, d)) in enumerate(zip(colors(df["e_dry"].nunique()), df.groupby("e_dry", sort=False))):
        ax.plot(d["St"], d["e_closed"], color=c, lw=1.2, label=rf"(5.11), $e_{{dry}} = {e_dry:g}$")
        ax.plot(d["St"], d["e_sim"], "o", ms=3.2, mfc="none", color=c,
                label="simulated, sphere and wall" if k == len(set(df["e_dry"])) - 1 else None)
        diff = np.abs(d["e_sim"] - d["e_closed"]).to_numpy()
        err.plot(d["St"], np.maximum(diff, 1e-17), "o", ms=3, color=c)
    ax.set(xscale="log", ylabel="$e_{wet}$ (speed leaving\nthe wall / impact speed)", ylim=(0, 1))
    legend_beside(ax, fontsize=7.5)
    err.set(yscale="log", xlabel=r"$St = m v / (6 \pi \mu a^2)$, the sphere's own $m$, $a$",
            ylabel=r"$|e_{sim} - e_{(5.11)}|$", ylim=(1e-17, 1e-8))
    err.text(0.01, 0.9, "points at 1e-17: equal to the last bit", transform=err.transAxes, fontsize=7)
    return finish(fig, caption)


PLOTS = {"cradle": cradle, "striker": striker, "wall": wall}


def draw(name, df, cfg, caption=None):
    return PLOTS[name](df, cfg, caption)
