"""The one phase machine: which phase comes next, hard contacts, the bookkeeping, a certain end.

Compiled (numba).  A collision of a chain is a sequence of phases (:mod:`stokescradle.phases`),
each modelled with the least that is exact for it: free flight (closed form), one pair in its film
(the 1-D relation (5.3) and one quadrature), two or more in their films (the reduced system,
integrated by Dormand-Prince 5(4), or by a scipy solver as a stepper of this same loop:
:func:`machine_for`).  Between phases :func:`transition` applies what ended the phase:

* a pair's films touch or part: its ``ins`` flag (a pair whose criterion already holds where its
  films touch, e.g. v/h**2 >= Pg, makes contact at that instant);
* contact: the hard-sphere impulse (4.3) (:func:`stokescradle.system.contact.impulse`), then, in
  turn, that of any pair left at its contact gap and closing (:func:`chain`; for the glued 2-3
  doublet of §6.4 this chain is exactly Eq. 6.5).  Resting contact: a pair approaching at most
  ``v_rest`` that would be pushed shut by its neighbours' films once glued (its contact force
  positive, :mod:`stokescradle.system.coupling`) is glued at its gap by a perfectly inelastic
  impulse, the limit of its chatter; it moves with its body until a contact of its own (a
  neighbour's impulse makes it close) or until its contact force turns tensile (RELEASE), and a
  run certified at rest keeps it.  If a chain alternates between pairs with speeds shrinking
  geometrically (the inelastic collapse, e_dry < 7 - 4 sqrt 3 for three spheres), its limit, the
  pairs of the chain shut and at rest, is taken once their speeds fall below 1e-15 of the start.
  The same collapse can run across flights, which this rule does not take to its limit: in a
  long chain at low St (seven equal spheres, St 2-3, e_dry 0.9) two pairs at their contact gaps
  hit each other in turn at resting speeds, the flights between shrinking geometrically to a
  limit time, while the films around them do not push them shut; such a run ends at
  ``max_events``, ``undetermined``;
* bookkeeping: the events, each pair's speed when it first separates (``e_s``; e12_s for the 1-2
  pair) and whether, after the first contact, every pair was out of its film at once (the ``FS/``
  prefix).

Capillary bridges (``Ca`` finite, §6.1): a pair whose films overlap is pulled by its bridge
(:mod:`stokescradle.system.coupling`).  The invariants then drift linearly in time, so the
reduced system stays exact but depends on t; a 1-D phase with a bridge is no longer the path of
(5.3) and is integrated like the coupled ones (the least model that is exact there), and a
resting contact counts the bridge's pull as pushing it shut.  A cluster whose kinetic energy
plus bridge potential cannot reach any film edge ends as one body (the energy certificate of
:func:`stokescradle.phases.coupled.at_rest`), without following the contacts, ever slower,
that bring it to rest shut.

The run ends when a phase proves that nothing can happen again (FINAL): no pair closing in free
flight; the moving pair of a 1-D phase stalling in its film while no other pair comes; the
at-rest certificate of the coupled phase.  The final speeds follow exactly (from the invariants,
or for a cluster its bridges hold, from its centre of mass).

Exact zeros.  A final relative speed that is zero in exact arithmetic comes out of the arithmetic
as a few units of round-off (figure 9 at St = 8: with e_dry = 1 and equal films the pairwise
closed forms (5.13), (5.20) give v2 = v1 exactly after the 2-3 collision).  A pair closing at
such a speed would return only after ~1e15 time units.  The rule: a decisive speed (one whose
sign decides whether a pair ever returns) of magnitude at most ``res`` is zero, where

* if every phase so far was closed form or quadrature, res = 1e3 eps M (M the largest
  1 + sum(|K| + |u|) / St of the run): speeds are algebraic in the invariants and gaps, which carry
  only round-off and the quadrature's 1e-13, so the speed is zero to the arithmetic's resolution
  (certified, ``zero = "closed form"``);
* if a phase was integrated, res = 100 (rtol + atol) M, and the zero is decided by a convergence
  test (:func:`run_many`): the collision is run again with rtol and atol 1000 times smaller; if the
  decisive speed then exceeds its resolution its sign decides, if it shrank at least tenfold (or
  to the round-off resolution above) it is zero (certified, ``zero = "converged"``), otherwise the
  run is ``zero_undecided``.

Limits: ``t_max``, ``max_events`` (events recorded), ``max_steps`` (integrator steps) and the
chain length end a run that has not been certified, with the status that says which.
"""
import math
import types
from collections import namedtuple

