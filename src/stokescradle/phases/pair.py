"""One pair in its film, every other pair out of its film or glued: the exact 1-D phase.

The moving pair q joins the bodies L and R (:mod:`stokescradle.system.coupling`); alone in its
film it follows the exact path of :mod:`stokescradle.phases.path` with inertia
S = St / ((W_L + W_R) alpha_q) (St for the paper's equal spheres, (4/3) St against the glued
doublet of §6.4).  Nothing else feels a force, so:

* its neighbour pairs l (at the far end of L) and r (of R) have speeds c - lam v_q with c constant
  and lam = W_L / (W_L + W_R), W_R / (W_L + W_R) (1/2 for equal spheres: the centre of mass of L
  and R moves uniformly) and gaps h(t) = h0 - c t - lam (h_q(t) - h_q0); each reaches its entry
  gap at a root of :func:`stokescradle.phases.path.entry`;
* every other pair moves at a constant speed and reaches its entry gap at a closed-form time.

The phase ends at the first of these events, or at q's own (contact, exit, or a stall, reached
only as t -> infinity).  Zeros of a final speed (:mod:`stokescradle.machine`): where the phase
ends in a stall and a neighbour's final speed c is at most ``res`` in magnitude, it is zero (the
neighbour does not return); where q would leave its film at a speed |K|/S of at most ``res``, it is
taken to stay, at rest at its film edge; a far pair closing at most ``res`` does not close.  The
speed so taken as zero is reported in ``zero``.
"""
import math

import numpy as np

from ..jit import jit
from ..layout import ALPHA, C_E, HF, H_MIN, INV_PG
from ..state import (CONTACT, FINAL, GLUE, H, INS, LIMIT, SEPARATE, ST_QUADRATURE, ST_T_MAX, TOUCH, V, End,
                     State, copy_into)
from ..system.contact import entry_gap
from ..system.coupling import CD, LAM_L, LAM_R, NXT, PRV
from ..system.forces import phi_jit as phi
from .free import first_entry
from .path import Crit, at_time, entry, excess, fate, line, solve, stay_at_edge, time_to
from .record import MAX_SAMPLES, SAMPLE_DT, put_state


@jit
def crit(S, p):
    return Crit(S.P[H_MIN, p], S.P[INV_PG, p], S.P[C_E, p])


@jit
def moving(S, C, kin):
    """(q, S_q, Line) of the 1-D phase at ``kin``: the moving pair, its inertia and its path."""
    q = kin.x.shape[1] - 1       # (not a literal 0: numba would compile the callees for it apart)
    for p in range(kin.x.shape[1]):
        if kin.f[INS, p] != 0 and kin.f[GLUE, p] == 0:
            q = p
    Sq = S.St / (C.cf[CD, q] * S.P[ALPHA, q])
    h0, v0, hf = kin.x[H, q], kin.x[V, q], S.P[HF, q]
    return q, Sq, line(crit(S, q), Sq, Sq * v0 - phi(h0, hf), hf, h0, v0)


@jit
def sealed(S, C, kin):
    """Whether the moving pair of a 1-D phase is certain to stall (no contact or exit ahead)."""
    q, Sq, L = moving(S, C, kin)
    return fate(crit(S, q), L)[0] == FINAL


@jit
def _entry_kind(S, p):
    return CONTACT if S.P[H_MIN, p] > S.P[HF, p] else TOUCH


@jit
def _place(C, kin, q, L, c_l, c_r, T, h_q, end):
    """The state after a time T along the phase, q at gap h_q (written into ``end``)."""
    vq = excess(L, h_q) / L.S
    for p in range(kin.x.shape[1]):
        if kin.f[GLUE, p] == 0:
            end.x[H, p] = kin.x[H, p] - kin.x[V, p] * T
    end.x[H, q], end.x[V, q] = h_q, vq
    l, r = C.ci[PRV, q], C.ci[NXT, q]
    if l >= 0:
        end.x[H, l] = kin.x[H, l] - c_l * T - C.cf[LAM_L, q] * (h_q - L.h0)
        end.x[V, l] = c_l - C.cf[LAM_L, q] * vq
    if r >= 0:
        end.x[H, r] = kin.x[H, r] - c_r * T - C.cf[LAM_R, q] * (h_q - L.h0)
        end.x[V, r] = c_r - C.cf[LAM_R, q] * vq


@jit
def _final(kin, q, L, l, r, c_l, c_r, res, end):
    """The limit state of a phase with no event ever: q at rest at h*, its neighbours at their
    final speeds, a far pair closing at most ``res`` at rest."""
    for p in range(kin.x.shape[1]):
        if p != q and p != l and p != r and 0.0 < end.x[V, p] <= res:
            end.x[V, p] = 0.0
    end.x[H, q], end.x[V, q] = L.h_star, 0.0
    if l >= 0:
        end.x[V, l] = c_l
    if r >= 0:
        end.x[V, r] = c_r


