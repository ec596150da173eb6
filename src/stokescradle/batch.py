"""Many collisions at once: the event-driven machine of :mod:`stokescradle.outcome`, vectorised.

Every trajectory has its own state, step size, phase (free or glued) and verdict; each pass
advances all unfinished trajectories by one Dormand-Prince 5(4) step (the tableau, error norm and
step control of :mod:`stokescradle.integrate`), locates the first event crossed in the step on
its dense output (sign bisection to 2**-52 of the step, the same root as the scalar Brent search
to its tolerance), applies the same hard-sphere chain, resting-contact rule and end-of-run
certificate, and retires the trajectories whose final state is certain.  Only summaries are kept
(no event history or gap arrays): use :func:`stokescradle.simulate` for one trajectory's detail.
Agreement with the scalar solver is tested point by point (``tests/test_batch.py``).
"""
from __future__ import annotations

import math
import sys

import numpy as np
import pandas as pd

from .integrate import ORDER, Settings, _A, _B, _E, _P
from .params import Collision

_INPUTS = ("St", "h_min", "Pg", "c_e", "e_dry", "hf23", "d23", "h23_0", "doublet")
_LABELS = np.array(["FA", "NC", "RNC", "FS"])
_N_SAMPLES = 8
_SAMPLES = np.arange(1, _N_SAMPLES + 1) / _N_SAMPLES


def _phi(h, hf):
    hc = np.minimum(h, hf)
    with np.errstate(divide="ignore", invalid="ignore"):
        val = np.log(hc / hf) - 2.0 * (hc - hf) / hf + (hc * hc - hf * hf) / (2.0 * hf * hf)
    return np.where(h < hf, val, 0.0)


def _f(h, hf):
    x = 1.0 - h / hf
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(h < hf, x * x / h, 0.0)


class _Batch:
    """Parameter arrays of n collisions (all validated through :class:`Collision`)."""

    def __init__(self, cs: list[Collision], v_rest, settings: Settings):
        g = lambda k, absent=0.0: np.array([absent if getattr(c, k) is None else float(getattr(c, k)) for c in cs])
        self.St, self.e, self.hf23 = g("St"), g("e_dry"), g("hf23")
        self.h_min, self.c_e = g("h_min"), g("c_e")
        self.inv_Pg = np.array([0.0 if c.Pg is None else 1.0 / c.Pg for c in cs])
        self.h23_0 = g("h23_0")
        self.doublet = np.array([c.doublet for c in cs])
        self.v_rest = v_rest
        self.v_zero = 10.0 * (settings.atol + settings.rtol)
        self.fixed_gap = not (np.any(self.inv_Pg > 0) or np.any(self.c_e > 0))

    def hf(self, i, p):
        return np.where(p == 0, 1.0, self.hf23[i])

    def h_crit(self, i, v):
        if self.fixed_gap:
            return np.broadcast_to(self.h_min[i], np.shape(v))
        vp = np.maximum(v, 0.0)
        return np.maximum(np.maximum(self.h_min[i], np.sqrt(vp * self.inv_Pg[i])), self.c_e[i] * vp ** 0.4)

    def rhs(self, i, y, glued):
        St, hf23 = self.St[i], self.hf23[i]
        h12, h23, v12, v23 = y[:, 0], y[:, 1], y[:, 2], y[:, 3]
        a, b = v12 * _f(h12, 1.0), v23 * _f(h23, hf23)
        out = np.empty_like(y)
        out[:, 0], out[:, 1] = -v12, -v23
        out[:, 2] = np.where(glued == 1, -0.75 * a, np.where(glued == 0, 0.0, -a + 0.5 * b)) / St
        out[:, 3] = np.where(glued == 0, -0.75 * b, np.where(glued == 1, 0.0, -b + 0.5 * a)) / St
        out[glued == 0, 0] = 0.0
        out[glued == 1, 1] = 0.0
        bad = (h12 <= 0.0) | (h23 <= 0.0)
        out[bad] = np.nan
        return out

    def events(self, i, y):
        """(m, 4): film 1-2, contact 1-2, film 2-3, contact 2-3 (contact: gap to the criterion)."""
        return np.stack([y[..., 0] - 1.0, y[..., 0] - self.h_crit(i, y[..., 2]),
                         y[..., 1] - self.hf23[i], y[..., 1] - self.h_crit(i, y[..., 3])], axis=-1)

    def enabled(self, glued):
        en = np.ones((glued.size, 4), bool)
        en[glued == 0, :2] = False
        en[glued == 1, 2:] = False
        return en


