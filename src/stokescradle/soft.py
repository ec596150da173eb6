"""The soft-sphere model: pairwise superposition as a discrete-element (DEM) code runs it, to
compare with the exact hard-sphere model.  An approximation, not the paper's model.

Each pair feels, as in LIGGGHTS-PFM's lubricated contact (Nijssen et al. 2022), the truncated
lubrication force of (2.2) inside its film, floored at the roughness gap (the force of h_min once
the spheres overlap it), plus a linear spring-dashpot contact below h_min; the pair forces are
superposed on the spheres as in (2.1).  Dimensionless (§4, the first pair's scales), for pair p
between spheres of inverse masses w_p, w_p+1 (:mod:`stokescradle.system.geometry`):

    St dv_p/dt = w_p F_p-1 - (w_p + w_p+1) F_p + w_p+1 F_p+1,   dh/dt = -v,
    F = alpha f(max(h, h_min)) v  (h < hf)  +  k d + c_p v  (d = h_min - h > 0),

which for three equal spheres is (4.1) with the soft forces.  The dashpot is set from e_dry the way
DEM codes set it: for the dry pair alone, St_p d'' = -k d - c_p d' (St_p = St / (w_p + w_p+1), its
reduced mass) rebounds at exp(-pi zeta / sqrt(1 - zeta^2)) = e_dry with zeta = c_p / (2 sqrt(k St_p)),
so zeta = -ln e_dry / sqrt(pi^2 + ln^2 e_dry); its contact time is t_c = pi sqrt(St_p / k) /
sqrt(1 - zeta^2).  The equations are stepped by velocity Verlet (the velocity-dependent forces at
the half-step velocity, as LIGGGHTS does) with the fixed step min_p t_c / N; free flight (every
pair out of its film, no force, where the step is exact whatever its size) is crossed in one step,
so a long air gap costs nothing.  The wet restitution then emerges from the dynamics; as k grows
the model tends to the hard-sphere one (Eq. 5.11 for an isolated pair, at first order in
1 / sqrt(k), tests/test_models.py).

Parameters (:class:`SoftContact`), as a DEM user sets them:
  ``stiffness`` k, in units of 6 pi mu a^2 v1_0 / h12_0^2 (default 1e6: at St = 10 and impact
  speed 1 the overlap peaks near 3e-3, 6 % of h_min = 0.05); ``steps_per_contact`` N (default
  50, the usual DEM rule of a fiftieth of the contact time); ``max_steps`` (default 5e7), after
  which the run ends ``undetermined`` (reason ``max_steps``).
The end of a run is decided, without a clock, when every pair is out of its film and not closing
(FS), or every pair in its film is at rest (|v| < 1e-9) and the others are leaving, or one pair in
its film is opening while every other has left and its neighbours stay apart after its climb:
then the isolated climb (5.3) decides whether it gets out (w_f = w + Phi(h) / S_p) and momentum
gives the neighbours' final speeds.  Roughness (h_min) only: a DEM code has no glass or
elastohydrodynamic criterion, and ``Pg``, ``c_e`` are refused.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .jit import jit
from .params import Chain
from .result import ModelRun, label, pair_names, sphere_velocities
from .system import geometry
from .system.forces import f_jit as f
from .system.forces import phi_jit as phi
from .validate import check, count, positive

#: the event kinds of the compiled loop's log: 0 touch, 1 contact, 2 separate
EVENT_KINDS = ("touch", "contact", "separate")
#: outcomes of the compiled loop: 0 certified, 1 max_steps
STATUS = ("certified", "max_steps")
REST = 1e-9


@dataclass(frozen=True)
class SoftContact:
    """The soft-sphere model's contact law and step (see the module docstring)."""

    stiffness: float = 1e6
    steps_per_contact: int = 50
    max_steps: int = 50_000_000

    def __post_init__(self):
        positive("stiffness", self.stiffness)
        check("stiffness", self.stiffness, self.stiffness >= 10.0, ">= 10 (a softer spring overlaps the whole film)")
        n = count("steps_per_contact", self.steps_per_contact)
        check("steps_per_contact", n, n >= 4, ">= 4")
        count("max_steps", self.max_steps)

    def dashpot(self, St, e_dry):
        """(c, contact time t_c) of the linear spring-dashpot with restitution e_dry at mass St."""
        ln_e = math.log(e_dry)
        zeta = -ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
        return 2.0 * zeta * math.sqrt(self.stiffness * St), math.pi * math.sqrt(St / self.stiffness) / math.sqrt(1.0 - zeta ** 2)


