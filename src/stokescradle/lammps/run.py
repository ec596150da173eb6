"""Run a deck (:mod:`stokescradle.lammps.deck`) in LAMMPS (the wheel's ``lmp``) and read its result.

A deck prints ``RESULT key value ...`` lines; a run that prints none, or fails, raises with
LAMMPS's ``ERROR`` line, else the last line it wrote.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ..validate import check, count, flag
from . import build

#: start-up and set-up of a run, s (the step limit adds to it)
TIMEOUT = 120


def lmp(ranks: int = 1):
    """The command prefix and environment that run the wheel's LAMMPS executable on ``ranks`` MPI
    processes.  The real binary, not the wheel's ``bin/lmp`` wrapper (a Python start-up, 0.1 s
    per run, to put MPICH's library on ``LD_LIBRARY_PATH``, which is set here instead); the wheel's
    ``mpiexec`` for more than one rank."""
    binary = build.lammps_dir() / "lmp"
    mpiexec = Path(sys.prefix) / "bin" / "mpiexec"
    for path, what in ((binary, "lmp: no LAMMPS executable"), (mpiexec, "mpiexec: not found")):
        if not path.is_file() and (path == binary or ranks > 1):
            raise build.Unavailable(f"{what}; install the pinned wheels (environment.lock)")
    lib = str(Path(sys.prefix) / "lib")
    # one thread per process: the wheel links OpenMP, and a caller's OMP_NUM_THREADS (Snakemake sets it
    # to a job's threads) made two concurrent runs take twice as long, their threads spinning
    env = dict(os.environ, LD_LIBRARY_PATH=os.pathsep.join(filter(None, [lib, os.environ.get("LD_LIBRARY_PATH")])),
               OMP_NUM_THREADS="1")
    return ([str(mpiexec), "-np", str(ranks)] if ranks > 1 else []) + [str(binary)], env


def run_deck(text: str, ranks: int = 1, plugin: bool = True, steps: int = 20_000_000, atoms: int = 1):
    """Run the deck ``text`` (:mod:`.deck`) on ``ranks`` MPI processes, loading the plugin if
    ``plugin``; returns its RESULT lines (each a dict of floats) and the wall time in s.  A run of
    at most ``steps`` steps of ``atoms`` atoms is stopped after ``TIMEOUT`` s plus 20 us per step
    and 0.5 us per atom-step (ten times what they cost here: a bound, not a limit a run meets)."""
    ranks, steps, atoms = count("ranks", ranks), count("steps", steps), count("atoms", atoms)
    check("ranks", ranks, ranks <= 64, "in [1, 64]")
    plugin = flag("plugin", plugin)
    prefix, env = lmp(ranks)
    limit = TIMEOUT + 2e-5 * steps + 5e-7 * steps * atoms
    with tempfile.TemporaryDirectory(prefix="stokescradle-lammps-") as tmp:
        path = Path(tmp) / "in.wet"
        path.write_text(text)
        cmd = prefix + ["-in", str(path), "-log", "none"]
        if plugin:
            cmd += ["-var", "plugin", str(build.plugin())]
        start = time.perf_counter()
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=limit, env=env, cwd=tmp)
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"lmp: no end within {limit:.0f} s") from None
        wall = time.perf_counter() - start
    lines = done.stdout.strip().splitlines()
    result = [ln for ln in lines if ln.startswith("RESULT ")]
    if done.returncode != 0 or not result:
        said = done.stderr.strip().splitlines() + lines
        # LAMMPS's own message, not the "Last input line" it prints after it
        last = next((ln for ln in said if ln.startswith("ERROR")), (said or ["(no output)"])[-1])
        raise RuntimeError(f"lmp: {last}")
    rows = [ln.split()[1:] for ln in result]
    return [{k: float(v) for k, v in zip(w[::2], w[1::2])} for w in rows], wall
