"""The path of one pair alone in its film: the exact 1-D relation (5.3) and one quadrature.

The pair (speed v, gap h, film hf) obeys S dv/dh = f(h), S its inertia on the scale of its own
film force (St for a pair of the paper's equal spheres; (4/3) St against the glued doublet of §6.4;
St / ((W_L + W_R) alpha) in general, :mod:`stokescradle.system.coupling`), so for the invariant
K = S v - Phi(h) taken at the start its speed is a function of its gap,

    S v(h) = K + Phi(h)                                           (5.3), (5.4), (5.8)

and everything the path can do follows from that relation:

* closing (v > 0): v falls as the gap closes and vanishes at the stall gap h*, K + Phi(h*) = 0,
  which is reached only as t -> infinity.  Contact comes first if a criterion (``Crit``: h_min,
  1/Pg, c_e of this pair) holds at some gap above h*: the roughness gap h_min if K + Phi(h_min) > 0;
  for a criterion v >= a h**n (glass transition a = Pg, n = 2, Eq. 6.7; elastohydrodynamic
  a = c_e**-2.5, n = 2.5, Eq. 6.3) g(h) = v(h) - a h**n is concave (Phi is, and -h**n), so the gap
  at which it first holds is the upper root of g, bracketed by g's maximum, or there is none.  The
  largest such gap is reached first.  The speed there is algebraic: (K + Phi(h_c)) / S, which is
  (5.7) for the first impact.
* opening (v < 0): the pair leaves its film with speed K / S if K < 0 (Eq. 5.11); otherwise it
  stalls at h* inside it.
* the time to reach a gap h is one quadrature, T(h) = S ∫ dx / |K + Phi(x)| from h0 to h
  (Eqs. 5.6, 5.10), taken in s = ln x (the integrand S x / |K + Phi| is then smooth, so that one
  Gauss-Kronrod panel usually suffices) except in a *zone* around the path's singular point p*:
  a stall gap h* (K + Phi has a simple root there, T(h*) = inf), or, for a pair that leaves its
  film slowly, the point hf + x0 beyond its edge (x0 = hf (3|K|)**(1/3): near the edge
  K + Phi ~ K - ((hf - h) / hf)**3 / 3, a peak of width x0).  In the zone the variable is
  xi = ln|h - p*|: the integrand S |h - p*| / |K + Phi(h)| is smooth there, whether p* is a pole
  near the contact gap or a cubic near the film edge, and K + Phi is evaluated without
  cancellation (Phi(h) - Phi(h*) by its series near the edge, where the closed form loses
  eps / u**2 of its accuracy, u = h / hf - 1).  Event times are roots in that variable too, so
  T is accurate however close to h* or to the edge it is evaluated: within the arithmetic's
  resolution of the gap, the time is still exact.
* a neighbour pair out of its film (:mod:`stokescradle.phases.pair`) has speed c - lam v, c
  constant, and reaches its entry gap where F(h) = c T(h) - lam (h0 - h) - D = 0 (D = the distance
  to that gap at the start).  Along the path dF/dt is the neighbour's speed, monotone (v is), so F
  is convex when the pair closes and concave when it opens: the first root is bracketed by the
  path's end or by the point where v = c / lam, and found by a safeguarded Newton iteration on T
  (:func:`entry`).  A root closer to h* than the arithmetic resolves is at
  t = (D + lam (h0 - h*)) / c exactly (the drift of a stalled pair's neighbour, however long).
"""
import math
from collections import namedtuple

import numpy as np

from ..integrate.quadrature import quad_for
from ..integrate.roots import brentq_for
from ..jit import jit
from ..state import CONTACT, FINAL, SEPARATE
from ..system.forces import f_jit as f
from ..system.forces import phi_jit as phi
from ..system.forces import phi_step_jit as phi_step

