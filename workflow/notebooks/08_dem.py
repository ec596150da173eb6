# %% [markdown]
# # 8. For discrete-element modellers: where pairwise models fail
#
# The paper's purpose is input for discrete-element (DEM) simulations of wet granular flow. Every
# open DEM code treats a contact of three wetted spheres by pairwise superposition, and the
# three-body models of Donahue et al. (2010b) treated it as a series of two-body collisions. This
# notebook sets both against the exact coupled model of the paper and reads the result for a
# DEM user: where a pairwise model is enough, where the scene needs the coupled one, and what it
# costs.
#
# ## The two approximations
#
# * **sequential** (`simulate(..., model="sequential")`): each time two bodies' films touch, an
#   isolated binary collision by the closed forms of §5.2, instantaneous, with the pair's momentum
#   number $St_{eff}\,w$ ($w$ the closing speed, $St_{eff}$ = St times the ratio of reduced masses:
#   $\tfrac43 St$ against a glued doublet). The pair rebounds at
#
# $$e_{wet} = e_{dry}\Big(1 - \frac{St_s}{St_{eff}\,w}\Big), \qquad St_s = St_c\,\frac{1 + e_{dry}}{e_{dry}}, \tag{5.11}$$
#
#   or sticks and moves on as one body.
# * **soft** (`model="soft"`, parameters `stokescradle.soft.SoftContact`): the lubrication force
#   of (2.2) inside the film, floored at $\hat h_{min}$, and a linear spring-dashpot below it, whose
#   damping gives $e_{dry}$ for a dry pair; velocity Verlet with a fixed step of a fiftieth of the
#   contact time. The wet restitution emerges from the dynamics.
#
# Both are compared on the scenes of the outcome maps (figures 8, 14, 15) by the workflow
# (`figures/pairwise_models.csv`).

# %%
from IPython.display import Markdown

from stokescradle import scores, simulate
from stokescradle.io import read_figure, read_table
from stokescradle.plotting import pairwise_models

pm = read_table("pairwise_models")
maps, y_names = {}, {}
for name in ("fig08", "fig14", "fig15"):
    maps[name], cfg = read_figure(name)
    y_names[name] = cfg["y"]["name"]
pairwise_models(pm, maps, y_names)

# %% [markdown]
# ## How often each model is wrong

# %%
wrong = scores.wrong_fraction(pm)
cost = pm[pm["panel"] == "cost"].groupby("model")["seconds_per_collision"].mean()
rows = ["| scene | model | outcome wrong | ultimate outcome wrong |", "|---|---|---|---|"]
rows += [f"| {r.scene} | {r.model} | {100 * r.wrong:.1f} % | {100 * r.wrong_ultimate:.1f} % |" for r in wrong.itertuples()]
Markdown("\n".join(rows) + "\n\nCost per collision, measured in one run: "
         + ", ".join(f"{m} {1e6 * cost[m]:.3g} µs ({cost[m] / cost['exact']:.3g} x exact)" for m in cost.index)
         + f". The soft model's e12 converges to (5.11) at order {scores.convergence_order(pm):.2f} in the "
         "stiffness, that is at first order in the contact time.")

# %% [markdown]
# ## Reading it as a DEM user
#
# * **Truly pairwise scenes** (an air gap long enough that each collision ends before the next
#   begins: $\hat d_{23}^0$ beyond $\hat t_s/2$, (5.12)): the sequential model is exact to round-off
#   (the package's tests check it on 45 scenes), so a DEM code with the wet restitution (5.11) per
#   contact is right there. The table below is that input.
# * **Where both films act at once** (the simultaneous collisions of figures 3-8, the small air
#   gaps of figures 14-15): the outcome label can still agree, but the sequential model always lets
#   every pair pass through a moment of full separation (each binary collision ends at its film
#   edge), so it reports FS/FA where the spheres never all parted, and its $e_{23}$ is off by
#   $10^{-4}$ to $10^{-2}$ (the errors panel). Use the coupled model there, or at least know that
#   the FS/ history of a pairwise model is not real.
# * **The soft model** gets the outcomes nearly everywhere, but its errors are set by the contact
#   stiffness (the convergence panel: its $e_{12}$ error halves for every factor 4 in $k$) and it
#   costs orders of magnitude more than the exact event-driven solver (the ratio above), because
#   the fixed step must resolve the contact.

# %%
r = {m: simulate(St=8.0, h_min=0.05, e_dry=0.9, model=m, **({} if m != "exact" else {"record": False}))
     for m in ("exact", "sequential", "soft")}
