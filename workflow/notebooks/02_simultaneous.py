# %% [markdown]
# # 2. Simultaneous collisions (§5.1, figures 3-8)
#
# With $d_{23}^0 = 0$ the 2–3 films touch at $t = 0$. A pair that closes to its contact gap
# $\hat h_{min}$ collides instantly:
#
# $$v_{ij}^a = -e_{dry} v_{ij}^b, \qquad v_{jk}^a = v_{jk}^b + (1 + e_{dry}) v_{ij}^b/2. \tag{4.3}$$
#
# The wet restitution coefficients are $e_{ij} = |v_{ij}^f|/v_{12}^0$ (5.1), zero for a pair that
# stays together.

# %%
import matplotlib.pyplot as plt

from stokescradle.io import read_table
from stokescradle import simulate

for hf23 in (1.0, 2.0):
    for St in (4.0, 5.0, 8.0):
        r = simulate(St=St, h_min=0.05, e_dry=1.0, hf23=hf23)
        print(f"hf23 = {hf23:g}, St = {St:g}: {r.outcome:4s} e12 = {r.e12:.4f}, e23 = {r.e23:.4f}, "
              f"1-2 contact at {r.first('12', 'contact'):.3f}, 2-3 contact at {r.first('23', 'contact'):.3f}")

# %% [markdown]
# Figure 3 quotes the contacts at 1.01 and 2.64 (St = 4) and 0.98 and 2.17 (St = 8): all four are
# reproduced. §5.1 also says that St = 5 with equal films "still yields FA"; the model gives NC, as
# does the paper's own figure 5 (NC above St = 4.8): the sentence contradicts the figure.
#
# ## Figures 5 and 6 from the workflow's tables

# %%
fig, ax = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
for a, name in zip(ax, ("fig05", "fig06")):
    d = read_table(name)
    a.plot(d["St"], d["e12"], label=r"$e_{12}$")
    a.plot(d["St"], d["e23"], "--", label=r"$e_{23}$")
    if name == "fig06":
        a.plot(d["St"], d["e12_s"], ":", label=r"$e_{12}^s$")
    a.set(xlabel="St", title=name)
    a.legend()
plt.tight_layout()

# %% [markdown]
# The boundaries in these tables were bisected to $10^{-4}$: FA/NC at 4.7554 (figure 5; the paper
# says 4.8), FA/RNC at 4.7834 and RNC/FS at 6.0716 (figure 6; the paper says 6.0).
