# %% [markdown]
# # 6. Speed against accuracy: choosing a method
#
# A collision is a sequence of smooth phases separated by events: a film touched, a contact at
# $\hat h_{min}$, a film left. The accuracy that matters is therefore not only the error of a step
# but whether each event is found, and found at the right place. This notebook reads the two
# method studies of the workflow (`figures/work_precision.csv`, `figures/stability.csv`) for a user
# who must choose a method for a sweep, and counts how the package itself spends its work.
#
# ## Each phase with the least model that is exact
#
# Between contacts the invariants of notebook 1 make the speeds functions of the gaps, so:
#
# * **free** flight (no pair in its film): constant speeds, the next film entry in closed form;
# * **pair** (one pair in its film): $St\,\hat v = K + \Phi(\hat h)$ (5.3), the contact, stall or
#   exit gap algebraic, its time one quadrature of $1/\hat v$;
# * **glued** (a resting doublet): the same with $\tfrac43 St$;
# * **coupled** (both films act): the reduced system $d\hat{\mathbf h}/d\hat t = -\hat{\mathbf v}(\hat{\mathbf h})$,
#   integrated by Dormand-Prince 5(4) with events on its interpolant. A step is accepted when
#
# $$\left\| \frac{h \sum_i E_i k_i}{\mathrm{atol} + \mathrm{rtol}\,|y|} \right\|_{\mathrm{rms}} \le 1 .$$
#
# How often each is used on the scene of figure 14 (every result lists its phases):

# %%
import numpy as np
from IPython.display import Markdown

from stokescradle import simulate
from stokescradle.io import read_table
from stokescradle.plotting import stability, work_precision

counts = {}
for St in np.linspace(3.0, 10.0, 15):
    for d23 in np.linspace(0.0, 4.0, 9):
        r = simulate(St=St, h_min=0.05, e_dry=0.9, d23=d23, record=False)
        for _, kind, model in r.phases:
            counts[(kind, model)] = counts.get((kind, model), 0) + 1
total = sum(counts.values())
rows = ["| phase | model | share of phases |", "|---|---|---|"]
rows += [f"| {k} | {m} | {100 * n / total:.1f} % |" for (k, m), n in sorted(counts.items(), key=lambda x: -x[1])]
Markdown(f"{total} phases over 135 collisions of the figure 14 scene:\n\n" + "\n".join(rows))

# %% [markdown]
# Only the coupled phases need an integrator at all; that is where the methods below differ.
#
# ## Work against precision
#
# Five scenes, each method at several steps or tolerances: wall time per trajectory (median of the
# workflow's repeats, measured in the one process that wrote the table) against the relative error
# of $e_{12}$, $e_{23}$; the reference is the closed form where the paper has one, else DOP54 at
# $10^{-12}$. A red ring marks a wrong outcome or a failed run.

# %%
wp = read_table("work_precision")
work_precision(wp)

# %%
best = []
for scene, g in wp.groupby("scene", sort=False):
    g = g.assign(err=g[["err_e12", "err_e23"]].max(axis=1))
    ok = g[g["outcome_right"].astype(bool) & (g["err"] < 1e-6)]
    pick = ok.loc[ok["wall"].idxmin()] if len(ok) else None
    wrong = sorted(set(g.loc[~g["outcome_right"].astype(bool), "method"]))
    best.append(f"| {scene} | " + (f"{pick['method']} at {pick['setting']:g}" if pick is not None else "none")
                + f" | {', '.join(wrong) or 'none'} |")
Markdown("| scene | cheapest run with error below 1e-6 | methods with a wrong outcome somewhere |\n|---|---|---|\n"
         + "\n".join(best))

# %%
ours = {"DOP54", "DOP54, 1-D integrated"}
picks = [row.split(" | ")[1].rsplit(" at ", 1)[0] for row in best]
Markdown("How to read it: the fixed-step RK2 (the paper's method) and RK4 stay at errors of $10^{-3}$ to "
         "$10^{-1}$ at any affordable step, because a fixed step cannot land on an event: the contact is found "
         "up to a step late and the rebound starts from the wrong gap. The adaptive scipy methods reach small "
         "errors, but each event returns to Python. "
         + ("On every scene the cheapest run below $10^{-6}$ is the package's compiled DOP54"
            if set(picks) <= ours else "The cheapest runs are listed above")
         + ". 'DOP54, 1-D integrated' is the same integrator with the one-pair phases integrated instead of "
         "solved in closed form. Both reach round-off in e on the isolated scene at any tolerance, because the "
         "speeds are algebraic in the gaps: e depends on where a contact happens (at $\\hat h_{min}$, "
         "exactly), not on when. Integration errors show up in the times, and in the coupled phases.")

# %% [markdown]
# ## Where methods fail
#
# The stability study runs reduced grids of figures 14 and 8 with each method and counts the
# failure kinds: a wrong outcome, a step through $\hat h_{min}$ (the contact missed), a
# separation missed or found late (the run stopped at a fixed time with the pair still in its
# film), a non-positive gap, an undetermined end.

# %%
st = read_table("stability")
stability(st)

# %%
fixed = st[st["method"].isin(["RK2 (paper)", "RK4 fixed"])]
worst = fixed.loc[fixed["misclassified"].idxmax()]
finest = fixed[fixed["setting"] == fixed["setting"].min()]
Markdown(f"The fixed-step methods misclassify up to {100 * worst['misclassified']:.0f} % of the "
         f"{worst['grid']} points ({worst['method']}, dt = {worst['setting']:g}); even at the finest step, "
         f"dt = {finest['setting'].min():g}, they get {100 * finest['misclassified'].min():.0f}-"
         f"{100 * finest['misclassified'].max():.0f} % wrong, because a fixed final time cannot see a slow "
         f"separation. Refining the step cures the missed contacts, not the clock. RK2 and RK4 fail alike: "
         f"the error is in the events, not in the order of the stepper.")

# %% [markdown]
# ## The recommendation
#
# * For sweeps: `simulate_many` (the compiled machine, DOP54 with exact 1-D phases) at its
#   default tolerances; the outcome is certified, never decided by a stopping time.
# * For a check of the package against an independent integrator: `method="DOP853"` or `"Radau"`
#   at rtol $10^{-10}$ (same events, scipy's stepping).
# * Never a fixed step with a fixed final time for outcome maps: the failures above are what such a
#   map contains.
