"""Wet-restitution tables for DEM codes: for a pair, e_wet(St) by (5.11) (0 below St_s); for the
simultaneous three-sphere collision (d23 = 0), the outcome, e12 and e23 of the exact model.

The header states the Stokes number's definition and its conversions, because DEM codes and
papers use several: this package's St = m v / (6 pi mu a^2) with m and a the REDUCED mass and
radius of the pair (m = M/2, a = R/2 for two equal spheres of mass M, radius R). For spheres of
density rho and diameter d = 2R, m = rho pi d^3 / 12 and a = d / 4, so

    St = (rho pi d^3 / 12) v / (6 pi mu d^2 / 16) = (2/9) rho v d / mu,

that is St = 2 St_d, where St_d = rho v d / (9 mu) is the particle Stokes number of sphere-wall
experiments (e.g. Joseph et al. 2001, which is also m v / (6 pi mu R^2) with the sphere's own
mass and radius), and St = (2/9) Re_p with Re_p = rho v d / mu.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from . import __version__
from . import pairwise as pw
from .batch import simulate_many
from .validate import check, count, finite, positive


def header(h_min, e_dry, hf23):
    """The comment lines that open the table: definitions, conversions, parameters, version."""
    return "\n".join([
        f"# stokescradle {__version__}: wet restitution of equal spheres (Davis 2019, J. Fluid Mech.)",
        "# St = m v / (6 pi mu a^2), m and a the REDUCED mass and radius of the pair (m = M/2, a = R/2),",
        "#   v the impact speed, mu the liquid viscosity. For spheres of density rho, diameter d:",
        "#   St = (2/9) rho v d / mu = 2 * St_d with St_d = rho v d / (9 mu); St = (2/9) Re_p, Re_p = rho v d / mu.",
        f"# h_min = {h_min:g} (contact gap / combined film h12_0), e_dry = {e_dry:g}, hf23 = {hf23:g} (2-3 film / h12_0)",
        "# e_wet: the isolated pair, Eq. (5.11): e_dry (1 - St_s / St) above St_s = St_c (1 + e_dry) / e_dry, else 0",
        "# outcome, e12, e23: the simultaneous three-sphere collision (2-3 films touching at t = 0), exact model;",
        "#   FA full agglomeration, NC Newton's cradle, RNC reverse cradle, FS full separation",
    ]) + "\n"


def table(h_min, e_dry, hf23=1.0, St_min=0.5, St_max=50.0, n=100):
    """The table's rows, St geometrically spaced from St_min to St_max."""
    h_min, e_dry, hf23 = finite("h_min", h_min), finite("e_dry", e_dry), positive("hf23", hf23)
    check("h_min", h_min, 0 < h_min < 1, "in (0, 1)")
    check("e_dry", e_dry, 0 < e_dry <= 1, "in (0, 1]")
    St_min, St_max, n = positive("St_min", St_min), positive("St_max", St_max), count("n", n)
    check("St_max", St_max, St_max > St_min, f"> St_min = {St_min:g}")
    check("n", n, 2 <= n <= 100_000, "in [2, 100000]")
    St = np.geomspace(St_min, St_max, n)
    three = simulate_many(St=St, h_min=h_min, e_dry=e_dry, hf23=hf23, d23=0.0)
    return pd.DataFrame(dict(St=St, St_s=float(pw.St_s(h_min, e_dry)), e_wet=pw.e12(St, h_min, e_dry),
                             outcome=three["outcome"], e12=three["e12"], e23=three["e23"]))


def to_csv(df, h_min, e_dry, hf23):
    """The table as CSV text, its header first."""
    return header(h_min, e_dry, hf23) + df.to_csv(index=False, float_format="%.10g", lineterminator="\n")