import numpy as np

from . import layout
from .jit import inline, jit
from .phases.coupled import at_rest, clusters, integrated_phase, new_work, reduced
from .phases.free import free_phase
from .phases.pair import pair_phase
from .phases.record import put_row, put_state
from .state import (CONTACT, FINAL, GLUE, H, INS, RELEASE, SEALED, SEPARATE, ST_AMBIGUOUS, ST_CERTIFIED,
                    ST_CHAIN, ST_MAX_EVENTS, ST_ZERO_UNDECIDED, TOUCH, V, Lim, copy_into, n_inside,
                    new_state)
from .system.contact import contact_gap, impulse
from .system.coupling import (LAM_L, LAM_R, NXT, PRV, bridge, bridged, contact_force, couple, force, invariants,
                              new_coupling)

#: tolerances and limits (validated by :class:`stokescradle.params.Settings`); ``exact_pairs``:
#: 1-D phases by quadrature (True) or integrated (False, for comparison)
Numerics = namedtuple("Numerics", "rtol atol v_rest t_max max_events max_steps max_step first_step "
                                  "exact_pairs zero_factor")
#: what happened so far: contacts, the first contact, full separation, each pair's speed at its
#: first separation (``e_s``), whether a phase was integrated, the scale M of the zero rule
Book = namedtuple("Book", "n_contacts contacted full_sep e_s integrated scale")
#: what to record: the trajectory (``record``), continued to ``t_out`` after the end is certain
#: (nan: to the end)
Rec = namedtuple("Rec", "record t_out")
#: the buffers of one run: states (two to alternate, the final phase's start, the final state),
#: the coupling, the invariants (row 0) and u (row 1), the integrator's arrays
Buffers = namedtuple("Buffers", "cur nxt first final C Ku W")
#: one run; ``n_events``, ``n_states``, ``n_phases`` are the rows written to (or, beyond their
#: length, wanted by) the caller's logs; ``final`` the limit state (or the state at the limit)
Run = namedtuple("Run", "status full_sep n_contacts t_end nfev steps zero decisive scale n_events "
                        "n_states n_phases final e_s")
PHASE_KINDS = ("free", "pair", "glued", "coupled")
FREE, PAIR, GLUED, COUPLED = range(4)
MODELS = ("closed form", "quadrature", "DOP54", "scipy")
CLOSED, QUADRATURE, DOP54, SCIPY = range(4)
ZERO_RULES = ("", "closed form", "converged")
RUNNING = -1
#: the runs of :func:`run_many`'s convergence test: as asked, 1000 times tighter, with a finer zero rule
FIRST, TIGHTER, FINER = range(3)
MAX_CHAIN = 100_000
EPS = 2.220446049250313e-16


@jit
def new_buffers(n):
    return Buffers(new_state(n), new_state(n), new_state(n), new_state(n), new_coupling(n), np.zeros((2, n)),
                   new_work(n))


@jit
def phase_kind(kin):
    k = n_inside(kin)
    if k == 0:
        return FREE
    if k >= 2:
        return COUPLED
    for p in range(kin.x.shape[1]):
        if kin.f[GLUE, p] != 0:
            return GLUED
    return PAIR


