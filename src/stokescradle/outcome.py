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
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from .contact import collide
from .integrate import Settings, Stats, advance
from .lubrication import f_scalar, phi_scalar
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


class _Scene:
    """The physics a phase needs: right-hand sides, event functions and the certificate."""

    def __init__(self, c: Collision, v_rest: float, v_zero: float):
        self.c, self.St, self.e = c, c.St, c.e_dry
        self.hf = (1.0, c.hf23)
        self.crit = c.criterion
        self.v_rest, self.v_zero = v_rest, v_zero

    # -- right-hand sides -------------------------------------------------------------------
    def rhs(self, glued):
        St, hf23 = self.St, self.c.hf23
        if glued is None:
            def fun(y):
                h12, h23, v12, v23 = y
                if h12 <= 0.0 or h23 <= 0.0:
                    return np.full(4, np.nan)
                a, b = v12 * f_scalar(h12, 1.0), v23 * f_scalar(h23, hf23)
                return np.array([-v12, -v23, (-a + 0.5 * b) / St, (-b + 0.5 * a) / St])
            return fun
        q = 1 - glued
        hfq = self.hf[q]

        def fun(y):
            hq, vq = y[q], y[2 + q]
            if hq <= 0.0:
                return np.full(4, np.nan)
            out = np.zeros(4)
            out[q], out[2 + q] = -vq, -0.75 * vq * f_scalar(hq, hfq) / St
            return out
        return fun

    # -- events -----------------------------------------------------------------------------
    def events(self, glued):
        evs = []
        for p in (0, 1) if glued is None else (1 - glued,):
            hf = self.hf[p]
            film = (lambda y, p=p, hf=hf: y[p] - hf)
            film.kind, film.pair, film.direction = "film", p, 0
            crit = self.crit
            contact = (lambda y, p=p: crit.gap_to_contact(y[p], y[2 + p]))
            contact.kind, contact.pair, contact.direction = "contact", p, -1
            evs += [film, contact]
        return evs

    def at_contact(self, y, p, glued):
        return y[2 + p] > 0.0 and (glued == p or self.crit.gap_to_contact(y[p], y[2 + p]) <= 1e-12)

    # -- certificate ------------------------------------------------------------------------
    def verdict(self, y, glued):
        """(sep12, sep23, v12_final, v23_final) if the final state is certain, else None."""
        St, hf = self.St, self.hf
        h, v = (y[0], y[1]), (y[2], y[3])
        inside = (h[0] < hf[0], h[1] < hf[1])
        if glued is not None:
            q = 1 - glued
            if not inside[q] or v[q] <= 0.0:
                return None
            K = 4.0 / 3.0 * St * v[q] - phi_scalar(h[q], hf[q])
            if K + phi_scalar(max(self.crit.h_crit(v[q]), 1e-300), hf[q]) <= 0.0:
                return False, False, 0.0, 0.0
            return None
        vz = self.v_zero
        if not inside[0] and not inside[1]:
            if v[0] <= vz and v[1] <= vz:
                return True, True, v[0], v[1]
            return None
        if inside[0] and inside[1]:
            return self._ellipse(y)
        p = 0 if inside[0] else 1
        q = 1 - p
        Kp = St * v[p] - phi_scalar(h[p], hf[p])
        Kq = St * v[q] + phi_scalar(h[p], hf[p]) / 2.0
        if v[p] < 0.0 and Kp < 0.0:          # p escapes: both separate
            if v[q] <= vz:
                out = [True, True, 0.0, 0.0]
                out[2 + p], out[2 + q] = Kp / St, Kq / St
                return tuple(out)
            return None
        if v[p] > 0.0 and Kp + phi_scalar(max(self.crit.h_crit(v[p]), 1e-300), hf[p]) > 0.0:
            return None                      # p may still reach contact
        vq_final = (Kq + Kp / 2.0) / St      # p comes to rest where Phi_p = -K_p
        if v[q] <= vz and vq_final <= vz:
            out = [True, True, 0.0, 0.0]
            out[p], out[2 + q] = False, vq_final
            return tuple(out)
        return None

    def drift(self, y):
        """Fast-forward over a drift: one pair p stalled in its film (|v_p| below the integrator's
        resolution v_zero) while the other pair q, outside its film, closes.  p is put at its
        rest gap h* (Phi_p(h*) = -K_p, so its invariant is kept exactly) and q at its final speed
        (K_q + K_p/2)/St; nothing then acts until q's films touch, so jump there.  Returns
        (dt, state, q) or None.

        Just above some outcome boundaries (figures 14, 15) that drift lasts 10^4 to 10^6 time
        units, and a stiff stalled pair would otherwise cost a step per time unit while its speed
        wanders at the level of the tolerance.
        """
        St, hf = self.St, self.hf
        inside = (y[0] < hf[0], y[1] < hf[1])
        if inside[0] == inside[1]:
            return None
        p = 0 if inside[0] else 1
        q = 1 - p
        if abs(y[2 + p]) > self.v_zero:
            return None
        php = phi_scalar(y[p], hf[p])
        Kp = St * y[2 + p] - php
        vq = (St * y[2 + q] + php / 2.0 + Kp / 2.0) / St
        dt = (y[q] - hf[q]) / vq if vq > self.v_zero else 0.0
        if dt < 10.0 or -Kp >= 0.0:          # short drifts are simply integrated
            return None
        g = lambda h: phi_scalar(h, hf[p]) + Kp
        lo, hi = y[p], y[p]
        while g(lo) > 0.0:
            lo *= 0.999
        while g(hi) < 0.0:
            hi = min(hf[p], hi * 1.001 + 1e-300)
        h_star = brentq(g, lo, hi, xtol=1e-16, rtol=4 * np.finfo(float).eps) if lo < hi else lo
        if h_star <= self.crit.h_crit(0.0):
            return None
        out = y.copy()
        out[p], out[2 + p], out[2 + q] = h_star, 0.0, vq
        out[q] = hf[q]
        return dt, out, q

    def _ellipse(self, y):
        St = self.St
        h12, h23, v12, v23 = y
        u = np.array([phi_scalar(h12, 1.0), phi_scalar(h23, self.hf[1])])
        K = St * np.array([v12, v23]) - np.array([u[0] - u[1] / 2, u[1] - u[0] / 2])
        u_star = -(4.0 / 3.0) * np.array([K[0] + K[1] / 2, K[1] + K[0] / 2])
        E = v12 * v12 + v12 * v23 + v23 * v23
        r = 4.0 / 3.0 * St * math.sqrt(E)
        hc = max(self.crit.h_crit(math.sqrt(4.0 * E / 3.0)), 1e-300)
        floor = np.array([phi_scalar(hc, 1.0), phi_scalar(hc, self.hf[1])])
        if np.all(u_star + r < 0.0) and np.all(u_star - r > floor):
            return False, False, 0.0, 0.0
        return None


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
    scene = _Scene(c, v_rest, v_zero=10.0 * (settings.atol + settings.rtol))
    stats = Stats()
    y = np.array([1.0, c.h23_0, 1.0, 0.0])
    t, h_step = 0.0, None
    glued = 1 if c.doublet else None
    events = [(0.0, "12", "touch")]
    if c.h23_0 <= c.hf23:
        events.append((0.0, "23", "touch"))
    ts, ys = [], []
    n_contacts, contacted, full_sep = 0, False, False
    e12_s = math.nan
    verdict, t_verdict, reason = None, math.nan, "certified"
    t_stop = t_max if t_out is None else max(t_out, 0.0)

    jump = None

    def certify(tt, yy):
        nonlocal verdict, t_verdict, jump
        if verdict is None:
            verdict = scene.verdict(yy, glued)
            if verdict is not None:
                t_verdict = tt
            elif glued is None and t_out is None:
                jump = scene.drift(yy)
                if jump is not None:
                    return True
        return verdict is not None and (t_out is None or tt >= t_out)

    fired = None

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
        evs = scene.events(glued)
        stop = advance(scene.rhs(glued), y, t, min(t_max if verdict is None else t_stop, t_max), evs,
                       settings, stats, h=h_step, callback=certify, record=record, just_fired=fired)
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
        ev = evs[stop.event]
        p = ev.pair
        fired = stop.event if ev.kind == "film" else None
        if ev.kind == "film":
            opening = y[2 + p] < 0.0
            events.append((t, PAIRS[p], "separate" if opening else "touch"))
            if opening:
                if p == 0 and math.isnan(e12_s):
                    e12_s = -y[2]
                other = 1 - p
                if contacted and y[other] >= scene.hf[other]:
                    full_sep = True
        else:
            y, glued, k = _collide_chain(scene, y, p, glued, t, events)
            contacted = True
            n_contacts += k
            if k < 0:
                reason = "chain"
                break
        if len(events) > max_events:
            reason = "max_events"
            break
        if certify(t, y):
            if verdict is not None or not take_jump():
                break

    if verdict is None:
        outcome, e12, e23 = "undetermined", math.nan, math.nan
    else:
        sep12, sep23, v12f, v23f = verdict
        outcome = LABELS[(sep12, sep23)]
        if full_sep and outcome != "FS":
            outcome = "FS/" + outcome
        e12 = abs(v12f) if sep12 else 0.0
        e23 = abs(v23f) if sep23 else 0.0
        t = t_verdict if t_out is None else t
    arr = np.array(ys) if ys else np.empty((0, 4))
    return Result(outcome=outcome, e12=float(e12), e23=float(e23), e12_s=float(e12_s),
                  events=tuple(events), t=np.array(ts), h12=arr[:, 0], h23=arr[:, 1], v12=arr[:, 2],
                  v23=arr[:, 3], t_end=float(t), n_contacts=abs(n_contacts), nfev=stats.nfev,
                  reason=reason, params=c)


def _collide_chain(scene: _Scene, y, p, glued, t, events, limit=1000):
    """Apply (4.3) to pair p, then to any pair left at its contact gap and closing, in turn.

    Returns (state, glued pair or None, number of contacts); a negative count means the chain
    did not end within ``limit`` collisions.
    """
    e = scene.e
    for k in range(1, limit + 1):
        q = 1 - p
        vb = y[2 + p]
        v_p, v_q = collide(vb, y[2 + q], e)
        pushed = y[q] < scene.hf[q] and v_q > 0.0
        if glued != p and vb <= scene.v_rest and pushed:
            y[2 + p], y[2 + q] = 0.0, y[2 + q] + 0.5 * vb   # (4.3) with e_dry = 0
            glued = p
        else:
            y[2 + p], y[2 + q] = v_p, v_q
            if glued == p:
                glued = None
        events.append((t, PAIRS[p], "contact"))
        nxt = [r for r in (q, p) if scene.at_contact(y, r, glued)]
        if not nxt:
            return y, glued, k
        p = nxt[0]
    return y, glued, -limit
