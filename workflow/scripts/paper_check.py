"""Snakemake script: gather the paper check (CSV, Markdown, HTML); fail if any verdict changed."""
import json

import yaml

from stokescradle.checktable import changed_verdicts, table, to_html, to_markdown
from stokescradle.io import logged, write_csv, write_text

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    rows = []
    for path in sm.input.parts:
        with open(path) as fh:
            rows += json.load(fh)
    with open(sm.input.numbers) as fh:
        order = {e["id"]: i for i, e in enumerate(yaml.safe_load(fh))}
    df = table(sorted(rows, key=lambda r: order[r["id"]]))
    bad = changed_verdicts(df)
    if bad:
        raise RuntimeError(f"paper check: {len(bad)} verdict(s) differ from config/paper_numbers.yaml:\n"
                           + "\n".join(bad))
    df = df.drop(columns="expect")          # recorded in config/paper_numbers.yaml
    write_csv(df, sm.output.csv)
    write_text(to_markdown(df), sm.output.md)
    write_text(to_html(df), sm.output.html)
