"""Where DEM's pairwise models fail: the sequential-binary and soft-sphere models
(:mod:`stokescradle.sequential`, :mod:`stokescradle.soft`) against the exact model on the scenes
of figures 8, 14 and 15, as one tidy table (column ``panel``):

* ``map``: every model's outcome at the points of a grid over the figure's (St, y) plane, with
  the exact model's outcome at the same point;
* ``cost``: wall time per collision of each model, measured on those points in the same process;
* ``errors``: e12, e23 of each model against the exact ones along St (figure 14's scene at d23 =
  0: the simultaneous collision, where both films act at once);
* ``convergence``: the soft model's e12 of an isolated pair against (5.11) as the stiffness grows.
"""
from __future__ import annotations

import time

import numpy as np
import pandas as pd

from . import pairwise as pw
from .batch import simulate_many
from .scenes import scene_kwargs
from .soft import SoftContact

MODELS = ("exact", "sequential", "soft")


def map_points(cfg, solver, n_St, n_y, soft=None):
    """The ``map`` and ``cost`` rows of a map figure's scene (config ``cfg``) on an n_St x n_y grid."""
    kw = scene_kwargs(cfg["scene"], solver)
    S, Y = np.meshgrid(np.linspace(cfg["St"]["start"], cfg["St"]["stop"], n_St),
                       np.linspace(cfg["y"]["start"], cfg["y"]["stop"], n_y))
    pts = dict(kw, St=S.ravel(), **{cfg["y"]["name"]: Y.ravel()})
    runs, cost = {}, []
    for model in MODELS:
        first = {k: (v[:1] if np.ndim(v) else v) for k, v in pts.items()}
        simulate_many(**first, model=model, soft=soft if model == "soft" else None)     # load, not time, the code
        t0 = time.perf_counter()
        runs[model] = simulate_many(**pts, model=model, soft=soft if model == "soft" else None)
        cost.append(dict(panel="cost", model=model, seconds_per_collision=(time.perf_counter() - t0) / S.size,
                         collisions=S.size))
    rows = [pd.DataFrame(dict(panel="map", model=m, St=S.ravel(), y=Y.ravel(), outcome=runs[m]["outcome"],
                              exact_outcome=runs["exact"]["outcome"], e12=runs[m]["e12"], e23=runs[m]["e23"]))
            for m in MODELS[1:]]
    return pd.concat(rows + [pd.DataFrame(cost)], ignore_index=True)


def errors_along_St(St, kw, soft=None):
    """``errors`` rows: each approximate model's e12, e23 against the exact ones at these St."""
    exact = simulate_many(St=St, **kw)
    rows = []
    for model in MODELS[1:]:
        r = simulate_many(St=St, **kw, model=model, soft=soft if model == "soft" else None)
        rows.append(pd.DataFrame(dict(panel="errors", model=model, St=St, outcome=r["outcome"],
                                      exact_outcome=exact["outcome"], e12=r["e12"], e23=r["e23"],
                                      e12_exact=exact["e12"], e23_exact=exact["e23"])))
    return pd.concat(rows, ignore_index=True)


def soft_convergence(stiffness, St=10.0, h_min=0.05, e_dry=0.9):
    """``convergence`` rows: the soft model's e12 of an isolated pair (d23 = 1000: the first 1-2
    separation) against (5.11), for each stiffness."""
    exact = float(pw.e12(St, h_min, e_dry))
    rows = []
    for k in stiffness:
        r = simulate_many(St=St, h_min=h_min, e_dry=e_dry, d23=1000.0, model="soft", soft=SoftContact(stiffness=k))
        rows.append(dict(panel="convergence", model="soft", stiffness=k, St=St, e12=float(r["e12_s"].iloc[0]),
                         e12_exact=exact, error=abs(float(r["e12_s"].iloc[0]) / exact - 1.0)))
    return pd.DataFrame(rows)


def table(cfgs, solver, n_St=16, n_y=8, St_line=None, stiffness=(1e3, 1e4, 1e5, 1e6, 1e7)):
    """The whole table for the map figures ``cfgs`` ({name: config}); ``St_line`` the St of the
    errors panel (default 3 to 10 on figure 14's scene at d23 = 0)."""
    parts = [map_points(cfg, solver, n_St, n_y).assign(scene=name) for name, cfg in cfgs.items()]
    St = np.linspace(3.0, 10.0, 29) if St_line is None else np.asarray(St_line, float)
    kw = dict(scene_kwargs(dict(h_min=0.05, e_dry=0.9, hf23=1.0, d23=0.0), solver))
    parts += [errors_along_St(St, kw).assign(scene="fig14 scene, d23 = 0"),
              soft_convergence(stiffness).assign(scene="isolated")]
    cols = ["panel", "scene", "model", "St", "y", "outcome", "exact_outcome", "e12", "e23", "e12_exact",
            "e23_exact", "stiffness", "error", "seconds_per_collision", "collisions"]
    return pd.concat(parts, ignore_index=True).reindex(columns=cols)
