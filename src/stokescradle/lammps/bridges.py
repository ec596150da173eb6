"""Capillary bridges in a LAMMPS deck (:mod:`.deck`): their surface tensions, and the stopping rule
of a chain they hold.

**The pull.**  Pair p's bridge pulls with c_p = (a_p / a_12) / Ca_p on the first pair's force scale
6 pi mu a_12^2 V / h12_0 while its films overlap (:mod:`stokescradle.system.geometry`); the plugin's
thin-film bridge pulls with 2 pi a* sigma (``pair_coeff ... sigma``, contact angle 0: sigma is the
user's sigma cos(theta)).  So in the deck's lj units (speed V = 1, h12_0 the first pair's film)
sigma_p = c_p 6 pi mu a_12^2 / (h12_0 2 pi a_p) = 3 mu a_12 / (Ca_p h12_0), and the plugin's pull
is F_p = 2 pi a*_p sigma_p with a*_p the reduced radius of its two atoms (a wall's atom's is the
sphere's to a relative 1e-6).

**The stopping rule.**  A pair its bridge holds sits in contact or near it and never comes to rest
off contact, so the rule of a chain without bridges (every pair out of its film and opening, or in
its film, off contact and at rest) would not end it.  A cluster is a run of pairs in their films
between pairs out of theirs (or the chain's ends); no force crosses its ends, so its centre of mass
moves uniformly.  For a cluster whose pairs all have a bridge, let

    L = KE_rel + sum_q [F_q (h_q - h_min,q) + k_q (h_min,q - h_q)^2 / 2 while h_q < h_min,q],

its kinetic energy relative to its centre of mass plus the bridges' and springs' potentials.  L never
grows: the film forces and the dashpots only dissipate.  A term of pair q is at least
-F_q^2 / (2 k_q) (its spring against its pull), so a pair p reaches its film edge only if
L >= F_p (hf_p - h_min,p) - sum_q F_q^2 / (2 k_q).  Below the least of these, the barrier, no bridge
of the cluster ever breaks: it ends as one body at its centre of mass's speed.  The discrete
contact can gain up to (pi / N_c)^2 of the kinetic energy with which it starts (the spring's
work over an entry overlap it skips, docs/dem.md), so the deck takes (1 + (pi / N_c)^2) KE_rel
(N_c steps in the shortest contact; with e_dry < 0.998 a contact loses more than that).

A pair is then settled when it is

* out of its film, its clusters' centres of mass not closing, and its gap beyond the film by more
  than the most the held clusters' internal motion can still close it (each gap of a held cluster
  stays below its film: the end sphere moves from the centre of mass by the mass shares times
  hf_q - h_q at most);
* in its film, and without a bridge: off contact and at rest (|v_r| < v_rest V), as without bridges;
* in its film, with a bridge: in a held cluster, or in contact and at rest at the spring's balance
  of its pull, v_r^2 + (k / m*) (h - h_eq)^2 < v_rest^2 (a cluster some of whose pairs have no
  bridge ends at rest: h_eq = h_min - F / k).

The final speed of a sphere is its cluster's centre of mass's, and the e of a pair out of its film
the difference of its clusters' (the same as its spheres' once the clusters are at rest).
"""
from __future__ import annotations

import math

import numpy as np

_NAME = "{}{}_{}"


def pulls(chain, R, a, mu, unit):
    """(sigma, F) per pair: the plugin's surface tension of each bridge from the chain's Ca (0 where
    Ca = inf), and the pull 2 pi a* sigma it gives (module docstring); ``R`` the atoms' radii,
    ``a`` the pairs' exact reduced radii, ``mu`` and ``unit`` (h12_0) the deck's."""
    Ca = np.asarray(chain.Ca, float)
    sigma = np.where(np.isinf(Ca), 0.0, 3.0 * mu * a[0] / (np.where(np.isinf(Ca), 1.0, Ca) * unit))
    atoms = R[:-1] * R[1:] / (R[:-1] + R[1:])
    return sigma, 2.0 * np.pi * atoms * sigma


#: a pair with a bridge whose films touch at t = 0 starts this fraction of its film inside it: its
#: bridge is then formed at once, as in the package (a pair is inside its film while h <= hf), where
#: the plugin's (h < hf) would otherwise depend on the rounding of the atoms' positions
INSIDE = 1e-9


def start_gaps(gaps, films, pull):
    """The initial gaps (on the first pair's film) that the deck places: those of the chain, a
    touching pair with a bridge :data:`INSIDE` of its film closer."""
    return np.where((pull > 0) & (gaps <= films), films * (1.0 - INSIDE), gaps)


def _v(kind, a, b):
    return "v_" + _NAME.format(kind, a, b)


