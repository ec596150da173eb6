"""No pair in its film: every relative speed is constant and the next event is closed form.

A closing pair (speed v > 0) reaches its film edge after (h - hf) / v, or, when its roughness gap
lies outside the film (h_min > hf, possible for a thin 2-3 film), makes contact there in the air
after (h - h_min) / v.  With no pair closing nothing can ever happen again: the end is certain
and the state is final.  A speed |v| <= ``res`` (:mod:`stokescradle.machine`) is zero: it does
not count as closing, it is 0 in the final state, and the largest so taken is reported in
``zero``.
"""
import math

import numpy as np

from ..jit import jit
from ..kinematics import CONTACT, FINAL, LIMIT, ST_T_MAX, TOUCH, End, Kin, film, gap, speed
from .record import MAX_SAMPLES, SAMPLE_DT, put_state



@jit
def next_event(P, kin, res):
    """(dt, kind, pair, zero) of the first closing pair to reach its entry gap."""
    best, kind, pair, zero = np.inf, FINAL, -1, 0.0
    for p in range(2):
        v = speed(kin, p)
        if kin.glued == p or v <= 0.0:
            continue
        if v <= res:
            zero = max(zero, v)
            continue
        edge = film(P, p)
        dt = max(gap(kin, p) - max(edge, P.h_min), 0.0) / v
        if dt < best:
            best, kind, pair = dt, (CONTACT if P.h_min > edge else TOUCH), p
    return best, kind, pair, zero


@jit
def free_phase(P, kin, lim, tr, n_tr):
    """Free flight to the next event, a certain end (FINAL, with speeds below ``res`` zeroed), or
    ``t_stop`` (``lim``: :class:`stokescradle.kinematics.Lim`).  Returns (End, n_tr)."""
    res = lim.res
    dt, kind, p, zero = next_event(P, kin, res)
    if kind == FINAL and lim.certify:
        v0, v1 = (0.0 if abs(kin.v0) <= res else kin.v0), (0.0 if abs(kin.v1) <= res else kin.v1)
        zero = max(abs(kin.v0 - v0), abs(kin.v1 - v1))
        return End(Kin(kin.t, kin.h0, kin.h1, v0, v1, kin.in0, kin.in1, kin.glued), FINAL, -1, zero), n_tr
    if kin.t + dt > lim.t_stop:
        dt, kind, p = lim.t_stop - kin.t, LIMIT, ST_T_MAX
    h0, h1 = kin.h0 - kin.v0 * dt, kin.h1 - kin.v1 * dt
    if kind != LIMIT:       # the event pair exactly at its entry gap
        at = max(film(P, p), P.h_min)
        h0, h1 = (at, h1) if p == 0 else (h0, at)
    if lim.record:                  # the motion is linear: states at equal times, for plots
        n = max(1, min(MAX_SAMPLES, int(math.ceil(dt / SAMPLE_DT))))
        for j in range(n):
            tau = dt * j / n
            n_tr = put_state(tr, n_tr, kin.t + tau, kin.h0 - kin.v0 * tau, kin.h1 - kin.v1 * tau, kin.v0, kin.v1)
    end = Kin(kin.t + dt, h0, h1, kin.v0, kin.v1, kin.in0, kin.in1, kin.glued)
    return End(end, kind, p, 0.0), n_tr
