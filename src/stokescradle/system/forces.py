"""The pair force laws as the compiled machine calls them.

Lubrication (2.2): the force factor f(h) = (1 - h/hf)**2 / h inside the film (0 outside) and its
integral Phi from the film edge, and the difference of Phi between two gaps, the scalar forms of :mod:`stokescradle.system.lubrication`
compiled.  (That module stays free of numba, so that the closed forms of §5.2 load without it.)
"""
from ..jit import jit
from .lubrication import f_scalar, phi_scalar, phi_step

f_jit = jit(f_scalar)
phi_jit = jit(phi_scalar)
phi_step_jit = jit(phi_step)
