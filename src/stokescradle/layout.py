"""The records that cross into the compiled machine and back, written down once, by field name.

A batch of m chains of N spheres (n = N - 1 pairs) goes in as three arrays,

* ``St`` (m): the Stokes number of each chain's first pair;
* ``pairs`` (m, len(PAIR_IN), n): one row per field of :data:`PAIR_IN`, one column per pair;
* ``spheres`` (m, len(SPHERE_IN), N): likewise for :data:`SPHERE_IN`;

and comes out as ``summary`` (m, len(SUMMARY)) and ``per_pair`` (m, len(PAIR_OUT), n).  Python
packs and unpacks them with :func:`pack` and :func:`unpack`, the compiled code with :func:`scene`
and :func:`write`, all by the names below: no index is written anywhere else.  The logs of one
chain are rows of :data:`EVENT`, :data:`PHASE` and :data:`STATE` (t, the gaps, then the speeds).
"""
from collections import namedtuple

import numpy as np

from . import state
from .jit import jit

#: per pair: combined film, initial gap and closing speed, (a_p / a_12)**2, rebound criteria
#: (roughness gap, 1/Pg, c_e; 0 = off), dry restitution, glued at t = 0 (1.0) or not (0.0), and
#: the capillary bridge's attraction while the films overlap, on the first pair's force scale
#: ((a_p / a_12) / Ca_p, :mod:`stokescradle.system.geometry`; 0 = none, Ca = inf)
PAIR_IN = ("hf", "h0", "v0", "alpha", "h_min", "inv_Pg", "c_e", "e_dry", "glued", "cap")
#: per sphere: inverse mass in units of the first pair's reduced mass (0 for a wall)
SPHERE_IN = ("w",)
#: per chain, out: the run's status code (:data:`stokescradle.state.STATUS`), full separation,
#: contacts, the zero rule used, integrator steps and right-hand-side evaluations, the time the
#: end became certain, the log rows written or wanted, the decisive speed taken as zero and the
#: scale of the zero rule
SUMMARY = ("status", "full_sep", "n_contacts", "zero", "steps", "nfev", "t_end", "n_events", "n_states",
           "n_phases", "decisive", "scale")
#: per pair, out: in its film at the end (1.0) or not, its final speed (limit), its speed when it
#: first separated (nan: never), glued at the end, its final gap
PAIR_OUT = ("ins", "v", "e_s", "glued", "h")
EVENT = ("t", "pair", "kind")
PHASE = ("t", "kind", "model")

#: the compiled machine's view of one chain's parameters: ``P`` its rows of ``pairs`` (index them
#: by the names below, ``S.P[HF, p]``), ``w`` its inverse masses
Scene = namedtuple("Scene", "St P w")
HF, H0, V0, ALPHA, H_MIN, INV_PG, C_E, E_DRY, GLUED, CAP = (PAIR_IN.index(k) for k in PAIR_IN)
(W,) = (SPHERE_IN.index(k) for k in SPHERE_IN)
(STATUS, FULL_SEP, N_CONTACTS, ZERO, STEPS, NFEV, T_END, N_EVENTS, N_STATES, N_PHASES, DECISIVE,
 SCALE) = (SUMMARY.index(k) for k in SUMMARY)
OUT_INS, OUT_V, OUT_E_S, OUT_GLUED, OUT_H = (PAIR_OUT.index(k) for k in PAIR_OUT)


def state_columns(n):
    """The columns of a state row for n pairs."""
    return ("t",) + tuple(f"h{p}" for p in range(n)) + tuple(f"v{p}" for p in range(n))


def pack(St, per_pair: dict, per_sphere: dict):
    """(St, pairs, spheres) of the module docstring from arrays keyed by field name: each of
    shape (m, n) (per pair) or (m, N) (per sphere)."""
    St = np.ascontiguousarray(St, float)
    pairs = np.ascontiguousarray(np.stack([np.asarray(per_pair[k], float) for k in PAIR_IN], axis=1))
    spheres = np.ascontiguousarray(np.stack([np.asarray(per_sphere[k], float) for k in SPHERE_IN], axis=1))
    return St, pairs, spheres


def outputs(m, n):
    """Empty (summary, per_pair) for m chains of n pairs."""
    return np.zeros((m, len(SUMMARY))), np.zeros((m, len(PAIR_OUT), n))


def unpack(summary, per_pair) -> dict:
    """The outputs as arrays keyed by field name ((m,) per chain, (m, n) per pair)."""
    out = {k: summary[:, i] for i, k in enumerate(SUMMARY)}
    out.update({k: per_pair[:, i, :] for i, k in enumerate(PAIR_OUT)})
    return out


@jit
def scene(St, pairs, spheres):
    """The :data:`Scene` of one chain (``pairs``, ``spheres``: its rows of the batch arrays)."""
    return Scene(St, pairs, spheres[W])


@jit
def initial(pairs, kin):
    """Fill the State ``kin`` with one chain's initial gaps, speeds and glue (time 0)."""
    for p in range(pairs.shape[1]):
        kin.x[state.H, p], kin.x[state.V, p] = pairs[H0, p], pairs[V0, p]
        kin.f[state.GLUE, p] = 1 if pairs[GLUED, p] != 0.0 else 0
    return state.State(0.0, kin.x, kin.f)


@jit
def write(r, summary, per_pair):
    """One chain's :class:`stokescradle.machine.Run` into its rows of the outputs."""
    summary[STATUS], summary[FULL_SEP], summary[N_CONTACTS] = r.status, r.full_sep, r.n_contacts
    summary[ZERO], summary[STEPS], summary[NFEV], summary[T_END] = r.zero, r.steps, r.nfev, r.t_end
    summary[N_EVENTS], summary[N_STATES], summary[N_PHASES] = r.n_events, r.n_states, r.n_phases
    summary[DECISIVE], summary[SCALE] = r.decisive, r.scale
    x, f = r.final.x, r.final.f
    for p in range(x.shape[1]):
        per_pair[OUT_INS, p], per_pair[OUT_GLUED, p] = f[state.INS, p], f[state.GLUE, p]
        per_pair[OUT_H, p], per_pair[OUT_V, p], per_pair[OUT_E_S, p] = x[state.H, p], x[state.V, p], r.e_s[p]
