"""How the approximate models score against the exact one, from the table of
:mod:`stokescradle.compare` (pandas only, so the report's blocks and the plots can read a
finished table without the solver)."""
from __future__ import annotations

import numpy as np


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
