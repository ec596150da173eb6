"""Both pairs in their films: the reduced system dh/dt = -v(h), integrated with located events.

With the invariants K fixed by the phase start (:func:`stokescradle.kinematics.invariants`), the
velocities are functions of the gaps, v = (K + A u(h)) / St, and only the two gaps are
integrated (Dormand-Prince 5(4), :mod:`stokescradle.integrate`).  Events, located on each step's
interpolant: a pair leaving its film (h_p = hf_p, opening), and a pair reaching its contact gap
(h_p = h_crit(v_p(h)), closing).  The same system, with a glued pair's speed held at zero and the
other's (4/3) St, integrates the 1-D phases when ``pairs="integrate"`` (for comparison): events are
then also the other pair's entry into its film, and each step asks :func:`stokescradle.phases.pair`
whether the moving pair's fate is sealed (a stall), at which point the exact phase takes over.

The end is certain (FINAL: FA) when the certificate below holds.  With u = (Phi12, Phi23) and
u* = -A^-1 K, W = (u - u*)^T A (u - u*) = (4/3) St**2 E, and E = v12**2 + v12 v23 + v23**2 never
increases (:mod:`stokescradle.lubrication`): the trajectory stays inside that ellipse, whose
bounding box is u* -/+ (4/3) St sqrt(E).  If the box lies inside both films (u < 0) and beyond
both contact gaps, with h_crit taken at the largest speed sqrt(4 E / 3) that E allows, no contact
and no separation can ever happen and the spheres come to rest: FA.
"""
import math
from collections import namedtuple

import numpy as np

from ..integrate import dense, dopri
from ..integrate.events import N_SAMPLES, events_for
from ..jit import jit
from ..kinematics import (CONTACT, FINAL, LIMIT, SEPARATE, ST_MAX_STEPS, ST_STEP_SIZE, ST_T_MAX,
                          SEALED, TOUCH, End, Kin, contact_gap, film, h_crit, invariants, phi, velocities)
from .pair import sealed
from .record import put_state

#: parameters of the reduced system during one phase; ``vdep``: a criterion depends on the speed
#: (glass transition, elastohydrodynamic), else the contact gap is h_min, where Phi is (u0, u1)
Reduced = namedtuple("Reduced", "P K0 K1 glued in0 in1 vdep u0 u1")
TINY = 1e-300


@jit
def rhs(R, h):
    v0, v1 = velocities(R.P, R.K0, R.K1, R.glued, h[0], h[1])
    return (-v0, -v1)


@jit
def velocities_at(R, h0, h1):
    return velocities(R.P, R.K0, R.K1, R.glued, h0, h1)


@jit
def event_value(R, k, h):
    """Event k at gaps h: 2p = pair p's film edge, 2p + 1 its contact gap (positive before)."""
    p = k // 2
    hp = h[0] if p == 0 else h[1]
    if k % 2 == 0:
        return hp - film(R.P, p)
    if not R.vdep:
        return hp - R.P.h_min
    v0, v1 = velocities(R.P, R.K0, R.K1, R.glued, h[0], h[1])
    return hp - contact_gap(R.P, (R.in0 if p == 0 else R.in1) != 0, v0 if p == 0 else v1)


step, initial_step = dopri.dopri_for(rhs)
start_signs, first_crossing, update_signs = events_for(event_value)


@jit
def armed(R):
    """Codes of the events (:mod:`stokescradle.integrate.events`: direction + 2, plus 10 times
    the gap's index + 1 when the event is that gap less a constant): a pair inside its film may
    leave it (opening) or reach its contact gap (closing); a pair outside may enter it, or, if its
    roughness gap lies outside the film, make contact in the air; a glued pair has none."""
    e = [0, 0, 0, 0]
    for p in range(2):
        if R.glued != p:
            affine = 10 * (p + 1)
            contact = 1 + (0 if R.vdep else affine)
            if (R.in0 if p == 0 else R.in1) != 0:
                e[2 * p], e[2 * p + 1] = 3 + affine, contact
            else:
                e[2 * p], e[2 * p + 1] = 1 + affine, (1 + affine if R.P.h_min > film(R.P, p) else 0)
    return (e[0], e[1], e[2], e[3])


@jit
def at_rest(R, h0, h1, v0, v1):
    """The FA certificate of the module docstring."""
    E = v0 * v0 + v0 * v1 + v1 * v1
    if E == 0.0:
        return True
    P = R.P
    s0 = -(4.0 / 3.0) * (R.K0 + 0.5 * R.K1)
    s1 = -(4.0 / 3.0) * (R.K1 + 0.5 * R.K0)
    r = 4.0 / 3.0 * P.St * math.sqrt(E)
    if not (s0 + r < 0.0 and s1 + r < 0.0):
        return False
    if not R.vdep:
        return s0 - r > R.u0 and s1 - r > R.u1
    hc = max(h_crit(P, math.sqrt(4.0 * E / 3.0)), TINY)
    return s0 - r > phi(hc, 1.0) and s1 - r > phi(hc, P.hf23)


