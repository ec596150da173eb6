"""How the approximate models score against the exact one, from the tables of
:mod:`stokescradle.compare` and :mod:`stokescradle.lammps.study` (pandas only, so the report's
blocks and the plots can read a finished table without the solver)."""
from __future__ import annotations

import numpy as np
import pandas as pd


def _ultimate(outcomes):
    return outcomes.str.removeprefix("FS/")


def wrong_fraction(df):
    """Per (scene, model): the fraction of the map's points where the model's outcome is not the
    exact one (``wrong``), and where even the ultimate outcome (without the FS/ prefix) is not
    (``wrong_ultimate``)."""
    m = df[df["panel"] == "map"]
    m = m.assign(wrong=m["outcome"] != m["exact_outcome"],
                 wrong_ultimate=_ultimate(m["outcome"]) != _ultimate(m["exact_outcome"]))
    return m.groupby(["scene", "model"], sort=False)[["wrong", "wrong_ultimate"]].mean().reset_index()


def convergence_order(df):
    """The fitted order of the soft model's e12 error in the stiffness (slope of log error)."""
    c = df[df["panel"] == "convergence"]
    return -float(np.polyfit(np.log(c["stiffness"].astype(float)), np.log(c["error"].astype(float)), 1)[0])


def lammps_summary(df) -> pd.DataFrame:
    """Per scene and LAMMPS set-up (the table of :mod:`stokescradle.lammps.study`): the points, the
    wrong outcomes (with and without the FS/ prefix) and the largest |e12|, |e23| errors against
    the exact model; per set-up the isolated pair's largest |e| error against (5.11)."""
    m = df[df["panel"].isin(["map", "line"]) & (df["law"] != "exact")]
    m = m.assign(wrong=m["outcome"] != m["exact_outcome"],
                 wrong_ultimate=_ultimate(m["outcome"]) != _ultimate(m["exact_outcome"]),
                 e12_error=(m["e12"] - m["e12_exact"]).abs(), e23_error=(m["e23"] - m["e23_exact"]).abs())
    s = m.groupby(["scene", "law"], sort=False).agg(points=("wrong", "size"), wrong=("wrong", "sum"),
                                                     wrong_ultimate=("wrong_ultimate", "sum"),
                                                     e12_error=("e12_error", "max"), e23_error=("e23_error", "max"))
    p = df[(df["panel"] == "pair") & (df["law"] != "exact")]
    err = (p["e12"] - p["e12_exact"]).abs().groupby(p["law"], sort=False)
    pair = pd.DataFrame(dict(scene="pair", law=list(err.groups), points=err.size().to_numpy(),
                             e12_error=err.max().to_numpy()))
    return pd.concat([s.reset_index(), pair], ignore_index=True)
