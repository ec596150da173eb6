"""Snakemake script: compile the solver (and the paper's RK2) into numba's cache, once."""
from stokescradle import runner
from stokescradle.io import logged, write_text
from stokescradle.params import Collision
from stokescradle.rk2 import simulate_rk2

sm = snakemake  # noqa: F821  (injected by Snakemake)
with logged(sm.log[0]):
    runner.compile_machine()
    simulate_rk2(Collision(St=8.0, h_min=0.05), dt=0.01, T=1.0)
    write_text("compiled\n", sm.output[0])
