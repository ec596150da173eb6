"""Literate notebooks (jupytext py:percent) executed and rendered to HTML that reads offline.

Three things make the HTML an archive rather than a web page:

* the math is pre-rendered to MathML (``latex2mathml``), which browsers draw natively, so no
  MathJax is loaded from a CDN (the lab template's MathJax and require.js scripts are removed);
* images are embedded (nbconvert's default ``data:`` URIs);
* the file is deterministic: cell ids are their index, no execution timings are recorded, and
  :func:`problems` refuses object addresses.  A rerun is byte-identical.

This module imports nbconvert and friends, so nothing in the solver imports it.
"""
from __future__ import annotations

import re

OFFLINE_TEMPLATE = """{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
"""
_DISPLAY = re.compile(r"\$\$(.+?)\$\$", re.S)
_INLINE = re.compile(r"(?<![\\$])\$(?!\$)((?:(?!\n\n)[^$])+?)(?<!\\)\$", re.S)
_TAG = re.compile(r"\\tag\{([^}]*)\}")
_CODE = re.compile(r"(`+)(.+?)\1", re.S)


def _mathml(tex, display):
    from latex2mathml.converter import convert

    tag = _TAG.search(tex)
    body = convert(_TAG.sub("", tex).strip(), display="block" if display else "inline")
    if not display:
        return body
    label = f'<span class="eqno">({tag.group(1)})</span>' if tag else ""
    return f'\n<div class="equation">{body}{label}</div>\n'


def tex_to_mathml(text):
    """Markdown with ``$...$`` and ``$$...$$`` math, the math replaced by MathML; ``\\tag{n}``
    becomes a right-aligned equation number.  Code spans are left alone."""
    codes = []

    def stash(m):
        codes.append(m.group(0))
        return f"\x00{len(codes) - 1}\x00"

    text = _CODE.sub(stash, text)
    text = _DISPLAY.sub(lambda m: _mathml(m.group(1), True), text)
    text = _INLINE.sub(lambda m: _mathml(m.group(1), False), text)
    return re.sub("\x00([0-9]+)\x00", lambda m: codes[int(m.group(1))], text)


STYLE = """<style>
.equation { display: flex; align-items: center; margin: 0.8em 0; }
.equation math { flex: 1; }
.eqno { margin-left: 1em; }
math { font-size: 1.1em; }
</style>
"""


def _prerender_math(nb):
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = tex_to_mathml(cell.source)
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if "text/markdown" in data:
                data["text/markdown"] = tex_to_mathml(data["text/markdown"])


def execute(path, cell_timeout, cwd=".", stderr=None):
    """The notebook at ``path`` (py:percent), executed with fixed cell ids and no timings; the
    kernel process's own stderr (its start-up warnings) goes to the file ``stderr`` if given."""
    import jupytext
    from nbclient import NotebookClient

    nb = jupytext.read(path)
    for i, cell in enumerate(nb.cells):
        cell.id = f"cell-{i}"
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    client = NotebookClient(nb, timeout=int(cell_timeout), kernel_name="python3", record_timing=False,
                            resources={"metadata": {"path": cwd}})
    client.execute(**({} if stderr is None else {"stderr": stderr}))
    return nb


def to_html(nb):
    """Offline, deterministic HTML of an executed notebook."""
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    _prerender_math(nb)
    exporter = HTMLExporter(extra_loaders=[DictLoader({"offline.j2": OFFLINE_TEMPLATE})],
                            template_file="offline.j2")
    body, _ = exporter.from_notebook_node(nb)
    return body.replace("</head>", STYLE + "</head>", 1)


def problems(html, n_figures):
    """What makes a rendered notebook unfit to publish: error output, a remote script, raw TeX
    left unrendered, an object address (not reproducible), or fewer embedded images than the
    ``n_figures`` it discusses.  An empty list means none."""
    found = []
    if re.search(r'data-mime-type="application/vnd\.jupyter\.(stderr|error)"', html):
        found.append("error or warning output in a cell")
    if re.search(r"<script[^>]+src=", html):
        found.append("a script loaded from elsewhere")
    if re.search(r"\$|\\[a-zA-Z]{2,}", _strip_code(html)):
        found.append("raw TeX left unrendered")
    if re.search(r"\bat 0x[0-9a-f]{6,}", html):
        found.append("an object address (the HTML would differ on a rerun)")
    images = len(re.findall(r"<img[^>]*src=\"data:image/png;base64,", html))
    if images < n_figures:
        found.append(f"{images} embedded images for {n_figures} figures discussed")
    return found


def _strip_code(html):
    return re.sub(r"<pre>.*?</pre>|<code>.*?</code>|<style.*?</style>|<script.*?</script>", "", html, flags=re.S)


def typed_values(source, values, digits=5):
    """The values (numbers from the build, e.g. the paper check's converged column) that appear
    typed in a notebook's ``source`` to ``digits`` significant digits: prose must take them from
    the build instead, or it drifts from it the day the solver changes."""
    found = []
    for v in values:
        text = f"{v:.{digits}g}"
        if "." in text and re.search(rf"(?<![0-9.]){re.escape(text)}(?![0-9])", source):
            found.append(text)
    return found
