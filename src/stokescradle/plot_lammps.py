"""The LAMMPS comparison figure from :func:`stokescradle.lammps.study.table`; drawing only."""
from __future__ import annotations

import matplotlib.lines
import matplotlib.patches

from .names import figure_name
from .plotting import FILL, finish, map_regions, new_canvas, new_figure

LAW_STYLE = {"paper": dict(color="#1b9e77", marker="o", label="LAMMPS, the paper's law (plugin)"),
             "stock": dict(color="#d95f02", marker="s", label="LAMMPS stock (granular + lubricate)"),
             "stock-calibrated": dict(color="#7570b3", marker="^", label="LAMMPS stock, calibrated to (5.11)")}
TITLE = {"paper": "the paper's law (plugin)", "stock": "stock granular + lubricate",
         "stock-calibrated": "stock, calibrated to (5.11)"}


def _points(ax, d):
    """LAMMPS outcomes as squares in their outcome's colour over the exact map, wrong ones crossed."""
    for r in d.itertuples(index=False):
        wrong = r.outcome != r.exact_outcome
        # clip_on False: points on the map's edge (d23 = 0) are drawn whole
        ax.plot(r.St, r.y, "s", ms=9, mfc=FILL.get(r.outcome, "#e41a1c"), mec="#e41a1c" if wrong else "#d9a400",
                mew=1.6, clip_on=False)
        if wrong:
            ax.plot(r.St, r.y, "x", ms=9, color="#e41a1c", mew=2.0, clip_on=False)


def _maps(fig, gs, df, exact_maps, y_names):
    m = df[df["panel"] == "map"]
    for j, sc in enumerate(exact_maps):
        for i, law in enumerate(LAW_STYLE):
            ax = fig.add_subplot(gs[i, 4 * j:4 * j + 4])
            map_regions(ax, exact_maps[sc], y_names[sc], boundary="k", ticks=False)
            d = m[(m["scene"] == sc) & (m["law"] == law)]
            _points(ax, d)
            wrong = int((d["outcome"] != d["exact_outcome"]).sum())
            ax.set_title(f"{figure_name(sc)}'s scene, {TITLE[law]}:\n{wrong} of {len(d)} outcomes wrong", fontsize=8.5)
            if j:
                ax.set_ylabel("")
            if i < len(LAW_STYLE) - 1:
                ax.set_xlabel("")


def _legend(fig, df):
    m = df[df["panel"] == "map"]
    outs = [o for o in FILL if o in set(m["outcome"]) | set(m["exact_outcome"])]
    handles = [matplotlib.patches.Patch(facecolor=FILL[o], edgecolor="#999999", label=o) for o in outs]
    handles += [matplotlib.lines.Line2D([], [], color="k", label="exact boundary (bisected)"),
                matplotlib.lines.Line2D([], [], ls="", marker="s", mfc="w", mec="#d9a400", mew=1.6,
                                        label="LAMMPS outcome (fill)"),
                matplotlib.lines.Line2D([], [], ls="", marker="x", color="#e41a1c", mew=2.0, label="LAMMPS wrong")]
    handles += [matplotlib.lines.Line2D([], [], color="k", lw=1.2, label="exact model, (5.11) for the pair")]
    handles += [matplotlib.lines.Line2D([], [], ls="", mfc="none", ms=5, **st) for st in LAW_STYLE.values()]
    # above the panels, for the maps and the bottom row alike: inside a panel it would cover data
    fig.legend(handles=handles, loc="upper center", ncol=(len(handles) + 1) // 2, fontsize=7.5, frameon=False,
               bbox_to_anchor=(0.5, 0.998))


def _pair(ax, d):
    ex = d[d["law"] == "exact"]
    ax.plot(ex["St"], ex["e12"], "k-", lw=1.2)
    for law, st in LAW_STYLE.items():
        g = d[d["law"] == law]
        ax.plot(g["St"], g["e12"], ls="", ms=5, mfc="none", **st)
    ax.set(xscale="log", xlabel=r"$St$", ylabel=r"$e_{wet}$", ylim=(-0.02, 1.0),
           title="isolated pair: wet restitution")


def _line(ax, d, cfg):
    ex = d[d["law"] == "exact"]
    ax.plot(ex["St"], ex["e23"], "k-", lw=1.2)
    for law, st in LAW_STYLE.items():
        g = d[d["law"] == law]
        ax.plot(g["St"], g["e23"], ls="", ms=5, mfc="none", **st)
    ax.set(xlabel=r"$St$", ylabel=r"$e_{23}$", ylim=(-0.02, 1.0),
           title=f"simultaneous collision ({figure_name(cfg['figure'])}'s scene,\n"
                 + r"$\hat h_{min}$" + f" = {cfg['scene']['h_min']:g}, "
                 + r"$e_{dry}$" + f" = {cfg['scene']['e_dry']:g})")


def _convergence(ax, c):
    err = (c["e12"] - c["e12_exact"]).abs()
    n = c["steps_per_contact"].to_numpy()
    ax.loglog(n, err, "o-", color=LAW_STYLE["paper"]["color"], label="plugin: |e - (5.11)|")
    ax.loglog(n, err.iloc[-1] * n[-1] / n, "k:", lw=0.8, label="slope -1")
    ax.set(xlabel="time steps per dry contact", ylabel=r"error of $e_{wet}$",
           title=f"time-step convergence (pair, St {c['St'].iloc[0]:g})")
    ax.legend(fontsize=6.5, loc="lower left")


