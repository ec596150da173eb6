"""Numerical building blocks, split as scipy.integrate._ivp splits them, knowing nothing of spheres.

* :mod:`.tableau`: the Dormand-Prince 5(4) pair, read from ``scipy.integrate.RK45``;
* :mod:`.dopri`: one step, its error norm, scipy's initial step and step-size control;
* :mod:`.dense`: the step's quartic interpolant (scipy's ``RkDenseOutput``);
* :mod:`.events`: the first crossing of event functions within a step, located on the interpolant;
* :mod:`.roots`: Brent's method (scipy's ``brentq``, ported);
* :mod:`.quadrature`: adaptive Gauss-Kronrod (10, 21) quadrature (QUADPACK's ``qag``).

All are compiled with numba and take the function they work on (a right-hand side, an event, an
integrand) as an argument together with a tuple of its parameters, so that each is specialised for
its caller without knowing what it computes.  States are 1-D arrays of any length (the reduced
system of a chain of N spheres has N - 1 gaps); every array a step writes is the caller's, so a
step allocates nothing.
"""
