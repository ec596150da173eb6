# %% [markdown]
# # 3. Pairwise sequential collisions and their closed forms (§5.2)
#
# With a large air gap the 1–2 collision is isolated. Dividing (5.2) by (2.4) gives
# $St\, d\hat v_{12}/d\hat h_{12} = (1-\hat h_{12})^2/\hat h_{12}$ (5.3), hence
#
# $$St_c = \frac{1-\hat h_{min}^2}{2} - 2(1-\hat h_{min}) + \ln\frac{1}{\hat h_{min}}, \quad St_s = St_c\frac{1+e_{dry}}{e_{dry}}, \quad e_{12} = e_{dry}\Big(1 - \frac{St_s}{St}\Big). \tag{5.5, 5.9, 5.11}$$
#
# The solver must reproduce these; here it does to the solver tolerance.

# %%
import numpy as np
import matplotlib.pyplot as plt

from stokescradle import pairwise as pw
from stokescradle.io import read_table
from stokescradle import simulate

for St, e in ((4.0, 1.0), (5.0, 0.9), (12.0, 0.5)):
    d23 = float(pw.t_s(St, 0.05, e)) / 2 + 5          # (5.12): 1-2 separates first
    r = simulate(St=St, h_min=0.05, e_dry=e, d23=d23, rtol=1e-12, atol=1e-14)
    print(f"St = {St:5g}, e_dry = {e}: t_c {r.first('12', 'contact'):.10f} vs (5.6) {float(pw.t_c(St, 0.05)):.10f};"
          f" e12 {r.e12_s:.10f} vs (5.11) {float(pw.e12(St, 0.05, e)):.10f}")
print("St_s(e=0.5) =", round(float(pw.St_s(0.05, 0.5)), 4), " St_s(e=0.9) =", round(float(pw.St_s(0.05, 0.9)), 4),
      " window (5.19):", [round(float(x), 4) for x in pw.window(0.05, 0.9)])

# %% [markdown]
# ## A finding: the separation time near $St_s$
# §5.2 states $\hat t_s = O(1/(St - St_s))$. The integrand of (5.10) is
# $1/(\epsilon + S(\hat h)/St)$ with $S \sim (1-\hat h)^3/3$ at the film edge, so the singularity is
# $(St - St_s)^{-2/3}$:

# %%
sts = float(pw.St_s(0.05, 1.0))
d = np.logspace(-6, -2, 9)
ts = pw.t_s(sts * (1 + d), 0.05, 1.0)
print("fitted exponent:", np.polyfit(np.log(d), np.log(ts), 1)[0])
d10 = read_table("fig10")
fig, ax = plt.subplots(figsize=(6, 3.6))
for hm, g in d10.groupby("h_min"):
    ax.plot(g["St_over_St_s"], g["t_s"], label=rf"$\hat t_s$, $\hat h_{{min}}={hm:g}$")
ax.set(xlabel=r"$St/St_s$", yscale="log", ylim=(1, 30))
ax.legend(fontsize=7)
