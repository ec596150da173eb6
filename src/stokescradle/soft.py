"""The soft-sphere model: pairwise superposition as a discrete-element (DEM) code runs it, to
compare with the exact hard-sphere model.  An approximation, not the paper's model.

Each pair feels, as in LIGGGHTS-PFM's lubricated contact (Nijssen et al. 2022), the truncated
lubrication force of (2.2) inside its film, floored at the roughness gap (the force of h_min once
the spheres overlap it), plus a linear spring-dashpot contact below h_min; the two pair forces are
superposed on sphere 2 as in (4.1).  Dimensionless (§4), with St the pair's inertia:

    St dv12/dt = -F12 + F23 / 2,   St dv23/dt = -F23 + F12 / 2,   dh/dt = -v,
    F = f(max(h, h_min)) v  (h < hf)  +  k d + c v  (d = h_min - h > 0).

The dashpot is set from e_dry the way DEM codes set it: for the dry pair alone, St d'' = -k d - c d'
rebounds at exp(-pi zeta / sqrt(1 - zeta^2)) = e_dry with zeta = c / (2 sqrt(k St)), so
zeta = -ln e_dry / sqrt(pi^2 + ln^2 e_dry); its contact time is t_c = pi sqrt(St / k) /
sqrt(1 - zeta^2).  The equations are stepped by velocity Verlet (the velocity-dependent forces at
the half-step velocity, as LIGGGHTS does) with the fixed step t_c / N; free flight (both pairs
out of their films, no force, where the step is exact whatever its size) is crossed in one step,
so a long air gap costs nothing.  The wet restitution then
emerges from the dynamics; as k grows the model tends to the hard-sphere one (Eq. 5.11 for an
isolated pair, at first order in 1 / sqrt(k), tests/test_models.py).

Parameters (:class:`SoftContact`), as a DEM user sets them:
  ``stiffness`` k, in units of 6 pi mu a^2 v1_0 / h12_0^2 (default 1e6: at St = 10 and impact
  speed 1 the overlap peaks near 3e-3, 6 % of h_min = 0.05); ``steps_per_contact`` N (default
  50, the usual DEM rule of a fiftieth of the contact time); ``max_steps`` (default 5e7), after
  which the run ends ``undetermined`` (reason ``max_steps``).
The end of a run is decided, without a clock, when every pair is out of its film and not closing
(FS), or every pair in its film is at rest (|v| < 1e-9) and the others are leaving, or one pair in
its film is opening while the other has left: then the isolated climb (5.3) decides whether it
gets out (w_f = w + Phi(h) / St) and momentum gives the other's final speed.  Roughness (h_min)
only: a DEM code has no glass or elastohydrodynamic criterion, and ``Pg``, ``c_e`` are refused.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .jit import jit
from .kinematics import f, phi
from .outcome import PAIRS, label
from .validate import check, count, positive

#: the state columns of the compiled loop's event log: t, pair (0, 1), kind (0 touch, 1 contact,
#: 2 separate)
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
def _force(h, v, hf, h_min, k, c):
    """Repulsive pair force (positive pushes the pair apart), v the closing speed."""
    F = 0.0
    if h < hf:
        F += f(max(h, h_min), hf) * v
    if h < h_min:
        F += k * (h_min - h) + c * v
    return F


@jit
def _accel(h, v, hf, h_min, k, c, St):
    F0 = _force(h[0], v[0], hf[0], h_min, k, c)
    F1 = _force(h[1], v[1], hf[1], h_min, k, c)
    return np.array([(-F0 + 0.5 * F1) / St, (-F1 + 0.5 * F0) / St])


@jit
def _settled(h, v, hf, h_min, St):
    """(done, final closing speeds) when the end is certain, else (False, v)."""
    out = (h >= hf) & (v <= 0.0)
    if h[0] < h_min or h[1] < h_min:
        return False, v
    if out[0] and out[1]:
        return True, v
    rest = (h < hf) & (np.abs(v) < REST)
    if (out[0] or rest[0]) and (out[1] or rest[1]):
        return True, np.where(rest, 0.0, v)
    for p in range(2):
        o = 1 - p
        if h[p] < hf[p] and v[p] < 0.0 and out[o]:   # opening in its film, the other gone
            w = -v[p]
            wf = max(w + phi(h[p], hf[p]) / St, 0.0)
            fin = v.copy()
            fin[p] = -wf
            fin[o] = v[o] + 0.5 * (w - wf)
            return True, fin
    return False, v


@jit
def run_soft(St, e_dry, h_min, hf23, h23_0, k, c, dt, max_steps, events):
    """Velocity Verlet from the first touch to a certain end.  Returns (status, v12, v23, h12,
    h23, t, n_events, n_contacts, e12_s, full_sep, steps); ``events`` (rows t, pair, kind) is
    filled in order (at most its length)."""
    h = np.array([1.0, h23_0])
    v = np.array([1.0, 0.0])
    hf = np.array([1.0, hf23])
    a = _accel(h, v, hf, h_min, k, c, St)
    n_ev, n_con, e12_s, full, contacted, t = 0, 0, np.nan, False, False, 0.0
    if n_ev < events.shape[0]:
        events[n_ev] = (0.0, 0.0, 0.0)
        n_ev += 1
    for step in range(max_steps):
        done, fin = _settled(h, v, hf, h_min, St)
        if done:
            return 0, fin[0], fin[1], h[0], h[1], t, n_ev, n_con, e12_s, full, step
        if h[0] >= hf[0] and h[1] >= hf[1]:        # free flight: no force, cross it in one step
            tau = np.inf
            for p in range(2):
                if v[p] > 0.0:
                    tau = min(tau, (h[p] - hf[p]) / v[p])
            if tau > dt:
                h = h - (tau - dt) * v
                t += tau - dt
        vh = v + 0.5 * dt * a
        h_new = h - dt * vh
        a = _accel(h_new, vh, hf, h_min, k, c, St)
        v = vh + 0.5 * dt * a
        t += dt
        for p in range(2):
            kind = -1
            if h[p] >= hf[p] > h_new[p]:
                kind = 0
            elif h[p] >= h_min > h_new[p]:
                kind, n_con, contacted = 1, n_con + 1, True
            elif h[p] < hf[p] <= h_new[p]:
                kind = 2
                if p == 0 and np.isnan(e12_s):
                    e12_s = -v[0]
            if kind >= 0 and n_ev < events.shape[0]:
                events[n_ev] = (t, float(p), float(kind))
                n_ev += 1
        h = h_new
        if contacted and h[0] >= hf[0] and h[1] >= hf[1]:
            full = True
    return 1, v[0], v[1], h[0], h[1], t, n_ev, n_con, e12_s, full, max_steps


def simulate_soft(c, soft: SoftContact, max_events=10_000):
    """(outcome, e12, e23, e12_s, events, phases, t_end, n_contacts, steps, reason) of the soft
    model for a validated :class:`stokescradle.params.Collision`."""
    if c.h_min is None or c.Pg is not None or c.c_e is not None:
        raise ValueError("h_min: model='soft' needs the roughness gap h_min and no other criterion "
                         "(a DEM contact starts at a fixed gap; Pg and c_e are not available)")
    damp, t_c = soft.dashpot(c.St, c.e_dry)
    dt = t_c / soft.steps_per_contact
    log = np.zeros((max_events, 3))
    status, v12, v23, h12, h23, t, n_ev, n_con, e12_s, full, steps = run_soft(
        c.St, c.e_dry, c.h_min, c.hf23, c.h23_0, float(soft.stiffness), damp, dt, int(soft.max_steps), log)
    events = tuple((float(r[0]), PAIRS[int(r[1])], EVENT_KINDS[int(r[2])]) for r in log[:n_ev])
    if status != 0:
        return "undetermined", math.nan, math.nan, e12_s, events, ((0.0, "soft", "velocity Verlet"),), t, n_con, steps, STATUS[status]
    sep = (h12 >= 1.0 or v12 < 0.0, h23 >= c.hf23 or v23 < 0.0)
    e = (max(-v12, 0.0) if sep[0] else 0.0, max(-v23, 0.0) if sep[1] else 0.0)
    return label(True, sep[0], sep[1], full), e[0], e[1], e12_s, events, ((0.0, "soft", "velocity Verlet"),), t, n_con, steps, STATUS[0]
