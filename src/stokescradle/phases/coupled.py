"""Two or more pairs in their films: the reduced system dh/dt = -v(h), integrated with located events.

With the invariants K fixed by the phase start (:mod:`stokescradle.system.coupling`), the speeds
are functions of the gaps, v = (K + A u(h)) / St, and only the gaps are integrated (Dormand-Prince
5(4), :mod:`stokescradle.integrate`; a glued pair's gap is a constant component).  Events,
located on each step's interpolant, three per pair (event 3p + j): j = 0 its film edge (leaving,
or entering from outside), j = 1 its contact gap (h_p = h_crit(v_p(h)), closing; outside its
film only a roughness gap above the film), j = 2 for a glued pair its contact force turning
tensile (:func:`stokescradle.system.coupling.contact_force`).  The same system integrates the 1-D
phases when ``pairs="integrate"`` (for comparison): each step then asks
:func:`stokescradle.phases.pair.sealed` whether the moving pair's fate is sealed (a stall), at
which point the exact phase takes over.

The end is certain (FINAL) when every run of consecutive pairs in their films (a *cluster*;
pairs out of their films transmit no force, so clusters move independently) is certain to come
to rest, and no pair out of its film can ever enter it.  For a cluster with band matrix A_c and
invariants K_c, u* = -A_c^-1 K_c and W = (u - u*)^T A_c (u - u*) = St**2 v^T A_c^-1 v (twice its
relative kinetic energy, times St**2) never increases, so u stays in that ellipse, whose bounding
box is u*_p -/+ sqrt(W (A_c^-1)_pp).  If the box lies inside every film of the cluster (u < 0) and
beyond every contact gap, with h_crit taken at the largest speed sqrt(W A_pp) / St that W allows,
no contact and no exit can ever happen and the cluster comes to rest at u*.  A pair o out of its
film, between clusters c1 and c2, then closes at the final speed c_o (the two clusters' centres of
mass move uniformly) and its gap is h_o - c_o t - sum(beta_k dh_k) - sum(gamma_k dh_k) with
beta_k, gamma_k the shares of c1's mass left of pair k and of c2's right of it: with c_o <= 0 and
the largest gaps the boxes allow, it never enters if that bound stays beyond its entry gap.
For three equal spheres this is the certificate of Davis's K1, K2 with E = v12**2 + v12 v23 + v23**2.

With capillary bridges (``Reduced.cap``) the speeds drift, v = (K + A u(h)) / St + (t - t0) A c / St,
and the time is an argument of the right-hand side and the events.  A cluster whose pairs all
have bridges has no rest point u* (the bridges pull its gaps shut) but the Lyapunov function
L = St E / 2 + sum c h: it is held for ever when L cannot reach any film edge (:func:`_held`),
and ends as one body at its centre of mass's speed; a neighbour pair out of its film then closes
at the difference of the clusters' centre-of-mass speeds, computed from the speeds directly
(:func:`_reach`), since its own invariant drifts with theirs.  A cluster with bridges on some
pairs only is not certified until those are shut (glued) or gone.
"""
import math
from collections import namedtuple

import numpy as np

from ..integrate import dense, dopri
from ..integrate.events import N_SAMPLES, brackets_for, events_for, scratch
from ..jit import borrow, hot, inline, jit
from ..layout import ALPHA, CAP, HF, H_MIN, C_E, INV_PG, Scene
from ..state import (CONTACT, FINAL, GLUE, H, INS, LIMIT, RELEASE, SEALED, SEPARATE, ST_MAX_STEPS,
                     ST_STEP_SIZE, ST_T_MAX, TOUCH, V, End, State, copy_into, n_inside)
from ..system.contact import contact_gap, entry_gap, h_crit
from ..system.coupling import (CD, CL, CR, GA, GB, NXT, PRV, Coupling, contact_force, drift, film_u,
                               velocities)
from .pair import sealed
from .record import put_state

