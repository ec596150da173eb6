"""The LAMMPS input for a chain of wetted spheres: one deck writer for every scene and law.

A deck is the recipe a DEM user takes home: ``lmp -in in.wet`` runs it and prints the final state
(each pair's e (5.1), the sphere velocities) and one ``RESULT key value ...`` line that
:mod:`stokescradle.lammps.driver` reads.  Two laws:

* ``"paper"``: ``pair_style wet/davis``, this package's plugin: the film force (2.2) with its taper
  while h_min < h < hf, and at h_min a linear spring-dashpot whose restitution is e_dry; with a
  finite ``Ca`` per pair also its capillary bridge while the films overlap (``sigma``, from Ca by
  :func:`.bridges.pulls`);
* ``"stock"``: what LAMMPS ships, set up as a DEM user would: ``pair_style hybrid/overlay
  granular lubricate``; a ``granular hooke`` contact at touching (h = 0) with ``damping
  coeff_restitution`` e_dry, and ``lubricate``'s squeeze term 6 pi mu a*^2 v / h only
  (flaglog 0, flagfld 0: no one-body drag) between its cutinner and cutoff, the gap held at
  ``h_in`` below cutinner (the force there is 6 pi mu a*^2 v / h_in) and no force beyond the film
  hf.  Its ``h_in`` is h_min as a user would set it, any fraction of the film, or per pair the
  one that matches (5.11) (:func:`calibrated_inner`).  ``lubricate`` needs one radius for all spheres,
  and LAMMPS ships no capillary force to go with it: the stock law takes no finite Ca.

Units are LAMMPS's ``lj`` on sphere 1: length R_1, mass M_1, speed V (the velocity unit of the
chain's ``velocities``: the first pair's initial closing speed with the default ones), so time
R_1 / V and viscosity M_1 V / R_1^2.  The first pair's film is
``film`` R_1 long (0.1 times the smallest radius over the thickest film): in a line the lubrication
force depends only on the gap, so the dimensionless result (St, the ratios, h_min / hf, e_dry)
does not depend on it.  The contact's stiffness is set by the largest ``overlap`` (a fraction of
h_min) at a reference speed v, the spread of the initial velocities (at least V), kn = m* (v /
(overlap h_min))^2 (a light sphere struck by a heavy one can close faster, up to about twice v,
and overlap more; a pair's bridge adds to v^2 the 2 F (hf - h_min) / m* its pull F can give), and
the step by ``steps_per_contact`` steps in the shortest dry contact t_c = pi / (omega_0
sqrt(1 - zeta^2)) (:func:`contact`).  A moving wall moves at its speed (``fix move linear``).  A
pair with a bridge whose films touch at t = 0 starts with its bridge formed
(:func:`.bridges.start_gaps`).

The run stops (``fix halt``, checked every ``check_every`` steps) when every pair is settled:
out of its film and opening, or in its film, off contact and at rest (|v_r| < v_rest V), and with
capillary bridges also in a cluster its bridges hold for ever (:mod:`.bridges`); or after
``max_steps`` (the driver then says ``undetermined``).  The compound prefix FS/ of the
paper's labels (every pair out of its film at once after one had been in it) is sampled at the
same steps.
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from .. import __version__
from .. import pairwise as pw
from ..params import Chain
from ..result import pair_names
from ..system.geometry import pairs
from ..validate import check, choice, count, number
from . import bridges

LAWS = ("paper", "stock")


@dataclass(frozen=True)
class Numerics:
    """The DEM numerics of a LAMMPS run, validated on construction."""

    steps_per_contact: int = 50
    overlap: float = 0.02
    v_rest: float = 1e-6
    max_steps: int = 20_000_000
    check_every: int = 100

    def __post_init__(self):
        n = count("steps_per_contact", self.steps_per_contact, lo=10, hi=10_000)
        overlap = number("overlap", self.overlap)
        check("overlap", overlap, 0 < overlap <= 0.5, "in (0, 0.5] (a fraction of h_min)")
        v_rest = number("v_rest", self.v_rest)
        check("v_rest", v_rest, 0 < v_rest <= 1e-2, "in (0, 0.01]")
        every = count("check_every", self.check_every)
        check("check_every", every, every <= 10_000, "in [1, 10000]")
        steps = count("max_steps", self.max_steps)
        check("max_steps", steps, every <= steps <= 1_000_000_000, "in [check_every, 1e9]")
        for k, v in dict(steps_per_contact=n, overlap=overlap, v_rest=v_rest, check_every=every,
                         max_steps=steps - steps % every).items():
            object.__setattr__(self, k, v)


def calibrated_inner(h_min) -> float:
    """The stock law's inner gap h_in (on the film) that gives (5.11) exactly: its momentum
    integral from contact to the film, 1 + ln(1 / h_in), equals the paper's St_c(h_min) of (5.5),
    the film's integral of (1 - h)^2 / h from h_min to 1.  The stock integral is at least 1 (h_in
    at the film), so no inner gap matches where St_c(h_min) <= 1, i.e. h_min >= 0.0997024: there
    the stock law dissipates more than the paper's whatever its cut-offs."""
    St_c = float(pw.St_c(h_min))
    if St_c <= 1.0:
        raise ValueError(f"h_min = {float(h_min):.12g} is out of range: the calibrated stock law needs "
                         f"h_min < 0.0997024 (St_c(h_min) = {St_c:.6g} <= 1, the least the stock law can dissipate)")
    return math.exp(1.0 - St_c)


