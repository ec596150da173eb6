"""Snakemake script: the work-precision or the stability study (CSV + PDF)."""
import sys

from stokescradle import plotting, precision
from stokescradle.io import write_csv, write_plot

sm = snakemake  # noqa: F821
with open(sm.log[0], "w") as log:
    sys.stderr = log
    study = sm.params.study
    df = precision.work_precision(repeats=sm.params.repeats) if study == "work_precision" else precision.stability()
    write_csv(df, sm.output.csv)
    write_plot(getattr(plotting, study)(df, sm.params.caption), sm.output.pdf)
