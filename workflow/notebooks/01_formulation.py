# %% [markdown]
# # 1. Formulation and dimensionless groups (§2, §4)
#
# Three equal spheres on a line; sphere 1 strikes sphere 2 at speed $v_1^0$. Each pair $i$–$j$
# feels a viscous lubrication force only while its solid gap $h_{ij}$ is inside the combined film
# $h_{ij}^f$ (Kantak & Davis 2006):
#
# $$F_{ij} = 0,\ h_{ij} \ge h_{ij}^f; \qquad F_{ij} = 6\pi\mu a_{ij}^2 v_{ij}\,(1 - h_{ij}/h_{ij}^f)^2/h_{ij},\ h_{ij} < h_{ij}^f. \tag{2.2}$$
#
# With lengths on $h_{12}^0$, speeds on $v_1^0$ and time on $h_{12}^0/v_1^0$, the relative motion is
#
# $$St\,\frac{d\hat v_{12}}{d\hat t} = -\hat v_{12}\frac{(1-\hat h_{12})^2}{\hat h_{12}} + \frac12 \hat v_{23}\frac{(1-\hat h_{23}/\hat h_{23}^f)^2}{\hat h_{23}}, \tag{4.1a}$$
#
# and the mirror image for $\hat v_{23}$ (4.1b), with $d\hat h_{ij}/d\hat t = -\hat v_{ij}$ (2.4) and
# $St = m v_1^0/(6\pi\mu a^2)$, where $a$ and $m$ are the **reduced** radius and mass of a pair.

# %%
import numpy as np
import matplotlib.pyplot as plt

from stokescradle import PRESETS
from stokescradle.lubrication import film_integral, force_factor

h = np.linspace(0.01, 2.2, 500)
fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
for hf in (1.0, 2.0):
    ax[0].plot(h, force_factor(h, hf), label=rf"$h^f = {hf:g}$")
    ax[1].plot(h, film_integral(h, hf), label=rf"$h^f = {hf:g}$")
ax[0].set(xlabel=r"$\hat h$", ylabel=r"$f(\hat h)$", yscale="log", ylim=(1e-3, 1e2))
ax[1].set(xlabel=r"$\hat h$", ylabel=r"$\Phi(\hat h)$")
for a in ax:
    a.legend()
plt.tight_layout()

# %% [markdown]
# The force factor vanishes with zero slope at the film edge, and its integral
# $\Phi(\hat h) = \int_{h^f}^{\hat h} f$ gives the exact invariants used to end every run:
# $K_1 = St\,\hat v_{12} - \Phi_{12} + \Phi_{23}/2$ and $K_2 = St\,\hat v_{23} - \Phi_{23} + \Phi_{12}/2$.
#
# ## The experiments of §6.4 in these units
# The presets hold the sphere and oil data of Donahue et al. (2010b) in SI units; the package turns
# them into the dimensionless groups (here at the impact speed that gives $St = 3$).

# %%
for name, ph in PRESETS.items():
    c = ph.at_St(3.0).collision(criteria=("glass",)) if ph.p_gt else None
    print(f"{name:16s} a = {ph.a * 1e3:.3f} mm, m = {ph.m * 1e3:.1f} g, Pg_ref = {ph.Pg_ref:7.2f}, "
          f"v1_0 at St = 3: {ph.at_St(3.0).v1_0:.3f} m/s, hf23 = {c.hf23:.3f}")
