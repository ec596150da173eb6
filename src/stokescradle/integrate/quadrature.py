"""Adaptive Gauss-Kronrod (10, 21) quadrature: QUADPACK's ``qk21`` rule inside ``qag``'s bisection.

``quad_for(fun)`` compiles ``quad(args, a, b, epsrel, epsabs)``, which integrates the compiled
function ``fun(args, x)`` over [a, b] (either order, signed) to max(epsabs, epsrel |I|),
bisecting the subinterval with the largest error estimate, at most ``LIMIT`` times.  The nodes,
weights and error estimate are QUADPACK's (Piessens et al. 1983, as in scipy.integrate.quad for a
finite interval); the Kronrod rule is exact for polynomials of degree 31 and the embedded Gauss
rule for degree 19 (tests/test_integrate.py).  The estimate cannot fall below 50 eps of the
integral of |fun|, so epsrel must exceed 1.1e-14.

Round-off sets a second floor that QUADPACK reports as an error (ier = 2, 3): on an interval
of width h centred at c the nodes themselves are rounded to eps |c|, so the rule samples fun up to
eps |c| / h of the interval away from where its weights assume; the integral is then uncertain by
about 50 eps (|c| / h) times the variation of fun over the interval (QUADPACK's ``resasc``).  On a
short interval far from 0 (a phase that moves the gap by 1e-13 in ln h) this floor exceeds any
epsrel.  An estimate at that floor is the best the arithmetic can give, and ``quad`` accepts it
as converged rather than bisect into ever shorter intervals, where the floor only grows; it
bisects the subinterval whose error lies furthest above its floor.
"""
import numpy as np

from ..jit import jit

XGK = (0.995657163025808080735527280689003, 0.973906528517171720077964012084452,
       0.930157491355708226001207180059508, 0.865063366688984510732096688423493,
       0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
       0.562757134668604683339000099272694, 0.433395394129247190799265943165784,
       0.294392862701460198131126603103866, 0.148874338981631210884826001129720, 0.0)
WGK = (0.011694638867371874278064396062192, 0.032558162307964727478818972459390,
       0.054755896574351996031381300244580, 0.075039674810919952767043140916190,
       0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
       0.123491976262065851077958109831074, 0.134709217311473325928054001771707,
       0.142775938577060080797094273138717, 0.147739104901338491374841515972068,
       0.149445554002916905664936468389821)
WG = (0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
      0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
      0.295524224714752870173892994651338)
EPS = 2.220446049250313e-16
LIMIT = 100


def quad_for(fun):
    """The compiled ``quad(args, a, b, epsrel, epsabs) -> (integral, error, converged)``."""

    @jit
    def gk21(args, a, b, fv):
        """(integral, error estimate, round-off floor of the estimate) of the 21-point Kronrod
        rule on [a, b] (QUADPACK qk21); ``fv`` (21) holds the function values."""
        c, hl = 0.5 * (a + b), 0.5 * (b - a)
        fc = fun(args, c)
        resg, resk = 0.0, WGK[10] * fc
        for j in range(10):
            f1, f2 = fun(args, c - hl * XGK[j]), fun(args, c + hl * XGK[j])
            fv[2 * j], fv[2 * j + 1] = f1, f2
            resk += WGK[j] * (f1 + f2)
            if j % 2 == 1:
                resg += WG[j // 2] * (f1 + f2)
        m = 0.5 * resk
        resasc, resabs = WGK[10] * abs(fc - m), WGK[10] * abs(fc)
        for j in range(10):
            resasc += WGK[j] * (abs(fv[2 * j] - m) + abs(fv[2 * j + 1] - m))
            resabs += WGK[j] * (abs(fv[2 * j]) + abs(fv[2 * j + 1]))
        h = abs(hl)
        err = abs((resk - resg) * hl)
        resasc *= h
        if resasc != 0.0 and err != 0.0:
            err = resasc * min(1.0, (200.0 * err / resasc) ** 1.5)
        floor = 50.0 * EPS * abs(c) / h * resasc if h > 0.0 else 0.0
        if resabs * h > 1e-290:
            floor = max(floor, 50.0 * EPS * resabs * h)
        return resk * hl, max(err, floor), floor

    @jit
    def quad(args, a, b, epsrel, epsabs):
        if a == b:
            return 0.0, 0.0, True
        fv = np.empty(20)
        total, total_err, total_floor = gk21(args, a, b, fv)
        if total_err <= max(epsabs, epsrel * abs(total), total_floor):
            return total, total_err, True
        w = np.empty((5, LIMIT + 1))           # lo, hi, value, error, floor of each subinterval
        w[0, 0], w[1, 0], w[2, 0], w[3, 0], w[4, 0] = a, b, total, total_err, total_floor
        n = 1
        while total_err > max(epsabs, epsrel * abs(total), total_floor):
            if n > LIMIT:
                return total, total_err, False
            i = 0                            # the largest error above its round-off floor
            for j in range(1, n):
                if w[3, j] - w[4, j] > w[3, i] - w[4, i]:
                    i = j
            lo, hi = w[0, i], w[1, i]
            mid = 0.5 * (lo + hi)
            v1, e1, f1 = gk21(args, lo, mid, fv)
            v2, e2, f2 = gk21(args, mid, hi, fv)
            w[0, n], w[1, n], w[2, n], w[3, n], w[4, n] = mid, hi, v2, e2, f2
            w[1, i], w[2, i], w[3, i], w[4, i] = mid, v1, e1, f1
            n += 1
            total, total_err, total_floor = 0.0, 0.0, 0.0
            for j in range(n):
                total += w[2, j]
                total_err += w[3, j]
                total_floor += w[4, j]
        return total, total_err, True

    return quad
