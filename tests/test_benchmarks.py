"""The benchmark scripts behind docs/performance.md still run against the package as it is, in a
small size: the cost against N, the grid profiler's loop, and each script's arguments.  (Their
numbers are measurements, not asserted; ``bench_maps.py`` compiles older packages from the git
history, minutes each, so only its arguments are checked here.)"""
import re
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


def _run(*args, timeout=300):
    done = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@pytest.mark.parametrize("script", sorted(BENCH.glob("*.py")), ids=lambda p: p.name)
def test_each_benchmark_takes_its_arguments(script):
    assert "usage:" in _run(script, "--help")


def test_cost_against_N_runs_and_leaves_nothing_undetermined():
    out = _run(BENCH / "bench_chain_N.py", "--N", 3, 4, "--n", 2, "--rounds", 1)
    rows = re.findall(r"^\| (\d+) \|(.*)\|$", out, flags=re.M)
    assert [int(n) for n, _ in rows] == [3, 4]
    assert all(cells.split("|")[-1].strip() == "0" for _, cells in rows)    # undetermined


def test_the_grid_profiler_times_the_compiled_loop():
    out = _run(BENCH / "profile_grid.py", "--seconds", 0.2)
    us = float(re.search(r"this package: ([\d.]+) us per trajectory", out).group(1))
    assert 1.0 < us < 1e4
