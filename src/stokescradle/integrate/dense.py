"""The quartic interpolant of a Dormand-Prince step (scipy's ``RkDenseOutput``): Q = K^T P."""
from ..jit import jit
from .tableau import P


@jit
def coefficients(K):
    """Q (2 x 4) from the seven stages K of a step."""
    a0, a1, a2, a3, b0, b1, b2, b3 = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    for j in range(7):
        k0, k1, p = K[j][0], K[j][1], P[j]
        a0, a1, a2, a3 = a0 + k0 * p[0], a1 + k0 * p[1], a2 + k0 * p[2], a3 + k0 * p[3]
        b0, b1, b2, b3 = b0 + k1 * p[0], b1 + k1 * p[1], b2 + k1 * p[2], b3 + k1 * p[3]
    return ((a0, a1, a2, a3), (b0, b1, b2, b3))


@jit
def evaluate(y0, h, Q, s):
    """y(t0 + s h) on the step's interpolant, 0 <= s <= 1."""
    s2 = s * s
    s3, s4 = s2 * s, s2 * s2
    return (y0[0] + h * (Q[0][0] * s + Q[0][1] * s2 + Q[0][2] * s3 + Q[0][3] * s4),
            y0[1] + h * (Q[1][0] * s + Q[1][1] * s2 + Q[1][2] * s3 + Q[1][3] * s4))
