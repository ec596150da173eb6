"""An independent reference: the full 4-D system (2.4), (4.1) integrated by scipy's DOP853 with
its own terminal contact events, hard contacts (4.3) applied by hand, no invariants, no phase
models.  The outcome is read at a final time T; ``None`` if a pair is then still closing outside
its film faster than ``v_zero`` (not yet decided) or the contacts do not stop (chatter).  Full
separation (the ``FS/`` prefix) is looked for on the dense output, at 16 points of every step."""
import numpy as np
from scipy.integrate import solve_ivp


def _f(h, hf):
    return (1 - h / hf) ** 2 / h if h < hf else 0.0


def collide(St, h_min, e_dry=1.0, hf23=1.0, d23=0.0, T=1e4, rtol=1e-12, atol=1e-14, max_contacts=200,
            v_zero=1e-10):
    hf = np.array([1.0, hf23])

    def rhs(t, y):
        a, b = y[2] * _f(y[0], 1.0), y[3] * _f(y[1], hf23)
        return [-y[2], -y[3], (-a + b / 2) / St, (-b + a / 2) / St]
    events = []
    for p in range(2):
        contact = (lambda p: lambda t, y: y[p] - h_min)(p)
        contact.terminal, contact.direction = True, -1
        events.append(contact)
    y, t = np.array([1.0, d23 + hf23, 1.0, 0.0]), 0.0
    contacted, full_sep, n_contacts = False, False, 0
    while t < T:
        s = solve_ivp(rhs, (t, T), y, method="DOP853", rtol=rtol, atol=atol, events=events, dense_output=True)
        t_end = s.t[-1]
        if contacted:
            ts = (s.t[:-1, None] + np.diff(s.t)[:, None] * np.linspace(0, 1, 16)[None, :]).ravel()
            full_sep = full_sep or bool(np.any(np.all(s.sol(ts)[:2] > hf[:, None], axis=0)))
        if s.status == 0:
            t, y = T, s.y[:, -1]
            break
        p = 0 if len(s.t_events[0]) and (not len(s.t_events[1]) or s.t_events[0][0] <= s.t_events[1][0]) else 1
        t, y = s.t_events[p][0], s.y_events[p][0].copy()
        while True:                             # (4.3) at pair p, then any pair left at contact
            q = 1 - p
            y[2 + q] += (1 + e_dry) / 2 * y[2 + p]
            y[2 + p] *= -e_dry
            contacted, n_contacts = True, n_contacts + 1
            if n_contacts > max_contacts:
                return None
            if y[q] <= h_min * (1 + 1e-12) and y[2 + q] > 0:
                p = q
            else:
                break
    sep = [y[p] >= hf[p] for p in range(2)]
    if any(sep[p] and y[2 + p] > v_zero for p in range(2)):
        return None
    labels = {(False, False): "FA", (False, True): "NC", (True, False): "RNC", (True, True): "FS"}
    outcome = labels[tuple(sep)]
    if full_sep and outcome != "FS":
        outcome = "FS/" + outcome
    e = [abs(y[2 + p]) if sep[p] and abs(y[2 + p]) > v_zero else 0.0 for p in range(2)]
    return outcome, e[0], e[1], n_contacts
