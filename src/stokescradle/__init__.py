"""stokescradle: rectilinear collisions of three wetted spheres (Davis 2019, J. Fluid Mech.)."""
from .batch import simulate_many
from .outcome import Result, simulate
from .params import PRESETS, Collision, Physical
from .sweep import critical_St

__version__ = "0.1.0"
__all__ = ["simulate", "simulate_many", "critical_St", "Result", "Collision", "Physical", "PRESETS",
           "__version__"]
