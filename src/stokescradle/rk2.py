"""The paper's own method (§4): fixed-step second-order Runge-Kutta, kept to explain its numbers.

Explicit midpoint rule (or, for comparison, classical RK4) on (2.4), (4.1) with step ``dt``; a pair whose gap is at or below its
contact gap after a step while closing collides by (4.3) at that step (the event is not located
within the step); the run stops at a fixed final time ``T`` and the outcome is read from the
final state: a pair is separated if its gap is beyond its film ("both pairs separate beyond their
liquid layers", §4), with the prefix ``FS/`` if both gaps were beyond their films at some step
after the first contact and the final state is not FS.
Films and forces are exactly those of :mod:`stokescradle.outcome`; only the numerics differ.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .contact import collide
from .lubrication import f_scalar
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


_SCHEMES = {  # explicit Runge-Kutta tableaux (a, b) of the fixed-step methods
    "midpoint": ([[], [0.5]], [0.0, 1.0]),
    "rk4": ([[], [0.5], [0.0, 0.5], [0.0, 0.0, 1.0]], [1 / 6, 1 / 3, 1 / 3, 1 / 6]),
}


def simulate_rk2(c: Collision, dt=0.01, T=20.0, scheme="midpoint") -> RK2Result:
    """Fixed steps ``dt`` to ``T`` with the explicit midpoint rule (the paper) or ``rk4``."""
    A, b = _SCHEMES[scheme]
    St, hf23, e, crit = c.St, c.hf23, c.e_dry, c.criterion
    hf = (1.0, hf23)
    h = [1.0, c.h23_0]
    v = [1.0, 0.0]
    glued = 1 if c.doublet else None
    events = []
    inside = [True, c.h23_0 < hf23]
    contacted = full_sep = False

    n_clamped, penetration = 0, 0.0

    def rate(y):
        a_, b_ = y[2] * f_scalar(y[0], 1.0), y[3] * f_scalar(y[1], hf23)
        if glued is None:
            dv = ((-a_ + 0.5 * b_) / St, (-b_ + 0.5 * a_) / St)
        else:
            dv = (-0.75 * a_ / St, 0.0) if glued == 1 else (0.0, -0.75 * b_ / St)
        return (-y[2] if glued != 0 else 0.0, -y[3] if glued != 1 else 0.0) + dv

    n = int(round(T / dt))
    for i in range(1, n + 1):
        t = i * dt
        y0 = h + v
        ks = []
        for row in A:
            yi = [y0[m] + dt * sum(a * k[m] for a, k in zip(row, ks)) for m in range(4)]
            if yi[0] <= 0.0 or yi[1] <= 0.0:
                n_clamped += 1
                yi[0], yi[1] = max(yi[0], 1e-12), max(yi[1], 1e-12)
            ks.append(rate(yi))
        y1 = [y0[m] + dt * sum(bb * k[m] for bb, k in zip(b, ks)) for m in range(4)]
        if y1[0] <= 0.0 or y1[1] <= 0.0:
            n_clamped += 1
        h = [max(y1[0], 1e-12), max(y1[1], 1e-12)]
        v = [y1[2], y1[3]]
        for p in (0, 1):
            now = h[p] < hf[p]
            if now != inside[p]:
                events.append((t, ("12", "23")[p], "touch" if now else "separate"))
                inside[p] = now
        full_sep = full_sep or (contacted and not inside[0] and not inside[1])
        for p in (0, 1):
            q = 1 - p
            if v[p] > 0 and (glued == p or h[p] <= crit.h_crit(v[p])):
                if glued != p:
                    penetration = max(penetration, 1.0 - h[p] / crit.h_crit(v[p]))
                v[p], v[q] = collide(v[p], v[q], e)
                events.append((t, ("12", "23")[p], "contact"))
                contacted = True
                if glued == q:         # the doublet: (4.3) twice, Eq. (6.5)
                    v[q], v[p] = collide(v[q], v[p], e)
                    events.append((t, ("12", "23")[q], "contact"))
                glued = None
    sep = tuple(h[p] >= hf[p] for p in (0, 1))
    outcome = LABELS[sep]
    if full_sep and outcome != "FS":
        outcome = "FS/" + outcome
    return RK2Result(outcome, abs(v[0]) if sep[0] else 0.0, abs(v[1]) if sep[1] else 0.0, tuple(events),
                     n_clamped, penetration, (h[0], h[1], v[0], v[1]))