_DIR = np.array([0, -1, 0, -1])


def _start_signs(B, i, y, glued):
    g = B.events(i, y)
    f = B.rhs(i, y, glued)
    zero = np.abs(g) <= 1e-13 * (1.0 + np.max(np.abs(y), axis=1))[:, None]
    d = (1e-7 / (1.0 + np.max(np.abs(np.nan_to_num(f)), axis=1)))[:, None]
    dg = B.events(i, y + d * f) - B.events(i, y - d * f)
    return np.where(zero, np.sign(dg), np.sign(g)), zero, np.sign(dg)


def _crossed(left, right, direction):
    return np.where(direction > 0, (left < 0) & (right > 0),
                    np.where(direction < 0, (left > 0) & (right < 0), left * right < 0))


def _powers(s):
    return np.stack([s, s * s, s ** 3, s ** 4], axis=-1)


def _dense_at(y0, h, K, s):
    """y(t0 + s h) on each trajectory's dense output, one s per trajectory: (m, 4)."""
    Q = np.einsum("kmd,kj->mdj", K, _P)
    return y0 + h[:, None] * np.einsum("mdj,mj->md", Q, _powers(s))


def _dense_samples(y0, h, K, s):
    """y(t0 + s h) at common fractions s of every step: (S, m, 4)."""
    Q = np.einsum("kmd,kj->mdj", K, _P)
    return y0[None] + h[None, :, None] * np.einsum("mdj,sj->smd", Q, _powers(s))