#: the path: S v = K + Phi(h; hf) from h0 (where S v = Sv0); sigma = -1 closing, +1 opening;
#: h_star the stall gap ahead (-1 if there is none).  Its zone (module docstring): singular point ``pz`` (nan: none),
#: ``off`` = pz - hf exactly, h = pz + zsgn e**xi inside, the zone's far end at xi = ``xi_zone``
#: (gap ``h_zone``); ``stall``: pz is a stall (K + Phi = Phi(h) - Phi(h*) there: the root's
#: residual, below the resolution of h, is dropped, so the pole is exactly at h*) or the virtual
#: root beyond the edge of a slow exit (K + Phi(h) direct)
Line = namedtuple("Line", "S K hf h0 sigma h_star pz off zsgn h_zone xi_zone stall Sv0")
#: the pair's rebound criteria (0 = off): roughness gap, 1/Pg, c_e (:mod:`stokescradle.system.contact`)
Crit = namedtuple("Crit", "h_min inv_Pg c_e")
EPS = 2.220446049250313e-16
TINY = 1e-300
#: relative accuracy of the quadratures (QUADPACK's floor is 50 eps = 1.1e-14) and of the gap at
#: an event found by root-finding, and of the zone's log-distance xi
QUAD_RTOL, XTOL, XI_TOL = 1e-13, 1e-14, 4e-16
#: the zone is the last quarter of the way to the singular point
ZONE = 0.25


@jit
def excess(L, x):
    """S v(x) = K + Phi(x), as S v0 + (Phi(x) - Phi(h0)): near the start, where the pair has moved
    little (a contact gap just ahead), K + Phi would be a difference of two nearly equal terms."""
    return L.Sv0 + phi_step(L.h0, x - L.h0, L.hf)


@jit
def _zone_excess(L, d):
    """K + Phi at h = pz + d in the zone."""
    if L.stall:
        return phi_step(L.pz, d, L.hf)
    return L.K + phi(L.pz + d, L.hf)


@jit
def _closed(args, x):
    """The closed forms whose roots the phase needs: (mode 0) S v(x) - a; (1) g(x) = v(x) - a x**n;
    (2) g'(x)."""
    L, mode, a, n = args
    if mode == 0.0:
        return excess(L, x) - a
    if mode == 1.0:
        return excess(L, x) / L.S - a * x ** n
    return f(x, L.hf) / L.S - a * n * x ** (n - 1.0)


@jit
def _log_rate(L, s):
    """|dt/ds| in s = ln h: S h / |K + Phi(h)|."""
    h = math.exp(s)
    return L.S * h / abs(excess(L, h))


@jit
def _zone_rate(L, xi):
    """|dt/dxi| in the zone: S e**xi / |K + Phi(pz + zsgn e**xi)|."""
    d = math.exp(xi)
    return L.S * d / abs(_zone_excess(L, L.zsgn * d))


_root, _quad, _zquad = brentq_for(_closed), quad_for(_log_rate), quad_for(_zone_rate)


@jit
def _speed_root(L, level, a, b):
    """The gap in [a, b] at which S v = level."""
    return _root((L, 0.0, level, 0.0), a, b, TINY, 4 * EPS)


@jit
def _with_zone(L, pz, off, zsgn, width, stall):
    xi = math.log(width)
    return Line(L.S, L.K, L.hf, L.h0, L.sigma, L.h_star, pz, off, zsgn, pz + zsgn * width, xi, stall, L.Sv0)


@jit
def line(P, S, K, hf, h0, v0):
    """The path of a pair (criteria ``P``, a :data:`Crit`) starting at gap h0 with speed v0
    (S v0 = K + Phi(h0)), with its zone (module docstring).  The stall gap is found where it
    matters: not for a closing pair that reaches the roughness gap (the only criterion) at 1/8 of
    its speed or more, where 1/v is smooth and the stall gap far."""
    sigma = -1.0 if v0 > 0.0 else 1.0
    L = Line(S, K, hf, h0, sigma, -1.0, np.nan, np.nan, 0.0, np.nan, np.nan, False, S * v0)
    if v0 == 0.0:
        return Line(S, K, hf, h0, sigma, h0, np.nan, np.nan, 0.0, np.nan, np.nan, False, 0.0)
    if v0 > 0.0:
        if (P.inv_Pg == 0.0 and P.c_e == 0.0 and P.h_min < h0
                and excess(L, P.h_min) >= 0.125 * S * v0):
            return L
        # Phi(h) < ln(h / hf) + 2, so K + Phi < 0 at hf exp(-2 - K): a bracket in closed form
        lo = max(hf * math.exp(-2.0 - K), TINY)
        h_star = 0.0 if excess(L, lo) > 0.0 else _speed_root(L, 0.0, lo, h0)
    elif K >= 0.0:
        h_star = _speed_root(L, 0.0, h0, hf)
    else:
        x0 = hf * (3.0 * -K) ** (1.0 / 3.0)          # a slow exit: its peak near the edge
        width = ZONE * (hf - h0)
        if x0 >= width:
            return L
        return _with_zone(L, hf + x0, x0, -1.0, x0 + width, np.bool_(False))
    L = Line(S, K, hf, h0, sigma, h_star, np.nan, np.nan, 0.0, np.nan, np.nan, False, S * v0)
    if not h_star > 0.0 or h_star == h0:
        return L
    return _with_zone(L, h_star, h_star - hf, -sigma, ZONE * abs(h0 - h_star), np.bool_(True))