#: the reduced system of one phase: scene, coupling, invariants, the state's flags, the gaps and
#: speeds at its start (``x0``, the base of the speeds, :func:`stokescradle.system.coupling.velocities`); ``vdep``: a
#: criterion depends on the speed (glass transition, elastohydrodynamic), else the contact gaps are
#: h_min, where u is the row U_HMIN of ``vec``, whose rows U, VEL are scratch for the speeds;
#: ``t0`` the phase's start and ``cap`` whether a capillary bridge pulls an active pair, the
#: speeds then drifting at the rates of row DRIFT (:func:`stokescradle.system.coupling.drift`)
Reduced = namedtuple("Reduced", "S C K f x0 vdep vec t0 cap")
#: the integrator's arrays, allocated once per run (n pairs): stages, interpolant, the rows of
#: ``vec`` (below), event scratch, signs and codes, clusters
Work = namedtuple("Work", "K Q vec ev signs armed clus")
(Y, Y_NEW, TMP, F1, U, VEL, U_HMIN, USTAR, DINV, DIAG, SUB, C_OUT, ENERGY, DRIFT, PULL,
 PULLED) = range(16)
TINY = 1e-300
#: :func:`_advance` ended at an event (the other kinds are those of :class:`stokescradle.state.End`)
EVENT = -1
#: rejected tries of one step after which the step size has failed (a step that cannot be taken)
MAX_REJECTED = 60


@jit
def new_work(n):
    return Work(np.empty((7, n)), np.empty((n, 4)), np.zeros((16, n)), scratch(3 * n, n), np.empty(3 * n),
                np.zeros(3 * n, np.int64), np.empty(n, np.int64))


@inline
def _speeds(R, t, h, v):
    """The speeds at gaps h and time t into ``v``: the invariants' relation, plus the bridges'
    drift since the phase's start (:mod:`stokescradle.system.coupling`)."""
    velocities(R.S, R.C, R.f, R.x0[H], R.x0[V], h, R.vec[U], v)
    if R.cap:
        dt = t - R.t0
        for p in range(v.size):
            v[p] += dt * R.vec[DRIFT, p]


@hot
def speeds(R, t, h, v):
    """:func:`_speeds` compiled once: for the events, the end states and the samples, so that
    numba's inlining copies it into the right-hand side alone (each copy costs compile time)."""
    _speeds(R, t, h, v)


@inline
def rhs(R, t, y, out):
    v = R.vec[VEL]
    _speeds(R, t, y, v)
    for p in range(v.size):
        out[p] = -v[p]


@inline
def event_value(R, k, t, y):
    """Event k = 3p + j at (t, gaps y) (module docstring; positive before it)."""
    p, j = k // 3, k % 3
    if j == 0:
        return y[p] - R.S.P[HF, p]
    if j == 1 and not R.vdep:
        return y[p] - R.S.P[H_MIN, p]
    if j == 1 and R.f[INS, p] == 0:
        return y[p] - R.S.P[H_MIN, p]
    v = R.vec[VEL]
    speeds(R, t, y, v)
    if j == 1:
        return y[p] - contact_gap(R.S, p, True, v[p])
    return contact_force(R.S, R.C, R.f, p, y, v)


step, initial_step = dopri.dopri_for(rhs)
start_signs, first_crossing, update_signs = events_for(event_value)
_brackets = brackets_for(event_value)


# For callers in Python (stokescradle.scipy_stepper), top-level functions: numba keys the cache
# entry of a closure on its captured values, and a captured compiled function pickles with an id
# drawn afresh in every process, so a closure called from Python would be compiled again in every
# process (and its cache grow by one entry each time).
@jit
def signs_at_start(R, t, y, fy, armed, signs, W):
    """:func:`start_signs` of the events of the phase ``R``."""
    return start_signs(R, t, y, fy, armed, signs, W)


@jit
def signs_after_step(R, t, y, armed, signs, atol, rtol):
    """:func:`update_signs` of the events of the phase ``R``."""
    update_signs(R, t, y, armed, signs, atol, rtol)


@jit
def brackets(R, t0, h, ss, ys, armed, signs, atol, rtol, out):
    """The sampled crossings of the events of the phase ``R`` along a step
    (:func:`stokescradle.integrate.events.brackets_for`)."""
    _brackets(R, t0, h, ss, ys, armed, signs, atol, rtol, out)


