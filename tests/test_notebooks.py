"""The notebooks call the package; they never re-implement it."""
import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "workflow/notebooks").glob("*.py"))
PACKAGE = sorted((ROOT / "src/stokescradle").glob("*.py"))


def _defined(path):
    tree = ast.parse(path.read_text())
    return {n.name for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.ClassDef))}


def test_there_is_a_notebook_per_part_of_the_paper():
    assert len(NOTEBOOKS) == 6


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_defines_nothing_the_package_provides(nb):
    provided = set().union(*(_defined(p) for p in PACKAGE))
    assert not (_defined(nb) & provided)
    # and no physics of its own: no function or class definitions at all, only calls and plots
    assert not _defined(nb)
    assert "import stokescradle" in nb.read_text() or "from stokescradle" in nb.read_text()


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_py_percent_with_markdown_and_equations(nb):
    text = nb.read_text()
    assert text.startswith("# %% [markdown]") and "$$" in text and "# %%\n" in text
