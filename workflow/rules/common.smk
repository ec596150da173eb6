# Source files of the package that a module imports, directly or not: the inputs of the rules that
# run it, so that an edit to the solver reruns exactly the rules whose code it changes.
import ast


def package_sources(module, root="src/stokescradle"):
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        path = Path(root) / f"{name}.py"
        if name in seen or not path.exists():
            continue
        seen.add(name)
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                todo += [node.module] if node.module else [a.name for a in node.names]
    return sorted(str(Path(root) / f"{n}.py") for n in seen | {"__init__"})