@hot
def arm(R, armed):
    """Codes of the events (:mod:`stokescradle.integrate.events`: direction + 2, plus 10 times the
    gap's index + 1 when the event is that gap less a constant): a pair inside its film may leave
    it (opening) or reach its contact gap (closing); a pair outside may enter it, or, if its
    roughness gap lies outside the film, make contact in the air; a glued pair pushed by a
    neighbour may come free."""
    for p in range(R.f.shape[1]):
        affine = 10 * (p + 1)
        if R.f[GLUE, p] != 0:
            armed[3 * p], armed[3 * p + 1] = 0, 0
            armed[3 * p + 2] = 1 if R.C.ci[GA, p] >= 0 or R.C.ci[GB, p] >= 0 else 0
            continue
        armed[3 * p + 2] = 0
        if R.f[INS, p] != 0:
            armed[3 * p], armed[3 * p + 1] = 3 + affine, 1 + (0 if R.vdep else affine)
        else:
            armed[3 * p] = 1 + affine
            armed[3 * p + 1] = 1 + affine if R.S.P[H_MIN, p] > R.S.P[HF, p] else 0


@jit
def reduced(S, C, K, kin, W):
    """The reduced system of the phase that starts at ``kin`` (invariants ``K`` already taken)."""
    vdep = False
    for p in range(kin.x.shape[1]):
        vdep = vdep or S.P[INV_PG, p] > 0.0 or S.P[C_E, p] > 0.0
        W.vec[U_HMIN, p] = film_u(S, p, max(S.P[H_MIN, p], TINY))
    cap = drift(S, C, kin.f, W.vec[PULL], W.vec[DRIFT])
    return Reduced(S, C, K, kin.f, kin.x, vdep, W.vec, kin.t, cap)


@jit
def lend(R):
    """``R`` as views without reference counts (:func:`stokescradle.jit.borrow`): for the
    compiled loop of a call whose arguments own its arrays, never to be returned from it."""
    S, C = R.S, R.C
    return Reduced(Scene(S.St, borrow(S.P), borrow(S.w)), Coupling(borrow(C.cf), borrow(C.ci)), borrow(R.K),
                   borrow(R.f), borrow(R.x0), R.vdep, borrow(R.vec), R.t0, R.cap)


@jit
def lend_work(W):
    """``W`` likewise (:func:`lend`)."""
    return Work(borrow(W.K), borrow(W.Q), borrow(W.vec), borrow(W.ev), borrow(W.signs), borrow(W.armed),
                borrow(W.clus))


@jit
def event_end(R, kin, k, t, y, out):
    """The End of event k at (t, y) (written into ``out``); a film edge or roughness gap is put
    exactly at its value."""
    p, j = k // 3, k % 3
    end = copy_into(kin, out)
    n = kin.x.shape[1]
    for q in range(n):
        end.x[H, q] = y[q]
    speeds(R, t, end.x[H], end.x[V])
    inside = kin.f[INS, p] != 0
    if j == 0:
        end.x[H, p], kind = R.S.P[HF, p], (SEPARATE if inside else TOUCH)
    elif j == 1:
        kind = CONTACT
        if not (inside and R.vdep):
            end.x[H, p] = R.S.P[H_MIN, p]
    else:
        kind = RELEASE
    return End(State(t, end.x, end.f), kind, p, 0.0)


@inline
def _in_film(R, p):
    return p >= 0 and R.f[GLUE, p] == 0 and R.f[INS, p] != 0