def run_many(cs: list[Collision], settings: Settings = None, t_max=1e6, max_events=10_000,
             v_rest=1e-4, progress=None, handover=2000):
    """Simulate the collisions ``cs`` together; returns a dict of summary arrays.

    A trajectory still running after ``handover`` steps is finished by the scalar solver."""
    settings = settings or Settings()
    n = len(cs)
    B = _Batch(cs, v_rest, settings)
    rtol, atol = settings.rtol, settings.atol
    y = np.zeros((n, 4))
    y[:, 0], y[:, 1], y[:, 2] = 1.0, B.h23_0, 1.0
    t = np.zeros(n)
    glued = np.where(B.doublet, 1, -1)
    all_i = np.arange(n)
    f = B.rhs(all_i, y, glued)
    h = np.full(n, 1e-3)
    signs, _, _ = _start_signs(B, all_i, y, glued)
    n_events = 1 + (B.h23_0 <= B.hf23)
    n_contacts = np.zeros(n, int)
    contacted = np.zeros(n, bool)
    full_sep = np.zeros(n, bool)
    e12_s = np.full(n, np.nan)
    sep = np.zeros((n, 2), bool)
    vfin = np.full((n, 2), np.nan)
    done = np.zeros(n, bool)
    status = np.full(n, "", dtype=object)
    steps = np.zeros(n, int)
    K = None
    while True:
        long = np.nonzero(~done & (steps >= handover))[0]
        if long.size:
            # A pass costs as much for 4 trajectories as for 400: a run that needs very many steps
            # (near an outcome boundary it can take 10^5) is finished by the scalar machine, the
            # same model with the same integrator.  The rule depends on the trajectory alone, so
            # results do not depend on how points are grouped into batches or chunks.
            _finish_scalar(cs, long, settings, t_max, max_events, v_rest, sep, vfin, status,
                           full_sep, e12_s, n_contacts, t)
            done[long] = True
        act = np.nonzero(~done)[0]
        if act.size == 0:
            break
        if progress:
            progress(n - act.size, n)
        hh = np.minimum(h[act], t_max - t[act])
        ya, fa, ga = y[act], f[act], glued[act]
        K = np.empty((7, act.size, 4))
        K[0] = fa
        for s in range(1, 6):
            K[s] = B.rhs(act, ya + hh[:, None] * np.einsum("k,kmd->md", _A[s], K[:s]), ga)
        y_new = ya + hh[:, None] * np.einsum("k,kmd->md", _B, K[:6])
        f_new = B.rhs(act, y_new, ga)
        K[6] = f_new
        finite = np.all(np.isfinite(K), axis=(0, 2))
        scale = atol + np.maximum(np.abs(ya), np.abs(y_new)) * rtol
        with np.errstate(invalid="ignore"):
            err = np.sqrt(np.mean((hh[:, None] * np.einsum("k,kmd->md", _E, np.nan_to_num(K)) / scale) ** 2, axis=1))
        ok = finite & (err <= 1.0)
        h[act[~finite]] *= 0.25
        bad_err = finite & ~ok
        h[act[bad_err]] *= np.maximum(0.2, 0.9 * err[bad_err] ** (-1 / ORDER))
        if not ok.any():
            continue
        acc = act[ok]
        steps[acc] += 1
        y0, h0, Ka, g0 = ya[ok], hh[ok], K[:, ok], ga[ok]
        # --- event detection on the dense output --------------------------------------------
        ys = _dense_samples(y0, h0, Ka, _SAMPLES)                                      # (S, m, 4)
        gs = np.sign(B.events(acc[None, :].repeat(_N_SAMPLES, 0), ys))        # (S, m, 4)
        en = B.enabled(g0)
        left = signs[acc].copy()
        s_lo = np.zeros((acc.size, 4))
        s_hi = np.full((acc.size, 4), np.inf)
        lsign = np.zeros((acc.size, 4))
        for j in range(_N_SAMPLES):
            new = np.isinf(s_hi) & en & _crossed(left, gs[j], _DIR[None, :])
            s_hi[new] = _SAMPLES[j]
            lsign[new] = left[new]
            still = np.isinf(s_hi)
            upd = still & (gs[j] != 0)
            s_lo[upd] = _SAMPLES[j]
            left = np.where(upd, gs[j], left)
        # first bracket per trajectory, then refine only the events whose bracket can hold the first root
        first_hi = np.min(s_hi, axis=1)
        cand = np.isfinite(s_hi) & (s_lo < first_hi[:, None])
        ti, ki = np.nonzero(cand)
        root = np.full((acc.size, 4), np.inf)
        if ti.size:
            root[ti, ki] = _first_root(B, acc[ti], ki, y0[ti], h0[ti], Ka[:, ti], s_lo[ti, ki],
                                       s_hi[ti, ki], lsign[ti, ki])
        k_ev = np.argmin(root, axis=1)
        s_ev = root[np.arange(acc.size), k_ev]
        has = np.isfinite(s_ev)
        # --- advance: to the event, or through the step --------------------------------------
        noev = acc[~has]
        y[noev], f[noev], t[noev] = y_new[ok][~has], f_new[ok][~has], t[noev] + h0[~has]
        signs[noev] = np.where(gs[-1][~has] != 0, gs[-1][~has], signs[noev])
        h[acc] = np.where(has, h0, h0 * np.minimum(10.0, np.maximum(0.2, 0.9 * np.maximum(err[ok], 1e-10) ** (-1 / ORDER))))
        ev = acc[has]
        if ev.size:
            y[ev] = _dense_at(y0[has], h0[has], Ka[:, has], s_ev[has])
            t[ev] = t[ev] + s_ev[has] * h0[has]
            _handle(B, ev, k_ev[has], y, glued, signs, n_events, n_contacts, contacted,
                    full_sep, e12_s)
            f[ev] = B.rhs(ev, y[ev], glued[ev])
        # --- certificate and limits -----------------------------------------------------------
        sep_a, vf_a, cert = _verdict(B, acc, y[acc], glued[acc])
        fin = acc[cert]
        sep[fin], vfin[fin], done[fin], status[fin] = sep_a[cert], vf_a[cert], True, "certified"
        for cond, why in ((t >= t_max, "t_max"), (n_events > max_events, "max_events"),
                          (steps >= settings.max_steps, "max_steps")):
            lim = ~done & cond
            done[lim], status[lim] = True, why
    if progress:
        progress(n, n)
    certified = status == "certified"
    idx = sep[:, 0].astype(int) * 2 + sep[:, 1].astype(int)
    outcome = np.where(certified, _LABELS[idx], "undetermined").astype(object)
    pre = certified & full_sep & (outcome != "FS")
    outcome[pre] = "FS/" + outcome[pre]
    e12 = np.where(certified, np.where(sep[:, 0], np.abs(vfin[:, 0]), 0.0), np.nan)
    e23 = np.where(certified, np.where(sep[:, 1], np.abs(vfin[:, 1]), 0.0), np.nan)
    return dict(outcome=outcome, e12=e12, e23=e23, e12_s=e12_s, n_contacts=n_contacts, t_end=t,
                reason=status)


