"""Checks of arguments at the package's boundary; each error names the parameter, its value and
its allowed range (ValueError), or says that it has the wrong type (TypeError)."""
from __future__ import annotations

import math

import numpy as np


def check(name: str, value, ok: bool, allowed: str):
    if not ok:
        raise ValueError(f"{name} = {value!r} is out of range: {name} must be {allowed}")


def number(name, value) -> float:
    """``value`` as a float; booleans and non-numbers are refused by name."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} = {value!r} is not a number")
    return float(value)


def finite(name, value) -> float:
    value = number(name, value)
    check(name, value, math.isfinite(value), "finite")
    return value


def positive(name, value, allow_inf=False) -> float:
    value = number(name, value)
    check(name, value, value > 0 and (allow_inf or math.isfinite(value)),
          "> 0" + ("" if allow_inf else " and finite"))
    return value


def count(name, value, lo=1, hi=None) -> int:
    """A whole number >= ``lo`` (and <= ``hi`` if given; an integral float is accepted); one range
    message for every value out of range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer, float, np.floating)) \
            or not math.isfinite(float(value)) or not float(value).is_integer():
        raise TypeError(f"{name} = {value!r} is not a whole number")
    check(name, value, lo <= value and (hi is None or value <= hi), f">= {lo}" if hi is None else f"in [{lo}, {hi}]")
    return int(value)


def flag(name, value) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} = {value!r} is not a boolean (True or False)")
    return bool(value)


def choice(name, value, allowed):
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name} = {value!r} is out of range: {name} must be one of "
                         + ", ".join(repr(a) for a in allowed))
    return value


def entries(name, arr, ok, allowed):
    """Every entry of ``arr`` satisfies ``ok`` (a boolean array), else the first that does not is named."""
    bad = np.flatnonzero(~np.asarray(ok))
    if bad.size:
        check(f"{name}[{bad[0]}]", float(arr[bad[0]]), False, allowed)


def finite_vector(name, value) -> np.ndarray:
    """``value`` as a non-empty 1-D float array of finite numbers."""
    arr = np.asarray(value)
    if arr.ndim != 1 or arr.size == 0 or arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} = {value!r} is not a non-empty 1-D array of numbers")
    arr = arr.astype(float)
    entries(name, arr, np.isfinite(arr), "finite")
    return arr