@hot
def clusters(R, W):
    """The clusters of the phase (module docstring): ``W.clus[p]`` the first pair of p's cluster
    (-1 if p is out of its film or glued); per pair the LDL^T factors of its cluster's band matrix
    (rows DIAG, SUB), u* (USTAR) and (A_c^-1)_pp (DINV); for a pair out of its film, its final
    speed (C_OUT); at a cluster's first pair, PULLED: 1 if a bridge pulls every pair of the
    cluster, -1 if it pulls some, 0 if none (:func:`_held`)."""
    cf, ci, x = R.C.cf, R.C.ci, W.vec
    n = R.f.shape[1]
    for p in range(n):
        W.clus[p] = -1
    for p in range(n):
        if not _in_film(R, p) or _in_film(R, ci[PRV, p]):
            continue
        q, prev, some, every = p, -1, False, True  # forward sweep: pivots, multipliers, L^-1 (-K)
        while _in_film(R, q):
            W.clus[q] = p
            some, every = some or x[PULL, q] != 0.0, every and x[PULL, q] != 0.0
            if prev < 0:
                x[DIAG, q], x[SUB, q], x[USTAR, q] = cf[CD, q], 0.0, -R.K[q]
            else:
                x[SUB, q] = cf[CR, prev] / x[DIAG, prev]
                x[DIAG, q] = cf[CD, q] - x[SUB, q] * cf[CR, prev]
                x[USTAR, q] = -R.K[q] - x[SUB, q] * x[USTAR, prev]
            prev, q = q, ci[NXT, q]
        x[PULLED, p] = (1.0 if every else -1.0) if some else 0.0
        e, nextp, q = 0.0, -1, prev              # backward sweep: u*, and the pivots from below
        while q >= 0 and W.clus[q] == p:
            z = x[USTAR, q] / x[DIAG, q]
            if nextp >= 0:
                z -= cf[CR, q] * x[USTAR, nextp] / x[DIAG, q]
                e = cf[CD, q] - cf[CR, q] * cf[CR, q] / e
            else:
                e = cf[CD, q]
            x[DINV, q] = 1.0 / (x[DIAG, q] + e - cf[CD, q])
            x[USTAR, q] = z
            nextp, q = q, ci[PRV, q]
    for o in range(n):
        if R.f[GLUE, o] == 0 and R.f[INS, o] == 0:
            s = R.K[o]
            if _in_film(R, ci[PRV, o]):
                s += cf[CL, o] * x[USTAR, ci[PRV, o]]
            if _in_film(R, ci[NXT, o]):
                s += cf[CR, o] * x[USTAR, ci[NXT, o]]
            x[C_OUT, o] = s / R.S.St


@hot
def _boxed(R, p, E, x, ztol):
    """Whether pair p's box (module docstring) lies inside its film and beyond its contact gap,
    for its cluster's E = v^T A_c^-1 v: -1 if not, else 0, or, where its rest point u* is its
    film edge to within ``ztol`` (the box then reaching past it), |u*| / St: the pair rests at its
    edge, counted inside, a decisive zero of the rule of :mod:`stokescradle.machine`."""
    if E == 0.0:                                 # at rest: a fixed point, nothing ever happens
        return 0.0
    r = R.S.St * math.sqrt(E * x[DINV, p])
    zero = 0.0
    if not x[USTAR, p] + r < 0.0:
        if not abs(x[USTAR, p]) <= ztol:
            return -1.0
        zero = max(abs(x[USTAR, p]) / R.S.St, TINY)
    if not R.vdep:
        return zero if x[USTAR, p] - r > x[U_HMIN, p] else -1.0
    hc = max(h_crit(R.S, p, math.sqrt(E * R.C.cf[CD, p])), TINY)
    return zero if x[USTAR, p] - r > film_u(R.S, p, hc) else -1.0


@jit
def _mass(w):
    return np.inf if w == 0.0 else 1.0 / w


@inline
def _span(R, c, W):
    """The spheres lo..hi of cluster c: its active pairs' bodies, glued pairs at its ends too."""
    ci = R.C.ci
    q = c
    while ci[NXT, q] >= 0 and W.clus[ci[NXT, q]] == c:
        q = ci[NXT, q]
    lo_s, hi_s = c, q + 1
    while lo_s > 0 and R.f[GLUE, lo_s - 1] != 0:
        lo_s -= 1
    while hi_s < R.f.shape[1] and R.f[GLUE, hi_s] != 0:
        hi_s += 1
    return lo_s, hi_s


