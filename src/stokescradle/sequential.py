"""The sequential-binary model: a three-sphere collision as a series of isolated two-body wet
collisions, applied in the order the pairs meet (Donahue et al. 2010b), each by the closed forms
of §5.2.  An approximation to compare with, not the paper's model.

Each binary collision is instantaneous and happens where the two bodies' films touch, with their
closing speed w.  Its Stokes number is the pair's momentum number: St_eff w, St_eff = St times
the ratio of the pair's reduced mass to that of two single spheres (4/3 St for a sphere against a
glued doublet, as in §6.4); lengths are on the pair's film hf, so its contact gap is h_min / hf
(5.16).  Then (5.5)-(5.11): the pair separates at e_wet w with

    e_wet = e_dry (1 - St_s / (St_eff w)),  St_s = St_c (1 + e_dry) / e_dry,

or, when St_eff w <= St_s, sticks: the two move on as one rigid body (momentum exact), as the
doublet of §6.4 does, and a later collision is between that body and the third sphere.  With the
glass criterion the contact gap is where v / h**2 = Pg hf**2 / w first holds (the figure 16
closed form, :func:`stokescradle.pairwise.glass_e12`).  Elastohydrodynamic contact (c_e) has no
closed form here and is refused.

The result has the fields of :class:`stokescradle.Result`; the outcome labels are the exact
model's (a pair is separated when it ends out of its film, whatever its speed), and ``phases`` lists one
``("binary", "closed form")`` entry per collision.
"""
from __future__ import annotations

import math

import numpy as np

from . import pairwise as pw
from .outcome import PAIRS, label
from .params import Collision, Settings

#: a closing speed this small is round-off of the closed forms (e_dry = 1 with equal films gives
#: sphere 2 exactly sphere 1's speed after the 2-3 collision): zero, as in the exact model
ZERO = 1e-12


def _e_wet(c: Collision, P, w, hf):
    """e_wet of an isolated binary collision with momentum number P = St_eff w, approach w."""
    if c.Pg is not None:
        return float(pw.glass_e12(P, c.Pg * hf * hf / w, c.e_dry))
    return float(pw.e12(P, c.h_min / hf, c.e_dry))


class _Bodies:
    """Three spheres on a line, gaps h[0] (1-2) and h[1] (2-3), velocities u, glue flags."""

    def __init__(self, c: Collision):
        self.c, self.u = c, np.array([1.0, 0.0, 0.0])
        self.h = np.array([1.0, c.h23_0])
        self.hf = np.array([1.0, c.hf23])
        self.glued = [False, bool(c.doublet)]

    def body(self, sphere):
        """The spheres moving as one with ``sphere`` (glued neighbours)."""
        members = [sphere]
        while members[0] > 0 and self.glued[members[0] - 1]:
            members.insert(0, members[0] - 1)
        while members[-1] < 2 and self.glued[members[-1]]:
            members.append(members[-1] + 1)
        return members

    def closing(self, p):
        return self.u[p] - self.u[p + 1]

    def out(self, p):
        return not self.glued[p] and (self.h[p] > self.hf[p] or (self.h[p] == self.hf[p] and self.closing(p) <= 0))


def _collide(b: _Bodies, p):
    """The binary collision of pair p: the body of sphere p against that of sphere p + 1."""
    c, w = b.c, b.closing(p)
    left, right = b.body(p), b.body(p + 1)
    Ml, Mr = len(left), len(right)
    St_eff = c.St * 2.0 * Ml * Mr / (Ml + Mr)
    V = (Ml * b.u[p] + Mr * b.u[p + 1]) / (Ml + Mr)
    sep = _e_wet(c, St_eff * w, w, b.hf[p]) * w
    b.u[left] = V - sep * Mr / (Ml + Mr)
    b.u[right] = V + sep * Ml / (Ml + Mr)
    b.glued[p] = sep == 0.0
    if not b.glued[p]:
        b.h[p] = b.hf[p]


def _next(b: _Bodies):
    """(time to the next binary collision, pair), or (inf, -1)."""
    best = (math.inf, -1)
    for p in (0, 1):
        w = b.closing(p)
        if w <= ZERO or b.glued[p]:
            continue
        dt = 0.0 if b.h[p] <= b.hf[p] else (b.h[p] - b.hf[p]) / w
        best = min(best, (dt, p))
    return best


def run_sequential(c: Collision, s: Settings):
    """(outcome, e12, e23, e12_s, events, phases, t_end, n_contacts, reason) of the series of
    binary collisions; ``undetermined`` if ``s.max_events`` collisions do not end it."""
    if c.c_e is not None:
        raise ValueError("c_e: model='sequential' has closed forms for the roughness (h_min) and glass (Pg) "
                         "criteria only")
    b, t, events, phases, e12_s, full_sep, n = _Bodies(c), 0.0, [], [], math.nan, False, 0
    while True:
        dt, p = _next(b)
        if p < 0 or n >= s.max_events or t + dt > s.t_max:
            break
        b.h -= dt * np.array([b.closing(0), b.closing(1)]) * np.array([not b.glued[0], not b.glued[1]])
        t += dt
        events.append((t, PAIRS[p], "touch"))
        phases.append((t, "binary", "closed form"))
        _collide(b, p)
        n += 1
        events.append((t, PAIRS[p], "contact"))
        if not b.glued[p]:
            events.append((t, PAIRS[p], "separate"))
            if p == 0 and math.isnan(e12_s):
                e12_s = -b.closing(0)
        full_sep |= b.out(0) and b.out(1)
    if p >= 0:
        return "undetermined", math.nan, math.nan, e12_s, events, phases, t, n, (
            "max_events" if n >= s.max_events else "t_max")
    # out of its film, or leaving it: separated (zero final speed included, as in the exact model)
    sep = [not b.glued[q] and (b.h[q] > b.hf[q] or -b.closing(q) > 0.0) for q in (0, 1)]
    e = [max(-b.closing(q), 0.0) if sep[q] else 0.0 for q in (0, 1)]
    return label(True, sep[0], sep[1], full_sep), e[0], e[1], e12_s, events, phases, t, n, "certified"
