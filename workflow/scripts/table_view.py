"""Snakemake script: a workflow table (``figures/<name>.csv``) as a self-contained HTML page, every
cell exactly as stored, for the report: the report can show an HTML page (and an image or a PDF),
while for a CSV its eye button is a download link of a data: URI, which browsers block or save
without showing."""
from html import escape

import pandas as pd

from stokescradle.io import logged, write_text

sm = snakemake  # noqa: F821
with logged(sm.log[0]):
    df = pd.read_csv(sm.input.csv, dtype=str, keep_default_na=False)   # the stored text, not reparsed
    head = "".join(f"<th>{escape(c)}</th>" for c in df.columns)
    rows = "".join("<tr>" + "".join(f"<td>{escape(v)}</td>" for v in r) + "</tr>\n"
                   for r in df.itertuples(index=False))
    write_text("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
               f"<title>{escape(sm.wildcards.table)}.csv</title><style>"
               "body{font-family:sans-serif;font-size:13px} table{border-collapse:collapse}"
               "td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top} th{background:#eee}"
               "</style></head><body>\n"
               f"<h2>figures/{escape(sm.wildcards.table)}.csv</h2>\n<p>{escape(sm.params.about)} "
               f"{len(df)} rows, every cell as stored in the file.</p>\n"
               f"<table>\n<tr>{head}</tr>\n{rows}</table>\n</body></html>\n", sm.output[0])
