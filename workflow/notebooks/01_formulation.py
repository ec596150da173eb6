# %% [markdown]
# # 1. The formulation (§2, §4): force law, dimensionless groups, invariants, energy
#
# Three equal spheres lie on a line, each coated with a thin layer of viscous oil. Sphere 1 moves
# towards sphere 2 at speed $v_1^0$, and spheres 2 and 3 are at rest. This notebook sets up the
# model the whole paper rests on: which force acts, in which units, and the two exact invariants
# that let the package compute a collision phase by phase instead of integrating everything.
#
# ## The force of a film
#
# While the solid gap $h_{ij}$ between spheres $i$ and $j$ is inside the combined thickness of
# their two oil layers, $h_{ij}^f$, the squeezed liquid resists the approach with the lubrication
# force of two spheres, reduced as the film thins out towards its edge (Kantak & Davis 2006):
#
# $$F_{ij} = 6\pi\mu a_{ij}^2 \frac{v_{ij}}{h_{ij}} \Big(1 - \frac{h_{ij}}{h_{ij}^f}\Big)^2, \qquad h_{ij} < h_{ij}^f, \tag{2.2}$$
#
# and $F_{ij} = 0$ outside the film: there is no liquid bridge and no attraction. The gaps close at
# the relative speeds, $d h_{ij}/dt = -v_{ij}$ (2.4). A pair reaching its contact gap $h_{min}$
# (the roughness, §6) collides like dry spheres with restitution $e_{dry}$ (4.3).
#
# ## Dimensionless groups
#
# Lengths on $h_{12}^0$ (the 1-2 film), speeds on $v_1^0$, time on $h_{12}^0/v_1^0$. One number is
# left, the Stokes number built on the **reduced** mass and radius of a pair,
# $m = M/2$, $a = R/2$:
#
# $$St = \frac{m v_1^0}{6\pi\mu a^2}.$$
#
# With the force factor $f(\hat h) = (1 - \hat h/\hat h^f)^2/\hat h$, the relative motion is
#
# $$St\,\frac{d\hat v_{12}}{d\hat t} = -f_{12}\,\hat v_{12} + \tfrac12 f_{23}\,\hat v_{23}, \qquad St\,\frac{d\hat v_{23}}{d\hat t} = -f_{23}\,\hat v_{23} + \tfrac12 f_{12}\,\hat v_{12}. \tag{4.1}$$
#
# The factor 1/2 is sphere 2 sharing its momentum change between the two pairs. The package's
# `lubrication` module holds $f$ and its integral $\Phi$; here they are for the two film
# thicknesses the paper uses.

# %%
import numpy as np
from IPython.display import Markdown

from stokescradle import PRESETS, simulate
from stokescradle.system.lubrication import energy, film_integral, force_factor, invariants
from stokescradle.plotting import Drawing

h = np.linspace(0.01, 2.2, 600)
fig = Drawing(figsize=(9, 3.2))
ax = fig.subplots(1, 2)
for hf in (1.0, 2.0):
    ax[0].plot(h, force_factor(h, hf), label=rf"$\hat h^f = {hf:g}$")
    ax[1].plot(h, film_integral(h, hf), label=rf"$\hat h^f = {hf:g}$")
ax[0].set(xlabel=r"$\hat h$", ylabel=r"$f(\hat h)$", yscale="log", ylim=(1e-3, 1e2), title="force factor")
ax[1].set(xlabel=r"$\hat h$", ylabel=r"$\Phi(\hat h)$", title=r"its integral from the film edge")
for a in ax:
    a.legend()
fig.tight_layout()
fig

