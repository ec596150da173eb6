"""One pair in its film, the other out of it or glued shut: the exact 1-D phase of Eq. (5.3).

The moving pair m (speed v, gap h, film hf) then obeys S dv/dh = f(h), S = St for an isolated
pair and (4/3) St for a pair moving against the glued doublet of §6.4, so for any invariant
K = S v - Phi(h) taken at the phase start its speed is a function of its gap,

    S v(h) = K + Phi(h)                                           (5.3), (5.4), (5.8)

and everything the phase can do follows from that relation:

* closing (v > 0): v falls as the gap closes and vanishes at the stall gap h*, K + Phi(h*) = 0,
  which is reached only as t -> infinity.  Contact comes first if a criterion holds at some gap
  above h*: the roughness gap h_min if K + Phi(h_min) > 0; for a criterion v >= a h**n (glass
  transition a = Pg, n = 2, Eq. 6.7; elastohydrodynamic a = c_e**-2.5, n = 2.5, Eq. 6.3)
  g(h) = v(h) - a h**n is concave (Phi is, and -h**n), so the gap at which it first holds is the
  upper root of g, bracketed by g's maximum, or there is none.  The largest such gap is reached
  first.  The speed there is algebraic: (K + Phi(h_c)) / S, which is (5.7) for the first impact.
* opening (v < 0): the pair leaves its film with speed K / S if K < 0 (Eq. 5.11); otherwise it
  stalls at h* inside it.
* the time to reach a gap h is one quadrature, T(h) = S ∫ dx / |K + Phi(x)| from h0 to h
  (Eqs. 5.6, 5.10), taken in s = ln x (the integrand S x / |K + Phi| is then smooth, so that one
  Gauss-Kronrod panel usually suffices); near a stall gap its pole S / (f(h*) |s - ln h*|) is
  integrated analytically, so T is accurate however close to h* it is evaluated, and T(h*) = inf.
* the other pair o, outside its film: no force acts on its far sphere and the centre of mass of
  the moving pair moves uniformly, so v_o = c - v/2 with c = v_o + v/2 constant, and
  h_o(t) = h_o0 - c t - (h(t) - h0)/2.  o reaches its entry gap (its film edge, or h_min if that
  is larger) where F(h) = c T(h) - (h0 - h)/2 - D = 0 (D = the distance to that gap at the
  start).  Along the phase dF/dt = v_o is monotone (v is), so F is convex when the moving pair
  closes and concave when it opens: the first root is bracketed by the phase end or by the point
  where v = 2c, and found by a safeguarded Newton iteration on T.  A root closer to h* than the
  arithmetic resolves is at t = (D + (h0 - h*)/2) / c exactly (the drift of a stalled pair's
  neighbour, however long).

Zeros of a final speed (:mod:`stokescradle.machine`): where the phase ends in a stall and o's final
speed c is at most ``res`` in magnitude, it is zero (o does not return); where the moving pair would
leave its film at a speed |K|/S of at most ``res``, it is taken to stay, at rest at its film edge.
The speed so taken as zero is reported in ``zero``.
"""
import math
from collections import namedtuple

import numpy as np

from ..integrate.quadrature import quad_for
from ..integrate.roots import brentq_for
from ..jit import jit
from ..kinematics import (CONTACT, FINAL, LIMIT, SEPARATE, ST_QUADRATURE, ST_T_MAX, TOUCH, End,
                          Kin, f, film, gap, phi, speed)
from .record import MAX_SAMPLES, SAMPLE_DT, put_state

#: the moving pair: S v = K + Phi(h; hf) from h0; sigma = -1 closing, +1 opening; h_star the
#: stall gap ahead (-1 if there is none), f_star = f(h_star), s_star = ln h_star
Line = namedtuple("Line", "S K hf h0 sigma h_star f_star s_star")
EPS = 2.220446049250313e-16
TINY = 1e-300
#: relative accuracy of the quadratures (QUADPACK's floor is 50 eps = 1.1e-14) and of the gap at
#: an event found by root-finding (near a stall the time there carries round-off of ~1e-12)
QUAD_RTOL, XTOL = 1e-13, 1e-14


