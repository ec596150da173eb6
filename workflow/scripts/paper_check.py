"""Snakemake script: gather the paper check (CSV + Markdown); fail if any verdict changed."""
import json
import sys

import yaml

from stokescradle.check import changed_verdicts, table, to_html, to_markdown
from stokescradle.io import write_csv, write_text

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    rows = []
    for path in sm.input.parts:
        with open(path) as fh:
            rows += json.load(fh)
    with open(sm.input.numbers) as fh:
        order = {e["id"]: i for i, e in enumerate(yaml.safe_load(fh))}
    df = table(sorted(rows, key=lambda r: order[r["id"]]))
    bad = changed_verdicts(df)
    for line in bad:
        print(line, file=log)
    if bad:
        sys.exit(f"paper check: {len(bad)} verdict(s) differ from config/paper_numbers.yaml "
                 f"(see {sm.log[0]}):\n" + "\n".join(bad))
    df = df.drop(columns="expect")          # recorded in config/paper_numbers.yaml
    write_csv(df, sm.output.csv)
    write_text(to_markdown(df), sm.output.md)
    write_text(to_html(df), sm.output.html)
