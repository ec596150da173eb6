"""The workflow tables a notebook reads, from its source alone: the inputs of its rule, so that a
notebook reruns when, and only when, a table it draws changes, and asking for one notebook builds
only what it reads.  A read is a call of :func:`stokescradle.io.read_table` (``figures/<name>.csv``)
or :func:`stokescradle.io.read_figure` (and its ``.json``) whose name is a string, or the variable
of a ``for`` loop over a tuple or list of strings; any other argument is refused, naming the line,
since the workflow could not know what it reads."""
from __future__ import annotations

import ast

READERS = {"read_table": ("csv",), "read_figure": ("csv", "json")}


def _loop_names(tree) -> dict:
    """Variable -> the strings a ``for`` loop over a literal tuple or list binds it to."""
    names = {}
    for node in ast.walk(tree):
        if (isinstance(node, ast.For) and isinstance(node.target, ast.Name)
                and isinstance(node.iter, (ast.Tuple, ast.List))
                and all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.iter.elts)):
            names.setdefault(node.target.id, []).extend(e.value for e in node.iter.elts)
    return names


def _reader(call) -> str | None:
    f = call.func
    name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None
    return name if name in READERS else None


def reads(source: str, where: str = "notebook") -> list[str]:
    """The files ``figures/<name>.<ext>`` that the notebook ``source`` reads, sorted; ``where``
    (its path) starts the error for a table name that is not a string or a loop's string."""
    tree = ast.parse(source)
    loops = _loop_names(tree)
    files = set()
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Call) and _reader(node)):
            continue
        arg = node.args[0] if node.args else next((k.value for k in node.keywords if k.arg == "name"), None)
        if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
            names = [arg.value]
        elif isinstance(arg, ast.Name) and arg.id in loops:
            names = loops[arg.id]
        else:
            raise ValueError(f"{where}, line {node.lineno}: {_reader(node)}() of a name that is not a string "
                             "(or a for loop's string over a literal tuple): the workflow cannot tell what it reads")
        files.update(f"figures/{n}.{ext}" for n in names for ext in READERS[_reader(node)])
    return sorted(files)
