"""A scene only a DEM engine holds: a freely cooling wet granular gas in a periodic box.

``n_side**3`` equal spheres (radius 1, mass 1 in LAMMPS's lj units) on a cubic lattice with a small
random shift (no film wetted at the start) at solid fraction ``phi``, Gaussian velocities with zero
momentum scaled so that the rms relative speed is V = 1 exactly; every pair has the film hf = 0.1,
the contact gap h_min (on the film) and e_dry, and St = m* V / (6 pi mu a*^2) on V.  The initial
state is drawn here (numpy, ``seed``), so every law and rank count starts from the same bits.

The run prints, ``n_out`` times, the kinetic energy over its initial value, the pairs within their
films, in dry contact, and the clusters (spheres joined while their films overlap; singletons
count).  With ``newton off`` the plugin's pair force is computed on each rank for its own atoms
in one order, so on 1 and 2 ranks the atoms come out the same to the last bit (observed, not
promised by LAMMPS); the stock ``lubricate`` does not.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..validate import check, choice, count, number
from . import deck, run

FILM = 0.1
MAX_PARTICLE_STEPS = 2e9


@dataclass(frozen=True)
class Gas:
    """The gas and its numerics, validated on construction."""

    St: float = 10.0
    h_min: float = 0.05
    e_dry: float = 0.9
    n_side: int = 6
    phi: float = 0.2
    t_end: float = 10.0
    n_out: int = 10
    seed: int = 20190601
    steps_per_contact: int = 20
    overlap: float = 0.05

    def __post_init__(self):
        for k, lo, hi in (("St", 0.01, 1e4), ("h_min", 1e-3, 0.5), ("e_dry", 1e-3, 1.0), ("phi", 0.01, 0.3),
                          ("t_end", 1e-3, 1e3), ("overlap", 1e-3, 0.5)):
            x = number(k, getattr(self, k))
            check(k, x, lo <= x <= hi, f"in [{lo:g}, {hi:g}]")
        for k, lo, hi in (("n_side", 2, 20), ("n_out", 1, 100), ("steps_per_contact", 10, 1000), ("seed", 1, 2**31)):
            n = count(k, getattr(self, k))
            check(k, n, lo <= n <= hi, f"in [{lo}, {hi}]")
        # a bound on the run (about 40-80 ns per particle-step here: at most some 3 minutes)
        work = scales(self)["every"] * self.n_out * self.N
        check("t_end", self.t_end, work <= MAX_PARTICLE_STEPS,
              f"such that the run takes at most {MAX_PARTICLE_STEPS:.0e} particle-steps (this one: {work:.2g}; "
              "shorten t_end, or raise overlap, or lower steps_per_contact or n_side)")

    @property
    def N(self) -> int:
        return self.n_side ** 3

    @property
    def box(self) -> float:
        return (self.N * 4.0 / 3.0 * math.pi / self.phi) ** (1.0 / 3.0)


def initial(gas: Gas):
    """Positions (lattice + shift, no two films touching) and velocities (rms relative speed 1)."""
    rng = np.random.default_rng(gas.seed)
    step = gas.box / gas.n_side
    shift = min(0.25 * (step - 2.0 - 2 * FILM), 0.5)
    check("phi", gas.phi, shift > 0, "low enough that the lattice leaves the films apart")
    grid = (np.indices((gas.n_side,) * 3).reshape(3, -1).T + 0.5) * step
    x = grid + rng.uniform(-shift, shift, grid.shape)
    v = rng.standard_normal(grid.shape)
    v -= v.mean(axis=0)
    # mean over pairs of |v_i - v_j|^2 is 2 sum|v|^2 / (N - 1) for zero momentum: set it to 1
    v *= math.sqrt((gas.N - 1) / 2.0 / (v ** 2).sum())
    return x, v


def scales(gas: Gas) -> dict:
    """The pair's contact gap, stiffness and time step (:func:`.deck.contact`, m* = 0.5 at V = 1),
    viscosity (a* = 0.5), and the steps between outputs."""
    h_min = gas.h_min * FILM
    kn, dt = deck.contact(0.5, h_min, gas.e_dry, gas.overlap, 1.0, gas.steps_per_contact)
    return dict(h_min=h_min, kn=float(kn), mu=0.5 / (6 * math.pi * 0.25 * gas.St), dt=dt,
                every=max(1, round(gas.t_end / dt / gas.n_out)))


def write(gas: Gas, law="paper", plugin="wetdavisplugin.so") -> str:
    """The gas's LAMMPS input under ``law`` ("paper" or "stock", the stock law's inner gap h_min)."""
    choice("law", law, deck.LAWS)
    x, v = initial(gas)
    sc = scales(gas)
    h_min, kn, mu, dt, every = sc["h_min"], sc["kn"], sc["mu"], sc["dt"], sc["every"]
    contact = 2.0 + (h_min if law == "paper" else 0.0)
    pairs = [deck.TypePair("* *", FILM, h_min, kn, gas.e_dry, 1.0, gas.h_min)]
    lines = [f"# stokescradle: a freely cooling wet granular gas, {gas.N} spheres, law {law}, St {gas.St:g}",
             "units lj", "atom_style sphere", "dimension 3", "boundary p p p",
             "comm_modify vel yes", "newton off   # the plugin's run is then the same on 1 and 2 ranks",
             f"region box block 0 {gas.box} 0 {gas.box} 0 {gas.box}", "create_box 1 box"]
    f = deck.number_text
    lines += [f"create_atoms 1 single {f(a)} {f(b)} {f(c)}" for a, b, c in x]
    lines += ["set type 1 diameter 2.0", "set type 1 mass 1.0"]
    lines += [f"set atom {i + 1} vx {f(a)} vy {f(b)} vz {f(c)}" for i, (a, b, c) in enumerate(v)]
    lines += deck.pair_lines(law, pairs, mu, plugin)
    lines += ["neighbor 0.3 bin", "neigh_modify every 1 delay 0 check yes", "fix move all nve/sphere",
              f"timestep {dt!r}", "compute ke all ke", f"compute film all coord/atom cutoff {2.0 + FILM!r}",
              f"compute touch all coord/atom cutoff {contact!r}", f"compute cl all cluster/atom {2.0 + FILM!r}",
              "variable root atom c_cl==id", "compute nfilm all reduce sum c_film",
              "compute ntouch all reduce sum c_touch", "compute nclusters all reduce sum v_root",
              "thermo_style custom step time c_ke", "thermo_modify norm no", "run 0",
              "variable ke0 equal $(c_ke:%.17g)",
              f'fix out all print {every} "RESULT t $(time:%.10g) ke $(c_ke/v_ke0:%.12g) films $(c_nfilm/2:%.0f) '
              'contacts $(c_ntouch/2:%.0f) clusters $(c_nclusters:%.0f)"',
              f"thermo {every * gas.n_out}", f"run {every * gas.n_out}"]
    return "\n".join(lines) + "\n"


def cool(gas: Gas, law="paper", ranks=1):
    """Run the gas in LAMMPS on ``ranks`` processes: a table with one row per output (t, ke =
    KE / KE0, films, contacts, clusters), the number of steps and the wall time (s)."""
    steps = scales(gas)["every"] * gas.n_out
    records, wall = run.run_deck(write(gas, law), ranks=ranks, plugin=law == "paper", steps=steps, atoms=gas.N)
    return pd.DataFrame(records).assign(law=law, ranks=ranks), steps, wall


def haff_time(t, ke) -> float:
    """Haff's cooling time tau of KE / KE0 = (1 + t / tau)^-2 by least squares in 1 / sqrt(KE / KE0)
    = 1 + t / tau, a line through (0, 1)."""
    t, y = np.asarray(t, float), 1.0 / np.sqrt(np.asarray(ke, float)) - 1.0
    return float((t * t).sum() / (t * y).sum())


def table(cfg) -> pd.DataFrame:
    """The gas under each law on each number of ranks (config ``lammps_gas``, 1 among them): the
    ``series`` rows, and per run a ``run`` row with Haff's time, the steps, the cost per
    particle-step (measured) and whether its series equals its law's 1-rank one to the printed
    digits."""
    g = Gas(**cfg["gas"])
    check("ranks", cfg["ranks"], 1 in cfg["ranks"], "a list holding 1 (the run the others are compared with)")
    cols = ["ke", "films", "contacts", "clusters"]
    parts, runs = [], []
    for law in cfg["laws"]:
        one = None
        for ranks in sorted(cfg["ranks"]):
            d, steps, wall = cool(g, law, ranks)
            one = d[cols] if ranks == 1 else one
            parts.append(d.assign(panel="series"))
            runs.append(dict(panel="run", law=law, ranks=ranks, tau=haff_time(d["t"], d["ke"]), steps=steps,
                             ns_per_particle_step=1e9 * wall / (steps * g.N), same_as_1_rank=bool(d[cols].equals(one))))
    return pd.concat(parts + [pd.DataFrame(runs)], ignore_index=True)