def _first_root(B, i, k, y0, h, K, lo, hi, left_sign):
    """Zero of event k on (lo, hi], the event having ``left_sign`` just after lo: bisection on
    the sign alone (so a left end that is numerically zero needs no special case) down to
    2**-48 of the bracket, i.e. below 1e-14 of the step, as the scalar Brent search."""
    rows = np.arange(i.size)
    for _ in range(48):
        mid = 0.5 * (lo + hi)
        same = np.sign(B.events(i, _dense_at(y0, h, K, mid))[rows, k]) == left_sign
        lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
    return hi


def _finish_scalar(cs, idx, settings, t_max, max_events, v_rest, sep, vfin, status, full_sep,
                   e12_s, n_contacts, t):
    from .outcome import run
    for j in idx:
        r = run(cs[j], settings, t_max=t_max, max_events=max_events, v_rest=v_rest, record=False)
        status[j] = "certified" if r.outcome != "undetermined" else r.reason
        base = r.outcome.removeprefix("FS/")
        full_sep[j] = r.outcome.startswith("FS/")
        if base in ("FA", "NC", "RNC", "FS"):
            sep[j] = (base in ("RNC", "FS"), base in ("NC", "FS"))
            vfin[j] = (r.e12, r.e23)
        e12_s[j], n_contacts[j], t[j] = r.e12_s, r.n_contacts, r.t_end