@jit
def _neighbours(S, C, kin, q, L, v0, c_l, c_r, kind, h_end, T_end, k_h, h_h, T_h):
    """The first neighbour entry along the phase as far as (k_h, h_h, T_h): returns the updated
    (kind, pair, h_end, T_end) or the given ones with pair -1."""
    pair = -1
    for side in range(2):
        o = C.ci[PRV, q] if side == 0 else C.ci[NXT, q]
        if o < 0:
            continue
        c, lam = (c_l, C.cf[LAM_L, q]) if side == 0 else (c_r, C.cf[LAM_R, q])
        ho, To = entry(L, v0, kin.x[V, o], c, lam, kin.x[H, o] - entry_gap(S, o), k_h, h_h, T_h)
        if np.isfinite(To) and To <= T_end and To <= T_h:
            kind, pair, h_end, T_end = _entry_kind(S, o), o, ho, To
            k_h, h_h, T_h = kind, ho, To
    return kind, pair, h_end, T_end


@jit
def pair_phase(S, C, kin, lim, out, tr, n_tr):
    """The exact phase of the moving pair (the one in its film), from ``kin`` to its first event
    (module docstring); the end state is written into the State ``out``.  Returns (End, n_tr).
    With ``lim.certify``, a phase with no event ever (a stall, no neighbour returning) ends at once
    as FINAL with the limit state (:func:`_final`); otherwise it runs to ``t_stop`` (a LIMIT)."""
    q, Sq, L = moving(S, C, kin)
    v0 = kin.x[V, q]
    kind, h_end = fate(crit(S, q), L)
    zero = 0.0
    if kind == SEPARATE and -L.K / Sq <= lim.res:    # it would leave at a speed of zero: it stays
        kind, h_end, zero = FINAL, L.hf, -L.K / Sq
        L = stay_at_edge(L)
    stays = zero > 0.0
    T_end = np.inf if kind == FINAL else time_to(L, h_end)
    l, r = C.ci[PRV, q], C.ci[NXT, q]
    c_l = kin.x[V, l] + C.cf[LAM_L, q] * v0 if l >= 0 else 0.0
    c_r = kin.x[V, r] + C.cf[LAM_R, q] * v0 if r >= 0 else 0.0
    if kind == FINAL:
        if c_l != 0.0 and abs(c_l) <= lim.res:
            c_l, zero = 0.0, max(zero, abs(c_l))
        if c_r != 0.0 and abs(c_r) <= lim.res:
            c_r, zero = 0.0, max(zero, abs(c_r))
    t_far, p_far, zero_far = first_entry(S, kin, lim.res, q, C.ci[PRV, q], C.ci[NXT, q])
    k_h, h_h, T_h = kind, h_end, T_end              # the path as far as the neighbours are searched
    if t_far < T_end:
        k_h, h_h, T_h = LIMIT, at_time(L, t_far, h_end, T_end), t_far
    kind, pair, h_end, T_end = _neighbours(S, C, kin, q, L, v0, c_l, c_r, kind, h_end, T_end, k_h, h_h, T_h)
    if pair < 0:
        pair = q
        if p_far >= 0 and t_far < T_end:
            kind, pair, h_end, T_end = _entry_kind(S, p_far), p_far, h_h, t_far
    if kind != FINAL:
        zero = 0.0
        if stays:                   # the pair did not stay after all: its speed is its own
            L = line(crit(S, q), Sq, Sq * v0 - phi(L.h0, S.P[HF, q]), S.P[HF, q], L.h0, v0)
    else:
        zero = max(zero, zero_far)
    end = copy_into(kin, out)
    if not np.isfinite(T_end) and kind != FINAL:
        return End(end, LIMIT, ST_QUADRATURE, 0.0), n_tr
    if kind == FINAL and lim.certify:
        _final(kin, q, L, l, r, c_l, c_r, lim.res, end)
        return End(end, FINAL, q, zero), n_tr
    if kin.t + T_end > lim.t_stop:
        tau = lim.t_stop - kin.t
        h_end, T_end = at_time(L, tau, h_end, T_end), tau
        kind, pair = LIMIT, ST_T_MAX
    if lim.record:
        n_tr = _samples(C, kin, q, L, c_l, c_r, T_end, h_end, end, tr, n_tr)
    _place(C, kin, q, L, c_l, c_r, T_end, h_end, end)
    if kind != LIMIT and pair != q:         # the entering pair exactly at its entry gap
        end.x[H, pair] = entry_gap(S, pair)
    return End(State(kin.t + T_end, end.x, end.f), kind, pair, zero), n_tr


@jit
def _samples(C, kin, q, L, c_l, c_r, T_end, h_end, end, tr, n_tr):
    """States at equal times along the phase, its start included and its end excluded."""
    n = max(1, min(MAX_SAMPLES, int(math.ceil(T_end / SAMPLE_DT))))
    h_prev, T_prev = L.h0, 0.0
    for j in range(n):
        tau = T_end * j / n
        if j > 0 and h_end != L.h0:
            h_prev = solve(L, 1.0, 0.0, tau, h_prev, T_prev, h_end, T_end)[0]
            T_prev = tau
        _place(C, kin, q, L, c_l, c_r, tau, h_prev, end)
        n_tr = put_state(tr, n_tr, kin.t + tau, end.x[H], end.x[V])
    return n_tr
