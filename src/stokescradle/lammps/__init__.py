"""The paper's law in LAMMPS: a pair style plugin (``pair_style wet/davis``) built against the
installed LAMMPS wheel, and the decks that run it.

``plugin/`` holds the C++ source (the film force (2.2) with its taper, only while h_min < h < hf;
a linear spring-dashpot on spheres enlarged by h_min / 2 whose restitution is e_dry; per type
pair ``pair_coeff I J hf h_min mu kn e_dry``), with its own registration code: the wheel ships no
``lammpsplugin.h``.  :func:`stokescradle.lammps.build.plugin` compiles it once (``python -m
stokescradle lammps build``).  Nothing is built or loaded at import.
"""