# %% [markdown]
# The factor vanishes with zero slope at the film edge, so a pair enters its film without a jolt;
# near contact it grows like $1/\hat h$ and its integral like $\ln \hat h$: a pair can be stopped by
# the film only if its momentum is below a finite threshold, the critical Stokes number of §5.2.
#
# ## Two invariants
#
# Because $d\hat h/d\hat t = -\hat v$, the force is an exact derivative:
# $-f(\hat h)\,\hat v = f(\hat h)\, d\hat h/d\hat t = d\Phi/d\hat t$. Equations (4.1) integrate once,
# between any two hard contacts:
#
# $$K_1 = St\,\hat v_{12} - \Phi_{12} + \tfrac12\Phi_{23}, \qquad K_2 = St\,\hat v_{23} - \Phi_{23} + \tfrac12\Phi_{12}.$$
#
# So the speeds are functions of the gaps, $\hat{\mathbf v} = (\mathbf K + A\mathbf u)/St$ with
# $\mathbf u = (\Phi_{12}, \Phi_{23})$ and $A = \left(\begin{matrix}1 & -1/2\\ -1/2 & 1\end{matrix}\right)$:
# only the two gaps evolve. When one pair is out of its film its $\Phi$ is zero, the other pair
# moves alone, and its speed follows from its own gap; its time is one quadrature of $1/\hat v$. This
# is why the package computes most phases in closed form (notebook 6 counts them).
#
# ## The energy, and why a run can stop
#
# The relative kinetic energy $E = \hat v_{12}^2 + \hat v_{12}\hat v_{23} + \hat v_{23}^2$ (the rest
# of the kinetic energy is fixed by momentum) obeys, from (4.1),
#
# $$\frac{dE}{d\hat t} = -\frac{3}{2\,St}\big(f_{12}\,\hat v_{12}^2 + f_{23}\,\hat v_{23}^2\big) \le 0.$$
#
# With $\mathbf u^* = -A^{-1}\mathbf K$ the same statement reads
# $W = (\mathbf u - \mathbf u^*)^T A (\mathbf u - \mathbf u^*) = \tfrac43 St^2 E$, never
# increasing: the state is trapped in an ellipse. If that ellipse lies inside both films and away
# from both contact gaps, nothing can ever happen again, and the run ends with a certified outcome
# instead of a guess at a stopping time.
#
# A trajectory shows it: figure 3's scene at $St = 8$, equal films, $e_{dry} = 1$.

# %%
r = simulate(St=8.0, h_min=0.05, e_dry=1.0, t_out=6.0)
K1, K2 = invariants(8.0, r.h12, r.h23, r.v12, r.v23)
E = energy(r.v12, r.v23)
contacts = [t for t, pair, kind in r.events if kind == "contact"]
fig = Drawing(figsize=(9, 3.4))
ax = fig.subplots(1, 2)
ax[0].plot(r.t, K1, label=r"$K_1$")
ax[0].plot(r.t, K2, "--", label=r"$K_2$")
ax[1].plot(r.t, E, color="k", label=r"$E$")
for a in ax:
    for t in contacts:
        a.axvline(t, color="0.6", lw=0.8, ls=":")
    a.set(xlabel=r"$\hat t$")
    a.legend()
ax[0].set(title="invariants: constant between contacts (dotted)")
ax[1].set(title="energy: never increases")
fig.tight_layout()
fig

# %%
between = [(a, b) for a, b in zip([0.0] + contacts, contacts + [r.t[-1]])]
segments = [K1[(r.t > a) & (r.t < b)] for a, b in between]
drift = max(float(s.max() - s.min()) for s in segments if len(s))
rise = float(np.max(np.diff(E), initial=0))
Markdown(f"Along this trajectory ({r.outcome}, contacts at "
         f"{', '.join(f'{t:.3f}' for t in contacts)}), the largest change of $K_1$ between contacts is "
         f"{drift:.1e} and the largest step-to-step rise of $E$ is {rise:.1e}: round-off. The contacts "
         f"(4.3) conserve momentum and, with $e_{{dry}} = 1$, the energy too.")

# %% [markdown]
# ## The experiments of §6.4 in these units
#
# The package keeps the sphere and oil data of Donahue et al. (2010b) in SI units
# (`stokescradle.PRESETS`) and turns them into the dimensionless groups. Here each is shown at the
# impact speed that gives $St = 3$; $Pg_{ref}$ is the glass-transition group of §6.3 at the
# reference speed.

# %%
rows = ["| preset | a (mm) | m (g) | Pg_ref | v1_0 at St = 3 (m/s) | hf23 |", "|---|---|---|---|---|---|"]
for name, ph in PRESETS.items():
    at = ph.at_St(3.0)
    hf23 = at.collision(criteria=("glass",)).hf23 if ph.p_gt else float("nan")
    rows.append(f"| {name} | {ph.a * 1e3:.3f} | {ph.m * 1e3:.1f} | {ph.Pg_ref:.2f} | {at.v1_0:.3f} | {hf23:.3f} |")
Markdown("\n".join(rows))
