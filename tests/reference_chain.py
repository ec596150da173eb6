"""An independent reference for chains: every sphere's position and velocity integrated by scipy's
DOP853 (no pair coordinates, no invariants, no coupling matrix, no phase models), film forces
equal and opposite on the two spheres of a pair, hard contacts applied by hand as an impulse on the
two spheres, and a capillary bridge (§6.1) as a constant attraction c_p = (a_p / a_12) / Ca_p
while the films overlap.  Dimensionless as the package (§4): lengths on the first pair's film, speeds on V,
forces on 6 pi mu a_12^2 V / h12_0, masses on the first pair's reduced mass m_12.

Sphere i: St (M_i / m_12) du_i/dt = F_{i-1} - F_i, with F_p = (a_p / a_12)^2 (1 - h_p / hf_p)^2
v_p / h_p - c_p inside the film (2.2), v_p = u_p - u_{p+1} the closing speed of pair p and h_p its gap;
a wall (M = inf) does not move.  A contact at h_p = h_min (closing) reverses v_p to -e_dry v_p
with the impulse J = (1 + e_dry) v_p / (1/M_p + 1/M_{p+1}) (the pair's momentum kept).  Meant for
scenes whose contacts are isolated in time (no resting contact); returns the sphere velocities at
T, the number of contacts, and the gaps at T.
"""
import numpy as np
from scipy.integrate import solve_ivp


def _reduced(x, y):
    return x if np.isinf(y) else (y if np.isinf(x) else x * y / (x + y))


def collide(St, radii, masses, films, gaps, velocities, h_min, e_dry, T=2e3, rtol=1e-12, atol=1e-14,
            max_contacts=200, Ca=np.inf):
    R, M = np.asarray(radii, float), np.asarray(masses, float)
    N, n = R.size, R.size - 1
    a = np.array([_reduced(R[p], R[p + 1]) for p in range(n)])
    m12 = _reduced(M[0], M[1])
    alpha = (a / a[0]) ** 2
    inv_m = np.where(np.isinf(M), 0.0, m12 / np.where(np.isinf(M), 1.0, M))   # on m_12's scale
    hf, h_min, e_dry, Ca = (np.broadcast_to(np.asarray(x, float), (n,)) for x in (films, h_min, e_dry, Ca))
    cap = np.where(np.isinf(Ca), 0.0, (a / a[0]) / Ca)

    def forces(y):
        h, u = np.diff(y[:N]), y[N:]
        v = u[:-1] - u[1:]
        return np.where(h < hf, alpha * (1 - h / hf) ** 2 / h * v - cap, 0.0)

    def rhs(t, y):
        F = forces(y)
        net = np.concatenate([[0.0], F]) - np.concatenate([F, [0.0]])
        return np.concatenate([y[N:], inv_m * net / St])

    events = []
    for p in range(n):
        ev = (lambda p: lambda t, y: (y[p + 1] - y[p]) - h_min[p])(p)
        ev.terminal, ev.direction = True, -1
        events.append(ev)
    x = np.concatenate([[0.0], np.cumsum(gaps)])
    y, t, contacts = np.concatenate([x, np.asarray(velocities, float)]), 0.0, 0
    while t < T:
        s = solve_ivp(rhs, (t, T), y, method="DOP853", rtol=rtol, atol=atol, events=events)
        if s.status == 0:
            y = s.y[:, -1]
            break
        hits = [(s.t_events[p][0], p) for p in range(n) if len(s.t_events[p])]
        t, p = min(hits)
        y = s.y_events[p][0].copy()
        v = y[N + p] - y[N + p + 1]
        J = (1 + e_dry[p]) * v / (inv_m[p] + inv_m[p + 1])
        y[N + p] -= inv_m[p] * J
        y[N + p + 1] += inv_m[p + 1] * J
        contacts += 1
        if contacts > max_contacts:
            raise RuntimeError("chatter: not a scene for this reference")
    return y[N:], contacts, np.diff(y[:N])
