"""Benchmark: the figure 14 grid (e_dry 0.9, h_min 0.05, equal films; St 3-10 by d23 0-4, 60 x 40).

Side by side in one process, interleaved over ``--rounds`` rounds (this machine's speed drifts by
tens of per cent from minute to minute; the fastest round of each is reported, and the ratio of
the medians too):

(a) the baseline a user would write: per point, ``scipy.integrate.solve_ivp(method="RK45",
    rtol=1e-8, atol=1e-10)`` on the 4-D system (2.4), (4.1) with terminal contact events and
    (4.3) applied by hand, run in spans (50 time units, doubling) until the state has settled
    (each pair receding outside its film, or at rest in it, |v| < 1e-9), or after 200 contacts
    (a chatter, which never ends without a resting-contact rule: the state then is read as it
    is); on every ``--stride``-th point;
(b) the ece98a9 machine (this repository before the reduced system and the exact 1-D phases),
    loaded from the git history, at the tolerance that gives it the target accuracy;
(b2) the 2186869 package (the last three-sphere-only core, before the N-sphere one), loaded from
    the git history as a package of its own, its ``simulate_many`` at ``--rtol``;
(c) this package's ``simulate_many`` (validation and DataFrame included) at ``--rtol``, and (c')
    its compiled loop alone (``stokescradle.runner.run`` on packed chains, as (b) is).

Each of (b2), (c) is run at ``--rtol`` (or (b2) at ``--prev-rtol``) (atol = rtol / 100); the share of ``undetermined`` is
printed, since a speed holds only at a tolerance that leaves none on the scene.

Accuracy: the largest |e23| error and the share of outcomes that differ from a reference, the
package at rtol 1e-12, atol 1e-14, on the baseline's points.  Also printed: integrator steps and
right-hand-side evaluations per trajectory, and the share of each phase model.
Usage: python benchmarks/bench_maps.py [--nx 60 --ny 40 --stride 10 --rounds 5 --rtol 1e-6]
"""
import argparse
import importlib
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from stokescradle import runner, simulate, simulate_many
from stokescradle.params import Chain, Settings

ap = argparse.ArgumentParser()
ap.add_argument("--nx", type=int, default=60)
ap.add_argument("--ny", type=int, default=40)
ap.add_argument("--stride", type=int, default=10)
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--rtol", type=float, default=1e-6, help="this package's rtol (atol = rtol / 100)")
ap.add_argument("--old-rtol", type=float, default=1e-10, help="ece98a9's rtol (atol = rtol / 100)")
ap.add_argument("--prev-rtol", type=float, default=None,
                help="2186869's rtol (atol = rtol / 100; default: --rtol): each at the loosest tolerance "
                     "that leaves no undetermined on random points of the scene")
a = ap.parse_args()
a.prev_rtol = a.rtol if a.prev_rtol is None else a.prev_rtol
H_MIN, E_DRY = 0.05, 0.9


