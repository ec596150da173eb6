"""Snakemake script: the sequential-binary and soft-sphere models against the exact one (CSV + PDF)."""
import pandas as pd

from stokescradle import compare, plotting, scores
from stokescradle.io import logged, write_csv, write_plot

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    p = sm.params.cfg
    cfgs = {name: sm.params.figures[name] for name in p["maps"]}
    df = compare.table(cfgs, dict(sm.params.solver), n_St=p["n_St"], n_y=p["n_y"], stiffness=p["stiffness"])
    write_csv(df, sm.output.csv)        # its cost rows are measured wall times, the rest deterministic
    maps = {name: pd.read_csv(path, keep_default_na=False) for name, path in zip(p["maps"], sm.input.maps)}
    write_plot(plotting.pairwise_models(df, maps, {n: cfgs[n]["y"]["name"] for n in cfgs}, p["caption"]),
               sm.output.pdf)
    print(scores.wrong_fraction(df).to_string(index=False), file=log)
    print(f"soft model's order in the stiffness: {scores.convergence_order(df):.3f}", file=log)
