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

Two DEM codes take a closed form instead of a table; `fits` gives their parameters against (5.11)
on the table's St grid, with each form's largest error there:

* LIGGGHTS `model hooke` with `viscous on` (LIGGGHTS-PUBLIC documentation "gran model hooke", and
  its normal_model_hooke.h): e = e_max exp(-St_c' / St), after Legendre, Daniel & Guiraud (2005),
  set per atom-type pair by `fix property/global` MaximumRestitution (e_max) and CriticalStokes
  (St_c'), with FluidViscosity. Its Stokes number is meff v_n / (6 pi mu reff^2), meff and reff the
  reduced mass and radius: this package's St exactly, so CriticalStokes needs no conversion.
  LIGGGHTS evaluates it at each step's normal speed, not at the impact speed; what is fitted here
  is the stated form. Never 0 and smooth, it cannot follow (5.11)'s kink at St_s.
* Yade `ViscElMat(lubrication=True, en=..., viscoDyn=mu, roughnessScale=sigma)` (with young and
  poisson) under Law2_ScGeom_ViscElPhys_Basic (Yade's ViscoelasticPM.cpp, lubrication option by
  R. Maurin): when the contact forms, e = max(1e-3, en (1 + ln(sigma / R) / St_Y)) with
  St_Y = rho |v_n| (R1 + R2) / eta and R = (R1 + R2) / 2. For equal spheres St_Y = rho v d / mu =
  (9/2) St, so the form is (5.11) itself with en = e_dry and ln(sigma / R) = -(9/2) St_s: nothing
  is left to fit, and only Yade's floor of 1e-3 differs, below St_s. That sigma is an effective
  length that carries St_s, not the roughness h_min h12_0.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from . import __version__, capillary
from . import pairwise as pw
from .batch import simulate_many
from .validate import check, count, entries, finite, finite_vector, number, positive


#: Yade's floor on the effective restitution (ViscoelasticPM.cpp): its e where (5.11) gives 0
YADE_FLOOR = 1e-3
#: St_Y / St for equal spheres: St_Y = rho v d / mu, St = (2/9) rho v d / mu
YADE_ST = 4.5


@dataclass(frozen=True)
class LiggghtsFit:
    """LIGGGHTS `model hooke ... viscous on`: e = MaximumRestitution exp(-CriticalStokes / St), St this
    package's (identical to LIGGGHTS'); max_error is the largest |e - e_wet (5.11)| on the grid, at St_at_max."""
    MaximumRestitution: float
    CriticalStokes: float
    max_error: float
    St_at_max: float


@dataclass(frozen=True)
class YadeFit:
    """Yade `ViscElMat(lubrication=True)`: e = max(1e-3, en (1 + log_roughness / St_Y)), St_Y = (9/2) St,
    log_roughness = ln(roughnessScale / R), R the sphere radius (roughness_over_R is 0.0 where exp underflows);
    max_error is the largest |e - e_wet (5.11)| on the grid, at St_at_max (this package's St)."""
    en: float
    log_roughness: float
    roughness_over_R: float
    max_error: float
    St_at_max: float


def _grid(h_min, e_dry, St_min, St_max, n):
    """The validated h_min and e_dry, and the table's St: n values geometrically spaced, St_min to St_max."""
    h_min, e_dry = finite("h_min", h_min), finite("e_dry", e_dry)
    check("h_min", h_min, 0 < h_min < 1, "in (0, 1)")
    check("e_dry", e_dry, 0 < e_dry <= 1, "in (0, 1]")
    St_min, St_max, n = positive("St_min", St_min), positive("St_max", St_max), count("n", n, 2, 100_000)
    check("St_max", St_max, St_max > St_min, f"> St_min = {St_min:g}")
    return h_min, e_dry, np.geomspace(St_min, St_max, n)


def _wet_lines(Ca, St_s):
    """The header's lines on e_wet: (5.11) at Ca = inf, the bridged pair's exact model otherwise."""
    if math.isinf(Ca):
        return ["# e_wet: the isolated pair, Eq. (5.11): e_dry (1 - St_s / St) above St_s = St_c (1 + e_dry) / e_dry, else 0"]
    return [f"# Ca = {Ca:g} (3 mu a v / (sigma h12_0), §6.1): each pair's capillary bridge pulls with 1/Ca "
            "while its films overlap",
            f"# e_wet: the isolated pair with its bridge, exact model (no closed form), 0 below St_s = {St_s:.10g} "
            "(bisected)"]


def header(h_min, e_dry, hf23, fitted, Ca=math.inf, St_s=None):
    """The comment lines that open the table: definitions, conversions, parameters, DEM fits, version."""
    return "\n".join([
        f"# stokescradle {__version__}: wet restitution of equal spheres (Davis 2019, J. Fluid Mech.)",
        "# St = m v / (6 pi mu a^2), m and a the REDUCED mass and radius of the pair (m = M/2, a = R/2),",
        "#   v the impact speed, mu the liquid viscosity. For spheres of density rho, diameter d:",
        "#   St = (2/9) rho v d / mu = 2 * St_d with St_d = rho v d / (9 mu); St = (2/9) Re_p, Re_p = rho v d / mu.",
        f"# h_min = {h_min:g} (contact gap / combined film h12_0), e_dry = {e_dry:g}, hf23 = {hf23:g} (2-3 film / h12_0)",
    ] + _wet_lines(Ca, St_s) + [
        "# outcome, e12, e23: the simultaneous three-sphere collision (2-3 films touching at t = 0), exact model;",
        "#   FA full agglomeration, NC Newton's cradle, RNC reverse cradle, FS full separation",
    ] + ["# " + line for line in fit_lines(fitted, Ca)]) + "\n"


def fit_lines(fitted, Ca=math.inf):
    """What a DEM user types for LIGGGHTS and Yade, and how far each form is from (5.11) on the grid."""
    lig, yade = fitted["LIGGGHTS"], fitted["Yade"]
    return [
        "LIGGGHTS model hooke viscous on: e = MaximumRestitution exp(-CriticalStokes / St_L),",
        "  St_L = meff v_n / (6 pi mu reff^2), meff and reff the reduced mass and radius: St_L = St",
        f"  MaximumRestitution = {lig.MaximumRestitution:.10g}, CriticalStokes = {lig.CriticalStokes:.10g} "
        "(least squares in e over this table's St, MaximumRestitution <= 1)",
        f"  largest |e - e_wet| = {lig.max_error:.4g} at St = {lig.St_at_max:.6g}",
        "Yade ViscElMat(lubrication=True, en, viscoDyn = mu, roughnessScale):",
        "  e = max(1e-3, en (1 + ln(roughnessScale / R) / St_Y)), St_Y = rho v (R1 + R2) / mu = rho v d / mu = 4.5 St",
        f"  en = {yade.en:.10g}, ln(roughnessScale / R) = {yade.log_roughness:.10g}, "
        f"roughnessScale / R = {yade.roughness_over_R:.10g}, R = d / 2",
        f"  largest |e - e_wet| = {yade.max_error:.4g} at St = {yade.St_at_max:.6g} "
        + ("(exactly (5.11) above St_s; Yade's floor 1e-3 where e_wet = 0)" if math.isinf(Ca) else
           "(its threshold St_s(Ca); the bridged e_wet is not of its form)"),
    ]


def fit_liggghts(St, e):
    """(e_max, St_c') of e = e_max exp(-St_c' / St) fitted to the points (St, e), least squares in e.

    e_max is bounded to (0, 1]: it is LIGGGHTS' MaximumRestitution, the limit St -> inf, and above 1
    a collision faster than the fitted range would gain energy. scipy's least_squares (trf, analytic
    Jacobian) from the log-linear fit of the points with e > 0 is deterministic.
    """
    St, e = finite_vector("St", St), finite_vector("e", e)
    check("len(e)", e.size, e.size == St.size, f"len(St) = {St.size}")
    entries("St", St, St > 0, "> 0")
    entries("e", e, (e >= 0) & (e <= 1), "in [0, 1]")
    pos = e > 0
    distinct = np.unique(St[pos]).size
    check("e", distinct, distinct >= 2, "> 0 at two distinct St at least (the points with e > 0 counted)")
    # ln e = ln e_max - St_c' / St is linear in (ln e_max, St_c'): a start without a guess
    slope, intercept = np.polyfit(1.0 / St[pos], np.log(e[pos]), 1)
    x0 = [min(math.exp(intercept), 1.0), max(-slope, 0.0)]
    g = lambda p: np.exp(-p[1] / St)
    res = least_squares(lambda p: p[0] * g(p) - e, x0, jac=lambda p: np.column_stack([g(p), -p[0] * g(p) / St]),
                        bounds=([0.0, 0.0], [1.0, np.inf]), method="trf", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    return float(res.x[0]), float(res.x[1])


def _worst(e, target, St):
    err = np.abs(e - target)
    i = int(np.argmax(err))       # the first of equal errors: the smallest St
    return float(err[i]), float(St[i])


def _capillary_number(Ca):
    """Ca validated as simulate() validates it (inf: no bridge)."""
    Ca = number("Ca", Ca)
    check("Ca", Ca, Ca > 0, "> 0 (inf: no capillary force)")
    return Ca


def wet(h_min, e_dry, St, Ca=math.inf):
    """(St_s, e_wet at each St) of the isolated pair: (5.9), (5.11) at Ca = inf; with bridges, St_s
    bisected and e_wet simulated by the exact model (:mod:`stokescradle.capillary`)."""
    if math.isinf(Ca):
        return float(pw.St_s(h_min, e_dry)), pw.e12(St, h_min, e_dry)
    return capillary.St_s(h_min, e_dry, Ca), capillary.e_pair(St, h_min, e_dry, Ca)


def fits(h_min, e_dry, St_min=0.5, St_max=50.0, n=100, Ca=math.inf):
    """The LIGGGHTS and Yade closed forms against e_wet (:func:`wet`: (5.11) at Ca = inf) on the
    table's St grid: {"LIGGGHTS": LiggghtsFit, "Yade": YadeFit}, each with its largest error on the
    grid and where."""
    h_min, e_dry, St = _grid(h_min, e_dry, St_min, St_max, n)
    Ca = _capillary_number(Ca)
    St_s, target = wet(h_min, e_dry, St, Ca)
    above = int(np.sum(St > St_s))
    check("St_max", St_max, above >= 2, f"such that two St of the grid exceed St_s = {St_s:.6g} (now {above})")
    # The whole grid is fitted, the agglomerating St below St_s too: a DEM run meets them, and the
    # LIGGGHTS form, never 0, gives a rebound there.
    e_max, St_c = fit_liggghts(St, target)
    ln_r = -YADE_ST * St_s                                   # (5.11) in Yade's variables
    yade = np.maximum(YADE_FLOOR, e_dry * (1.0 + ln_r / (YADE_ST * St)))
    return {"LIGGGHTS": LiggghtsFit(e_max, St_c, *_worst(e_max * np.exp(-St_c / St), target, St)),
            "Yade": YadeFit(e_dry, ln_r, math.exp(ln_r), *_worst(yade, target, St))}


def table(h_min, e_dry, hf23=1.0, St_min=0.5, St_max=50.0, n=100, Ca=math.inf):
    """The table's rows, St geometrically spaced from St_min to St_max; ``Ca`` the capillary
    number of every pair's bridge (inf: none, the paper)."""
    h_min, e_dry, St = _grid(h_min, e_dry, St_min, St_max, n)
    hf23, Ca = positive("hf23", hf23), _capillary_number(Ca)
    three = simulate_many(St=St, h_min=h_min, e_dry=e_dry, hf23=hf23, d23=0.0, Ca=Ca)
    St_s, e_wet = wet(h_min, e_dry, St, Ca)
    return pd.DataFrame(dict(St=St, St_s=St_s, e_wet=e_wet, outcome=three["outcome"], e12=three["e12"],
                             e23=three["e23"]))


def to_csv(df, h_min, e_dry, hf23, fitted, Ca=math.inf):
    """The table as CSV text, its header (with the DEM fits of `fits`) first."""
    St_s = float(df["St_s"].iloc[0]) if len(df) else None
    return header(h_min, e_dry, hf23, fitted, Ca, St_s) + df.to_csv(index=False, float_format="%.10g",
                                                                   lineterminator="\n")
