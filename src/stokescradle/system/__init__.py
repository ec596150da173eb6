"""The physics of a chain of wetted spheres, apart from how it is solved.

* :mod:`.lubrication`: the force law (2.2), its integral Phi, the invariants and the energy;
* :mod:`.geometry`: the pairs of a chain (reduced radii and masses, films, criteria per pair) from
  the spheres' radii and masses: the one place that turns spheres into pairs;
* :mod:`.coupling`: which pair is next to which once pairs are glued into bodies, the coupling
  matrix of the pairs' speeds, the invariants K and the speeds they give (compiled);
* :mod:`.contact`: the rebound criteria (§3, §6.3) and the hard-sphere impulse (4.3) between any
  two masses (compiled).
"""
