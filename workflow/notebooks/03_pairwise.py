# %% [markdown]
# # 3. Pairwise closed forms (§5.2, figures 9-12)
#
# When the 2-3 air gap $\hat d_{23}^0$ is large, the 1-2 collision is over before sphere 2 reaches
# sphere 3: the three-body problem splits into two-body ones, and §5.2 solves them in closed form.
# This notebook derives each formula, checks it against the solver run on the full model, and
# shows where the printed formulas have misprints (`docs/errata.md`).
#
# ## The isolated pair
#
# With only the 1-2 film acting, (4.1a) divided by (2.4) gives
#
# $$St\,\frac{d\hat v_{12}}{d\hat h_{12}} = \frac{(1-\hat h_{12})^2}{\hat h_{12}}, \tag{5.3}$$
#
# so $St\,\hat v_{12} = St + \Phi(\hat h_{12})$ on the approach, with $S(\hat h) = -\Phi(\hat h)$.
# The pair reaches $\hat h_{min}$ only if $St > S(\hat h_{min})$:
#
# $$St_c = \frac{1-\hat h_{min}^2}{2} - 2(1-\hat h_{min}) + \ln\frac{1}{\hat h_{min}}. \tag{5.5}$$
#
# It rebounds at $e_{dry}$ times its contact speed $1 - St_c/St$, and climbs out again if that
# momentum exceeds $St_c$ once more:
#
# $$St_s = St_c\,\frac{1 + e_{dry}}{e_{dry}}, \qquad e_{12} = e_{dry}\Big(1 - \frac{St_s}{St}\Big). \tag{5.9, 5.11}$$
#
# The times are one quadrature each: $\hat t_c = \int_{h_{min}}^1 d\hat h/(1 - S/St)$ (5.6) and
#
# $$\hat t_s = \hat t_c + \int_{\hat h_{min}}^{1}\frac{d\hat h}{\epsilon + S(\hat h)/St}, \qquad \epsilon = e_{12}. \tag{5.10}$$
#
# **Misprint (5.10).** The paper prints the second denominator term as $S(\hat h)\,St$. The pair
# leaves $\hat h_{min}$ at speed $w = e_{dry}(1 - St_c/St)$; integrating (5.3) outwards from there,
# $|\hat v| = w - St_c/St + S(\hat h)/St$, and $w - St_c/St = e_{dry} - (1 + e_{dry})St_c/St =
# \epsilon$: so $|\hat v| = \epsilon + S(\hat h)/St$, the $S$ term divided by St as in (5.6). The
# solver agrees with the corrected form to its tolerance:

# %%
import numpy as np
from IPython.display import Markdown

from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle.io import read_figure, read_table
from stokescradle.plotting import Drawing, draw

check = read_table("paper_check").set_index("id")
rows = ["| St | e_dry | t_c solver | t_c (5.6) | e12 solver | e12 (5.11) | t_s solver | t_s (5.10) |",
        "|---|---|---|---|---|---|---|---|"]
worst = 0.0
for St, e in ((4.0, 1.0), (5.0, 0.9), (12.0, 0.5)):
    d23 = float(pw.t_s(St, 0.05, e)) / 2 + 5          # (5.12): 1-2 separates before 2-3 films touch
    r = simulate(St=St, h_min=0.05, e_dry=e, d23=d23, rtol=1e-12, atol=1e-14)
    got = (r.first("12", "contact"), r.e12_s, r.first("12", "separate"))
    want = (float(pw.t_c(St, 0.05)), float(pw.e12(St, 0.05, e)), float(pw.t_s(St, 0.05, e)))
    worst = max([worst] + [abs(a - b) for a, b in zip(got, want)])
    rows.append(f"| {St:g} | {e:g} | " + " | ".join(f"{a:.10f} | {b:.10f}" for a, b in zip(got, want)) + " |")
Markdown("\n".join(rows) + f"\n\nLargest difference: {worst:.1e}.")

# %% [markdown]
# (Those are separate phases of the package: the 1-D phase of a pair alone in its film *is* (5.3),
# so the match tests the quadrature and the event bookkeeping, not a second integrator.)
#
# ## Figure 10: the times, and a finding about the singularity at St<sub>s</sub>

# %%
df, cfg = read_figure("fig10")
draw(df, cfg)

# %% [markdown]
# §5.2 says $\hat t_s = O(1/(St - St_s))$. Near the film edge $S(\hat h) \approx (1-\hat h)^3/3$,
# so the rebound integrand of (5.10) is $1/(\epsilon + (1-\hat h)^3/(3St))$, a layer of width
# $(3 St\,\epsilon)^{1/3}$: the integral grows like $\epsilon^{-2/3}$, and
# $\epsilon \propto St - St_s$. The fitted slope:

# %%
sts = float(pw.St_s(0.05, 1.0))
d = np.logspace(-7, -3, 9)
ts = pw.t_s(sts * (1 + d), 0.05, 1.0)
slope = np.polyfit(np.log(d), np.log(ts), 1)[0]
fig = Drawing(figsize=(5.2, 3.4))
ax = fig.subplots()
ax.loglog(d, ts, "o-", label=r"$\hat t_s$ (5.10)")
ax.loglog(d, ts[-1] * (d / d[-1]) ** (-2 / 3), "k--", lw=0.8, label=r"slope $-2/3$")
ax.loglog(d, ts[-1] * (d / d[-1]) ** (-1.0), "k:", lw=0.8, label=r"slope $-1$ (the paper's claim)")
ax.set(xlabel=r"$St/St_s - 1$", ylabel=r"$\hat t_s$")
ax.legend(fontsize=8)
fig.tight_layout()
Markdown(f"Fitted exponent over $St/St_s - 1 = 10^{{-7}}$ to $10^{{-3}}$: **{slope:.3f}** "
         "(against -2/3 = -0.667; the paper's -1 is not the asymptote).")

