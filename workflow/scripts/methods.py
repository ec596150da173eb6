"""Snakemake script: the work-precision or the stability study (CSV + PDF)."""
from stokescradle import plotting, precision
from stokescradle.io import logged, write_csv, write_plot

sm = snakemake  # noqa: F821
with logged(sm.log[0]):
    study = sm.params.study
    df = precision.work_precision(repeats=sm.params.repeats) if study == "work_precision" else precision.stability()
    write_csv(df, sm.output.csv)
    write_plot(getattr(plotting, study)(df, sm.params.caption), sm.output.pdf)
