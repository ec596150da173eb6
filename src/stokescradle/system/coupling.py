"""Which pair is next to which, and how their speeds are coupled, once pairs are glued (compiled).

A glued pair's two spheres move as one body; the bodies of a chain are the runs of spheres joined
by glued pairs, and the other pairs (the *active* ones) each join two bodies L and R with inverse
masses W_L, W_R (in units of the first pair's reduced mass; 0 for a body holding the wall).  With
F_p = alpha_p f_p(h_p) v_p the film force of pair p (Eq. 2.2 on the force scale of the first pair,
alpha_p = (a_p / a_12)**2), Newton's law (2.1) for the bodies gives, for the active pairs,

    St dv_p/dt = W_L F_prv - (W_L + W_R) F_p + W_R F_nxt                        (2.3), (4.1)

with prv, nxt the active pairs at the far ends of L and R.  Since F_q = -d u_q/dt with
u_q = alpha_q Phi_q(h_q), this has the exact invariants

    K_p = St v_p - (A u)_p,   A_pp = W_L + W_R,  A_p,prv = -W_L,  A_p,nxt = -W_R,

a symmetric positive definite band matrix (for three equal spheres A = [[1, -1/2], [-1/2, 1]] and
K_p are the paper's K1, K2); the speeds are functions of the gaps, v = (K + A u) / St.  In a phase
where p alone is in its film, its neighbours' speeds are c - lam v_p with lam_l = W_L / A_pp and
lam_r = W_R / A_pp (1/2 for equal spheres: the centre of mass of L and R moves uniformly).

A capillary bridge (§6.1) adds to pair p's force a constant attraction c_p (layout row CAP) while
its films overlap: F_p = alpha_p f_p(h_p) v_p - c_p.  Then dK/dt = A c exactly, so the invariants
of a phase grow linearly in time, K(t) = K(t0) + (t - t0) A c, and the speeds stay algebraic in the
gaps and the time: v = v(h; t0) + (t - t0) A c / St (:func:`drift`).  Inside a body a bridge is an
internal force (it only adds to its own pair's contact force below).

A glued pair g inside a body B = (part left of g) + (part right of g), pushed by the active pairs a
and b at B's ends, carries the contact force N_g = wA F_a + wB F_b with wA = M_right / M_B,
wB = M_left / M_B, plus its own bridge's pull c_g: compressive while positive; where it would turn tensile the pair comes free
(:mod:`stokescradle.machine`).
"""
from collections import namedtuple

import numpy as np

from ..jit import hot, inline, jit
from ..layout import ALPHA, CAP, HF
from ..state import GLUE, H, INS, V
from .forces import f_jit, phi_jit, phi_step_jit as phi_step

#: rows of ``cf`` (floats) and ``ci`` (integers): A_pp, A_p,prv, A_p,nxt, lam_l, lam_r of an
#: active pair; wA, wB and the active pairs a, b at its body's ends for a glued one
Coupling = namedtuple("Coupling", "cf ci")
CD, CL, CR, LAM_L, LAM_R, WA, WB = range(7)
PRV, NXT, GA, GB = range(4)


@jit
def new_coupling(n):
    return Coupling(np.zeros((7, n)), np.full((4, n), -1, np.int64))


@jit
def _mass(w):
    return np.inf if w == 0.0 else 1.0 / w


@hot
def couple(S, f, C):
    """Fill ``C`` for the glue flags of the state flags ``f`` (module docstring)."""
    n = f.shape[1]
    cf, ci = C.cf, C.ci
    start, M = 0, 0.0
    for i in range(n + 1):
        M += _mass(S.w[i])
        if i < n and f[GLUE, i] != 0:
            continue
        W = 0.0 if M == np.inf else 1.0 / M     # the body of spheres start..i
        left, right = start - 1, (i if i < n else -1)
        if left >= 0:
            cf[CR, left] = W                    # for now: W_R of the pair to its left
            ci[NXT, left] = right               # the active pairs at this body's two ends
        if right >= 0:
            cf[CL, right] = W                   # for now: W_L of the pair to its right
            ci[PRV, right] = left
        Ml = 0.0
        for g in range(start, i):               # the glued pairs inside this body
            Ml += _mass(S.w[g])
            ci[GA, g], ci[GB, g] = left, right
            if M == np.inf:
                cf[WA, g], cf[WB, g] = 1.0, 0.0     # the wall is the last sphere: the right part
            else:
                cf[WA, g], cf[WB, g] = (M - Ml) / M, Ml / M
        start, M = i + 1, 0.0
    for p in range(n):
        if f[GLUE, p] != 0:
            cf[CD, p], cf[CL, p], cf[CR, p], ci[PRV, p], ci[NXT, p] = 0.0, 0.0, 0.0, -1, -1
            continue
        ci[GA, p], ci[GB, p], cf[WA, p], cf[WB, p] = -1, -1, 0.0, 0.0
        WL, WR = cf[CL, p], cf[CR, p]
        cf[CD, p] = WL + WR
        cf[LAM_L, p], cf[LAM_R, p] = WL / cf[CD, p], WR / cf[CD, p]
        cf[CL, p] = -WL if ci[PRV, p] >= 0 else 0.0
        cf[CR, p] = -WR if ci[NXT, p] >= 0 else 0.0


