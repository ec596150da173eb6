"""Snakemake script: compile the solver (and the paper's RK2) into numba's cache, once.

The default profile does not echo job blocks (nor the rule's message), so the script says itself,
on the console's stderr before its own goes to the log, why the run is quiet for a while."""
import sys

from stokescradle import runner
from stokescradle.io import logged, write_text
from stokescradle.params import Collision
from stokescradle.rk2 import simulate_rk2

ANNOUNCE = ("compile: numba compiles the solver into its cache (once per change of its sources; "
            "about 40 s on two cores)")

sm = snakemake  # noqa: F821  (injected by Snakemake)
print(ANNOUNCE, file=sys.stderr, flush=True)
with logged(sm.log[0]):
    runner.compile_machine()
    simulate_rk2(Collision(St=8.0, h_min=0.05), dt=0.01, T=1.0)
    write_text("compiled\n", sm.output[0])
