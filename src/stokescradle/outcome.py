"""The public face of one collision: :func:`simulate` and its :class:`Result`.

The model is that of :mod:`stokescradle.machine` (whose docstring states it, with the rule for
exact zeros and the certificates); each phase is computed by the least model that is exact for
it (:mod:`stokescradle.phases`), and :attr:`Result.phases` shows which.  Outcomes: ``FA``, ``NC``,
``RNC``, ``FS`` from which pairs end separated (out of their films), prefixed ``FS/`` when after the
first contact both pairs were out of their films at once and the final state is another one;
``undetermined`` when a limit came first (:attr:`Result.reason` says which).

``method`` other than "DOP54" drives a scipy OdeSolver instead (:mod:`stokescradle.scipy_driver`,
for comparison): the same phases and bookkeeping, the integration by scipy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import jit, machine
from .kinematics import KINDS, STATUS, ST_CERTIFIED, Params
from .params import Collision, Settings
from .validate import check, choice, finite, flag

PAIRS = ("12", "23")
LABELS = {(False, False): "FA", (False, True): "NC", (True, False): "RNC", (True, True): "FS"}


@dataclass(frozen=True)
class Result:
    """One collision.  ``e12``, ``e23``: the final wet restitution coefficients (5.1), 0 for a pair
    that stays together; ``e12_s``: e12 when the 1-2 pair first separates (nan if it never does);
    ``events``: (t, pair, kind) with kind touch / separate / contact; ``phases``: (t, kind, model)
    with kind free / pair / glued / coupled and model closed form / quadrature / DOP54 / scipy;
    ``t``, ``h12``, ``h23``, ``v12``, ``v23``: the sampled trajectory (with ``record``); ``zero``:
    how a final speed that is zero in exact arithmetic was decided ("", "closed form" or
    "converged", :mod:`stokescradle.machine`); ``reason``: "certified" or the limit reached."""

    outcome: str
    e12: float
    e23: float
    e12_s: float
    events: tuple
    phases: tuple
    t: np.ndarray = field(repr=False)
    h12: np.ndarray = field(repr=False)
    h23: np.ndarray = field(repr=False)
    v12: np.ndarray = field(repr=False)
    v23: np.ndarray = field(repr=False)
    t_end: float = 0.0
    n_contacts: int = 0
    nfev: int = 0
    steps: int = 0
    zero: str = ""
    reason: str = ""
    params: Collision | None = field(default=None, repr=False)
    settings: Settings | None = field(default=None, repr=False)

    def first(self, pair: str, kind: str) -> float:
        """Time of the first event of this pair and kind (nan if none)."""
        return next((t for t, p, k in self.events if p == pair and k == kind), math.nan)

    def summary(self) -> dict:
        return dict(outcome=self.outcome, e12=self.e12, e23=self.e23, e12_s=self.e12_s,
                    n_contacts=self.n_contacts, t_end=self.t_end, zero=self.zero, reason=self.reason,
                    events=[list(e) for e in self.events], phases=[list(p) for p in self.phases])


def machine_params(c: Collision) -> tuple:
    """The row of :class:`stokescradle.kinematics.Params` for a validated collision."""
    return (float(c.St), float(c.e_dry), float(c.hf23), float(c.h_min or 0.0),
            0.0 if c.Pg is None else 1.0 / c.Pg, float(c.c_e or 0.0))


def machine_numerics(s: Settings) -> machine.Numerics:
    return machine.Numerics(float(s.rtol), float(s.atol), float(s.v_rest), float(s.t_max),
                            float(s.max_events), float(s.max_steps), float(s.max_step),
                            np.nan if s.first_step is None else float(s.first_step), s.pairs == "exact")


def label(certified: bool, sep12: bool, sep23: bool, full_sep: bool) -> str:
    if not certified:
        return "undetermined"
    out = LABELS[(bool(sep12), bool(sep23))]
    return "FS/" + out if full_sep and out != "FS" else out


#: the machine's parts that :func:`stokescradle.jit.ensure_compiled` compiles in parallel
PARTS = ("pair", "coupled")


def compile_machine():
    """Compile the machine, or load it from numba's cache (once per process)."""
    jit.ensure_compiled(machine.warm, PARTS)


def _compiled(P, h23_0, doublet, N, rec, n_ev, n_tr, n_ph):
    logs = np.empty((n_ev, 3)), np.empty((n_tr, 5)), np.empty((n_ph, 3))
    out_i = np.zeros((1, len(machine.INT_COLUMNS)), np.int64)
    out_f = np.zeros((1, len(machine.FLOAT_COLUMNS)))
    machine.run_many(np.array([P], float), np.array([h23_0], float), np.array([doublet]), N, rec,
                     *logs, out_i, out_f)
    return dict(zip(machine.INT_COLUMNS, out_i[0].tolist())), dict(zip(machine.FLOAT_COLUMNS, out_f[0].tolist())), logs


