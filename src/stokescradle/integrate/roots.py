"""Brent's method for a bracketed root: scipy.optimize.brentq (its C source, ported).

``brentq_for(fun)`` compiles the method for one compiled function ``fun(args, x)``.  The generic
pieces of this package are factories of this kind: numba caches a function that closes over
another reliably, while one that receives it as an argument may fall back to (uncachable)
function pointers.
"""
from ..jit import hot

EPS = 2.220446049250313e-16
MAXITER = 100


def brentq_for(fun):
    """The compiled ``brentq(args, xa, xb, xtol, rtol)``: a root of fun(args, x) in [xa, xb],
    where it changes sign (or is zero); converged, as scipy.optimize.brentq, when the bracket is
    narrower than xtol + rtol |x|."""

    @hot
    def brentq(args, xa, xb, xtol, rtol):
        xpre, xcur = xa, xb
        xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
        fpre, fcur = fun(args, xpre), fun(args, xcur)
        if fpre == 0.0:
            return xpre
        if fcur == 0.0:
            return xcur
        for _ in range(MAXITER):
            if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
                xblk, fblk = xpre, fpre
                spre = scur = xcur - xpre
            if abs(fblk) < abs(fcur):
                xpre, xcur, xblk = xcur, xblk, xcur
                fpre, fcur, fblk = fcur, fblk, fcur
            delta = (xtol + rtol * abs(xcur)) / 2.0
            sbis = (xblk - xcur) / 2.0
            if fcur == 0.0 or abs(sbis) < delta:
                return xcur
            if abs(spre) > delta and abs(fcur) < abs(fpre):
                if xpre == xblk:
                    stry = -fcur * (xcur - xpre) / (fcur - fpre)
                else:
                    dpre = (fpre - fcur) / (xpre - xcur)
                    dblk = (fblk - fcur) / (xblk - xcur)
                    stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
                if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                    spre, scur = scur, stry
                else:
                    spre, scur = sbis, sbis
            else:
                spre, scur = sbis, sbis
            xpre, fpre = xcur, fcur
            xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
            fcur = fun(args, xcur)
        return xcur

    return brentq
