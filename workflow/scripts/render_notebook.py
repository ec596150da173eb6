"""Snakemake script: execute one py:percent notebook (from the repository root) and write offline,
deterministic HTML (:mod:`stokescradle.render`).

Each cell has ``cell_timeout`` seconds and the whole notebook ``timeout`` seconds; exceeding
either, any failing cell, or a rendered page with a problem (:func:`stokescradle.render.problems`:
warnings or errors in the output, a remote script, unrendered TeX, too few figures) fails the
rule.  (The values typed into a source are checked once for all: rule notebook_values.)"""
import signal

from stokescradle.io import logged, write_text
from stokescradle.render import execute, problems, to_html

sm = snakemake  # noqa: F821


def _too_long(signum, frame):
    raise TimeoutError(f"{sm.input.notebook}: over the {sm.params.timeout} s limit of a notebook")


with logged(sm.log[0]) as log:
    signal.signal(signal.SIGALRM, _too_long)
    signal.alarm(int(sm.params.timeout))
    html = to_html(execute(sm.input.notebook, sm.params.cell_timeout, stderr=log))
    signal.alarm(0)
    found = problems(html, sm.params.figures)
    if found:
        raise RuntimeError(f"{sm.input.notebook}: " + "; ".join(found))
    write_text(html, sm.output[0])
    print(f"executed {sm.input.notebook}", file=log)
