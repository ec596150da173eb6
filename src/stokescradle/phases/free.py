"""No pair in its film: every relative speed is constant and the next event is closed form.

A closing pair (speed v > 0) reaches its film edge after (h - hf) / v, or, when its roughness gap
lies outside the film (h_min > hf, possible for a thin film), makes contact there in the air
after (h - h_min) / v.  With no pair closing nothing can ever happen again: the end is certain
and the state is final.  A speed |v| <= ``res`` (:mod:`stokescradle.machine`) is zero: it does
not count as closing, it is 0 in the final state, and the largest so taken is reported in
``zero``.  Glued pairs move with their bodies (no force acts in free flight).
"""
import math

import numpy as np

from ..jit import jit
from ..layout import HF, H_MIN
from ..state import CONTACT, FINAL, GLUE, H, LIMIT, ST_T_MAX, TOUCH, V, End, State, copy_into
from ..system.contact import entry_gap
from .record import MAX_SAMPLES, SAMPLE_DT, put_state


@jit
def first_entry(S, kin, res, skip_a, skip_b, skip_c):
    """(dt, pair, zero): the first closing pair, other than the three skipped (-1: none), to reach
    its entry gap at its constant speed, or (inf, -1, zero); closing speeds of at most ``res``
    are zero, the largest of them returned as ``zero``."""
    best, pair, zero = np.inf, -1, 0.0
    for p in range(kin.x.shape[1]):
        v = kin.x[V, p]
        if p == skip_a or p == skip_b or p == skip_c or kin.f[GLUE, p] != 0 or v <= 0.0:
            continue
        if v <= res:
            zero = max(zero, v)
            continue
        dt = max(kin.x[H, p] - entry_gap(S, p), 0.0) / v
        if dt < best:
            best, pair = dt, p
    return best, pair, zero


@jit
def next_event(S, kin, res):
    """(dt, kind, pair, zero) of the first closing pair to reach its entry gap."""
    none = np.int64(-1)
    best, pair, zero = first_entry(S, kin, res, none, none, none)
    if pair < 0:
        return best, FINAL, pair, zero
    return best, (CONTACT if S.P[H_MIN, pair] > S.P[HF, pair] else TOUCH), pair, zero


@jit
def free_phase(S, kin, lim, out, tr, n_tr):
    """Free flight from ``kin`` to the next event, a certain end (FINAL, with speeds below ``res``
    zeroed), or ``t_stop``; the end state is written into the State ``out``.  Returns (End, n_tr)."""
    res = lim.res
    dt, kind, p, zero = next_event(S, kin, res)
    end = copy_into(kin, out)
    h, v = end.x[H], end.x[V]
    if kind == FINAL and lim.certify:
        zero = 0.0
        for q in range(v.size):
            if abs(v[q]) <= res:
                zero, v[q] = max(zero, abs(v[q])), 0.0
        return End(end, FINAL, -1, zero), n_tr
    if kin.t + dt > lim.t_stop:
        dt, kind, p = lim.t_stop - kin.t, LIMIT, ST_T_MAX
    if lim.record:          # the motion is linear: states at equal times, for plots
        n = max(1, min(MAX_SAMPLES, int(math.ceil(dt / SAMPLE_DT))))
        for j in range(n):
            tau = dt * j / n
            for q in range(h.size):
                h[q] = kin.x[H, q] - v[q] * tau
            n_tr = put_state(tr, n_tr, kin.t + tau, h, v)
    for q in range(h.size):
        h[q] = kin.x[H, q] - v[q] * dt
    if kind != LIMIT:       # the event pair exactly at its entry gap
        h[p] = entry_gap(S, p)
    return End(State(kin.t + dt, end.x, end.f), kind, p, 0.0), n_tr