@jit
def _force(h, v, hf, h_min, alpha, k, c):
    """Repulsive pair force (positive pushes the pair apart), v the closing speed."""
    F = 0.0
    if h < hf:
        F += alpha * f(max(h, h_min), hf) * v
    if h < h_min:
        F += k * (h_min - h) + c * v
    return F


@jit
def _accel(h, v, P, w, k, St, F, a):
    """St dv/dt / St of every pair into ``a`` (module docstring); P rows hf, h_min, alpha, c;
    ``F`` scratch (the pair forces): the loop allocates nothing per step."""
    n = h.size
    for p in range(n):
        F[p] = _force(h[p], v[p], P[0, p], P[1, p], P[2, p], k, P[3, p])
    for p in range(n):
        s = -(w[p] + w[p + 1]) * F[p]
        if p > 0:
            s += w[p] * F[p - 1]
        if p + 1 < n:
            s += w[p + 1] * F[p + 1]
        a[p] = s / St


@jit
def _out(h, v, P, p):
    """Pair p out of its film and not closing."""
    return h[p] >= P[0, p] and v[p] <= 0.0


@jit
def _resting(h, v, P, p):
    """Pair p in its film and at rest."""
    return h[p] < P[0, p] and abs(v[p]) < REST


@jit
def _all_outside(h, P):
    """Every pair out of its film (free flight)."""
    for p in range(h.size):
        if not h[p] >= P[0, p]:
            return False
    return True


@jit
def _climb(h, v, P, w, St, p):
    """(done, final speeds) if pair p, opening in its film with every other pair out and not
    closing, climbs out (5.3) and leaves its neighbours apart; else (False, v)."""
    n = h.size
    for o in range(n):
        if o != p and not (h[o] >= P[0, o] and v[o] <= 0.0):
            return False, v
    cd = w[p] + w[p + 1]
    S = St / (cd * P[2, p])
    wv = -v[p]
    wf = max(wv + phi(h[p], P[0, p]) / S, 0.0)
    fin = v.copy()
    fin[p] = -wf
    if p > 0:
        fin[p - 1] = v[p - 1] + w[p] / cd * (wv - wf)
    if p + 1 < n:
        fin[p + 1] = v[p + 1] + w[p + 1] / cd * (wv - wf)
    for o in range(n):
        if o != p and fin[o] > 0.0:
            return False, v
    return True, fin


@jit
def _settled(h, v, P, w, St):
    """(done, final closing speeds) when the end is certain, else (False, v)."""
    n = h.size
    for p in range(n):
        if h[p] < P[1, p]:
            return False, v
    out, settled = True, True
    for p in range(n):
        out = out and _out(h, v, P, p)
        settled = settled and (_out(h, v, P, p) or _resting(h, v, P, p))
    if out:
        return True, v
    if settled:
        fin = v.copy()
        for p in range(n):
            if _resting(h, v, P, p):
                fin[p] = 0.0
        return True, fin
    for p in range(n):
        if h[p] < P[0, p] and v[p] < 0.0:
            return _climb(h, v, P, w, St, p)
    return False, v


@jit
def _log(events, n_ev, t, p, kind):
    if n_ev < events.shape[0]:
        events[n_ev, 0], events[n_ev, 1], events[n_ev, 2] = t, float(p), float(kind)
    return n_ev + 1


