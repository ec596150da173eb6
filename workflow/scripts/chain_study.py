"""Snakemake script: one chain study's table, its JSON sidecar and its figure (stokescradle.chains,
stokescradle.plot_chains)."""
from stokescradle import __version__, chains, plot_chains
from stokescradle.io import logged, write_csv, write_json, write_plot

sm = snakemake  # noqa: F821  (injected by Snakemake)
with logged(sm.log[0]) as log:
    cfg, solver = dict(sm.params.cfg), dict(sm.params.solver)
    df = chains.table(sm.params.study, cfg, solver)
    write_csv(df, sm.output.csv)
    write_json(dict(figure=sm.params.study, parameters=cfg, solver=solver, package="stokescradle",
                    version=__version__, rows=len(df)), sm.output.json)
    write_plot(plot_chains.draw(sm.params.study, df, cfg, cfg["caption"]), sm.output.pdf)
    print(df["reason" if "reason" in df else "outcome"].value_counts().to_string(), file=log)
