# %% [markdown]
# # 2. Simultaneous collisions (§5.1, figures 3-8)
#
# With $\hat d_{23}^0 = 0$ the 2-3 films touch at $t = 0$: sphere 1 meets a pair that is
# already "wet-touching". Both films act from the start, so this is the scene where the three-body
# coupling matters most. A pair that closes to its contact gap $\hat h_{min}$ collides at once:
#
# $$v_{ij}^a = -e_{dry}\, v_{ij}^b, \qquad v_{jk}^a = v_{jk}^b + \tfrac12 (1 + e_{dry})\, v_{ij}^b. \tag{4.3}$$
#
# The wet restitution coefficients are $e_{ij} = |\hat v_{ij}^f|$ (5.1), the final relative speeds,
# zero for a pair that stays together. The four outcomes:
#
# * **FA**, full agglomeration: both pairs end inside their films, at rest;
# * **NC**, Newton's cradle: 1-2 stays, 2-3 separates (sphere 3 leaves, as in the dry toy);
# * **RNC**, reverse Newton's cradle: 2-3 stays, sphere 1 bounces back;
# * **FS**, full separation: all three apart.
#
# ## Figure 3: the gaps in time, equal films
#
# The workflow's table of figure 3, drawn by the package.

# %%
from IPython.display import Markdown

from stokescradle import simulate
from stokescradle.io import read_figure, read_table
from stokescradle.plotting import draw

check = read_table("paper_check").set_index("id")
df, cfg = read_figure("fig03")
draw(df, cfg)

# %%
rows = ["| St | outcome | 1-2 contact | 2-3 contact | 2-3 separation | paper |", "|---|---|---|---|---|---|"]
for St in (4.0, 8.0):
    r = simulate(St=St, h_min=0.05, e_dry=1.0)
    rows.append(f"| {St:g} | {r.outcome} | {r.first('12', 'contact'):.4f} | {r.first('23', 'contact'):.4f} | "
                f"{r.first('23', 'separate'):.4f} | "
                + ", ".join(str(check.loc[f"fig03.St{St:g}.{k}", "quoted"])
                            for k in ("t_contact12", "t_contact23", "t_separate23") if f"fig03.St{St:g}.{k}" in check.index)
                + " |")
Markdown("\n".join(rows))

# %% [markdown]
# Sphere 1 arrives with all the momentum and hits sphere 2 first (the 1-2 contact near
# $\hat t = 1$). Sphere 2 is then pushed into sphere 3 through the 2-3 film, which slows it; the
# 1-2 film in turn holds sphere 1 close, and at low St the viscous losses leave everything stuck
# (FA). At St = 8 the 2-3 pair has enough momentum after its contact to escape its film: NC.
# All contact times quoted by the paper are reproduced; the 2-3 separation at St = 8 is the one
# quoted number of this figure that is not (notebook 7 shows the evidence: the paper's RK2 with its
# step gives the quoted 4.41, the converged value is different).
#
# ## Figure 4: a thicker 2-3 film
#
# With $\hat h_{23}^f = \hat h_{23}^0 = 2$ the 2-3 pair has twice the film to cross, and the
# outcomes change: RNC appears between FA and FS.

# %%
df, cfg = read_figure("fig04")
draw(df, cfg)

# %% [markdown]
# **Why the thicker film gives RNC.** As the paper puts it, the thicker layer damps the 2-3
# collision and holds that pair together (§5.1, §7). In numbers: between contacts a pair's speed is
# tied to its gap, $St\,\hat v = K + \Phi(\hat h)$, so to leave its film after rebounding from
# $\hat h_{min}$ a pair must carry a momentum of at least $-\Phi(\hat h_{min})$ past it; and the
# force factor $f = (1-\hat h/\hat h^f)^2/\hat h$ is larger at every gap when $\hat h^f$ is
# larger, so the approach also costs more.

# %%
from stokescradle.system.lubrication import film_integral

Markdown("Momentum an isolated pair needs to climb out of its film from $\\hat h_{min} = 0.05$: "
         f"$-\\Phi = {-film_integral(0.05, 1.0):.3f}$ for $\\hat h^f = 1$, "
         f"${-film_integral(0.05, 2.0):.3f}$ for $\\hat h^f = 2$. The 1-2 pair (its film unchanged) "
         "rebounds and leaves in a range of St where the 2-3 pair, with the same order of momentum, "
         "cannot: sphere 1 bounces off a 2-3 doublet that stays together.")

# %% [markdown]
# ## Figures 5 and 6: restitution against St, and the outcome boundaries

# %%
df, cfg = read_figure("fig05")
draw(df, cfg)

# %%
df, cfg = read_figure("fig06")
draw(df, cfg)

# %%
c = check["converged"].astype(str)
Markdown(
    f"The boundaries in these tables are bisected, not read off the grid. Equal films: FA below, NC above "
    f"St = {float(c['fig05.St_FA_NC']):.4f} (the paper reads {check.loc['fig05.St_FA_NC', 'quoted']} off its "
    f"figure 5). Thick 2-3 film: FA/RNC at {float(c['fig06.St_FA_RNC']):.4f} (quoted "
    f"{check.loc['fig06.St_FA_RNC', 'quoted']}) and RNC/FS at {float(c['fig06.St_RNC_FS']):.4f} (quoted "
    f"{check.loc['fig06.St_RNC_FS', 'quoted']}; the paper's RK2, stopped at $T = 20$, gives "
    f"{float(check.loc['fig06.St_RNC_FS', 'paper_method']):.2f}, because a slowly separating 2-3 pair is "
    f"still inside its film at $T$). The shaded band of figure 6 is where 1-2 separates for a while and "
    f"is caught again ($e_{{12}}^s$, dotted); it starts at St = {float(c['fig06.St_temp_sep']):.4f} "
    f"(quoted {check.loc['fig06.St_temp_sep', 'quoted']}).")

# %% [markdown]
# §5.1 also says that St = 5 with equal films "still yields FA". The model gives NC, as does the
# paper's own figure 5 (NC above the boundary just computed): the sentence contradicts the figure.
#
# ## Figure 7: the contact gap
#
# A smaller $\hat h_{min}$ means a longer, more dissipative approach: the threshold for 2-3 escape
# moves to higher St. The 1-2 pair never separates here ($e_{12} = 0$ on every curve, said once in
# the legend).

# %%
df, cfg = read_figure("fig07")
draw(df, cfg)

# %% [markdown]
# ## Figure 8: the map of outcomes in (St, ĥ<sub>min</sub>)
#
# Each grid line's boundaries are bisected; the regions between lines join the bisected points.

# %%
df, cfg = read_figure("fig08")
draw(df, cfg)

# %%
m = read_table("fig08")
lines = m.groupby("h_min")["outcome"].apply(lambda s: "/".join(s)).to_dict()
Markdown("Sequence of outcomes along each line of figure 8, St increasing: "
         + "; ".join(f"$\\hat h_{{min}}$ = {k:g}: {v}" for k, v in lines.items()) + ".")
