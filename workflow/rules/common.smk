# Source files of the package that a module imports, directly or not: the inputs of the rules that
# run it, so that an edit to the solver reruns exactly the rules whose code it changes (the
# package's __init__ imports nothing at import time, so it adds nothing but itself).
import ast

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
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level >= 1:
            base = here[: len(here) - (node.level - 1)] + (node.module.split(".") if node.module else [])
            target = _module_file(base)
            if target is not None:
                yield target
            for alias in node.names:          # "from . import x": x may be a module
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
        while parent != PACKAGE and parent.is_relative_to(PACKAGE):   # a subpackage's __init__ runs too
            todo.append(parent / "__init__.py")
            parent = parent.parent
        todo.extend(_imports(path))
    return sorted(str(p) for p in seen)


# numba compiles the solver once, into its cache; every rule that runs the solver waits for this
# one instead of compiling it in each of its parallel jobs.
rule compile:
    input:
        script="workflow/scripts/compile.py",
        package=package_sources("outcome", "rk2"),
    output:
        "figures/logs/compiled.txt",
    log:
        "figures/logs/compile.log",
    threads: 1
    resources:
        runtime=10,
        mem_mb=2000,
    script:
        "../scripts/compile.py"
