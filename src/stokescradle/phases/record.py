"""Logs of the compiled machine, preallocated by the caller: sampled states (rows t, h_0..h_{n-1},
v_0..v_{n-1}: :data:`stokescradle.layout.STATE`) and rows of three numbers (events: t, pair, kind;
phases: t, kind, model).  A full log keeps its first rows and counts the rest (``n`` may exceed
its length), so that the caller can tell and ask again with a larger one; writing never
allocates, which keeps the compiled code small."""
from ..jit import hot

SAMPLE_DT = 0.02        # time between the states recorded within an exact phase (for plots)
MAX_SAMPLES = 2000      # at most this many of them per phase


@hot
def put_state(tr, n, t, h, v):
    if n < tr.shape[0]:
        m = h.size
        tr[n, 0] = t
        for p in range(m):
            tr[n, 1 + p], tr[n, 1 + m + p] = h[p], v[p]
    return n + 1


@hot
def put_row(log, n, a, b, c):
    if n < log.shape[0]:
        log[n, 0], log[n, 1], log[n, 2] = a, b, c
    return n + 1
