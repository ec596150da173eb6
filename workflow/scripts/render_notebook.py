"""Snakemake script: execute one py:percent notebook (from the repository root) and write offline,
deterministic HTML (:mod:`stokescradle.render`).

Each cell has ``cell_timeout`` seconds and the whole notebook ``timeout`` seconds; exceeding
either, any failing cell, a rendered page with a problem (:func:`stokescradle.render.problems`:
warnings or errors in the output, a remote script, unrendered TeX, too few figures), or a value of
the paper check typed into the source (:func:`stokescradle.render.typed_values`) fails the rule."""
import signal

import pandas as pd

from stokescradle.io import logged, write_text
from stokescradle.render import execute, problems, to_html, typed_values

sm = snakemake  # noqa: F821


def _too_long(signum, frame):
    raise TimeoutError(f"{sm.input.notebook}: over the {sm.params.timeout} s limit of a notebook")


with logged(sm.log[0]) as log:
    signal.signal(signal.SIGALRM, _too_long)
    signal.alarm(int(sm.params.timeout))
    html = to_html(execute(sm.input.notebook, sm.params.cell_timeout, stderr=log))
    signal.alarm(0)
    converged = pd.to_numeric(pd.read_csv(sm.input.check)["converged"], errors="coerce").dropna()
    with open(sm.input.notebook) as fh:
        typed = typed_values(fh.read(), converged)
    found = problems(html, sm.params.figures) + [f"converged value {v} typed in the source" for v in typed]
    if found:
        raise RuntimeError(f"{sm.input.notebook}: " + "; ".join(found))
    write_text(html, sm.output[0])
    print(f"executed {sm.input.notebook}", file=log)