@jit
def at_contact(S, kin, r):
    """Pair r is closing at (or, to rounding, past) its contact gap, or glued and pushed."""
    v = kin.x[V, r]
    if v <= 0.0:
        return False
    return kin.f[GLUE, r] != 0 or kin.x[H, r] <= contact_gap(S, r, kin.f[INS, r] != 0, v) * (1.0 + 1e-12)


@jit
def _pushed_shut(S, C, kin, p):
    """Whether pair p, glued after a perfectly inelastic impulse, would be pushed shut: its contact
    force lam_l F_prv + lam_r F_nxt with the neighbours' speeds after that impulse (:func:`impulse`
    with e = 0 adds v_p w / (w_p + w_p+1) to an adjacent pair), plus its own bridge's pull."""
    j = kin.x[V, p] / (S.w[p] + S.w[p + 1])
    N = bridge(S, kin.f, p)
    l, r = C.ci[PRV, p], C.ci[NXT, p]
    if l >= 0:
        N += C.cf[LAM_L, p] * force(S, kin.f, l, kin.x[H, l], kin.x[V, l] + (j * S.w[p] if l == p - 1 else 0.0))
    if r >= 0:
        N += C.cf[LAM_R, p] * force(S, kin.f, r, kin.x[H, r],
                                    kin.x[V, r] + (j * S.w[p + 1] if r == p + 1 else 0.0))
    return N > 0.0


@jit
def _collapse(S, v, lo, hi):
    """The limit of an inelastic collapse among pairs lo..hi (speeds ``v``, in place): their spheres
    at one speed (the block's centre of mass), the pairs just outside the block by momentum."""
    M, acc, part, total = 0.0, 0.0, 0.0, 0.0
    for i in range(lo, hi + 2):
        M += np.inf if S.w[i] == 0.0 else 1.0 / S.w[i]
    for p in range(lo, hi + 1):              # u_lo - U: the mass right of each pair times its speed
        part += np.inf if S.w[p] == 0.0 else 1.0 / S.w[p]
        acc += v[p] * (1.0 if M == np.inf else (M - part) / M)
        total += v[p]
    if lo > 0:
        v[lo - 1] += acc                     # u_{lo-1} - U = v_{lo-1} + (u_lo - U)
    if hi + 1 < v.size:
        v[hi + 1] += total - acc             # U - u_{hi+2} = v_{hi+1} + (U - u_{hi+1})
    for p in range(lo, hi + 1):
        v[p] = 0.0


@jit
def _come_to_rest(S, kin, p):
    """Pair p glued at a resting contact: by (4.3) with e_dry = 0 if both its spheres are free; if
    one belongs to a glued block, the whole block and p come to one speed (:func:`_collapse`, the
    limit of the chain of such contacts between p and the block's pairs, which would otherwise
    rebound the block's pairs as doublets of §6.4 at speeds below v_rest, without end)."""
    lo, hi = p, p
    while lo > 0 and kin.f[GLUE, lo - 1] != 0:
        lo -= 1
    while hi + 1 < kin.x.shape[1] and kin.f[GLUE, hi + 1] != 0:
        hi += 1
    if lo == hi:                             # the same limit; (4.3) keeps the free pair's rounding
        impulse(S, p, kin.x[V], 0.0)
    else:
        _collapse(S, kin.x[V], lo, hi)
    kin.x[V, p] = 0.0
    kin.f[GLUE, p] = 1


@jit
def _next_at_contact(S, kin, p):
    n = kin.x.shape[1]
    for q in (p + 1, p - 1):
        if 0 <= q < n and at_contact(S, kin, q):
            return q
    for q in range(n):
        if at_contact(S, kin, q):
            return q
    return -1