@jit
def _excess(L, x):
    """S v(x) = K + Phi(x)."""
    return L.K + phi(x, L.hf)


@jit
def _closed(args, x):
    """The closed forms whose roots the phase needs: (mode 0) S v(x) - a; (1) g(x) = v(x) - a x**n;
    (2) g'(x)."""
    L, mode, a, n = args
    if mode == 0.0:
        return L.K + phi(x, L.hf) - a
    if mode == 1.0:
        return (L.K + phi(x, L.hf)) / L.S - a * x ** n
    return f(x, L.hf) / L.S - a * n * x ** (n - 1.0)


@jit
def _rate(L, x):
    """|dt/dh| along the path: S / |K + Phi(x)|."""
    return L.S / abs(L.K + phi(x, L.hf))


@jit
def _log_rate(args, s):
    """|dt/ds| in s = ln h, S h / |K + Phi(h)|, in which the integrand is smooth where Phi's
    logarithm is not; ``regular``: less its pole at the stall gap, S / (f* |s - s*|)."""
    L, regular = args
    h = math.exp(s)
    r = L.S * h / abs(L.K + phi(h, L.hf))
    if regular != 0.0:
        r -= L.S / (L.f_star * abs(s - L.s_star))
    return r


_root, _quad = brentq_for(_closed), quad_for(_log_rate)


@jit
def _speed_root(L, level, a, b):
    """The gap in [a, b] at which S v = level."""
    return _root((L, 0.0, level, 0.0), a, b, TINY, 4 * EPS)


@jit
def line(P, S, K, hf, h0, v0):
    """The path of a pair starting at gap h0 with speed v0 (S v0 = K + Phi(h0)).  The stall gap
    is found where it matters: not for a closing pair that reaches the roughness gap (the only
    criterion) at 1/8 of its speed or more, where 1/v is smooth and the stall gap far."""
    sigma = -1.0 if v0 > 0.0 else 1.0
    L = Line(S, K, hf, h0, sigma, -1.0, 0.0, np.nan)
    if v0 == 0.0:
        h_star = h0
    elif v0 > 0.0:
        if (P.inv_Pg == 0.0 and P.c_e == 0.0 and P.h_min < h0
                and _excess(L, P.h_min) >= 0.125 * S * v0):
            return L
        # Phi(h) < ln(h / hf) + 2, so K + Phi < 0 at hf exp(-2 - K): a bracket in closed form
        lo = max(hf * math.exp(-2.0 - K), TINY)
        h_star = 0.0 if _excess(L, lo) > 0.0 else _speed_root(L, 0.0, lo, h0)
    elif K >= 0.0:
        h_star = _speed_root(L, 0.0, h0, hf)
    else:
        h_star = -1.0
    if h_star > 0.0:
        return Line(S, K, hf, h0, sigma, h_star, f(h_star, hf), math.log(h_star))
    return Line(S, K, hf, h0, sigma, h_star, 0.0, np.nan)


@jit
def _near(L, h):
    """Whether h is near enough to the stall gap for T to need its pole taken out."""
    return L.f_star > 0.0 and abs(h - L.h_star) < 0.25 * abs(L.h0 - L.h_star)


@jit
def _pole_noise(L, pole):
    """The absolute accuracy the regular part can have near the stall gap: there S v = K + Phi(h)
    is a difference of nearly equal terms, so the rate's relative round-off grows like
    eps K / (S v), and the two terms of the regular part are each as large as the pole's, whose
    integral ``pole`` is.  1e-11 of that scale is at most 1e-11 of the phase's time."""
    return 1e-11 * (L.S / L.f_star + abs(pole))


@jit
def _at_stall(L, h):
    return L.f_star > 0.0 and abs(h - L.h_star) < 1e-6 * abs(L.h0 - L.h_star)