def supported(chain, law, inner=None):
    """Refuse, by name, what the LAMMPS decks do not hold: glued pairs, the glass-transition and
    EHD criteria (the contact gap is fixed per type pair), and for the stock law a capillary
    bridge and unequal radii (``pair lubricate`` is monodisperse), so also a wall."""
    choice("law", law, LAWS)
    if chain.h_min is None or chain.Pg is not None or chain.c_e is not None:
        raise ValueError("Pg/c_e: only the roughness criterion h_min is supported in LAMMPS (the contact gap "
                         "is fixed per type pair)")
    if any(chain.glued):
        raise ValueError("glued: a glued pair is not supported in LAMMPS (it would need a bond)")
    if law == "stock" and any(math.isfinite(x) for x in chain.Ca):
        raise ValueError(f"Ca = {chain.Ca!r} is out of range: law='stock' has no capillary force (Ca must be inf; "
                         "law='paper' takes a finite Ca)")
    if law == "stock" and len(set(chain.radii)) > 1:
        raise ValueError(f"radii = {chain.radii!r} is out of range: the stock law needs equal radii "
                         "(pair lubricate is monodisperse)")
    if inner is not None:
        check("inner", inner, law == "stock", "None for law='paper' (it is the stock law's inner gap)")
        if inner != "calibrated":
            x = number("inner", inner)
            check("inner", x, 0 < x < 1, "in (0, 1) (a fraction of each pair's film), or 'calibrated'")


def _inner(inner, h_min, hf):
    """The stock law's inner gap of each pair on its own film: h_min (a user's choice), a number
    for all, or per pair the one that matches (5.11) at that pair's h_min / hf."""
    if inner is None:
        return h_min / hf
    if inner == "calibrated":
        return np.array([calibrated_inner(x) for x in h_min / hf])
    return np.full(len(hf), float(inner))


#: a wall is an atom this many times the largest sphere's radius (and its fifth power times the
#: mass), not integrated: the plugin's reduced radius a* of the wall pair is then the sphere's to a
#: relative 1e-6 (and its reduced mass to round-off), below the step's error; positions of 1e6
#: radii still resolve a gap to 1e-10 radii
WALL = 1e6


