"""Lubrication force law (2.2), its integral, and the exact invariants of (4.1).

All quantities are dimensionless (lengths on h12_0, velocities on v1_0, time on h12_0/v1_0).

The force factor of a pair with combined film thickness ``hf`` is, from Eq. (2.2),

    f(h) = (1 - h/hf)**2 / h    for h < hf,     f(h) = 0    for h >= hf,

so that Eq. (4.1) reads ``St dv12/dt = -v12 f12 + v23 f23 / 2`` (and the mirror for v23).
``Phi(h) = integral from hf to h of f`` is <= 0 inside the film and 0 outside.  Between hard
contacts (4.1) conserves

    K1 = St v12 - Phi12(h12) + Phi23(h23)/2,     K2 = St v23 - Phi23(h23) + Phi12(h12)/2,

and dissipates E = v12**2 + v12 v23 + v23**2 at the rate St dE/dt = -1.5 (f12 v12**2 + f23 v23**2).
These identities are what make the end-of-run certificates of :mod:`stokescradle.outcome` exact.
"""
from __future__ import annotations

import math

import numpy as np


def force_factor(h, hf=1.0):
    """f(h) of Eq. (2.2) in dimensionless form; zero outside the film (h >= hf).  Vectorised."""
    h = np.asarray(h, dtype=float)
    x = 1.0 - h / hf
    return np.where(h < hf, x * x / np.where(h > 0, h, np.inf), 0.0)


def film_integral(h, hf=1.0):
    """Phi(h) = integral of f from hf to h (<= 0 in the film, 0 outside).  Vectorised.

    Phi(h) = ln(h/hf) - 2 (h - hf)/hf + (h**2 - hf**2) / (2 hf**2) for h < hf.
    With hf = 1, -Phi(h) is the right-hand side of Eq. (5.4).
    """
    h = np.asarray(h, dtype=float)
    hc = np.minimum(h, hf)
    with np.errstate(divide="ignore"):
        val = np.log(hc / hf) - 2.0 * (hc - hf) / hf + (hc * hc - hf * hf) / (2.0 * hf * hf)
    return np.where(h < hf, val, 0.0)


def approach_integral(h):
    """S(h) = ln(1/h) - 2(1 - h) + (1 - h**2)/2 = -Phi(h; hf=1), the right side of Eq. (5.4)."""
    return -film_integral(h, 1.0)


def f_scalar(h: float, hf: float) -> float:
    """Scalar fast path of :func:`force_factor` for the integrator's right-hand side."""
    if h >= hf:
        return 0.0
    x = 1.0 - h / hf
    return x * x / h


def phi_scalar(h: float, hf: float) -> float:
    """Scalar fast path of :func:`film_integral`: with u = h/hf - 1, Phi = log1p(u) - u + u**2/2,
    which keeps the cancellation near the film edge (Phi ~ u**3 / 3) to a relative 3 eps / u**2."""
    if h >= hf:
        return 0.0
    u = h / hf - 1.0
    return math.log1p(u) - u + 0.5 * u * u


def invariants(St, h12, h23, v12, v23, hf23=1.0):
    """(K1, K2): the first integrals of (4.1) between hard contacts (see module docstring)."""
    p12 = film_integral(h12, 1.0)
    p23 = film_integral(h23, hf23)
    return St * np.asarray(v12) - p12 + p23 / 2.0, St * np.asarray(v23) - p23 + p12 / 2.0


def energy(v12, v23):
    """E = v12**2 + v12 v23 + v23**2.

    For three equal spheres of mass M the kinetic energy is (M/6)(v1 + v2 + v3)**2 + (M/3) E: the
    first term is fixed by momentum, so E is the kinetic energy of the relative motion.  It never
    increases between contacts (see module docstring) nor at a contact with e_dry <= 1.
    """
    v12 = np.asarray(v12)
    v23 = np.asarray(v23)
    return v12 * v12 + v12 * v23 + v23 * v23