@jit
def run_soft(St, h0, v0, P, w, k, dt, max_steps, events):
    """Velocity Verlet from the start to a certain end.  ``P`` (4, n): rows hf, h_min, alpha,
    dashpot c.  Returns (status, v, h, t, n_events, n_contacts, e_s, full_sep, steps); ``events``
    (rows t, pair, kind) is filled in order (at most its length)."""
    n = h0.size
    h, v, h_new = h0.copy(), v0.copy(), np.empty(n)
    a, vh, F = np.empty(n), np.empty(n), np.empty(n)
    e_s = np.full(n, np.nan)
    _accel(h, v, P, w, k, St, F, a)
    n_ev, n_con, full, contacted, t = 0, 0, False, False, 0.0
    for p in range(n):
        if h[p] <= P[0, p]:
            n_ev = _log(events, n_ev, 0.0, p, 0)
    for step in range(max_steps):
        done, fin = _settled(h, v, P, w, St)
        if done:
            return 0, fin, h, t, n_ev, n_con, e_s, full, step
        if _all_outside(h, P):                   # free flight: no force, cross it in one step
            tau = np.inf
            for p in range(n):
                if v[p] > 0.0:
                    tau = min(tau, (h[p] - P[0, p]) / v[p])
            if tau > dt:
                for p in range(n):
                    h[p] = h[p] - (tau - dt) * v[p]
                t += tau - dt
        for p in range(n):
            vh[p] = v[p] + 0.5 * dt * a[p]
            h_new[p] = h[p] - dt * vh[p]
        _accel(h_new, vh, P, w, k, St, F, a)
        for p in range(n):
            v[p] = vh[p] + 0.5 * dt * a[p]
        t += dt
        for p in range(n):
            if h[p] >= P[0, p] > h_new[p]:
                n_ev = _log(events, n_ev, t, p, 0)
            elif h[p] >= P[1, p] > h_new[p]:
                n_ev, n_con, contacted = _log(events, n_ev, t, p, 1), n_con + 1, True
            elif h[p] < P[0, p] <= h_new[p]:
                n_ev = _log(events, n_ev, t, p, 2)
                if np.isnan(e_s[p]):
                    e_s[p] = -v[p]
        h, h_new = h_new, h
        if contacted and _all_outside(h, P):
            full = True
    return 1, v, h, t, n_ev, n_con, e_s, full, max_steps


def simulate_soft(c: Chain, soft: SoftContact, max_events=10_000) -> ModelRun:
    """The soft model's run of a validated :class:`stokescradle.params.Chain`."""
    if c.h_min is None or c.Pg is not None or c.c_e is not None:
        raise ValueError("h_min: model='soft' needs the roughness gap h_min and no other criterion "
                         "(a DEM contact starts at a fixed gap; Pg and c_e are not available)")
    g = geometry.pairs(c.radii, c.masses)
    St_p = c.St / (g["w"][:-1] + g["w"][1:])
    damp = [soft.dashpot(s, e) for s, e in zip(St_p, c.e_dry)]
    dt = min(tc for _, tc in damp) / soft.steps_per_contact
    P = np.array([c.films, c.h_min, g["alpha"], [d for d, _ in damp]], float)
    u = np.array(c.velocities, float)
    log = np.zeros((max_events, 3))
    status, v, h, t, n_ev, n_con, e_s, full, steps = run_soft(
        float(c.St), np.array(c.gaps, float), u[:-1] - u[1:], P, g["w"], float(soft.stiffness), dt,
        int(soft.max_steps), log)
    names = pair_names(c.N)
    events = tuple((float(r[0]), names[int(r[1])], EVENT_KINDS[int(r[2])]) for r in log[:n_ev])
    phases = ((0.0, "soft", "velocity Verlet"),)
    n = c.N - 1
    if status != 0:
        return ModelRun("undetermined", (False,) * n, (math.nan,) * n, tuple(e_s), (math.nan,) * c.N, events,
                        phases, t, n_con, steps, STATUS[status])
    sep = tuple(bool(h[p] >= c.films[p] or v[p] < 0.0) for p in range(n))
    e = tuple(max(-v[p], 0.0) if sep[p] else 0.0 for p in range(n))
    vel = tuple(float(x) for x in sphere_velocities(v, c.masses, c.velocities))
    return ModelRun(label(True, sep, full), sep, e, tuple(e_s), vel, events, phases, t, n_con, steps, STATUS[0])