def _handle(B, ev, k, y, glued, signs, n_events, n_contacts, contacted, full_sep, e12_s):
    """Film crossings and hard contacts (the chain of (4.3)) for the trajectories ``ev``."""
    film = (k % 2) == 0
    n_events[ev[film]] += 1
    p = k // 2
    fi, fp = ev[film], p[film]
    if fi.size:
        vp = y[fi, 2 + fp]
        opening = vp < 0.0
        first12 = opening & (fp == 0) & np.isnan(e12_s[fi])
        e12_s[fi[first12]] = -vp[first12]
        other = 1 - fp
        out_other = y[fi, other] >= B.hf(fi, other)
        full_sep[fi[opening & contacted[fi] & out_other]] = True
    ci, cp = ev[~film], p[~film]
    _chain(B, ci, cp, y, glued, n_contacts, contacted, n_events)
    # new signs; a contact that is due at once (zero and closing) fires now, repeatedly (only
    # contact events have a crossing direction, so a film event just handled never refires)
    todo = ev
    for _ in range(1000):
        s, zero, dsg = _start_signs(B, todo, y[todo], glued[todo])
        signs[todo] = s
        en = B.enabled(glued[todo])
        due = zero & (dsg == -1) & en & (_DIR[None, :] == -1)
        rows = np.nonzero(due.any(axis=1))[0]
        if rows.size == 0:
            return
        todo = todo[rows]
        kk = np.argmax(due[rows], axis=1)
        _chain(B, todo, kk // 2, y, glued, n_contacts, contacted, n_events)


def _chain(B, idx, p, y, glued, n_contacts, contacted, n_events, limit=1000):
    for _ in range(limit):
        if idx.size == 0:
            return
        q = 1 - p
        e = B.e[idx]
        vb = y[idx, 2 + p]
        vq = y[idx, 2 + q]
        inside_q = y[idx, q] < B.hf(idx, q)
        g = glued[idx]
        rest = (g != p) & (vb <= B.v_rest) & inside_q & (vq + 0.5 * (1.0 + e) * vb > 0.0)
        y[idx, 2 + p] = np.where(rest, 0.0, -e * vb)
        y[idx, 2 + q] = vq + np.where(rest, 0.5, 0.5 * (1.0 + e)) * vb
        glued[idx] = np.where(rest, p, np.where(g == p, -1, g))
        n_contacts[idx] += 1
        contacted[idx] = True
        n_events[idx] += 1
        # the neighbour (then the same pair) if left at its contact gap and closing
        nxt = np.full(idx.size, -1)
        for r in (q, p):
            vr = y[idx, 2 + r]
            hr = y[idx, r]
            at = (vr > 0.0) & ((glued[idx] == r) | (hr - B.h_crit(idx, vr) <= 1e-12))
            nxt = np.where((nxt < 0) & at, r, nxt)
        keep = nxt >= 0
        idx, p = idx[keep], nxt[keep]


def _verdict(B, i, y, glued):
    """Vectorised :meth:`stokescradle.outcome._Scene.verdict`: (sep (m, 2), v_final (m, 2), certain)."""
    m = i.size
    St, hf23, vz = B.St[i], B.hf23[i], B.v_zero
    h12, h23, v12, v23 = y[:, 0], y[:, 1], y[:, 2], y[:, 3]
    in12, in23 = h12 < 1.0, h23 < hf23
    p12, p23 = _phi(h12, 1.0), _phi(h23, hf23)
    sep = np.zeros((m, 2), bool)
    vf = np.zeros((m, 2))
    cert = np.zeros(m, bool)
    free = glued < 0
    # glued pair, the other closing and certain to stall: FA
    gq = np.where(glued == 0, 1, 0)
    hq, vq = np.where(gq == 0, h12, h23), np.where(gq == 0, v12, v23)
    hfq = np.where(gq == 0, 1.0, hf23)
    Kg = 4.0 / 3.0 * St * vq - _phi(hq, hfq)
    stall = Kg + _phi(np.maximum(B.h_crit(i, vq), 1e-300), hfq) <= 0.0
    cert |= ~free & (hq < hfq) & (vq > 0.0) & stall
    # both outside: FS when neither closes
    oo = free & ~in12 & ~in23 & (v12 <= vz) & (v23 <= vz)
    sep[oo] = True
    vf[oo, 0], vf[oo, 1] = v12[oo], v23[oo]
    cert |= oo
    # both inside: the energy ellipse
    ii = free & in12 & in23
    if ii.any():
        K1 = St * v12 - p12 + p23 / 2.0
        K2 = St * v23 - p23 + p12 / 2.0
        u1, u2 = -(4.0 / 3.0) * (K1 + K2 / 2.0), -(4.0 / 3.0) * (K2 + K1 / 2.0)
        E = v12 * v12 + v12 * v23 + v23 * v23
        r = 4.0 / 3.0 * St * np.sqrt(E)
        hc = np.maximum(B.h_crit(i, np.sqrt(4.0 * E / 3.0)), 1e-300)
        ok = (u1 + r < 0) & (u2 + r < 0) & (u1 - r > _phi(hc, 1.0)) & (u2 - r > _phi(hc, hf23))
        cert |= ii & ok
    # one inside (p), one outside (q)
    io = free & (in12 ^ in23)
    if io.any():
        pin = np.where(in12, 0, 1)
        hp, vp = np.where(pin == 0, h12, h23), np.where(pin == 0, v12, v23)
        vq2 = np.where(pin == 0, v23, v12)
        hfp = np.where(pin == 0, 1.0, hf23)
        php = _phi(hp, hfp)
        Kp = St * vp - php
        Kq = St * vq2 + php / 2.0
        esc = (vp < 0.0) & (Kp < 0.0)
        c_esc = io & esc & (vq2 <= vz)
        may = (vp > 0.0) & (Kp + _phi(np.maximum(B.h_crit(i, vp), 1e-300), hfp) > 0.0)
        vq_fin = (Kq + Kp / 2.0) / St
        c_stall = io & ~esc & ~may & (vq2 <= vz) & (vq_fin <= vz)
        for c, sp, vpf, vqf in ((c_esc, True, Kp / St, Kq / St), (c_stall, False, 0.0, vq_fin)):
            rows = np.nonzero(c)[0]
            if rows.size == 0:
                continue
            pr = pin[rows]
            sep[rows, pr] = sp
            sep[rows, 1 - pr] = True
            vf[rows, pr] = np.broadcast_to(vpf, (m,))[rows]
            vf[rows, 1 - pr] = np.broadcast_to(vqf, (m,))[rows]
            cert[rows] = True
    return sep, vf, cert


def simulate_many(St, h_min=None, e_dry=1.0, hf23=1.0, d23=0.0, h23_0=None, doublet=False, *,
                  Pg=None, c_e=None, rebound="single", rtol=1e-10, atol=1e-12, t_max=1e6,
                  max_events=10_000, v_rest=1e-4, chunk=4096, progress=False) -> pd.DataFrame:
    """:func:`stokescradle.simulate` for arrays: each keyword a scalar or 1-D array (broadcast).

    Returns one row per trajectory, in input order: the inputs, then ``outcome, e12, e23, e12_s,
    n_contacts, t_end``.  ``Pg`` may be given as ``Pg_ref / St`` by the caller.
    """
    arrays = np.broadcast_arrays(*[np.asarray(np.nan if v is None else v, dtype=float if k != "doublet" else bool)
                                   for k, v in zip(_INPUTS, (St, h_min, Pg, c_e, e_dry, hf23, d23, h23_0, doublet))])
    cols = {k: np.atleast_1d(a).ravel() for k, a in zip(_INPUTS, arrays)}
    n = cols["St"].size
    opt = lambda k, j: None if np.isnan(cols[k][j]) else float(cols[k][j])
    cs = [Collision(St=float(cols["St"][j]), h_min=opt("h_min", j), Pg=opt("Pg", j), c_e=opt("c_e", j),
                    e_dry=float(cols["e_dry"][j]), hf23=float(cols["hf23"][j]), d23=float(cols["d23"][j]),
                    h23_0=opt("h23_0", j), doublet=bool(cols["doublet"][j]), rebound=rebound)
          for j in range(n)]
    settings = Settings(rtol=rtol, atol=atol)
    parts = []
    report = _Progress(n) if progress else None
    for a in range(0, n, chunk):
        cb = (lambda k, m, a=a: report(a + k)) if report else None
        parts.append(run_many(cs[a:a + chunk], settings, t_max, max_events, v_rest, progress=cb))
    out = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    df = pd.DataFrame({k: cols[k] for k in _INPUTS})
    df["h23_0"] = [c.h23_0 for c in cs]
    for k in ("outcome", "e12", "e23", "e12_s", "n_contacts", "t_end"):
        df[k] = out[k]
    return df


class _Progress:
    """A progress line on stderr for sweeps of thousands of points."""

    def __init__(self, n):
        self.n, self.last = n, -1

    def __call__(self, k):
        pct = int(100 * k / max(self.n, 1))
        if pct // 10 != self.last // 10 or k == self.n:
            print(f"simulate_many: {k}/{self.n} trajectories done", file=sys.stderr, flush=True)
            self.last = pct