@jit
def time_to(L, h):
    """T(h): the time to move along the path from h0 to h; inf at the stall gap, nan if the
    quadrature did not converge."""
    if h == L.h0:
        return 0.0
    if h == L.h_star:
        return np.inf
    if not _at_stall(L, h):
        return _time_quadrature(L, h)
    # Within 1e-6 of the stall gap the regular part is a difference of two huge terms: take it to
    # the cutoff hc at 1e-6, beyond it as its value there times the length left (an error of
    # second order, 1e-12 of the phase); the pole's part stays analytic.
    hc = L.h_star + math.copysign(1e-6 * abs(L.h0 - L.h_star), h - L.h_star)
    sc, s = math.log(hc), math.log(h)
    regular = abs(s - sc) * _log_rate((L, 1.0), sc)
    return (_time_quadrature(L, hc) + regular
            + L.S * math.log(abs(sc - L.s_star) / abs(s - L.s_star)) / L.f_star)


@jit
def _time_quadrature(L, h):
    """T(h) by one quadrature in ln h, its pole at the stall gap taken out when h is near it."""
    s0, s = math.log(L.h0), math.log(h)
    a, b = (s, s0) if s < s0 else (s0, s)
    if _near(L, h):
        pole = L.S * math.log(abs(s0 - L.s_star) / abs(s - L.s_star)) / L.f_star
        val, err, ok = _quad((L, 1.0), a, b, QUAD_RTOL, _pole_noise(L, pole))
        val += pole
    else:
        val, err, ok = _quad((L, 0.0), a, b, QUAD_RTOL, 0.0)
    return val if ok else np.nan


@jit
def _increment(L, a, b):
    """T(b) - T(a) for a, b on the path: one short quadrature in ln h (signed: T grows along the
    path, whose direction in h and in ln h is sigma), the pole's part analytic near the stall gap."""
    near_a, near_b = _near(L, a), _near(L, b)
    if near_a != near_b or _at_stall(L, a) or _at_stall(L, b):
        # across the switch of integrands, or from within 1e-6 of the stall gap, where the
        # regular part is a difference of two huge terms: T from h0 at each end
        return time_to(L, b) - time_to(L, a)
    if near_a:
        pole = L.S * math.log(abs(math.log(a) - L.s_star) / abs(math.log(b) - L.s_star)) / L.f_star
        inc, err, ok = _quad((L, 1.0), math.log(a), math.log(b), QUAD_RTOL, _pole_noise(L, pole))
        return L.sigma * inc + pole
    inc, err, ok = _quad((L, 0.0), math.log(a), math.log(b), QUAD_RTOL, 0.0)
    return L.sigma * inc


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
    if P.h_min > 0.0 and _excess(L, P.h_min) > 0.0:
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
def _solve(L, alpha, beta, gamma, ha, Ta, hb, Tb):
    """(h, T(h)) with alpha T(h) + beta (h0 - h) = gamma, the root bracketed by [ha, hb] whose
    times are known: Newton on T (in ln|h - h*| near the stall gap, where T is nearly linear in
    it), kept inside the bracket by bisection, each new time from the nearest known one (one
    short quadrature)."""
    Fa = alpha * Ta + beta * (L.h0 - ha) - gamma
    Fb = alpha * Tb + beta * (L.h0 - hb) - gamma
    if Fa == 0.0:
        return ha, Ta
    if Fb == 0.0:
        return hb, Tb
    x, Tx, Fx = (ha, Ta, Fa) if abs(Fa) < abs(Fb) else (hb, Tb, Fb)
    for _ in range(200):
        dF = alpha * L.sigma * _rate(L, x) - beta
        if _near(L, x):         # near the stall gap T is nearly linear in ln|h - h*|: Newton there
            d = x - L.h_star
            xn = L.h_star + d * math.exp(-Fx / (dF * d)) if dF != 0.0 else np.nan
        else:
            xn = x - Fx / dF if dF != 0.0 else np.nan
        if not (min(ha, hb) < xn < max(ha, hb)):
            xn = 0.5 * (ha + hb)
        base, Tbase = x, Tx
        if abs(ha - xn) < abs(base - xn):
            base, Tbase = ha, Ta
        if abs(hb - xn) < abs(base - xn):
            base, Tbase = hb, Tb
        Tn = Tbase + _increment(L, base, xn)
        Fn = alpha * Tn + beta * (L.h0 - xn) - gamma
        if (Fn < 0.0) == (Fa < 0.0):
            ha, Ta, Fa = xn, Tn, Fn
        else:
            hb, Tb, Fb = xn, Tn, Fn
        done = Fn == 0.0 or abs(xn - x) <= XTOL * abs(xn) or abs(hb - ha) <= XTOL * abs(xn)
        x, Tx, Fx = xn, Tn, Fn
        if done:
            break
    return x, Tx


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
    return _solve(L, 1.0, 0.0, tau, L.h0, 0.0, h_end, T_end)[0]


