"""The quartic interpolant of a Dormand-Prince step (scipy's ``RkDenseOutput``): Q = K^T P."""
from ..jit import hot, inline
from .tableau import P


@hot
def coefficients(K, Q):
    """Q (m x 4) from the seven stages K (7 x m) of a step."""
    for i in range(Q.shape[0]):
        a0, a1, a2, a3 = 0.0, 0.0, 0.0, 0.0
        for j in range(7):
            k, p = K[j, i], P[j]
            a0, a1, a2, a3 = a0 + k * p[0], a1 + k * p[1], a2 + k * p[2], a3 + k * p[3]
        Q[i, 0], Q[i, 1], Q[i, 2], Q[i, 3] = a0, a1, a2, a3


@inline
def evaluate(y0, h, Q, s, out):
    """y(t0 + s h) on the step's interpolant, 0 <= s <= 1, into ``out``."""
    s2 = s * s
    s3, s4 = s2 * s, s2 * s2
    for i in range(y0.size):
        out[i] = y0[i] + h * (Q[i, 0] * s + Q[i, 1] * s2 + Q[i, 2] * s3 + Q[i, 3] * s4)
