"""The scans of issue 17, whole (tests/test_thresholds.py runs parts of them):

* ``thresholds``: St_c, St_s and the window edges (5.19) times 1 + {-1e-9, -1e-12, 0, 1e-12, 1e-9},
  h_min {0.01, 0.05, 0.1} x e_dry {1, 0.9, 0.5} x d23 {0, 1, 10} x hf23 {1, 2}: runs not
  certified, and exact-threshold results equal to neither one-sided limit (1e-12 away);
* ``low_e``: 30 000 random points, e_dry 0.005-0.1, St 1-1000, h_min 1e-4-0.1 (log-uniform),
  d23 {0, 0.04, 1}, hf23 {0.5, 1, 2}: how many end other than certified;
* ``fig14``: 100 000 random points of figure 14's scene (St 3-10, d23 0-4, e_dry 0.9, h_min 0.05)
  at each ``--rtol`` (atol = rtol / 100): how many end other than certified.
Usage: python benchmarks/scans.py [thresholds] [low_e] [fig14 --rtol 1e-5 1e-7]
"""
import argparse
import itertools
import time

import numpy as np

from stokescradle import pairwise as pw
from stokescradle import simulate, simulate_many


def thresholds():
    eps = (-1e-9, -1e-12, 0.0, 1e-12, 1e-9)
    runs, bad, undetermined = 0, [], 0
    for h, e, d, hf in itertools.product((0.01, 0.05, 0.1), (1.0, 0.9, 0.5), (0.0, 1.0, 10.0), (1.0, 2.0)):
        lo, hi = pw.window(h, e)
        named = {"St_c": float(pw.St_c(h)), "St_s": float(pw.St_s(h, e)), "window lo": float(lo)}
        if np.isfinite(hi):
            named["window hi"] = float(hi)
        for name, St in named.items():
            res = [simulate(St=St * (1 + k), h_min=h, e_dry=e, d23=d, hf23=hf, record=False) for k in eps]
            runs += len(res)
            undetermined += sum(r.reason != "certified" for r in res)
            at = res[2]
            same = [at.outcome == r.outcome and abs(at.e12 - r.e12) < 1e-6 and abs(at.e23 - r.e23) < 1e-6
                    for r in (res[1], res[3])]
            if not any(same):
                bad.append((name, h, e, d, hf))
    print(f"thresholds: {runs} runs, {undetermined} not certified, {len(bad)} exact-threshold results "
          f"equal to neither limit {bad[:5]}")


def low_e(n=30_000):
    rng = np.random.default_rng(17)
    df = simulate_many(St=np.exp(rng.uniform(0, np.log(1000), n)), h_min=np.exp(rng.uniform(np.log(1e-4), np.log(0.1), n)),
                       e_dry=rng.uniform(0.005, 0.1, n), d23=rng.choice([0.0, 0.04, 1.0], n),
                       hf23=rng.choice([0.5, 1.0, 2.0], n))
    print(f"low_e: {n} points, {df['reason'].value_counts().to_dict()}")


def fig14(rtols, n=100_000):
    rng = np.random.default_rng(5)
    S, D = rng.uniform(3, 10, n), rng.uniform(0, 4, n)
    for rtol in rtols:
        df = simulate_many(St=S, d23=D, h_min=0.05, e_dry=0.9, rtol=rtol, atol=rtol / 100)
        print(f"fig14 at rtol {rtol:g}: {n} points, {df['reason'].value_counts().to_dict()}")


ap = argparse.ArgumentParser()
ap.add_argument("scans", nargs="*", default=["thresholds", "low_e", "fig14"])
ap.add_argument("--rtol", type=float, nargs="+", default=[1e-5, 1e-7])
a = ap.parse_args()
for scan in a.scans:
    t0 = time.perf_counter()
    {"thresholds": thresholds, "low_e": low_e, "fig14": lambda: fig14(a.rtol)}[scan]()
    print(f"  ({time.perf_counter() - t0:.0f} s)")
