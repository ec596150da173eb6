"""The compiled machine: cacheable, compiled once per signature, and compiled only once."""
import json
import os
import subprocess
import sys
from pathlib import Path

PROBE = r"""
import json, sys, warnings
warnings.simplefilter("error")
from numba.core.registry import CPUDispatcher
from stokescradle import simulate


def dispatchers():
    for name, mod in list(sys.modules.items()):
        if name.startswith("stokescradle"):
            for k, v in vars(mod).items():
                if isinstance(v, CPUDispatcher) and v.signatures:
                    yield f"{name}.{k}", v


simulate(St=8.0, h_min=0.05)
counts = {name: len(v.signatures) for name, v in dispatchers()}
simulate(St=8.0, h_min=0.05, method="RK45")     # the scipy stepper calls compiled code from Python
loaded = sum(sum(v.stats.cache_hits.values()) for _, v in dispatchers())
compiled = [name for name, v in dispatchers() if sum(v.stats.cache_misses.values())]
print(json.dumps({"signatures": counts, "loaded": loaded, "compiled": compiled}))
"""


def test_compiles_once_with_one_line_then_loads_from_the_cache(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    first = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stderr[-2000:]          # no warning (e.g. "cannot cache")
    lines = [ln for ln in first.stderr.splitlines() if ln.strip()]
    assert lines == ["stokescradle: compiling the solver (once; later runs load it from the cache) ..."]
    counts = json.loads(first.stdout)["signatures"]
    assert counts and max(counts.values()) == 1, {k: n for k, n in counts.items() if n > 1}
    again = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0 and again.stderr.strip() == ""    # no compile announced
    # and loaded indeed: a cache entry whose key changes from process to process, as a closure
    # over a compiled function's has, is compiled again silently (13 s, not 1.5 s); numba counts
    # it as a cache miss of its dispatcher (a count, not a wall time, which a busy machine bends)
    probe = json.loads(again.stdout)
    assert probe["loaded"] >= 1 and probe["compiled"] == [], probe["compiled"]


def test_every_compiled_module_is_in_the_cache_key():
    # numba invalidates a cached function only when its own file changes; the package's key
    # (stokescradle.jit.source_key) must therefore cover every file that holds compiled code,
    # whichever decorator it uses (jit, hot or inline)
    from numba.core.registry import CPUDispatcher

    from stokescradle import jit, simulate

    simulate(St=8.0, h_min=0.05, d23=0.0)
    keyed = {p.resolve() for p in jit.compiled_sources()}
    files = set()
    for name, mod in list(sys.modules.items()):
        if name.startswith("stokescradle"):
            for v in vars(mod).values():
                if isinstance(v, CPUDispatcher):
                    files.add(Path(v.py_func.__code__.co_filename).resolve())
    assert files and files <= keyed, sorted(str(f) for f in files - keyed)


def test_a_lent_view_is_the_same_memory():
    import numpy as np
    from numba import njit

    from stokescradle.jit import borrow

    @njit
    def write_through(a):
        b = borrow(a)
        b[1, 2] = 7.0
        return b.shape[0] * 10 + b.shape[1], a[1, 2]

    a = np.zeros((3, 4))
    assert write_through(a) == (34, 7.0) and a[1, 2] == 7.0