def run(c: Collision, s: Settings, t_out=None, record=True) -> Result:
    """:func:`simulate` for a validated collision and settings."""
    if s.method != "DOP54":
        from .scipy_driver import run_scipy
        return run_scipy(c, s, t_out=t_out, record=record)
    compile_machine()
    N, rec = machine_numerics(s), machine.Rec(bool(record), math.nan if t_out is None else float(t_out))
    size = [s.max_events + 64, 4096 if record else 0, 256]
    while True:                                         # logs too small: once more, large enough
        ints, floats, (ev, tr, ph) = _compiled(machine_params(c), float(c.h23_0), bool(c.doublet), N,
                                               rec, *size)
        want = [ints["n_events"], ints["n_states"], ints["n_phases"]]
        if all(w <= n for w, n in zip(want, size)):
            break
        size = [max(w, n) for w, n in zip(want, size)]
    return result(c, s, ints, floats, ev[:want[0]], tr[:want[1]], ph[:want[2]])


def result(c, s, ints, floats, ev, tr, ph) -> Result:
    """The :class:`Result` of a run's summaries (``ints``, ``floats``: the columns of
    :func:`stokescradle.machine.run_many`) and logs."""
    certified = ints["status"] == ST_CERTIFIED
    sep12, sep23 = bool(ints["sep12"]), bool(ints["sep23"])
    return Result(outcome=label(certified, sep12, sep23, bool(ints["full_sep"])),
                  e12=abs(floats["v12"]) if certified else math.nan,
                  e23=abs(floats["v23"]) if certified else math.nan, e12_s=floats["e12_s"],
                  events=tuple((float(t), PAIRS[int(p)], KINDS[int(k)]) for t, p, k in ev),
                  phases=tuple((float(t), machine.PHASE_KINDS[int(k)], machine.MODELS[int(m)]) for t, k, m in ph),
                  t=tr[:, 0].copy(), h12=tr[:, 1].copy(), h23=tr[:, 2].copy(), v12=tr[:, 3].copy(),
                  v23=tr[:, 4].copy(), t_end=floats["t_end"], n_contacts=ints["n_contacts"],
                  nfev=int(floats["nfev"]), steps=ints["steps"], zero=machine.ZERO_RULES[ints["zero"]],
                  reason=STATUS[ints["status"]], params=c, settings=s)


def simulate(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *, Pg=None,
             c_e=None, rebound="single", rtol=1e-10, atol=1e-12, t_max=math.inf, max_events=10_000,
             max_steps=200_000, v_rest=1e-4, t_out=None, record=True, method="DOP54",
             pairs="exact", model="exact", soft=None) -> Result:
    """Simulate one three-sphere collision (dimensionless, §4) to a certified outcome.

    The collision's parameters are those of :class:`stokescradle.params.Collision`, the numerics
    those of :class:`stokescradle.params.Settings`; both are validated here.  ``t_out`` continues
    the recorded trajectory to that time after the end is certain (for plotting); ``record``
    keeps the trajectory at all.  ``model`` is "exact" (the paper's model, this package's solver),
    or an approximation to compare with it: "sequential" (isolated binary collisions by the closed
    forms of §5.2, :mod:`stokescradle.sequential`) or "soft" (a DEM soft-sphere model with the
    contact law ``soft``, a :class:`stokescradle.soft.SoftContact`, :mod:`stokescradle.soft`);
    those record no trajectory.
    """
    c = Collision(St=St, e_dry=e_dry, h_min=h_min, Pg=Pg, c_e=c_e, hf23=hf23, d23=d23, h23_0=h23_0,
                  doublet=doublet, rebound=rebound)
    s = Settings(rtol=rtol, atol=atol, method=method, pairs=pairs, t_max=t_max,
                 max_events=max_events, max_steps=max_steps, v_rest=v_rest)
    if t_out is not None:
        t_out = finite("t_out", t_out)
        check("t_out", t_out, t_out >= 0, ">= 0 and finite, or None")
    record = flag("record", record)
    if choice("model", model, ("exact", "sequential", "soft")) != "exact":
        if t_out is not None or s.method != "DOP54":
            raise ValueError(f"t_out/method: model={model!r} records no trajectory and has its own numerics "
                             "(leave t_out None and method 'DOP54')")
        from .models import run_model
        return run_model(c, s, model, soft)
    if soft is not None:
        raise ValueError("soft: a contact law is for model='soft' only")
    return run(c, s, t_out=t_out, record=record)