def baseline(St, d23, rtol=1e-8, atol=1e-10, span=50.0, t_end=1e6, max_contacts=200):
    """(outcome, e12, e23, nfev): the plain solve_ivp collision described above."""
    f = lambda h: (1 - h) ** 2 / h if h < 1 else 0.0

    def rhs(t, y):
        p, q = y[2] * f(y[0]), y[3] * f(y[1])
        return [-y[2], -y[3], (-p + q / 2) / St, (-q + p / 2) / St]
    events = [lambda t, y: y[0] - H_MIN, lambda t, y: y[1] - H_MIN]
    for ev in events:
        ev.terminal, ev.direction = True, -1
    y, t, nfev, contacts = np.array([1.0, 1.0 + d23, 1.0, 0.0]), 0.0, 0, 0
    while t < t_end and contacts < max_contacts:
        s = solve_ivp(rhs, (t, t + span), y, method="RK45", rtol=rtol, atol=atol, events=events)
        nfev += s.nfev
        hit = [i for i in range(2) if len(s.t_events[i])]
        if hit:
            p = min(hit, key=lambda i: s.t_events[i][0])
            t, y = s.t_events[p][0], s.y_events[p][0].copy()
            y[3 - p] += (1 + E_DRY) / 2 * y[2 + p]
            y[2 + p] *= -E_DRY
            contacts += 1
            continue
        t, y, span = s.t[-1], s.y[:, -1], 2 * span
        out = y[:2] >= 1.0
        receding = [out[p] and y[2 + p] <= 0 for p in range(2)]
        at_rest = [not out[p] and abs(y[2 + p]) < 1e-9 for p in range(2)]
        if all(r or z for r, z in zip(receding, at_rest)):
            break
    out = y[:2] >= 1.0
    labels = {(False, False): "FA", (False, True): "NC", (True, False): "RNC", (True, True): "FS"}
    return labels[tuple(out)], abs(y[2]) * out[0], abs(y[3]) * out[1], nfev


def old_machine():
    """ece98a9's compiled machine from the git history, as a module of its own."""
    root = Path(tempfile.mkdtemp()) / "ece98a9"
    root.mkdir()
    for name in ("machine.py", "lubrication.py"):
        src = subprocess.run(["git", "show", f"ece98a9:src/stokescradle/{name}"], check=True,
                             capture_output=True, text=True).stdout
        (root / name).write_text(src)
    (root / "__init__.py").write_text("")
    sys.path.insert(0, str(root.parent))
    return importlib.import_module("ece98a9.machine")


def run_old(M, S, D, rtol):
    n = S.size
    Ps = np.column_stack([S, np.full(n, E_DRY), np.ones(n), np.full(n, H_MIN), np.zeros(n), np.zeros(n)])
    settings = (rtol, rtol / 100, 1e-4, 10 * (rtol + rtol / 100), 1e6, 1e4, 2e5, np.nan, np.inf, np.nan)
    out_i, out_f = np.zeros((n, 5), np.int64), np.zeros((n, 5))
    M.run_batch(Ps, D + 1.0, np.zeros(n, bool), settings, out_i, out_f)
    labels = np.array(["FA", "NC", "RNC", "FS"])[out_i[:, 1] * 2 + out_i[:, 2]]
    labels = np.where(out_i[:, 0] == 0, labels, "undetermined")
    return labels, np.where(out_i[:, 2] == 1, np.abs(out_f[:, 1]), 0.0), out_f[:, 4]


def previous_package(commit="2186869"):
    """The package as of ``commit``, from the git history, importable as ``sc<commit>``."""
    root = Path(tempfile.mkdtemp())
    tar = subprocess.run(["git", "archive", commit, "src/stokescradle"], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(root)], input=tar, check=True)
    (root / "src" / "stokescradle").rename(root / f"sc{commit}")
    sys.path.insert(0, str(root))
    return importlib.import_module(f"sc{commit}.batch")


def packed(S, D):
    chains = [Chain(St=float(St), gaps=(1.0, 1.0 + float(d)), h_min=H_MIN, e_dry=E_DRY) for St, d in zip(S, D)]
    return runner.pack(runner.chain_arrays(chains))


def run_kernel(P, rtol):
    return runner.run(P, Settings(rtol=rtol, atol=rtol / 100))