def contact(m, h_min, e_dry, overlap, v_ref, steps_per_contact):
    """(kn, dt) of linear spring-dashpot contacts of reduced masses ``m`` and contact gaps
    ``h_min`` (arrays, or scalars): the stiffness that keeps the largest overlap at ``v_ref`` to
    ``overlap`` h_min, and the step that puts ``steps_per_contact`` steps in the shortest contact
    t_c = pi / (omega_0 sqrt(1 - zeta^2)), zeta = -ln e / sqrt(pi^2 + ln^2 e) (e = e_dry exactly)."""
    m, h_min, e = np.asarray(m, float), np.asarray(h_min, float), np.asarray(e_dry, float)
    kn = m * (v_ref / (overlap * h_min)) ** 2
    zeta = -np.log(e) / np.sqrt(np.pi ** 2 + np.log(e) ** 2)
    t_c = np.pi / (np.sqrt(kn / m) * np.sqrt(1.0 - zeta ** 2))
    return kn, float(np.min(t_c)) / steps_per_contact


def layout(chain, numerics: Numerics) -> dict:
    """The scene in LAMMPS units: per sphere radius, mass, x, u (a wall as the atom of
    :data:`WALL`); per pair film hf, contact gap h_min, reduced mass, stiffness kn, e_dry, the
    bridge's surface tension sigma and pull (0: none); the viscosity mu, the film unit and the
    step dt."""
    R, M = np.asarray(chain.radii, float), np.asarray(chain.masses, float)
    films, gaps = np.asarray(chain.films, float), np.asarray(chain.gaps, float)
    unit = 0.1 * R.min() / films.max()
    g = pairs(R, M)                      # the reduced radii and masses, a wall's exactly
    if chain.wall:
        R, M = R.copy(), M.copy()
        R[-1], M[-1] = WALL * R[:-1].max(), WALL ** 5 * M[:-1].max()
    u = np.asarray(chain.velocities, float)
    h_min, hf = np.asarray(chain.h_min, float) * unit, films * unit
    e = np.asarray(chain.e_dry, float)
    mu = g["m"][0] / (6.0 * np.pi * g["a"][0] ** 2 * chain.St)
    sigma, pull = bridges.pulls(chain, R, g["a"], mu, unit)
    x = np.concatenate([[0.0], np.cumsum(R[:-1] + R[1:] + bridges.start_gaps(gaps, films, pull) * unit)])
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):     # refused just below instead
        v_ref = np.hypot(max(1.0, float(u.max() - u.min())), np.sqrt(2.0 * pull * (hf - h_min) / g["m"]))
        kn, dt = contact(g["m"], h_min, e, numerics.overlap, v_ref, numerics.steps_per_contact)
    return _checked(dict(R=R, M=M, x=x, u=u, hf=hf, h_min=h_min, m=g["m"], kn=kn, e=e, mu=mu, unit=unit, dt=dt,
                         sigma=sigma, pull=pull))


def _checked(lay):
    """``lay`` if every number of it is finite (and positive, but for the speeds, positions and
    bridges, which may be 0): a deck with inf, nan or a zero step would not run.  The bridges'
    energy scale pull^2 / (2 kn) (their held-cluster barrier, :mod:`.bridges`) too."""
    with np.errstate(over="ignore"):
        energy = np.asarray(lay["pull"], float) ** 2 / (2.0 * np.asarray(lay["kn"], float))
    for k, v in dict(lay, energy=energy).items():
        v = np.atleast_1d(np.asarray(v, float))
        zero_ok = k in ("x", "sigma", "pull", "energy")
        ok = np.isfinite(v) & (True if k == "u" else (v >= 0.0) if zero_ok else (v > 0.0))
        if not np.all(ok):
            raise ValueError(f"St/h_min/films/gaps/velocities/Ca/overlap: the deck's {k} = {float(v[~ok][0])!r} is "
                             "out of range: it must be finite (and > 0) as a float; the chain's scales are too "
                             "far apart for one deck")
    return lay