# %%
fig

# %% [markdown]
# ## Figure 11: restitution of both pairs
#
# After the 1-2 pair separates, sphere 2 moves at $v_2^s = (1 + e_{12})/2$ (5.13) and meets sphere
# 3 as a pair of its own, with its own Stokes number $St^* = (St(1 + e_{dry}) - e_{dry}St_s)/2$
# (5.17) and gap $\hat h_{min}^* = \hat h_{min}/\hat h_{23}^f$; the same closed forms then give
# $e_{23}$ (5.20).

# %%
df, cfg = read_figure("fig11")
draw(df, cfg)

# %% [markdown]
# ## Figure 12: when is the collision pairwise?
#
# Sphere 1, slowed by its rebound, may catch the 2-3 pair again. The collisions stay pairwise when
# the 1-2 pair separates before the 2-3 films touch, (5.12), and sphere 1 does not catch up with
# the departing 2-3 pair before that pair separates, (5.21):
#
# $$\hat d_{23}^0 > \frac{\hat t_s}{2} \quad (5.12), \qquad \hat d_{23}^0 < \hat h_{23}^0\, t_s^*\frac{v_1^s/v_2^s - 1/2}{1 - v_1^s/v_2^s} + \frac{\hat t_s}{2}. \tag{5.21}$$
#
# **Misprint (5.21) or its paraphrase.** Item (iii) and the paragraph after figure 12 write the
# denominator as $v_1^s/v_2^s - 1$; (5.21) itself has $1 - v_1^s/v_2^s$. Sphere 1 is slower than
# sphere 2 after the 1-2 collision, $v_1^s < v_2^s$, so only $1 - v_1^s/v_2^s > 0$ gives a positive
# distance: (5.21) as printed is right.
#
# **Misprint (5.14b).** Sphere 1 can catch the 2-3 pair only if it is faster than that pair's
# centre of mass, $v_1^s > v_2^s/2$. With (5.13), $v_1^s = (1 - e_{12})/2$ and
# $v_2^s = (1 + e_{12})/2$, so $e_{12} < 1/3$, that is $St < 3e_{dry}St_s/(3e_{dry} - 1)$ (5.14a).
# For $e_{dry} = 1$ this is $3St_s/2 = 3St_c$, not the printed $3St_c/2$.
#
# **Misprint (5.15).** The time sphere 2 reaches sphere 3's film is
# $\hat t_{23} = \hat t_s + (\hat d_{23}^0 - \hat t_s/2)/v_2^s$: during the 1-2 collision the
# centre of mass of 1-2 moves at 1/2, so sphere 2 has covered $\hat t_s/2$ of the gap at $\hat t_s$.
# The printed $\hat t_s + (2\hat d_{23}^0 - \hat t_s)/v_2^s$ doubles the second term (a factor
# 1/2 is missing), and is far off against the full model:

# %%
St, e = 8.0, 0.9
d23 = float(pw.t_s(St, 0.05, e)) / 2 + 2.0
r = simulate(St=St, h_min=0.05, e_dry=e, d23=d23, rtol=1e-12, atol=1e-14)
ts = float(pw.t_s(St, 0.05, e))
v2 = float(pw.sphere_velocities(St, 0.05, e)[1])
Markdown(f"St = {St:g}, $e_{{dry}}$ = {e:g}, $\\hat d_{{23}}^0$ = {d23:.4f}: the 2-3 films touch at "
         f"{r.first('23', 'touch'):.8f} in the solver; the corrected (5.15) gives "
         f"{float(pw.t_23(St, 0.05, d23, e)):.8f}; the printed form, {ts + (2 * d23 - ts) / v2:.4f}.")

# %%
df, cfg = read_figure("fig12")
draw(df, cfg)

# %%
c = check["converged"]
Markdown(f"The sequential window of §5.4, (5.19): pairwise collisions with equal films and "
         f"$e_{{dry}} = 0.9$ exist for {float(c['sec52.window_lo']):.4f} < St < {float(c['sec52.window_hi']):.4f} "
         f"(quoted {check.loc['sec52.window_lo', 'quoted']} and {check.loc['sec52.window_hi', 'quoted']}); "
         f"$St_s$ is {float(c['sec52.St_s.e05']):.4f} for $e_{{dry}} = 0.5$ and {float(c['sec52.St_s.e09']):.4f} "
         f"for 0.9 (quoted {check.loc['sec52.St_s.e05', 'quoted']} and {check.loc['sec52.St_s.e09', 'quoted']}).")

# %% [markdown]
# ## Figure 9: when the 2-3 force starts

# %%
df, cfg = read_figure("fig09")
gaps = sorted({sc["d23"] for sc in cfg["scenes"]})
sts = " and ".join(f"{sc['St']:g}" for sc in cfg["scenes"])
t23 = {sc["St"]: check.loc[f"fig09.St{sc['St']:g}.t_contact23"] for sc in cfg["scenes"]
       if f"fig09.St{sc['St']:g}.t_contact23" in check.index}
Markdown(f"Figure 9 has an air gap $\\hat d_{{23}}^0$ = {', '.join(f'{g:g}' for g in gaps)} (the paper: "
         "as thick as the combined film) at St = " + sts + ". The paper's 2-3 contact times are reproduced "
         "only if the 2-3 film force is zero until the 2-3 films touch (the model's own (2.2)): "
         + "; ".join(f"at St = {St:g}, {float(r['converged']):.3f} (the paper {r['quoted']})" for St, r in t23.items())
         + ". Letting it act from $t = 0$ moves the St = 4 contact to about 4.58 "
         "(`docs/errata.md#force-from-film-touch`).")

# %%
draw(df, cfg)
