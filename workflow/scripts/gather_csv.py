"""Snakemake script: concatenate CSV parts in input order (the gather of a scatter)."""
import pandas as pd

from stokescradle.io import logged, write_csv

sm = snakemake  # noqa: F821
with logged(sm.log[0]):
    write_csv(pd.concat([pd.read_csv(p) for p in sm.input.parts], ignore_index=True), sm.output[0])
