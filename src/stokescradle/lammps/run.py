"""Run a deck of :mod:`stokescradle.lammps` in LAMMPS (the wheel's ``lmp``) and read its result.

The wheel's ``bin/lmp`` is a wrapper that puts MPICH's library on ``LD_LIBRARY_PATH`` and starts
the real executable, so no environment needs setting.  A deck prints one ``RESULT key value ...``
line; a run that prints none, or fails, raises with the last line LAMMPS wrote.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from ..result import label
from ..validate import check, count, finite, positive
from . import build

DECKS = Path(__file__).resolve().parent / "decks"
#: a two-body run takes well under 10 s at 200 steps per contact; one that does not end is stopped
TIMEOUT = 600


def lmp() -> str:
    """The ``lmp`` of the environment's LAMMPS wheel."""
    here = Path(sys.prefix) / "bin" / "lmp"
    found = str(here) if here.is_file() else shutil.which("lmp")
    if not found:
        raise build.Unavailable("lmp: no LAMMPS executable found; install the pinned wheels (environment.lock)")
    return found


def _mpi(ranks: int):
    """(command prefix, environment) for ``ranks`` MPI processes: the wheel's ``mpiexec``, with
    MPICH's library on ``LD_LIBRARY_PATH`` (the ``lmp`` wrapper sets it for itself, but under
    ``mpiexec`` the ranks need it from the start)."""
    if ranks == 1:
        return [], None
    mpiexec = Path(sys.prefix) / "bin" / "mpiexec"
    if not mpiexec.is_file():
        raise build.Unavailable("mpiexec: not found; install the pinned wheels (environment.lock)")
    lib = str(Path(sys.prefix) / "lib")
    env = dict(os.environ, LD_LIBRARY_PATH=os.pathsep.join(filter(None, [lib, os.environ.get("LD_LIBRARY_PATH")])))
    return [str(mpiexec), "-np", str(ranks)], env


def run_deck(deck: str, variables: dict, ranks: int = 1) -> dict:
    """Run ``decks/<deck>`` with ``-var`` values on ``ranks`` MPI processes; returns its RESULT
    line as a dict of floats."""
    ranks = count("ranks", ranks)
    check("ranks", ranks, ranks <= 64, "in [1, 64]")
    prefix, env = _mpi(ranks)
    cmd = prefix + [lmp(), "-in", str(DECKS / deck), "-log", "none", "-var", "plugin", str(build.plugin())]
    for k, v in variables.items():
        cmd += ["-var", k, repr(float(v))]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, env=env)
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"lmp {deck}: no end within {TIMEOUT} s") from None
    lines = done.stdout.strip().splitlines()
    result = [ln for ln in lines if ln.startswith("RESULT ")]
    if done.returncode != 0 or not result:
        last = (done.stderr.strip().splitlines() or lines or ["(no output)"])[-1]
        raise RuntimeError(f"lmp {deck}: {last}")
    words = result[-1].split()[1:]
    return {k: float(v) for k, v in zip(words[::2], words[1::2])}


def _steps(steps_per_contact) -> int:
    n = count("steps_per_contact", steps_per_contact)
    check("steps_per_contact", n, 10 <= n <= 10_000, "in [10, 10000]")
    return n


def two_body(St, steps_per_contact=50, ranks=1) -> dict:
    """A head-on collision of two equal spheres (h_min 0.05, e_dry 0.9; films touching at the
    start, closing at 1) with the plugin, on ``ranks`` MPI processes: ``e_wet`` (the separation
    speed when the gap is back at the film, 0 if the pair sticks), ``escaped`` (1 or 0), ``steps``."""
    out = run_deck("two_body.in", {"St": positive("St", St), "Nc": _steps(steps_per_contact)}, ranks)
    if out.get("escaped", 0.0) == 0.0:
        out["e_wet"] = 0.0
    return out


def three_body(St, d23=0.0, steps_per_contact=50) -> dict:
    """Three equal spheres in a line (h_min 0.05, e_dry 0.9, equal films), sphere 1 striking at 1
    with the 1-2 films touching, the 2-3 films ``d23`` film thicknesses apart: the final
    ``outcome`` (FA, NC, RNC, FS; the paper's labels without the FS/ prefix), ``e12``, ``e23``
    (separation speeds, 0 for a pair that stays in its film), ``steps``.  The run ends when each
    pair is out of its film and opening or in it and at rest (below 1e-6)."""
    d23 = finite("d23", d23)
    check("d23", d23, d23 >= 0.0, ">= 0")
    out = run_deck("three_body.in", {"St": positive("St", St), "d23": d23, "Nc": _steps(steps_per_contact)})
    apart = tuple(out[f"h{p}/hf"] > 1.0 and out[f"vr{p}"] < 0.0 for p in ("12", "23"))
    return dict(outcome=label(True, apart, False), e12=-out["vr12"] if apart[0] else 0.0,
                e23=-out["vr23"] if apart[1] else 0.0, steps=out["steps"])
