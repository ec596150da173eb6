"""The paper's law in LAMMPS: a pair style plugin (``pair_style wet/davis``) built against the
installed LAMMPS wheel, the decks that run a scene in it, and the studies that compare it.

``plugin/`` holds the C++ source (the film force (2.2) with its taper, only while h_min < h < hf;
a linear spring-dashpot on spheres enlarged by h_min / 2 whose restitution is e_dry; optionally a
capillary bridge while the films overlap; per type pair ``pair_coeff I J hf h_min mu kn e_dry
[sigma S] [theta DEG] [volume V]``), with its own registration code: the wheel ships no
``lammpsplugin.h``.  :mod:`.build` compiles it once (``python -m stokescradle lammps build``);
:mod:`.deck` writes the input of a chain under the paper's or LAMMPS's stock law (:mod:`.bridges`
its capillary bridges' sigma and stopping rule); :mod:`.run`
runs it in the wheel's ``lmp``; :mod:`.driver` (:func:`simulate`, :func:`simulate_chain`) returns
the result contract of :func:`stokescradle.simulate_chain`; :mod:`.study` and :mod:`.gas` are the
figures' studies.  Nothing is built or run at import.
"""
from .driver import DEMResult, simulate, simulate_chain

__all__ = ["DEMResult", "simulate", "simulate_chain"]
