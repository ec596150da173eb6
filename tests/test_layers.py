"""The package is layered one way (settings -> physics -> solvers -> API -> sweeps -> tables ->
plots -> outputs; io only reads and writes), and no module imports another's private names.
Module-level imports only: an import inside a function is a deliberate cut (simulate loads the
scipy driver only for a scipy method), which the workflow's import closure honours too."""
import ast
import pathlib

import pytest

PKG = pathlib.Path(__file__).resolve().parents[1] / "src/stokescradle"
LAYERS = [
    ("settings", {"validate", "params", "jit", "layout", "state", "result", "regime", "names"}),
    ("physics", {"system", "pairwise"}),
    ("solvers", {"integrate", "phases", "machine"}),
    ("API", {"runner", "outcome", "batch", "rk2", "scipy_stepper", "sequential", "soft", "models", "lammps"}),
    ("sweeps", {"sweep"}),
    ("tables", {"scenes", "config_check", "figures", "closed_tables", "check", "checktable", "precision", "compare", "dem_table", "scores",
                "chains", "capillary"}),
    ("plots", {"plotting", "plot_chains", "plot_lammps", "plot_capillary"}),
    ("outputs", {"build", "docblocks", "render", "notebook_reads", "cli", "__main__"}),
]
LEVEL = {m: i for i, (_, mods) in enumerate(LAYERS) for m in mods}
STANDALONE = {"io", "render", "notebook_reads", "checktable", "scores", "validate", "regime", "names"}   # no package imports


def _top(path):
    rel = path.relative_to(PKG).with_suffix("")
    return rel.parts[0] if rel.parts[0] != "__init__" else "__init__"


def _imports(path):
    """(module imported, names) of every module-level relative import, as top-level package names."""
    here = list(path.relative_to(PKG).parent.parts)
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom) and node.level >= 1:
            base = here[: len(here) - (node.level - 1)] + (node.module.split(".") if node.module else [])
            names = [a.name for a in node.names]
            if base:
                yield base[0], names
            else:
                for name in names:
                    yield name, []


MODULES = sorted(p for p in PKG.rglob("*.py") if p.name != "__init__.py" or p.parent != PKG)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_imports_go_down_the_layers_and_take_no_private_names(path):
    me = _top(path)
    assert me in LEVEL or me == "io", f"{me}: not assigned to a layer"
    for target, names in _imports(path):
        if target == "__version__" or target == me:
            continue
        assert me not in STANDALONE, f"{me} must not import from the package ({target})"
        assert target != "io" or me in ("build", "docblocks"), f"{me} writes files itself: io is for outputs"
        assert LEVEL.get(target, -1) <= LEVEL[me], f"{me} ({LAYERS[LEVEL[me]][0]}) imports {target} from above"
        private = [n for n in names if n.startswith("_") and n != "__version__"]
        assert not private, f"{me} imports private names {private} from {target}"
