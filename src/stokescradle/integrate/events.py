"""Events located on a step's interpolant, as scipy's solve_ivp locates them, made exact at edges.

An event is a compiled callable of the time and state, ``fun(evargs, k, t, y)``: event ``k`` at
(t, y) (y a 1-D array); along a step it is evaluated on the interpolant y(t0 + s h) (:mod:`.dense`).
``armed[k]`` is its crossing direction plus 2 (1: positive to negative, 3: negative to positive,
2: either, 0: off) plus 10 (i + 1) if the event is component i of the state less a constant: such
an event cannot change sign within a step when its value at the start exceeds |h| (|Q_i1| + ... +
|Q_i4|), the interpolant's largest possible excursion, and is then not sampled.
``events_for(fun)`` compiles, for one such function:

* ``start_signs``: the sign of each event just after a phase starts; an event that is zero there
  takes its sign from the direction of the flow (a pair that has just bounced off its contact
  gap), and fires at once if that is its crossing direction; where the flow cannot tell (a pair at
  rest on its contact gap) it is put on the side from which it fires, so that it fires as soon as
  the state moves that way;
* ``first_crossing``: every enabled event sampled at ``N_SAMPLES`` points of an accepted step, the
  first crossing bracketed and refined by Brent's method to ``XTOL`` of the step; a return to zero
  within one sampling interval after a zero start (a bounce of any height) is found by a
  geometric search towards it; an affine event whose component turns back between two samples
  of one sign (a gap that peaks just past its film edge and falls back, a graze) is tested at
  that turning point, found by Brent's method on the interpolant's derivative, so that a
  crossing and recrossing within one sampling interval is not missed;
* ``update_signs``: the signs at the end of an accepted step with no crossing.

``brackets_for(fun)`` compiles ``brackets``, for a stepper whose interpolant is not this module's
(a scipy solver's dense output, :mod:`stokescradle.scipy_stepper`): each armed event sampled at
states given at the sample points, and the first sampled interval across which it crosses; the
sampling of ``first_crossing`` in one compiled call (from Python, one call per step instead of
some thirty), the refinement left to the caller.

:func:`scratch` allocates the rows these need (the sign carried along the step and where it was
last nonzero, per event; a state on the interpolant and the two states beside the start, per
component), so that locating an event allocates nothing.
"""
import numpy as np

from ..jit import hot, inline, jit
from .dense import evaluate
from .roots import EPS, brentq_for

N_SAMPLES = 8
XTOL = 1e-14
LEFT, S_LEFT, Y, AHEAD, BEHIND = range(5)     # the rows of the scratch array


@jit
def scratch(n_events, m):
    return np.empty((5, max(n_events, m)))


@inline
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


@inline
def _direction(code):
    return code % 10 - 2


@inline
def noise(y, code, atol, rtol):
    """The resolution of an affine event's value, the integrator's error scale of its component
    (atol + rtol |y_i|, at least 4 ulp): a value within it has no sign, so that a state resting on
    an event (a pair at rest on its contact gap, moving less than the tolerance) does not cross it
    by the error of the solution; a real crossing goes on past it and is then located exactly.  0
    for other events."""
    i = code // 10 - 1
    return max(atol + rtol * abs(y[i]), 4.0 * EPS * abs(y[i])) if i >= 0 else 0.0


@inline
def sign_of(value, noise):
    return 0.0 if abs(value) <= noise else _sign(value)


@inline
def _excursion(h, Q, code):
    """The largest change of an affine event's component along the step (inf if not affine)."""
    i = code // 10 - 1
    if i < 0:
        return np.inf
    return abs(h) * (abs(Q[i, 0]) + abs(Q[i, 1]) + abs(Q[i, 2]) + abs(Q[i, 3]))


@inline
def crossed(left, right, direction):
    """Whether the signs ``left`` -> ``right`` are a crossing in ``direction``."""
    if direction > 0:
        return left < 0 and right > 0
    if direction < 0:
        return left > 0 and right < 0
    return left * right < 0


@inline
def _slope(args, s):
    """d y_i / ds on a step's interpolant (``args``: Q, i)."""
    Q, i = args
    return Q[i, 0] + s * (2.0 * Q[i, 1] + s * (3.0 * Q[i, 2] + s * 4.0 * Q[i, 3]))


_turn = brentq_for(_slope)


@hot
def _graze(Q, code, left, s_a, s_b):
    """The turning point in (s_a, s_b) of an affine event's component (value y_i - c, of sign
    ``left`` at both samples) where it comes closest to zero: a maximum if left < 0, a minimum if
    left > 0; -1 if it has none there (the component moves away from zero, or is not affine)."""
    i = code // 10 - 1
    if i < 0:
        return -1.0
    da, db = _slope((Q, i), s_a), _slope((Q, i), s_b)
    if (left < 0.0 and da > 0.0 and db < 0.0) or (left > 0.0 and da < 0.0 and db > 0.0):
        return _turn((Q, i), s_a, s_b, XTOL, 4.0 * EPS)
    return -1.0


def _locate_for(on_step):
    """The compiled ``locate(args, s_a, s_b, left)``: the crossing in (s_a, s_b] of the event
    ``on_step``, whose sign at s_a is ``left`` (the bracket shrunk towards s_a first if the sign
    there is not ``left``)."""
    brentq = brentq_for(on_step)

    @hot
    def locate(args, s_a, s_b, left):
        if _sign(on_step(args, s_a)) != left:
            s = s_b
            while True:
                s = s_a + 0.5 * (s - s_a)
                if s - s_a < 1e-15:
                    return s_a
                if _sign(on_step(args, s)) == left:
                    s_a = s
                    break
        return brentq(args, s_a, s_b, XTOL, 4.0 * EPS)

    return locate


