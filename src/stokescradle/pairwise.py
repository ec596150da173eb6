"""Closed forms of §5.2-5.3 for pairwise sequential collisions, vectorised over their arguments.

Dimensionless as in §4: lengths on h12_0, velocities on v1_0, time on h12_0 / v1_0.  ``hf23`` is
the combined film of the 2-3 pair (called h23^0 in §5.2, where it equals h23^f); for the 2-3
collision the pair's own units are used exactly as the paper does (St*, h_min* = h_min / hf23).

Misprints corrected here (each derived in docs/errata.md, and tested):
* (5.10): the second term of the denominator is S(h)/St, not S(h) St (#eq-5-10).
* (5.14b): St < 3 St_s / 2 (= 3 St_c for e_dry = 1), not 3 St_c / 2 (#eq-5-14b).
* (5.15): t23 = t_s + (d23 - t_s / 2) / v2_s (the printed form lacks a factor 1/2; #eq-5-15).
* (5.21): the denominator is (1 - v1_s / v2_s), as printed in (5.21) itself (#eq-5-21).
"""
from __future__ import annotations

import numpy as np
from scipy import integrate, optimize

from .system.lubrication import approach_integral, phi_scalar

_QUAD = dict(epsabs=0.0, epsrel=1e-12, limit=400)


def St_c(h_min):
    """Eq. (5.5): critical Stokes number for contact, S(h_min)."""
    return approach_integral(h_min)


def St_s(h_min, e_dry=1.0):
    """Eq. (5.9): critical Stokes number for separation, St_c (1 + e_dry) / e_dry."""
    return St_c(h_min) * (1.0 + np.asarray(e_dry, float)) / e_dry


def _scalar_tc(St, h_min):
    stc = float(St_c(h_min))
    if St <= stc:
        return np.inf
    integrand = lambda h: 1.0 / (1.0 + phi_scalar(h, 1.0) / St)        # S(h) = -Phi(h)
    return integrate.quad(integrand, h_min, 1.0, **_QUAD)[0]


def _scalar_rebound_time(St, h_min, e_dry):
    """Time from contact at h_min to separation at h = 1 (second term of (5.10))."""
    eps = e_dry * (1.0 - float(St_s(h_min, e_dry)) / St)
    if eps <= 0.0:
        return np.inf
    integrand = lambda h: 1.0 / (eps - phi_scalar(h, 1.0) / St)
    # Near St_s the integrand peaks in a layer of width (3 St eps)**(1/3) below h = 1, since
    # S(h) ~ (1 - h)**3 / 3 there: split the range so that quad resolves it.
    x = min(0.5 * (1.0 - h_min), (3.0 * St * eps) ** (1.0 / 3.0))
    pts = sorted({max(h_min, 1.0 - 10 * x), max(h_min, 1.0 - x), 1.0 - 0.1 * x} - {h_min})
    return integrate.quad(integrand, h_min, 1.0, points=pts, **_QUAD)[0]


def t_c(St, h_min):
    """Eq. (5.6): dimensionless time from film touch (t = 0) to contact at h_min; inf if St <= St_c."""
    return np.vectorize(_scalar_tc, otypes=[float])(St, h_min)


def t_s(St, h_min, e_dry=1.0):
    """Eq. (5.10) (corrected): time from film touch to separation at h = 1; inf if St <= St_s.

    Near St_s the rebound time grows like (St - St_s)**(-2/3), not 1/(St - St_s) as §5.2 states:
    S(h) vanishes like (1 - h)**3 / 3 at the film edge (tested in tests/test_pairwise.py).
    """
    rebound = np.vectorize(_scalar_rebound_time, otypes=[float])(St, h_min, e_dry)
    return t_c(St, h_min) + rebound


def e12(St, h_min, e_dry=1.0):
    """Eq. (5.11): e12 = e_dry (1 - St_s / St) for St > St_s, else 0 (agglomerated)."""
    St = np.asarray(St, float)
    return np.where(St > St_s(h_min, e_dry), e_dry * (1.0 - St_s(h_min, e_dry) / St), 0.0)


def sphere_velocities(St, h_min, e_dry=1.0):
    """Eq. (5.13a-c): (v1_s, v2_s, v3_s) after the isolated 1-2 pair separates (St > St_s)."""
    e = e12(St, h_min, e_dry)
    return (1.0 - e) / 2.0, (1.0 + e) / 2.0, np.zeros_like(e)


def catch_up_St(h_min, e_dry=1.0):
    """Eq. (5.14a) (with (5.14b) corrected): sphere 1 can catch the 2-3 pair for St below this.

    3 e_dry St_s / (3 e_dry - 1); infinite for e_dry <= 1/3 (sphere 1 always faster).
    """
    e_dry = np.asarray(e_dry, float)
    with np.errstate(divide="ignore"):
        return np.where(e_dry > 1.0 / 3.0, 3.0 * e_dry * St_s(h_min, e_dry) / (3.0 * e_dry - 1.0), np.inf)


def St_star(St, h_min, e_dry=1.0):
    """Eq. (5.17): Stokes number of the 2-3 collision, (St (1 + e) - e St_s) / 2 (St > St_s)."""
    return (np.asarray(St, float) * (1.0 + e_dry) - e_dry * St_s(h_min, e_dry)) / 2.0


def St_s_star(h_min, e_dry=1.0, hf23=1.0):
    """Eq. (5.16): critical St* for the 2-3 pair, with h_min* = h_min / hf23."""
    return St_s(np.asarray(h_min, float) / hf23, e_dry)