def number_text(x) -> str:
    """A number as LAMMPS reads it back exactly: the shortest repr that round-trips."""
    return repr(float(x))


_f = number_text


def _header(chain, law, lay, numerics, inner) -> list:
    n = chain.N - 1
    law_line = ("paper: pair_style wet/davis (stokescradle's plugin)" if law == "paper" else
                "stock: granular hooke + lubricate, inner gap h_in = "
                + ", ".join(_f(x) for x in inner) + " hf")
    return [
        f"# stokescradle {__version__}: a head-on wet collision of {chain.N} spheres in a line (Davis 2019, "
        "J. Fluid Mech.)",
        f"# law {law_line}",
        "# run:  lmp -in in.wet" + (" -var plugin $(python -m stokescradle lammps build)" if law == "paper" else ""),
        "#       (or mpiexec -np 2 lmp -in in.wet ...); prints e of each pair and one RESULT line",
        "# units lj on sphere 1: length R_1, mass M_1, speed V (the unit of the velocities), time R_1/V,",
        "#   viscosity M_1 V / R_1^2.  In SI, for a sphere 1 of R_1 [m], M_1 [kg] at V [m/s]: t [s] = t_lj R_1/V,",
        "#   v [m/s] = v_lj V, x [m] = x_lj R_1, mu [Pa s] = mu_lj M_1 V / R_1^2, kn [N/m] = kn_lj M_1 V^2 / R_1^2.",
        f"# the 1-2 film is {_f(lay['unit'])} R_1 here; in a line the result depends on St, the ratios, h_min/hf and",
        "#   e_dry only, not on the film's size.",
        f"# St = {_f(chain.St)} (m_12 V / (6 pi mu a_12^2), reduced mass and radius of pair 1-2)",
        f"# numerics: {numerics.steps_per_contact} steps per dry contact, overlap <= {_f(numerics.overlap)} h_min "
        f"(stiffness), rest below {_f(numerics.v_rest)} V, at most {numerics.max_steps} steps",
        f"# spheres (1..{chain.N}): radius, mass, initial velocity; pairs (1..{n}): film hf, contact gap h_min, "
        "kn, e_dry",
    ] + [f"#   sphere {i + 1}: R {_f(lay['R'][i])}  M {_f(lay['M'][i])}  u {_f(lay['u'][i])}" for i in range(chain.N)] \
      + [f"#   pair {p + 1}-{p + 2}: hf {_f(lay['hf'][p])}  h_min {_f(lay['h_min'][p])}  kn {_f(lay['kn'][p])}  "
         f"e_dry {_f(lay['e'][p])}" + (f"  bridge: Ca {_f(chain.Ca[p])}, sigma {_f(lay['sigma'][p])}, pull "
                                       f"{_f(lay['pull'][p])}" if lay["pull"][p] > 0 else "") for p in range(n)]


def _atoms(chain, lay) -> list:
    N, R = chain.N, lay["R"]
    big = R[:-1].max() if chain.wall else R.max()
    lo, hi, side = lay["x"][0] - 2 * big, lay["x"][-1] + 2 * big, R.max() + 1.0
    lines = ["units lj", "atom_style sphere", "atom_modify map array", "dimension 3",
             "boundary s f f          # shrink-wrapped along the line: the spheres may fly apart",
             "comm_modify vel yes     # the film force needs the neighbours' velocities, also on ghost atoms",
             f"region box block {_f(lo)} {_f(hi)} {_f(-side)} {_f(side)} {_f(-side)} {_f(side)}",
             f"create_box {N} box      # one atom type per sphere: per-pair coefficients"]
    for i in range(N):
        lines += [f"create_atoms {i + 1} single {_f(lay['x'][i])} 0 0",
                  f"set atom {i + 1} diameter {_f(2 * R[i])} mass {_f(lay['M'][i])} vx {_f(lay['u'][i])}"]
    if not chain.wall:
        return lines + [f"group mobile id 1:{N}"]
    return lines + [f"group mobile id 1:{N - 1}", f"group wall id {N}",
                    f"fix wall wall move linear {_f(lay['u'][-1])} 0 0   # the wall: at its own speed, whatever acts"]


