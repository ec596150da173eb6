"""Snakemake script: compile the solver (and the paper's RK2) into numba's cache, once."""
import sys

from stokescradle import outcome
from stokescradle.params import Collision
from stokescradle.rk2 import simulate_rk2

sm = snakemake  # noqa: F821  (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    outcome.compile_machine()
    simulate_rk2(Collision(St=8.0, h_min=0.05), dt=0.01, T=1.0)
    with open(sm.output[0], "w") as fh:
        fh.write("compiled\n")
