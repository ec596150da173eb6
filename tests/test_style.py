"""The house rules a reader can check by eye, checked by machine: no function over 80 lines, and no
module-level import left unused (dead code a linter would flag; the project carries no linter, so
this is its check).  Over the package, the workflow's scripts and notebooks, the benchmarks, the tests and CI."""
import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
FILES = sorted(p for d in ("src/stokescradle", "workflow/scripts", "workflow/notebooks", "benchmarks", "tests", ".ci")
               for p in (ROOT / d).rglob("*.py"))
MAX_LINES = 80


def _rel(path):
    return str(path.relative_to(ROOT))


def long_functions(tree):
    """(name, first line, lines) of every function or method over MAX_LINES lines, nested ones too."""
    return [(node.name, node.lineno, node.end_lineno - node.lineno + 1) for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
            and node.end_lineno - node.lineno + 1 > MAX_LINES]


def unused_imports(tree):
    """(name, line) of every module-level import whose name the module never reads; a package's
    ``__init__`` re-exports, and ``from __future__`` imports are directives, not names."""
    read = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    unused = []
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.module == "__future__":
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                name = (alias.asname or alias.name).split(".")[0]
                if name not in read:
                    unused.append((name, node.lineno))
    return unused


def test_the_checks_find_what_they_look_for():
    tree = ast.parse("import os\nfrom math import pi, tau\nx = tau\n\ndef f():\n" + "    y = 1\n" * 80 + "    return y\n")
    assert unused_imports(tree) == [("os", 1), ("pi", 2)]
    assert long_functions(tree) == [("f", 5, 82)]


@pytest.mark.parametrize("path", FILES, ids=_rel)
def test_no_function_is_over_80_lines(path):
    assert long_functions(ast.parse(path.read_text())) == [], f"{_rel(path)}: split these"


@pytest.mark.parametrize("path", [p for p in FILES if p.name != "__init__.py"], ids=_rel)
def test_no_import_is_left_unused(path):
    assert unused_imports(ast.parse(path.read_text())) == [], f"{_rel(path)}: remove these"