#: what a pair style needs of a type pair: its types ("I J" or "* *"), film hf, contact gap
#: h_min, stiffness kn, dry restitution e, sphere radius R, inner gap (the stock law's) and the
#: bridge's surface tension sigma (the plugin's; 0: none)
TypePair = namedtuple("TypePair", "types hf h_min kn e R inner sigma", defaults=(0.0,))


def pair_lines(law, pairs, mu, plugin="wetdavisplugin.so") -> list:
    """The pair style of ``law`` and its coefficients for ``pairs`` (:class:`TypePair`, the first
    for "* *": a pair of types not listed keeps it), with viscosity ``mu``."""
    if law == "paper":
        bridged = any(q.sigma > 0 for q in pairs)
        lines = [f"variable plugin index {plugin}   # the plugin's library (-var plugin <path> overrides it)",
                 "plugin load ${plugin}", "pair_style wet/davis",
                 "# pair_coeff I J hf h_min mu kn e_dry" + (" [sigma S]: S = 3 mu a_12 / (Ca h12_0), the bridge "
                                                            "2 pi a* S while h < hf" if bridged else "")]
        return lines + [f"pair_coeff {q.types} {_f(q.hf)} {_f(q.h_min)} {_f(mu)} {_f(q.kn)} {_f(q.e)}"
                        + (f" sigma {_f(q.sigma)}" if q.sigma > 0 else "") for q in pairs]
    cut = [(2 * q.R + q.inner * q.hf, 2 * q.R + q.hf) for q in pairs]
    lines = [f"pair_style hybrid/overlay granular lubricate {_f(mu)} 0 0 {_f(cut[0][0])} {_f(cut[0][1])} 1 0",
             "# granular: contact at touching, restitution e_dry; lubricate: cutinner = 2R + h_in, cutoff = 2R + hf"]
    for q, (inner, outer) in zip(pairs, cut):
        lines += [f"pair_coeff {q.types} granular hooke {_f(q.kn)} {_f(q.e)} damping coeff_restitution "
                  "tangential linear_nohistory 0 0", f"pair_coeff {q.types} lubricate {_f(inner)} {_f(outer)}"]
    return lines


def _type_pairs(chain, lay, inner) -> list:
    """Sphere i is atom type i: pair p joins types p and p + 1; "* *" takes pair 1-2's values
    (pairs that are not neighbours never come within a film)."""
    inner = np.full(chain.N - 1, np.nan) if inner is None else inner
    return [TypePair("* *" if p < 0 else f"{p + 1} {p + 2}", lay["hf"][q], lay["h_min"][q], lay["kn"][q],
                     lay["e"][q], lay["R"][0], inner[q], lay["sigma"][q]) for p in range(-1, chain.N - 1)
            for q in [max(p, 0)]]


def _rule(lay, numerics):
    """The stopping rule of a chain with capillary bridges (:class:`.bridges.Rule`), None without."""
    return bridges.Rule(lay, numerics, _f) if lay["pull"].any() else None


