"""LAMMPS against the exact model, as one tidy table (column ``panel``), for ``figures/lammps``.

Three LAMMPS set-ups (``law`` column): ``paper`` (the plugin), ``stock`` (granular + lubricate as
a user sets it up, lubricate's inner gap at h_min) and ``stock-calibrated`` (the same with the
inner gap of :func:`.deck.calibrated_inner`, so that an isolated pair's e is (5.11)).

* ``pair``: an isolated pair's e against St, with (5.11) (also on a fine grid, law ``exact``);
* ``map``: the three-sphere outcome, e12, e23 at coarse grid points of a map figure's scene
  (figures 8, 14, 15), with the exact model's at the same points;
* ``line``: e12, e23 of the simultaneous collision against St (figure 7's scene; the exact model
  also on a fine grid, law ``exact``);
* ``convergence``: the plugin's pair e against (5.11) as the steps per contact grow;
* ``cost``: wall time per collision of each set-up on the map points, and of the exact model on
  the same points in the same process (measured: these rows are not byte-identical on a rerun);
* ``mpi``: one scene on 1 and 2 MPI ranks.

The LAMMPS runs are separate processes, ``workers`` of them at a time.
"""
from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd

from .. import pairwise as pw
from ..batch import simulate_many
from ..params import Collision
from . import build, deck, driver

LAWS = ("paper", "stock", "stock-calibrated")


def _law(law) -> dict:
    """The driver's ``law`` and ``inner`` of a set-up of :data:`LAWS`."""
    return dict(law=law.removesuffix("-calibrated"), inner="calibrated" if law == "stock-calibrated" else None)


def _run(job):
    """One LAMMPS run ``job`` = (law, N, kwargs): an isolated pair (N = 2, the kwargs of
    driver.simulate_chain) or the paper's three spheres (N = 3, those of driver.simulate)."""
    law, N, kw = job
    if N == 2:
        return driver.simulate_chain(**kw, N=2, **_law(law))
    return driver.simulate(**kw, **_law(law))


def _many(jobs, workers):
    build.plugin()          # once, before the threads: the first run after an edit compiles it
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_run, jobs))


def _rows(runs, jobs, **cols):
    return pd.DataFrame(dict(law=[j[0] for j in jobs], outcome=[r.outcome for r in runs],
                             e12=[r.e[0] for r in runs], e23=[r.e[1] if len(r.e) > 1 else np.nan for r in runs],
                             steps=[r.steps for r in runs], **cols))


def pair(St, h_min, e_dry, numerics, workers=2):
    """``pair`` rows: e of an isolated pair in each set-up, and (5.11)."""
    jobs = [(law, 2, dict(St=s, h_min=h_min, e_dry=e_dry, **numerics)) for law in LAWS for s in St]
    runs = _many(jobs, workers)
    St_col = [j[2]["St"] for j in jobs]
    d = _rows(runs, jobs, panel="pair", St=St_col)
    dense = np.geomspace(min(St), max(St), 120)
    exact = pd.DataFrame(dict(panel="pair", law="exact", St=dense, e12=pw.e12(dense, h_min, e_dry)))
    return pd.concat([d.assign(e12_exact=pw.e12(np.asarray(St_col), h_min, e_dry)), exact],
                     ignore_index=True)


def grid(scene, St, y_name, y, numerics, workers=2, panel="map", name=""):
    """``map`` (or ``line``) rows: each set-up and the exact model at the points (St, y) of a
    three-sphere ``scene`` (the map figure's scene keywords); and the ``cost`` rows of those runs."""
    S, Y = (np.asarray(a, float).ravel() for a in np.meshgrid(St, y))
    points = [dict(scene, St=s, **{y_name: v}) for s, v in zip(S, Y)]
    exact_kw = {k: np.array([p[k] for p in points]) for k in points[0]}
    simulate_many(**{k: v[:1] for k, v in exact_kw.items()})              # load, not time, the code
    t0 = time.perf_counter()
    exact = simulate_many(**exact_kw)
    exact_cost = (time.perf_counter() - t0) / len(points)
    jobs = [(law, 3, dict(p, **numerics)) for law in LAWS for p in points]
    runs = _many(jobs, workers)
    k = len(LAWS)
    d = _rows(runs, jobs, panel=panel, scene=name, St=np.tile(S, k), y=np.tile(Y, k),
              exact_outcome=np.tile(exact["outcome"], k), e12_exact=np.tile(exact["e12"], k),
              e23_exact=np.tile(exact["e23"], k))
    wall = pd.Series([r.wall_time for r in runs]).groupby(d["law"], sort=False).mean()
    cost = pd.DataFrame(dict(law=list(wall.index) + ["exact"], seconds=list(wall) + [exact_cost]))
    return d, cost.assign(panel="cost", scene=name, collisions=len(points))


def convergence(St, h_min, e_dry, steps, numerics):
    """``convergence`` rows: the plugin's pair e and its error against (5.11), per steps per contact."""
    rows = []
    for n in steps:
        r = driver.simulate_chain(St, N=2, h_min=h_min, e_dry=e_dry, **dict(numerics, steps_per_contact=n))
        rows.append(dict(panel="convergence", law="paper", St=St, steps_per_contact=n, e12=r.e[0],
                         e12_exact=float(pw.e12(St, h_min, e_dry)), steps=r.steps))
    return pd.DataFrame(rows)


def mpi(scene, numerics):
    """``mpi`` rows: the plugin on one scene, on 1 and 2 MPI ranks."""
    c = Collision(**scene).chain()
    runs = [driver.run_chain(c, "paper", deck.Numerics(**numerics), ranks=n) for n in (1, 2)]
    return pd.DataFrame(dict(panel="mpi", law="paper", ranks=[1, 2], St=scene["St"], outcome=[r.outcome for r in runs],
                             e12=[r.e[0] for r in runs], e23=[r.e[1] for r in runs], steps=[r.steps for r in runs]))


def table(cfg, figures, workers=2):
    """The whole study from its config (``config.yaml``'s ``lammps``) and the map figures' configs."""
    num = cfg["numerics"]
    p = cfg["pair"]
    parts = [pair(p["St"], p["h_min"], p["e_dry"], dict(num, **p.get("numerics", {})), workers)]
    for name, m in cfg["maps"].items():
        f = figures[name]
        d, cost = grid(dict(f["scene"]), m["St"], f["y"]["name"], m["y"], num, workers, name=name)
        parts += [d, cost]
    ln = cfg["line"]
    d, _ = grid(dict(ln["scene"]), ln["St"], "d23", [0.0], num, workers, panel="line", name=ln["figure"])
    dense = np.linspace(min(ln["St"]), max(ln["St"]), 120)
    exact = simulate_many(St=dense, **ln["scene"])
    parts.append(pd.DataFrame(dict(panel="line", scene=ln["figure"], law="exact", St=dense, y=0.0,
                                   outcome=exact["outcome"], e12=exact["e12"], e23=exact["e23"])))
    c = cfg["convergence"]
    parts += [d, convergence(c["St"], c["h_min"], c["e_dry"], c["steps_per_contact"], num), mpi(cfg["mpi"], num)]
    cols = ["panel", "scene", "law", "St", "y", "ranks", "steps_per_contact", "outcome", "exact_outcome", "e12",
            "e23", "e12_exact", "e23_exact", "steps", "seconds", "collisions"]
    return pd.concat(parts, ignore_index=True).reindex(columns=cols)

