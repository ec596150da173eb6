"""A notebook's rule depends on exactly the tables its source reads (stokescradle.notebook_reads):
a table's change reruns only the notebooks that draw it, and one notebook asked for builds only
what it reads (counted on Snakemake's own DAG)."""
import os
import pathlib
import re
import subprocess

import pytest

from stokescradle.notebook_reads import reads

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "workflow/notebooks").glob("*.py"))


def test_a_table_read_by_name_is_its_csv_and_a_figure_also_its_json():
    src = 'a = read_table("paper_check")\ndf, cfg = io.read_figure("fig05")\n'
    assert reads(src) == ["figures/fig05.csv", "figures/fig05.json", "figures/paper_check.csv"]


def test_the_names_a_loop_over_a_literal_tuple_reads_are_all_inputs():
    src = 'for name in ("fig08", "fig14"):\n    maps[name], cfg = read_figure(name)\n'
    assert reads(src) == ["figures/fig08.csv", "figures/fig08.json", "figures/fig14.csv", "figures/fig14.json"]


def test_a_name_the_source_does_not_give_is_refused_naming_the_line():
    src = 'x = 1\nt = read_table(pick_a_table())\n'
    with pytest.raises(ValueError, match=r"^nb\.py, line 2: read_table\(\) of a name that is not a string"):
        reads(src, "nb.py")


def _snakemake(*args):
    run = subprocess.run(["snakemake", "--forceall", *args], cwd=ROOT, capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert run.returncode == 0, run.stderr[-2000:]
    return run.stdout


def _html(nb):
    return f"figures/notebooks/{nb.stem}.html"


def test_a_figure_table_reruns_only_the_notebooks_that_read_it():
    """On the DAG of all ten notebooks, the jobs downstream of fig05 (deleting figures/fig05.csv
    reruns exactly these) are the notebook that draws figure 5 and nothing else."""
    dot = _snakemake("--dag", "dot", *map(_html, NOTEBOOKS))
    label = dict(re.findall(r'^\s*(\d+)\[label = "([^"]+)"', dot, re.M))
    edges = re.findall(r"^\s*(\d+) -> (\d+)", dot, re.M)
    fig05 = next(i for i, text in label.items() if text == "fig05")
    assert sorted(label[b] for a, b in edges if a == fig05) == ["notebook\\nname: 02_simultaneous"]


def _job_counts(target):
    text = _snakemake("-n", target)
    stats = text[text.index("Job stats:"):]
    return {m[0]: int(m[1]) for m in re.findall(r"^(\w+)\s+(\d+)$", stats.split("total")[0], re.M)}


def test_asking_for_the_formulation_notebook_builds_the_compiled_solver_and_it_alone():
    # it reads no table (it computes with the package): the compile job and the notebook
    assert _job_counts("figures/notebooks/01_formulation.html") == {"compile": 1, "notebook": 1}


def test_asking_for_the_chains_notebook_builds_its_three_studies_only():
    assert _job_counts("figures/notebooks/09_chains.html") == {"compile": 1, "cradle": 1, "striker": 1, "wall": 1,
                                                                "notebook": 1}


def _sentence(text, phrase):
    """The sentence of ``text`` (markdown, lines joined) that holds ``phrase``."""
    flat = " ".join(text.split())
    return next(s for s in re.split(r"(?<=[.;])\s", flat) if phrase in flat and phrase in s)


def test_the_docs_name_exactly_the_notebooks_that_draw_measured_wall_times():
    readme = (ROOT / "README.md").read_text()
    timed = re.findall(r"`(\w+)\.\*`", _sentence(readme, "which record measured wall times"))
    assert timed == ["work_precision", "pairwise_models", "lammps", "lammps_gas"]
    drawing = sorted(nb.stem for nb in NOTEBOOKS
                     if any(f"figures/{t}.csv" in reads(nb.read_text()) for t in timed))
    assert drawing == ["06_speed_accuracy", "08_dem"]
    for doc, phrase in (("README.md", "which draw measured wall times"),
                        ("docs/workflow.md", "notebooks draw measured wall times")):
        named = re.findall(r"`(\d\d_\w+)`", _sentence((ROOT / doc).read_text(), phrase))
        assert sorted(named) == drawing, doc
    assert len(NOTEBOOKS) - len(drawing) == 8
    assert "the other eight are byte-identical" in " ".join((ROOT / "docs/workflow.md").read_text().split())