def _cost(ax, c, mpi):
    cost = c.groupby("law", sort=False)["seconds"].mean()
    colors = [LAW_STYLE[k]["color"] if k in LAW_STYLE else "#222222" for k in cost.index]
    ax.bar(range(len(cost)), cost.to_numpy(), color=colors)
    ax.set_xticks(range(len(cost)), [{"stock-calibrated": "stock\ncalibrated"}.get(k, k) for k in cost.index],
                  fontsize=7)
    ax.set(yscale="log", ylabel="wall time per collision (s)", title="cost per three-sphere collision\n(same run)")
    for i, v in enumerate(cost.to_numpy()):
        ax.text(i, v, f"{v:.2g} s", ha="center", va="bottom", fontsize=7)
    same = mpi["e23"].nunique() == 1 and mpi["steps"].nunique() == 1
    ratio = cost["paper"] / cost["exact"]
    ax.text(0.98, 0.97, f"plugin / exact: {ratio:.0f} x\n2 MPI ranks: e23 {'identical' if same else 'different'}"
                        f"\n({mpi['e23'].iloc[0]:.12g})", transform=ax.transAxes, ha="right", va="top", fontsize=6.5)
    ax.set_ylim(top=cost.max() * 30)


def comparison(df, exact_maps, y_names, line_cfg, caption=None):
    """LAMMPS against the exact model: per set-up and map scene the outcomes over the exact map;
    the pair's e, the simultaneous collision's e23 (``line_cfg``: its figure and scene), the
    time-step convergence and the cost."""
    fig = new_canvas((12.5, 14.0), caption)
    gs = fig.add_gridspec(4, 12)
    _maps(fig, gs, df, exact_maps, y_names)
    _legend(fig, df)
    axes = [fig.add_subplot(gs[3, 3 * k:3 * k + 3]) for k in range(4)]
    _pair(axes[0], df[df["panel"] == "pair"])
    _line(axes[1], df[df["panel"] == "line"], line_cfg)
    _convergence(axes[2], df[df["panel"] == "convergence"])
    _cost(axes[3], df[df["panel"] == "cost"], df[df["panel"] == "mpi"])
    fig.tight_layout(rect=(0, 0.05 if caption else 0, 1, 0.96))
    return fig


def gas(df, N, caption=None):
    """The wet granular gas: KE / KE0 against t with Haff's law, the clusters, the cost."""
    fig, axes = new_figure((12.0, 4.4), caption, ncols=3)
    s, r = df[df["panel"] == "series"], df[df["panel"] == "run"].set_index(["law", "ranks"])
    for (law, ranks), g in s.groupby(["law", "ranks"], sort=False):
        st = LAW_STYLE[law]
        kw = dict(color=st["color"], marker=st["marker"], mfc="none" if ranks > 1 else st["color"],
                  ls="-" if ranks == 1 else "", ms=4 if ranks == 1 else 8,
                  label=f"{'plugin' if law == 'paper' else 'stock'}, {ranks} rank{'s' * (ranks > 1)}")
        axes[0].plot(g["t"], g["ke"], **kw)
        axes[1].plot(g["t"], g["clusters"] / N, **kw)
        if ranks == 1:
            tau = r.loc[(law, 1), "tau"]          # the schema puts 1 among the ranks
            axes[0].plot(g["t"], (1 + g["t"] / tau) ** -2, ":", color=st["color"], lw=1,
                         label=rf"Haff, $\tau$ = {tau:.2f}")
    axes[0].set(yscale="log", xlabel=r"$t$ (lj: $R / V$)", ylabel=r"$E_k / E_{k,0}$",
                title="cooling of the wet granular gas")
    axes[0].legend(fontsize=6.5, loc="lower left")
    axes[1].set(xlabel=r"$t$ (lj: $R / V$)", ylabel="clusters / spheres", ylim=(0, 1.05),
                title="clustering (spheres joined by overlapping films)")
    axes[1].legend(fontsize=6.5, loc="lower left")
    runs = r.reset_index()
    names = [f"{'plugin' if k == 'paper' else 'stock'}\n{n} rank{'s' * (n > 1)}"
             for k, n in zip(runs["law"], runs["ranks"])]
    axes[2].bar(range(len(runs)), runs["ns_per_particle_step"], color=[LAW_STYLE[k]["color"] for k in runs["law"]])
    axes[2].set_xticks(range(len(runs)), names, fontsize=7)
    for i, row in runs.iterrows():
        axes[2].text(i, row["ns_per_particle_step"], f"{row['ns_per_particle_step']:.0f} ns" +
                     ("" if row["ranks"] == 1 else ("\nsame as 1 rank" if row["same_as_1_rank"] else "\ndiffers")),
                     ha="center", va="bottom", fontsize=7)
    axes[2].set(ylabel="wall time per particle-step (ns)", title="cost (same run)",
                ylim=(0, runs["ns_per_particle_step"].max() * 1.35))
    return finish(fig, caption)
