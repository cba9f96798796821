"""Argument validation shared by the whole package: the one set of argument checks.

Every public function validates its inputs at the boundary with these helpers, so that
bad input raises a ``ValueError`` that names the argument and the offending value
(``ValueError: sigma must be > 0, got -0.1``) instead of producing a NaN or a hang.

* numbers: :func:`check_finite` (finite real scalar; ``bool``, complex, strings and
  ``None`` are refused), :func:`check_positive`, :func:`check_range`,
  :func:`check_tolerance` (finite and > 0), :func:`check_int` (not bool);
* arrays: :func:`as_finite_array` (real, finite, optionally of a given ``ndim`` and
  minimum size; complex and boolean arrays are refused, never silently cast);
* flags, choices and ranges: :func:`check_flag` (a real ``bool``), :func:`check_choice`,
  :func:`check_pair` (an increasing pair of finite numbers);
* work size: :func:`check_memory` refuses, before anything is allocated, a call whose
  arrays would not fit in the memory available (:func:`available_memory`, which honours
  ``RLIMIT_AS``), naming the estimated size and the streaming alternative;
  :class:`WorkTooLargeError` is both a ``ValueError`` and a ``MemoryError``.
"""

from __future__ import annotations

import math
import numbers
import os
import warnings

import numpy as np

from .exceptions import WorkTooLargeError

__all__ = [
    "WorkTooLargeError",
    "as_finite_array",
    "available_memory",
    "check_choice",
    "check_flag",
    "check_memory",
    "check_pair",
    "check_tolerance",
    "check_finite",
    "check_int",
    "check_positive",
    "check_range",
    "renamed_argument",
    "warn_sigma_swapped",
]


def _show(value) -> str:
    arr = np.asarray(value) if not isinstance(value, str) else None
    if arr is not None and arr.ndim > 0 and arr.size > 6:
        return f"array of shape {arr.shape}"
    return repr(value)


def as_finite_array(name: str, value, *, dtype=float, ndim=None, min_size: int = 0,
                    allow_bool: bool = False) -> np.ndarray:
    """Return ``value`` as a real, finite array of ``dtype``, or raise ValueError.

    Complex input is refused (never truncated to its real part), booleans unless
    ``allow_bool``; ``ndim`` (an int or a tuple of allowed ranks) and ``min_size``
    (fewest elements) check the shape.
    """
    if isinstance(value, (str, bytes)) or value is None:
        raise ValueError(f"{name} must be numeric, got {value!r}")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {_show(value)}") from None
    kind = raw.dtype.kind
    if kind == "c" or (kind == "O" and any(isinstance(v, complex) for v in raw.flat)):
        raise ValueError(f"{name} must be real, got complex values {_show(value)}")
    if kind == "b" and not allow_bool:
        raise ValueError(f"{name} must be numeric, got booleans {_show(value)}")
    if kind in "USVMm":
        raise ValueError(f"{name} must be numeric, got {_show(value)} (dtype {raw.dtype})")
    try:
        arr = raw.astype(dtype, copy=False) if kind != "O" else np.asarray(value, dtype=dtype)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{name} must be numeric, got {_show(value)}") from None
    if ndim is not None and arr.ndim not in ((ndim,) if isinstance(ndim, int) else ndim):
        raise ValueError(f"{name} must have {ndim} dimension(s), got shape {arr.shape}")
    if arr.size < min_size:
        raise ValueError(f"{name} must have at least {min_size} element(s), "
                         f"got shape {arr.shape}")
    if arr.dtype.kind in "fc" and not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        where = f" in {_show(value)}" if arr.ndim else ""
        raise ValueError(f"{name} must be finite, got {bad}{where}")
    return arr


def check_finite(name: str, value) -> float:
    """Validate a finite real scalar and return it as ``float``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(
            value, (numbers.Real, np.ndarray, np.generic)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    arr = np.asarray(value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a scalar, got {_show(value)}")
    if arr.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    try:
        x = float(arr)
    except OverflowError:  # an int beyond float range
        raise ValueError(f"{name} must be finite, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return x


def check_positive(name: str, value, *, allow_zero: bool = False, minimum=None,
                   maximum=None) -> float:
    """Validate a finite scalar ``> 0`` (or ``>= 0`` with ``allow_zero``), optionally
    within the sensible range ``[minimum, maximum]`` (physical or numerical limits)."""
    x = check_finite(name, value)
    if allow_zero and x < 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    if not allow_zero and x <= 0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    if minimum is not None and x < minimum:
        raise ValueError(f"{name} must be >= {minimum:g} (sensible range "
                         f"[{minimum:g}, {maximum if maximum is not None else math.inf:g}]), "
                         f"got {value!r}")
    if maximum is not None and x > maximum:
        raise ValueError(f"{name} must be <= {maximum:g} (sensible range), got {value!r}")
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


#: largest integral float accepted as a count: beyond 2**53 floats skip integers
_EXACT_FLOAT_INT = 2.0**53


def check_int(name: str, value, *, minimum: int | None = None,
              maximum: int | None = None, integral_float: bool = True) -> int:
    """Validate an integer (not bool) in ``[minimum, maximum]``.

    A count given as an integral float (``n_steps=1e5``, ``bins=30.0``, numpy floats too) is
    accepted as the integer it equals, up to ``2**53`` (beyond it a float is no exact
    integer); ``2.5``, ``nan`` and ``inf`` are refused with the argument's name.
    ``integral_float=False`` refuses every float (labels such as a wheel number)."""
    if (integral_float and isinstance(value, (float, np.floating))
            and math.isfinite(value) and float(value).is_integer()
            and abs(value) <= _EXACT_FLOAT_INT):
        value = int(value)
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral,
                                                                     np.integer)):
        hint = ""
        if isinstance(value, (float, np.floating)) and math.isfinite(value) and \
                float(value).is_integer():
            hint = " (an integral float is accepted only up to 2**53)"
        raise ValueError(f"{name} must be an integer, got {value!r}{hint}")
    n = int(value)
    if minimum is not None and n < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {value!r}")
    if maximum is not None and n > maximum:
        raise ValueError(f"{name} must be <= {maximum}, got {value!r}")
    return n


def check_tolerance(name: str, value) -> float:
    """Validate a tolerance (``xatol``, ``xtol``, ``tol``, ...): finite and ``> 0``."""
    return check_positive(name, value)


def check_flag(name: str, value) -> bool:
    """Validate a flag: a real ``bool`` (``numpy.bool_`` too), not 0/1, a string or None."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def check_choice(name: str, value, choices) -> str:
    """Validate one of ``choices`` (strings compared exactly)."""
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {sorted(choices)}, got {value!r}")
    return value