@hot
def _reach(R, c, o, y, v, W):
    """(reach, shift) of cluster c next to the pair o out of its film (on its left if c < o): the
    most its internal motion can move its end sphere towards that pair, the sum of mass shares
    times the largest opening each of its gaps can still make (the chord bound of concave Phi on
    the box; the film edge for a cluster its bridges hold, :func:`_held`); and
    the sum of the shares times the speeds v, the end sphere's speed relative to the cluster's
    centre of mass (towards the pair), which is its final speed's difference."""
    if c < 0:
        return 0.0, 0.0
    S, x, left = R.S, W.vec, c < o
    lo_s, hi_s = _span(R, c, W)
    total = 0.0
    for i in range(lo_s, hi_s + 1):
        total += _mass(S.w[i])
    acc, shift, part = 0.0, 0.0, 0.0
    for p in range(lo_s, hi_s):
        part += _mass(S.w[p])
        if R.f[GLUE, p] != 0:
            continue
        share = part / total if left else (1.0 if total == np.inf else (total - part) / total)
        shift += share * v[p]
        if x[PULLED, c] != 0.0:
            acc += share * (S.P[HF, p] - y[p])
            continue
        phi_now = film_u(S, p, y[p]) / S.P[ALPHA, p]
        phi_hi = min((x[USTAR, p] + S.St * math.sqrt(x[ENERGY, c] * x[DINV, p])) / S.P[ALPHA, p], 0.0)
        room = S.P[HF, p] - y[p]
        if phi_now < 0.0:
            room = max(0.0, room * (1.0 - phi_hi / phi_now))
        acc += share * room
    return acc, shift


@hot
def _held(R, c, E, y, res, W):
    """Whether the bridges of cluster c hold it for ever: with L = St E / 2 + sum_q c_q h_q over
    the pairs q of its spheres, glued ones too (its relative kinetic energy plus the bridges'
    potential), dL/dt = -sum_q F_film,q v_q <= 0 between contacts, contacts (e_dry <= 1) and
    resting contacts do not raise it, and no gap falls below its roughness gap; so pair p can
    reach its film edge only if L - sum_q c_q h_min,q >= c_p (hf_p - h_min,p).  If that fails
    for every p (by a margin ``res``, the resolution of the state), no bridge ever breaks and the
    cluster ends as one body, its pairs shut, at its centre of mass's speed (module docstring).
    A pair of the cluster without a bridge (c_q = 0) could leave with any energy: not held."""
    S = R.S
    lo_s, hi_s = _span(R, c, W)
    excess, barrier = 0.5 * S.St * E, np.inf
    for q in range(lo_s, hi_s):
        if R.f[INS, q] == 0 or S.P[CAP, q] == 0.0:
            return False
        excess += S.P[CAP, q] * (y[q] - S.P[H_MIN, q])
        barrier = min(barrier, S.P[CAP, q] * (S.P[HF, q] - S.P[H_MIN, q]))
    return excess < barrier * (1.0 - max(res, 1e-12))


@hot
def at_rest(R, y, v, res, W):
    """The certificate of the module docstring at gaps y, speeds v (a final speed of at most
    ``res`` is zero): -1 if it does not hold, else the largest speed it took as zero (0: none)."""
    ci, x = R.C.ci, W.vec
    n = R.f.shape[1]
    zero = 0.0
    for p in range(n):                           # E of each cluster, by its LDL^T factors
        if W.clus[p] == p:
            z, E, q, fastest = 0.0, 0.0, p, 0.0
            while q >= 0 and W.clus[q] == p:
                z = v[q] - (x[SUB, q] * z if q != p else 0.0)
                E += z * z / x[DIAG, q]
                fastest = max(fastest, abs(v[q]))
                q = ci[NXT, q]
            if x[PULLED, p] != 0.0:              # held by its bridges, or not yet certain
                if x[PULLED, p] < 0.0 or not _held(R, p, E, y, res, W):
                    return -1.0
                continue
            # every speed a zero of the rule: at rest, where the film forces (v f) vanish
            x[ENERGY, p] = 0.0 if fastest <= res else E
            if fastest <= res:
                zero = max(zero, fastest)
    for p in range(n):
        if W.clus[p] >= 0 and x[PULLED, W.clus[p]] == 0.0:
            z = _boxed(R, p, x[ENERGY, W.clus[p]], x, R.S.St * res)
            if z < 0.0:
                return -1.0
            zero = max(zero, z)
    for o in range(n):
        if R.f[GLUE, o] != 0 or R.f[INS, o] != 0:
            continue
        cl = W.clus[ci[PRV, o]] if _in_film(R, ci[PRV, o]) else -1
        cr = W.clus[ci[NXT, o]] if _in_film(R, ci[NXT, o]) else -1
        if (cl >= 0 and x[PULLED, cl] != 0.0) or (cr >= 0 and x[PULLED, cr] != 0.0):
            # K_o drifts: its final speed from the centres of mass' speeds
            x[C_OUT, o] = v[o] + _reach(R, cl, o, y, v, W)[1] + _reach(R, cr, o, y, v, W)[1]
        if x[C_OUT, o] > res:
            return -1.0
        if y[o] - _reach(R, cl, o, y, v, W)[0] - _reach(R, cr, o, y, v, W)[0] < entry_gap(R.S, o):
            return -1.0
    return zero


