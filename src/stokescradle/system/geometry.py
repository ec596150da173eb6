"""The pairs of a chain from its spheres: reduced radii and masses, force and inertia scales.

Sphere i (1-based in the paper, 0-based here) has radius R_i and mass M_i, in units of sphere 1's;
the last may be a plane wall (R = M = inf).  Pair p joins spheres p and p + 1, with the reduced
radius a_p = R_p R_{p+1} / (R_p + R_{p+1}) (R_p for a wall) and reduced mass m_p likewise (§2).
The first pair sets the paper's scales (§4): St = m_12 V / (6 pi mu a_12**2), lengths on its film
h12_0, speeds on V.  Then

* the film force of pair p on that scale is alpha_p f_p(h) v with alpha_p = (a_p / a_12)**2 (2.2);
* sphere i's inverse mass on the scale of m_12 is w_i = m_12 / M_i (0 for a wall), which is what
  the coupling of the pairs' speeds needs (:mod:`stokescradle.system.coupling`);
* the glass-transition group of pair p is Pg_p = Pg a_12 / a_p (6.4), (6.7), and the
  elastohydrodynamic coefficient c_e,p = c_e (a_p / a_12)**(3/5) (6.3): the same liquid and solid,
  a different curvature;
* a capillary bridge (§6.1) pulls pair p with 2 pi a_p sigma_p while its films overlap, which on
  that scale is (a_p / a_12) / Ca_p with Ca_p = 3 mu a_12 V / (sigma_p h12_0), the modified
  capillary number of §2 on the first pair's scales (one liquid: one Ca for every pair); the
  reduced radius a_p is the Derjaguin form DEM codes use for unequal spheres (R = 2 a_p);
* an isolated pair p closing at v has the Stokes number St (m_p / m_12) (a_12 / a_p)**2 v / V on its
  own scales of force and inertia (:func:`pair_St`), which is how the closed forms of §5.2 apply to
  it (with lengths on its own film).

For three equal spheres a_p = a_12, alpha = 1, w = 1/2 and everything is the paper's.
"""
from __future__ import annotations

import numpy as np


def reduced(x, y):
    """x y / (x + y), elementwise, with an infinite partner giving x (a wall)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = x * y / (x + y)
    return np.where(np.isinf(y), x, np.where(np.isinf(x), y, r))


def pairs(radii, masses):
    """Per pair (along the last axis, N - 1): alpha_p = (a_p / a_12)**2, the reduced radius and
    mass on sphere 1's scale; per sphere: w_i = m_12 / M_i (0 for a wall).  ``radii``, ``masses``:
    (..., N), relative to sphere 1."""
    R, M = np.asarray(radii, float), np.asarray(masses, float)
    a, m = reduced(R[..., :-1], R[..., 1:]), reduced(M[..., :-1], M[..., 1:])
    with np.errstate(divide="ignore"):
        w = np.where(np.isinf(M), 0.0, m[..., :1] / M)
    return dict(alpha=(a / a[..., :1]) ** 2, a=a, m=m, w=w)


def criteria(a, h_min, Pg, c_e):
    """Per pair: the roughness gap, 1/Pg_p and c_e,p (0 = off) from the first pair's groups, each
    nan where not given (``a``: (..., n) reduced radii; ``Pg``, ``c_e``: (...) or scalars)."""
    a = np.asarray(a, float)
    ratio = a / a[..., :1]
    Pg, c_e = np.asarray(Pg, float)[..., None], np.asarray(c_e, float)[..., None]
    h = np.nan_to_num(np.broadcast_to(np.asarray(h_min, float), a.shape), nan=0.0)
    inv_Pg = np.where(np.isnan(Pg), 0.0, ratio / np.where(np.isnan(Pg), 1.0, Pg))
    ce = np.where(np.isnan(c_e), 0.0, np.nan_to_num(c_e) * ratio ** 0.6)
    return dict(h_min=h, inv_Pg=inv_Pg, c_e=ce)


def pair_St(St, a, m, v=1.0):
    """The Stokes number of pair p on its own scales (module docstring), closing at speed v."""
    a, m = np.asarray(a, float), np.asarray(m, float)
    return St * (m / m[..., :1]) * (a[..., :1] / a) ** 2 * v


def capillary(a, Ca):
    """Per pair the bridge's pull (a_p / a_12) / Ca_p (module docstring), 0 where Ca = inf."""
    a, Ca = np.asarray(a, float), np.asarray(Ca, float)
    return np.where(np.isinf(Ca), 0.0, (a / a[..., :1]) / np.where(np.isinf(Ca), 1.0, Ca))


def rows(St, radii, masses, films, gaps, velocities, h_min, Pg, c_e, e_dry, glued, Ca):
    """The machine's per-pair and per-sphere rows (:mod:`stokescradle.layout`) of m chains of N
    spheres: per sphere (m, N) ``radii``, ``masses``, ``velocities``; per pair (m, N - 1)
    ``films``, ``gaps``, ``h_min`` (nan: off), ``e_dry``, ``glued``, ``Ca`` (inf: no bridge); per chain (m) ``St``, ``Pg``,
    ``c_e`` (nan: off).  Returns (per_pair, per_sphere) dicts keyed by the layout's names."""
    g = pairs(radii, masses)
    crit = criteria(g["a"], h_min, Pg, c_e)
    u = np.asarray(velocities, float)
    per_pair = dict(hf=films, h0=gaps, v0=u[:, :-1] - u[:, 1:], alpha=g["alpha"], e_dry=e_dry,
                    glued=np.asarray(glued, float), cap=capillary(g["a"], Ca), **crit)
    return per_pair, dict(w=g["w"])
