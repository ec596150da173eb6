"""The paper's own method (§4): fixed-step second-order Runge-Kutta, kept to explain its numbers.

Explicit midpoint rule (or, for comparison, classical RK4) on (2.4), (4.1) with step ``dt``; a
pair whose gap is at or below its contact gap after a step while closing collides by (4.3) at
that step (the event is not located within the step); the run stops at a fixed final time ``T``
and the outcome is read from the final state: a pair is separated if its gap is beyond its film
("both pairs separate beyond their liquid layers", §4), with the prefix ``FS/`` if both gaps were
beyond their films at some step after the first contact and the final state is not FS.
Films and forces are those of :mod:`stokescradle.machine` (the same compiled right-hand side);
only the numerics differ.  Compiled too: the paper check and its (dt, T) scan run it thousands of
times at 10^4 steps each.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .batch import machine_params
from .machine import CONTACT, KINDS, SEPARATE, TOUCH, _put_event, deriv, film, h_crit, jit
from .outcome import LABELS
from .params import Collision


@dataclass(frozen=True)
class RK2Result:
    outcome: str
    e12: float
    e23: float
    events: tuple
    n_clamped: int = 0          # steps on which a gap went to zero or below (floored at 1e-12)
    penetration: float = 0.0    # deepest overshoot past a contact gap, relative to that gap
    state: tuple = ()           # (h12, h23, v12, v23) at T

    def first(self, pair, kind):
        return next((t for t, p, k in self.events if p == pair and k == kind), math.nan)


_SCHEMES = {  # explicit Runge-Kutta tableaux (a, b) of the fixed-step methods, a zero-padded
    "midpoint": (np.array([[0.0, 0.0], [0.5, 0.0]]), np.array([0.0, 1.0])),
    "rk4": (np.array([[0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]),
            np.array([1 / 6, 1 / 3, 1 / 3, 1 / 6])),
}


@jit
def _run(P, h23_0, doublet, dt, n, A, b):
    e = P[1]
    y = (1.0, h23_0, 1.0, 0.0)
    glued = 1 if doublet else -1
    ev = np.empty((16, 3))
    n_ev = 0
    inside = np.array([True, h23_0 < film(P, 1)])
    yi, y1, h, v = np.empty(4), np.empty(4), np.empty(2), np.empty(2)
    contacted = full_sep = False
    n_clamped, penetration = 0, 0.0
    s = b.size
    ks = np.empty((s, 4))
    for i in range(1, n + 1):
        t = i * dt
        for r in range(s):
            for m in range(4):
                acc = 0.0
                for j in range(r):
                    acc += A[r, j] * ks[j, m]
                yi[m] = y[m] + dt * acc
            if yi[0] <= 0.0 or yi[1] <= 0.0:
                n_clamped += 1
                yi[0], yi[1] = max(yi[0], 1e-12), max(yi[1], 1e-12)
            k = deriv(P, glued, (yi[0], yi[1], yi[2], yi[3]))
            ks[r, 0], ks[r, 1], ks[r, 2], ks[r, 3] = k
        for m in range(4):
            acc = 0.0
            for j in range(s):
                acc += b[j] * ks[j, m]
            y1[m] = y[m] + dt * acc
        if y1[0] <= 0.0 or y1[1] <= 0.0:
            n_clamped += 1
        h[0], h[1], v[0], v[1] = max(y1[0], 1e-12), max(y1[1], 1e-12), y1[2], y1[3]
        for p in range(2):
            now = h[p] < film(P, p)
            if now != inside[p]:
                ev = _put_event(ev, n_ev, t, p, TOUCH if now else SEPARATE)
                n_ev += 1
                inside[p] = now
        full_sep = full_sep or (contacted and not inside[0] and not inside[1])
        for p in range(2):
            q = 1 - p
            if v[p] > 0 and (glued == p or h[p] <= h_crit(P, v[p])):
                if glued != p:
                    penetration = max(penetration, 1.0 - h[p] / h_crit(P, v[p]))
                v[p], v[q] = -e * v[p], v[q] + 0.5 * (1.0 + e) * v[p]          # (4.3)
                ev = _put_event(ev, n_ev, t, p, CONTACT)
                n_ev += 1
                contacted = True
                if glued == q:         # the doublet: (4.3) twice, Eq. (6.5)
                    v[q], v[p] = -e * v[q], v[p] + 0.5 * (1.0 + e) * v[q]
                    ev = _put_event(ev, n_ev, t, q, CONTACT)
                    n_ev += 1
                glued = -1
        y = (h[0], h[1], v[0], v[1])
    return y, full_sep, n_clamped, penetration, ev[:n_ev].copy()


def simulate_rk2(c: Collision, dt=0.01, T=20.0, scheme="midpoint") -> RK2Result:
    """Fixed steps ``dt`` to ``T`` with the explicit midpoint rule (the paper) or ``rk4``."""
    A, b = _SCHEMES[scheme]
    y, full_sep, n_clamped, penetration, ev = _run(machine_params(c), float(c.h23_0), bool(c.doublet),
                                                   float(dt), int(round(T / dt)), A, b)
    sep = (y[0] >= 1.0, y[1] >= c.hf23)
    outcome = LABELS[sep]
    if full_sep and outcome != "FS":
        outcome = "FS/" + outcome
    events = tuple((float(t), ("12", "23")[int(p)], KINDS[int(k)]) for t, p, k in ev)
    return RK2Result(outcome, abs(y[2]) if sep[0] else 0.0, abs(y[3]) if sep[1] else 0.0, events,
                     int(n_clamped), float(penetration), tuple(float(x) for x in y))
