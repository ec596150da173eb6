"""The one phase machine: which phase comes next, hard contacts, the bookkeeping, a certain end.

Compiled (numba).  A collision is a sequence of phases (:mod:`stokescradle.phases`), each
modelled with the least that is exact for it: free flight (closed form), one pair in its film
(the 1-D relation (5.3) and one quadrature), both in their films (the reduced system, integrated
by Dormand-Prince 5(4)).  Between phases :func:`transition` applies what ended the phase:

* a pair's films touch or part: its ``in`` flag (a pair whose criterion already holds where its
  films touch, e.g. v/h**2 >= Pg, makes contact at that instant);
* contact: the hard-sphere collision (4.3), then, in turn, that of any pair left at its contact
  gap and closing (:func:`chain`; for the glued 2-3 doublet of §6.4 this chain is exactly
  Eq. 6.5).  Resting contact: a pair pushed shut by its neighbour's film (the neighbour inside
  its film and closing after the collision) and approaching at most ``v_rest`` is glued at its
  gap by a perfectly inelastic collision, the limit of its chatter (ERRATA); the other pair then
  moves against the doublet with (4/3) St, and the glue holds until that pair collides.  If the
  chain alternates between the two pairs with speeds shrinking geometrically (the inelastic
  collapse of three bodies, e_dry < 7 - 4 sqrt 3), its limit, both pairs shut and at rest, is
  taken once the speeds fall below 1e-15 of their start;
* bookkeeping: the events, e12 at the first separation of the 1-2 pair (``e12_s``) and whether,
  after the first contact, both pairs were out of their films at once (the ``FS/`` prefix).

The run ends when a phase proves that nothing can happen again (FINAL): no pair closing in free
flight; the moving pair of a 1-D phase stalling in its film while the other never returns; the
FA certificate of the coupled phase.  The final speeds follow exactly (from the invariants).

Exact zeros.  A final relative speed that is zero in exact arithmetic comes out of the arithmetic
as a few units of round-off (figure 9 at St = 8: with e_dry = 1 and equal films the pairwise
closed forms (5.13), (5.20) give v2 = v1 exactly after the 2-3 collision, ERRATA).  A pair closing
at such a speed would return only after ~1e15 time units.  The rule: a decisive speed (one whose
sign decides whether a pair ever returns) of magnitude at most ``res`` is zero, where

* if every phase so far was closed form or quadrature, res = 1e3 eps M (M the largest
  |K|/St + |Phi|/St + 1 of the run): speeds are algebraic in the invariants and gaps, which carry
  only round-off and the quadrature's 1e-14, so the speed is zero to the arithmetic's resolution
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
from collections import namedtuple

import numpy as np

from .jit import jit
from .kinematics import (CONTACT, FINAL, SEALED, SEPARATE, ST_AMBIGUOUS, ST_CERTIFIED, ST_CHAIN,
                         ST_MAX_EVENTS, ST_ZERO_UNDECIDED, TOUCH, Kin, Lim, Params, contact_gap,
                         gap, inside, invariants, phi, speed)
from .phases.coupled import integrated_phase
from .phases.free import free_phase
from .phases.pair import pair_phase
from .phases.record import put_row, put_state

#: tolerances and limits (validated by :class:`stokescradle.params.Settings`); ``exact_pairs``:
#: 1-D phases by quadrature (True) or integrated (False, for comparison)
Numerics = namedtuple("Numerics", "rtol atol v_rest t_max max_events max_steps max_step first_step "
                                  "exact_pairs")
Book = namedtuple("Book", "n_contacts contacted full_sep e12_s integrated scale")
#: what to record: the trajectory (``record``), continued to ``t_out`` after the end is certain
#: (nan: to the end)
Rec = namedtuple("Rec", "record t_out")
#: one run; ``n_events``, ``n_states``, ``n_phases`` are the rows written to (or, beyond their
#: length, wanted by) the caller's logs
Run = namedtuple("Run", "status sep12 sep23 v12 v23 full_sep e12_s n_contacts t_end nfev steps "
                        "zero decisive scale n_events n_states n_phases")
PHASE_KINDS = ("free", "pair", "glued", "coupled")
FREE, PAIR, GLUED, COUPLED = range(4)
MODELS = ("closed form", "quadrature", "DOP54", "scipy")
CLOSED, QUADRATURE, DOP54, SCIPY = range(4)
ZERO_RULES = ("", "closed form", "converged")
RUNNING = -1
MAX_CHAIN = 100_000
EPS = 2.220446049250313e-16


@jit
def phase_kind(kin):
    if kin.glued >= 0:
        return GLUED if inside(kin, 1 - kin.glued) != 0 else FREE
    n = kin.in0 + kin.in1
    return FREE if n == 0 else (PAIR if n == 1 else COUPLED)


@jit
def at_contact(P, kin, r):
    """Pair r is closing at (or, to rounding, past) its contact gap, or glued and pushed."""
    v = speed(kin, r)
    if v <= 0.0:
        return False
    return kin.glued == r or gap(kin, r) <= contact_gap(P, inside(kin, r) != 0, v) * (1.0 + 1e-12)


@jit
def _with(kin, p, vp, vq, glued):
    if p == 0:
        return Kin(kin.t, kin.h0, kin.h1, vp, vq, kin.in0, kin.in1, glued)
    return Kin(kin.t, kin.h0, kin.h1, vq, vp, kin.in0, kin.in1, glued)


@jit
def chain(P, v_rest, kin, p, ev, n_ev):
    """(4.3) at pair p, then at any pair left at its contact gap and closing, in turn (module
    docstring).  Returns (kin, n_ev, contacts, ended): ``ended`` is False if the chain was still
    going after MAX_CHAIN contacts."""
    e = P.e_dry
    start = max(abs(kin.v0), abs(kin.v1))
    for k in range(1, MAX_CHAIN + 1):
        q = 1 - p
        vb, vq = speed(kin, p), speed(kin, q) + 0.5 * (1.0 + e) * speed(kin, p)
        if kin.glued != p and vb <= v_rest and inside(kin, q) != 0 and vq > 0.0:
            kin = _with(kin, p, 0.0, speed(kin, q) + 0.5 * vb, p)      # (4.3) with e_dry = 0
        else:
            kin = _with(kin, p, -e * vb, vq, -1 if kin.glued == p else kin.glued)
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(CONTACT))
        if max(abs(kin.v0), abs(kin.v1)) <= 1e-15 * start:         # inelastic collapse: its limit
            return Kin(kin.t, kin.h0, kin.h1, 0.0, 0.0, kin.in0, kin.in1, kin.glued), n_ev, k, True
        if at_contact(P, kin, q):
            p = q
        elif not at_contact(P, kin, p):
            return kin, n_ev, k, True
    return kin, n_ev, MAX_CHAIN, False


@jit
def _contacts(P, N, kin, p, book, ev, n_ev):
    kin, n_ev, n, ended = chain(P, N.v_rest, kin, p, ev, n_ev)
    book = Book(book.n_contacts + n, True, book.full_sep, book.e12_s, book.integrated, book.scale)
    return kin, book, n_ev, RUNNING if ended else ST_CHAIN


@jit
def _set_inside(kin, p, entered):
    value = 1 if entered else 0
    if p == 0:
        return Kin(kin.t, kin.h0, kin.h1, kin.v0, kin.v1, value, kin.in1, kin.glued)
    return Kin(kin.t, kin.h0, kin.h1, kin.v0, kin.v1, kin.in0, value, kin.glued)


@jit
def transition(P, N, end, book, ev, n_ev):
    """Apply what ended a phase (module docstring).  Returns (kin, book, n_ev, status); status
    is RUNNING while the run goes on."""
    kin, p, status = end.kin, end.pair, RUNNING
    if end.kind == TOUCH:
        kin = _set_inside(kin, p, end.kind == TOUCH)
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(TOUCH))
        if at_contact(P, kin, p):
            kin, book, n_ev, status = _contacts(P, N, kin, p, book, ev, n_ev)
    elif end.kind == SEPARATE:
        kin = _set_inside(kin, p, end.kind == TOUCH)
        n_ev = put_row(ev, n_ev, kin.t, float(p), float(SEPARATE))
        e12_s = -kin.v0 if p == 0 and math.isnan(book.e12_s) else book.e12_s
        full = book.full_sep or (book.contacted and inside(kin, 1 - p) == 0)
        book = Book(book.n_contacts, book.contacted, full, e12_s, book.integrated, book.scale)
    elif end.kind == CONTACT:
        kin, book, n_ev, status = _contacts(P, N, kin, p, book, ev, n_ev)
    elif end.kind == FINAL:
        status = ST_AMBIGUOUS if end.zero > 0.0 and book.integrated else ST_CERTIFIED
    elif end.kind != SEALED:
        status = p
    if status == RUNNING and n_ev > N.max_events:
        status = ST_MAX_EVENTS
    return kin, book, n_ev, status


@jit
def resolution(P, N, kin, book):
    """(res, book): the resolution of a decisive speed (module docstring) and the updated scale."""
    K0, K1 = invariants(P, kin)
    M = 1.0 + (abs(K0) + abs(K1) + abs(phi(kin.h0, 1.0)) + abs(phi(kin.h1, P.hf23))) / P.St
    book = Book(book.n_contacts, book.contacted, book.full_sep, book.e12_s, book.integrated,
                max(book.scale, M))
    if book.integrated:
        return 100.0 * (N.rtol + N.atol) * book.scale, book
    return 1e3 * EPS * book.scale, book


@jit
def start(P, h23_0, doublet):
    """The state at t = 0 (§4): the 1-2 films touch, v12 = 1; the 2-3 pair at rest at h23_0."""
    return Kin(0.0, 1.0, h23_0, 1.0, 0.0, 1, 1 if h23_0 <= P.hf23 else 0, 1 if doublet else -1)


@jit
def begin(P, h23_0, doublet, N, ev):
    """(kin, book, n_ev, status) at t = 0 (§4): the 1-2 films touch, the 2-3 films too if
    h23_0 <= hf23; a criterion met where the films touch (Pg <= 1) makes contact at once."""
    kin = start(P, h23_0, doublet)
    n_ev = put_row(ev, np.int64(0), 0.0, 0.0, float(TOUCH))
    if kin.in1 != 0:
        n_ev = put_row(ev, n_ev, 0.0, 1.0, float(TOUCH))
    book = Book(np.int64(0), False, False, np.nan, False, 1.0)
    status = RUNNING
    for p in range(2):
        if status == RUNNING and at_contact(P, kin, p):
            kin, book, n_ev, status = _contacts(P, N, kin, p, book, ev, n_ev)
    return kin, book, n_ev, status


@jit
def settle(P, N, end, integrated, book, ev, n_ev):
    """(kin, book, n_ev, status) after a phase that ended with ``end`` (``integrated``: by an
    integrator, which sets the resolution of decisive speeds, :func:`resolution`)."""
    if integrated:
        book = Book(book.n_contacts, book.contacted, book.full_sep, book.e12_s, True, book.scale)
    return transition(P, N, end, book, ev, n_ev)


@jit
def _attempt(P, h23_0, doublet, N, rec, ev, tr, ph):
    """One run of the machine (the state after it is final or a limit); with ``rec.record`` the
    final phase is recorded once more, to ``rec.t_out``, after the end is certain."""
    kin, book, n_ev, status = begin(P, h23_0, doublet, N, ev)
    n_tr, n_ph, steps, nfev = np.int64(0), np.int64(0), np.int64(0), np.int64(0)
    final, first, decisive, exact, replay = kin, kin, 0.0, N.exact_pairs, False
    while status == RUNNING or replay:
        res, book = resolution(P, N, kin, book)
        lim = Lim(N.t_max, True, rec.record, res)
        if replay:
            kin, lim = first, Lim(rec.t_out if rec.t_out > final.t else final.t, False, True, 0.0)
        first, n_first, kind = kin, n_tr, phase_kind(kin)
        if kind == FREE:
            end, n_tr = free_phase(P, kin, lim, tr, n_tr)
            model = CLOSED
        elif kind != COUPLED and exact:
            end, n_tr = pair_phase(P, kin, lim, tr, n_tr)
            model = QUADRATURE
        else:
            end, n_tr, steps, nfev = integrated_phase(P, N, kin, lim, tr, n_tr, steps, nfev)
            model = DOP54
        if replay:
            n_tr = put_state(tr, n_tr, end.kin.t, end.kin.h0, end.kin.h1, end.kin.v0, end.kin.v1)
            break
        n_ph = put_row(ph, n_ph, kin.t, float(kind), float(model))
        exact = N.exact_pairs or end.kind == SEALED
        if end.kind == FINAL:
            final, decisive, n_tr = end.kin, end.zero, n_first    # the final phase: replayed
        elif rec.record:
            n_tr = put_state(tr, n_tr, end.kin.t, end.kin.h0, end.kin.h1, end.kin.v0, end.kin.v1)
        kin, book, n_ev, status = settle(P, N, end, model == DOP54, book, ev, n_ev)
        replay = rec.record and (status == ST_CERTIFIED or status == ST_AMBIGUOUS)
    return summary(final, kin, book, status, decisive, nfev, steps, n_ev, n_tr, n_ph)


@jit
def summary(final, kin, book, status, decisive, nfev, steps, n_ev, n_tr, n_ph):
    """The :data:`Run` of a run that ended with ``status`` (``final``: the limit state)."""
    sep12, sep23 = final.in0 == 0, final.in1 == 0
    return Run(status, sep12, sep23, final.v0 if sep12 else 0.0, final.v1 if sep23 else 0.0,
               book.full_sep, book.e12_s, book.n_contacts, final.t if status == ST_CERTIFIED else kin.t,
               nfev, steps, 1 if decisive > 0.0 else 0, decisive, book.scale, n_ev, n_tr, n_ph)


@jit
def converged(r, r2):
    """The outcome of the convergence test (module docstring): ``r`` ended ambiguous, ``r2`` is the
    same collision with tolerances 1000 times tighter."""
    status, zero = r2.status, r2.zero
    if status == ST_AMBIGUOUS:
        shrank = r2.decisive <= 0.1 * r.decisive or r2.decisive <= 1e3 * EPS * r2.scale
        status, zero = (ST_CERTIFIED, 2) if shrank else (ST_ZERO_UNDECIDED, 0)
    return Run(status, r2.sep12, r2.sep23, r2.v12, r2.v23, r2.full_sep, r2.e12_s, r2.n_contacts,
               r2.t_end, r.nfev + r2.nfev, r.steps + r2.steps, zero, r2.decisive, r2.scale,
               r2.n_events, r2.n_states, r2.n_phases)


@jit
def tighter(N):
    return Numerics(max(N.rtol / 1000.0, 100.0 * EPS), max(N.atol / 1000.0, 1e-300), N.v_rest,
                    N.t_max, N.max_events, N.max_steps, N.max_step, N.first_step, N.exact_pairs)


#: columns of the summaries written by :func:`run_many`
INT_COLUMNS = ("status", "sep12", "sep23", "full_sep", "n_contacts", "zero", "steps", "n_events",
               "n_states", "n_phases")
FLOAT_COLUMNS = ("v12", "v23", "e12_s", "t_end", "nfev")


@jit
def run_many(Ps, h23_0, doublet, N, rec, ev, tr, ph, out_i, out_f):
    """One collision to a certified end or a limit for every row of ``Ps`` (n, 6: the fields of
    Params): the one compiled entry point.  Summaries go into ``out_i`` (INT_COLUMNS) and
    ``out_f`` (FLOAT_COLUMNS); the logs ``ev`` (events), ``tr`` (states, if ``rec.record``) and
    ``ph`` (phases) hold the last collision (pass empty ones for summaries only) and, when the
    convergence test ran, its second run."""
    for j in range(Ps.shape[0]):
        P = Params(Ps[j, 0], Ps[j, 1], Ps[j, 2], Ps[j, 3], Ps[j, 4], Ps[j, 5])
        r = _attempt(P, h23_0[j], doublet[j], N, rec, ev, tr, ph)
        if r.status == ST_AMBIGUOUS:            # the convergence test (module docstring)
            r = converged(r, _attempt(P, h23_0[j], doublet[j], tighter(N), rec, ev, tr, ph))
        out_i[j, 0], out_i[j, 1], out_i[j, 2], out_i[j, 3] = r.status, r.sep12, r.sep23, r.full_sep
        out_i[j, 4], out_i[j, 5], out_i[j, 6] = r.n_contacts, r.zero, np.int64(r.steps)
        out_i[j, 7], out_i[j, 8], out_i[j, 9] = r.n_events, r.n_states, r.n_phases
        out_f[j, 0], out_f[j, 1], out_f[j, 2], out_f[j, 3], out_f[j, 4] = r.v12, r.v23, r.e12_s, r.t_end, r.nfev


def warm(part="all"):
    """Compile (or load from the cache) the machine's entry point, or one of its parts with the
    argument types the entry point passes them ("pair": the 1-D phase and the bookkeeping;
    "coupled": the integrated and the free phases), so that :mod:`stokescradle.jit` can compile
    the parts in parallel processes."""
    P = Params(8.0, 1.0, 1.0, 0.05, 0.0, 0.0)
    N = Numerics(1e-10, 1e-12, 1e-4, np.inf, 1e4, 2e5, np.inf, np.nan, True)
    ev, tr, ph = np.empty((4, 3)), np.empty((4, 5)), np.empty((4, 3))
    kin, lim, zero = start(P, 1.0, False), Lim(np.inf, True, False, 1e-13), np.int64(0)
    if part == "pair":
        pair_phase(P, kin, lim, tr, zero)
        kin, book, n_ev, status = begin(P, 1.0, False, N, ev)
        end, _ = pair_phase(P, kin, lim, tr, zero)
        settle(P, N, end, False, book, ev, n_ev)
        resolution(P, N, kin, book)
    elif part == "coupled":
        integrated_phase(P, N, kin, lim, tr, zero, zero, zero)
        free_phase(P, kin, lim, tr, zero)
    else:
        out_i, out_f = np.zeros((1, len(INT_COLUMNS)), np.int64), np.zeros((1, len(FLOAT_COLUMNS)))
        run_many(np.array([tuple(P)]), np.array([1.0]), np.array([False]), N, Rec(False, np.nan),
                 ev, tr, ph, out_i, out_f)
