"""stokescradle: rectilinear collisions of three wetted spheres (Davis 2019, J. Fluid Mech.)."""
from .outcome import Result, simulate
from .params import PRESETS, Collision, Physical

__version__ = "0.1.0"
__all__ = ["simulate", "Result", "Collision", "Physical", "PRESETS", "__version__"]