class Rule:
    """The variables of the stopping rule of a chain with bridges (module docstring), for a deck's
    layout ``lay`` (:func:`.deck.layout`, with ``pull``) and numerics; ``f`` the deck's number text.
    Spheres s = 1..N, pair q joins spheres q and q + 1; an interval (a, b) is spheres a..b."""

    def __init__(self, lay, numerics, f):
        self.lay, self.f, self.N = lay, f, len(lay["R"])
        self.tol = numerics.v_rest
        self.gain = (math.pi / numerics.steps_per_contact) ** 2
        self.spans = [(a, b) for a in range(1, self.N + 1) for b in range(a, self.N + 1)]

    def _held_span(self, a, b):
        """Whether every pair of spheres a..b (two at least) has a bridge."""
        return b > a and all(self.lay["pull"][q - 1] > 0 for q in range(a, b))

    def _mass(self, a, b):
        return float(np.sum(self.lay["M"][a - 1:b]))

    def _cluster(self, a, b):
        """1 while spheres a..b are a cluster: its pairs in their films, the pairs at its ends not."""
        terms = [f"v_in{q}" for q in range(a, b)] + ([f"(1-v_in{a - 1})"] if a > 1 else []) \
            + ([f"(1-v_in{b})"] if b < self.N else [])
        return "*".join(terms)

    def _centre(self, a, b):
        M, total = self.lay["M"], self._mass(a, b)
        return "+".join(f"{self.f(M[s - 1] / total)}*vx[{s}]" for s in range(a, b + 1)) if b > a else f"vx[{a}]"

    def _held(self, a, b):
        """The lines of a cluster whose pairs all have a bridge: KE_rel (pairwise, exact with a
        wall's mass), the potentials, whether it is held, and the reach of its ends."""
        f, lay, total = self.f, self.lay, self._mass(a, b)
        M, hf, hm, k, F = lay["M"], lay["hf"], lay["h_min"], lay["kn"], lay["pull"]
        ke = "+".join(f"{f(0.5 * M[s - 1] * M[t - 1] / total)}*(vx[{s}]-vx[{t}])^2"
                      for s in range(a, b + 1) for t in range(s + 1, b + 1))
        q = range(a, b)
        pot = "+".join(f"{f(F[p - 1])}*(v_h{p}-{f(hm[p - 1])})+(v_h{p}<{f(hm[p - 1])})*{f(0.5 * k[p - 1])}"
                       f"*(v_h{p}-{f(hm[p - 1])})^2" for p in q)
        barrier = min(F[p - 1] * (hf[p - 1] - hm[p - 1]) for p in q) - sum(F[p - 1] ** 2 / (2 * k[p - 1]) for p in q)
        right = "+".join(f"{f(self._mass(a, p) / total)}*({f(hf[p - 1])}-v_h{p})" for p in q)
        left = "+".join(f"{f(self._mass(p + 1, b) / total)}*({f(hf[p - 1])}-v_h{p})" for p in q)
        name = lambda kind: _NAME.format(kind, a, b)        # noqa: E731
        return [f"variable {name('ke')} equal {ke}", f"variable {name('pot')} equal {pot}",
                f"variable {name('held')} equal ({f(1.0 + self.gain)}*{_v('ke', a, b)}+{_v('pot', a, b)})"
                f"<{f(barrier)}",
                f"variable {name('rr')} equal {right}", f"variable {name('rl')} equal {left}"]

    def clusters(self) -> list:
        """The lines of every interval's cluster indicator and centre-of-mass speed, of each
        sphere's final speed u_s, and of the held clusters'."""
        lines = ["# capillary bridges: per run of spheres a..b, c: a cluster, m: its centre of mass's speed; "
                 "held: its bridges never break (stokescradle.lammps.bridges)"]
        for a, b in self.spans:
            lines += [f"variable {_NAME.format('c', a, b)} equal {self._cluster(a, b)}",
                      f"variable {_NAME.format('m', a, b)} equal {self._centre(a, b)}"]
            if self._held_span(a, b):
                lines += self._held(a, b)
        for s in range(1, self.N + 1):
            terms = "+".join(f"{_v('c', a, b)}*{_v('m', a, b)}" for a, b in self.spans if a <= s <= b)
            lines.append(f"variable u{s} equal {terms}")
        return lines

    def _reach(self, p) -> str:
        """The most the held clusters beside pair p can still close it."""
        left = [f"{_v('c', a, p)}*{_v('held', a, p)}*{_v('rr', a, p)}" for a in range(1, p) if self._held_span(a, p)]
        right = [f"{_v('c', p + 1, b)}*{_v('held', p + 1, b)}*{_v('rl', p + 1, b)}"
                 for b in range(p + 2, self.N + 1) if self._held_span(p + 1, b)]
        return "+".join(left + right) or "0"

    def settled(self, p) -> str:
        """Whether pair p (1-based) is settled (module docstring)."""
        f, lay, i = self.f, self.lay, p - 1
        hf, hm, tol = f(lay["hf"][i]), f(lay["h_min"][i]), f(self.tol)
        out = f"(v_h{p}-{hf}>{self._reach(p)})*(v_u{p}-v_u{p + 1}<=0)"
        if lay["pull"][i] == 0:
            return f"{out}+(v_h{p}>{hm})*(v_h{p}<{hf})*(abs(v_vr{p})<{tol})"
        held = "+".join(f"{_v('c', a, b)}*{_v('held', a, b)}" for a, b in self.spans
                        if a <= p < b and self._held_span(a, b))
        k, F = lay["kn"][i], lay["pull"][i]
        rest = (f"(v_h{p}<{hm})*(v_vr{p}^2+{f(k / lay['m'][i])}*(v_h{p}-{f(lay['h_min'][i] - F / k)})^2"
                f"<{f(self.tol ** 2)})")
        return f"{out}+(v_h{p}<{hf})*(({held})||{rest})"

    def opening(self, p) -> str:
        """The final opening speed of pair p: its clusters' centres of mass's, once out of its film."""
        return f"(v_h{p}>{self.f(self.lay['hf'][p - 1])})*(v_u{p + 1}-v_u{p})"