@jit
def stay_at_edge(L):
    """The path of an opening pair taken to stay at its film edge (its exit speed zero by the rule
    of :mod:`stokescradle.machine`): K = 0, a stall at the edge, approached as T ~ 1/(hf - h)**2."""
    M = Line(L.S, 0.0, L.hf, L.h0, 1.0, L.hf, np.nan, np.nan, 0.0, np.nan, np.nan, False, phi(L.h0, L.hf))
    return _with_zone(M, L.hf, 0.0, -1.0, ZONE * (L.hf - L.h0), np.bool_(True))


@jit
def _in_zone(L, h):
    return L.pz == L.pz and abs(h - L.pz) < abs(L.h_zone - L.pz)


@jit
def _xi(L, h):
    return math.log(abs(h - L.pz))


@jit
def _regular(L, a, b):
    """T(b) - T(a) for a, b on the path outside the zone: one quadrature in ln h (signed: T grows
    along the path, whose direction in h and in ln h is sigma); nan if it did not converge."""
    if a == b:
        return 0.0
    val, err, ok = _quad(L, math.log(a), math.log(b), QUAD_RTOL, 0.0)
    return L.sigma * val if ok else np.nan


@jit
def _zonal(L, xa, xb):
    """T(xb) - T(xa) for zone coordinates xa, xb (T grows as xi falls); nan if not converged."""
    if xa == xb:
        return 0.0
    val, err, ok = _zquad(L, xb, xa, QUAD_RTOL, 0.0)
    return val if ok else np.nan


@jit
def time_xi(L, xi):
    """T at the zone coordinate xi (T(h_zone) by one regular quadrature, then the zone's)."""
    return _regular(L, L.h0, L.h_zone) + _zonal(L, L.xi_zone, xi)


@jit
def time_to(L, h):
    """T(h): the time to move along the path from h0 to h; inf at the stall gap, nan if a
    quadrature did not converge."""
    if h == L.h0:
        return 0.0
    if h == L.h_star:
        return np.inf
    if _in_zone(L, h):
        return time_xi(L, _xi(L, h))
    return _regular(L, L.h0, h)


@jit
def _power_gap(L, a, n):
    """The largest gap in (h*, h0] at which v >= a h**n (g concave, see above), or -1."""
    g, dg = (L, 1.0, a, n), (L, 2.0, a, n)
    lo, hi = max(L.h_star, TINY), L.h0
    if _closed(g, hi) >= 0.0:
        return hi
    if _closed(dg, hi) >= 0.0 or _closed(dg, lo) <= 0.0:
        return -1.0
    m = _root(dg, lo, hi, TINY, 4 * EPS)
    if _closed(g, m) < 0.0:
        return -1.0
    return _root(g, m, hi, TINY, 4 * EPS)


@jit
def contact_gap(P, L):
    """The gap of the first contact of a closing pair, or -1 if it stalls first."""
    best = -1.0
    # a stall gap found at or above h_min means the pair arrives there at zero speed within
    # round-off (excess ~ eps): it stalls, whichever sign the excess has, so that the time to the
    # end never crosses the pole at h*
    if P.h_min > 0.0 and excess(L, P.h_min) > 0.0 and L.h_star < P.h_min:
        best = min(P.h_min, L.h0)
    if P.inv_Pg > 0.0:
        best = max(best, _power_gap(L, 1.0 / P.inv_Pg, 2.0))
    if P.c_e > 0.0:
        best = max(best, _power_gap(L, P.c_e ** -2.5, 2.5))
    return best