@jit
def reduced(P, kin):
    """The reduced system of the phase that starts at ``kin``."""
    K0, K1 = invariants(P, kin)
    hm = max(P.h_min, TINY)
    return Reduced(P, K0, K1, kin.glued, kin.in0, kin.in1, P.inv_Pg > 0.0 or P.c_e > 0.0,
                   phi(hm, 1.0), phi(hm, P.hf23))


@jit
def event_end(R, kin, k, t, y):
    """The End of event k at (t, y); a film edge or roughness gap is put exactly at its value."""
    p = k // 2
    v0, v1 = velocities(R.P, R.K0, R.K1, R.glued, y[0], y[1])
    inside = (kin.in0 if p == 0 else kin.in1) != 0
    if k % 2 == 0:
        at, kind = film(R.P, p), (SEPARATE if inside else TOUCH)
    else:
        at, kind = (R.P.h_min if not (inside and R.vdep) else -1.0), CONTACT
    h0, h1 = y
    if at >= 0.0:
        h0, h1 = (at, h1) if p == 0 else (h0, at)
    return End(Kin(t, h0, h1, v0, v1, kin.in0, kin.in1, kin.glued), kind, p, 0.0)


@jit
def integrated_phase(P, N, kin, lim, tr, n_tr, steps, nfev):
    """Integrate the phase that starts at ``kin`` to its first event, a certain end, a sealed
    stall of a 1-D phase (SEALED: the machine finishes it with the exact phase), or a limit.

    ``N`` holds the tolerances and limits (:class:`stokescradle.machine.Numerics`).  Returns
    (End, n_tr, steps, nfev)."""
    R = reduced(P, kin)
    en = armed(R)
    coupled = kin.glued < 0 and kin.in0 != 0 and kin.in1 != 0
    y, t = (kin.h0, kin.h1), kin.t
    fy = rhs(R, y)
    nfev += 1
    signs, left, s_left = np.empty(4), np.empty(4), np.empty(4)
    fire = start_signs(R, y, fy, en, signs)
    if fire >= 0:
        return event_end(R, kin, fire, t, y), n_tr, steps, nfev
    h = N.first_step
    if not h > 0.0:
        h = initial_step(R, y, fy, lim.t_stop - t, N.max_step, N.rtol, N.atol)
        nfev += 1
    rejected = 0.0
    if lim.record:
        n_tr = put_state(tr, n_tr, t, y[0], y[1], kin.v0, kin.v1)
    while True:
        if steps >= N.max_steps:
            return End(kin, LIMIT, ST_MAX_STEPS, 0.0), n_tr, steps, nfev
        h = min(h, N.max_step, lim.t_stop - t)
        if h < 10.0 * abs(np.nextafter(t, np.inf) - t):
            return End(kin, LIMIT, ST_STEP_SIZE, 0.0), n_tr, steps, nfev
        y_new, f_new, K = step(R, y, fy, h)
        nfev += 6
        if not (dopri.finite(y_new) and dopri.finite(f_new)):      # a gap through zero
            h, rejected = 0.25 * h, rejected + 1.0
            continue
        err = dopri.error_norm(K, h, y, y_new, N.rtol, N.atol)
        if not err < 1.0:
            h, rejected = h * dopri.shrink(err), rejected + 1.0
            continue
        steps += 1
        Q = dense.coefficients(K)
        k, s = first_crossing(R, y, h, Q, en, signs, left, s_left)
        if lim.record:
            for j in range(1, N_SAMPLES):
                sj = j / N_SAMPLES
                if k >= 0 and sj >= s:
                    break
                yj = dense.evaluate(y, h, Q, sj)
                vj = velocities(P, R.K0, R.K1, kin.glued, yj[0], yj[1])
                n_tr = put_state(tr, n_tr, t + sj * h, yj[0], yj[1], vj[0], vj[1])
        if k >= 0:
            return event_end(R, kin, k, t + s * h, dense.evaluate(y, h, Q, s)), n_tr, steps, nfev
        update_signs(R, y_new, en, signs)
        t, y, fy = t + h, y_new, f_new
        h *= dopri.grow(err, rejected)
        rejected = 0.0
        v0, v1 = -fy[0], -fy[1]                  # the derivative at the step's end is -v
        now = Kin(t, y[0], y[1], v0, v1, kin.in0, kin.in1, kin.glued)
        if lim.record:
            n_tr = put_state(tr, n_tr, t, y[0], y[1], v0, v1)
        if lim.certify and coupled and at_rest(R, y[0], y[1], v0, v1):
            return End(Kin(t, y[0], y[1], 0.0, 0.0, kin.in0, kin.in1, kin.glued), FINAL, -1, 0.0), n_tr, steps, nfev
        if lim.certify and not coupled and sealed(P, now):
            return End(now, SEALED, -1, 0.0), n_tr, steps, nfev
        if t >= lim.t_stop:
            return End(now, LIMIT, ST_T_MAX, 0.0), n_tr, steps, nfev
