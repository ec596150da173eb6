"""Tables of the project's chain studies (no plotting here): the wet Newton's cradle, a striker of
another size against two equal targets, and a sphere against a wall.

* ``cradle``: N = 2..7 equal spheres in a line, films touching (each solid gap one film), sphere 1
  striking at speed 1; against St, the final partition (its label, :func:`stokescradle.result.label`),
  the number of agglomerates, the number of spheres in the last one, and every sphere's final
  velocity; each change of partition bisected.  Its St -> inf limit is the dry cradle
  (:func:`dry_chain`: the same chain with no liquid, hard collisions at the roughness gap).
* ``striker``: sphere 1 of radius ratio r (to the targets, spheres 2 and 3, equal; one density),
  the films touching; the outcome map over (St, r), St the paper's Stokes number of the striker's
  pair (its reduced mass and radius), boundaries bisected in St as in figures 8, 14, 15.
* ``wall``: one sphere against a plane wall (the chain's last member of infinite radius and mass):
  e_wet against St next to the closed form (5.11), which holds with the pair's St built from the
  sphere's own mass and radius (a wall's reduced mass and radius are the sphere's).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from . import pairwise as pw
from .batch import simulate_chains
from .result import pair_names
from .scenes import grid
from .sweep import bisect, outcome_map


def _cradle_many(N):
    """simulate_chains for cradles of N spheres (the batch of :func:`stokescradle.sweep.bisect`)."""
    def many(St, sub):
        return simulate_chains(np.asarray(St, float), N=N, **sub)
    return many


def dry_chain(masses, gaps, velocities, e_dry, t_max=1e9):
    """The dry chain: hard spheres on a line, free flight between collisions at the roughness
    gaps (``gaps``: each pair's distance to its contact), each collision (4.3) with ``e_dry``,
    until no pair closes.  Final velocities; the St -> inf limit of the wet chain."""
    M, x = np.asarray(masses, float), np.concatenate([[0.0], np.cumsum(gaps)])
    u, t = np.asarray(velocities, float).copy(), 0.0
    inv = np.where(np.isinf(M), 0.0, 1.0 / np.where(np.isinf(M), 1.0, M))
    for _ in range(100_000):
        v = u[:-1] - u[1:]
        dt = np.where(v > 0, (x[1:] - x[:-1]) / np.where(v > 0, v, 1.0), np.inf)
        p = int(np.argmin(dt))
        if not math.isfinite(dt[p]) or t + dt[p] > t_max:
            return u
        t, x = t + dt[p], x + u * dt[p]
        J = (1 + e_dry) * v[p] / (inv[p] + inv[p + 1])
        u[p], u[p + 1] = u[p] - inv[p] * J, u[p + 1] + inv[p + 1] * J
    raise RuntimeError("dry_chain: more than 100000 collisions (an inelastic collapse)")


def cradle(cfg, solver):
    """Rows (N, St, outcome, groups, last, u1..u7, kind) for every N of ``cfg["N"]``: the St grid
    (kind "grid"), every bisection point (kind "bisection") and the dry limit (kind "dry", St inf)."""
    rows = []
    kw = dict(h_min=cfg["h_min"], e_dry=cfg["e_dry"], **solver)
    for N in range(cfg["N"][0], cfg["N"][1] + 1):
        many = _cradle_many(N)
        pts = many(grid(cfg["St"]), kw)
        pts["kind"] = "grid"
        lab = pts["outcome"].to_numpy()
        ch = np.nonzero(lab[:-1] != lab[1:])[0]
        keep = [pts]
        if ch.size:
            St = pts["St"].to_numpy()
            bisect(St[ch], St[ch + 1], kw, cfg["xtol"], relative=True, keep=keep, many=many)
        df = pd.concat(keep, ignore_index=True)
        df["kind"] = df["kind"].fillna("bisection")
        dry = dry_chain(np.ones(N), np.full(N - 1, 1.0 - cfg["h_min"]), np.eye(1, N)[0], cfg["e_dry"])
        df = pd.concat([df, pd.DataFrame(dict(St=[math.inf], outcome=["dry"], kind=["dry"],
                                              **{f"u{i + 1}": [dry[i]] for i in range(N)}))], ignore_index=True)
        df.insert(0, "N", N)
        rows.append(df)
    out = pd.concat(rows, ignore_index=True).sort_values(["N", "St"], kind="stable")
    out = out.drop_duplicates(["N", "St"]).reset_index(drop=True)
    groups = out["partition"].fillna("").str.count(r"\(")
    out["groups"] = groups.where(out["kind"] != "dry")
    out["last"] = out["partition"].fillna("").map(lambda s: s.rsplit("(", 1)[-1].count(" ") + 1 if s else np.nan)
    cols = ["N", "St", "kind", "outcome", "groups", "last"] + [f"u{i}" for i in range(1, cfg["N"][1] + 1)] + \
        ["n_contacts", "reason"]
    return out.reindex(columns=cols)


def _striker_many(St, kw):
    """simulate_chains for striker radius ratios ``kw["ratio"]`` (scalar or one per St)."""
    r = np.broadcast_to(np.asarray(kw["ratio"], float), np.shape(St))
    rest = {k: v for k, v in kw.items() if k != "ratio"}
    radii = np.column_stack([np.ones_like(r), 1.0 / r, 1.0 / r])
    return simulate_chains(np.asarray(St, float), radii=radii, **rest)


def striker(cfg, solver):
    """Outcome segments over (St, ratio) and their bisected boundaries, as for figures 8, 14, 15:
    columns ratio, St_lo, St_hi, outcome."""
    kw = dict(h_min=cfg["h_min"], e_dry=cfg["e_dry"], **solver)
    segs, _ = outcome_map(grid(cfg["St"]), "ratio", grid(cfg["ratio"]), xtol=cfg["xtol"],
                          y_levels=int(cfg.get("y_levels", 0)), many=_striker_many, **kw)
    return segs


def wall(cfg, solver):
    """Rows (e_dry, St, e_sim, e_closed, outcome, reason): a sphere against a wall, simulated, and
    (5.11) at the pair's St (the sphere's mass and radius)."""
    rows = []
    St = grid(cfg["St"])
    for e_dry in cfg["e_dry"]:
        df = simulate_chains(St, radii=(1.0, math.inf), masses=(1.0, math.inf), h_min=cfg["h_min"], e_dry=e_dry,
                             **solver)
        rows.append(pd.DataFrame(dict(e_dry=e_dry, St=St, e_sim=df[f"e{pair_names(2)[0]}"],
                                      e_closed=np.asarray(pw.e12(St, cfg["h_min"], e_dry), float),
                                      u1=df["u1"], outcome=df["outcome"], reason=df["reason"])))
    return pd.concat(rows, ignore_index=True)


STUDIES = {"cradle": cradle, "striker": striker, "wall": wall}


def table(name, cfg, solver):
    """The table of the chain study ``name`` (one of :data:`STUDIES`)."""
    return STUDIES[name](cfg, solver)
