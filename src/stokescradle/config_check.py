"""What the workflow config's schema cannot say, checked before anything runs (``snakemake -n``):
every number finite (JSON Schema's ``number`` admits YAML's ``.inf`` and ``.nan``), and every
scene a collision the package accepts, by building the package's own validated
:class:`stokescradle.params.Collision` for each point it will run, so the config and a run obey one
contract.  Each error is one line that starts with the key path (``figures.fig05.St.stop``)."""
from __future__ import annotations

import math

from .lammps import deck, gas
from .params import Collision, resolve_Pg
from .scenes import grid, scene_kwargs
from .validate import finite

SOLVER_KEYS = ("rtol", "atol", "v_rest")


def non_finite(obj, path="config"):
    """Refuse the first infinite or nan number anywhere in ``obj`` (a loaded YAML document), by
    its key path."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            non_finite(v, k if path == "config" else f"{path}.{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            non_finite(v, f"{path}[{i}]")
    elif isinstance(obj, float) and not math.isfinite(obj):
        finite(path, obj)


def ranges(obj, path="config"):
    """Every grid of a schema-valid config (a mapping of start, stop, num) increasing, from a
    start > 0 on a log scale or for a Stokes number (St, St_over_St_s), so that no grid runs
    backwards or through zero; refused by its key path."""
    if isinstance(obj, list):
        for i, v in enumerate(obj):
            ranges(v, f"{path}[{i}]")
    if not isinstance(obj, dict):
        return
    if {"start", "stop", "num"} <= set(obj):
        name = path.rsplit(".", 1)[-1]
        if not obj["start"] < obj["stop"]:
            raise ValueError(f"{path}.start = {obj['start']!r} is out of range: {path}.start must be < "
                             f"{path}.stop = {obj['stop']!r}")
        if (obj.get("scale") == "log" or name.startswith("St")) and not obj["start"] > 0:
            raise ValueError(f"{path}.start = {obj['start']!r} is out of range: {path}.start must be > 0 "
                             "(a Stokes number, or a log scale)")
    for k, v in obj.items():
        ranges(v, k if path == "config" else f"{path}.{k}")


def collisions(path, scene, solver, St=None, y_name=None, ys=(None,), y_path=None):
    """Build the Collision of ``scene`` at every St of ``St`` (None: the scene's own St) and every
    value of the map's other parameter ``y_name`` in ``ys``, as the run will; the first one
    refused is named by ``path`` and the point, with Collision's own message."""
    if St is None:
        if "St" not in scene:
            raise ValueError(f"{path}.St: missing: a scene of this kind gives its Stokes number St (> 0)")
        St = [scene["St"]]
    kw = {k: v for k, v in scene_kwargs(scene, solver).items() if k not in SOLVER_KEYS}
    for s in St:
        for y in ys:
            point = dict(kw, St=float(s)) if y_name is None else dict(kw, St=float(s), **{y_name: float(y)})
            try:
                Collision(**resolve_Pg(point, point["St"]))
            except (TypeError, ValueError) as err:
                at = f"St = {float(s)!r}" + ("" if y_name is None else f", {y_name} = {float(y)!r} ({y_path})")
                raise ValueError(f"{path} at {at}: {err}") from None


def _figure(name, f, solver):
    """The collisions of one paper figure (the simulated kinds; the closed kinds' values are
    bounded by the schema)."""
    where = f"figures.{name}"
    if f["kind"] == "gaptime":
        for i, sc in enumerate(f["scenes"]):
            collisions(f"{where}.scenes[{i}]", sc, solver)
    elif f["kind"] == "restitution":
        shared = f"{where}.scene + " if "scene" in f else f"{where}."
        for i, curve in enumerate(f["curves"]):
            collisions(f"{shared}curves[{i}]", dict(f.get("scene", {}), **curve), solver, grid(f["St"]))
    elif f["kind"] == "map":
        collisions(f"{where}.scene", f["scene"], solver, grid(f["St"]), f["y"]["name"], grid(f["y"]),
                   f"{where}.y")


def _lammps(cfg, figures, solver):
    """The collisions of the LAMMPS study: its line, its coarse map points (each on its figure's
    scene), the pair and convergence runs, the MPI scene."""
    ln = cfg["line"]
    collisions("lammps.line", ln["scene"], solver, ln["St"])
    for fig, m in cfg["maps"].items():
        f = figures[fig]
        collisions(f"lammps.maps.{fig}", f["scene"], solver, m["St"], f["y"]["name"], m["y"], f"lammps.maps.{fig}.y")
    pair = cfg["pair"]
    collisions("lammps.pair", dict(h_min=pair["h_min"], e_dry=pair["e_dry"]), solver, pair["St"])
    cv = cfg["convergence"]
    collisions("lammps.convergence", dict(h_min=cv["h_min"], e_dry=cv["e_dry"]), solver, [cv["St"]])
    collisions("lammps.mpi", cfg["mpi"], solver)
    _lammps_numerics(cfg, figures)


def _named(path, make, *args, **kw):
    """``make(*args, **kw)``, its refusal prefixed with the key path."""
    try:
        return make(*args, **kw)
    except (TypeError, ValueError) as err:
        raise ValueError(f"{path}: {err}") from None


def _lammps_numerics(cfg, figures):
    """What only the LAMMPS decks refuse: their numerics, and the calibrated stock law's h_min
    (below 0.0997024, :func:`stokescradle.lammps.deck.calibrated_inner`) at every h_min it runs."""
    _named("lammps.numerics", deck.Numerics, **cfg["numerics"])
    _named("lammps.pair.numerics", deck.Numerics, **dict(cfg["numerics"], **cfg["pair"].get("numerics", {})))
    h_mins = {"lammps.pair.h_min": [cfg["pair"]["h_min"]], "lammps.line.scene.h_min": [cfg["line"]["scene"]["h_min"]]}
    for fig, m in cfg["maps"].items():
        f = figures[fig]
        if f["y"]["name"] == "h_min":
            h_mins[f"lammps.maps.{fig}.y"] = m["y"]
        else:
            h_mins[f"figures.{fig}.scene.h_min"] = [f["scene"]["h_min"]]
    for path, values in h_mins.items():
        for h in values:
            _named(path, deck.calibrated_inner, h)


def lammps_gas(cfg):
    """The gas of config ``lammps_gas`` as the package's :class:`stokescradle.lammps.gas.Gas`."""
    _named("lammps_gas.gas", gas.Gas, **cfg["gas"])


def _capillary(cfg, figures, solver):
    """The capillary maps: their figure's scene at each Ca, at every point of its grid."""
    for name in ("map", "fig14"):
        f = figures[cfg[name]["figure"]]
        for i, Ca in enumerate(cfg[name]["Ca"]):
            collisions(f"capillary.{name}.Ca[{i}] on figures.{cfg[name]['figure']}.scene", dict(f["scene"], Ca=Ca),
                       solver, grid(f["St"]), f["y"]["name"], grid(f["y"]), f"figures.{cfg[name]['figure']}.y")


def check_scenes(config):
    """Every scene of a schema-valid config (figures, the capillary maps, the LAMMPS study) as the
    package's Collision."""
    solver = config["solver"]
    for name, f in config["figures"].items():
        _figure(name, f, solver)
    _capillary(config["capillary"], config["figures"], solver)
    _lammps(config["lammps"], config["figures"], solver)
    lammps_gas(config["lammps_gas"])
