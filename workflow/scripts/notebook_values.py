"""Snakemake script: fail if a converged value of the paper check is typed into a notebook's
source (:func:`stokescradle.render.typed_values`); prose must take it from the build."""
import pandas as pd

from stokescradle.io import logged, write_text
from stokescradle.render import typed_values

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    converged = pd.to_numeric(pd.read_csv(sm.input.check)["converged"], errors="coerce").dropna()
    found = []
    for path in sm.input.notebooks:
        with open(path) as fh:
            found += [f"{path}: converged value {v} typed in the source" for v in typed_values(fh.read(), converged)]
    if found:
        raise RuntimeError("; ".join(found))
    write_text("".join(f"{p}: no converged value typed\n" for p in sm.input.notebooks), sm.output[0])
    print(f"checked {len(sm.input.notebooks)} notebooks", file=log)
