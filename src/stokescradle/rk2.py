"""The paper's own method (§4): fixed-step second-order Runge-Kutta, kept to explain its numbers.

Explicit midpoint rule on (2.4), (4.1) with step ``dt``; a pair whose gap is at or below its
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

    def first(self, pair, kind):
        return next((t for t, p, k in self.events if p == pair and k == kind), math.nan)


def simulate_rk2(c: Collision, dt=0.01, T=20.0) -> RK2Result:
    St, hf23, e, crit = c.St, c.hf23, c.e_dry, c.criterion
    hf = (1.0, hf23)
    h = [1.0, c.h23_0]
    v = [1.0, 0.0]
    glued = 1 if c.doublet else None
    events = []
    inside = [True, c.h23_0 < hf23]
    contacted = full_sep = False

    def acc(h12, h23, v12, v23):
        a, b = v12 * f_scalar(h12, 1.0), v23 * f_scalar(h23, hf23)
        if glued is None:
            return (-a + 0.5 * b) / St, (-b + 0.5 * a) / St
        return (-0.75 * a / St, 0.0) if glued == 1 else (0.0, -0.75 * b / St)

    n = int(round(T / dt))
    for i in range(1, n + 1):
        t = i * dt
        a1 = acc(h[0], h[1], v[0], v[1])
        hm = [max(h[0] - 0.5 * dt * v[0], 1e-12), max(h[1] - 0.5 * dt * v[1], 1e-12)]
        vm = [v[0] + 0.5 * dt * a1[0], v[1] + 0.5 * dt * a1[1]]
        a2 = acc(hm[0], hm[1], vm[0], vm[1])
        h = [max(h[0] - dt * vm[0], 1e-12), max(h[1] - dt * vm[1], 1e-12)]
        v = [v[0] + dt * a2[0], v[1] + dt * a2[1]]
        for p in (0, 1):
            now = h[p] < hf[p]
            if now != inside[p]:
                events.append((t, ("12", "23")[p], "touch" if now else "separate"))
                inside[p] = now
        full_sep = full_sep or (contacted and not inside[0] and not inside[1])
        for p in (0, 1):
            q = 1 - p
            if v[p] > 0 and (glued == p or h[p] <= crit.h_crit(v[p])):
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
    return RK2Result(outcome, abs(v[0]) if sep[0] else 0.0, abs(v[1]) if sep[1] else 0.0, tuple(events))
