# %% [markdown]
# # 10. Capillary bridges (§6.1): where the paper's maps stop holding
#
# The paper leaves out the capillary force because the oils of Donahue et al. had large
# capillary numbers, and names its inclusion the first of its future studies (§7). Once the films
# of two wetted spheres touch, a liquid bridge joins them. For a thin film its capillary pressure
# dominates and pulls the spheres together with a force of order $F_c \approx 2\pi a\sigma$, while
# the viscous force of (2.2) scales as $F_v \approx 6\pi\mu a^2 v_r/h$ (§6.1), so that
#
# $$\frac{F_v}{F_c} \approx Ca = \frac{3\mu a v_r}{\sigma h},$$
#
# the modified capillary number of §2. The package's bridge (`Ca` of `simulate` and
# `simulate_chain`) is this force, constant, along the line of centres while the films overlap,
# ruptured when the pair is back at its film thickness. On the force scale of §4 it is $1/Ca$, so an
# isolated equal pair obeys
#
# $$St\,\frac{d\hat v}{d\hat t} = -\Big(\hat v\,\frac{(1 - \hat h)^2}{\hat h} - \frac{1}{Ca}\Big)$$
#
# in its film. The bridge speeds the approach and brakes the rebound. The paper's caveat after
# (5.11) says where it matters most: near $St_s$ the rebound reaches the film edge slowly, the
# viscous force goes to zero with the speed, and the pull does not.

# %%
from dataclasses import asdict

from IPython.display import Markdown
from scipy.optimize import brentq

from stokescradle import capillary, simulate
from stokescradle import pairwise as pw
from stokescradle.io import read_figure
from stokescradle.params import Physical
from stokescradle.plot_capillary import draw

curve, curve_cfg = read_figure("capillary_St_s")
draw("St_s", curve, curve_cfg)

# %% [markdown]
# ## The critical Stokes number for separation
#
# No closed form survives the bridge: $St_s(Ca)$ is bisected on the certified outcome of the exact
# model (FA or FS), bracketed from the closed form (5.9). The figure's values at the capillary
# numbers the issue asked for, against the paper's $Ca \to \infty$:

# %%
quoted = curve[curve["quoted"]]
rows = ["| Ca | St_s, e_dry = 0.9 | St_s, e_dry = 1 |", "|---|---|---|"]
for Ca, d in quoted.groupby("Ca"):
    by = dict(zip(d["e_dry"], d["St_s"]))
    rows.append(f"| {Ca:g} | {by[0.9]:.4f} | {by[1.0]:.4f} |")
paper = dict(zip(curve["e_dry"], curve["St_s_paper"]))
rows.append(f"| inf, (5.11) | {paper[0.9]:.4f} | {paper[1.0]:.4f} |")
Markdown("\n".join(rows) + "\n\nThe excess over (5.11) falls as $Ca^{-3/5}$ (the lower panel), not as $1/Ca$: "
         "at the threshold the rebound arrives at the film edge with a speed $w$ that vanishes, and the pull "
         "$1/Ca$ against the viscous $(1 - \\hat h)^2$ over the edge layer $1 - \\hat h \\sim (St\\,w)^{1/3}$ "
         "balances at $w \\sim Ca^{-3/5}$. So the \"small increase\" of §5.2 is "
         f"{100 * (quoted[(quoted['Ca'] == 1000.0) & (quoted['e_dry'] == 1.0)]['ratio'].iloc[0] - 1):.1f} % "
         "at Ca = 1000, the oils' regime.")

# %% [markdown]
# ## Figure 8 at finite Ca
#
# The simultaneous collision with a thicker 2-3 film (figure 8's scene, its grid and bisection), at
# $Ca$ = 1, 4, 30 and the paper's $Ca = \infty$. The bridge holds pairs together: full
# agglomeration grows into the reverse cradle, and the reverse cradle into full separation.

# %%
fig8, fig8_cfg = read_figure("capillary_map")
draw("map", fig8, fig8_cfg, "h_min")

