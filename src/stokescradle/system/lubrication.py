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
from numba.extending import register_jitable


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


@register_jitable
def f_scalar(h: float, hf: float) -> float:
    """Scalar fast path of :func:`force_factor` for the integrator's right-hand side."""
    if h >= hf:
        return 0.0
    x = 1.0 - h / hf
    return x * x / h


#: within |u| < EDGE of the film edge (u = h/hf - 1) Phi is summed as its series
EDGE = 0.25
#: the series' terms fall by EDGE each: 1e-17 is reached within 30; a nan argument stops here
MAX_TERMS = 64.0


@register_jitable
def phi_scalar(h: float, hf: float) -> float:
    """Scalar fast path of :func:`film_integral`: with u = h/hf - 1, Phi = log1p(u) - u + u**2/2,
    which keeps the cancellation near the film edge (Phi ~ u**3 / 3) to a relative 3 eps / u**2;
    within EDGE of the edge its series sum_{k>=3} (-1)**(k+1) u**k / k instead, whose terms are all
    negative, exact to round-off (some 25 terms at u = -EDGE, where the closed form would lose
    1e-14)."""
    if h >= hf:
        return 0.0
    u = h / hf - 1.0
    if u <= -EDGE:
        return math.log1p(u) - u + 0.5 * u * u
    total, term, k, odd = 0.0, u * u * u, 3.0, True
    while k < MAX_TERMS:            # |u| < 1/4: 1e-17 is reached by k = 28; a nan h ends here
        add = term / k if odd else -term / k
        total += add
        if abs(add) <= 1e-17 * abs(total) or total == 0.0:
            return total
        term *= u
        k, odd = k + 1.0, not odd
    return math.nan


@register_jitable
def phi_step(h0: float, d: float, hf: float) -> float:
    """Phi(h0 + d) - Phi(h0) (h0 in the film), without the cancellation of the difference: within
    EDGE of the edge the series sum_k (-1)**(k+1) (u**k - u0**k) / k = (d/hf) sum_k (-1)**(k+1) P_k / k,
    P_k = sum_j u**j u0**(k-1-j) (every term of one sign), else the closed form with log1p(d / h0);
    exact to round-off in d, so that a change of a few ulp of h gives a change of Phi of that size."""
    u0 = min(h0 - hf, 0.0) / hf             # (0 outside the film, where Phi = 0)
    u = (h0 - hf + d) / hf                  # from d itself, not from the rounded h0 + d
    if u >= 0.0:
        return -phi_scalar(h0, hf)
    if u0 > -EDGE and u > -EDGE:
        # P_k = u P_(k-1) + u0**(k-1) from P_1 = 1, summed from k = 3 (the sign kept by a flag:
        # a float modulo per term cost an eighth of the call)
        up, P = u0 * u0, u * (u + u0) + u0 * u0
        total, k, odd = 0.0, 3.0, True
        while k <= MAX_TERMS:
            add = P / k if odd else -P / k
            total += add
            if abs(add) <= 1e-17 * abs(total) or total == 0.0:
                return (u if h0 >= hf else d / hf) * total      # d itself: u - u0 rounds
            up *= u0
            P = u * P + up
            k, odd = k + 1.0, not odd
        return math.nan
    if h0 >= hf:
        return phi_scalar(h0 + d, hf)
    return math.log1p(d / h0) - 2.0 * d / hf + d * (2.0 * h0 + d) / (2.0 * hf * hf)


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