@jit
def fate(P, L):
    """(kind, gap) of the path's end: CONTACT, SEPARATE at the film edge, or FINAL (a stall at h*)."""
    if L.sigma < 0.0:
        hc = contact_gap(P, L)
        if hc > 0.0:
            return CONTACT, hc
        return FINAL, L.h_star
    if L.h_star < 0.0:
        return SEPARATE, L.hf
    return FINAL, L.h_star


@jit
def _residual(L, alpha, beta, gamma, h, T):
    return alpha * T + beta * (L.h0 - h) - gamma


@jit
def _newton(L, alpha, beta, gamma, a, Ta, Fa, b, Tb, Fb, zone):
    """The root of :func:`solve` in the bracket [a, b] with known times: Newton on T, kept inside
    the bracket by bisection, each new time from the nearest known point (one short quadrature).
    Outside the zone the coordinate is h; in it (``zone``) it is xi, where T is smooth however
    near p* and T is exact even where h rounds.  Returns (coordinate, T)."""
    x, Tx, Fx = (a, Ta, Fa) if abs(Fa) < abs(Fb) else (b, Tb, Fb)
    for _ in range(200):
        if zone:
            dF = -alpha * _zone_rate(L, x) - beta * L.zsgn * math.exp(x)
        else:
            dF = alpha * L.sigma * L.S / abs(excess(L, x)) - beta
        xn = x - Fx / dF if dF != 0.0 else np.nan
        if not (min(a, b) < xn < max(a, b)):
            xn = 0.5 * (a + b)
        base, Tbase = x, Tx
        if abs(a - xn) < abs(base - xn):
            base, Tbase = a, Ta
        if abs(b - xn) < abs(base - xn):
            base, Tbase = b, Tb
        Tn = Tbase + (_zonal(L, base, xn) if zone else _regular(L, base, xn))
        Fn = _residual(L, alpha, beta, gamma, L.pz + L.zsgn * math.exp(xn) if zone else xn, Tn)
        if (Fn < 0.0) == (Fa < 0.0):
            a, Ta, Fa = xn, Tn, Fn
        else:
            b, Tb, Fb = xn, Tn, Fn
        tol = XI_TOL * max(1.0, abs(xn)) if zone else XTOL * abs(xn)
        done = Fn == 0.0 or abs(xn - x) <= tol or abs(b - a) <= tol
        x, Tx, Fx = xn, Tn, Fn
        if done or Fn != Fn:
            break
    return x, Tx


@jit
def _in_zone_root(L, alpha, beta, gamma, xa, Ta, Fa, xb, Tb, Fb):
    """(h, T) of the root in the zone, found in xi."""
    x, T = _newton(L, alpha, beta, gamma, xa, Ta, Fa, xb, Tb, Fb, np.bool_(True))
    return L.pz + L.zsgn * math.exp(x), T


@jit
def solve(L, alpha, beta, gamma, ha, Ta, hb, Tb):
    """(h, T(h)) with alpha T(h) + beta (h0 - h) = gamma, the root bracketed by [ha, hb] whose
    times are known; a bracket across the zone's boundary is cut there first, a root in the zone
    is found in its coordinate xi (module docstring)."""
    Fa = _residual(L, alpha, beta, gamma, ha, Ta)
    Fb = _residual(L, alpha, beta, gamma, hb, Tb)
    if Fa == 0.0:
        return ha, Ta
    if Fb == 0.0:
        return hb, Tb
    za, zb = _in_zone(L, ha), _in_zone(L, hb)
    if za != zb:
        hz = L.h_zone
        Tz = (Ta + _regular(L, ha, hz)) if zb else (Tb + _regular(L, hb, hz))
        Fz = _residual(L, alpha, beta, gamma, hz, Tz)
        if Fz == 0.0:
            return hz, Tz
        if (Fz < 0.0) == (Fa < 0.0):
            ha, Ta, Fa, za = hz, Tz, Fz, False
        else:
            hb, Tb, Fb, zb = hz, Tz, Fz, False
        if za or zb:
            xa = _xi(L, ha) if za else L.xi_zone
            xb = _xi(L, hb) if zb else L.xi_zone
            return _in_zone_root(L, alpha, beta, gamma, xa, Ta, Fa, xb, Tb, Fb)
        return _newton(L, alpha, beta, gamma, ha, Ta, Fa, hb, Tb, Fb, np.bool_(False))
    if za:
        return _in_zone_root(L, alpha, beta, gamma, _xi(L, ha), Ta, Fa, _xi(L, hb), Tb, Fb)
    return _newton(L, alpha, beta, gamma, ha, Ta, Fa, hb, Tb, Fb, np.bool_(False))


