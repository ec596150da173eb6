"""Snakemake script: LAMMPS (the plugin, the stock wet set-up) against the exact model (CSV + PDF)."""
import pandas as pd

from stokescradle import __version__, plot_lammps, scores
from stokescradle.io import logged, write_csv, write_json, write_plot
from stokescradle.lammps import study

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    p = sm.params.cfg
    print(f"{sm.threads} LAMMPS runs at a time", file=log)
    df = study.table(p, sm.params.figures, workers=sm.threads)
    write_csv(df, sm.output.csv)        # its cost rows are measured wall times, the rest deterministic
    write_json(dict(figure="lammps", parameters=p, package="stokescradle", version=__version__, rows=len(df)),
               sm.output.json)
    maps = {name: pd.read_csv(path, keep_default_na=False) for name, path in zip(p["maps"], sm.input.maps)}
    y_names = {name: sm.params.figures[name]["y"]["name"] for name in p["maps"]}
    write_plot(plot_lammps.comparison(df, maps, y_names, p["line"], p["caption"]), sm.output.pdf)
    print(scores.lammps_summary(df).to_string(index=False), file=log)
