"""The paper's own method (§4): fixed-step second-order Runge-Kutta, kept to explain its numbers.

Explicit midpoint rule (or, for comparison, classical RK4) on the 4-D system (2.4), (4.1), with
the glued doublet of §6.4 moving as one body, and step ``dt``; a pair whose gap is at or below
its contact gap after a step while closing collides by (4.3) at that step (the event is not
located within the step); the run stops at a fixed final time ``T`` and the outcome is read from
the final state: a pair is separated if its gap is beyond its film ("both pairs separate beyond
their liquid layers", §4), with the prefix ``FS/`` if both gaps were beyond their films at some
step after the first contact and the final state is not FS.  Force law and criteria are those of
:mod:`stokescradle.system`; only the numerics differ.  Compiled: the paper check and its
(dt, T) scan run it thousands of times at 10^4 steps each.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import runner
from .jit import jit
from .layout import E_DRY, HF
from .layout import scene as layout_scene
from .params import Collision
from .phases.record import put_row
from .result import label
from .state import CONTACT, KINDS, SEPARATE, TOUCH
from .system.contact import h_crit
from .system.forces import f_jit as f
from .validate import check, choice, positive

PAIRS = ("12", "23")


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
def deriv(P, glued, y):
    """(2.4), (4.1) for y = (h12, h23, v12, v23); with pair ``glued`` held shut the other pair
    moves against the doublet, (4/3) St dv/dt = -v f (§6.4)."""
    hf23 = P.P[HF, 1]
    if glued < 0:
        a, b = y[2] * f(y[0], 1.0), y[3] * f(y[1], hf23)
        return (-y[2], -y[3], (-a + 0.5 * b) / P.St, (-b + 0.5 * a) / P.St)
    if glued == 1:
        return (-y[2], 0.0, -0.75 * y[2] * f(y[0], 1.0) / P.St, 0.0)
    return (0.0, -y[3], 0.0, -0.75 * y[3] * f(y[1], hf23) / P.St)


@jit
def _step(P, glued, y, dt, A, b, ks, yi):
    """One fixed step; returns (y, number of stages at which a gap was at or below zero)."""
    clamped = 0
    for r in range(b.size):
        for m in range(4):
            acc = 0.0
            for j in range(r):
                acc += A[r, j] * ks[j, m]
            yi[m] = y[m] + dt * acc
        if yi[0] <= 0.0 or yi[1] <= 0.0:
            clamped += 1
            yi[0], yi[1] = max(yi[0], 1e-12), max(yi[1], 1e-12)
        k = deriv(P, glued, (yi[0], yi[1], yi[2], yi[3]))
        ks[r, 0], ks[r, 1], ks[r, 2], ks[r, 3] = k
    out = np.empty(4)
    for m in range(4):
        acc = 0.0
        for j in range(b.size):
            acc += b[j] * ks[j, m]
        out[m] = y[m] + dt * acc
    return (out[0], out[1], out[2], out[3]), clamped


@jit
def _run(P, h23_0, doublet, dt, n, A, b, ev):
    e = P.P[E_DRY, 0]
    y = (1.0, h23_0, 1.0, 0.0)
    glued = 1 if doublet else -1
    n_ev = np.int64(0)
    inside = np.array([True, h23_0 < P.P[HF, 1]])
    h, v = np.empty(2), np.empty(2)
    ks, yi = np.empty((b.size, 4)), np.empty(4)
    contacted = full_sep = False
    n_clamped, penetration = 0, 0.0
    for i in range(1, n + 1):
        t = i * dt
        y1, c = _step(P, glued, y, dt, A, b, ks, yi)
        n_clamped += c + (1 if y1[0] <= 0.0 or y1[1] <= 0.0 else 0)
        h[0], h[1], v[0], v[1] = max(y1[0], 1e-12), max(y1[1], 1e-12), y1[2], y1[3]
        for p in range(2):
            now = h[p] < P.P[HF, p]
            if now != inside[p]:
                n_ev = put_row(ev, n_ev, t, float(p), float(TOUCH if now else SEPARATE))
                inside[p] = now
        full_sep = full_sep or (contacted and not inside[0] and not inside[1])
        for p in range(2):
            q = 1 - p
            if v[p] > 0 and (glued == p or h[p] <= h_crit(P, p, v[p])):
                if glued != p:
                    penetration = max(penetration, 1.0 - h[p] / h_crit(P, p, v[p]))
                v[p], v[q] = -e * v[p], v[q] + 0.5 * (1.0 + e) * v[p]          # (4.3)
                n_ev = put_row(ev, n_ev, t, float(p), float(CONTACT))
                contacted = True
                if glued == q:         # the doublet: (4.3) twice, Eq. (6.5)
                    v[q], v[p] = -e * v[q], v[p] + 0.5 * (1.0 + e) * v[q]
                    n_ev = put_row(ev, n_ev, t, float(q), float(CONTACT))
                glued = -1
        y = (h[0], h[1], v[0], v[1])
    return y, full_sep, n_clamped, penetration, n_ev


def simulate_rk2(c: Collision, dt=0.01, T=20.0, scheme="midpoint") -> RK2Result:
    """Fixed steps ``dt`` to ``T`` with the explicit midpoint rule (the paper) or ``rk4``."""
    dt, T = positive("dt", dt), positive("T", T)
    check("dt", dt, dt <= T, f"<= T = {T!r}")
    A, b = _SCHEMES[choice("scheme", scheme, tuple(_SCHEMES))]
    St, pairs, spheres = runner.pack(runner.chain_arrays([c.chain()]))
    P = layout_scene(St[0], pairs[0], spheres[0])
    ev = np.empty((4096, 3))
    while True:
        y, full_sep, n_clamped, penetration, n_ev = _run(P, float(c.h23_0), bool(c.doublet), float(dt),
                                                         int(round(T / dt)), A, b, ev)
        if n_ev <= ev.shape[0]:
            break
        ev = np.empty((n_ev, 3))
    sep = (y[0] >= 1.0, y[1] >= c.hf23)
    events = tuple((float(t), PAIRS[int(p)], KINDS[int(k)]) for t, p, k in ev[:n_ev])
    return RK2Result(label(True, sep, full_sep), abs(y[2]) if sep[0] else 0.0, abs(y[3]) if sep[1] else 0.0,
                     events, int(n_clamped), float(penetration), tuple(float(x) for x in y))
