"""Reading and writing, nothing else: tidy CSVs with a fixed float format, JSON sidecars, figures
without dates (byte-identical on a rerun), the workflow's tables, and a script's log.

Files are written to a temporary name and renamed, so a failed run leaves no half-written output.
"""
from __future__ import annotations

import contextlib
import json
import logging
import os
import traceback
import warnings

import pandas as pd


def output_path(path, name="out"):
    """``path`` as an output file: a regular file or none yet, in a directory that exists (a
    symlink is written through, to its target).  Checked before any work, so that a bad path
    costs nothing; a device or directory is refused, never replaced by the rename below."""
    if not isinstance(path, (str, os.PathLike)) or not str(path):
        raise TypeError(f"{name} = {path!r} is not a file path")
    real = os.path.realpath(path)
    if os.path.exists(real) and not os.path.isfile(real):
        raise ValueError(f"{name} = {str(path)!r} is out of range: {name} must be a regular file's path "
                         "(a device or directory is not replaced)")
    folder = os.path.dirname(real)
    if not os.path.isdir(folder):
        raise ValueError(f"{name} = {str(path)!r} is out of range: its directory {folder!r} does not exist")
    return real


def _atomic(path, write):
    real = output_path(path)
    # a name of this process's own beside the target (never a user's file), renamed over it
    tmp = os.path.join(os.path.dirname(real), f".{os.path.basename(real)}.{os.getpid()}.tmp")
    try:
        write(tmp)
        os.replace(tmp, real)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_csv(df, path):
    _atomic(path, lambda p: df.to_csv(p, index=False, float_format="%.9g", lineterminator="\n"))


def write_json(obj, path):
    def w(p):
        with open(p, "w") as fh:
            json.dump(obj, fh, indent=1, sort_keys=True)
            fh.write("\n")
    _atomic(path, w)


def write_text(text, path):
    def w(p):
        with open(p, "w") as fh:
            fh.write(text)
    _atomic(path, w)


def read_table(name, start="."):
    """The workflow's table ``figures/<name>.csv``, looked up from ``start`` and its parents (so
    that a notebook finds it whether it runs from the repository root or from its own folder)."""
    return pd.read_csv(_find(name, start))


def _find(name, start):
    here = os.path.abspath(start)
    while True:
        path = os.path.join(here, "figures", f"{name}.csv")
        if os.path.exists(path):
            return path
        parent = os.path.dirname(here)
        if parent == here:
            raise FileNotFoundError(f"figures/{name}.csv: run `snakemake --cores 2` first")
        here = parent


def read_figure(name, start="."):
    """A paper figure's table and the parameters it was built with: ``(df, cfg)``, ready for
    :func:`stokescradle.plotting.draw`."""
    df = read_table(name, start)
    path = os.path.join(os.path.dirname(_find(name, start)), f"{name}.json")
    with open(path) as fh:
        return df, json.load(fh)["parameters"]


def write_plot(fig, path):
    """A matplotlib figure to ``path`` (PDF or PNG by its suffix), atomically and with no creation
    date or producer string."""
    suffix = os.path.splitext(path)[1]
    meta = {"Software": None} if suffix == ".png" else {"CreationDate": None, "ModDate": None, "Producer": None}
    _atomic(path, lambda p: fig.savefig(p + suffix, metadata=meta) or os.replace(p + suffix, p))


@contextlib.contextmanager
def logged(path):
    """Run a workflow script's body with stderr, warnings and ``logging`` sent to the log file
    ``path`` for the whole run; an exception's traceback is written there before it propagates
    (so the job fails and its log says why)."""
    with open(path, "w") as log, contextlib.redirect_stderr(log), warnings.catch_warnings():
        warnings.simplefilter("default")
        warnings.showwarning = lambda msg, cat, fn, ln, file=None, line=None: print(
            warnings.formatwarning(msg, cat, fn, ln, line), file=log, end="", flush=True)
        handler = logging.StreamHandler(log)
        logging.getLogger().addHandler(handler)
        try:
            yield log
        except BaseException:
            traceback.print_exc(file=log)
            log.flush()
            raise
        finally:
            logging.getLogger().removeHandler(handler)
