"""Snakemake script: one capillary figure's table, its JSON sidecar (parameters, the map figure's
own, and the caption with the build's numbers) and its PDF (stokescradle.capillary,
stokescradle.plot_capillary)."""
from stokescradle import __version__, capillary, plot_capillary
from stokescradle.io import logged, write_csv, write_json, write_plot

sm = snakemake  # noqa: F821  (injected by Snakemake)
with logged(sm.log[0]) as log:
    name, cfg, figures, solver = sm.params.study, dict(sm.params.cfg), dict(sm.params.figures), dict(sm.params.solver)
    df = capillary.table(name, cfg, figures, solver)
    y = capillary.y_name(name, cfg, figures)
    text = capillary.caption(name, df, cfg, y)
    write_csv(df, sm.output.csv)
    write_json(dict(figure=f"capillary_{name}", parameters=cfg, map=figures.get(cfg.get("figure")), solver=solver,
                    caption=text, package="stokescradle", version=__version__, rows=len(df)), sm.output.json)
    write_plot(plot_capillary.draw(name, df, cfg, y, text), sm.output.pdf)
    print(text, file=log)
