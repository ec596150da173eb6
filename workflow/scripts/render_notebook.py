"""Snakemake script: execute one py:percent notebook (from the repository root) and write HTML."""
import jupytext
import nbformat
from nbclient import NotebookClient
from nbconvert import HTMLExporter

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    nb = jupytext.read(sm.input.notebook)
    NotebookClient(nb, timeout=int(sm.params.timeout), kernel_name="python3",
                   resources={"metadata": {"path": "."}}).execute()
    body, _ = HTMLExporter().from_notebook_node(nbformat.from_dict(nb))
    with open(sm.output[0], "w") as fh:
        fh.write(body)
    print(f"executed {sm.input.notebook}", file=log)
