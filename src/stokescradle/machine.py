"""The event-driven machine, compiled: Dormand-Prince 5(4), exact events, hard contacts, certificate.

One trajectory is one call of :func:`run_one` (numba, ``nopython``); :func:`run_batch` loops it
over many.  The model is that of :mod:`stokescradle.outcome` (whose docstring states it): phases
of (2.4), (4.1) between hard contacts, the chain of (4.3) at a contact, resting contact below
``v_rest``, the drift fast-forward and the end-of-run certificate.  The same compiled
:func:`verdict`, :func:`drift` and :func:`chain` serve the driver of scipy's steppers in
:mod:`stokescradle.outcome`, so the physics exists once.

Integrator.  The tableau, error norm and step control of scipy.integrate.RK45 (Dormand & Prince
1980, quartic continuous extension of Shampine 1986).  Every accepted step samples the enabled
event functions at ``N_SAMPLES`` points of its dense output, brackets the first crossing and
refines it with Brent's method (scipy's ``brentq``, ported) to ``XTOL`` of the step; an event at
zero at the start of a phase takes its sign from the direction of the flow, and fires at once if
that is its crossing direction.  Steps whose right-hand side is not finite (a gap through zero)
are rejected and shortened.

Why compiled: the machine is a scalar loop of a few hundred floating-point operations per step,
with branches that differ from trajectory to trajectory.  Vectorised over trajectories in numpy it
cost about 5 us per trajectory-step in array overhead; compiled, a step costs about 0.25 us and a
whole figure-14 trajectory about 45 us at rtol 1e-8 (``benchmarks/bench_maps.py``).  State,
parameters and settings are passed as tuples, not arrays: a numba array argument costs two atomic
reference-count operations per call, which in the inner loop tripled the run time.

Parameter vector ``P`` (one per trajectory): St, e_dry, hf23, h_min, 1/Pg, c_e (0 = criterion
off).  Settings vector ``S``: rtol, atol, v_rest, v_zero, t_max, max_events, max_steps, t_out
(nan = none), max_step, first_step (nan = scipy's automatic choice).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .lubrication import f_scalar, phi_scalar

ST, E_DRY, HF23, H_MIN, INV_PG, C_E = range(6)
RTOL, ATOL, V_REST, V_ZERO, T_MAX, MAX_EVENTS, MAX_STEPS, T_OUT, MAX_STEP, FIRST_STEP = range(10)
# end of a run: certified, or the limit that stopped it first
STATUS = ("certified", "t_max", "max_events", "max_steps", "chain")
CERTIFIED, ST_T_MAX, ST_MAX_EVENTS, ST_MAX_STEPS, ST_CHAIN = range(5)
# recorded events: (t, pair 0/1, kind)
TOUCH, SEPARATE, CONTACT = range(3)
KINDS = ("touch", "separate", "contact")

N_SAMPLES = 8
XTOL = 1e-14
ORDER = 5
_EV, _CB, _TEND, _MAXSTEPS = range(4)
_NAN4 = (np.nan, np.nan, np.nan, np.nan)
_ZERO4 = (0.0, 0.0, 0.0, 0.0)

# Dormand-Prince 5(4): rows of A (zero-padded), weights, error weights, dense-output matrix
_A1 = (1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0)
_A2 = (3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0)
_A3 = (44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0)
_A4 = (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0)
_A5 = (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0)
_B = (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84)
_E = (-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40)
_D = ((1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432),
      (0.0, 0.0, 0.0, 0.0),
      (0.0, 131558114200 / 32700410799, -68118460800 / 10900136933, 87487479700 / 32700410799),
      (0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072),
      (0.0, 127303824393 / 49829197408, -318862633887 / 49829197408, 701980252875 / 199316789632),
      (0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844),
      (0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423))

# Compiled once and cached on disk (__pycache__).  The few functions called on every step and
# stage are inlined into the loop at numba's level; the rest are left to LLVM, which inlines them
# as it sees fit (all take scalars and tuples, so calls carry no reference counting).
jit = njit(cache=True)
inline = njit(cache=True, inline="always")


# -- physics ----------------------------------------------------------------------------------
f = inline(f_scalar)          # Eq. (2.2), :func:`stokescradle.lubrication.f_scalar`
phi = inline(phi_scalar)      # its integral Phi, :func:`stokescradle.lubrication.phi_scalar`


@inline
def h_crit(P, v):
    """Contact gap of a pair closing at speed v (:class:`stokescradle.contact.Rebound`)."""
    h = P[H_MIN]
    if v > 0.0:
        if P[INV_PG] > 0.0:
            h = max(h, math.sqrt(v * P[INV_PG]))
        if P[C_E] > 0.0:
            h = max(h, P[C_E] * v ** 0.4)
    return h


@inline
def film(P, p):
    return 1.0 if p == 0 else P[HF23]


@inline
def deriv(P, glued, y):
    """(2.4), (4.1); with pair ``glued`` (0/1) held shut the other moves against the doublet
    (§6.4).  Not finite where a gap has reached zero."""
    St = P[ST]
    if y[0] <= 0.0 and glued != 0 or y[1] <= 0.0 and glued != 1:
        return _NAN4
    if glued < 0:
        a, b = y[2] * f(y[0], 1.0), y[3] * f(y[1], P[HF23])
        r = 1.0 / St
        return (-y[2], -y[3], (-a + 0.5 * b) * r, (-b + 0.5 * a) * r)
    if glued == 1:
        return (-y[2], 0.0, -0.75 * y[2] * f(y[0], 1.0) / St, 0.0)
    return (0.0, -y[3], 0.0, -0.75 * y[3] * f(y[1], P[HF23]) / St)


@inline
def event(P, k, y):
    """Event k: film edge of pair k//2 (k even, either direction) or its contact gap (k odd,
    closing only).  Positive before the event."""
    p = k // 2
    if k % 2 == 0:
        return y[p] - film(P, p)
    return y[p] - h_crit(P, y[2 + p])


@inline
def _enabled(glued, k):
    return glued < 0 or k // 2 == 1 - glued


@inline
def _direction(k):
    return -1.0 if k % 2 == 1 else 0.0


@jit
def _set(y, i, v):
    """y with component i replaced (y is an immutable 4-tuple)."""
    return (v if i == 0 else y[0], v if i == 1 else y[1], v if i == 2 else y[2], v if i == 3 else y[3])


# -- hard contacts, certificate, drift --------------------------------------------------------
@jit
def at_contact(P, y, r, glued):
    return y[2 + r] > 0.0 and (glued == r or y[r] - h_crit(P, y[2 + r]) <= 1e-12)


@jit
def chain(P, v_rest, y, p, glued, pairs):
    """Apply (4.3) to pair p, then to any pair left at its contact gap and closing, in turn.

    A pair pushed shut by its neighbour's film and approaching at most ``v_rest`` is glued (the
    limit of its chatter, :mod:`stokescradle.outcome`).  Writes the pair of each contact into
    ``pairs`` (its length is the limit of one chain).  Returns (state, glued, number of
    contacts: negative if the chain did not end within the limit)."""
    e = P[E_DRY]
    for k in range(1, pairs.size + 1):
        q = 1 - p
        vb = y[2 + p]
        v_q = y[2 + q] + 0.5 * (1.0 + e) * vb
        if glued != p and vb <= v_rest and y[q] < film(P, q) and v_q > 0.0:
            y = _set(_set(y, 2 + p, 0.0), 2 + q, y[2 + q] + 0.5 * vb)    # (4.3) with e_dry = 0
            glued = p
        else:
            y = _set(_set(y, 2 + p, -e * vb), 2 + q, v_q)
            if glued == p:
                glued = -1
        pairs[k - 1] = p
        if at_contact(P, y, q, glued):
            p = q
        elif not at_contact(P, y, p, glued):
            return y, glued, k
    return y, glued, -pairs.size


@jit
def verdict(P, y, glued, v_zero):
    """(certain, sep12, sep23, v12_final, v23_final): the certificate of
    :mod:`stokescradle.outcome`."""
    St = P[ST]
    hf0, hf1 = 1.0, P[HF23]
    in0, in1 = y[0] < hf0, y[1] < hf1
    none = (False, False, False, 0.0, 0.0)
    if glued >= 0:
        q = 1 - glued
        hq, vq, hfq = y[q], y[2 + q], film(P, q)
        if hq >= hfq or vq <= 0.0:
            return none
        K = 4.0 / 3.0 * St * vq - phi(hq, hfq)
        if K + phi(max(h_crit(P, vq), 1e-300), hfq) <= 0.0:
            return True, False, False, 0.0, 0.0
        return none
    if not in0 and not in1:
        if y[2] <= v_zero and y[3] <= v_zero:
            return True, True, True, y[2], y[3]
        return none
    if in0 and in1:
        u0, u1 = phi(y[0], hf0), phi(y[1], hf1)
        K0 = St * y[2] - u0 + u1 / 2.0
        K1 = St * y[3] - u1 + u0 / 2.0
        s0, s1 = -(4.0 / 3.0) * (K0 + K1 / 2.0), -(4.0 / 3.0) * (K1 + K0 / 2.0)
        En = y[2] * y[2] + y[2] * y[3] + y[3] * y[3]
        r = 4.0 / 3.0 * St * math.sqrt(En)
        hc = max(h_crit(P, math.sqrt(4.0 * En / 3.0)), 1e-300)
        if s0 + r < 0.0 and s1 + r < 0.0 and s0 - r > phi(hc, hf0) and s1 - r > phi(hc, hf1):
            return True, False, False, 0.0, 0.0
        return none
    p = 0 if in0 else 1
    q = 1 - p
    hfp = film(P, p)
    vp, vq = y[2 + p], y[2 + q]
    php = phi(y[p], hfp)
    Kp = St * vp - php
    Kq = St * vq + php / 2.0
    if vp < 0.0 and Kp < 0.0:                          # p escapes: both separate
        if vq <= v_zero:
            if p == 0:
                return True, True, True, Kp / St, Kq / St
            return True, True, True, Kq / St, Kp / St
        return none
    if vp > 0.0 and Kp + phi(max(h_crit(P, vp), 1e-300), hfp) > 0.0:
        return none                                    # p may still reach contact
    vq_final = (Kq + Kp / 2.0) / St                    # p comes to rest where Phi_p = -K_p
    if vq <= v_zero and vq_final <= v_zero:
        if p == 0:
            return True, False, True, 0.0, vq_final
        return True, True, False, vq_final, 0.0
    return none


@jit
def drift(P, y, v_zero):
    """Fast-forward over a drift (:mod:`stokescradle.outcome`): one pair p stalled in its film,
    the other q outside it and closing.  Returns (dt, q, state at q's film edge); q = -1 when
    there is no such drift."""
    St = P[ST]
    in0, in1 = y[0] < 1.0, y[1] < P[HF23]
    if in0 == in1:
        return -1.0, -1, y
    p = 0 if in0 else 1
    q = 1 - p
    if abs(y[2 + p]) > v_zero:
        return -1.0, -1, y
    hfp = film(P, p)
    php = phi(y[p], hfp)
    Kp = St * y[2 + p] - php
    vq = (St * y[2 + q] + php / 2.0 + Kp / 2.0) / St
    dt = (y[q] - film(P, q)) / vq if vq > v_zero else 0.0
    if dt < 10.0 or -Kp >= 0.0:                       # short drifts are simply integrated
        return -1.0, -1, y
    lo, hi = y[p], y[p]
    while phi(lo, hfp) + Kp > 0.0:
        lo *= 0.999
    while phi(hi, hfp) + Kp < 0.0:
        hi = min(hfp, hi * 1.001 + 1e-300)
    h_star = lo
    if lo < hi:
        h_star = _brent(1, P, p, y, 0.0, (_ZERO4, _ZERO4, _ZERO4, _ZERO4), hfp, Kp, lo, hi, 1e-16)
    if h_star <= h_crit(P, 0.0):
        return -1.0, -1, y
    y = _set(_set(y, p, h_star), 2 + p, 0.0)
    return dt, q, _set(_set(y, 2 + q, vq), q, film(P, q))


@jit
def certify(P, y, glued, v_zero, may_jump):
    """:func:`verdict`, and if the end is not certain yet (in a free phase, ``may_jump``) a
    :func:`drift` to fast-forward over: (certain, sep12, sep23, v12_final, v23_final, dt, q, state)."""
    have, s12, s23, v12f, v23f = verdict(P, y, glued, v_zero)
    dt, q, y_jump = -1.0, -1, y
    if not have and glued < 0 and may_jump:
        dt, q, y_jump = drift(P, y, v_zero)
    return have, s12, s23, v12f, v23f, dt, q, y_jump


# -- integrator pieces ------------------------------------------------------------------------
@jit
def _comb(y, h, c, k0, k1, k2, k3, k4, k5):
    """y + h (c0 k0 + ... + c5 k5)."""
    return (y[0] + h * _dot6(c, 0, k0, k1, k2, k3, k4, k5), y[1] + h * _dot6(c, 1, k0, k1, k2, k3, k4, k5),
            y[2] + h * _dot6(c, 2, k0, k1, k2, k3, k4, k5), y[3] + h * _dot6(c, 3, k0, k1, k2, k3, k4, k5))


@jit
def _dot6(c, d, k0, k1, k2, k3, k4, k5):
    return c[0] * k0[d] + c[1] * k1[d] + c[2] * k2[d] + c[3] * k3[d] + c[4] * k4[d] + c[5] * k5[d]


@jit
def _qdot(d, j, k0, k1, k2, k3, k4, k5, k6):
    return (k0[d] * _D[0][j] + k1[d] * _D[1][j] + k2[d] * _D[2][j] + k3[d] * _D[3][j]
            + k4[d] * _D[4][j] + k5[d] * _D[5][j] + k6[d] * _D[6][j])


@jit
def _qrow(d, k0, k1, k2, k3, k4, k5, k6):
    return (_qdot(d, 0, k0, k1, k2, k3, k4, k5, k6), _qdot(d, 1, k0, k1, k2, k3, k4, k5, k6),
            _qdot(d, 2, k0, k1, k2, k3, k4, k5, k6), _qdot(d, 3, k0, k1, k2, k3, k4, k5, k6))


@jit
def _coeffs(k0, k1, k2, k3, k4, k5, k6):
    """Q[d][j] = sum_m K_m[d] D[m][j]: the quartic interpolant's coefficients."""
    return (_qrow(0, k0, k1, k2, k3, k4, k5, k6), _qrow(1, k0, k1, k2, k3, k4, k5, k6),
            _qrow(2, k0, k1, k2, k3, k4, k5, k6), _qrow(3, k0, k1, k2, k3, k4, k5, k6))


@inline
def _dense(y0, h, Q, s):
    """y(t0 + s h) on the step's quartic interpolant."""
    s2 = s * s
    s3, s4 = s2 * s, s2 * s2
    return (y0[0] + h * (Q[0][0] * s + Q[0][1] * s2 + Q[0][2] * s3 + Q[0][3] * s4),
            y0[1] + h * (Q[1][0] * s + Q[1][1] * s2 + Q[1][2] * s3 + Q[1][3] * s4),
            y0[2] + h * (Q[2][0] * s + Q[2][1] * s2 + Q[2][2] * s3 + Q[2][3] * s4),
            y0[3] + h * (Q[3][0] * s + Q[3][1] * s2 + Q[3][2] * s3 + Q[3][3] * s4))


@jit
def _root_fn(mode, P, k, y0, h, Q, c0, c1, s):
    if mode == 0:                                      # event k on the dense output
        return event(P, k, _dense(y0, h, Q, s))
    return phi(s, c0) + c1                             # rest gap of a stalled pair


@jit
def _brent(mode, P, k, y0, h, Q, c0, c1, xa, xb, xtol):
    """scipy.optimize.brentq (its C source, ported), rtol = 4 eps."""
    rtol = 4.0 * 2.220446049250313e-16
    xpre, xcur = xa, xb
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    fpre = _root_fn(mode, P, k, y0, h, Q, c0, c1, xpre)
    fcur = _root_fn(mode, P, k, y0, h, Q, c0, c1, xcur)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre, scur = sbis, sbis
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = _root_fn(mode, P, k, y0, h, Q, c0, c1, xcur)
    return xcur


@inline
def _finite(x):
    return math.isfinite(x[0]) and math.isfinite(x[1]) and math.isfinite(x[2]) and math.isfinite(x[3])


@inline
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@inline
def _crossed(left, right, direction):
    if direction > 0:
        return left < 0 and right > 0
    if direction < 0:
        return left > 0 and right < 0
    return left * right < 0


@jit
def _locate(P, k, y0, h, Q, s_a, s_b, left_sign):
    """Root of event k in (s_a, s_b], the event having ``left_sign`` just after s_a; a return to
    zero within the step (a bounce of any height) is found by a geometric search towards s_a."""
    if _sign(event(P, k, _dense(y0, h, Q, s_a))) != left_sign:
        s = s_b
        while True:
            s = s_a + 0.5 * (s - s_a)
            if s - s_a < 1e-15:
                return s_a
            if _sign(event(P, k, _dense(y0, h, Q, s))) == left_sign:
                s_a = s
                break
    return _brent(0, P, k, y0, h, Q, 0.0, 0.0, s_a, s_b, XTOL)


@jit
def _norm(x, y0, y1, rtol, atol):
    acc = 0.0
    for d in range(4):
        sc = atol + max(abs(y0[d]), abs(y1[d])) * rtol
        acc += (x[d] / sc) ** 2
    return math.sqrt(acc / 4.0)


@jit
def _initial_step(P, glued, y0, f0, rtol, atol):
    """scipy's select_initial_step for order 5 (one extra right-hand side)."""
    d0, d1 = _norm(y0, y0, _ZERO4, rtol, atol), _norm(f0, y0, _ZERO4, rtol, atol)
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    f1 = deriv(P, glued, (y0[0] + h0 * f0[0], y0[1] + h0 * f0[1], y0[2] + h0 * f0[2], y0[3] + h0 * f0[3]))
    df = (f1[0] - f0[0], f1[1] - f0[1], f1[2] - f0[2], f1[3] - f0[3])
    d2 = _norm(df, y0, _ZERO4, rtol, atol) / h0
    h1 = max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** (1.0 / ORDER)
    return min(100.0 * h0, h1)


@jit
def _start_signs(P, y, fy, signs, zero):
    """Sign of each event just after the start of a phase (an event at zero to rounding takes
    the sign of its rate along the flow)."""
    ymax, fmax = 0.0, 0.0
    for d in range(4):
        ymax, fmax = max(ymax, abs(y[d])), max(fmax, abs(fy[d]))
    dd = 1e-7 / (1.0 + fmax)
    yp = (y[0] + dd * fy[0], y[1] + dd * fy[1], y[2] + dd * fy[2], y[3] + dd * fy[3])
    ym = (y[0] - dd * fy[0], y[1] - dd * fy[1], y[2] - dd * fy[2], y[3] - dd * fy[3])
    for k in range(4):
        v = event(P, k, y)
        zero[k] = abs(v) <= 1e-13 * (1.0 + ymax)
        signs[k] = _sign(v)
        if zero[k]:
            signs[k] = _sign(event(P, k, yp) - event(P, k, ym))


@jit
def _put_event(ev, n, t, pair, kind):
    if n >= ev.shape[0]:
        big = np.empty((2 * ev.shape[0] + 16, 3))
        big[:n] = ev[:n]
        ev = big
    ev[n, 0], ev[n, 1], ev[n, 2] = t, pair, kind
    return ev


@jit
def _put_state(tr, n, t, y):
    if n >= tr.shape[0]:
        big = np.empty((2 * tr.shape[0] + 16, 5))
        big[:n] = tr[:n]
        tr = big
    tr[n, 0], tr[n, 1], tr[n, 2], tr[n, 3], tr[n, 4] = t, y[0], y[1], y[2], y[3]
    return tr


# -- one trajectory ---------------------------------------------------------------------------
@jit
def run_one(P, h23_0, doublet, S, record):
    """Simulate one collision to a certified end or a limit.

    Returns (status, sep12, sep23, v12_final, v23_final, full_sep, e12_s, n_contacts, t_end, nfev,
    events (n, 3): t, pair, kind, trajectory (m, 5): t, h12, h23, v12, v23); the trajectory (the
    ``N_SAMPLES`` dense points of every step) is empty unless ``record``.
    """
    rtol, atol, v_rest, v_zero = S[RTOL], S[ATOL], S[V_REST], S[V_ZERO]
    t_max, t_out = S[T_MAX], S[T_OUT]
    has_out = not math.isnan(t_out)
    t_stop = max(t_out, 0.0) if has_out else t_max
    ev = np.empty((16, 3))
    tr = np.empty((256 if record else 0, 5))
    n_ev, n_tr = 0, 0
    y = (1.0, h23_0, 1.0, 0.0)
    t, h = 0.0, S[FIRST_STEP]
    glued = 1 if doublet else -1
    ev = _put_event(ev, 0, 0.0, 0, TOUCH)
    n_ev = 1
    if h23_0 <= P[HF23]:
        ev = _put_event(ev, 1, 0.0, 1, TOUCH)
        n_ev = 2
    n_contacts, contacted, full_sep, e12_s = 0, False, False, np.nan
    have, sep12, sep23, vf12, vf23, t_verdict = False, False, False, 0.0, 0.0, np.nan
    status, fired, steps, nfev = CERTIFIED, -1, 0, 0
    vals = np.empty((N_SAMPLES, 4))
    signs, zero = np.empty(4), np.empty(4, np.bool_)
    pairs = np.empty(1000, np.int64)
    jump_dt, jump_q, y_jump = -1.0, -1, y
    while True:
        # ---- one phase: integrate to the first event, t_end, or a certain end --------------
        t_end = min(t_stop, t_max) if have else t_max
        fy = deriv(P, glued, y)
        nfev += 1
        if not h > 0.0 or not math.isfinite(h):
            h = _initial_step(P, glued, y, fy, rtol, atol)
            nfev += 1
        _start_signs(P, y, fy, signs, zero)
        reason, hit = _TEND, -1
        for k in range(4):
            if _enabled(glued, k) and zero[k] and k != fired and _direction(k) != 0 and signs[k] == _direction(k):
                reason, hit = _EV, k
                break
        if record and hit < 0:
            tr = _put_state(tr, n_tr, t, y)
            n_tr += 1
        while hit < 0:
            h = min(h, S[MAX_STEP], t_end - t)
            # a stage at a gap through zero is not finite, and that propagates to k6
            k0 = fy
            k1 = deriv(P, glued, _comb(y, h, _A1, k0, _ZERO4, _ZERO4, _ZERO4, _ZERO4, _ZERO4))
            k2 = deriv(P, glued, _comb(y, h, _A2, k0, k1, _ZERO4, _ZERO4, _ZERO4, _ZERO4))
            k3 = deriv(P, glued, _comb(y, h, _A3, k0, k1, k2, _ZERO4, _ZERO4, _ZERO4))
            k4 = deriv(P, glued, _comb(y, h, _A4, k0, k1, k2, k3, _ZERO4, _ZERO4))
            k5 = deriv(P, glued, _comb(y, h, _A5, k0, k1, k2, k3, k4, _ZERO4))
            y_new = _comb(y, h, _B, k0, k1, k2, k3, k4, k5)
            k6 = deriv(P, glued, y_new)
            nfev += 6
            ok = _finite(k6)
            if not ok:
                h *= 0.25
                continue
            acc = 0.0
            for d in range(4):
                ed = h * (_E[0] * k0[d] + _E[1] * k1[d] + _E[2] * k2[d] + _E[3] * k3[d]
                          + _E[4] * k4[d] + _E[5] * k5[d] + _E[6] * k6[d])
                sc = atol + max(abs(y[d]), abs(y_new[d])) * rtol
                acc += (ed / sc) ** 2
            err = math.sqrt(acc / 4.0)
            if err > 1.0:
                h *= max(0.2, 0.9 * err ** (-1.0 / ORDER))
                continue
            steps += 1
            h_next = h * min(10.0, max(0.2, 0.9 * max(err, 1e-10) ** (-1.0 / ORDER)))
            Q = _coeffs(k0, k1, k2, k3, k4, k5, k6)
            for j in range(N_SAMPLES):
                v = _dense(y, h, Q, (j + 1.0) / N_SAMPLES)
                vals[j, 0], vals[j, 1], vals[j, 2], vals[j, 3] = v
            # first crossing of any enabled event within this step
            s_hit = np.inf
            for k in range(4):
                if not _enabled(glued, k):
                    continue
                left, s_left = signs[k], 0.0
                for j in range(N_SAMPLES):
                    if s_left >= s_hit:
                        break
                    s = (j + 1.0) / N_SAMPLES
                    right = _sign(event(P, k, (vals[j, 0], vals[j, 1], vals[j, 2], vals[j, 3])))
                    if _crossed(left, right, _direction(k)):
                        s_root = _locate(P, k, y, h, Q, s_left, s, left)
                        if s_root < s_hit:
                            hit, s_hit = k, s_root
                        break
                    if right != 0.0:
                        left, s_left = right, s
            if hit >= 0:
                if record:
                    for j in range(N_SAMPLES):
                        if (j + 1.0) / N_SAMPLES < s_hit:
                            tr = _put_state(tr, n_tr, t + (j + 1.0) / N_SAMPLES * h,
                                            (vals[j, 0], vals[j, 1], vals[j, 2], vals[j, 3]))
                            n_tr += 1
                t, y = t + s_hit * h, _dense(y, h, Q, s_hit)
                if record:
                    tr = _put_state(tr, n_tr, t, y)
                    n_tr += 1
                reason = _EV
                break
            for k in range(4):
                if _enabled(glued, k):
                    r = _sign(event(P, k, y_new))
                    if r != 0.0:
                        signs[k] = r
            if record:
                for j in range(N_SAMPLES):
                    tr = _put_state(tr, n_tr, t + (j + 1.0) / N_SAMPLES * h,
                                    (vals[j, 0], vals[j, 1], vals[j, 2], vals[j, 3]))
                    n_tr += 1
            t, y, fy, h = t + h, y_new, k6, h_next
            # is the end certain (or a drift to fast-forward)?
            if not have:
                have, sep12, sep23, vf12, vf23, jump_dt, jump_q, y_jump = certify(P, y, glued, v_zero, not has_out)
                if have:
                    t_verdict = t
            if jump_q >= 0 or (have and (not has_out or t >= t_out)):
                reason = _CB
                break
            if t >= t_end:
                reason = _TEND
                break
            if steps >= S[MAX_STEPS]:
                reason = _MAXSTEPS
                break
        # ---- what stopped the phase ------------------------------------------------------
        if (reason == _CB or reason == _TEND) and have:
            break
        take = False
        if reason == _CB and jump_q >= 0:
            take = True
        elif reason != _EV:
            status = ST_T_MAX if reason == _TEND else ST_MAX_STEPS
            break
        else:
            p = hit // 2
            fired = hit if hit % 2 == 0 else -1
            if hit % 2 == 0:
                opening = y[2 + p] < 0.0
                ev = _put_event(ev, n_ev, t, p, SEPARATE if opening else TOUCH)
                n_ev += 1
                if opening:
                    if p == 0 and math.isnan(e12_s):
                        e12_s = -y[2]
                    if contacted and y[1 - p] >= film(P, 1 - p):
                        full_sep = True
            else:
                y, glued, kc = chain(P, v_rest, y, p, glued, pairs)
                contacted = True
                n_contacts += abs(kc)
                for j in range(abs(kc)):
                    ev = _put_event(ev, n_ev, t, pairs[j], CONTACT)
                    n_ev += 1
                if kc < 0:
                    status = ST_CHAIN
                    break
            if n_ev > S[MAX_EVENTS]:
                status = ST_MAX_EVENTS
                break
            if not have:
                have, sep12, sep23, vf12, vf23, jump_dt, jump_q, y_jump = certify(P, y, glued, v_zero, not has_out)
                if have:
                    t_verdict = t
                take = jump_q >= 0
            if have and (not has_out or t >= t_out):
                break
        if take:
            # the drift fast-forward; beyond t_max the run is undetermined
            q = jump_q
            jump_q = -1
            if t + jump_dt > t_max:
                status = ST_T_MAX
                break
            t, y, fired = t + jump_dt, y_jump, -1
            ev = _put_event(ev, n_ev, t, q, TOUCH)
            n_ev += 1
            if record:
                tr = _put_state(tr, n_tr, t, y)
                n_tr += 1
    if have:
        status = CERTIFIED
    elif status == CERTIFIED:
        status = ST_T_MAX
    t_end_out = t_verdict if (have and not has_out) else t
    return (status, sep12, sep23, vf12, vf23, full_sep, e12_s, n_contacts, t_end_out, nfev,
            ev[:n_ev].copy(), tr[:n_tr].copy())


@jit
def run_batch(Ps, h23_0, doublet, S, out_i, out_f):
    """:func:`run_one` for every row of ``Ps`` (n, 6); summaries into ``out_i`` (n, 5): status,
    sep12, sep23, full_sep, n_contacts, and ``out_f`` (n, 5): v12_final, v23_final, e12_s, t_end,
    nfev."""
    no_record = Ps.shape[0] < 0     # False, but not a literal: shares run_one's code with simulate()
    for j in range(Ps.shape[0]):
        P = (Ps[j, 0], Ps[j, 1], Ps[j, 2], Ps[j, 3], Ps[j, 4], Ps[j, 5])
        r = run_one(P, h23_0[j], doublet[j], S, no_record)
        out_i[j, 0], out_i[j, 1], out_i[j, 2], out_i[j, 3], out_i[j, 4] = r[0], r[1], r[2], r[5], r[7]
        out_f[j, 0], out_f[j, 1], out_f[j, 2], out_f[j, 3], out_f[j, 4] = r[3], r[4], r[6], r[8], r[9]
