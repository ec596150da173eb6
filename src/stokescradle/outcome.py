"""The event-driven three-sphere collision: phases, hard contacts, and a certified end.

Phases.  Between hard contacts the state y = (h12, h23, v12, v23) follows (2.4) and (4.1), the
force of each pair acting only inside its film (h_ij < hf_ij, hf12 = 1).  A closing pair that
meets its rebound criterion (:class:`stokescradle.contact.Rebound`) collides by (4.3); a collision
that leaves the neighbour at its own contact gap and closing is followed at once by the
neighbour's collision (for the glued 2-3 doublet of §6.4 this chain is exactly Eq. (6.5)).

Resting contact.  With a fixed gap, a pair held shut by its neighbour's film (the neighbour still
closing, v_q f_q > 0) rebounds again and again with shrinking amplitude (ERRATA: chatter).  A
contact whose approach speed is at most ``v_rest`` while the neighbour pushes it shut is taken as
the limit of that sequence: the pair is glued at its gap (a perfectly inelastic collision, which
conserves momentum), and the other pair then moves against the doublet, (4/3) St dv_q/dt =
-v_q f_q, as in §6.4.  The doublet keeps v_q > 0 (its decay is exponential), so the glue breaks
only when the other pair collides.  The doublet initial state of §6.4 is the same glued phase.

End of the run (the certificate).  Between contacts K1, K2 are constant and E is non-increasing
(:mod:`stokescradle.lubrication`).  The run stops as soon as the final state is certain:

* both pairs outside their films and neither closing: nothing acts again (FS).  A speed below
  the integrator's resolution, v_zero = 10 (atol + rtol), counts as zero: figure 9 at St = 8 ends
  with v12 = 0 exactly in exact arithmetic (ERRATA), which no finite precision can sign;
* one pair p in its film and the other q outside: p is isolated, St v_p = K_p + Phi_p(h_p) with
  K_p = St v_p - Phi_p(h_p), so p escapes iff it opens with K_p < 0 (Eq. 5.3), stalls iff
  K_p + Phi_p(h_crit) <= 0 when closing (h_crit taken at the present speed, an upper bound);
  meanwhile St dv_q/dt = v_p f_p / 2 has the sign of v_p, so q's fate follows from its present
  and final speeds, the final one being exact from K_q;
* a glued pair with the other pair closing and certified to stall (the isolated test with 4/3 St): FA;
* both pairs in their films: in u = (Phi12, Phi23) the flow satisfies K + A u = St v with
  A = [[1, -1/2], [-1/2, 1]], so W = (u - u*)^T A (u - u*) = (4/3) St**2 E with u* = -A^{-1} K is
  non-increasing.  The trajectory therefore stays in that ellipse; if the ellipse lies inside both
  films and beyond both contact gaps (h_crit at the largest speed sqrt(4E/3) the energy allows),
  no contact or separation can ever happen and the spheres come to rest: FA.

Final restitution coefficients are then exact functions of K1, K2 (Eq. 5.1).  Time, step or event
limits reached first give the outcome ``undetermined``.

Where it is computed.  The machine is compiled once, in :mod:`stokescradle.machine` (its
Dormand-Prince 5(4) with exact event location is the default ``method``).  For comparison with
other integrators (``method`` = a scipy OdeSolver name: the benchmark baseline and the
work-precision study), :func:`run` drives scipy's stepper through the same event location
(:func:`stokescradle.integrate.advance`) and calls the same compiled contact chain, certificate and
drift; its right-hand side and event functions are the same formulas in plain Python, because a
numba call from Python costs as much as their arithmetic.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import machine as M
from .batch import machine_params, machine_settings
from .integrate import Settings, Stats, advance
from .lubrication import f_scalar
from .params import Collision

PAIRS = ("12", "23")
LABELS = {(False, False): "FA", (False, True): "NC", (True, False): "RNC", (True, True): "FS"}


@dataclass(frozen=True)
class Result:
    """Outcome of one collision; see the package README for the fields."""

    outcome: str
    e12: float
    e23: float
    e12_s: float
    events: tuple
    t: np.ndarray = field(repr=False)
    h12: np.ndarray = field(repr=False)
    h23: np.ndarray = field(repr=False)
    v12: np.ndarray = field(repr=False)
    v23: np.ndarray = field(repr=False)
    t_end: float = 0.0
    n_contacts: int = 0
    nfev: int = 0
    reason: str = ""
    params: Collision | None = field(default=None, repr=False)

    def first(self, pair: str, kind: str) -> float:
        """Time of the first event of this pair and kind (nan if none)."""
        return next((t for t, p, k in self.events if p == pair and k == kind), math.nan)

    def summary(self) -> dict:
        return dict(outcome=self.outcome, e12=self.e12, e23=self.e23, e12_s=self.e12_s,
                    n_contacts=self.n_contacts, t_end=self.t_end,
                    events=[list(e) for e in self.events])


def simulate(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *, Pg=None,
             c_e=None, rebound="single", rtol=1e-10, atol=1e-12, t_max=1e6, max_events=10_000,
             v_rest=1e-4, t_out=None, record=True, method="DOP54") -> Result:
    """Simulate one three-sphere collision (dimensionless, §4) to a certified outcome.

    Parameters are those of :class:`stokescradle.params.Collision`; ``rtol``/``atol`` are the
    integrator tolerances (``method`` "DOP54", or a scipy OdeSolver name for comparison),
    ``t_max``/``max_events`` the limits beyond which the outcome is
    ``undetermined``, ``v_rest`` the approach speed below which a pushed-shut pair is taken to
    rest in contact (see module docstring), and ``t_out`` a time to which the gap histories are
    continued after the outcome is certain (for plotting).
    """
    c = Collision(St=St, e_dry=e_dry, h_min=h_min, Pg=Pg, c_e=c_e, hf23=hf23, d23=d23,
                  h23_0=h23_0, doublet=doublet, rebound=rebound)
    return run(c, Settings(rtol=rtol, atol=atol, method=method), t_max=t_max, max_events=max_events,
               v_rest=v_rest, t_out=t_out, record=record)


def run(c: Collision, settings: Settings, t_max=1e6, max_events=10_000, v_rest=1e-4, t_out=None,
        record=True) -> Result:
    """:func:`simulate` for a validated :class:`Collision`."""
    if settings.method == "DOP54":
        out = M.run_one(machine_params(c), float(c.h23_0), bool(c.doublet),
                        machine_settings(settings, t_max, max_events, v_rest, t_out), bool(record))
        status, sep12, sep23, v12f, v23f, full_sep, e12_s, n_contacts, t_end, nfev, ev, tr = out
        events = tuple((float(t), PAIRS[int(p)], M.KINDS[int(k)]) for t, p, k in ev)
        reason = M.STATUS[status]
    else:
        verdict, full_sep, e12_s, n_contacts, t_end, nfev, events, tr, reason = _run_scipy(
            c, settings, t_max, max_events, v_rest, t_out, record)
        sep12, sep23, v12f, v23f = verdict if verdict is not None else (False, False, 0.0, 0.0)
    if reason != "certified":
        outcome, e12, e23 = "undetermined", math.nan, math.nan
    else:
        outcome = LABELS[(bool(sep12), bool(sep23))]
        if full_sep and outcome != "FS":
            outcome = "FS/" + outcome
        e12 = abs(v12f) if sep12 else 0.0
        e23 = abs(v23f) if sep23 else 0.0
    tr = np.asarray(tr, dtype=float).reshape(-1, 5)
    return Result(outcome=outcome, e12=float(e12), e23=float(e23), e12_s=float(e12_s),
                  events=events, t=tr[:, 0].copy(), h12=tr[:, 1].copy(), h23=tr[:, 2].copy(),
                  v12=tr[:, 3].copy(), v23=tr[:, 4].copy(), t_end=float(t_end),
                  n_contacts=int(n_contacts), nfev=int(nfev), reason=reason, params=c)


def _run_scipy(c: Collision, settings: Settings, t_max, max_events, v_rest, t_out, record):
    """The machine of :func:`stokescradle.machine.run_one`, driven by a scipy OdeSolver."""
    P = machine_params(c)
    v_zero = 10.0 * (settings.atol + settings.rtol)
    stats = Stats()
    y = np.array([1.0, c.h23_0, 1.0, 0.0])
    t, h_step = 0.0, settings.first_step
    glued = 1 if c.doublet else -1
    events = [(0.0, "12", "touch")]
    if c.h23_0 <= c.hf23:
        events.append((0.0, "23", "touch"))
    ts, ys = [], []
    n_contacts, contacted, full_sep = 0, False, False
    e12_s = math.nan
    verdict, t_verdict, reason = None, math.nan, "certified"
    t_stop = t_max if t_out is None else max(t_out, 0.0)
    jump, fired = None, None
    pairs = np.empty(1000, np.int64)

    def certify(tt, yy):
        nonlocal verdict, t_verdict, jump
        if verdict is None:
            have, *v, dt, q, y_jump = M.certify(P, tuple(yy), glued, v_zero, t_out is None)
            if have:
                verdict, t_verdict = tuple(v), tt
            elif q >= 0:
                jump = dt, np.array(y_jump), q
                return True
        return verdict is not None and (t_out is None or tt >= t_out)

    def take_jump():
        """Apply the drift fast-forward found by certify; False if it would pass t_max."""
        nonlocal t, y, fired, jump, reason
        dt, y_jump, q = jump
        jump = None
        if t + dt > t_max:
            reason = "t_max"
            return False
        t, y, fired = t + dt, y_jump, None
        events.append((t, PAIRS[q], "touch"))
        ts.append(t)
        ys.append(y.copy())
        return True

    while True:
        ks = [k for k in range(4) if glued < 0 or k // 2 == 1 - glued]
        evs = [_event(c, k) for k in ks]
        fun = _rhs(c, glued)
        stop = advance(fun, y, t, min(t_max if verdict is None else t_stop, t_max), evs,
                       settings, stats, h=h_step, callback=certify, record=record,
                       just_fired=None if fired is None else ks.index(fired))
        ts += stop.ts
        ys += stop.ys
        t, y, h_step = stop.t, stop.y.copy(), stop.h_next
        if stop.reason in ("callback", "t_end") and verdict is not None:
            break
        if stop.reason == "callback" and jump is not None:
            if not take_jump():
                break
            continue
        if stop.reason != "event":
            reason = stop.reason if stop.reason != "t_end" else "t_max"
            break
        k = ks[stop.event]
        p = k // 2
        fired = k if k % 2 == 0 else None
        if k % 2 == 0:
            opening = y[2 + p] < 0.0
            events.append((t, PAIRS[p], "separate" if opening else "touch"))
            if opening:
                if p == 0 and math.isnan(e12_s):
                    e12_s = -y[2]
                if contacted and y[1 - p] >= (1.0, c.hf23)[1 - p]:
                    full_sep = True
        else:
            y_new, glued, kc = M.chain(P, v_rest, tuple(y), p, glued, pairs)
            y = np.array(y_new)
            events += [(t, PAIRS[int(q)], "contact") for q in pairs[:abs(kc)]]
            contacted = True
            n_contacts += abs(kc)
            if kc < 0:
                reason = "chain"
                break
        if len(events) > max_events:
            reason = "max_events"
            break
        if certify(t, y):
            if verdict is not None or not take_jump():
                break
    if verdict is None and reason == "certified":
        reason = "t_max"
    if verdict is not None:
        reason = "certified"
        t = t_verdict if t_out is None else t
    tr = [(tt, *yy) for tt, yy in zip(ts, ys)]
    return verdict, full_sep, e12_s, n_contacts, t, stats.nfev, tuple(events), tr, reason


def _rhs(c: Collision, glued):
    """The right-hand side of :func:`stokescradle.machine.deriv` in plain Python: a scipy stepper
    calls it once per stage, and a numba dispatch from Python costs as much as the arithmetic."""
    St, hf23 = c.St, c.hf23
    if glued < 0:
        def fun(y):
            h12, h23, v12, v23 = y
            if h12 <= 0.0 or h23 <= 0.0:
                return np.full(4, np.nan)
            a, b = v12 * f_scalar(h12, 1.0), v23 * f_scalar(h23, hf23)
            return np.array([-v12, -v23, (-a + 0.5 * b) / St, (-b + 0.5 * a) / St])
        return fun
    q = 1 - glued
    hfq = (1.0, hf23)[q]

    def fun(y):
        hq, vq = y[q], y[2 + q]
        if hq <= 0.0:
            return np.full(4, np.nan)
        out = np.zeros(4)
        out[q], out[2 + q] = -vq, -0.75 * vq * f_scalar(hq, hfq) / St
        return out
    return fun


def _event(c: Collision, k):
    """Event k of :func:`stokescradle.machine.event` as a plain callable for :func:`advance`."""
    p = k // 2
    if k % 2 == 0:
        hf = (1.0, c.hf23)[p]
        g = (lambda y: y[p] - hf)
    else:
        gap = c.criterion.gap_to_contact
        g = (lambda y: gap(y[p], y[2 + p]))
    g.direction = -1 if k % 2 else 0
    return g
