"""The compiler of the package's numerical core, and its on-disk cache.

Every compiled function of the package is decorated with :data:`jit` (numba ``nopython`` mode,
cached on disk).  numba invalidates a cached function only when its own source file changes, not
when a function it calls from another file does; :func:`ensure_compiled` therefore keys the whole
cache on a hash of every compiled module's source.  It is called by the solver's entry points
before their first compiled call (never at import): when the key is new it prints one line to
stderr, removes the stale cache files and compiles by running one small collision through each
entry point, then records the key.  Later processes (or cluster jobs sharing ``NUMBA_CACHE_DIR``)
load the cached machine code instead.
"""
from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import time
from pathlib import Path

from numba import njit
from numba.core import cgutils, types
from numba.extending import intrinsic

jit = njit(cache=True, error_model="numpy")
#: for the smallest helpers, called from many places: inlined into their callers by numba itself,
#: which saves compiling them as functions of their own
inline = njit(cache=True, inline="always")
#: for the integrator's inner loops (a step, event location, the end-of-phase certificate): no
#: reference counting, which they need not (they allocate nothing and return no array)
hot = njit(cache=True, error_model="numpy", _nrt=False)


@intrinsic
def borrow(typingctx, a):
    """A view of the array ``a`` that carries no reference count, for the arrays of the
    integrator's inner loops, whose owner (an argument of the calling function) outlives them.

    numba counts the references to an array with atomic instructions, one each time an array is
    read out of a record, and in loops with branches its pruning pass removes few of them.  A view
    without a count (its ``meminfo`` null) is what ``numba.carray`` makes of a raw pointer;
    numba's increments of a null count are a test and no atomic.  Such a view must not outlive
    its owner: lend it only inside a call that has the owner among its arguments, and never
    return it (docs/design.md)."""
    if not isinstance(a, types.Array):
        return None

    def codegen(context, builder, sig, args):
        view = context.make_array(sig.args[0])(context, builder, value=args[0])
        view.meminfo = cgutils.get_null_value(view.meminfo.type)
        view.parent = cgutils.get_null_value(view.parent.type)
        return view._getvalue()

    return a(a), codegen


_PACKAGE = Path(__file__).resolve().parent
_done = False


def cache_dir() -> Path:
    """Where numba keeps this package's compiled code (``NUMBA_CACHE_DIR`` if set)."""
    env = os.environ.get("NUMBA_CACHE_DIR")
    return Path(env) if env else _PACKAGE / "__pycache__"


def compiled_sources() -> list[Path]:
    """The package's modules that hold compiled functions (or data compiled into them)."""
    keep = []
    for path in sorted(_PACKAGE.rglob("*.py")):
        text = path.read_text()
        if any(mark in text for mark in ("@jit", "@hot", "@inline", "= jit(")) or path.name in (
                "tableau.py", "lubrication.py"):
            keep.append(path)
    return keep


def source_key() -> str:
    h = hashlib.sha256()
    for path in compiled_sources():
        h.update(path.relative_to(_PACKAGE).as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _cache_files():
    roots = [cache_dir()] if os.environ.get("NUMBA_CACHE_DIR") else [_PACKAGE]
    stems = {p.stem for p in compiled_sources()}
    for root in roots:
        for path in root.rglob("*.nb[ci]"):
            if path.name.split(".")[0] in stems:
                yield path


def ensure_compiled(warm, parts=()) -> None:
    """Compile (or load) the machine once per process: ``warm(part)`` calls the compiled code of
    ``part``, and ``warm("all")`` its entry point.

    When the cache is new, the ``parts`` are compiled first, the first here and the others in
    processes of their own (numba's compiler is single-threaded), then ``warm("all")`` links them
    from the cache.  Cache files older than the newest compiled source may hold code compiled
    against an older callee, so they are removed before compiling; files written since (by a
    concurrent process, say) are kept."""
    global _done
    if _done:
        return
    stamp = cache_dir() / f"stokescradle-{source_key()}.compiled"
    if not stamp.exists():
        print("stokescradle: compiling the solver (once; later runs load it from the cache) ...",
              file=sys.stderr, flush=True)
        t0 = time.perf_counter()
        newest = max(p.stat().st_mtime for p in compiled_sources())
        for path in _cache_files():
            if path.stat().st_mtime < newest:
                path.unlink(missing_ok=True)
        _compile_parts(warm, parts)
        warm("all")
        stamp.parent.mkdir(parents=True, exist_ok=True)
        stamp.write_text(f"compiled in {time.perf_counter() - t0:.1f} s\n")
    else:
        warm("all")
    _done = True


def _compile_parts(warm, parts):
    """``warm(part)`` for each part, concurrently; a part whose process fails is compiled again
    by ``warm("all")``, which needs it."""
    code = "import {m}; {m}.{f}({p!r})"
    others = []
    for part in parts[1:]:
        try:
            others.append(subprocess.Popen(
                [sys.executable, "-c", code.format(m=warm.__module__, f=warm.__name__, p=part)],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        except OSError:
            pass
    for part in parts[:1]:
        warm(part)
    for proc in others:
        proc.wait()
