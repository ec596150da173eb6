"""Snakemake script: the paper check table (CSV + Markdown); fails if a verdict changed."""
import sys

import yaml

from stokescradle.check import run_check, to_markdown
from stokescradle.io import write_csv, write_text

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    with open(sm.input.numbers) as fh:
        entries = yaml.safe_load(fh)
    df = run_check(entries, dict(sm.params.solver), dict(sm.params.paper_method),
                   progress=lambda s: print(s, file=log, flush=True))
    bad = df[df["verdict"] != df["expect"]]
    for r in bad.itertuples(index=False):
        print(f"VERDICT CHANGED {r.id}: expected {r.expect}, got {r.verdict} "
              f"(quoted {r.quoted}, converged {r.converged}, paper method {r.paper_method})", file=log)
    if len(bad):
        sys.exit(f"paper check: {len(bad)} verdict(s) differ from config/paper_numbers.yaml: "
                 + ", ".join(bad["id"]) + f" (see {sm.log[0]})")
    write_csv(df, sm.output.csv)
    write_text(to_markdown(df), sm.output.md)
