# %% [markdown]
# # 5. Rebound criteria and the experiments (§6, figures 16-18)
#
# Up to now the contact gap $\hat h_{min}$ was a fixed number, the surface roughness. §6 asks what
# physically stops the approach, and compares the model with the three-sphere experiments of
# Donahue et al. (2010b). Three criteria set where a pair makes hard contact:
#
# * **roughness**: the gap reaches the height of the asperities, $h_b$ (6.2);
# * **elastohydrodynamic deformation**: the lubrication pressure flattens the spheres at
#
# $$h_e = \Big(\frac{3\pi\theta\mu a^{3/2} v_r}{\sqrt2}\Big)^{2/5}, \qquad \theta = \frac{2(1-\nu^2)}{\pi E}; \tag{6.3}$$
#
# * **glass transition** of the oil: the pressure $\sim 3\mu a v_r/h^2$ reaches $p_{gt}$ and the
#   liquid turns solid,
#
# $$h_g = \Big(\frac{3\mu a v_r}{p_{gt}}\Big)^{1/2}, \quad\text{i.e.}\quad \frac{\hat v}{\hat h^2} \ge Pg = \frac{p_{gt}(h_{12}^0)^2}{3\mu a v_1^0}. \tag{6.4, 6.7}$$
#
# The largest gap applies. The last two need liquid between the spheres, so the package applies
# them only inside the film: the contact is at the first moment at which the pair is in its film
# and the criterion holds, the instant the films touch included. $Pg \le 1$ therefore means a
# contact at $t = 0$: where the 1-2 films touch, $\hat v/\hat h^2 = 1 \ge Pg$.
#
# ## §6.3: the two gaps for the paper's example

# %%
from dataclasses import asdict

from IPython.display import Markdown

from stokescradle import PRESETS, simulate
from stokescradle import pairwise as pw
from stokescradle.io import read_figure, read_table
from stokescradle.plotting import draw

check = read_table("paper_check").set_index("id")
d = PRESETS["sec63-donahue"]
Markdown(f"Stainless spheres of radius 12.7 mm in 12 Pa s oil at $v_r$ = 0.5 m/s: $h_e$ = {d.h_e(0.5) * 1e6:.3f} µm "
         f"(quoted {check.loc['sec63.h_e', 'quoted']}: {check.loc['sec63.h_e', 'verdict']}), $h_g$ = "
         f"{d.h_g(0.5) * 1e6:.3f} µm (quoted {check.loc['sec63.h_g', 'quoted']}: {check.loc['sec63.h_g', 'verdict']}). "
         f"{check.loc['sec63.h_g', 'note']}.")

# %% [markdown]
# ## The glass criterion for an isolated pair (figure 16)
#
# With $Pg$ fixed by the liquid and the spheres, $Pg = Pg_{ref}/St$: the faster the impact, the
# earlier the oil solidifies. On the approach $\hat v = 1 - S(\hat h)/St$, so the contact gap is the
# root of $1 - S(\hat h)/St = Pg\,\hat h^2$, and $e_{12}$ follows from (5.11) with that gap.
# Figure 16 sets this against a fixed $\hat h_{min}$.

# %%
df, cfg = read_figure("fig16")
draw(df, cfg)

# %%
rows = ["| preset | Pg_ref | St_s (glass) | h_min there | quoted St_s |", "|---|---|---|---|---|"]
for name, key in (("fig16-chrome", "fig16.chrome.St_s"), ("fig16-stainless", "fig16.stainless.St_s")):
    ph = PRESETS[name]
    st, hc = pw.glass_St_s(ph.Pg_ref, ph.e_dry)
    rows.append(f"| {name} | {ph.Pg_ref:.3f} | {float(st):.5f} | {float(hc):.5f} | {check.loc[key, 'quoted']} |")
Markdown("\n".join(rows))

# %% [markdown]
# ## The doublet of §6.4 (figures 17 and 18)
#
# In the experiments spheres 2 and 3 start almost touching, a "doublet" held by its thin film
# ($h_{23}^0$ = 10 µm, against a combined film of 1.5 mm). The package glues that pair at its
# gap, so the approach of sphere 1 is against a mass twice as large: the 1-D phase of notebook 1
# with $\tfrac43 St$. At the 1-2 contact, momentum passes on through two collisions (4.3), first 1-2
# then 2-3, which is exactly the paper's (6.5). The same run, the phases it went through:

# %%
ph = PRESETS["fig17-chrome"].at_St(3.0)
r = simulate(**asdict(ph.collision(criteria=("glass",))))
rows = ["| t | kind | model |", "|---|---|---|"] + [f"| {t:.4f} | {k} | {m} |" for t, k, m in r.phases]
Markdown(f"St = 3 (v1_0 = {ph.v1_0:.4f} m/s): **{r.outcome}**, e12 = {r.e12:.4f}, e23 = {r.e23:.4f}.\n\n"
         + "\n".join(rows))

# %%
df, cfg = read_figure("fig17")
draw(df, cfg)

# %%
c = check["converged"]
Markdown(f"Figure 17 ($h_{{23}}^0$ = 10 µm): FA/RNC at St = {float(c['fig17.St_FA_RNC']):.4f} (quoted "
         f"{check.loc['fig17.St_FA_RNC', 'quoted']}), RNC/FS at {float(c['fig17.St_RNC_FS']):.4f} (quoted "
         f"{check.loc['fig17.St_RNC_FS', 'quoted']}). Neither is reproduced; the evidence: "
         f"{check.loc['fig17.St_FA_RNC', 'note']}; and {check.loc['fig17.St_RNC_FS', 'note']}.")

# %% [markdown]
# Figure 18 uses the 5.1 Pa s oil. Its $p_{gt}$ is not stated; the package takes 21 MPa, the
# two-sphere fit for the same oil (figure 16), as figure 17 takes the 26 MPa fit for its oil. At the
# upper end of the sweep $St \ge Pg_{ref}$, so $Pg \le 1$: the criterion already holds where the
# films touch and the collision is dry from $t = 0$.

# %%
df, cfg = read_figure("fig18")
draw(df, cfg)

# %%
ph = PRESETS["fig18-chrome"]
Markdown(f"For figure 18, $Pg_{{ref}}$ = {ph.Pg_ref:.3f}: the collisions with St above that are dry from "
         "the first touch of the films.")
