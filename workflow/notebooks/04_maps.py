# %% [markdown]
# # 4. Non-pairwise collisions and the outcome maps (§5.3-5.4, figures 12-15)
#
# Sphere 1 catches the 2–3 pair before it separates when
#
# $$\hat d_{23}^0 < \hat h_{23}^0 t_s^*\frac{v_1^s/v_2^s - 1/2}{1 - v_1^s/v_2^s} + \frac{\hat t_s}{2}. \tag{5.21}$$
#
# An outcome is prefixed `FS/` when, after the first contact, both pairs were out of their films
# at some moment and the final state is different (FS/FA, FS/NC, FS/RNC).

# %%
import matplotlib.pyplot as plt

from stokescradle.io import read_table
from stokescradle import simulate

for St in (6, 8, 10, 12, 16):
    r = simulate(St=St, h_min=0.05, e_dry=0.5, d23=3.0)
    print(f"figure 13, St = {St:2d}: {r.outcome:6s} e12 = {r.e12:.4f}, e23 = {r.e23:.4f}")

# %% [markdown]
# The paper calls St = 10 "Newton's cradle"; by its own definition of the prefix it is FS/NC (the
# 1–2 pair separates before the 2–3 films touch).
#
# ## The maps, from the workflow's tables
#
# Each line's boundaries are bisected to $10^{-4}$ in St; where a region begins or ends between two
# lines, lines are added halfway (`y_levels` in the config), so the bars crowd where edges run
# along $\hat d_{23}^0$.

# %%
fig, ax = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
colors = {"FA": "k", "NC": "tab:blue", "RNC": "0.6", "FS": "gold", "FS/FA": "saddlebrown",
          "FS/NC": "lightblue", "FS/RNC": "tan", "undetermined": "red"}
for a, name in zip(ax, ("fig14", "fig15")):
    d = read_table(name)
    for row in d.itertuples(index=False):
        a.plot([row.St_lo, row.St_hi], [row.d23, row.d23], color=colors[row.outcome], lw=3,
               solid_capstyle="butt")
    a.set(xlabel="St", title=name)
    for o, c in colors.items():
        if o in set(d["outcome"]):
            a.plot([], [], color=c, lw=6, label=o)
    a.legend(fontsize=7, loc="upper right")
ax[0].set_ylabel(r"$\hat d_{23}^0$")
plt.tight_layout()

# %% [markdown]
# With equal films the simulated FA/NC boundary sits at St = 5.19, not at the 5.35 that §5.4
# quotes: 5.35 is the edge of the pairwise window (5.19). With $\hat h_{23}^f = 2$ the FA boundary
# does fall on that edge (5.346).