@jit
def _near_stall(L):
    """A gap on the path as close to the stall gap as the arithmetic resolves."""
    return L.h_star - L.sigma * 8.0 * EPS * max(L.h_star, TINY)


@jit
def at_time(L, tau, h_end, T_end):
    """The gap reached after a time tau <= T_end along the path."""
    if L.h_star == L.h0:                    # at rest from the start
        return L.h0
    if not np.isfinite(T_end):
        b = _near_stall(L)
        Tb = time_to(L, b)
        if tau >= Tb:
            return L.h_star
        h_end, T_end = b, Tb
    return solve(L, 1.0, 0.0, tau, L.h0, 0.0, h_end, T_end)[0]


@jit
def entry(L, v0, vo0, c, lam, D, kind, h_end, T_end):
    """(h, T) at which a neighbour pair (speed c - lam v, ``vo0`` at the start) reaches its entry
    gap, or (nan, inf) if it does not before the path's end (``kind``, ``h_end``, ``T_end``: a stall
    if kind is FINAL); F(h) = c T(h) - lam (h0 - h) - D, F(h0) = -D (see the module docstring)."""
    none = (np.nan, np.inf)
    if D <= 0.0 and vo0 > 0.0:
        return L.h0, 0.0
    stall = kind == FINAL
    if lam == 0.0:                         # a neighbour that does not feel the pair: uniform
        if c <= 0.0 or D / c > T_end:
            return none
        return at_time(L, D / c, h_end, T_end), D / c
    lo = L.h_star if stall else h_end      # the far end of the path
    start, T_start = L.h0, 0.0
    if L.sigma > 0.0:                      # opening: F concave (F' = v_o = c - lam v falls)
        if vo0 <= 0.0:
            return none
        if c - lam * (0.0 if stall else L.K / L.S) < 0.0:     # F's maximum lies within the path
            hm = _speed_root(L, c * L.S / lam, L.h0, lo)
            Tm = time_to(L, hm)
            if c * Tm - lam * (L.h0 - hm) - D <= 0.0:
                return none
            return solve(L, c, -lam, D, L.h0, 0.0, hm, Tm)
        if stall and c == 0.0:             # F tends to lam (h* - h0) - D
            if lam * (L.h_star - L.h0) <= D:
                return none
            return L.h0 + D / lam, time_to(L, L.h0 + D / lam)
    else:                                  # closing: F convex (F' = v_o rises, towards c)
        if stall and c <= 0.0:
            return none
        if vo0 <= 0.0:                     # F falls first: its minimum, where v = c / lam, starts the bracket
            if not stall and excess(L, h_end) >= c * L.S / lam:
                return none
            start = _speed_root(L, c * L.S / lam, lo, L.h0)
            T_start = time_to(L, start)
    if stall:                              # F -> +inf at the stall gap
        b = _near_stall(L)
        Tb = time_to(L, b)
        if c * Tb - lam * (L.h0 - b) - D <= 0.0:    # beyond the resolution of h: at rest
            return L.h_star, (D + lam * (L.h0 - L.h_star)) / c
        return solve(L, c, -lam, D, start, T_start, b, Tb)
    if c * T_end - lam * (L.h0 - h_end) - D <= 0.0:
        return none
    return solve(L, c, -lam, D, start, T_start, h_end, T_end)


