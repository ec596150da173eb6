"""What a run of a chain gives back: the final partition into agglomerates, its label, the
restitution of each pair (5.1) and the final sphere velocities, and the record of the run.

A pair is *together* at the end if it is in its film (at rest there: a stalled pair, or one
resting at its film edge) or glued; otherwise it is *separated* (out of its film, whatever its
speed: a pair drifting apart at zero relative speed is separated with e = 0, as the paper reads
figure 9 at St = 8).  The agglomerates are the runs of spheres joined by pairs that are together;
``partition`` lists them as tuples of 1-based sphere numbers, in order along the chain.

Labels (``outcome``): for three spheres the paper's names, FA (one agglomerate), NC ((1, 2), (3)),
RNC ((1), (2, 3)), FS (all apart); for any other N, FA and FS where they apply, else the partition
written with the members of an agglomerate run together and agglomerates apart by ``|``
("12|3|45"; members apart by commas when N > 9).  A compound prefix ``FS/`` marks a run in which,
after the first contact, every pair was out of its film at once, and which ended otherwise than
FS; ``undetermined`` a run that a limit stopped first (``reason`` says which).

e_p (5.1) is the final separation speed of pair p over the velocity scale V (the first pair's
initial closing speed with the default velocities), 0 for a pair that ends together; e12, e23 and
e12_s are the paper's names for three spheres.  :meth:`Result.words` gives the outcome in words,
:class:`SIResult` a result in SI units (made by :meth:`stokescradle.params.Physical.si`).
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field

import numpy as np

from .state import KINDS
from .validate import choice

LABELS3 = {(False, False): "FA", (False, True): "NC", (True, False): "RNC", (True, True): "FS"}
NAMES3 = {"FA": "full agglomeration", "NC": "Newton's cradle", "RNC": "reverse Newton's cradle",
          "FS": "full separation"}


def pair_names(N: int) -> tuple:
    """Names of the pairs of N spheres: '12', '23', ... ('9-10' beyond nine spheres)."""
    sep = "" if N <= 9 else "-"
    return tuple(f"{i}{sep}{i + 1}" for i in range(1, N))


def partition(separated) -> tuple:
    """The agglomerates (tuples of 1-based sphere numbers) of a chain whose pairs are
    ``separated`` (booleans, one per pair)."""
    groups, current = [], [1]
    for p, sep in enumerate(separated):
        if sep:
            groups.append(tuple(current))
            current = []
        current.append(p + 2)
    groups.append(tuple(current))
    return tuple(groups)


def label(certified: bool, separated, full_sep: bool) -> str:
    """The outcome label of a run (module docstring)."""
    if not certified:
        return "undetermined"
    separated = tuple(bool(s) for s in separated)
    if len(separated) == 2:
        out = LABELS3[separated]
    elif all(separated):
        out = "FS"
    elif not any(separated):
        out = "FA"
    else:
        joint = "" if len(separated) + 1 <= 9 else ","
        out = "|".join(joint.join(str(i) for i in g) for g in partition(separated))
    return "FS/" + out if full_sep and out != "FS" else out


def _and(items) -> str:
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def describe(groups) -> str:
    """The agglomerates ``groups`` (:func:`partition`) in words, runs of lone spheres merged:
    ((1, 2), (3,)) is "spheres 1 and 2 together, 3 apart"."""
    parts, alone = [], []
    for g in tuple(groups) + ((),):
        if len(g) == 1:
            alone.extend(g)
            continue
        if alone:
            parts.append(_and(alone) + " apart")
            alone = []
        if g:
            parts.append(_and(g) + " together")
    return "spheres " + ", ".join(parts)


def sphere_velocities(v, masses, u0):
    """Sphere velocities from pair speeds ``v`` (v_p = u_p - u_{p+1}) and the conserved momentum
    of the initial velocities ``u0`` (for a wall, the last sphere: its own constant velocity)."""
    v, M, u0 = np.asarray(v, float), np.asarray(masses, float), np.asarray(u0, float)
    behind = np.concatenate([[0.0], np.cumsum(v)])          # u_1 - u_i
    if math.isinf(M[-1]):
        return u0[-1] + behind[-1] - behind
    u1 = (np.dot(M, u0) + np.dot(M, behind)) / M.sum()
    return u1 - behind


#: what an approximate model (:mod:`stokescradle.models`) returns for one chain, by name
ModelRun = namedtuple("ModelRun", "outcome separated e e_s velocities events phases t_end n_contacts steps "
                                  "reason")


@dataclass(frozen=True)
class Result:
    """One run of a chain (module docstring for ``outcome``, ``partition``, ``e``).  ``velocities``:
    the final sphere velocities (units of V); ``e_s``: each pair's speed when it first separated
    (nan: never); ``events``: (t, pair, kind) with kind touch / separate / contact / release;
    ``phases``: (t, kind, model) with kind free / pair / glued / coupled and model closed form /
    quadrature / DOP54 / scipy; ``t``, ``h``, ``v``: the sampled trajectory (``h``, ``v``: one
    column per pair); ``zero``: how a final speed that is zero in exact arithmetic was decided
    ("", "closed form" or "converged", :mod:`stokescradle.machine`); ``reason``: "certified" or the
    limit reached.  For three spheres ``e12``, ``e23``, ``e12_s``, ``h12``, ``h23``, ``v12``,
    ``v23`` are the paper's names of these."""

    outcome: str
    partition: tuple
    e: tuple
    e_s: tuple
    velocities: tuple
    events: tuple
    phases: tuple
    t: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    v: np.ndarray = field(repr=False)
    t_end: float = 0.0
    n_contacts: int = 0
    nfev: int = 0
    steps: int = 0
    zero: str = ""
    reason: str = ""
    params: object = field(default=None, repr=False)
    settings: object = field(default=None, repr=False)

    @property
    def pairs(self) -> tuple:
        return pair_names(len(self.e) + 1)

    def first(self, pair: str, kind: str) -> float:
        """Time of the first event of this pair (a name of :attr:`pairs`) and kind (touch,
        separate, contact or release; nan if none)."""
        choice("pair", pair, self.pairs)
        choice("kind", kind, KINDS)
        return next((t for t, p, k in self.events if p == pair and k == kind), math.nan)

    def words(self) -> str:
        """The outcome with its meaning: "NC (Newton's cradle: spheres 1 and 2 together, 3 apart)"."""
        if self.outcome == "undetermined":
            return f"undetermined (the limit {self.reason} came before a certain end)"
        name = NAMES3.get(self.outcome.removeprefix("FS/"), "") if len(self.e) == 2 else ""
        if self.outcome.startswith("FS/"):
            name = (name + " " if name else "") + "after a full separation"
        return f"{self.outcome} ({name + ': ' if name else ''}{describe(self.partition)})"

    e12 = property(lambda self: self.e[0])
    e23 = property(lambda self: self.e[1])
    e12_s = property(lambda self: self.e_s[0])
    h12 = property(lambda self: self.h[:, 0])
    h23 = property(lambda self: self.h[:, 1])
    v12 = property(lambda self: self.v[:, 0])
    v23 = property(lambda self: self.v[:, 1])

    def summary(self) -> dict:
        out = dict(outcome=self.outcome, partition=[list(g) for g in self.partition], e=list(self.e),
                   e_s=list(self.e_s), velocities=list(self.velocities), n_contacts=self.n_contacts,
                   t_end=self.t_end, zero=self.zero, reason=self.reason,
                   events=[list(e) for e in self.events], phases=[list(p) for p in self.phases])
        if len(self.e) == 2:
            out.update(e12=self.e12, e23=self.e23, e12_s=self.e12_s)
        return out


