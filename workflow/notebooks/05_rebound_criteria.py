# %% [markdown]
# # 5. Rebound criteria and the comparison with experiments (§6, figures 16-18)
#
# Three criteria set the contact gap: roughness $h_b$ (6.2), the elastohydrodynamic length
#
# $$h_e = (3\pi\theta\mu a^{3/2} v_r/\sqrt2)^{2/5}, \qquad \theta = 2(1-\nu^2)/(\pi E), \tag{6.3}$$
#
# and the glass transition $h_g = (3\mu a v_r/p_{gt})^{1/2}$ (6.4), i.e. $\hat v/\hat h^2 \ge Pg$ (6.7).
# The largest applies.

# %%
import matplotlib.pyplot as plt

from stokescradle.io import read_table
from stokescradle import PRESETS, simulate
from stokescradle import pairwise as pw

d = PRESETS["sec63-donahue"]
print(f"§6.3: h_e = {d.h_e(0.5) * 1e6:.2f} um (quoted 5), h_g = {d.h_g(0.5) * 1e6:.2f} um (quoted 18)")
for name in ("fig16-chrome", "fig16-stainless"):
    ph = PRESETS[name]
    st, hc = pw.glass_St_s(ph.Pg_ref, ph.e_dry)
    print(f"{name}: Pg_ref = {ph.Pg_ref:.2f}, glass-transition St_s = {float(st):.4f}, h_min there = {float(hc):.4f}")

# %% [markdown]
# $h_g$ with the stated numbers is 15.1 µm; 18 µm would need $v_r = 0.71$ m/s. Both two-sphere
# critical numbers (1.7 and 1.5) are reproduced.
#
# ## The doublet of §6.4
# The 2–3 pair starts glued (the approach runs with $4St/3$); at the 1–2 contact momentum passes on
# through two collisions (4.3), which is exactly (6.5).

# %%
r = simulate(St=3.0, Pg=69.4 / 3.0, e_dry=0.99, hf23=1534 / 412, h23_0=10 / 412, doublet=True)
print(r.outcome, round(r.e12, 4), round(r.e23, 4))
fig, ax = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
for a, name in zip(ax, ("fig17", "fig18")):
    t = read_table(name)
    for curve, g in t.groupby("curve", sort=False):
        a.plot(g["St"], g["e12"], label=f"e12, {curve}")
        a.plot(g["St"], g["e23"], "--", label=f"e23, {curve}")
    a.set(xlabel="St", title=name)
    a.legend(fontsize=7)
plt.tight_layout()
