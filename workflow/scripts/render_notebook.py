"""Snakemake script: execute one py:percent notebook (from the repository root) and write HTML.

Each cell has ``cell_timeout`` seconds and the whole notebook ``timeout`` seconds; exceeding
either, or any failing cell, fails the rule (and so CI)."""
import signal

import jupytext
import nbformat
from nbclient import NotebookClient
from nbconvert import HTMLExporter

sm = snakemake  # noqa: F821


def _too_long(signum, frame):
    raise TimeoutError(f"{sm.input.notebook}: over the {sm.params.timeout} s limit of a notebook")


with open(sm.log[0], "w") as log:
    signal.signal(signal.SIGALRM, _too_long)
    signal.alarm(int(sm.params.timeout))
    nb = jupytext.read(sm.input.notebook)
    NotebookClient(nb, timeout=int(sm.params.cell_timeout), kernel_name="python3",
                   resources={"metadata": {"path": "."}}).execute()
    signal.alarm(0)
    body, _ = HTMLExporter().from_notebook_node(nbformat.from_dict(nb))
    with open(sm.output[0], "w") as fh:
        fh.write(body)
    print(f"executed {sm.input.notebook}", file=log)
