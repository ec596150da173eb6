"""Many collisions at once: :func:`simulate_many`, the compiled machine over arrays of parameters.

Every point is validated by :func:`stokescradle.params.check_collisions`, the rules of
:class:`stokescradle.params.Collision` (and of :func:`stokescradle.simulate`) applied to whole
arrays at once, then all points run through :func:`stokescradle.machine.run_many`, the compiled
loop that :func:`stokescradle.simulate` calls for one point; only summaries are kept.  A point's result
depends on that point alone, so results do not depend on how points are grouped into batches or
chunks.
"""
from __future__ import annotations

import math
import sys

import numpy as np
import pandas as pd

from . import machine
from .kinematics import ST_CERTIFIED, STATUS
from .outcome import compile_machine, machine_numerics
from .params import Settings, check_collisions
from .validate import choice, count, flag

INPUTS = ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0", "doublet")
OUTPUTS = ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end", "zero", "reason")
_EMPTY = (np.empty((0, 3)), np.empty((0, 5)), np.empty((0, 3)))


def run_many(cols: dict, h23_0: np.ndarray, s: Settings) -> dict:
    """The summaries of the validated collisions ``cols`` (arrays, :func:`columns`), as arrays."""
    compile_machine()
    n = h23_0.size
    Ps = np.column_stack([cols["St"], cols["e_dry"], cols["hf23"], np.nan_to_num(cols["h_min"], nan=0.0),
                          np.where(np.isnan(cols["Pg"]), 0.0, 1.0 / cols["Pg"]),
                          np.nan_to_num(cols["c_e"], nan=0.0)]).reshape(n, 6)
    out_i = np.zeros((n, len(machine.INT_COLUMNS)), np.int64)
    out_f = np.zeros((n, len(machine.FLOAT_COLUMNS)))
    if n:
        machine.run_many(np.ascontiguousarray(Ps), np.ascontiguousarray(h23_0, float),
                         np.ascontiguousarray(cols["doublet"], bool), machine_numerics(s),
                         machine.Rec(False, math.nan), *_EMPTY, out_i, out_f)
    I, F = dict(zip(machine.INT_COLUMNS, out_i.T)), dict(zip(machine.FLOAT_COLUMNS, out_f.T))
    certified = I["status"] == ST_CERTIFIED
    base = np.array(["FA", "NC", "RNC", "FS"], dtype=object)[I["sep12"] * 2 + I["sep23"]]
    prefix = (I["full_sep"] == 1) & (base != "FS")
    outcome = np.where(certified, np.where(prefix, "FS/" + base, base), "undetermined").astype(object)
    return dict(outcome=outcome, e12=np.where(certified, np.abs(F["v12"]), np.nan),
                e23=np.where(certified, np.abs(F["v23"]), np.nan), e12_s=F["e12_s"],
                n_contacts=I["n_contacts"], t_end=F["t_end"],
                zero=np.array(machine.ZERO_RULES, dtype=object)[I["zero"]],
                reason=np.array(STATUS, dtype=object)[I["status"]], nfev=F["nfev"].astype(np.int64),
                steps=I["steps"])


def simulate_many(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *,
                  Pg=None, c_e=None, rebound="single", rtol=1e-10, atol=1e-12, t_max=math.inf,
                  max_events=10_000, max_steps=200_000, v_rest=1e-4, pairs="exact", chunk=4096,
                  progress=False, model="exact", soft=None) -> pd.DataFrame:
    """:func:`stokescradle.simulate` for arrays: each keyword a scalar or 1-D array (broadcast).

    Every point is validated by the rules of :class:`stokescradle.params.Collision` (the error
    names the first bad point); nan in ``h_min``, ``Pg``, ``c_e`` or ``h23_0`` means "not given"
    at that point.  Returns one row per trajectory, in input order: the inputs, then ``outcome,
    e12, e23, e12_s, n_contacts, t_end, zero, reason``.  With ``progress``, a line on stderr after
    each ``chunk`` of points (at most about ten lines).  ``model`` and ``soft`` as in
    :func:`stokescradle.simulate` (the approximate models run point by point).
    """
    s = Settings(rtol=rtol, atol=atol, pairs=pairs, t_max=t_max, max_events=max_events,
                 max_steps=max_steps, v_rest=v_rest)
    cols = columns(dict(zip(INPUTS, (St, h_min, Pg, c_e, e_dry, hf23, d23, h23_0, doublet))))
    gap = check_collisions(**{k: cols[k] for k in INPUTS}, rebound=rebound)
    n = gap.size
    chunk = count("chunk", chunk)
    if flag("progress", progress):
        chunk = max(256, min(chunk, -(-n // 10)))
    model = choice("model", model, ("exact", "sequential", "soft"))
    if model != "exact":
        from .models import many
        step = lambda part, g: many(part, g, s, model, soft)     # noqa: E731
    elif soft is not None:
        raise ValueError("soft: a contact law is for model='soft' only")
    else:
        step = lambda part, g: run_many(part, g, s)              # noqa: E731
    parts = []
    for a in range(0, n, chunk):
        parts.append(step({k: v[a:a + chunk] for k, v in cols.items()}, gap[a:a + chunk]))
        if progress:
            print(f"simulate_many: {min(a + chunk, n)}/{n} trajectories done", file=sys.stderr, flush=True)
    df = pd.DataFrame({k: cols[k] for k in INPUTS})
    df["h23_0"] = gap
    for k in OUTPUTS:
        df[k] = np.concatenate([p[k] for p in parts]) if parts else np.array([], dtype=object)
    return df


def columns(kw: dict) -> dict:
    """The keywords as 1-D arrays of one length (scalars broadcast), floats with nan for "not
    given", ``doublet`` booleans; a wrong type or shape is refused naming the keyword."""
    arrays = {}
    for k, v in kw.items():
        raw = np.asarray(np.nan if v is None else v)
        if k == "doublet":
            if raw.dtype != bool:
                raise TypeError(f"doublet = {v!r} is not a boolean (True or False), or an array of them")
        elif raw.dtype == bool or not np.issubdtype(raw.dtype, np.number):
            raise TypeError(f"{k} = {v!r} is not a number, or an array of numbers")
        if raw.ndim > 1:
            raise ValueError(f"{k}: an array of shape {raw.shape} is out of range: {k} must be a scalar or 1-D")
        arrays[k] = raw.astype(bool if k == "doublet" else float)
    sizes = {k: a.size for k, a in arrays.items() if a.ndim == 1 and a.size != 1}
    if len(set(sizes.values())) > 1:
        raise ValueError("the arrays have different lengths: " + ", ".join(f"{k} {n}" for k, n in sizes.items()))
    n = next(iter(sizes.values()), 1)
    return {k: np.broadcast_to(a, (n,)) if a.size == 1 else a for k, a in arrays.items()}
