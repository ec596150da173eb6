"""Rebound criteria of §3 and §6.3 and the hard-sphere maps (4.3) and (6.5).

Dimensionless throughout.  A pair closing at speed v > 0 makes hard contact when its gap falls to

    h_crit(v) = max(h_min, sqrt(v / Pg), c_e v**(2/5)),

the largest of the criteria that are switched on:

* roughness, Eq. (6.2): a fixed gap ``h_min = h_b / h12_0``;
* glass transition, Eqs. (6.4), (6.6), (6.7): ``v / h**2 >= Pg``, i.e. h <= sqrt(v / Pg);
* elastohydrodynamic length, Eq. (6.3): h_e = (3 pi theta mu a**1.5 v_r / sqrt 2)**(2/5), which in
  these units is ``c_e v**(2/5)`` with c_e = h_e(v1_0) / h12_0.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Rebound:
    """Which rebound criteria apply; ``None`` switches one off.  Validated by :class:`Collision`."""

    h_min: float | None = None
    Pg: float | None = None
    c_e: float | None = None

    def h_crit(self, v: float) -> float:
        """Gap at which a pair closing at speed ``v`` makes contact (0 when none applies)."""
        h = self.h_min or 0.0
        if v > 0.0:
            if self.Pg is not None:
                h = max(h, math.sqrt(v / self.Pg))
            if self.c_e is not None:
                h = max(h, self.c_e * v ** 0.4)
        return h

    def gap_to_contact(self, h: float, v: float) -> float:
        """Event function: positive before contact, zero at contact, negative past it."""
        return h - self.h_crit(v)


def collide(v_ij: float, v_jk: float, e_dry: float) -> tuple[float, float]:
    """Eq. (4.3a,b): instantaneous hard-sphere collision of the closing pair i-j (equal spheres).

    Returns (v_ij after, v_jk after); momentum is conserved and the i-j approach speed is reversed
    and multiplied by e_dry.  Valid for either pair: the neighbour j-k shares sphere j.
    """
    return -e_dry * v_ij, v_jk + 0.5 * (1.0 + e_dry) * v_ij


def doublet_collision(v12: float, e_dry: float) -> tuple[float, float]:
    """Eq. (6.5a,b): sphere 1 hits the resting 2-3 doublet; two collisions (4.3) in sequence.

    v12_a = ((1 + e)**2 / 4 - e) v12_b and v23_a = -e (1 + e) v12_b / 2.  The solver does not call
    this: it applies (4.3) to the 1-2 pair and then to the glued 2-3 pair, which is the same
    composition; this closed form is kept as the test oracle for that chain.
    """
    return ((1.0 + e_dry) ** 2 / 4.0 - e_dry) * v12, -e_dry * (1.0 + e_dry) * v12 / 2.0
