"""Argument kinds of the fuzz test: how a parameter is classified and which bad values it gets.

A parameter's kind is derived, in this order, from its name (``rng``, ``base``,
tolerances, ranges), its numpydoc ``Parameters`` type (``float > 0``, ``int >= 1``,
``bool``, ``{"a", "b"}``, ``(float, float)``, ``float in (0, 1]``, ``array_like``...),
its annotation and its default.  Each kind lists the canonical bad values of issue 11
(NaN, +-inf, 0, negative, 1e308, the smallest denormal, ``True``, a string, ``None``, a
complex number, empty and 2-D arrays, 10**12 sizes) and a hypothesis strategy for more;
``verdict(value)`` says whether the value *must* be refused (``"refuse"``) or may give
either a clean error or a finite, sensible result (``"either"``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np
from hypothesis import strategies as st

NAN, INF = float("nan"), float("inf")
DENORMAL = 5e-324
HUGE_INT = 10**12

_SCALAR_BAD = [NAN, INF, -INF, 0, 0.0, -1, -1.5, 1e308, -1e308, DENORMAL, True, False, "x",
               None, 1 + 1j, np.float64(NAN), np.array([]), np.ones((2, 2)), 10**12]


def _is_real_scalar(v) -> bool:
    return (isinstance(v, (int, float, np.integer, np.floating))
            and not isinstance(v, (bool, np.bool_)))


def _nonfinite(v) -> bool:
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        return False
    return a.size > 0 and not np.all(np.isfinite(a))


@dataclass(frozen=True)
class Kind:
    """How one parameter is fuzzed."""

    name: str                    # "real", "positive", "int", "flag", ...
    optional: bool = False       # None is a valid value
    low: float = -math.inf
    high: float = math.inf
    closed: tuple = (True, True)
    vector: bool = False         # arrays are valid (vectorised)
    choices: tuple = ()
    extra: tuple = field(default=())   # additional canonical values
    empty_ok: bool = False       # an empty array is a valid value ("no obstacles")
    accept: tuple = ()           # object kinds: values that are valid (e.g. executor=1)
    labels: bool = False         # arrays of any hashable labels (strings too) are valid
    cheap_low: float = -math.inf  # valid values in (low, cheap_low) are too slow to probe

    # ------------------------------------------------------------------ values
    def canonical(self) -> list:
        """The deterministic bad values of this kind."""
        n = self.name
        if n in ("real", "positive", "interval", "tol", "base"):
            vals = list(_SCALAR_BAD)
            if self.vector:
                vals += [np.array([0.5, NAN]), np.array([0.5, 1 + 1j]), np.array(["a", "b"])]
        elif n == "int":
            vals = [NAN, INF, 0, -1, 0.5, 1e308, True, "x", None, 1 + 1j, np.array([]),
                    np.ones((2, 2)), HUGE_INT, -(10**20), np.int64(2)]
        elif n == "flag":
            vals = [1, 0, NAN, "yes", None, 1 + 1j, np.array([True, False]), np.bool_(True)]
        elif n == "choice":
            vals = ["not-a-choice", 1, NAN, None, True, ""]
        elif n == "rng":
            vals = ["x", 1.5, -1, True, NAN, 1 + 1j, 10**12]
        elif n == "point":
            vals = [(NAN, 1.0), (INF, 0.0), (0.0,), (0.0, 1.0, 2.0), "x", None, 1.0,
                    (True, False), (1 + 1j, 2.0), (1e308, 1e308)]
        elif n == "pair":
            vals = [(NAN, 1.0), (1.0, 0.0), (0.5, 0.5), (0.0,), (0.0, 1.0, 2.0), "x", None,
                    1.0, (-INF, INF), (0.0, 1e308), (True, False), (1 + 1j, 2.0)]
        elif n == "array":
            vals = [np.array([]), np.full(300, NAN), np.r_[np.ones(299), NAN],
                    np.ones(300) + 0j, np.array(["a"] * 300), None, 1.0, np.ones(300),
                    np.full(300, 1e308), np.ones((300, 2)), np.zeros((3, 0)), "x",
                    np.arange(300) > 150,
                    # issue 22: integer, 1e300-scaled, denormal, length 1, length
                    # mismatch (299 against the others' 300), 3-D
                    np.arange(300), np.linspace(-1, 1, 300) * 1e300,
                    np.linspace(-1, 1, 300) * DENORMAL * 4, np.ones(1), np.linspace(0, 1, 299),
                    np.ones((300, 2, 2))]
        elif n == "counts":
            vals = [np.array([]), np.array([1e308, 1e308]), np.array([DENORMAL, DENORMAL]),
                    np.array([1.0, -1.0]), np.array([1.0, NAN]), np.array([1.0, INF]),
                    np.array([0.0, 0.0]), np.array([1.5, 2.5]), np.array([1 + 1j, 1.0]),
                    None, "x", 3.0]
        elif n == "object":
            vals = ["x", 1, NAN, None]
        elif n == "text":
            vals = [1, NAN, None, True, ""]
        elif n == "record":  # a result record stores what its producer computed
            vals = [NAN, None, "x"]
        else:  # pragma: no cover - a kind without values is a table error
            raise AssertionError(f"kind {n!r} has no canonical values")
        return vals + list(self.extra)

    def strategy(self) -> st.SearchStrategy:
        """More values from hypothesis (floats incl. NaN/inf/denormals, big ints, ...)."""
        floats = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True)
        ints = st.integers(min_value=-(2**70), max_value=2**70)
        if self.name == "int":
            return ints | floats
        if self.name == "flag":
            return ints | floats | st.text(max_size=3)
        if self.name in ("choice", "text"):
            return st.text(max_size=5) | ints
        if self.name == "rng":
            return floats | st.integers(max_value=-1) | st.booleans()
        if self.name in ("pair", "point"):
            return st.tuples(floats, floats) | st.tuples(floats)
        if self.name in ("array", "counts"):
            return st.lists(floats, min_size=0, max_size=40).map(np.array)
        if self.name == "object":
            return st.sampled_from(["x", 1, 2.5])
        if self.name == "record":
            return st.sampled_from([None, -1.0])
        return floats | ints | st.complex_numbers(max_magnitude=1e3)

    # ----------------------------------------------------------------- verdicts
    def verdict(self, v) -> str:
        """``"valid"`` (skip), ``"refuse"`` (must be a clean error) or ``"either"``."""
        n = self.name
        if n == "record":
            return "either"
        if v is None:
            return "valid" if self.optional else "refuse"
        if isinstance(v, str) and n not in ("choice", "text", "object"):
            return "refuse"
        if n in ("real", "positive", "interval", "tol", "base"):
            return self._scalar_verdict(v)
        if n == "int":
            if (isinstance(v, (float, np.floating)) and math.isfinite(v)
                    and float(v).is_integer() and abs(v) <= 2.0**53):
                v = int(v)   # a count given as an integral float (issue 21): 1e5 is 100000
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
                return "refuse"
            return "refuse" if v < self.low else "either"
        if n == "flag":
            return "valid" if isinstance(v, (bool, np.bool_)) else "refuse"
        if n == "choice":
            return "valid" if v in self.choices else "refuse"
        if n == "text":
            return "refuse" if not isinstance(v, str) or v == "" else "either"
        if n == "rng":
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
                return "refuse"
            return "refuse" if v < 0 else "valid"
        if n == "pair":
            return self._pair_verdict(v)
        if n == "point":
            if not isinstance(v, (tuple, list)) or len(v) != 2:
                return "refuse"
            ok = all(_is_real_scalar(t) and math.isfinite(float(t)) for t in v)
            return "either" if ok else "refuse"
        if n == "array":
            return self._array_verdict(v)
        if n == "counts":
            return self._counts_verdict(v)
        if any(type(v) is type(a) and v == a for a in self.accept):
            return "valid"
        return "refuse"  # object kinds: none of the values is an object of the right type

    def _scalar_verdict(self, v) -> str:
        if isinstance(v, (bool, np.bool_, complex, np.complexfloating)):
            return "refuse"
        if isinstance(v, np.ndarray) and v.ndim > 0:
            if not self.vector:
                return "refuse"
            if v.dtype.kind not in "iuf" or _nonfinite(v):
                return "refuse"
            return "either"
        if not _is_real_scalar(v) or not math.isfinite(float(v)):
            return "refuse"
        x = float(v)
        if self.low < x < self.cheap_low:
            return "valid"  # a valid but expensive setting (the coupled loop's small sigma)
        lo_ok = x >= self.low if self.closed[0] else x > self.low
        hi_ok = x <= self.high if self.closed[1] else x < self.high
        return "either" if lo_ok and hi_ok else "refuse"

    def _pair_verdict(self, v) -> str:
        if not isinstance(v, (tuple, list)) or len(v) != 2:
            return "refuse"
        if not all(_is_real_scalar(t) and math.isfinite(float(t)) for t in v):
            return "refuse"
        return "either" if float(v[0]) < float(v[1]) else "refuse"

    def _array_verdict(self, v) -> str:
        a = np.asarray(v)
        if a.size == 0:
            return "either" if self.empty_ok else "refuse"
        if self.labels and a.dtype.kind == "U":
            return "either"
        if a.dtype.kind not in "iufb" or (a.dtype.kind == "f" and _nonfinite(a)):
            return "refuse"
        return "either"

    def _counts_verdict(self, v) -> str:
        a = np.asarray(v)
        if a.dtype.kind not in "iuf" or a.size == 0 or _nonfinite(a) or np.any(a < 0):
            return "refuse"
        return "either"


# ---------------------------------------------------------------- classification
TOLERANCES = {"xatol", "xtol", "tol", "atol", "rtol", "ftol"}
ARRAYS = {"x", "y", "z", "series", "chunk", "a", "digits", "C", "C0", "boxes", "discs",
          "start", "y_motor", "samples", "data", "source", "target", "cov"}
COUNTS = {"counts", "joint"}
_INTERVAL = re.compile(r"in\s*([\[(])\s*([-+\d.e]+)\s*,\s*([-+\d.e]+|inf)\s*([\])])")
_BOUND = re.compile(r"(>=|>|<=|<)\s*(-?[\d.]+(?:e-?\d+)?)")
_WORD = re.compile(r"\b(int|float|bool|str|array_like|ndarray|callable)\b")


#: the family conventions (ARCHITECTURE.md: the same keyword for the same meaning), used
#: when a docstring defers to a sibling ("as for simulate_map") or says nothing
BY_NAME = {
    "c": Kind("real", vector=True), "c0": Kind("real"), "L": Kind("real", vector=True),
    "sigma": Kind("interval", low=0.0, vector=True),
    "n_steps": Kind("int", low=1), "n_chains": Kind("int", low=1, optional=True),
    "n": Kind("int", low=2, optional=True), "nodes": Kind("int", low=9, optional=True),
    "cells": Kind("int", low=1), "decimate": Kind("int", low=1, optional=True),
    "restart_every": Kind("int", low=1, optional=True), "burn_in": Kind("int", low=0),
    "restart_scale": Kind("positive", low=0.0, closed=(False, True), optional=True),
    "x0": Kind("real", vector=True, optional=True),
    "heading": Kind("real", vector=True, optional=True),
    "params": Kind("object", optional=True), "axis": Kind("int", optional=True),
    "dt": Kind("positive", low=0.0, closed=(False, True)),
    "eps": Kind("positive", low=0.0, closed=(False, True)),
    "estimator": Kind("choice", choices=("binned", "gaussian", "ksg")),
}


def _bounds(text: str):
    """(low, high, closed) from ``in [a, b)``, ``> 0``, ``>= 1``, ``positive`` ..."""
    m = _INTERVAL.search(text)
    if m:
        return (float(m.group(2)), float(m.group(3)),
                (m.group(1) == "[", m.group(4) == "]"))
    low, high, closed = -math.inf, math.inf, [True, True]
    for op, num in _BOUND.findall(text):
        if op in (">", ">="):
            low, closed[0] = float(num), op == ">="
        else:
            high, closed[1] = float(num), op == "<="
    if low == -math.inf and re.search(r"\bpositive\b", text):
        low, closed[0] = 0.0, False
    return low, high, tuple(closed)


def classify(pname: str, doc_type: str, doc_desc: str, annotation: str, default,
             has_default: bool) -> Kind | None:
    """The kind of one parameter, or None if it cannot be classified."""
    t = f"{doc_type} {annotation}".strip()
    tl = t.lower()
    optional = (has_default and default is None) or "optional" in tl or "none" in tl
    first = re.split(r"(?<=[.;])\s", doc_desc, maxsplit=1)[0]
    text = " ".join([doc_type, *re.findall(r"``((?:>=|>|<=|<|in )[^`]*)``", first)])
    if pname == "rng":
        return Kind("rng", optional=True)
    if pname == "base":
        return Kind("base", low=0.0, closed=(False, True))
    if pname in TOLERANCES:
        return Kind("tol", low=0.0, closed=(False, True), optional=optional)
    if pname in COUNTS:
        return Kind("counts", optional=optional)
    if tl.startswith("{"):
        choices = tuple(re.findall(r"[\"']([^\"']+)[\"']", doc_type))
        return Kind("choice", choices=choices, optional=optional)
    if pname in ("start", "point", "xy") and (re.match(r"\(float, float\)", tl)
                                              or "tuple[float, float]" in tl):
        return Kind("point", optional=optional)
    if (pname == "range" or pname.endswith(("_range", "_bounds"))
            or re.match(r"\(float, float\)", tl) or "tuple[float, float]" in tl):
        return Kind("pair", optional=optional)
    words = set(_WORD.findall(tl))
    if not words and pname in BY_NAME:
        return BY_NAME[pname]
    if not words and isinstance(default, bool):
        words = {"bool"}
    elif not words and isinstance(default, int):
        words = {"int"}
    elif not words and isinstance(default, float):
        words = {"float"}
    if ((pname in ARRAYS and "float" not in words) or ("array_like" in words
                                                       and "float" not in words)
            or "ndarray" in words):
        return Kind("array", optional=optional)
    if words == {"bool"}:
        return Kind("flag", optional=optional)
    if "int" in words and "float" not in words:
        low, _, closed = _bounds(text)
        low = low if closed[0] else low + 1
        return Kind("int", low=low if low > -math.inf else -math.inf, optional=optional)
    if "float" in words:
        low, high, closed = _bounds(text)
        conv = BY_NAME.get(pname)
        if (low, high) == (-math.inf, math.inf) and conv is not None and conv.name in (
                "positive", "interval"):
            low, high, closed = conv.low, conv.high, conv.closed
        name = "positive" if (low == 0 and not closed[0] and high == math.inf) else (
            "interval" if (low, high) != (-math.inf, math.inf) else "real")
        return Kind(name, low=low, high=high, closed=closed, optional=optional,
                    vector="array_like" in words or "sequence" in tl)
    if "str" in words:
        return Kind("text", optional=optional)
    if "callable" in words or re.search(r"\b(arena|robotparams|executor|path|mapping|"
                                        r"estimator|streamingbinnedmi)\b", tl):
        return Kind("object", optional=optional)
    return None