@jit
def _entry(L, v0, c, D, kind, h_end, T_end):
    """(h, T) at which the other pair reaches its entry gap, or (nan, inf) if it does not during
    the phase; F(h) = c T(h) - (h0 - h)/2 - D, F(h0) = -D (see the module docstring)."""
    none = (np.nan, np.inf)
    vo0 = c - 0.5 * v0                     # the other pair's speed at the start
    if D <= 0.0 and vo0 > 0.0:
        return L.h0, 0.0
    stall = kind == FINAL
    lo = L.h_star if stall else h_end      # the far end of the path
    start, T_start = L.h0, 0.0
    if L.sigma > 0.0:                      # opening: F concave (F' = v_o = c - v/2 falls)
        if vo0 <= 0.0:
            return none
        if c - 0.5 * (0.0 if stall else L.K / L.S) < 0.0:     # F's maximum lies within the phase
            hm = _speed_root(L, 2.0 * c * L.S, L.h0, lo)
            Tm = time_to(L, hm)
            if c * Tm - 0.5 * (L.h0 - hm) - D <= 0.0:
                return none
            return _solve(L, c, -0.5, D, L.h0, 0.0, hm, Tm)
        if stall and c == 0.0:             # F tends to (h* - h0)/2 - D
            if 0.5 * (L.h_star - L.h0) <= D:
                return none
            return L.h0 + 2.0 * D, time_to(L, L.h0 + 2.0 * D)
    else:                                  # closing: F convex (F' = v_o rises, towards c)
        if stall and c <= 0.0:
            return none
        if vo0 <= 0.0:                     # F falls first: its minimum, where v = 2c, starts the bracket
            if not stall and _excess(L, h_end) >= 2.0 * c * L.S:
                return none
            start = _speed_root(L, 2.0 * c * L.S, lo, L.h0)
            T_start = time_to(L, start)
    if stall:                              # F -> +inf at the stall gap
        b = _near_stall(L)
        Tb = time_to(L, b)
        if c * Tb - 0.5 * (L.h0 - b) - D <= 0.0:    # beyond the resolution of h: at rest
            return L.h_star, (D + 0.5 * (L.h0 - L.h_star)) / c
        return _solve(L, c, -0.5, D, start, T_start, b, Tb)
    if c * T_end - 0.5 * (L.h0 - h_end) - D <= 0.0:
        return none
    return _solve(L, c, -0.5, D, start, T_start, h_end, T_end)


@jit
def _place(kin, m, t, hm, vm, ho, vo):
    if m == 0:
        return Kin(t, hm, ho, vm, vo, kin.in0, kin.in1, kin.glued)
    return Kin(t, ho, hm, vo, vm, kin.in0, kin.in1, kin.glued)


@jit
def _moving(P, kin):
    """(m, S, Line) of the 1-D phase at ``kin``: the moving pair, its inertia and its path."""
    glued = kin.glued >= 0
    m = 1 - kin.glued if glued else (0 if kin.in0 else 1)
    S = (4.0 / 3.0 if glued else 1.0) * P.St
    hf, h0, v0 = film(P, m), gap(kin, m), speed(kin, m)
    return m, S, line(P, S, S * v0 - phi(h0, hf), hf, h0, v0)


@jit
def sealed(P, kin):
    """Whether the moving pair of a 1-D phase is certain to stall (no contact or exit ahead)."""
    return fate(P, _moving(P, kin)[2])[0] == FINAL


