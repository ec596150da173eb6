"""Compile the ``wet/davis`` plugin against the installed LAMMPS wheel, once per source and wheel.

The wheel (``pip install lammps mpich``, pinned in environment.lock) ships ``lmp``, ``mpiexec``
and LAMMPS's C++ headers under ``site-packages/lammps/include/lammps``; MPICH's ``mpi.h`` is in
the environment's ``include``.  The plugin is not linked against LAMMPS: ``plugin load`` resolves
its symbols in the running ``lmp``.  The wheel exports the C++11 string ABI, so the plugin is built
with ``_GLIBCXX_USE_CXX11_ABI=1`` (with 0 it builds and then fails to load).  The library goes to
``<cache>/lammps/wetdavisplugin-<key>.so``, the key a hash of the sources, the flags and the
wheel's version, so an edit or another LAMMPS builds it again.
"""
from __future__ import annotations

import hashlib
import importlib.metadata
import importlib.util
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

from .. import jit
from ..validate import flag

SOURCES = ("pair_wet_davis.cpp", "wet_davis_plugin.cpp")
HEADERS = ("pair_wet_davis.h",)
FLAGS = ("-std=c++17", "-O2", "-fPIC", "-shared", "-D_GLIBCXX_USE_CXX11_ABI=1", "-DLAMMPS_SMALLBIG")
PLUGIN_DIR = Path(__file__).resolve().parent / "plugin"
#: compiling takes about 2 s; a compiler that hangs is stopped here
TIMEOUT = 300


class Unavailable(RuntimeError):
    """No LAMMPS wheel, no C++ compiler, or a build that failed: one line saying which."""


def lammps_dir() -> Path:
    """The installed ``lammps`` package (found without importing it: its Python module needs
    MPICH's library on ``LD_LIBRARY_PATH`` before Python starts)."""
    spec = importlib.util.find_spec("lammps")
    if spec is None or not spec.submodule_search_locations:
        raise Unavailable("lammps: no LAMMPS found; install the pinned wheels "
                          "(pip install --require-hashes -r environment.lock)")
    return Path(next(iter(spec.submodule_search_locations)))


def includes() -> list[Path]:
    """LAMMPS's headers and MPICH's ``mpi.h``."""
    headers = lammps_dir() / "include" / "lammps"
    mpi = Path(sys.prefix) / "include"
    for need, where in ((headers / "pair.h", "lammps"), (mpi / "mpi.h", "mpich")):
        if not need.is_file():
            raise Unavailable(f"{where}: {need} not found; install the pinned wheels (environment.lock)")
    return [headers, mpi]


def compiler() -> str:
    """``$CXX``, else g++ or c++ on the PATH."""
    cxx = os.environ.get("CXX") or shutil.which("g++") or shutil.which("c++")
    if not cxx or not shutil.which(cxx):
        raise Unavailable("CXX: no C++ compiler found (install g++ or set CXX); the LAMMPS plugin needs one")
    return cxx


def _key() -> str:
    h = hashlib.sha256(" ".join(FLAGS).encode())
    h.update(importlib.metadata.version("lammps").encode())
    for name in SOURCES + HEADERS:
        h.update((PLUGIN_DIR / name).read_bytes())
    return h.hexdigest()[:16]


def plugin(force: bool = False) -> Path:
    """The plugin's shared library, compiled if it is not there yet (or ``force``)."""
    force = flag("force", force)
    out = jit.cache_dir() / "lammps" / f"wetdavisplugin-{_key()}.so"
    if out.is_file() and not force:
        return out
    cmd = [compiler(), *FLAGS, *(f"-I{p}" for p in includes()), *(str(PLUGIN_DIR / s) for s in SOURCES)]
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(f".{os.getpid()}-{threading.get_ident()}.tmp")   # one per build, also in threads
    try:
        done = subprocess.run(cmd + ["-o", str(tmp)], capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        raise Unavailable(f"CXX: compiling the LAMMPS plugin took more than {TIMEOUT} s") from None
    if done.returncode != 0:
        tmp.unlink(missing_ok=True)
        last = (done.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise Unavailable(f"CXX: the LAMMPS plugin did not compile: {last}")
    os.replace(tmp, out)                     # whole or not at all, also with concurrent builds
    return out
