"""Snakemake script: a wet granular gas in LAMMPS under the plugin and the stock law (CSV + PDF)."""
from stokescradle import __version__, plot_lammps
from stokescradle.io import logged, write_csv, write_json, write_plot
from stokescradle.lammps import gas

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    p = sm.params.cfg
    df = gas.table(p)
    write_csv(df, sm.output.csv)        # its ns_per_particle_step column is measured, the rest deterministic
    write_json(dict(figure="lammps_gas", parameters=p, package="stokescradle", version=__version__, rows=len(df)),
               sm.output.json)
    write_plot(plot_lammps.gas(df, gas.Gas(**p["gas"]).N, p["caption"]), sm.output.pdf)
    print(df[df["panel"] == "run"].dropna(axis=1, how="all").to_string(index=False), file=log)