@jit
def chain(S, C, v_rest, kin, p, ev, n_ev):
    """(4.3) at pair p, then at any pair left at its contact gap and closing, in turn (module
    docstring); ``kin`` is changed in place, ``C`` follows its glue.  Returns (n_ev, contacts,
    ended): ``ended`` is False if the chain was still going after MAX_CHAIN contacts."""
    v = kin.x[V]
    start, lo, hi = 0.0, p, p
    for q in range(v.size):
        start = max(start, abs(v[q]))
    for k in range(1, MAX_CHAIN + 1):
        lo, hi = min(lo, p), max(hi, p)
        if kin.f[GLUE, p] == 0 and v[p] <= v_rest and _pushed_shut(S, C, kin, p):
            _come_to_rest(S, kin, p)         # resting contact: glued, with the block it joins
        else:
            impulse(S, p, v, S.P[layout.E_DRY, p])
            kin.f[GLUE, p] = 0
        couple(S, kin.f, C)
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(CONTACT))
        big = 0.0
        for q in range(lo, hi + 1):
            big = max(big, abs(v[q]))
        if hi > lo and big <= 1e-15 * start:     # inelastic collapse: its limit
            _collapse(S, v, lo, hi)
            return n_ev, k, True
        p = _next_at_contact(S, kin, p)
        if p < 0:
            return n_ev, k, True
    return n_ev, MAX_CHAIN, False


@jit
def _contacts(S, C, N, kin, p, book, ev, n_ev):
    n_ev, n, ended = chain(S, C, N.v_rest, kin, p, ev, n_ev)
    book = Book(book.n_contacts + n, True, book.full_sep, book.e_s, book.integrated, book.scale)
    return book, n_ev, RUNNING if ended else ST_CHAIN


@jit
def _releases(S, C, kin, ev, n_ev):
    """Glued pairs whose contact force is tensile come free (their gap and speed unchanged)."""
    changed = True
    while changed:
        changed = False
        for g in range(kin.x.shape[1]):
            if kin.f[GLUE, g] != 0 and contact_force(S, C, kin.f, g, kin.x[H], kin.x[V]) < 0.0:
                kin.f[GLUE, g] = 0
                couple(S, kin.f, C)
                n_ev = put_row(ev, n_ev, kin.t, float(g), float(RELEASE))
                changed = True
    return n_ev


@jit
def transition(S, C, N, end, book, ev, n_ev):
    """Apply what ended a phase (module docstring) to ``end.kin`` (in place); ``C`` follows its
    glue.  Returns (book, n_ev, status); status is RUNNING while the run goes on."""
    kin, p, status = end.kin, end.pair, RUNNING
    couple(S, kin.f, C)
    if end.kind == TOUCH:
        kin.f[INS, p] = 1
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(TOUCH))
        if at_contact(S, kin, p):
            book, n_ev, status = _contacts(S, C, N, kin, p, book, ev, n_ev)
    elif end.kind == SEPARATE:
        kin.f[INS, p] = 0
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(SEPARATE))
        if math.isnan(book.e_s[p]):
            book.e_s[p] = -kin.x[V, p]
        out = True
        for q in range(kin.x.shape[1]):
            out = out and kin.f[INS, q] == 0
        book = Book(book.n_contacts, book.contacted, book.full_sep or (book.contacted and out), book.e_s,
                    book.integrated, book.scale)
    elif end.kind == CONTACT:
        book, n_ev, status = _contacts(S, C, N, kin, p, book, ev, n_ev)
    elif end.kind == RELEASE:
        kin.f[GLUE, p] = 0
        couple(S, kin.f, C)
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(RELEASE))
    elif end.kind == FINAL:
        status = ST_AMBIGUOUS if end.zero > 0.0 and book.integrated else ST_CERTIFIED
    elif end.kind != SEALED:
        status = p
    if status == RUNNING:
        n_ev = _releases(S, C, kin, ev, n_ev)
    if status == RUNNING and n_ev > N.max_events:
        status = ST_MAX_EVENTS
    return book, n_ev, status


