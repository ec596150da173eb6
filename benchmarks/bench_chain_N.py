"""Benchmark: cost per trajectory against the number of spheres, wet Newton's cradles.

N equal spheres, films touching, h_min 0.05, e_dry 0.9, sphere 1 striking; St log-uniform in
[--St-min, --St-max] (the same St for every N), ``--n`` chains per N, through
``simulate_chains`` (validation and DataFrame included) at rtol 1e-10.  Fastest of ``--rounds``
rounds; also the contacts and the integrator steps per trajectory, and how many ended
`undetermined`.
Usage: python benchmarks/bench_chain_N.py [--N 3 20 --n 200 --rounds 3 --St-min 20 --St-max 1000]
"""
import argparse
import time

import numpy as np

from stokescradle import simulate_chain, simulate_chains

ap = argparse.ArgumentParser()
ap.add_argument("--N", type=int, nargs=2, default=(3, 20))
ap.add_argument("--n", type=int, default=200)
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--St-min", type=float, default=20.0)
ap.add_argument("--St-max", type=float, default=1000.0)
a = ap.parse_args()
St = np.exp(np.random.default_rng(0).uniform(np.log(a.St_min), np.log(a.St_max), a.n))
simulate_chains(St[:2], N=3, h_min=0.05, e_dry=0.9)
print(f"{a.n} cradles per N, St log-uniform in [{a.St_min:g}, {a.St_max:g}], h_min 0.05, e_dry 0.9")
print("| N | µs per trajectory | per pair | contacts | integrator steps | undetermined |")
print("|---|---|---|---|---|---|")
for N in range(a.N[0], a.N[1] + 1):
    times = []
    for _ in range(a.rounds):
        t0 = time.perf_counter()
        df = simulate_chains(St, N=N, h_min=0.05, e_dry=0.9)
        times.append((time.perf_counter() - t0) / a.n)
    steps = np.mean([simulate_chain(s, N=N, h_min=0.05, e_dry=0.9, record=False).steps for s in St[:20]])
    best = min(times) * 1e6
    print(f"| {N} | {best:.0f} | {best / (N - 1):.0f} | {df['n_contacts'].mean():.1f} | {steps:.0f} | "
          f"{int((df['reason'] != 'certified').sum())} |", flush=True)
