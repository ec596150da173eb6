"""Many collisions at once: :func:`simulate_many`, the compiled machine over arrays of parameters.

Every point is validated through :class:`stokescradle.params.Collision` (the same rules and
messages as :func:`stokescradle.simulate`), then all points run through
:func:`stokescradle.machine.run_batch`, one compiled loop; only summaries are kept (no event
history or gap arrays: use :func:`stokescradle.simulate` for one trajectory's detail).  A point's
result depends on that point alone, so results do not depend on how points are grouped into
batches or chunks.
"""
from __future__ import annotations

import sys

import numpy as np
import pandas as pd

from . import machine
from .integrate import Settings
from .params import Collision

_INPUTS = ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0", "doublet")
_LABELS = np.array(["FA", "NC", "RNC", "FS"])


def machine_params(c: Collision) -> tuple:
    """The parameter tuple P of :mod:`stokescradle.machine` for a validated collision."""
    return (float(c.St), float(c.e_dry), float(c.hf23), float(c.h_min or 0.0),
            0.0 if c.Pg is None else 1.0 / c.Pg, float(c.c_e or 0.0))


def machine_settings(settings: Settings, t_max=1e6, max_events=10_000, v_rest=1e-4, t_out=None) -> tuple:
    """The settings tuple S of :mod:`stokescradle.machine`; v_zero = 10 (atol + rtol) is the speed
    below which the certificate counts a speed as zero (:mod:`stokescradle.outcome`)."""
    return (float(settings.rtol), float(settings.atol), float(v_rest),
            10.0 * (settings.atol + settings.rtol), float(t_max), float(max_events),
            float(settings.max_steps), np.nan if t_out is None else float(t_out), float(settings.max_step),
            np.nan if settings.first_step is None else float(settings.first_step))


def run_many(cs: list[Collision], settings: Settings = None, t_max=1e6, max_events=10_000, v_rest=1e-4):
    """Simulate the collisions ``cs``; returns a dict of summary arrays."""
    settings = settings or Settings()
    n = len(cs)
    Ps = np.array([machine_params(c) for c in cs], dtype=float).reshape(n, 6)
    h23_0 = np.array([c.h23_0 for c in cs], dtype=float)
    doublet = np.array([c.doublet for c in cs], dtype=bool)
    out_i, out_f = np.zeros((n, 5), np.int64), np.zeros((n, 5))
    if n:
        machine.run_batch(Ps, h23_0, doublet, machine_settings(settings, t_max, max_events, v_rest),
                          out_i, out_f)
    certified = out_i[:, 0] == machine.CERTIFIED
    sep12, sep23 = out_i[:, 1].astype(bool), out_i[:, 2].astype(bool)
    outcome = np.where(certified, _LABELS[sep12 * 2 + sep23], "undetermined").astype(object)
    pre = certified & out_i[:, 3].astype(bool) & (outcome != "FS")
    outcome[pre] = "FS/" + outcome[pre]
    e12 = np.where(certified, np.where(sep12, np.abs(out_f[:, 0]), 0.0), np.nan)
    e23 = np.where(certified, np.where(sep23, np.abs(out_f[:, 1]), 0.0), np.nan)
    return dict(outcome=outcome, e12=e12, e23=e23, e12_s=out_f[:, 2], n_contacts=out_i[:, 4],
                t_end=out_f[:, 3], nfev=out_f[:, 4].astype(np.int64),
                reason=np.array(machine.STATUS, dtype=object)[out_i[:, 0]])


def simulate_many(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *,
                  Pg=None, c_e=None, rebound="single", rtol=1e-10, atol=1e-12, t_max=1e6,
                  max_events=10_000, v_rest=1e-4, chunk=4096, progress=False) -> pd.DataFrame:
    """:func:`stokescradle.simulate` for arrays: each keyword a scalar or 1-D array (broadcast).

    Returns one row per trajectory, in input order: the inputs, then ``outcome, e12, e23, e12_s,
    n_contacts, t_end``.  ``Pg`` may be given as ``Pg_ref / St`` by the caller.  With
    ``progress``, a line on stderr after each ``chunk`` of points.
    """
    arrays = np.broadcast_arrays(*[np.asarray(np.nan if v is None else v, dtype=float if k != "doublet" else bool)
                                   for k, v in zip(_INPUTS, (St, h_min, Pg, c_e, e_dry, hf23, d23, h23_0, doublet))])
    cols = {k: np.atleast_1d(a).ravel() for k, a in zip(_INPUTS, arrays)}
    n = cols["St"].size
    py = {k: [None if x != x else x for x in cols[k].tolist()] for k in _INPUTS}   # nan: not given
    cs = [Collision(St=St_, h_min=hm, Pg=Pg_, c_e=ce, e_dry=e, hf23=hf, d23=d, h23_0=h0, doublet=db,
                    rebound=rebound)
          for St_, hm, Pg_, ce, e, hf, d, h0, db in zip(*(py[k] for k in _INPUTS))]
    settings = Settings(rtol=rtol, atol=atol)
    parts = []
    if progress:
        chunk = max(256, min(chunk, -(-n // 10)))      # about ten progress lines
    for a in range(0, n, chunk):
        parts.append(run_many(cs[a:a + chunk], settings, t_max, max_events, v_rest))
        if progress:
            print(f"simulate_many: {min(a + chunk, n)}/{n} trajectories done", file=sys.stderr, flush=True)
    out = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]} if parts else \
        {k: np.array([]) for k in ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end")}
    df = pd.DataFrame({k: cols[k] for k in _INPUTS})
    df["h23_0"] = [c.h23_0 for c in cs]
    for k in ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end"):
        df[k] = out[k]
    return df
