"""The workflow config's vocabulary turned into the package's: a grid spec into an array, a
scene (possibly a ``preset`` of SI data) into :func:`stokescradle.simulate` keywords, the segments
of an outcome map into their canonical order.  Nothing here computes a collision."""
from __future__ import annotations

import numpy as np

from .params import PRESETS


def grid(spec):
    """The points of a config range: ``num`` from ``start`` to ``stop``, evenly spaced, or
    geometrically with ``scale: log``."""
    space = np.geomspace if spec.get("scale", "linear") == "log" else np.linspace
    return space(spec["start"], spec["stop"], int(spec["num"]))


def scene_kwargs(scene: dict, solver: dict) -> dict:
    """simulate() keywords of a config scene; a ``preset`` expands to its dimensionless groups."""
    kw = dict(scene)
    name = kw.pop("preset", None)
    kw.pop("label", None)
    if name is not None:
        ph = PRESETS[name]
        if "h23_0_um" in kw:
            kw["h23_0"] = kw.pop("h23_0_um") * 1e-6 / ph.h12_0
        c = ph.collision(criteria=("glass",))
        kw = dict(dict(Pg_ref=ph.Pg_ref, e_dry=ph.e_dry, hf23=c.hf23, doublet=ph.doublet,
                       h23_0=c.h23_0), **kw)
    return dict(kw, rtol=solver["rtol"], atol=solver["atol"], v_rest=solver["v_rest"])


def sort_segments(df, cfg):
    """An outcome map's segments in canonical order (by line, then St), duplicates dropped: the
    chunks of a map, concatenated and sorted, are exactly the unchunked table."""
    df = df.drop_duplicates(ignore_index=True)
    return df.sort_values([cfg["y"]["name"], "St_lo"], kind="stable").reset_index(drop=True)