@jit
def final_speeds(R, kin, now, res, W):
    """The limit state of a certified phase: clusters and glued pairs at rest (a cluster held by
    its bridges shut, :func:`_held`), the others at their final speeds (at most ``res``: zero).
    Returns the largest speed so taken as zero."""
    zero = 0.0
    x = W.vec
    for p in range(now.x.shape[1]):
        w = 0.0 if kin.f[INS, p] != 0 or kin.f[GLUE, p] != 0 else x[C_OUT, p]
        if abs(w) <= res:
            zero, w = max(zero, abs(w)), 0.0
        now.x[V, p] = w
        if W.clus[p] >= 0 and x[PULLED, W.clus[p]] != 0.0:
            now.x[H, p], now.f[GLUE, p] = max(R.S.P[H_MIN, p], TINY), 1
    return zero


@jit
def integrated_phase(S, C, K, N, kin, lim, out, tr, n_tr, steps, nfev, W):
    """Integrate the phase that starts at ``kin`` (invariants ``K``) to its first event, a certain
    end, a sealed stall of a 1-D phase (SEALED: the machine finishes it with the exact phase), or
    a limit; the end state is written into ``out``.  ``N`` holds the tolerances and limits
    (:class:`stokescradle.machine.Numerics`), ``W`` the arrays (:func:`new_work`).  Returns
    (End, n_tr, steps, nfev)."""
    W = lend_work(W)
    R = lend(reduced(S, C, K, kin, W))
    arm(R, W.armed)
    coupled = n_inside(kin) >= 2 or R.cap        # certified by its clusters, else (1-D) by sealed()
    if coupled and lim.certify:
        clusters(R, W)
    now = copy_into(kin, out)
    y, t = W.vec[Y], kin.t
    for p in range(y.size):
        y[p] = kin.x[H, p]
    rhs(R, t, y, W.K[0])
    nfev += 1
    fire = start_signs(R, t, y, W.K[0], W.armed, W.signs, W.ev)
    if fire >= 0:
        return event_end(R, kin, fire, t, y, out), n_tr, steps, nfev
    h = N.first_step
    if not h > 0.0:
        h = initial_step(R, t, y, W.K[0], lim.t_stop - t, N.max_step, N.rtol, N.atol, W.vec[TMP], W.vec[F1])
        nfev += 1
    if lim.record:
        n_tr = put_state(tr, n_tr, t, y, kin.x[V])
    kind, code, edge = FINAL, -1, at_rest(R, y, kin.x[V], lim.res, W) if lim.certify and coupled else -1.0
    if edge < 0.0:                               # else at rest already (the limit of a chain, say)
        kind, code, t, edge, n_tr, steps, nfev = _advance(S, C, R, W, N, lim, coupled, t, h, borrow(now.x),
                                                          borrow(now.f), borrow(tr), n_tr, steps, nfev)
    if kind == EVENT:
        return event_end(R, kin, code, t, W.vec[TMP], out), n_tr, steps, nfev
    now = State(t, now.x, now.f)
    if kind == LIMIT:
        return End(now if code == ST_T_MAX else copy_into(kin, out), LIMIT, code, 0.0), n_tr, steps, nfev
    if kind == SEALED:
        return End(now, SEALED, -1, 0.0), n_tr, steps, nfev
    return End(now, FINAL, -1, max(edge, final_speeds(R, kin, now, lim.res, W))), n_tr, steps, nfev


