"""Profile: where the figure-14 grid's time goes, per compiled function, with ``perf``.

perf samples numba's machine code but cannot name it: numba loads its cached code into memory
with no symbols perf can read.  This script names it.  It catches the object code numba reads
from its cache (a wrapper around ``numba.core.codegen.CPUCodeLibrary._unserialize``, numba's
private loader: this is a developer's tool, not the package), lists its functions with ``nm``,
asks numba's execution engine where each was loaded, and writes them as perf's map of JIT code,
``/tmp/perf-<pid>.map``.  Then it runs the grid of ``benchmarks/bench_maps.py`` (60 x 40 points,
e_dry 0.9, h_min 0.05) in a loop for ``--seconds``, through this package's compiled loop
(``runner.run``) or, with ``--commit``, through an older package loaded from the git history as
``sc<commit>`` (its ``runner.run``, or before the N-sphere core, e.g. 2186869, its
``batch.run_many``), kept in the temporary directory with its cache.

With ``--record`` it attaches ``perf record`` to itself for the loop alone and prints the
functions that take the most time, in us per trajectory (a function's share of the samples
times the loop's time per trajectory; numba's inlining folds the smallest helpers into their
callers, so a name stands for its function and what was inlined into it).  Needs a warm cache of the profiled package (a first
run compiles it, and compiled-not-loaded code has no map).
Usage: python benchmarks/profile_grid.py --record [--seconds 15] [--commit 2186869] [--top 25]
"""
import argparse
import collections
import importlib
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--seconds", type=float, default=15.0)
ap.add_argument("--rtol", type=float, default=1e-7, help="rtol (atol = rtol / 100)")
ap.add_argument("--commit", default=None, help="profile this older package instead (e.g. 2186869)")
ap.add_argument("--record", action="store_true", help="run under perf record and print the table")
ap.add_argument("--top", type=int, default=25)
a = ap.parse_args()
if a.record and shutil.which("perf") is None:
    sys.exit("profile_grid.py: --record needs perf (linux-tools) on the PATH")
_loaded = []        # (library, object code) of every library numba loads from its cache


def catch_cache_loads():
    import numba.core.codegen as codegen
    load = codegen.CPUCodeLibrary._unserialize.__func__

    def caught(cls, cg, state):
        lib = load(cls, cg, state)
        if state[1] == "object":
            _loaded.append((lib, state[2][0]))
        return lib
    codegen.CPUCodeLibrary._unserialize = classmethod(caught)


def write_perf_map():
    """perf's map of JIT code for every function of the libraries loaded so far."""
    where = {}
    for lib, blob in _loaded:
        with tempfile.NamedTemporaryFile(suffix=".o") as f:
            f.write(blob)
            f.flush()
            table = subprocess.run(["nm", "-S", "--defined-only", f.name], capture_output=True,
                                   text=True, check=True).stdout
        for line in table.splitlines():
            parts = line.split()
            if len(parts) == 4 and parts[2] in "tTwW":
                address = lib.codegen._engine.get_function_address(parts[3])
                if address:
                    where[address] = (int(parts[1], 16), parts[3])
    with open(f"/tmp/perf-{os.getpid()}.map", "w") as f:
        for address, (size, name) in sorted(where.items()):
            f.write(f"{address:x} {size:x} {name}\n")
    return len(where)


def grid():
    return (x.ravel() for x in np.meshgrid(np.linspace(3, 10, 60), np.linspace(0, 4, 40)))


def loop_of_package(name):
    """The grid through the compiled loop (``runner.run``) of the package ``name``, this one or
    an older one from the history that has it (``sc<commit>``)."""
    package = importlib.import_module(name)
    runner, params = (importlib.import_module(f"{name}.{m}") for m in ("runner", "params"))
    S, D = grid()
    package.simulate(St=5.0, d23=1.0, h_min=0.05, e_dry=0.9)
    P = runner.pack(runner.chain_arrays(
        [params.Chain(St=float(St), gaps=(1.0, 1.0 + float(d)), h_min=0.05, e_dry=0.9) for St, d in zip(S, D)]))
    s = params.Settings(rtol=a.rtol, atol=a.rtol / 100)
    return S.size, lambda: runner.run(P, s)


def loop_of_commit(commit):
    root = Path(tempfile.gettempdir()) / f"stokescradle-profile-{commit}"   # kept: its compiled cache
    if not (root / f"sc{commit}").exists():
        tar = subprocess.run(["git", "archive", commit, "src/stokescradle"], check=True, capture_output=True).stdout
        root.mkdir(parents=True, exist_ok=True)
        subprocess.run(["tar", "-x", "-C", str(root)], input=tar, check=True)
        (root / "src" / "stokescradle").rename(root / f"sc{commit}")
    sys.path.insert(0, str(root))
    os.environ["PYTHONPATH"] = os.pathsep.join([str(root)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    if (root / f"sc{commit}" / "runner.py").exists():       # the N-sphere core: its compiled loop
        return loop_of_package(f"sc{commit}")
    batch = importlib.import_module(f"sc{commit}.batch")
    Settings = importlib.import_module(f"sc{commit}.params").Settings
    S, D = grid()
    batch.simulate_many(St=S[:2], d23=D[:2], h_min=0.05, e_dry=0.9)
    cols = batch.columns(dict(zip(batch.INPUTS, (S, 0.05, None, None, 0.9, 1.0, D, None, False))))
    s = Settings(rtol=a.rtol, atol=a.rtol / 100)
    return S.size, lambda: batch.run_many(cols, D + 1.0, s)


def readable(symbol):
    """``stokescradle.system.lubrication.phi_step`` from numba's mangled name (length-prefixed
    parts after ``_ZN``, then the type signature, which is dropped)."""
    if not symbol.startswith("_ZN"):
        return symbol
    parts, i = [], 3
    while i < len(symbol) and symbol[i].isdigit():
        j = i
        while symbol[j].isdigit():
            j += 1
        k = j + int(symbol[i:j])
        parts.append(symbol[j:k])
        i = k
    return ".".join(parts).replace("._3clocals_3e.", ".<locals>.")


def table(data, us_per_trajectory):
    report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio"],
                            capture_output=True, text=True, check=True).stdout
    share = collections.Counter()
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+\[\.\]\s+(\S+)", line)
        if m:
            share[readable(m.group(2))] += float(m.group(1))
    print("| function | share | us per trajectory |\n|---|---|---|")
    for name, pct in share.most_common(a.top):
        print(f"| {name} | {pct:.1f} % | {pct / 100 * us_per_trajectory:.2f} |")


catch_cache_loads()
n, run = loop_of_commit(a.commit) if a.commit else loop_of_package("stokescradle")
mapped = write_perf_map()
if a.record and not mapped:
    sys.exit("profile_grid.py: the package was compiled in this run, not loaded from its cache: run again")
if a.record:    # perf attached to this process for the loop alone, not the imports and the set-up
    data = Path(tempfile.mkdtemp()) / "grid.data"
    perf = subprocess.Popen(["perf", "record", "-q", "-F", "1999", "-p", str(os.getpid()), "-o", str(data)])
    time.sleep(1.0)
t0, rounds = time.perf_counter(), 0
while time.perf_counter() - t0 < a.seconds:
    run()
    rounds += 1
us = (time.perf_counter() - t0) / rounds / n * 1e6
if a.record:
    perf.send_signal(signal.SIGINT)
    perf.wait()
print(f"{a.commit or 'this package'}: {us:.2f} us per trajectory ({rounds} rounds of {n} points, rtol {a.rtol:g}; "
      f"{mapped} compiled functions mapped)", flush=True)
if a.record:
    table(str(data), us)