@jit
def resolution(S, C, N, kin, book, Ku):
    """(res, book): the resolution of a decisive speed (module docstring) and the updated scale;
    ``Ku`` (2, n) is scratch, left holding the invariants and u of ``kin``."""
    invariants(S, C, kin, Ku[1], Ku[0])
    M = 1.0
    for p in range(kin.x.shape[1]):
        M += (abs(Ku[0, p]) + abs(Ku[1, p])) / S.St
    book = Book(book.n_contacts, book.contacted, book.full_sep, book.e_s, book.integrated,
                max(book.scale, M))
    if book.integrated:
        return N.zero_factor * (N.rtol + N.atol) * book.scale, book
    return 1e3 * EPS * book.scale, book


@jit
def begin(S, kin, C, N, ev):
    """(book, n_ev, status) at t = 0 for the initial state ``kin`` (gaps, speeds, glue): a pair is
    inside its film if its gap is at most its film (a touch at t = 0), and a criterion met there
    (Pg <= 1) makes contact at once."""
    n = kin.x.shape[1]
    n_ev = np.int64(0)
    for p in range(n):
        kin.f[INS, p] = 1 if kin.x[H, p] <= S.P[layout.HF, p] else 0
        if kin.f[INS, p] != 0:
            n_ev = put_row(ev, n_ev, 0.0, float(p), float(TOUCH))
    couple(S, kin.f, C)
    book = Book(np.int64(0), False, False, np.full(n, np.nan), False, 1.0)
    status = RUNNING
    for p in range(n):
        if status == RUNNING and at_contact(S, kin, p):
            book, n_ev, status = _contacts(S, C, N, kin, p, book, ev, n_ev)
    if status == RUNNING:
        n_ev = _releases(S, C, kin, ev, n_ev)
    return book, n_ev, status


@jit
def summary(final, kin, book, status, decisive, nfev, steps, n_ev, n_tr, n_ph):
    """The :data:`Run` of a run that ended with ``status`` (``final``: the limit state)."""
    return Run(status, book.full_sep, book.n_contacts, final.t if status == ST_CERTIFIED else kin.t, nfev,
               steps, 1 if decisive > 0.0 else 0, decisive, book.scale, n_ev, n_tr, n_ph, final, book.e_s)


@jit
def _merged(r, r2, status, zero):
    """Run r2 with the work of both runs and the given status and zero rule."""
    return Run(status, r2.full_sep, r2.n_contacts, r2.t_end, r.nfev + r2.nfev, r.steps + r2.steps, zero,
               r2.decisive, r2.scale, r2.n_events, r2.n_states, r2.n_phases, r2.final, r2.e_s)


@jit
def converged(r, r2):
    """The convergence test (module docstring): ``r`` ended ambiguous, ``r2`` is the same run with
    tolerances 1000 times tighter.  Returns (run, resolved): ``resolved`` when r2 was ambiguous too
    but its decisive speed did not shrink, a real speed that a third run must let decide."""
    if r2.status != ST_AMBIGUOUS:
        return _merged(r, r2, r2.status, r2.zero), False
    if r2.decisive <= 0.1 * r.decisive or r2.decisive <= 1e3 * EPS * r2.scale:
        return _merged(r, r2, np.int64(ST_CERTIFIED), np.int64(2)), False
    return _merged(r, r2, np.int64(ST_ZERO_UNDECIDED), np.int64(0)), r2.decisive <= 10.0 * r.decisive


@jit
def tighter(N):
    return Numerics(max(N.rtol / 1000.0, 100.0 * EPS), max(N.atol / 1000.0, 1e-300), N.v_rest,
                    N.t_max, N.max_events, N.max_steps, N.max_step, N.first_step, N.exact_pairs, N.zero_factor)


@jit
def finer(N, decisive, scale):
    """N with the zero rule's resolution below a tenth of ``decisive``: a speed that the
    convergence test found resolved (steady under tighter tolerances) decides by its sign."""
    factor = min(N.zero_factor, 0.1 * decisive / ((N.rtol + N.atol) * scale))
    return Numerics(N.rtol, N.atol, N.v_rest, N.t_max, N.max_events, N.max_steps, N.max_step, N.first_step,
                    N.exact_pairs, factor)