def _stop(chain, lay, law, numerics) -> list:
    """Per pair its gap h_p and closing speed vr_p, whether it is settled, and the run's end; with
    bridges, the clusters' variables (:mod:`.bridges`)."""
    n, tol, every = chain.N - 1, _f(numerics.v_rest), numerics.check_every
    rule = _rule(lay, numerics)
    lines = []
    for p in range(n):
        i, j = p + 1, p + 2
        hf, hc = _f(lay["hf"][p]), _f(lay["h_min"][p] if law == "paper" else 0.0)
        settled = (f"(v_h{i}>{hf})*(v_vr{i}<=0)+(v_h{i}>{hc})*(v_h{i}<{hf})*(abs(v_vr{i})<{tol})" if rule is None
                   else rule.settled(i))
        lines += [f"variable h{i} equal x[{j}]-x[{i}]-{_f(lay['R'][p] + lay['R'][p + 1])}",
                  f"variable vr{i} equal vx[{i}]-vx[{j}]",
                  f"variable in{i} equal v_h{i}<{hf}",
                  f"variable set{i} equal {settled}",
                  f"variable e{i} equal " + (f"(v_h{i}>{hf})*(-v_vr{i})" if rule is None else rule.opening(i))]
    lines += [] if rule is None else rule.clusters()
    every_pair = "*".join(f"v_set{p + 1}" for p in range(n))
    inside = "+".join(f"v_in{p + 1}" for p in range(n))
    return lines + [
        f"variable done equal {every_pair}",
        f"variable anyin equal ({inside})>0",
        f"fix film all ave/time {every} 1 {every} v_anyin ave running   # > 0 once a pair has been in its film",
        f"variable allout equal (({inside})==0)*(f_film>0)",
        f"fix fs all ave/time {every} 1 {every} v_allout ave running    # > 0 once all were out after that",
        f"fix stop all halt {every} v_done > 0.5 error continue",
    ]


def _report(chain, lay, numerics) -> list:
    """The printed e of each pair and the RESULT line: done, fs, steps, time, per pair whether it
    is out of its film (apart) and e, per sphere its velocity (with bridges its cluster's)."""
    speed = "vx[{}]" if _rule(lay, numerics) is None else "v_u{}"
    names = pair_names(chain.N)
    lines = [f'print "e{name} = $(v_e{p + 1}:%.12g)"' for p, name in enumerate(names)]
    fields = ["done $(v_done)", "fs $(f_fs>0)", "steps $(step)", "time $(time:%.12g)"]
    fields += [f"apart{p + 1} $(v_h{p + 1}>{_f(lay['hf'][p])}) e{p + 1} $(v_e{p + 1}:%.12g)"
               for p in range(chain.N - 1)]
    fields += [f"u{i + 1} $({speed.format(i + 1)}:%.12g)" for i in range(chain.N)]
    return lines + ['print "RESULT ' + " ".join(fields) + '"']


def write(chain, law="paper", numerics=None, inner=None, plugin="wetdavisplugin.so") -> str:
    """The deck (text) for a validated :class:`stokescradle.params.Chain` under ``law`` ("paper"
    or "stock"; ``inner`` the stock law's inner gap on each pair's film: None for h_min, a
    number, or "calibrated" (:func:`calibrated_inner` of each pair's h_min / hf);
    ``plugin`` the library the paper's law loads unless ``-var plugin`` says otherwise)."""
    numerics = Numerics() if numerics is None else numerics
    for name, x, kind in (("chain", chain, Chain), ("numerics", numerics, Numerics)):
        if not isinstance(x, kind):
            raise TypeError(f"{name} = {x!r} is not a {kind.__name__}")
    supported(chain, law, inner)
    lay = layout(chain, numerics)
    if law == "stock":
        inner = _inner(inner, lay["h_min"], lay["hf"])
    skin = _f(lay["hf"].max())
    body = (_atoms(chain, lay) + pair_lines(law, _type_pairs(chain, lay, inner), lay["mu"], plugin)
            + [f"neighbor {skin} nsq", "neigh_modify every 1 delay 0 check yes",
               "fix move mobile nve/sphere", f"timestep {_f(lay['dt'])}"]
            + _stop(chain, lay, law, numerics)
            + ["thermo_style custom step time", "thermo 0", f"run {numerics.max_steps}"]
            + _report(chain, lay, numerics))
    return "\n".join(_header(chain, law, lay, numerics, inner) + [""] + body) + "\n"
