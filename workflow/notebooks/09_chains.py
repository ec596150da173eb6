# %% [markdown]
# # 9. Chains of N spheres: the wet cradle, a striker of another size, a wall
#
# The paper's three equal spheres are one chain of the package's core (`simulate_chain`): N
# spheres in a line, each with its own radius and mass, each pair with its own film, gap,
# roughness and dry restitution, the last sphere possibly a plane wall. The paper's scales are
# the first pair's: $St = m_{12} V / (6\pi\mu a_{12}^2)$ with its reduced mass and radius, lengths
# on its film. A pair $p$ of reduced radius $a_p$ and mass $m_p$ has the film force
# $(a_p/a_{12})^2$ times (2.2) and, alone, obeys the closed forms of §5.2 at its own
#
# $$St_p = St\,\frac{m_p}{m_{12}}\Big(\frac{a_{12}}{a_p}\Big)^2 .$$
#
# So `simulate(St, ...)` is `simulate_chain(St, films=(1, hf23), gaps=(1, h23_0))`, and the
# tests check it outcome for outcome on 1000 random cases and the figure-14 grid.

# %%
import math

from IPython.display import Markdown

from stokescradle import pairwise as pw
from stokescradle import simulate, simulate_chain
from stokescradle.io import read_figure
from stokescradle.plot_chains import draw
from stokescradle.scenes import grid

three = simulate(St=8.0, h_min=0.05, e_dry=0.9)
chain = simulate_chain(8.0, N=3, h_min=0.05, e_dry=0.9)
Markdown(f"St = 8: `simulate` gives {three.outcome}, e23 = {three.e23:.12f}; `simulate_chain` gives "
         f"{chain.outcome}, e23 = {chain.e[1]:.12f}, partition {chain.partition}, final velocities "
         + ", ".join(f"{u:.6f}" for u in chain.velocities) + ".")

# %% [markdown]
# ## The wet Newton's cradle
#
# N equal spheres, every solid gap one film thickness, sphere 1 striking. Dry and elastic, the
# cradle sends the striker's momentum down the line and the last sphere leaves alone. Wet, the
# films take energy at every approach and every release; below the pair's critical St (5.11)
# everything sticks (FA), and as St grows the chain breaks up from its far end.

# %%
cradle, cfg = read_figure("cradle")
draw("cradle", cradle, cfg)

# %%
wet = cradle[cradle["kind"] == "grid"]
rows = ["| N | St where the last sphere first leaves | u_N at St = 1e4 | dry cradle u_N |", "|---|---|---|---|"]
for N, d in wet.groupby("N"):
    leaves = d[d["last"] == 1]["St"].min()
    dry = cradle[(cradle["N"] == N) & (cradle["kind"] == "dry")][f"u{N}"].iloc[0]
    rows.append(f"| {N} | {leaves:.3g} | {d[f'u{N}'].iloc[-1]:.4f} | {dry:.4f} |")
Markdown("\n".join(rows) + "\n\nThe first column is a grid value (the bisected edges are in the CSV). The last "
         "sphere's speed approaches the dry cradle's as St grows, by O(1/St): the films' loss.")

# %% [markdown]
# At low St the inner pairs of a long chain come to rest against each other one by one; a pair
# that comes to rest against a glued block joins it (docs/model.md, "A resting contact against a
# glued block"), so every cell of the figure is certified: a red cell would be `undetermined`.
#
# ## A striker of another size
#
# Sphere 1 of radius $R_1$ against two equal targets of radius $R_2$ (one density). St is the
# striker pair's. A heavier striker keeps moving after its first impact and catches the doublet
# again; a lighter one rebounds.

# %%
draw("striker", *read_figure("striker"))

# %% [markdown]
# ## A sphere against a wall
#
# A wall is the chain's last member with infinite radius and mass: the pair's reduced mass and
# radius are the sphere's, so its St is built from the sphere alone and (5.11) applies unchanged.

# %%
wall, wall_cfg = read_figure("wall")
draw("wall", wall, wall_cfg)

# %%
worst = (wall["e_sim"] - wall["e_closed"]).abs().max()
St = float(grid(wall_cfg["St"])[20])
r = simulate_chain(St, radii=(1, math.inf), masses=(1, math.inf), h_min=0.05, e_dry=0.9)
Markdown(f"Largest |e_sim - e_(5.11)| over the {len(wall)} points, to the CSV's 10 digits: {worst:.1e} "
         f"(the figure's lower panel has the difference at full precision, 1e-16). At St = {St:.4g}: "
         f"e = {r.e[0]:.12f}, (5.11) {float(pw.e12(St, 0.05, 0.9)):.12f}; the sphere leaves at "
         f"{r.velocities[0]:.12f} (the wall stays at {r.velocities[1]:g}).")
