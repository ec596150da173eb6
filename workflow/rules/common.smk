# Source files of the package that a module imports, directly or not: the inputs of the rules that
# run it, so that an edit to the solver reruns exactly the rules whose code it changes (the
# package's __init__ imports nothing at import time, so it adds nothing but itself). Only
# module-level imports count: an import inside a function is a deliberate cut (simulate imports
# the scipy driver only for method != "DOP54"), and a rule that takes that path names the module
# itself (the method studies name "scipy_stepper").
import ast

import yaml


class _UniqueKeys(yaml.SafeLoader):
    """yaml.safe_load's loader, but a key given twice in one mapping is an error (YAML itself
    keeps the last one, so a stray second key would silently win)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"found duplicate key {key!r}", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def load_yaml(path):
    """A YAML file of the workflow; a syntax error or a duplicate key names the file, line and
    column."""
    try:
        with open(path) as fh:
            return yaml.load(fh, Loader=_UniqueKeys)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = (
            f"{path}, line {mark.line + 1}, column {mark.column + 1}" if mark else path
        )
        raise WorkflowError(
            f"{where}: {getattr(err, 'problem', None) or err}"
        ) from None


def refuse_config(check, *args):
    """A config check of the package (stokescradle.config_check): its one-line error, which
    starts with the key path, stops the run before anything runs."""
    try:
        check(*args)
    except ValueError as err:
        raise WorkflowError(str(err)) from None


PACKAGE = Path("src/stokescradle")


def _module_file(parts):
    """The file of the module ``parts`` (a path inside the package), or None."""
    base = PACKAGE.joinpath(*parts)
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _imports(path):
    """The package's own modules that the module at ``path`` imports (relative imports)."""
    here = list(path.relative_to(PACKAGE).parent.parts)
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom) and node.level >= 1:
            base = here[: len(here) - (node.level - 1)] + (
                node.module.split(".") if node.module else []
            )
            target = _module_file(base)
            if target is not None:
                yield target
            for alias in node.names:  # "from . import x": x may be a module
                sub = _module_file(base + [alias.name])
                if sub is not None:
                    yield sub


def package_sources(*modules):
    """The import closure of the package's modules ``modules`` (dotted, e.g. "phases.pair")."""
    todo = [_module_file(m.split(".")) for m in modules] + [PACKAGE / "__init__.py"]
    seen = set()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        parent = path.parent
        # a subpackage's __init__ runs too
        while parent != PACKAGE and parent.is_relative_to(PACKAGE):
            todo.append(parent / "__init__.py")
            parent = parent.parent
        todo.extend(_imports(path))
    return sorted(str(p) for p in seen)


# The figures' rules (figures.smk): which tables module and which inputs each one has.
from stokescradle import config_check, notebook_reads
from stokescradle.closed_tables import KINDS as CLOSED_KINDS


def n_chunks(fig):
    return int(config["figures"][fig].get("chunks", 1))


def figure_inputs(fig):
    """Script, package sources and (for a map) chunks of figure ``fig``'s rule."""
    closed = config["figures"][fig]["kind"] in CLOSED_KINDS
    if n_chunks(fig) > 1:
        return dict(
            package=package_sources("build"),
            parts=[f"figures/chunks/{fig}/{k}.csv" for k in range(n_chunks(fig))],
        )
    if closed:
        return dict(package=package_sources("build", "closed_tables"))
    return dict(
        package=package_sources("build", "figures"),
        compiled="figures/logs/compiled.txt",
    )


def notebook_tables(wc):
    """The tables notebook ``wc.name`` reads (stokescradle.notebook_reads): its rule's inputs."""
    path = f"workflow/notebooks/{wc.name}.py"
    try:
        return notebook_reads.reads(Path(path).read_text(), path)
    except ValueError as err:
        raise WorkflowError(str(err)) from None
