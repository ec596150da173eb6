"""Benchmark: the figure 14 scene (e_dry 0.9, h_min 0.05, equal films, St 3-10 by d23 0-4).

(a) per point, scipy's solve_ivp stepper RK45 (rtol 1e-8, atol 1e-10) driving the same event
location and outcome logic (``simulate(method="RK45")``), on every ``--stride``-th point;
(b) the compiled machine over the whole grid (``simulate_many``, validation and DataFrame
included) at the tolerance that matches (a)'s accuracy.  Both in one process, interleaved over
``--rounds`` rounds (this machine's speed drifts by tens of per cent from minute to minute);
prints the fastest round's seconds per trajectory of each (timeit's convention) and the ratio of
the medians too, right-hand-side evaluations per trajectory, the ratio,
the fraction of (a)'s points whose outcome differs from a 1e-12 reference, and the largest e
differences.  Usage: python benchmarks/bench_maps.py [--nx 60 --ny 40 --stride 10 --rounds 5]
"""
import argparse
import time

import numpy as np

from stokescradle import Collision, simulate, simulate_many
from stokescradle.batch import run_many
from stokescradle.integrate import Settings

ap = argparse.ArgumentParser()
ap.add_argument("--nx", type=int, default=60)
ap.add_argument("--ny", type=int, default=40)
ap.add_argument("--stride", type=int, default=10)
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--rtol", type=float, default=1e-8, help="compiled machine's tolerance (atol = rtol / 100)")
a = ap.parse_args()

S, D = np.meshgrid(np.linspace(3, 10, a.nx), np.linspace(0, 4, a.ny))
S, D = S.ravel(), D.ravel()
scene = dict(h_min=0.05, e_dry=0.9, hf23=1.0)
sub = np.arange(0, S.size, a.stride)
simulate_many(St=S[:2], d23=D[:2], **scene)                 # load the compiled code first

ta, tb = [], []
for _ in range(a.rounds):
    t0 = time.perf_counter()
    base = [simulate(St=S[j], d23=D[j], method="RK45", rtol=1e-8, atol=1e-10, record=False, **scene) for j in sub]
    ta.append((time.perf_counter() - t0) / sub.size)
    t0 = time.perf_counter()
    df = simulate_many(St=S, d23=D, rtol=a.rtol, atol=a.rtol / 100, **scene)
    tb.append((time.perf_counter() - t0) / S.size)
ratio_median = float(np.median(ta) / np.median(tb))
ta, tb = min(ta), min(tb)
nfev_a = np.mean([r.nfev for r in base])
nfev_b = np.mean(run_many([Collision(St=S[j], d23=D[j], **scene) for j in range(S.size)],
                          Settings(rtol=a.rtol, atol=a.rtol / 100))["nfev"])

ref = [simulate(St=S[j], d23=D[j], rtol=1e-12, atol=1e-14, record=False, **scene) for j in sub]
out_ref = np.array([r.outcome for r in ref])
out_a = np.array([r.outcome for r in base])
out_b = df["outcome"].to_numpy()[sub]
e_err = lambda e, r: np.nanmax(np.abs(np.array(e) - np.array(r)))
print(f"grid {a.ny} x {a.nx} = {S.size} points; baseline on {sub.size} of them; fastest of {a.rounds} rounds")
print(f"(a) solve_ivp RK45 1e-8/1e-10: {ta * 1e3:.2f} ms per trajectory, {nfev_a:.0f} RHS evaluations")
print(f"(b) compiled DOP54 {a.rtol:g}/{a.rtol / 100:g}: {tb * 1e3:.4f} ms per trajectory, {nfev_b:.0f} RHS evaluations")
print(f"ratio (a)/(b) = {ta / tb:.0f} (ratio of the medians {ratio_median:.0f})")
print(f"outcome differs from the 1e-12 reference: (a) {np.mean(out_a != out_ref):.3%}, (b) {np.mean(out_b != out_ref):.3%}")
print(f"largest |e12| error: (a) {e_err([r.e12 for r in base], [r.e12 for r in ref]):.2e}, "
      f"(b) {e_err(df['e12'].to_numpy()[sub], [r.e12 for r in ref]):.2e}")
print(f"largest |e23| error: (a) {e_err([r.e23 for r in base], [r.e23 for r in ref]):.2e}, "
      f"(b) {e_err(df['e23'].to_numpy()[sub], [r.e23 for r in ref]):.2e}")
print(f"outcome differs between (a) and (b): {np.mean(out_a != out_b):.3%}; largest |e12|, |e23| difference "
      f"(a) vs (b): {e_err(df['e12'].to_numpy()[sub], [r.e12 for r in base]):.2e}, "
      f"{e_err(df['e23'].to_numpy()[sub], [r.e23 for r in base]):.2e}")