@hot
def _advance(S, C, R, W, N, lim, coupled, t, h, x, f, tr, n_tr, steps, nfev):
    """The step loop of :func:`integrated_phase` from the gaps ``W.vec[Y]`` at t, first step h,
    its arrays lent (none is counted here, which is what makes a step cheap): writes each
    accepted step's state into (x, f) and returns (kind, code, t, edge, n_tr, steps, nfev): EVENT
    (code: the event, t its time, the state there in ``W.vec[TMP]``), FINAL (edge: the
    certificate's zero) or SEALED at the state (x, f) at t, or LIMIT with code the status."""
    y, y_new, tmp = W.vec[Y], W.vec[Y_NEW], W.vec[TMP]
    rejected = 0.0
    while True:
        if steps >= N.max_steps:
            return LIMIT, ST_MAX_STEPS, t, 0.0, n_tr, steps, nfev
        h = min(h, N.max_step, lim.t_stop - t)
        if not 10.0 * abs(np.nextafter(t, np.inf) - t) <= h < np.inf or rejected > MAX_REJECTED:
            return LIMIT, ST_STEP_SIZE, t, 0.0, n_tr, steps, nfev
        step(R, t, y, h, W.K, y_new, tmp)
        nfev += 6
        if not (dopri.finite(y_new) and dopri.finite(W.K[6])):      # a gap through zero
            h, rejected = 0.25 * h, rejected + 1.0
            continue
        err = dopri.error_norm(W.K, h, y, y_new, N.rtol, N.atol)
        if not err < 1.0:
            h, rejected = h * dopri.shrink(err), rejected + 1.0
            continue
        steps += 1
        dense.coefficients(W.K, W.Q)
        k, s = first_crossing(R, t, y, h, W.Q, W.armed, W.signs, W.ev, N.atol, N.rtol)
        if lim.record:
            n_tr = _samples(R, y, h, W.Q, k, s, t, x, tr, n_tr)
        if k >= 0:
            dense.evaluate(y, h, W.Q, s, tmp)
            return EVENT, k, t + s * h, 0.0, n_tr, steps, nfev
        update_signs(R, t + h, y_new, W.armed, W.signs, N.atol, N.rtol)
        t = t + h
        for p in range(y.size):
            y[p], W.K[0, p] = y_new[p], W.K[6, p]
        h *= dopri.grow(err, rejected)
        rejected = 0.0
        for p in range(y.size):                  # the derivative at the step's end is -v
            x[H, p], x[V, p] = y[p], -W.K[0, p]
        if lim.record:
            n_tr = put_state(tr, n_tr, t, x[H], x[V])
        edge = at_rest(R, y, x[V], lim.res, W) if lim.certify and coupled else -1.0
        if edge >= 0.0:
            return FINAL, -1, t, edge, n_tr, steps, nfev
        if lim.certify and not coupled and sealed(S, C, State(t, x, f)):
            return SEALED, -1, t, 0.0, n_tr, steps, nfev
        if t >= lim.t_stop:
            return LIMIT, ST_T_MAX, t, 0.0, n_tr, steps, nfev


@hot
def _samples(R, y, h, Q, k, s, t, x, tr, n_tr):
    """States at the sample points inside an accepted step, up to its first event (k, s); ``x``
    is scratch."""
    for j in range(1, N_SAMPLES):
        sj = j / N_SAMPLES
        if k >= 0 and sj >= s:
            break
        dense.evaluate(y, h, Q, sj, x[H])
        speeds(R, t + sj * h, x[H], x[V])
        n_tr = put_state(tr, n_tr, t + sj * h, x[H], x[V])
    return n_tr
