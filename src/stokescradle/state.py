"""The state of a chain between phases, and the records the compiled phases exchange.

Compiled (numba).  Dimensionless as in §4.  A chain of N spheres has n = N - 1 pairs, pair p
between spheres p and p + 1 (0-based here; the paper's 1-2 pair is pair 0).

``State``: the time ``t``; per pair (columns) the rows of ``x``, the gap (row H) and the relative
speed (row V, positive = closing), and of ``f``, whether its films overlap (row INS: set when the
films touch, cleared when they part; a pair at its film edge is inside until it leaves) and
whether it is glued (row GLUE: held shut in resting contact, or the doublet of §6.4: its two
spheres move as one body).  Two arrays, not four, because a record of many arrays costs numba
compile time in every function it passes through.  The arrays belong to the machine's buffers: a
phase reads one State and writes its end into another.

``End``: how a phase ended: an event of ``pair`` (TOUCH, SEPARATE, CONTACT, RELEASE: a glued pair
whose contact force turns tensile); a certain end (FINAL: ``kin`` is then the limit state, ``zero``
the largest speed taken as zero by the rule of :mod:`stokescradle.machine`, 0 if none); the fate of
an integrated 1-D phase sealed (SEALED: the exact phase takes over at ``kin``); or a limit
(LIMIT: ``pair`` is then the status code).  ``Lim``: what a phase may do: run to ``t_stop``; end at
once when its end is certain (``certify``); record sampled states (``record``); ``res`` the
resolution of a decisive speed.
"""
from collections import namedtuple

import numpy as np

from .jit import jit

State = namedtuple("State", "t x f")
H, V = 0, 1             # rows of State.x
INS, GLUE = 0, 1        # rows of State.f
End = namedtuple("End", "kin kind pair zero")
Lim = namedtuple("Lim", "t_stop certify record res")
TOUCH, SEPARATE, CONTACT, RELEASE, FINAL, LIMIT, SEALED = range(7)
KINDS = ("touch", "separate", "contact", "release")
#: how a run ended: certified, or the limit that stopped it (``ambiguous`` is internal: a final
#: speed below the integrator's resolution, decided by the convergence test of the machine)
STATUS = ("certified", "t_max", "max_events", "max_steps", "chain", "quadrature", "step_size",
          "ambiguous", "zero_undecided")
(ST_CERTIFIED, ST_T_MAX, ST_MAX_EVENTS, ST_MAX_STEPS, ST_CHAIN, ST_QUADRATURE, ST_STEP_SIZE,
 ST_AMBIGUOUS, ST_ZERO_UNDECIDED) = range(len(STATUS))


@jit
def new_state(n):
    return State(0.0, np.zeros((2, n)), np.zeros((2, n), np.int64))


@jit
def copy_into(a, b):
    """Copy the arrays of State ``a`` into those of ``b``; returns b at a's time."""
    for p in range(a.x.shape[1]):
        b.x[0, p], b.x[1, p], b.f[0, p], b.f[1, p] = a.x[0, p], a.x[1, p], a.f[0, p], a.f[1, p]
    return State(a.t, b.x, b.f)


@jit
def at_time(kin, t):
    return State(t, kin.x, kin.f)


@jit
def n_inside(kin):
    """Pairs in their films and free to move (not glued)."""
    k = 0
    for p in range(kin.x.shape[1]):
        if kin.f[INS, p] != 0 and kin.f[GLUE, p] == 0:
            k += 1
    return k