#: the stepper of the phases that need one, and its entry in MODELS: globals of :func:`attempt`,
#: so that the compiled loop is cached (numba cannot cache a closure over a compiled function)
#: and :func:`machine_for` can run the same loop in Python with another stepper
stepper_phase, STEPPER = integrated_phase, DOP54


@inline
def attempt(S, pairs, N, rec, ev, tr, ph, B):
    """One run of the chain with parameters ``S`` and initial state from its rows ``pairs`` to a
    certified end or a limit; with ``rec.record`` the final phase is recorded once more, to
    ``rec.t_out``, after the end is certain."""
    kin = layout.initial(pairs, B.cur)
    book, n_ev, status = begin(S, kin, B.C, N, ev)
    spare = B.nxt
    n_tr, n_ph, steps, nfev = np.int64(0), np.int64(0), np.int64(0), np.int64(0)
    final, decisive, handed, replay = copy_into(kin, B.final), 0.0, False, False
    first = B.first
    while status == RUNNING or replay:
        res, book = resolution(S, B.C, N, kin, book, B.Ku)
        lim = Lim(N.t_max, True, rec.record, res)
        if replay:
            kin, lim = first, Lim(rec.t_out if rec.t_out > final.t else final.t, False, True, 0.0)
        elif rec.record:
            first = copy_into(kin, B.first)
        n_first, kind = n_tr, phase_kind(kin)
        couple(S, kin.f, B.C)
        if kind == FREE:
            end, n_tr = free_phase(S, kin, lim, spare, tr, n_tr)
            used = CLOSED
        elif kind != COUPLED and (handed or (N.exact_pairs and not bridged(S, kin.f))):
            end, n_tr = pair_phase(S, B.C, kin, lim, spare, tr, n_tr)
            used = QUADRATURE
        else:
            invariants(S, B.C, kin, B.Ku[1], B.Ku[0])
            end, n_tr, steps, nfev = stepper_phase(S, B.C, B.Ku[0], N, kin, lim, spare, tr, n_tr, steps, nfev,
                                                   B.W)
            used = STEPPER
        if replay:
            n_tr = put_state(tr, n_tr, end.kin.t, end.kin.x[H], end.kin.x[V])
            break
        n_ph = put_row(ph, n_ph, kin.t, float(kind), float(used))
        handed = end.kind == SEALED            # the stall's fate sealed: the exact path takes over
        if end.kind == FINAL:
            final, decisive, n_tr = copy_into(end.kin, B.final), end.zero, n_first
        elif rec.record:
            n_tr = put_state(tr, n_tr, end.kin.t, end.kin.x[H], end.kin.x[V])
        if used == STEPPER:
            book = Book(book.n_contacts, book.contacted, book.full_sep, book.e_s, True, book.scale)
        book, n_ev, status = transition(S, B.C, N, end, book, ev, n_ev)
        kin, spare = end.kin, kin
        replay = rec.record and (status == ST_CERTIFIED or status == ST_AMBIGUOUS)
    if status != ST_CERTIFIED and status != ST_AMBIGUOUS:
        final = copy_into(kin, B.final)
    return summary(final, kin, book, status, decisive, nfev, steps, n_ev, n_tr, n_ph)


@jit
def run_many(St, pairs, spheres, N, rec, ev, tr, ph, summ, per_pair):
    """One run to a certified end or a limit for every chain of the batch (:mod:`stokescradle.layout`),
    summaries into ``summ`` and ``per_pair``; the logs ``ev`` (events), ``tr`` (states, if
    ``rec.record``) and ``ph`` (phases) hold the last chain (pass empty ones for summaries only)
    and, when the convergence test ran, its second run.  :func:`attempt` is called from one place
    and inlined here: a compiled callee is linked into its caller's code and optimised there once
    more, so a separate ``attempt`` cost the first compile the whole machine twice."""
    B = new_buffers(pairs.shape[2])
    for j in range(St.size):
        S = layout.scene(St[j], pairs[j], spheres[j])
        Nj, stage = N, FIRST
        while True:
            new = attempt(S, pairs[j], Nj, rec, ev, tr, ph, B)
            if stage == FIRST:
                r = new
                if r.status != ST_AMBIGUOUS:
                    break
                Nj, stage = tighter(N), TIGHTER     # the convergence test (module docstring)
            elif stage == TIGHTER:
                r, resolved = converged(r, new)
                if not resolved:
                    break
                Nj, stage = finer(Nj, r.decisive, r.scale), FINER  # a real speed: its sign decides
            else:
                r = _merged(r, new, new.status, new.zero) if new.status != ST_AMBIGUOUS else converged(r, new)[0]
                break
        layout.write(r, summ[j], per_pair[j])