def _start_for(fun):
    """The compiled ``start_signs(evargs, t, y, fy, armed, signs, W)`` of the event function
    ``fun`` (module docstring): the signs at a phase's start, the first event that fires there
    (-1: none)."""

    @hot
    def start_signs(evargs, t, y, fy, armed, signs, W):
        big, scale = 0.0, 0.0
        for i in range(y.size):
            big, scale = max(big, abs(fy[i])), max(scale, abs(y[i]))
        d = 1e-7 / (1.0 + big)
        for i in range(y.size):
            W[AHEAD, i], W[BEHIND, i] = y[i] + d * fy[i], y[i] - d * fy[i]
        scale += 1.0
        fire = -1
        for k in range(signs.size):
            if armed[k] == 0:
                continue
            v = fun(evargs, k, t, y)
            signs[k] = _sign(v)
            if abs(v) <= 1e-13 * scale:
                signs[k] = _sign(fun(evargs, k, t + d, W[AHEAD]) - fun(evargs, k, t - d, W[BEHIND]))
                d_k = _direction(armed[k])
                if signs[k] == 0.0:         # at rest on it: on the side from which it fires
                    signs[k] = -float(d_k)
                if fire < 0 and d_k != 0 and signs[k] == d_k:
                    fire = k
        return fire

    return start_signs


def events_for(fun):
    """(start_signs, first_crossing, update_signs) compiled for the event function ``fun``."""

    @inline
    def on_step(args, s):
        evargs, k, t0, y0, h, Q, y = args
        evaluate(y0, h, Q, s, y)
        return fun(evargs, k, t0 + s * h, y)

    locate = _locate_for(on_step)
    start_signs = _start_for(fun)

    @hot
    def _grazed(evargs, k, t0, y0, h, Q, code, left, s_a, s_b, W, atol, rtol):
        """The turning point of :func:`_graze` if the event has crossed there, else -1."""
        s_t = _graze(Q, code, left, s_a, s_b)
        if s_t < 0.0:
            return -1.0
        y = W[BEHIND]
        evaluate(y0, h, Q, s_t, y)
        mid = sign_of(fun(evargs, k, t0 + s_t * h, y), noise(y, code, atol, rtol))
        return s_t if crossed(left, mid, _direction(code)) else -1.0

    @hot
    def first_crossing(evargs, t0, y0, h, Q, armed, signs, W, atol, rtol):
        hit, s_hit = -1, np.inf
        left, s_left = W[LEFT], W[S_LEFT]
        quiet = True
        for k in range(signs.size):
            left[k], s_left[k] = signs[k], 0.0
            if armed[k] == 0 or abs(fun(evargs, k, t0, y0)) > _excursion(h, Q, armed[k]):
                s_left[k] = -1.0                   # off, or cannot change sign in this step
            else:
                quiet = False
        if quiet:
            return hit, s_hit
        y = W[Y]
        for j in range(1, N_SAMPLES + 1):
            if (j - 1) / N_SAMPLES >= s_hit:      # no earlier crossing can follow
                break
            s = j / N_SAMPLES
            evaluate(y0, h, Q, s, y)
            for k in range(signs.size):
                if s_left[k] < 0.0:
                    continue
                right = sign_of(fun(evargs, k, t0 + s * h, y), noise(y, armed[k], atol, rtol))
                s_end = s if crossed(left[k], right, _direction(armed[k])) else -1.0
                if s_end < 0.0 and right == left[k]:
                    s_end = _grazed(evargs, k, t0, y0, h, Q, armed[k], left[k], (j - 1) / N_SAMPLES, s, W,
                                    atol, rtol)
                if s_end >= 0.0:
                    s_root = locate((evargs, k, t0, y0, h, Q, W[AHEAD]), s_left[k], s_end, left[k])
                    if s_root < s_hit:
                        hit, s_hit = k, s_root
                    s_left[k] = -1.0               # this event has crossed: look no further
                elif right != 0.0:
                    left[k], s_left[k] = right, s
        return hit, s_hit

    @hot
    def update_signs(evargs, t, y, armed, signs, atol, rtol):
        """Signs at the end (t, y) of an accepted step with no crossing (a zero keeps the old sign)."""
        for k in range(signs.size):
            if armed[k] != 0:
                r = sign_of(fun(evargs, k, t, y), noise(y, armed[k], atol, rtol))
                if r != 0.0:
                    signs[k] = r

    return start_signs, first_crossing, update_signs


def brackets_for(fun):
    """``brackets`` (module docstring) compiled for the event function ``fun``."""

    @jit
    def brackets(evargs, t0, h, ss, ys, armed, signs, atol, rtol, out):
        """For each armed event k, sampled at the states ``ys[j]`` at t0 + ss[j] h (ss increasing in
        (0, 1]): its first crossing between samples, into out[0, k] (the last sample of nonzero
        sign before it, 0 for the start), out[1, k] (the sample past it; nan: no crossing) and
        out[2, k] (the sign at out[0, k])."""
        for k in range(signs.size):
            out[1, k] = np.nan
            if armed[k] == 0:
                continue
            left, s_left = signs[k], 0.0
            for j in range(ss.size):
                y = ys[j]
                right = sign_of(fun(evargs, k, t0 + ss[j] * h, y), noise(y, armed[k], atol, rtol))
                if crossed(left, right, _direction(armed[k])):
                    out[0, k], out[1, k], out[2, k] = s_left, ss[j], left
                    break
                if right != 0.0:
                    left, s_left = right, ss[j]

    return brackets