Markdown("The simultaneous collision at St = 8, $e_{dry}$ = 0.9 by each model: "
         + "; ".join(f"{m}: {x.outcome}, e12 = {x.e12:.5f}, e23 = {x.e23:.5f}" for m, x in r.items()) + ".")

# %% [markdown]
# ## A wet-restitution table for a DEM code
#
# `python -m stokescradle table --h-min 0.05 --e-dry 0.9 --out wet.csv` writes, for St on a
# geometric grid, the pair's $e_{wet}$ (5.11) and the simultaneous three-sphere outcome with its
# $e_{12}$, $e_{23}$; its header states this package's St (reduced mass and radius of the pair)
# and its conversion to the particle Stokes number of sphere-wall work,
# $St = 2\,St_d$ with $St_d = \rho v d/(9\mu)$. The same table from Python:

# %%
from stokescradle.dem_table import table

t = table(0.05, 0.9, St_min=1.0, St_max=40.0, n=12)
Markdown("\n".join(["| St | e_wet | outcome | e12 | e23 |", "|---|---|---|---|---|"]
                   + [f"| {r.St:.4g} | {r.e_wet:.4f} | {r.outcome} | {r.e12:.4f} | {r.e23:.4f} |" for r in t.itertuples()]))

# %% [markdown]
# ## The paper's law in LAMMPS
#
# A DEM user runs an engine, not this package. The package ships the paper's law as a LAMMPS pair
# style, `pair_style wet/davis` (`stokescradle.lammps`, built against the pinned LAMMPS wheel by
# `python -m stokescradle lammps build`): the film force (2.2) with its taper while
# $\hat h_{min} < \hat h < \hat h_f$, and below $\hat h_{min}$ a linear spring-dashpot whose
# restitution is $e_{dry}$. Against it stands what LAMMPS ships, set up as a user would:
# `granular hooke` contact at touching and `lubricate`'s squeeze term $6\pi\mu a^{*2} v/h$,
# its gap held at $h_{in}$ below its inner cut-off and no force beyond the film. Its momentum
# integral from contact to the film is $1 + \ln(\hat h_f/h_{in})$ against the paper's $St_c$ (5.5),
# so a user's $h_{in} = \hat h_{min}$ dissipates far more; the *calibrated* stock law takes
# $h_{in} = \hat h_f\,e^{1 - St_c}$ so that an isolated pair's $e$ is (5.11). The workflow runs all
# three on coarse grids of the map scenes and on figure 7's simultaneous collision
# (`figures/lammps.csv`):

# %%
from stokescradle.plot_lammps import comparison, gas

lm, lm_cfg = read_figure("lammps")
comparison(lm, maps, y_names, lm_cfg["line"])

# %%
s = scores.lammps_summary(lm)
rows = ["| scene | set-up | points | wrong | wrong without FS/ | largest e12 error | largest e23 error |",
        "|---|---|---|---|---|---|---|"]
rows += [f"| {r.scene} | {r.law} | {r.points} | {r.wrong:.0f} | {r.wrong_ultimate:.0f} | {r.e12_error:.2g} | "
         f"{r.e23_error:.2g} |" for r in s.itertuples() if r.scene != "pair"]
pair = s[s["scene"] == "pair"].set_index("law")["e12_error"]
Markdown("\n".join(rows) + "\n\nLargest error of an isolated pair's e against (5.11): "
         + ", ".join(f"{k} {v:.2g}" for k, v in pair.items()) + ".")

# %% [markdown]
# The stock set-up gets most outcomes wrong: its pairs stick where the paper's rebound. Calibrated
# to the pair's restitution it gets the pair right and most outcomes, but not the simultaneous
# collisions' $e_{23}$ nor every outcome near a boundary: where two films act at once the shape of
# the force law matters, not only its integral. The plugin agrees with the exact model to its
# time-step error.
#
# The same laws in a scene only a DEM engine holds, a freely cooling wet granular gas of 216
# spheres in a periodic box (`figures/lammps_gas.csv`):

# %%
g, g_cfg = read_figure("lammps_gas")
gas(g, g_cfg["gas"]["n_side"] ** 3)

# %%
runs = g[g["panel"] == "run"]
Markdown("Haff's time $\\tau$ of $E_k/E_{k,0} = (1 + t/\\tau)^{-2}$: "
         + ", ".join(f"{r.law} on {r.ranks:.0f} rank(s) {r.tau:.3f}" for r in runs.itertuples())
         + ". The stock law's films dissipate more, so its gas cools faster and clusters more.")