# %%
notes = capillary.map_notes(fig8, fig8_cfg, "h_min")
Markdown("\n".join(f"* Ca = {n['Ca']:g}: {n['changed']} of {n['cells']} grid cells change outcome ({n['moves']}); "
                   f"the edge of full agglomeration moves by {n['shift_lo']:+.3f} to {n['shift_hi']:+.3f} in St."
                   for n in notes))

# %% [markdown]
# ## Figure 14 at Ca = 4
#
# The sequential collisions with an air gap (figure 14's scene, equal films, $e_{dry} = 0.9$) at
# §6.1's water value $Ca = 4$, the paper's boundaries dashed over it. At large gaps, where the
# collisions are pairwise, the edge of agglomeration is the pair's $St_s(Ca)$.

# %%
fig14, fig14_cfg = read_figure("capillary_fig14")
draw("fig14", fig14, fig14_cfg, "d23")

# %%
n, total, how = capillary.changes(fig14, 4.0)
edge = capillary.FA_edge(fig14, 4.0, "d23")
Markdown(f"{n} of {total} grid cells change outcome at Ca = 4. At the largest gap, $\\hat d_{{23}}^0$ = "
         f"{edge.index.max():g}, agglomeration ends at St = {edge.iloc[-1]:.4f}; the isolated pair's "
         f"$St_s(4)$ = {capillary.St_s(0.05, 0.9, 4.0):.4f}, against (5.11)'s {float(pw.St_s(0.05, 0.9)):.4f}.")

# %% [markdown]
# ## §6.1's water example, in SI units
#
# Water in air, $\mu$ = 0.01 g/(cm s), $\sigma$ = 73 g/s², films with $h/a$ = 0.01 and an
# impact speed of 100 cm/s. In SI units: two glass spheres of radius 2 mm (reduced radius
# $a$ = 1 mm), a combined film of 10 µm, roughness 0.5 µm, 1 m/s. `Physical` with `sigma` gives its
# capillary number (also in its regime report), and `collision(capillary=True)` the collision with
# its bridges:

# %%
water = Physical(radius=2e-3, density=2500.0, viscosity=1e-3, h12_0=1e-5, h_b=5e-7, v1_0=1.0, sigma=0.073)
regime = water.regime(warn=False)
wet = simulate(**asdict(water.collision(capillary=True)))
dry = simulate(**asdict(water.collision()))
Markdown(f"Ca = {regime.Ca:.3f} (§6.1: about 4), h/a = {regime.h_over_a['h12_0']:g}, St = {regime.St:.1f}; the "
         f"regime report flags Ca below {10:g} ({len(regime.failures)} warnings in all). At this St the impact is far "
         f"above $St_s$: with the bridge the three-sphere collision ends {wet.outcome}, e23 = {wet.e23:.6f}, without "
         f"it {dry.outcome}, e23 = {dry.e23:.6f}.")

# %% [markdown]
# Both St and Ca grow with the impact speed, in a fixed ratio for given spheres and liquid. The
# slowest impact that still separates an isolated pair of these spheres is where the Stokes number
# meets $St_s$ at its own capillary number, and there the bridge is not a correction:

# %%
St_per_v, Ca_per_v = water.St / water.v1_0, water.Ca / water.v1_0
v_s = brentq(lambda v: St_per_v * v - capillary.St_s(0.05, 1.0, Ca_per_v * v, xtol=1e-8), 1e-4, 1.0, xtol=1e-10)
v_paper = float(pw.St_s(0.05, 1.0)) / St_per_v
Markdown(f"The pair separates above v = {100 * v_s:.3f} cm/s, where St = {St_per_v * v_s:.3f} and Ca = "
         f"{Ca_per_v * v_s:.4f}; without the bridge (5.11) would put it at {100 * v_paper:.3f} cm/s, "
         f"{v_s / v_paper:.2f} times slower (e_dry = 1, roughness 0.05 of the film). For water-wet grains "
         "the paper's threshold is off by that factor in speed, while at 1 m/s the bridge is a correction of "
         f"{abs(wet.e23 - dry.e23):.1e} in e23.")
