"""The Dormand-Prince 5(4) pair exactly as scipy.integrate.RK45 holds it, as compile-time constants.

``A`` (6 x 5), ``B`` (6), ``C`` (6), ``E`` (7) and ``P`` (7 x 4, the quartic continuous extension
of Shampine 1986) are read from the public class attributes of ``scipy.integrate.RK45`` at import
and frozen into tuples, which numba treats as constants.  ``SAFETY``, ``MIN_FACTOR`` and
``MAX_FACTOR`` are the step-size controller's constants of scipy.integrate._ivp.rk (0.9, 0.2, 10).
"""
from scipy.integrate import RK45


def _frozen(a):
    return tuple(tuple(float(x) for x in row) for row in a) if a.ndim == 2 else tuple(float(x) for x in a)


A, B, C, E, P = (_frozen(getattr(RK45, name)) for name in ("A", "B", "C", "E", "P"))
ORDER = int(RK45.order)
ERROR_EXPONENT = -1.0 / (int(RK45.error_estimator_order) + 1)
N_STAGES = int(RK45.n_stages)
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0