@dataclass(frozen=True)
class SIResult:
    """A :class:`Result` (``result``, dimensionless, §4) in SI units: ``length`` (m) and ``speed``
    (m/s) are the scales h12_0 and v1_0, ``time`` = length / speed (s).  ``t`` (s), ``h`` (m),
    ``v`` (m/s): the trajectory; ``velocities``: final sphere velocities (m/s); ``separation_speeds``:
    e of each pair times v1_0 (m/s); ``events``: (t in s, pair, kind); :meth:`first` in s."""

    result: Result
    length: float
    speed: float

    time = property(lambda self: self.length / self.speed)
    t = property(lambda self: self.result.t * self.time)
    h = property(lambda self: self.result.h * self.length)
    v = property(lambda self: self.result.v * self.speed)
    t_end = property(lambda self: self.result.t_end * self.time)
    velocities = property(lambda self: tuple(u * self.speed for u in self.result.velocities))
    separation_speeds = property(lambda self: tuple(e * self.speed for e in self.result.e))
    events = property(lambda self: tuple((t * self.time, p, k) for t, p, k in self.result.events))

    def first(self, pair: str, kind: str) -> float:
        """:meth:`Result.first` in seconds."""
        return self.result.first(pair, kind) * self.time

    def summary(self) -> dict:
        """The SI numbers of a run: scales, end time, final velocities and separation speeds, and
        each pair's first contact and first separation (s; nan: none)."""
        first = {kind: {p: self.first(p, kind) for p in self.result.pairs} for kind in ("contact", "separate")}
        return dict(length_scale_m=self.length, speed_scale_m_s=self.speed, time_scale_s=self.time,
                    t_end_s=self.t_end, velocities_m_s=list(self.velocities),
                    separation_speeds_m_s=list(self.separation_speeds),
                    first_contact_s=first["contact"], first_separation_s=first["separate"])
