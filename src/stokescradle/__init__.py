"""stokescradle: rectilinear collisions of wetted spheres (Davis 2019, J. Fluid Mech.), the paper's
three as a chain of N = 3.

The public names are imported on first use (PEP 562), so that importing one module of the package
(``stokescradle.pairwise``, say) loads that module and what it imports, not the solver.
"""
import importlib

__version__ = "0.3.0"
_WHERE = {"simulate": "outcome", "simulate_chain": "outcome", "Result": "result",
          "simulate_many": "batch", "simulate_chains": "batch", "critical_St": "sweep",
          "Collision": "params", "Chain": "params", "Physical": "params", "Settings": "params",
          "PRESETS": "params"}
__all__ = sorted(_WHERE) + ["__version__"]


def __getattr__(name):
    if name in _WHERE:
        return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
    raise AttributeError(f"module 'stokescradle' has no attribute {name!r}")


def __dir__():
    return __all__