S, D = (x.ravel() for x in np.meshgrid(np.linspace(3, 10, a.nx), np.linspace(0, 4, a.ny)))
sub = np.arange(0, S.size, a.stride)
kw = dict(h_min=H_MIN, e_dry=E_DRY, hf23=1.0)
print(f"grid {a.ny} x {a.nx} = {S.size} points; baseline on {sub.size} of them; {a.rounds} rounds", flush=True)
M_old = old_machine()
t0 = time.perf_counter()
run_old(M_old, S[:2], D[:2], a.old_rtol)
print(f"ece98a9 machine compiled in {time.perf_counter() - t0:.0f} s", flush=True)
prev = previous_package()
t0 = time.perf_counter()
prev.simulate_many(St=S[:2], d23=D[:2], **kw)
print(f"2186869 package compiled in {time.perf_counter() - t0:.0f} s", flush=True)
simulate_many(St=S[:2], d23=D[:2], **kw)
P = packed(S, D)
ta, tb, tb2, tc, td = [], [], [], [], []
for _ in range(a.rounds):
    t0 = time.perf_counter()
    base = [baseline(S[j], D[j]) for j in sub]
    ta.append((time.perf_counter() - t0) / sub.size)
    t0 = time.perf_counter()
    old = run_old(M_old, S, D, a.old_rtol)
    tb.append((time.perf_counter() - t0) / S.size)
    t0 = time.perf_counter()
    mid = prev.simulate_many(St=S, d23=D, rtol=a.prev_rtol, atol=a.prev_rtol / 100, **kw)
    tb2.append((time.perf_counter() - t0) / S.size)
    t0 = time.perf_counter()
    new = simulate_many(St=S, d23=D, rtol=a.rtol, atol=a.rtol / 100, **kw)
    tc.append((time.perf_counter() - t0) / S.size)
    t0 = time.perf_counter()
    run_kernel(P, a.rtol)
    td.append((time.perf_counter() - t0) / S.size)
ref = simulate_many(St=S[sub], d23=D[sub], rtol=1e-12, atol=1e-14, **kw)
out_ref, e23_ref = ref["outcome"].str.removeprefix("FS/").to_numpy(), ref["e23"].to_numpy()
stats = [simulate(St=S[j], d23=D[j], rtol=a.rtol, atol=a.rtol / 100, record=False, **kw) for j in sub]
rows = [("(a) solve_ivp RK45 1e-8/1e-10, 4-D", ta, np.array([b[0] for b in base]), np.array([b[2] for b in base]),
         np.mean([b[3] for b in base])),
        (f"(b) ece98a9 machine {a.old_rtol:g}", tb, old[0][sub], old[1][sub], np.mean(old[2])),
        (f"(b2) 2186869 package {a.prev_rtol:g}", tb2, mid["outcome"].str.removeprefix("FS/").to_numpy()[sub],
         mid["e23"].to_numpy()[sub], np.nan),
        (f"(c) this package {a.rtol:g}", tc, new["outcome"].str.removeprefix("FS/").to_numpy()[sub],
         new["e23"].to_numpy()[sub], np.mean([r.nfev for r in stats]))]
for name, times, out, e23, nfev in rows:
    print(f"{name}: {min(times) * 1e6:9.1f} us per trajectory (median {np.median(times) * 1e6:.1f}); "
          f"outcome differs {np.mean(out != out_ref):.2%}; largest e23 error {np.max(np.abs(e23 - e23_ref)):.2e}; "
          f"RHS evaluations {nfev:.0f}")
for name, df in (("(b2)", mid), ("(c)", new)):
    print(f"{name} undetermined on the whole grid: {int((df['outcome'] == 'undetermined').sum())} of {len(df)}")
print(f"(c') its compiled loop alone: {min(td) * 1e6:.1f} us per trajectory (median {np.median(td) * 1e6:.1f})")
for name, times, ours in (("(a)/(c)", ta, tc), ("(b)/(c)", tb, tc), ("(b2)/(c)", tb2, tc), ("(b)/(c')", tb, td)):
    print(f"ratio {name} = {min(times) / min(ours):.2f} (medians {np.median(times) / np.median(ours):.2f})")
share = Counter(m for r in stats for _, _, m in r.phases)
total = sum(share.values())
print(f"(c) per trajectory: {np.mean([r.steps for r in stats]):.1f} integrator steps; phases by model: "
      + ", ".join(f"{m} {n / total:.0%}" for m, n in share.most_common()))