@jit
def pair_phase(P, kin, lim, tr, n_tr):
    """The exact phase of the moving pair (the one in its film; with a glued pair, the other).

    Returns (End, n_tr).  With ``lim.certify``, a phase with no event ever (a stall, the other pair
    never returning) ends at once as FINAL with the limit state (moving pair at rest at h*, the
    other at its final speed); otherwise it runs to ``t_stop`` (a LIMIT)."""
    glued = kin.glued >= 0
    m, S, L = _moving(P, kin)
    o, h0, v0 = 1 - m, L.h0, speed(kin, m)
    kind, h_end = fate(P, L)
    pair, zero = m, 0.0
    if kind == SEPARATE and -L.K / S <= lim.res:    # it would leave at a speed of zero: it stays
        kind, h_end, zero = FINAL, L.hf, -L.K / S
        L = Line(L.S, L.K, L.hf, L.h0, L.sigma, L.hf, 0.0, 0.0)
    T_end = np.inf if kind == FINAL else time_to(L, h_end)
    ho0, vo0 = gap(kin, o), speed(kin, o)
    c = 0.0 if glued else vo0 + 0.5 * v0          # the other pair's speed is c - v/2
    if kind == FINAL and c != 0.0 and abs(c) <= lim.res:
        c, zero = 0.0, max(zero, abs(c))
    entry_gap = max(film(P, o), P.h_min)
    if not glued:
        hr, Tr = _entry(L, v0, c, ho0 - entry_gap, kind, h_end, T_end)
        if np.isfinite(Tr) and Tr <= T_end:
            kind, pair, h_end, T_end = (CONTACT if P.h_min > film(P, o) else TOUCH), o, hr, Tr
            if zero > 0.0:          # the pair did not stay after all: its speed is its own
                L, zero = line(P, S, S * v0 - phi(h0, film(P, m)), film(P, m), h0, v0), 0.0
    if not np.isfinite(T_end) and kind != FINAL:
        return End(kin, LIMIT, ST_QUADRATURE, 0.0), n_tr
    if kind == FINAL and lim.certify:
        lim = _place(kin, m, kin.t, L.h_star, 0.0, ho0, c)
        return End(lim, FINAL, m, zero), n_tr
    if kin.t + T_end > lim.t_stop:
        tau = lim.t_stop - kin.t
        h_end, T_end = at_time(L, tau, h_end, T_end), tau
        kind, pair = LIMIT, ST_T_MAX
    if lim.record:
        n_tr = _samples(P, L, kin, m, c, glued, T_end, h_end, tr, n_tr)
    vm = _excess(L, h_end) / S
    ho = ho0 if glued else (entry_gap if pair == o and kind != LIMIT else ho0 - c * T_end - 0.5 * (h_end - h0))
    end = _place(kin, m, kin.t + T_end, h_end, vm, ho, 0.0 if glued else c - 0.5 * vm)
    return End(end, kind, pair, zero), n_tr


@jit
def _samples(P, L, kin, m, c, glued, T_end, h_end, tr, n_tr):
    """States at equal times along the phase, its start included and its end excluded."""
    n = max(1, min(MAX_SAMPLES, int(math.ceil(T_end / SAMPLE_DT))))
    h_prev, T_prev = L.h0, 0.0
    ho0 = gap(kin, 1 - m)
    for j in range(n):
        tau = T_end * j / n
        if j > 0 and h_end != L.h0:
            h_prev = _solve(L, 1.0, 0.0, tau, h_prev, T_prev, h_end, T_end)[0]
            T_prev = tau
        vm = _excess(L, h_prev) / L.S
        ho = ho0 if glued else ho0 - c * tau - 0.5 * (h_prev - L.h0)
        s = _place(kin, m, kin.t + tau, h_prev, vm, ho, 0.0 if glued else c - 0.5 * vm)
        n_tr = put_state(tr, n_tr, s.t, s.h0, s.h1, s.v0, s.v1)
    return n_tr