def check_pair(name: str, value, *, low=-math.inf, high=math.inf) -> tuple[float, float]:
    """Validate a range: a pair ``(a, b)`` of finite reals with ``low <= a < b <= high``."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise ValueError(f"{name} must be a pair (low, high), got {_show(value)}")
    a = check_finite(f"{name}[0]", value[0])
    b = check_finite(f"{name}[1]", value[1])
    if not a < b:
        raise ValueError(f"{name} must be increasing (low < high), got {value!r}")
    if a < low or b > high:
        raise ValueError(f"{name} must lie within [{low}, {high}], got {value!r}")
    return a, b


def available_memory() -> int:
    """Bytes this process may still allocate: ``MemAvailable`` capped by ``RLIMIT_AS``."""
    avail = None
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    avail = int(line.split()[1]) * 1024
                    break
    except OSError:
        pass
    if avail is None:
        try:
            avail = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
        except (AttributeError, ValueError, OSError):
            avail = 2**34  # unknown platform: assume 16 GiB
    try:
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
        if soft != resource.RLIM_INFINITY:
            with open("/proc/self/statm") as fh:
                used = int(fh.read().split()[0]) * resource.getpagesize()
            avail = min(avail, max(soft - used, 0))
    except (ImportError, OSError, ValueError):
        pass
    return avail


def _bytes(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if n < 1024 or unit == "PiB":
            return f"{n:.3g} {unit}"
        n /= 1024
    return f"{n:.3g} EiB"  # pragma: no cover


def check_memory(what: str, n_bytes: float, *, alternative: str,
                 fraction: float = 0.8) -> None:
    """Refuse up front work whose arrays need more than ``fraction`` of the free memory.

    ``what`` names the arguments that set the size (``"n_steps * n_chains"``),
    ``alternative`` the streaming route (``"stream_map"``, ...).  Raises
    :class:`WorkTooLargeError` (a ValueError and a MemoryError).
    """
    n_bytes = float(n_bytes)
    limit = fraction * available_memory()
    if n_bytes > limit:
        raise WorkTooLargeError(
            f"{what} would materialise about {_bytes(n_bytes)}, more than the "
            f"{_bytes(limit)} available; use {alternative} instead")


def _same(a, b) -> bool:
    try:
        return a is b or bool(a == b)
    except (TypeError, ValueError):   # arrays and the like: not the default
        return False


def renamed_argument(new: str, value, old: str, old_value, default, *, since="0.4",
                     stacklevel: int = 3):
    """The value of an argument renamed from ``old`` to ``new`` (one name per concept).

    ``old_value`` is what the caller passed under the old name (``None``: not passed).  It
    is taken with a ``DeprecationWarning``; passing both names is a ``ValueError``."""
    if old_value is None:
        return value
    if not _same(value, default):
        raise ValueError(f"{old} is the old name of {new}: pass {new} only, got both "
                         f"({new}={value!r}, {old}={old_value!r})")
    warnings.warn(f"{old} is renamed {new} (since {since}); pass {new}={old_value!r}",
                  DeprecationWarning, stacklevel=stacklevel)
    return old_value


def warn_sigma_swapped(sigma, c=None, *, stacklevel: int = 3) -> None:
    """Warn (``UserWarning``) where a noise ``sigma`` exceeds 1, the range of tanh.

    The map's signal ``tanh(c x)`` lies in (-1, 1); a noise larger than that is legal but
    rare, and the likely cause is a call with c and sigma swapped (``f(0.06, 1.07)`` for
    ``f(1.07, 0.06)``).  ``sigma`` may be an array (one warning for all)."""
    def real(v):
        a = np.asarray(v)
        if a.dtype.kind not in "iuf":   # complex, text, objects, bools: refused elsewhere
            raise TypeError
        return a.astype(float)

    try:
        s = real(sigma)
        s = s[np.isfinite(s)]
        if not (s.size and np.max(s) > 1.0):
            return
        big = float(np.max(s))
        cc = None if c is None else np.abs(real(c))
        tail = (" and |c| < 1" if cc is not None and cc.size and np.all(np.isfinite(cc))
                and np.max(cc) < 1.0 else "")
    except (TypeError, ValueError, OverflowError):
        return  # not real numbers: the argument checks refuse them
    warnings.warn(f"sigma = {big:g} exceeds 1, the range of tanh{tail}: were c and "
                  f"sigma swapped? (the order is c, sigma)", UserWarning,
                  stacklevel=stacklevel)
