"""Argument validation shared by the whole package.

Every public function validates its inputs at the boundary with these helpers, so that
bad input raises a ``ValueError`` that names the argument and the offending value
(``ValueError: sigma must be > 0, got -0.1``) instead of producing a NaN or a hang.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = [
    "as_finite_array",
    "check_finite",
    "check_int",
    "check_positive",
    "check_range",
    "check_base",
    "to_base",
]


def _show(value) -> str:
    arr = np.asarray(value) if not isinstance(value, str) else None
    if arr is not None and arr.ndim > 0 and arr.size > 6:
        return f"array of shape {arr.shape}"
    return repr(value)


def as_finite_array(name: str, value, *, dtype=float) -> np.ndarray:
    """Return ``value`` as a float array, raising ValueError if it is not finite/numeric."""
    if isinstance(value, (str, bytes)) or value is None:
        raise ValueError(f"{name} must be numeric, got {value!r}")
    try:
        arr = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {_show(value)}") from None
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise ValueError(f"{name} must be finite, got {_show(value)} (contains {bad})")
    return arr


def check_finite(name: str, value) -> float:
    """Validate a finite real scalar and return it as ``float``."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.ndarray, np.generic)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    arr = np.asarray(value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got {_show(value)}")
    x = float(arr)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def check_positive(name: str, value, *, allow_zero: bool = False) -> float:
    """Validate a finite scalar ``> 0`` (or ``>= 0`` with ``allow_zero``)."""
    x = check_finite(name, value)
    if allow_zero and x < 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    if not allow_zero and x <= 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return x


def check_range(name: str, value, low=-math.inf, high=math.inf, *, closed=(True, True)) -> float:
    """Validate a finite scalar in the interval ``[low, high]`` (``closed`` sets the ends)."""
    x = check_finite(name, value)
    lo_ok = x >= low if closed[0] else x > low
    hi_ok = x <= high if closed[1] else x < high
    if not (lo_ok and hi_ok):
        lb = "[" if closed[0] else "("
        rb = "]" if closed[1] else ")"
        raise ValueError(f"{name} must be in {lb}{low}, {high}{rb}, got {value!r}")
    return x


def check_int(name: str, value, *, minimum: int | None = None) -> int:
    """Validate an integer (not bool) ``>= minimum``."""
    if isinstance(value, bool) or not isinstance(value, (numbers.Integral, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    n = int(value)
    if minimum is not None and n < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {value!r}")
    return n


def check_base(base) -> float:
    """Validate a logarithm base (``2`` for bits, ``math.e`` for nats, ...)."""
    b = check_finite("base", base)
    if b <= 0 or b == 1:
        raise ValueError(f"base must be > 0 and != 1, got {base!r}")
    return b


def to_base(value_bits, base=2):
    """Convert an information value in bits to logarithm base ``base``."""
    b = check_base(base)
    if b == 2:
        return value_bits
    return value_bits * (math.log(2) / math.log(b))
