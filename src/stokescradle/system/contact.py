"""Rebound criteria (§3, §6.3) and the hard-sphere impulse (4.3) between any two masses (compiled).

A pair p closing at speed v > 0 inside its film makes hard contact when its gap falls to

    h_crit(v) = max(h_min, sqrt(v / Pg), c_e v**(2/5)),

the largest of its criteria that are switched on (0 = off, per pair: the scene's rows H_MIN,
INV_PG = 1/Pg, C_E, :mod:`stokescradle.layout`): roughness (6.2), glass transition (6.4), (6.6),
(6.7), elastohydrodynamic length (6.3).  Outside its film only the roughness gap acts: the glass
transition and elastohydrodynamic deformation need liquid between the spheres (docs/model.md).

The impulse of a contact of pair p (spheres p and p + 1, inverse masses w_p, w_{p+1} in units of
the first pair's reduced mass) with approach speed v_b and restitution e is
J = (1 + e) v_b / (w_p + w_{p+1}): the pair's speed becomes -e v_b and each neighbour pair closes
faster by J times the inverse mass of the sphere it shares, which for equal spheres (w = 1/2) is
exactly (4.3): v_jk + (1 + e) v_ij / 2.  A wall (w = 0) takes any impulse without moving.
"""
import math

from ..jit import hot
from ..layout import C_E, HF, H_MIN, INV_PG


@hot
def h_crit(S, p, v):
    """Contact gap of pair p inside its film closing at speed v: the largest criterion (§6.3)."""
    h = S.P[H_MIN, p]
    if v > 0.0:
        if S.P[INV_PG, p] > 0.0:
            h = max(h, math.sqrt(v * S.P[INV_PG, p]))
        if S.P[C_E, p] > 0.0:
            h = max(h, S.P[C_E, p] * v ** 0.4)
    return h


@hot
def contact_gap(S, p, inside, v):
    """Contact gap of pair p: :func:`h_crit` inside its film; outside, the roughness gap only."""
    return h_crit(S, p, v) if inside else S.P[H_MIN, p]


@hot
def entry_gap(S, p):
    """The gap at which pair p's free flight ends: its film edge, or its roughness gap if larger
    (a film thinner than h_min: contact in the air)."""
    return max(S.P[HF, p], S.P[H_MIN, p])


@hot
def impulse(S, p, v, e):
    """(4.3) for pair p with restitution e, on the pair speeds ``v`` (in place)."""
    vb = v[p]
    j = (1.0 + e) * vb / (S.w[p] + S.w[p + 1])
    v[p] = -e * vb
    if p > 0:
        v[p - 1] += j * S.w[p]
    if p + 1 < v.size:
        v[p + 1] += j * S.w[p + 1]
