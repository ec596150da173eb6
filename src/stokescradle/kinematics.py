"""The state of a collision between phases, and the velocities that the invariants give it.

Compiled (numba).  Dimensionless as in §4; pairs are numbered 0 (1-2) and 1 (2-3).

Parameters ``Params``: St, e_dry, hf23 and the rebound criteria (:mod:`stokescradle.contact`):
``h_min`` (roughness, Eq. 6.2; 0 = off), ``inv_Pg`` = 1/Pg (glass transition, Eq. 6.7; 0 = off)
and ``c_e`` (elastohydrodynamic length h_e = c_e v**0.4, Eq. 6.3; 0 = off).

State ``Kin``: time, the gaps h0 = h12, h1 = h23, the relative speeds v0 = v12, v1 = v23
(positive = closing), whether each pair's films overlap (``in0``, ``in1``: set when the films
touch, cleared when they part; a pair at its film edge is inside until it leaves), and ``glued``:
the pair held shut in resting contact or as the doublet of §6.4 (-1 = none).

Between hard contacts (4.1) has the exact invariants K = St v - A u with u = (Phi12, Phi23),
A = [[1, -1/2], [-1/2, 1]] (:mod:`stokescradle.lubrication`), so the velocities are functions of
the gaps: v = (K + A u) / St (:func:`velocities`).  With pair g glued (v_g = 0) the other pair q
moves against the doublet, (4/3) St dv_q/dt = -v_q f_q (§6.4), whose invariant is
K_q = (4/3) St v_q - Phi_q.
"""
import math
from collections import namedtuple

from .jit import jit
from .lubrication import f_scalar, phi_scalar

Params = namedtuple("Params", "St e_dry hf23 h_min inv_Pg c_e")
Kin = namedtuple("Kin", "t h0 h1 v0 v1 in0 in1 glued")
#: how a phase ended: an event of ``pair`` (TOUCH, SEPARATE, CONTACT); a certain end (FINAL: ``kin``
#: is then the limit state, ``zero`` the final speed taken as zero by the rule of
#: :mod:`stokescradle.machine`, 0 if none); the fate of an integrated 1-D phase sealed (SEALED: the
#: exact phase takes over at ``kin``); or a limit (LIMIT: ``pair`` is the status code)
End = namedtuple("End", "kin kind pair zero")
#: what a phase may do: run to ``t_stop``; end at once when its end is certain (``certify``);
#: record sampled states (``record``); ``res`` the resolution of a decisive speed
Lim = namedtuple("Lim", "t_stop certify record res")
TOUCH, SEPARATE, CONTACT, FINAL, LIMIT, SEALED = range(6)
KINDS = ("touch", "separate", "contact")
#: how a run ended: certified, or the limit that stopped it (``ambiguous`` is internal: a final
#: speed below the integrator's resolution, decided by the convergence test of the machine)
STATUS = ("certified", "t_max", "max_events", "max_steps", "chain", "quadrature", "step_size",
          "ambiguous", "zero_undecided")
(ST_CERTIFIED, ST_T_MAX, ST_MAX_EVENTS, ST_MAX_STEPS, ST_CHAIN, ST_QUADRATURE, ST_STEP_SIZE,
 ST_AMBIGUOUS, ST_ZERO_UNDECIDED) = range(len(STATUS))

f = jit(f_scalar)          # Eq. (2.2): (1 - h/hf)**2 / h inside the film, 0 outside
phi = jit(phi_scalar)      # its integral Phi from hf to h


@jit
def film(P, p):
    return 1.0 if p == 0 else P.hf23


@jit
def h_crit(P, v):
    """Contact gap of a pair inside its film closing at speed v: the largest criterion (§6.3)."""
    h = P.h_min
    if v > 0.0:
        if P.inv_Pg > 0.0:
            h = max(h, math.sqrt(v * P.inv_Pg))
        if P.c_e > 0.0:
            h = max(h, P.c_e * v ** 0.4)
    return h


@jit
def contact_gap(P, inside, v):
    """Contact gap of a pair: :func:`h_crit` inside its film; outside, only the roughness gap acts
    (the glass transition and elastohydrodynamic deformation need liquid between the spheres)."""
    return h_crit(P, v) if inside else P.h_min


@jit
def invariants(P, kin):
    """(K0, K1) of the phase that starts at ``kin`` (the glued pair's K is 0)."""
    u0, u1 = phi(kin.h0, 1.0), phi(kin.h1, P.hf23)
    if kin.glued == 1:
        return 4.0 / 3.0 * P.St * kin.v0 - u0, 0.0
    if kin.glued == 0:
        return 0.0, 4.0 / 3.0 * P.St * kin.v1 - u1
    return P.St * kin.v0 - u0 + 0.5 * u1, P.St * kin.v1 - u1 + 0.5 * u0


@jit
def velocities(P, K0, K1, glued, h0, h1):
    """(v0, v1) at gaps (h0, h1) in a phase with invariants (K0, K1)."""
    u0, u1 = phi(h0, 1.0), phi(h1, P.hf23)
    if glued == 1:
        return (K0 + u0) / (4.0 / 3.0 * P.St), 0.0
    if glued == 0:
        return 0.0, (K1 + u1) / (4.0 / 3.0 * P.St)
    return (K0 + u0 - 0.5 * u1) / P.St, (K1 + u1 - 0.5 * u0) / P.St


@jit
def with_state(kin, t, h0, h1, v0, v1):
    return Kin(t, h0, h1, v0, v1, kin.in0, kin.in1, kin.glued)


@jit
def gap(kin, p):
    return kin.h0 if p == 0 else kin.h1


@jit
def speed(kin, p):
    return kin.v0 if p == 0 else kin.v1


@jit
def inside(kin, p):
    return kin.in0 if p == 0 else kin.in1
