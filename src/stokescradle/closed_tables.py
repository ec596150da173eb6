"""Tables of the pairwise figures (10, 11, 12, 16) from the closed forms of §5.2 and §6.4 alone:
no collision is simulated, so these tables need neither the solver nor its compiler.

Kinds: ``closed_times`` (10), ``closed_restitution`` (11), ``closed_regimes`` (12), ``glass`` (16).
"""
from __future__ import annotations

import pandas as pd

from . import pairwise as pw
from .params import PRESETS
from .scenes import grid

KINDS = ("closed_times", "closed_restitution", "closed_regimes", "glass")


def closed_times(cfg):
    x = grid(cfg["St_over_St_s"])
    rows = []
    for hm in cfg["h_min"]:
        sts = float(pw.St_s(hm, 1.0))
        rows.append(pd.DataFrame(dict(h_min=hm, St_over_St_s=x, St=x * sts,
                                      t_c=pw.t_c(x * sts, hm), t_s=pw.t_s(x * sts, hm, 1.0))))
    return pd.concat(rows, ignore_index=True)


def _per_e_dry(cfg, columns):
    """Closed-form table against St/St_s for each e_dry; ``columns(St, h_min, e)`` gives the values."""
    x = grid(cfg["St_over_St_s"])
    hm = cfg["h_min"]
    rows = []
    for e in cfg["e_dry"]:
        St = x * float(pw.St_s(hm, e))
        rows.append(pd.DataFrame(dict(e_dry=e, St_over_St_s=x, **columns(St, hm, e))))
    return pd.concat(rows, ignore_index=True)


def closed_restitution(cfg):
    return _per_e_dry(cfg, lambda St, hm, e: dict(e12=pw.e12(St, hm, e), e23=pw.e23(St, hm, e, 1.0)))


def closed_regimes(cfg):
    return _per_e_dry(cfg, lambda St, hm, e: dict(d23_branch_512=pw.branch_separated(St, hm, e),
                                                  d23_branch_521=pw.branch_catch_up(St, hm, e, 1.0)))


def glass(cfg):
    St = grid(cfg["St"])
    rows = []
    for name in cfg["presets"]:
        ph = PRESETS[name]
        sts, hc = pw.glass_St_s(ph.Pg_ref, ph.e_dry)
        rows.append(pd.DataFrame(dict(preset=name, St=St, St_s=float(sts), h_min_at_St_s=float(hc),
                                      e12_glass=pw.glass_e12(St, ph.Pg_ref / St, ph.e_dry),
                                      e12_fixed=pw.e12(St, float(hc), ph.e_dry))))
    return pd.concat(rows, ignore_index=True)


def table(cfg, solver=None):
    """The table of a pairwise figure (``solver`` is not used: closed forms have no tolerance)."""
    return {"closed_times": closed_times, "closed_restitution": closed_restitution,
            "closed_regimes": closed_regimes, "glass": glass}[cfg["kind"]](cfg)
