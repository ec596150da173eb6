"""Parameters: the dimensionless collision (validated at the boundary) and SI sphere/liquid sets.

A :class:`Collision` carries the dimensionless groups of §4: St = m v1_0 / (6 pi mu a**2), the
rebound criterion (h_min, Pg, c_e), e_dry, the 2-3 film hf23, the initial 2-3 gap h23_0 and the
air gap d23 (Eq. 2.5d: h23_0 = d23 + hf23 unless given), and whether the 2-3 pair starts as the
glued doublet of §6.4.

A :class:`Physical` set is in SI units.  As in §4 and §6.4, ``a`` and ``m`` in the paper's
formulas are the REDUCED radius and mass of a pair of equal spheres: a = radius / 2, m = mass / 2
(the paper's a = 0.00635 m is half the 12.7 mm sphere radius).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .regime import Regime, report
from .result import Result, SIResult
from .validate import check, choice, count, finite, flag, number, positive


METHODS = ("DOP54", "RK45", "DOP853", "Radau", "LSODA")


#: the largest limits a run may be given: the event log holds max_events rows, and a run that
#: passes validation must end in bounded time (some seconds per 1e6 steps)
MAX_EVENTS, MAX_STEPS = 1_000_000, 100_000_000
#: the longest chain: its logs hold 2 N columns per row
MAX_N = 1000
#: the thickest film and the widest air gap on the first film's scale: a gap of 1e12 holds its
#: changes of order 1 to 1e-4 only, and at a film of 1e14 a collision ran to a wrong label
#: (St 0.5, h_min 0.05: RNC for FA); within these bounds the labels are those of the isolated
#: pairs they tend to (tests/test_boundary.py)
MAX_FILM, MAX_GAP = 1e6, 1e9


@dataclass(frozen=True)
class Settings:
    """How a collision is computed; every field validated here, at the boundary.

    ``rtol``, ``atol``: the integrator's tolerances (as scipy's RK45; rtol in [100 eps, 0.01],
    atol in (0, 0.01]); ``method``: the compiled Dormand-Prince 5(4) ("DOP54", the default) or, for
    comparison, a scipy OdeSolver; ``pairs``: the 1-D phases "exact" (closed forms and one
    quadrature) or "integrate"d like the coupled ones (comparison); ``t_max`` (> 0, may be inf),
    ``max_events`` (at most 1e6), ``max_steps`` (at most 1e8): the limits beyond which a run is
    ``undetermined``; ``v_rest``
    (in [0, 0.1]): the approach speed below which a pushed-shut pair rests in contact
    (:mod:`stokescradle.machine`); ``max_step`` (> 0, may be inf) and ``first_step`` (None: scipy's
    choice) of the integrator.
    """

    rtol: float = 1e-10
    atol: float = 1e-12
    method: str = "DOP54"
    pairs: str = "exact"
    t_max: float = math.inf
    max_events: int = 10_000
    max_steps: int = 200_000
    v_rest: float = 1e-4
    max_step: float = math.inf
    first_step: float | None = None

    def __post_init__(self):
        rtol = finite("rtol", self.rtol)
        check("rtol", rtol, 100 * np.finfo(float).eps <= rtol <= 1e-2, "in [2.2e-14, 0.01]")
        atol = finite("atol", self.atol)
        check("atol", atol, 0 < atol <= 1e-2, "in (0, 0.01]")
        choice("method", self.method, METHODS)
        choice("pairs", self.pairs, ("exact", "integrate"))
        v_rest = finite("v_rest", self.v_rest)
        check("v_rest", v_rest, 0 <= v_rest <= 0.1, "in [0, 0.1]")
        values = dict(rtol=rtol, atol=atol, v_rest=v_rest, t_max=positive("t_max", self.t_max, True),
                      max_events=count("max_events", self.max_events, hi=MAX_EVENTS),
                      max_steps=count("max_steps", self.max_steps, hi=MAX_STEPS),
                      max_step=positive("max_step", self.max_step, True),
                      first_step=None if self.first_step is None else positive("first_step", self.first_step))
        for k, v in values.items():
            object.__setattr__(self, k, v)


def resolve_Pg(kw: dict, St) -> dict:
    """Keywords with ``Pg_ref`` (fixed spheres and liquid, varying impact speed) replaced by the
    dimensionless glass-transition pressure at this St: Pg = Pg_ref / St, Eq. (6.7)."""
    if "Pg_ref" not in kw:
        return kw
    kw = dict(kw)
    kw["Pg"] = kw.pop("Pg_ref") / St
    return kw


CRITERIA = ("h_min", "Pg", "c_e")


def check_collisions(St, e_dry, h_min, Pg, c_e, hf23, d23, h23_0, doublet, Ca, rebound="single",
                     points=True) -> np.ndarray:
    """Validate collisions given as 1-D arrays (floats, nan where a criterion or h23_0 is not
    given; ``doublet`` booleans), every rule of :class:`Collision` at once.  Returns h23_0 with
    the default d23 + hf23 filled in.  The error names the parameter, its value, its allowed
    range and, if ``points``, the index of the first point that breaks it."""
    where = lambda mask: int(np.flatnonzero(mask)[0])

    def fail(name, mask, values, allowed):
        if np.any(mask):
            j = where(mask)
            raise ValueError(("point %d: " % j if points else "")
                             + f"{name} = {float(values[j])!r} is out of range: {name} must be {allowed}")
    with np.errstate(invalid="ignore"):
        fail("St", ~(St > 0) | ~np.isfinite(St), St, "> 0 and finite")
        fail("e_dry", ~((e_dry > 0) & (e_dry <= 1)), e_dry, "in (0, 1]")
        choice("rebound", rebound, ("single", "largest"))
        given = np.array([~np.isnan(a) for a in (h_min, Pg, c_e)])
        count = given.sum(axis=0)
        if np.any(count == 0):
            raise ValueError(("point %d: " % where(count == 0) if points else "")
                             + "h_min/Pg: give a rebound criterion: h_min in (0, 1), or Pg > 0 (or c_e > 0)")
        if rebound != "largest" and np.any(count > 1):
            j = where(count > 1)
            raise ValueError(("point %d: " % j if points else "")
                             + f"h_min/Pg: give only one of {[k for k, g in zip(CRITERIA, given[:, j]) if g]}, "
                             "or rebound='largest' to apply the largest critical gap of §6.3")
        fail("h_min", given[0] & ~((h_min > 0) & (h_min < 1)), h_min, "in (0, 1)")
        for name, values, g in (("Pg", Pg, given[1]), ("c_e", c_e, given[2])):
            fail(name, g & ~((values > 0) & np.isfinite(values)), values, "> 0 and finite")
        fail("Ca", ~(Ca > 0), Ca, "> 0 (inf: no capillary force)")
        fail("hf23", ~((hf23 > 0) & (hf23 <= MAX_FILM)), hf23, f"in (0, {MAX_FILM:g}]")
        fail("d23", ~((d23 >= 0) & (d23 <= MAX_GAP)), d23, f"in [0, {MAX_GAP:g}]")
        own = ~np.isnan(h23_0)
        fail("h23_0", own & ~((h23_0 > 0) & (h23_0 <= MAX_GAP + MAX_FILM)), h23_0,
             f"in (0, {MAX_GAP + MAX_FILM:g}]")
        gap = np.where(own, h23_0, d23 + hf23)
        low = given[0] & ~doublet & ~(gap > h_min)
        if np.any(low):
            j = where(low)
            name = "h23_0" if own[j] else "d23 + hf23"
            fail(name, low, gap, f"> h_min = {float(h_min[j])!r}: the 2-3 pair would start past its "
                                 "contact gap" + ("" if own[j] else " (or give h23_0)"))
    return gap


@dataclass(frozen=True)
class Collision:
    """One three-sphere collision in dimensionless form (§4), validated on construction.

    ``St`` = m v1_0 / (6 pi mu a**2) > 0; ``e_dry`` in (0, 1]; one rebound criterion: ``h_min``
    in (0, 1) (roughness, Eq. 6.2), ``Pg`` > 0 (glass transition, Eq. 6.7: contact where
    v / h**2 >= Pg inside the film; Pg <= 1 means contact at once, where the 1-2 films touch at
    t = 0) or ``c_e`` > 0 (elastohydrodynamic, Eq. 6.3), or several with ``rebound="largest"``
    (the largest critical gap applies, §6.3); ``hf23`` in (0, 1e6] the combined 2-3 film; ``d23`` in
    [0, 1e9] the air gap and ``h23_0`` > 0 the initial 2-3 gap (default d23 + hf23, Eq. 2.5d), which must
    exceed h_min unless ``doublet`` (the glued 2-3 pair of §6.4).  ``Ca`` > 0: the modified
    capillary number 3 mu a* v1_0 / (sigma h12_0) of §2, §6.1 (inf, the default: no capillary
    force, the paper's model); a finite Ca adds each pair's bridge, a constant attraction of
    strength 1/Ca on the force scale of §4 while its films overlap
    (:mod:`stokescradle.system.geometry`).
    """

    St: float
    e_dry: float = 1.0
    h_min: float | None = None
    Pg: float | None = None
    c_e: float | None = None
    hf23: float = 1.0
    d23: float = 0.0
    h23_0: float | None = None
    doublet: bool = False
    rebound: str = "single"
    Ca: float = math.inf

    def __post_init__(self):
        values = {k: number(k, getattr(self, k)) for k in ("St", "e_dry", "hf23", "d23", "Ca")}
        for k in CRITERIA + ("h23_0",):
            v = getattr(self, k)
            if v is not None:
                values[k] = number(k, v)
                check(k, v, not math.isnan(values[k]), "a number (None: not given)")
        doublet = flag("doublet", self.doublet)
        arr = {k: np.array([values.get(k, np.nan)]) for k in ("St", "e_dry", "hf23", "d23", "h23_0", "Ca") + CRITERIA}
        h23_0 = check_collisions(**arr, doublet=np.array([doublet]), rebound=self.rebound, points=False)
        values["h23_0"] = float(h23_0[0])
        for k, v in values.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "doublet", doublet)

    def chain(self) -> "Chain":
        """The same collision as a :class:`Chain` of three equal spheres: films (1, hf23), gaps
        (1, h23_0), sphere 1 at speed 1, the 2-3 pair glued if ``doublet``."""
        return Chain(St=self.St, films=(1.0, self.hf23), gaps=(1.0, self.h23_0), h_min=self.h_min,
                     e_dry=self.e_dry, Pg=self.Pg, c_e=self.c_e, glued=(False, self.doublet),
                     rebound=self.rebound, Ca=self.Ca)


def _sequence(name, value, size, default):
    """``value`` (None: ``default``; a scalar: repeated) as a tuple of ``size`` floats."""
    if value is None:
        if not default:                 # no default: the keyword needs a value
            raise TypeError(f"{name} = None is not a number")
        return tuple(default)
    if np.ndim(value) == 0:
        return (number(name, value),) * size
    items = tuple(np.asarray(value, dtype=object).ravel())
    if np.ndim(value) != 1 or len(items) != size:
        per = "sphere" if name in _PER_SPHERE else "pair"
        raise ValueError(f"{name}: {len(items)} values is out of range: {name} must have {size} (one per {per})")
    return tuple(number(f"{name}[{k}]", x) for k, x in enumerate(items))


_PER_SPHERE = ("radii", "masses", "velocities")
_PER_PAIR = ("films", "gaps", "h_min", "e_dry", "glued", "Ca")


def _size(values: dict, N) -> int:
    """The number of spheres, from ``N`` or the length of any sequence given."""
    sizes = {}
    if N is not None:
        sizes["N"] = count("N", N, lo=2, hi=MAX_N)
    for k, v in values.items():
        if v is not None and np.ndim(v) == 1:
            sizes[k] = len(v) + (0 if k in _PER_SPHERE else 1)
    if not sizes:
        raise ValueError("N: give the number of spheres N (>= 2), or radii, masses, velocities, films or gaps")
    if len(set(sizes.values())) > 1:
        raise ValueError("N: the lengths disagree: " + ", ".join(
            f"{k} {s - (0 if k in _PER_SPHERE or k == 'N' else 1)}" for k, s in sizes.items())
            + " (N spheres, N - 1 pairs)")
    n = next(iter(sizes.values()))
    check("N", n, 2 <= n <= MAX_N, f"in [2, {MAX_N}] (a chain of spheres; the last may be a wall)")
    return n


@dataclass(frozen=True)
class Chain:
    """A chain of 2 <= N <= 1000 spheres in a line, dimensionless on the first pair's scales (§4),
    validated on construction.

    ``St`` > 0: the Stokes number m_12 V / (6 pi mu a_12**2) of the first pair (its reduced mass
    and radius; V the velocity scale, the first pair's initial closing speed with the default
    ``velocities``).  Per sphere (N values, relative to sphere 1, which is normalised to 1):
    ``radii`` (default 1; in [1e-100, 1e100], within RADIUS_SPAN of sphere 1's), ``masses``
    (default radii**3: one density; within MASS_SPAN of sphere 1's), ``velocities`` (in units of
    V; default sphere 1 at 1, the others at rest).  The last sphere may be a plane wall: radius
    and mass inf.  Per pair (N - 1 values, or one for all): ``films`` the combined film thickness
    in units of the first pair's (films[0] = 1, default 1), ``gaps`` the initial solid gap
    (default: the films, i.e. films touching; a larger gap is an air gap), ``h_min`` the roughness
    gap (6.2), ``e_dry`` in (0, 1], ``glued`` (the pair starts glued, the doublet of §6.4; its
    spheres must start at one speed).  ``Pg`` (6.7) and ``c_e`` (6.3) are the first pair's groups;
    pair p's follow from its reduced radius (:mod:`stokescradle.system.geometry`).  One criterion,
    or several with ``rebound="largest"`` (§6.3).  A pair that is not glued must start with its gap
    above its roughness gap.  ``Ca`` > 0 per pair (or one for all: one liquid): the modified
    capillary number on the first pair's scales, 3 mu a_12 V / (sigma_p h12_0) (inf, the default:
    no bridge); pair p's bridge pulls with (a_p / a_12) / Ca_p while its films overlap
    (:mod:`stokescradle.system.geometry`).
    """

    St: float
    radii: tuple | None = None
    masses: tuple | None = None
    films: tuple | None = None
    gaps: tuple | None = None
    velocities: tuple | None = None
    h_min: object = None
    e_dry: object = 1.0
    Pg: float | None = None
    c_e: float | None = None
    glued: tuple | None = None
    rebound: str = "single"
    N: int | None = None
    Ca: object = math.inf

    def __post_init__(self):
        raw = {k: getattr(self, k) for k in _PER_SPHERE + _PER_PAIR}
        N = _size(raw, self.N)
        n = N - 1
        St = number("St", self.St)
        check("St", St, St > 0 and math.isfinite(St), "> 0 and finite")
        radii = _check_sphere("radii", _sequence("radii", self.radii, N, (1.0,) * N), RADIUS_SPAN)
        masses = _check_sphere("masses", _sequence("masses", self.masses, N, tuple(r ** 3 for r in radii)),
                               MASS_SPAN)
        _check_wall(radii, masses)
        radii, masses = tuple(r / radii[0] for r in radii), tuple(m / masses[0] for m in masses)
        films = _sequence("films", self.films, n, (1.0,) * n)
        for k, x in enumerate(films):
            check(f"films[{k}]", x, 1.0 / MAX_FILM <= x <= MAX_FILM, f"in [{1 / MAX_FILM:g}, {MAX_FILM:g}]")
        check("films[0]", films[0], films[0] == 1.0, "1: lengths are in units of the first pair's film")
        gaps = _sequence("gaps", self.gaps, n, films)
        velocities = _sequence("velocities", self.velocities, N, (1.0,) + (0.0,) * n)
        for k, x in enumerate(velocities):
            check(f"velocities[{k}]", x, math.isfinite(x), "finite")
        e_dry = _sequence("e_dry", self.e_dry, n, ())
        for k, x in enumerate(e_dry):
            check(f"e_dry[{k}]" if np.ndim(self.e_dry) else "e_dry", x, 0 < x <= 1, "in (0, 1]")
        glued = (False,) * n if self.glued is None else (flag("glued", self.glued),) * n \
            if np.ndim(self.glued) == 0 else tuple(flag(f"glued[{k}]", g) for k, g in enumerate(self.glued))
        if len(glued) != n:
            raise ValueError(f"glued: {len(glued)} values is out of range: glued must have {n} (one per pair)")
        Ca = _sequence("Ca", self.Ca, n, ())
        for k, x in enumerate(Ca):
            check(f"Ca[{k}]" if np.ndim(self.Ca) else "Ca", x, x > 0, "> 0 (inf: no capillary force)")
        h_min = None if self.h_min is None else _sequence("h_min", self.h_min, n, ())
        Pg = None if self.Pg is None else positive("Pg", self.Pg)
        c_e = None if self.c_e is None else positive("c_e", self.c_e)
        _check_criteria(h_min, Pg, c_e, self.rebound, np.ndim(self.h_min) > 0)
        _check_gaps(gaps, h_min, glued, velocities)
        values = dict(St=St, radii=radii, masses=masses, films=films, gaps=gaps, velocities=velocities,
                      e_dry=e_dry, glued=glued, h_min=h_min, Pg=Pg, c_e=c_e, N=N, Ca=Ca)
        for k, v in values.items():
            object.__setattr__(self, k, v)

    @property
    def wall(self) -> bool:
        return math.isinf(self.masses[-1])


#: how far a sphere's radius and mass may stand from sphere 1's (ratios), so that the pairs'
#: reduced radii and masses, their St and the momenta stay far inside the floats' range
RADIUS_SPAN, MASS_SPAN = 1e12, 1e36


def _check_sphere(name, xs, span):
    """radii or masses: in [1e-100, 1e100] (so that radii**3 stays finite), within ``span`` of
    sphere 1's (either way), inf for the last only."""
    N = len(xs)
    for k, x in enumerate(xs):
        check(f"{name}[{k}]", x, x == math.inf or 1e-100 <= x <= 1e100,
              "in [1e-100, 1e100] (any unit; inf for a wall, the last sphere only)")
        if math.isinf(x) and k != N - 1:
            raise ValueError(f"{name}[{k}] = inf is out of range: only the last sphere may be a wall")
        if k > 0 and math.isfinite(x) and math.isfinite(xs[0]):
            check(f"{name}[{k}]", x, 1.0 / span <= x / xs[0] <= span, f"within a factor {span:g} of {name}[0] = "
                  f"{xs[0]!r} (inf for a wall)")
    return xs


def _check_wall(radii, masses):
    N = len(radii)
    if math.isinf(radii[-1]) != math.isinf(masses[-1]):
        raise ValueError(f"radii[{N - 1}]/masses[{N - 1}]: a wall has infinite radius and mass, a sphere "
                         "finite ones (give both inf, or neither)")


def _check_criteria(h_min, Pg, c_e, rebound, per_pair):
    choice("rebound", rebound, ("single", "largest"))
    given = [k for k, v in (("h_min", h_min), ("Pg", Pg), ("c_e", c_e)) if v is not None]
    if not given:
        raise ValueError("h_min/Pg: give a rebound criterion: h_min > 0, or Pg > 0 (or c_e > 0)")
    if len(given) > 1 and rebound != "largest":
        raise ValueError(f"h_min/Pg: give only one of {given}, or rebound='largest' to apply the largest "
                         "critical gap of §6.3")
    for k, x in enumerate(h_min or ()):
        check(f"h_min[{k}]" if per_pair else "h_min", x, 0 < x and math.isfinite(x), "> 0 and finite")


def _check_gaps(gaps, h_min, glued, velocities):
    for k, (g, glue) in enumerate(zip(gaps, glued)):
        check(f"gaps[{k}]", g, 0 < g <= MAX_GAP + MAX_FILM, f"in (0, {MAX_GAP + MAX_FILM:g}]")
        if h_min is not None and not glue and not g > h_min[k]:
            raise ValueError(f"gaps[{k}] = {g!r} is out of range: gaps[{k}] must be > h_min = {h_min[k]!r}: "
                             "the pair would start past its contact gap (or glue it)")
        if glue and velocities[k] != velocities[k + 1]:
            raise ValueError(f"glued[{k}]: a glued pair's spheres move as one: velocities[{k}] = "
                             f"{velocities[k]!r} and velocities[{k + 1}] = {velocities[k + 1]!r} must be equal")


@dataclass(frozen=True)
class Physical:
    """Spheres and liquid in SI units; :meth:`collision` gives the dimensionless groups,
    :meth:`regime` where they stand against the paper's assumptions, :meth:`si` a result in SI units.

    radius, mass: of ONE sphere (m, kg); or density (kg/m3) instead of mass.  h12_0: combined
    1-2 film (m); hf23: combined final 2-3 film (m, default h12_0); h23_0: initial 2-3 gap (m,
    default d23 + hf23); viscosity mu (Pa s); v1_0 impact speed (m/s).  Rebound criteria, each
    optional: roughness h_b (m); Young's modulus E (Pa) and Poisson ratio nu (for h_e); glass
    transition pressure p_gt (Pa).  With several, the largest critical gap applies (§6.3).
    sigma: surface tension (N/m), optional (None: unknown, Ca not checked); theta: the contact
    angle (degrees, in [0, 90), default 0); the bridge pulls with 2 pi a* sigma cos(theta)
    (§6.1, a* = radius / 2), included in :meth:`collision` with ``capillary=True`` (:attr:`Ca`).

    Refused as impossible: a film (h12_0, hf23) not thinner than the radius; a density (given, or
    mass over volume) outside [1.2, 23000] kg/m3, from air (the paper neglects the air, §2) to
    osmium, the densest element: with a mass given this catches a radius typed in mm as metres
    (12.7 for 0.0127 makes 7.6e-6 kg/m3); with a density given a radius 1000 times too large is a
    possible sphere and is not caught.  A roughness h_b not below h12_0 (and, unless doublet, the
    initial 2-3 gap) is refused by name: the pair would start in contact.
    """

    radius: float
    viscosity: float
    h12_0: float
    v1_0: float = 1.0
    e_dry: float = 1.0
    mass: float | None = None
    density: float | None = None
    hf23: float | None = None
    h23_0: float | None = None
    d23: float = 0.0
    E: float | None = None
    nu: float | None = None
    p_gt: float | None = None
    h_b: float | None = None
    doublet: bool = False
    sigma: float | None = None
    theta: float = 0.0

    def __post_init__(self):
        for k in ("radius", "viscosity", "h12_0", "v1_0"):
            v = finite(k, getattr(self, k))
            check(k, v, v > 0, "> 0 (SI units)")
        if (self.mass is None) == (self.density is None):
            raise ValueError("mass/density: give exactly one of mass (kg, one sphere) or density (kg/m3)")
        for k in ("mass", "density", "hf23", "h23_0", "E", "p_gt", "h_b", "sigma"):
            v = getattr(self, k)
            if v is not None:
                check(k, v, finite(k, v) > 0, "> 0 (SI units)")
        check("d23", self.d23, finite("d23", self.d23) >= 0, ">= 0 (SI units)")
        check("theta", self.theta, 0 <= finite("theta", self.theta) < 90, "in [0, 90) degrees (a wetting liquid)")
        if (self.E is None) != (self.nu is None):
            raise ValueError("E/nu: give both Young's modulus E and Poisson ratio nu, or neither")
        if self.nu is not None:
            check("nu", self.nu, -1 < finite("nu", self.nu) < 0.5, "in (-1, 0.5)")
        if self.E is None and self.p_gt is None and self.h_b is None:
            raise ValueError("h_b/p_gt/E: give at least one rebound criterion (roughness h_b, "
                             "glass-transition pressure p_gt, or E and nu)")
        check("e_dry", self.e_dry, 0 < finite("e_dry", self.e_dry) <= 1, "in (0, 1]")
        self._check_sizes()
        self._check_groups()

    def _check_groups(self):
        """The groups of :meth:`collision` and :meth:`regime`, each finite and > 0 as a float (a
        radius of 1e300 m overflows St), or refused by the parameters it is made of."""
        groups = [("St", "radius, mass or density, viscosity, v1_0", lambda: self.St)]
        if self.p_gt is not None:
            groups.append(("Pg", "p_gt, h12_0, viscosity, radius, v1_0", lambda: self.Pg))
        if self.sigma is not None:
            groups.append(("Ca", "viscosity, radius, v1_0, sigma, theta, h12_0", lambda: self.Ca))
        if self.E is not None:
            groups += [("h_e", "E, nu, viscosity, radius, v1_0", lambda: self.h_e(self.v1_0)),
                       ("t_h", "E, nu, density, radius, v1_0", lambda: report(self).t_h)]
        groups.append(("p_d", "viscosity, radius, v1_0, h_b / E / p_gt", lambda: report(self).p_d))
        for name, made_of, value in groups:
            try:
                x = float(value())
            except (OverflowError, ZeroDivisionError):
                x = math.inf
            if not 0 < x < math.inf:
                raise ValueError(f"{made_of}: {name} = {x!r} is out of range: {name} must be > 0 and finite "
                                 "as a float")

    def _check_sizes(self):
        """The refusals of the class docstring: sizes no sphere and film can have."""
        for k in ("h12_0", "hf23"):
            v = getattr(self, k)
            if v is not None:
                check(k, v, v < self.radius, f"< radius = {self.radius!r} m: a film thicker than the sphere")
        try:
            rho = self.rho_s
        except OverflowError:           # radius**3 beyond the floats: a density of 0
            rho = 0.0
        if not 1.2 <= rho <= 23000.0:
            name = "density" if self.density is not None else "radius/mass: the density mass / (4/3 pi radius^3)"
            raise ValueError(f"{name} = {rho:.3g} kg/m3 is out of range: it must be in [1.2, 23000] (air to "
                             "osmium; radius in m, mass in kg, density in kg/m3: a radius typed in mm?)")
        if self.h_b is not None:
            check("h_b", self.h_b, self.h_b < self.h12_0, f"< h12_0 = {self.h12_0!r} m: the 1-2 pair would "
                  "start in contact")
            gap = self.h23_0 if self.h23_0 is not None else self.d23 + (self.hf23 or self.h12_0)
            if not self.doublet:
                check("h_b", self.h_b, self.h_b < gap, f"< the initial 2-3 gap {gap!r} m (h23_0, or d23 + "
                      "hf23): the 2-3 pair would start in contact (or give doublet)")

    # reduced quantities of a pair of equal spheres (§4)
    @property
    def a(self) -> float:
        return self.radius / 2.0

    @property
    def rho_s(self) -> float:
        """The solid density (kg/m3): given, or the mass over the sphere's volume."""
        return self.density if self.density is not None else self.mass / (4.0 / 3.0 * math.pi * self.radius ** 3)

    @property
    def m(self) -> float:
        mass = self.mass if self.mass is not None else self.density * 4.0 / 3.0 * math.pi * self.radius ** 3
        return mass / 2.0

    @property
    def St(self) -> float:
        """St = m v1_0 / (6 pi mu a**2), §4."""
        return self.m * self.v1_0 / (6.0 * math.pi * self.viscosity * self.a ** 2)

    def h_g(self, v_r: float) -> float:
        """Eq. (6.4): glass-transition gap (m) at relative speed v_r."""
        return math.sqrt(3.0 * self.viscosity * self.a * v_r / self.p_gt)

    def h_e(self, v_r: float) -> float:
        """Eq. (6.3): elastohydrodynamic gap (m), theta = 2 (1 - nu**2) / (pi E)."""
        theta = 2.0 * (1.0 - self.nu ** 2) / (math.pi * self.E)
        return (3.0 * math.pi * theta * self.viscosity * self.a ** 1.5 * v_r / math.sqrt(2.0)) ** 0.4

    @property
    def Ca(self) -> float | None:
        """The modified capillary number 3 mu a* v1_0 / (sigma cos(theta) h12_0) of §2, §6.1
        (None without sigma)."""
        if self.sigma is None:
            return None
        return 3.0 * self.viscosity * self.a * self.v1_0 / (self.sigma * math.cos(math.radians(self.theta)) * self.h12_0)

    @property
    def Pg(self) -> float:
        """Eq. (6.7): Pg = p_gt h12_0**2 / (3 mu a v1_0)."""
        return self.p_gt * self.h12_0 ** 2 / (3.0 * self.viscosity * self.a * self.v1_0)

    @property
    def Pg_ref(self) -> float:
        """Pg St = m p_gt h12_0**2 / (18 pi mu**2 a**3), independent of v1_0 (§6.4)."""
        return self.Pg * self.St

    def collision(self, criteria: tuple[str, ...] = ("roughness", "glass", "ehd"), capillary: bool = False) -> Collision:
        """Dimensionless :class:`Collision`; ``criteria`` selects which available criteria apply;
        ``capillary`` adds the bridges at :attr:`Ca` (sigma needed)."""
        if flag("capillary", capillary) and self.sigma is None:
            raise ValueError("sigma: capillary=True needs the surface tension sigma (N/m)")
        if isinstance(criteria, str) or not all(isinstance(c, str) for c in np.atleast_1d(criteria)):
            raise TypeError(f"criteria = {criteria!r} is not a tuple of names ('roughness', 'glass', 'ehd')")
        unknown = set(criteria) - {"roughness", "glass", "ehd"}
        if unknown:
            raise ValueError(f"criteria = {sorted(unknown)!r} is out of range: criteria must be among "
                             "'roughness', 'glass', 'ehd'")
        crit = {}
        if "roughness" in criteria and self.h_b is not None:
            crit["h_min"] = self.h_b / self.h12_0
        if "glass" in criteria and self.p_gt is not None:
            crit["Pg"] = self.Pg
        if "ehd" in criteria and self.E is not None:
            crit["c_e"] = self.h_e(self.v1_0) / self.h12_0
        hf23 = (self.hf23 if self.hf23 is not None else self.h12_0) / self.h12_0
        h23_0 = None if self.h23_0 is None else self.h23_0 / self.h12_0
        return Collision(St=self.St, e_dry=self.e_dry, hf23=hf23, d23=self.d23 / self.h12_0,
                         h23_0=h23_0, doublet=self.doublet, Ca=self.Ca if capillary else math.inf,
                         rebound="largest" if len(crit) > 1 else "single", **crit)

    def at_St(self, St: float) -> "Physical":
        """The same spheres and liquid with v1_0 chosen so that the Stokes number is ``St``."""
        return replace(self, v1_0=self.v1_0 * positive("St", St) / self.St)

    def regime(self, warn: bool = True) -> Regime:
        """The paper's groups for these spheres and liquid (:mod:`stokescradle.regime`); with
        ``warn``, a :class:`stokescradle.regime.RegimeWarning` for each assumption that fails."""
        r = report(self)
        if flag("warn", warn):
            r.warn(stacklevel=2)
        return r

    def si(self, result) -> SIResult:
        """``result`` (of this set's :meth:`collision`) in SI units: lengths on h12_0 (m), speeds
        on v1_0 (m/s), times on h12_0 / v1_0 (s), the scales of §4.  A result of another set
        (another St) is refused."""
        St = getattr(getattr(result, "params", None), "St", None)
        if not isinstance(result, Result) or St is None:
            raise TypeError(f"result = {result!r} is not a stokescradle Result of a simulation")
        check("result", f"a run at St = {St!r}", math.isclose(St, self.St, rel_tol=1e-9),
              f"a run of this Physical (St = {self.St!r}): convert a result with the set that made it")
        return SIResult(result, length=self.h12_0, speed=self.v1_0)


_SS = dict(radius=0.0127, mass=2 * 0.0336, e_dry=0.90, E=1.93e11, nu=0.35)
_CR = dict(radius=0.0127, mass=2 * 0.0328, e_dry=0.99, E=2.03e11, nu=0.28)

#: The experiment sets of §6.4 (Donahue et al. 2010b) and the §6.3 example.  v1_0 is a placeholder:
#: use :meth:`Physical.at_St`.  Figure 18's p_gt is not stated; 21 MPa is the two-sphere fit for
#: the same 5.1 Pa s oil (figure 16), by analogy with figure 17 taking 26 MPa for the 12 Pa s oil.
PRESETS: dict[str, Physical] = {
    "fig16-stainless": Physical(**_SS, viscosity=12.0, h12_0=294e-6, p_gt=26e6),
    "fig16-chrome": Physical(**_CR, viscosity=5.1, h12_0=180e-6, p_gt=21e6),
    "fig17-chrome": Physical(**_CR, viscosity=12.0, h12_0=412e-6, hf23=1534e-6, h23_0=10e-6,
                             p_gt=26e6, doublet=True),
    "fig18-chrome": Physical(**_CR, viscosity=5.1, h12_0=280e-6, hf23=1106e-6, h23_0=10e-6,
                             p_gt=21e6, doublet=True),
    "sec63-donahue": Physical(radius=0.0127, mass=2 * 0.0336, viscosity=12.0, h12_0=294e-6, v1_0=0.5,
                              e_dry=0.90, E=1.93e11, nu=0.35, p_gt=500e6, h_b=1e-6),
}