def machine_for(integrated, model):
    """:func:`run_many` as plain Python, calling the compiled phases and transitions, with
    ``integrated`` (the signature of :func:`stokescradle.phases.coupled.integrated_phase`) as the
    stepper, recorded as ``model``: so that a scipy solver can be the stepper
    (:mod:`stokescradle.scipy_stepper`), one loop either way.  The same code objects, with the
    stepper rebound among their globals."""
    env = dict(globals(), stepper_phase=integrated, STEPPER=model)
    env["attempt"] = types.FunctionType(attempt.py_func.__code__, env, "attempt")
    return types.FunctionType(run_many.py_func.__code__, env, "run_many")




def warm(part="all"):
    """Compile (or load from the cache) the machine's entry point, or one of its parts with the
    argument types the entry point passes them ("pair": the 1-D and free phases and the
    bookkeeping; "coupled": the integrated phase), so that :mod:`stokescradle.jit` can compile
    the parts in parallel processes."""
    one = lambda a, b: [[a, b]]     # noqa: E731
    St, pairs, spheres = layout.pack([8.0], dict(hf=one(1, 1), h0=one(1, 1), v0=one(1, 0), alpha=one(1, 1),
                                                h_min=one(0.05, 0.05), inv_Pg=one(0, 0), c_e=one(0, 0),
                                                e_dry=one(1, 1), glued=one(0, 0), cap=one(0, 0)),
                                    {"w": [[0.5, 0.5, 0.5]]})
    N = Numerics(1e-10, 1e-12, 1e-4, np.inf, 1e4, 2e5, np.inf, np.nan, True, 100.0)
    ev, tr, ph = np.empty((4, 3)), np.empty((4, 5)), np.empty((4, 3))
    S, B = layout.scene(St[0], pairs[0], spheres[0]), new_buffers(2)
    lim, zero = Lim(np.inf, True, False, 1e-13), np.int64(0)
    kin = layout.initial(pairs[0], B.cur)
    if part == "pair":
        # first, the coupled phase's certificate: this process has it cached by the time the
        # other, which needs it later, gets there (the parts even, docs/performance.md)
        R = reduced(S, B.C, B.Ku[0], kin, B.W)
        clusters(R, B.W)
        at_rest(R, B.W.vec[0], kin.x[V], 0.0, B.W)
        book, n_ev, status = begin(S, kin, B.C, N, ev)
        end, _ = pair_phase(S, B.C, kin, lim, B.nxt, tr, zero)
        transition(S, B.C, N, end, book, ev, n_ev)
        resolution(S, B.C, N, kin, book, B.Ku)
        free_phase(S, kin, lim, B.nxt, tr, zero)
    elif part == "coupled":         # both films entered by hand: begin() is the other part's
        kin.f[INS, :] = 1
        couple(S, kin.f, B.C)
        invariants(S, B.C, kin, B.Ku[1], B.Ku[0])
        integrated_phase(S, B.C, B.Ku[0], N, kin, lim, B.nxt, tr, zero, zero, zero, B.W)
    else:
        summ, per_pair = layout.outputs(1, 2)
        run_many(St, pairs, spheres, N, Rec(False, np.nan), ev, tr, ph, summ, per_pair)
