# %% [markdown]
# # 6. Speed against accuracy
#
# One collision is an event-driven integration: smooth phases between hard contacts, events located
# on the dense output, and an end decided by a certificate from the invariants, not by a clock.
# Here the same scene is integrated by the project's compiled Dormand–Prince 5(4)
# (`stokescradle.machine`) and by scipy's steppers driving the same events from Python, and the error against a tight reference is set against the cost. A step
# $h$ is accepted when the embedded error estimate satisfies
#
# $$\Big\| \frac{h \sum_i E_i k_i}{\mathrm{atol} + \mathrm{rtol}\,|y|} \Big\|_{\mathrm{rms}} \le 1,$$
#
# so the local error is $O(h^5)$ and the step grows like $\mathrm{rtol}^{1/5}$.

# %%
import time

import numpy as np
import matplotlib.pyplot as plt

from stokescradle import simulate, simulate_many

scene = dict(St=8.0, h_min=0.05, e_dry=0.9, d23=1.0)
ref = simulate(**scene, rtol=1e-13, atol=1e-15, record=False)
rows = []
for method in ("DOP54", "RK45", "DOP853"):
    for rtol in (1e-6, 1e-8, 1e-10):
        t0 = time.perf_counter()
        r = simulate(**scene, method=method, rtol=rtol, atol=rtol / 100, record=False)
        rows.append((method, rtol, time.perf_counter() - t0, r.nfev, abs(r.e23 - ref.e23), r.outcome))
for row in rows:
    print("%-7s rtol %.0e: %.4f s, %5d RHS, |e23 error| %.1e, %s" % row)

# %%
fig, ax = plt.subplots(figsize=(5.5, 3.6))
for method in ("DOP54", "RK45", "DOP853"):
    sel = [r for r in rows if r[0] == method]
    ax.loglog([max(r[4], 1e-16) for r in sel], [r[3] for r in sel], "o-", label=method)
ax.set(xlabel=r"$|e_{23}$ error$|$", ylabel="RHS evaluations")
ax.legend()

# %% [markdown]
# Many points at once: `simulate_many` runs every trajectory through the same compiled machine in
# one loop, without returning to Python between points.

# %%
St = np.linspace(3, 10, 200)
t0 = time.perf_counter()
df = simulate_many(St=St, h_min=0.05, e_dry=0.9, d23=2.0, rtol=1e-8, atol=1e-10)
print(f"{len(St)} trajectories in {time.perf_counter() - t0:.2f} s;", df["outcome"].value_counts().to_dict())
