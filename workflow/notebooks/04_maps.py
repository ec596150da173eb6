# %% [markdown]
# # 4. Sequential collisions and the outcome maps (§5.3-5.4, figures 13-15)
#
# With an air gap between spheres 2 and 3, the collisions come one after another, but not always
# pairwise: sphere 1, after bouncing off sphere 2, can catch the 2-3 pair again. This notebook
# follows one such sequence in time, derives the window in which the pairwise picture holds,
# and reads the two outcome maps of §5.4, including the slow "drift-back" near their boundaries
# that a fixed stopping time gets wrong.
#
# ## Compound outcomes
#
# An outcome is written `FS/X` when, after the first contact, there was a moment at which no pair's
# films overlapped (all three spheres apart), and the final state X is different: FS/FA,
# FS/NC, FS/RNC. The spheres separated and then met again.
#
# ## Figure 13: one scene, five Stokes numbers
#
# $\hat h_{min} = 0.05$, $e_{dry} = 0.5$, $\hat d_{23}^0 = 3$.

# %%
from IPython.display import Markdown

from stokescradle import pairwise as pw
from stokescradle import simulate
from stokescradle.io import read_figure, read_table
from stokescradle.plotting import draw

check = read_table("paper_check").set_index("id")
df, cfg = read_figure("fig13")
draw(df, cfg)

# %%
rows = ["| St | outcome | e12 | e23 | contacts | events (t, pair, kind) |", "|---|---|---|---|---|---|"]
for St in (6.0, 8.0, 10.0, 12.0, 16.0):
    r = simulate(St=St, h_min=0.05, e_dry=0.5, d23=3.0)
    ev = ", ".join(f"{t:.2f} {p} {k}" for t, p, k in r.events[:6])
    rows.append(f"| {St:g} | {r.outcome} | {r.e12:.4f} | {r.e23:.4f} | {r.n_contacts} | {ev} |")
Markdown("\n".join(rows))

# %% [markdown]
# The paper calls St = 10 "Newton's cradle". By its own definition of the prefix it is FS/NC: the
# 1-2 pair separates before the 2-3 films touch, so all three are apart for a while.
#
# ## The window of sequential collisions (5.19)
#
# In the pairwise picture (notebook 3) the 1-2 collision ends first, then the 2-3 one. The 2-3
# pair separates from its own collision when $St^* > St_s^*$, which with (5.17) is
#
# $$St > St_s\,\frac{2 + e_{dry}}{1 + e_{dry}}; \tag{5.18}$$
#
# and sphere 1, rebounding slower, still catches the departing 2-3 pair when it is faster than
# that pair's centre of mass, $St < 3e_{dry}St_s/(3e_{dry}-1)$ (5.14a). Where both hold,
#
# $$St_s\,\frac{2 + e_{dry}}{1 + e_{dry}} < St < \frac{3 e_{dry}\,St_s}{3e_{dry} - 1}, \tag{5.19}$$
#
# two pairwise collisions are followed by a third: sphere 1 hits sphere 2 again. Below the window
# the 2-3 pair does not separate; above it sphere 1 never catches up. For $e_{dry} = 1$ the window
# is empty.

# %%
lo, hi = (float(x) for x in pw.window(0.05, 0.9))
Markdown(f"For $\\hat h_{{min}} = 0.05$, $e_{{dry}} = 0.9$: {lo:.6f} < St < {hi:.6f} (the paper: "
         f"{check.loc['sec52.window_lo', 'quoted']} < St < {check.loc['sec52.window_hi', 'quoted']}). "
         f"For $e_{{dry}} = 1$ the two ends are {float(pw.window(0.05, 1.0)[0]):.4f} and "
         f"{float(pw.window(0.05, 1.0)[1]):.4f}: no window.")

# %% [markdown]
# ## Figure 14: equal films
#
# The map's lines are bisected in St to $10^{-4}$; between grid lines a region is the polygon
# through the bisected points, and where an outcome begins or ends between two lines, lines are
# added halfway (`y_levels` in the config).

# %%
df, cfg = read_figure("fig14")
draw(df, cfg)

# %%
c = check["converged"]
Markdown(f"§5.4 says the ultimate outcome is FA below and NC above St = {check.loc['fig14.St_FA_NC', 'quoted']}. "
         f"The converged FA/NC boundary is at St = {float(c['fig14.St_FA_NC']):.4f} (verdict: "
         f"{check.loc['fig14.St_FA_NC', 'verdict']}). The check's evidence: {check.loc['fig14.St_FA_NC', 'note']}.")

# %% [markdown]
# ## Figure 15: a thicker 2-3 film
#
# With $\hat h_{23}^f = 2$ the RNC region of §5.1 reappears, and FS/ outcomes fill the band where
# the air gap lets all three spheres part before the final state.

# %%
df, cfg = read_figure("fig15")
draw(df, cfg)

# %%
Markdown(f"The FA/RNC boundary converges to St = {float(c['fig15.St_FA_RNC']):.6f}, the window edge "
         f"{hi:.6f} to $10^{{-6}}$ (quoted {check.loc['fig15.St_FA_RNC', 'quoted']}); RNC/FS is at "
         f"{float(c['fig15.St_RNC_FS']):.4f} (quoted {check.loc['fig15.St_RNC_FS', 'quoted']}: "
         f"{check.loc['fig15.St_RNC_FS', 'verdict']}); the smallest gap with a full separation before the final "
         f"state, at St = 5.36, is $\\hat d_{{23}}^0$ = {float(c['fig15.d23_FS_first']):.4f} (quoted "
         f"{check.loc['fig15.d23_FS_first', 'quoted']}).")

# %% [markdown]
# ## Drift-back: why a map needs a certificate, not a clock
#
# Just below the window edge, the 1-2 pair leaves its film so slowly, and sphere 1 is so nearly
# as fast as the receding 2-3 pair, that the final 1-2 touch comes after an enormous time. A
# simulation stopped at a fixed $T$ calls these points RNC (1-2 apart); the exact answer is FS/FA.
# The package finds the touch exactly (the root of the 1-D phase of notebook 1), however late.

# %%
rows = ["| St | outcome | 1-2 films meet again at | phases |", "|---|---|---|---|"]
for St in (lo - 1e-4, hi - 1e-4, hi - 1e-5, hi - 1e-6, hi + 5e-6):
    r = simulate(St=St, h_min=0.05, e_dry=0.9, hf23=2.0, d23=3.0, record=False)
    again = [t for t, p, k in r.events if p == "12" and k == "touch" and t > 0]
    rows.append(f"| {St:.7f} | {r.outcome} | {f'{again[-1]:.4g}' if again else 'never'} | {len(r.phases)} |")
Markdown("\n".join(rows) + f"\n\nWindow edge: {hi:.8f}. The time to the last touch grows without bound "
         "as St approaches the edge from below; just above it the 1-2 pair never returns.")
