"""The least model that is exact for each phase of a collision (compiled).

* :mod:`.free`: no pair in its film; every speed is constant and the next event is closed form;
* :mod:`.pair`: one pair in its film, the other out of it or glued shut; the moving pair's speed is
  a function of its gap (5.3) and the phase is closed forms plus one quadrature;
* :mod:`.coupled`: both pairs in their films; the reduced system dh/dt = -v(h), v from the
  invariants, integrated by Dormand-Prince 5(4) with located events (also used, for comparison,
  to integrate the 1-D phases when ``pairs="integrate"``).

Each phase starts from a :class:`stokescradle.state.State` and returns an
:class:`stokescradle.state.End`: the state at its first event, a certain end, or a limit.
"""
