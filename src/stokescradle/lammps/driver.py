"""Run a chain of wetted spheres in LAMMPS and read back the result contract of
:func:`stokescradle.simulate_chain`: the final partition and its label, e per pair (5.1), the
sphere velocities, and the DEM run's steps and wall time.

The keywords are those of :func:`stokescradle.simulate_chain` and :func:`stokescradle.simulate`
(validated by the same :class:`~stokescradle.params.Chain`), plus the law (:mod:`.deck`) and the
DEM numerics (:class:`.deck.Numerics`).  A pair is separated at the end if it is out of its film;
e_p is then its opening speed, else 0 (with capillary bridges, ``Ca``, the speeds are those of the
clusters' centres of mass, :mod:`.bridges`).  A run that ``max_steps`` stops before every pair is
settled is ``undetermined`` (``reason`` "max_steps"), never a guess.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..params import Chain, Collision
from ..result import label, pair_names, partition
from . import deck, run


@dataclass(frozen=True)
class DEMResult:
    """What a LAMMPS run of a chain gives back (names as in :class:`stokescradle.result.Result`)."""

    outcome: str
    partition: tuple
    separated: tuple
    e: tuple
    velocities: tuple
    steps: int
    t_end: float
    wall_time: float
    law: str
    reason: str

    @property
    def certified(self) -> bool:
        return self.reason == "settled"

    def pair(self, name: str) -> float:
        """e of the pair called ``name`` ('12', '23', ...)."""
        names = pair_names(len(self.velocities))
        if name not in names:
            raise ValueError(f"pair = {name!r} is out of range: pair must be one of {', '.join(names)}")
        return self.e[names.index(name)]

    @property
    def e12(self) -> float:
        return self.pair("12")

    @property
    def e23(self) -> float:
        return self.pair("23")


def _result(chain, law, out, wall) -> DEMResult:
    n = chain.N - 1
    separated = tuple(out[f"apart{p + 1}"] > 0.5 for p in range(n))
    e = tuple(out[f"e{p + 1}"] for p in range(n))
    done = out["done"] > 0.5
    return DEMResult(outcome=label(done, separated, out["fs"] > 0.5), partition=partition(separated),
                     separated=separated, e=e, velocities=tuple(out[f"u{i + 1}"] for i in range(chain.N)),
                     steps=int(out["steps"]), t_end=out["time"], wall_time=wall, law=law,
                     reason="settled" if done else "max_steps")


def run_chain(chain: Chain, law="paper", numerics=None, inner=None, ranks=1) -> DEMResult:
    """Run a validated chain in LAMMPS on ``ranks`` MPI processes."""
    numerics = deck.Numerics() if numerics is None else numerics
    text = deck.write(chain, law, numerics, inner)
    out, wall = run.run_deck(text, ranks=ranks, plugin=law == "paper", steps=numerics.max_steps)
    return _result(chain, law, out[-1], wall)


def simulate_chain(St, *, radii=None, masses=None, films=None, gaps=None, velocities=None, h_min=None,
                   e_dry=1.0, Pg=None, c_e=None, glued=None, Ca=math.inf, rebound="single", N=None, law="paper",
                   inner=None, steps_per_contact=50, overlap=0.02, v_rest=1e-6, max_steps=20_000_000,
                   ranks=1) -> DEMResult:
    """:func:`stokescradle.simulate_chain` in LAMMPS: the chain's keywords (of which LAMMPS holds
    the roughness gap ``h_min``, per pair or for all, and no glued pair, Pg or c_e: refused by name;
    a wall and a capillary bridge, ``Ca`` per pair or for all, with the paper's law only), ``law``
    "paper" (the plugin) or "stock" (granular + lubricate, ``inner`` its inner gap on the film: None
    for h_min, a number, or "calibrated"), the DEM numerics (:class:`.deck.Numerics`), ``ranks`` MPI
    processes."""
    c = Chain(St=St, radii=radii, masses=masses, films=films, gaps=gaps, velocities=velocities, h_min=h_min,
              e_dry=e_dry, Pg=Pg, c_e=c_e, glued=glued, rebound=rebound, N=N, Ca=Ca)
    num = deck.Numerics(steps_per_contact=steps_per_contact, overlap=overlap, v_rest=v_rest, max_steps=max_steps)
    return run_chain(c, law, num, inner, ranks)


def simulate(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *, Pg=None, c_e=None,
             Ca=math.inf, rebound="single", law="paper", inner=None, steps_per_contact=50, overlap=0.02,
             v_rest=1e-6, max_steps=20_000_000, ranks=1) -> DEMResult:
    """:func:`stokescradle.simulate` in LAMMPS: the paper's three equal spheres (films (1, hf23),
    2-3 gap h23_0 = d23 + hf23), with the options of :func:`simulate_chain`."""
    c = Collision(St=St, h_min=h_min, e_dry=e_dry, hf23=hf23, d23=d23, h23_0=h23_0, doublet=doublet, Pg=Pg,
                  c_e=c_e, rebound=rebound, Ca=Ca)
    num = deck.Numerics(steps_per_contact=steps_per_contact, overlap=overlap, v_rest=v_rest, max_steps=max_steps)
    return run_chain(c.chain(), law, num, inner, ranks)
