"""The notebooks call the package; they never re-implement it.  The rendering pipeline
(:mod:`stokescradle.render`) is tested here on a small notebook; the workflow's notebook rule
runs the same checks on every real notebook after executing it (and so does CI)."""
import ast
import re
import pathlib

import pytest
import yaml

from stokescradle.render import problems, tex_to_mathml, typed_values

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "workflow/notebooks").glob("*.py"))
PACKAGE = sorted((ROOT / "src/stokescradle").glob("*.py"))


def _defined(path):
    tree = ast.parse(path.read_text())
    return {n.name for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.ClassDef))}


def test_there_is_a_notebook_per_part_of_the_paper_and_each_is_configured():
    assert len(NOTEBOOKS) == 10                 # eight parts of the paper, the chains, the capillary bridges
    parts = yaml.safe_load((ROOT / "config/config.yaml").read_text())["notebooks"]["parts"]
    assert sorted(parts) == [p.stem for p in NOTEBOOKS]
    assert all(parts[p.stem]["figures"] >= 1 for p in NOTEBOOKS)


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_draws_with_the_package_and_sets_no_backend(nb):
    text = nb.read_text()
    assert "matplotlib.use" not in text and "pyplot" not in text
    assert any(f"stokescradle.{m}" in text for m in ("plotting", "plot_chains", "plot_capillary"))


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


def test_math_becomes_mathml_with_equation_numbers_and_code_is_left_alone():
    out = tex_to_mathml("a $x_1$ and\n$$\\frac{a}{b} \\tag{5.3}$$\nand `$not math$` and $y\nover lines$")
    assert out.count("<math") == 3 and "(5.3)" in out and "`$not math$`" in out
    assert "\\frac" not in out and "\\tag" not in out


@pytest.mark.parametrize("html, found", [
    ("<p>$x$ raw</p>", "raw TeX"),
    ("<p>\\hat h</p>", "raw TeX"),
    ('<script src="https://cdn.example/mathjax.js"></script>', "a script loaded"),
    ('<div data-mime-type="application/vnd.jupyter.stderr">warning</div>', "error or warning"),
    ("<pre>&lt;Figure at 0x7f3a2b1c0d90&gt;</pre>", "object address"),
])
def test_problems_names_what_is_wrong(html, found):
    assert any(found in p for p in problems(html, 0))


def test_problems_counts_embedded_images_against_the_figures_discussed():
    img = '<img alt="x" src="data:image/png;base64,AAAA">'
    assert problems(img * 2, 2) == []
    assert "1 embedded images for 2 figures" in problems(img, 2)[0]


def test_typed_values_finds_a_converged_number_in_prose_but_not_a_longer_one():
    assert typed_values("the boundary is 4.7554 here", [4.7553978]) == ["4.7554"]
    assert typed_values("see 14.75540 or 4.75541", [4.7553978]) == []
    assert typed_values("St = 3", [3.0]) == []          # integers are not values of the build


def test_a_rendered_notebook_is_offline_deterministic_and_has_its_figure(tmp_path):
    from stokescradle.render import execute, to_html

    src = tmp_path / "tiny.py"
    src.write_text('# %% [markdown]\n# # Tiny\n#\n# $$St\\,\\frac{dv}{dh} = f(h) \\tag{5.3}$$ and $\\hat h$.\n\n'
                   '# %%\nfrom IPython.display import Markdown\nfrom stokescradle.plotting import Drawing\n'
                   'fig = Drawing(figsize=(2, 2))\nfig.subplots().plot([0, 1], [1, 0])\nfig\n\n'
                   '# %%\nMarkdown(f"computed: ${1 + 1}$")\n')
    first = to_html(execute(src, 60, cwd=str(tmp_path)))
    second = to_html(execute(src, 60, cwd=str(tmp_path)))
    assert first == second
    assert problems(first, 1) == []
    assert first.count("<math") == 3 and "(5.3)" in first


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=lambda p: p.stem)
def test_the_headings_of_a_notebook_render_as_text_not_raw_math(nb):
    """nbconvert re-serialises a heading to add its anchor, which turns MathML into ``ns0:math``,
    which browsers draw as raw text ("h^min"): headings carry no TeX."""
    import jupytext

    from stokescradle.render import to_html

    book = jupytext.read(nb)
    book.cells = [c for c in book.cells if c.cell_type == "markdown"]
    html = to_html(book)
    headings = re.findall(r"<h[1-6][^>]*>.*?</h[1-6]>", html, re.S)
    assert headings and not [h for h in headings if "ns0:" in h or "%5E" in h]


def test_a_heading_with_tex_is_what_the_heading_test_catches():
    import nbformat

    from stokescradle.render import to_html

    book = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("## Map in (St, $\\hat h_{min}$)")])
    assert "ns0:math" in to_html(book)