@inline
def film_u(S, p, h):
    """u_p = alpha_p Phi_p(h): the integral of pair p's film force from its film edge."""
    return S.P[ALPHA, p] * phi_jit(h, S.P[HF, p])


@inline
def band(cf, ci, u, p):
    """(A u)_p for an active pair p (``cf``, ``ci``: the coupling's arrays, taken out of its
    record once by the caller: numba counts each reference to an array read out of a record,
    docs/design.md)."""
    s = cf[CD, p] * u[p]
    left, right = ci[PRV, p], ci[NXT, p]
    if left >= 0:
        s += cf[CL, p] * u[left]
    if right >= 0:
        s += cf[CR, p] * u[right]
    return s


@hot
def fill_u(S, h, u):
    for p in range(u.size):
        u[p] = film_u(S, p, h[p])


@hot
def invariants(S, C, kin, u, K):
    """K (module docstring) of the phase that starts at ``kin``; 0 for glued pairs.  ``u`` is
    scratch, left holding u(h)."""
    h = kin.x[H]
    fill_u(S, h, u)
    for p in range(K.size):
        K[p] = 0.0 if kin.f[GLUE, p] != 0 else S.St * kin.x[V, p] - band(C.cf, C.ci, u, p)


@inline
def velocities(S, C, f, h0, v0, h, du, v):
    """v(h) = v0 + A (u(h) - u(h0)) / St into ``v`` (0 for glued pairs; ``f`` the state flags), the
    invariants K = St v0 - A u(h0) of the phase that starts at (h0, v0) written relative to its
    start: v(h0) = v0 exactly, and the difference u(h) - u(h0) is taken without cancellation
    (:func:`stokescradle.system.lubrication.phi_step`), so a state at rest stays at rest to
    round-off.  ``du`` is scratch."""
    P, cf, ci, St = S.P, C.cf, C.ci, S.St
    for p in range(v.size):
        du[p] = P[ALPHA, p] * phi_step(h0[p], h[p] - h0[p], P[HF, p])
    for p in range(v.size):
        v[p] = 0.0 if f[GLUE, p] != 0 else v0[p] + band(cf, ci, du, p) / St


@inline
def bridge(S, f, p):
    """The pull of pair p's capillary bridge (module docstring): c_p while its films overlap."""
    return S.P[CAP, p] if f[INS, p] != 0 else 0.0


@inline
def force(S, f, p, h, v):
    """The force of pair p's liquid (positive: repulsive), on the first pair's force scale: its
    film's (2.2) less its bridge's pull (``f``: the state flags)."""
    return S.P[ALPHA, p] * f_jit(h, S.P[HF, p]) * v - bridge(S, f, p)


@hot
def contact_force(S, C, f, g, h, v):
    """N_g of glued pair g (module docstring): positive while it is pushed shut."""
    N = bridge(S, f, g)
    a, b = C.ci[GA, g], C.ci[GB, g]
    if a >= 0:
        N += C.cf[WA, g] * force(S, f, a, h[a], v[a])
    if b >= 0:
        N += C.cf[WB, g] * force(S, f, b, h[b], v[b])
    return N


@jit
def bridged(S, f):
    """Whether any capillary bridge pulls (an active or a glued pair): a 1-D phase is then not
    the exact path of (5.3), nor a glued pair's contact force of one sign along it."""
    for p in range(f.shape[1]):
        if bridge(S, f, p) != 0.0:
            return True
    return False


@hot
def drift(S, C, f, c, D):
    """D = A c / St (module docstring) into ``D``, 0 for glued pairs (``c`` scratch, left holding
    the active pairs' pulls); returns whether any bridge pulls an active pair."""
    pulled = False
    for p in range(c.size):
        c[p] = 0.0 if f[GLUE, p] != 0 else bridge(S, f, p)
        pulled = pulled or c[p] != 0.0
    for p in range(c.size):
        D[p] = 0.0 if f[GLUE, p] != 0 else band(C.cf, C.ci, c, p) / S.St
    return pulled
