"""Snakemake script: the documentation's generated blocks (:mod:`stokescradle.docblocks`) against
the build. Mode "check" fails naming every stale block; mode "update" rewrites them in place."""
import pandas as pd

from stokescradle.docblocks import blocks, fill, stale
from stokescradle.io import logged, write_text

sm = snakemake  # noqa: F821
with logged(sm.log[0]) as log:
    curve, *maps = (pd.read_csv(p) for p in sm.input.capillary)
    generated = blocks(pd.read_csv(sm.input.check), pd.read_csv(sm.input.scan), pd.read_csv(sm.input.models),
                       pd.read_csv(sm.input.lammps), (curve, {"fig08": maps[0], "fig14": maps[1]}))
    found = []
    for path in sm.input.docs:
        with open(path) as fh:
            text = fh.read()
        if sm.params.mode == "update":
            if fill(text, generated) != text:
                write_text(fill(text, generated), path)
                print(f"updated {path}", file=log)
        else:
            found += [f"{path}: {name}" for name in stale(text, generated)]
    if found:
        raise RuntimeError("documentation out of date with the build (run `snakemake update_docs`): "
                           + ", ".join(found))
    write_text(f"{len(sm.input.docs)} files, {len(generated)} generated blocks: up to date\n", sm.output[0])
