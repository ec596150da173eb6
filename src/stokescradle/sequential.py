"""The sequential-binary model: a collision of a chain as a series of isolated two-body wet
collisions, applied in the order the pairs meet (Donahue et al. 2010b), each by the closed forms
of §5.2.  An approximation to compare with, not the paper's model.

Each binary collision is instantaneous and happens where the two bodies' films touch, with their
closing speed w.  On its own scales (lengths on the pair's film hf, force on its reduced radius,
:mod:`stokescradle.system.geometry`) its Stokes number is P = St (m_eff / m_12) w / alpha, m_eff the
reduced mass of the two bodies (4/3 St for a sphere against a glued doublet of equal spheres, as
in §6.4), and its contact gap h_min / hf (5.16).  Then (5.5)-(5.11): the pair separates at
e_wet w with

    e_wet = e_dry (1 - St_s / P),  St_s = St_c (1 + e_dry) / e_dry,

or, when P <= St_s, sticks: the two move on as one rigid body (momentum exact), as the doublet of
§6.4 does, and a later collision is between that body and its neighbour.  With the glass criterion
the contact gap is where v / h**2 = Pg_p hf**2 / w first holds (the figure 16 closed form,
:func:`stokescradle.pairwise.glass_e12`).  Elastohydrodynamic contact (c_e) has no closed form here
and is refused.

The result has the fields of :class:`stokescradle.result.Result`; the outcome labels are the exact
model's (a pair is separated when it ends out of its film, whatever its speed), and ``phases``
lists one ``("binary", "closed form")`` entry per collision.
"""
from __future__ import annotations

import math

import numpy as np

from . import pairwise as pw
from .params import Chain, Settings
from .result import ModelRun, label, pair_names
from .system import geometry

#: a closing speed this small is round-off of the closed forms (e_dry = 1 with equal films gives
#: sphere 2 exactly sphere 1's speed after the 2-3 collision): zero, as in the exact model
ZERO = 1e-12


class _Bodies:
    """A chain's spheres on a line: gaps h (per pair), sphere velocities u, glue flags."""

    def __init__(self, c: Chain):
        self.c, self.u = c, np.array(c.velocities, float)
        self.M = np.array(c.masses, float)
        self.h, self.hf = np.array(c.gaps, float), np.array(c.films, float)
        self.glued = list(c.glued)
        g = geometry.pairs(c.radii, c.masses)
        self.alpha, self.a = g["alpha"], g["a"]
        self.m0 = float(g["m"][0])

    def body(self, sphere):
        """The spheres moving as one with ``sphere`` (glued neighbours)."""
        lo = hi = sphere
        while lo > 0 and self.glued[lo - 1]:
            lo -= 1
        while hi < len(self.u) - 1 and self.glued[hi]:
            hi += 1
        return list(range(lo, hi + 1))

    def closing(self, p):
        return self.u[p] - self.u[p + 1]

    def out(self, p):
        return not self.glued[p] and (self.h[p] > self.hf[p] or (self.h[p] == self.hf[p] and self.closing(p) <= 0))


def _e_wet(c: Chain, b: _Bodies, p, P, w):
    """e_wet of pair p's isolated binary collision with momentum number P, approach w."""
    hf = b.hf[p]
    if c.Pg is not None:
        Pg_p = c.Pg * b.a[0] / b.a[p]
        return float(pw.glass_e12(P, Pg_p * hf * hf / w, c.e_dry[p]))
    return float(pw.e12(P, c.h_min[p] / hf, c.e_dry[p]))


def _collide(b: _Bodies, p):
    """The binary collision of pair p: the body of sphere p against that of sphere p + 1."""
    c, w = b.c, b.closing(p)
    left, right = b.body(p), b.body(p + 1)
    Ml, Mr = b.M[left].sum(), b.M[right].sum()
    m_eff = float(geometry.reduced(Ml, Mr))
    sep = _e_wet(c, b, p, c.St * (m_eff / b.m0) * w / b.alpha[p], w) * w
    if math.isinf(Mr):
        b.u[left] = b.u[p + 1] - sep          # against the wall: the wall does not move
    else:
        V = (Ml * b.u[p] + Mr * b.u[p + 1]) / (Ml + Mr)
        b.u[left] = V - sep * Mr / (Ml + Mr)
        b.u[right] = V + sep * Ml / (Ml + Mr)
    b.glued[p] = sep == 0.0
    if not b.glued[p]:
        b.h[p] = b.hf[p]


def _next(b: _Bodies):
    """(time to the next binary collision, pair), or (inf, -1)."""
    best = (math.inf, -1)
    for p in range(len(b.h)):
        w = b.closing(p)
        if w <= ZERO or b.glued[p]:
            continue
        dt = 0.0 if b.h[p] <= b.hf[p] else (b.h[p] - b.hf[p]) / w
        best = min(best, (dt, p))
    return best


def run_sequential(c: Chain, s: Settings) -> ModelRun:
    """The series of binary collisions of a validated chain; ``undetermined`` if ``s.max_events``
    collisions do not end it."""
    if c.c_e is not None:
        raise ValueError("c_e: model='sequential' has closed forms for the roughness (h_min) and glass (Pg) "
                         "criteria only")
    b, t, events, phases, n, full_sep = _Bodies(c), 0.0, [], [], 0, False
    names, n_pairs = pair_names(c.N), c.N - 1
    e_s = [math.nan] * n_pairs
    while True:
        dt, p = _next(b)
        if p < 0 or n >= s.max_events or t + dt > s.t_max:
            break
        b.h -= dt * np.array([0.0 if b.glued[q] else b.closing(q) for q in range(n_pairs)])
        t += dt
        events.append((t, names[p], "touch"))
        phases.append((t, "binary", "closed form"))
        _collide(b, p)
        n += 1
        events.append((t, names[p], "contact"))
        if not b.glued[p]:
            events.append((t, names[p], "separate"))
            if math.isnan(e_s[p]):
                e_s[p] = -b.closing(p)
        full_sep |= all(b.out(q) for q in range(n_pairs))
    if p >= 0:
        return ModelRun("undetermined", (False,) * n_pairs, (math.nan,) * n_pairs, tuple(e_s), (math.nan,) * c.N,
                        events, phases, t, n, n, "max_events" if n >= s.max_events else "t_max")
    # out of its film, or leaving it: separated (zero final speed included, as in the exact model)
    sep = tuple(not b.glued[q] and (b.h[q] > b.hf[q] or -b.closing(q) > 0.0) for q in range(n_pairs))
    e = tuple(max(-b.closing(q), 0.0) if sep[q] else 0.0 for q in range(n_pairs))
    return ModelRun(label(True, sep, full_sep), sep, e, tuple(e_s), tuple(float(x) for x in b.u), events, phases,
                    t, n, n, "certified")