def e23(St, h_min, e_dry=1.0, hf23=1.0):
    """Eq. (5.20b): e23 of the isolated 2-3 collision after a pairwise 1-2 collision.

    Zero where either pair stays agglomerated; (5.20c) is the special case hf23 = 1.
    """
    St = np.asarray(St, float)
    sts, sts_star = St_s(h_min, e_dry), St_s_star(h_min, e_dry, hf23)
    st_star = St_star(St, h_min, e_dry)
    ok = (St > sts) & (st_star > sts_star)
    with np.errstate(divide="ignore", invalid="ignore"):
        val = e_dry * (1.0 - sts_star / st_star) * (1.0 + e_dry * (1.0 - sts / St)) / 2.0
    return np.where(ok, val, 0.0)


def window(h_min, e_dry):
    """Eq. (5.19): (St_lo, St_hi) of pairwise sequential collisions with equal films.

    St_lo = St_s (2 + e)/(1 + e) (Eq. 5.18, the 2-3 pair separates), St_hi = 3 e St_s / (3 e - 1)
    (sphere 1 no longer catches up).  Empty (lo >= hi) for e_dry = 1.
    """
    sts = St_s(h_min, e_dry)
    return sts * (2.0 + np.asarray(e_dry, float)) / (1.0 + e_dry), catch_up_St(h_min, e_dry)


def t_23(St, h_min, d23, e_dry=1.0):
    """Eq. (5.15) (corrected): time at which the 2-3 films touch after a pairwise 1-2 collision."""
    ts = t_s(St, h_min, e_dry)
    _, v2s, _ = sphere_velocities(St, h_min, e_dry)
    return ts + (np.asarray(d23, float) - ts / 2.0) / v2s


def branch_separated(St, h_min, e_dry=1.0):
    """Eq. (5.12b): d23 = t_s / 2, above which the 1-2 pair separates before the 2-3 films touch."""
    return t_s(St, h_min, e_dry) / 2.0


def branch_catch_up(St, h_min, e_dry=1.0, hf23=1.0):
    """Eq. (5.21): d23 below which sphere 1 catches the 2-3 pair before that pair separates.

    d23 = hf23 t_s* (r - 1/2) / (1 - r) + t_s / 2 with r = v1_s / v2_s, t_s* the duration (5.10)
    of the 2-3 collision in its own units (St*, h_min*).  NaN where the 2-3 pair does not separate,
    either pair stays agglomerated, or r <= 1/2 (no catch-up at any gap).
    """
    St = np.asarray(St, float)
    v1s, v2s, _ = sphere_velocities(St, h_min, e_dry)
    st_star = St_star(St, h_min, e_dry)
    ok = (St > St_s(h_min, e_dry)) & (st_star > St_s_star(h_min, e_dry, hf23))
    hm_star = np.asarray(h_min, float) / hf23
    ts_star = np.where(ok, t_s(np.where(ok, st_star, 1e300), hm_star, e_dry), np.nan)
    r = v1s / v2s
    ok &= r > 0.5           # otherwise sphere 1 never catches the 2-3 pair (5.14): no branch
    return np.where(ok, hf23 * ts_star * (r - 0.5) / (1.0 - r) + t_s(St, h_min, e_dry) / 2.0, np.nan)


# --- glass-transition criterion (§6.3-6.4, figure 16) -------------------------------------------

def glass_contact_gap(St, Pg):
    """Gap h_c at which an isolated approaching pair first meets v / h**2 = Pg, from Eq. (5.4).

    With v(h) = 1 - S(h)/St, contact is the largest h in (0, 1] with v(h) >= Pg h**2; NaN when
    the pair stalls (v = 0) first.  Scanned downwards on a geometric grid (ratio 0.95) so that
    the first crossing is bracketed, then refined by Brent's method.
    """
    def one(St, Pg):
        v = lambda h: 1.0 - float(approach_integral(h)) / St
        g = lambda h: v(h) - Pg * h * h
        if g(1.0) >= 0.0:  # contact as soon as the films touch
            return 1.0
        hi = 1.0
        while True:
            lo = 0.95 * hi
            if v(lo) <= 0.0:
                return np.nan
            if g(lo) >= 0.0:
                return optimize.brentq(g, lo, hi, xtol=1e-16, rtol=1e-15)
            hi = lo
    return np.vectorize(one, otypes=[float])(St, Pg)


def glass_e12(St, Pg, e_dry):
    """Two-sphere e12 under the glass-transition criterion (figure 16, solid lines).

    With v_b = Pg h_c**2 at contact, (5.7)-(5.8) give e12 = (1 + e_dry) v_b - 1 when positive.
    """
    hc = glass_contact_gap(St, Pg)
    vb = np.asarray(Pg, float) * hc * hc
    return np.maximum((1.0 + np.asarray(e_dry, float)) * vb - 1.0, 0.0)


def glass_St_s(Pg_ref, e_dry):
    """Critical St for separation when Pg = Pg_ref / St (Eq. 6.7): solve e12 = 0.

    At St_s, v_b = 1 / (1 + e) and h_c**2 = St / ((1 + e) Pg_ref), while (5.4) requires
    S(h_c) = St e / (1 + e).  Returns (St_s, h_c at St_s).
    """
    def one(Pg_ref, e):
        def g(St):
            hc = np.sqrt(St / ((1.0 + e) * Pg_ref))
            return float(approach_integral(hc)) - St * e / (1.0 + e)
        hi = (1.0 + e) * Pg_ref * (1 - 1e-12)  # h_c -> 1, S -> 0 < St e / (1 + e)
        lo = hi
        while g(lo) < 0.0:
            lo *= 0.5
        st = optimize.brentq(g, lo, min(hi, 2 * lo), xtol=1e-15, rtol=1e-15)
        return st, np.sqrt(st / ((1.0 + e) * Pg_ref))
    out = np.vectorize(one, otypes=[float, float])(Pg_ref, e_dry)
    return out
