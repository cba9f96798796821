"""One result type for the exact numerics: a value with its grid-refinement error and unit.

Every exact route, one-channel (:func:`~predinfo_theory.exact_mutual_information`,
:func:`~predinfo_theory.exact_entropy`, :func:`~predinfo_theory.mixing_time`, ...) and
two-channel (:func:`~predinfo_theory.loop_mutual_information`, ...), returns

* an :class:`ExactValue` for scalar input: a ``float`` subclass, so ``float(r)``, ``r + 1``,
  ``r < 2``, ``f"{r:.3f}"``, ``json.dumps(r)`` and numpy arithmetic work as on the bare float
  the one-channel routes returned up to 0.3; it also carries ``value`` (the bare float),
  ``error``, ``nodes`` and ``unit``;
* an :class:`ExactArray` for array input: an ``ndarray`` subclass shaped like the broadcast
  inputs, with ``error`` and ``nodes`` arrays of that shape and ``unit``; indexing one element
  gives its :class:`ExactValue`, any arithmetic a plain ``ndarray`` (a derived quantity has
  no grid error of its own).

Both are :class:`ExactResult`.  Why a float (ndarray) subclass and not a record: old code
does arithmetic with the results, and a record (the 0.3 ``LoopValue`` dataclass) made every
such use ``r.value``; the subclass keeps both spellings working (issue 20 §3, issue 21 §1).

The error may be computed lazily: a route passes a zero-argument callable, evaluated (once)
the first time ``error`` is read, so that a refinement solve costs nothing unless asked
for.

:func:`broadcast` is the one loop that takes a scalar route over broadcast array inputs.

May import: numpy, :mod:`predinfo_theory._validation`, :mod:`predinfo_theory._progress`.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .._progress import progress_bar
from .._validation import as_finite_array, check_flag

__all__ = ["ExactResult", "ExactValue", "ExactArray", "broadcast"]


class ExactResult:
    """Common base of :class:`ExactValue` (scalar) and :class:`ExactArray` (array)."""

    __slots__ = ()
    #: the constructor's arguments, in order (a record's fields)
    _fields = ("value", "error", "nodes", "unit")


def _check_unit(unit) -> str:
    if not isinstance(unit, str) or not unit:
        raise ValueError(f"unit must be a non-empty string, got {unit!r}")
    return unit


class ExactValue(ExactResult, float):
    """An exact scalar: a ``float`` carrying its grid-refinement error, grid size and unit.

    Parameters
    ----------
    value : float
        The quantity (in ``unit``).
    error : float or callable, default nan
        ``|value - value on the refined grid|`` (same unit), an estimate of the
        discretisation error; ``nan`` where it was not computed.  A zero-argument callable
        is evaluated the first time ``error`` is read.
    nodes : int, default 0
        Nodes (per axis) of the grid ``value`` comes from.
    unit : str, default "bit"
        ``"bit"``, ``"nat"``, ``"log_b"`` or ``"steps"``.

    Examples
    --------
    >>> r = ExactValue(0.25, 1e-13, 55, "bit")
    >>> r + 1, r.value, r.unit, r
    (1.25, 0.25, 'bit', ExactValue(0.25 bit, error 1e-13, nodes 55))
    """

    def __new__(cls, value, error=math.nan, nodes=0, unit="bit"):
        if isinstance(value, (bool, np.bool_, str, bytes)) or not isinstance(
                value, (numbers.Real, np.floating, np.integer)):
            raise ValueError(f"value must be a real number, got {value!r}")
        self = float.__new__(cls, value)
        if not callable(error):
            if isinstance(error, (bool, np.bool_, str, bytes)) or not isinstance(
                    error, (numbers.Real, np.floating, np.integer)):
                raise ValueError(f"error must be a real number or a callable, got {error!r}")
            error = float(error)
        if isinstance(nodes, (bool, np.bool_)) or not isinstance(nodes, (numbers.Integral,
                                                                          np.integer)):
            raise ValueError(f"nodes must be an integer, got {nodes!r}")
        self._error = error
        self._nodes = int(nodes)
        self._unit = _check_unit(unit)
        return self

    @property
    def value(self) -> float:
        """The bare float."""
        return float(self)

    @property
    def error(self) -> float:
        """The grid-refinement error estimate (same unit; ``nan`` if not computed)."""
        if callable(self._error):
            self._error = float(self._error())
        return self._error

    @property
    def nodes(self) -> int:
        """Nodes (per axis) of the grid the value comes from."""
        return self._nodes

    @property
    def unit(self) -> str:
        """The unit of ``value`` and ``error``."""
        return self._unit

    def __repr__(self) -> str:
        return (f"ExactValue({float(self)!r} {self.unit}, error {self.error:.2g}, "
                f"nodes {self.nodes})")

    def __str__(self) -> str:
        return float.__repr__(self)

    def __format__(self, spec: str) -> str:
        return float.__format__(float(self), spec)

    def __reduce__(self):
        return (type(self), (float(self), self.error, self.nodes, self.unit))


class ExactArray(ExactResult, np.ndarray):
    """Exact values over broadcast inputs: an ``ndarray`` with ``error``, ``nodes``, ``unit``.

    Parameters
    ----------
    value : array_like
        The quantities (in ``unit``), shaped like the broadcast inputs of the route.
    error : array_like or callable, default nan
        Per-value grid-refinement error estimates (broadcast to the shape of ``value``); a
        zero-argument callable is evaluated the first time ``error`` is read.
    nodes : array_like of int, default 0
        Per-value grid size.
    unit : str, default "bit"

    Notes
    -----
    ``r[i]`` is the :class:`ExactValue` of element ``i`` (a slice an :class:`ExactArray`);
    ufuncs and reductions (``r * 2``, ``r.max()``, ``np.log(r)``) give plain ndarrays or
    floats; ``r.value`` is the plain array.

    Examples
    --------
    >>> r = ExactArray([0.1, 0.2], [1e-13, 2e-13], [55, 57], "bit")
    >>> r.shape, float(r.max()), r[1]
    ((2,), 0.2, ExactValue(0.2 bit, error 2e-13, nodes 57))
    """

    def __new__(cls, value, error=math.nan, nodes=0, unit="bit"):
        try:
            v = np.array(value)
            if v.dtype.kind not in "iuf":   # None, text, complex, bools
                raise TypeError
            v = v.astype(float)
        except (TypeError, ValueError):
            raise ValueError(f"value must be an array of real numbers, got {value!r}") from None
        self = v.view(cls)
        self._unit = _check_unit(unit)
        self._set_error(error)
        try:
            n = np.asarray(nodes)
            if n.dtype.kind not in "iu":
                raise ValueError
            self._nodes = np.broadcast_to(n.astype(int), v.shape).copy()
        except ValueError:
            raise ValueError(f"nodes must be integers broadcastable to shape {v.shape}, got "
                             f"{nodes!r}") from None
        return self

    def _set_error(self, error):
        if callable(error):
            self._error = error
            return
        try:
            e = np.asarray(error, dtype=float)
            self._error = np.broadcast_to(e, self.shape).copy()
        except (TypeError, ValueError):
            raise ValueError(f"error must be real numbers broadcastable to shape "
                             f"{self.shape} (the shape of value) or a callable, got "
                             f"{error!r}") from None

    def __array_finalize__(self, obj):
        # views of another shape (reshape, transpose) know no per-value errors
        if isinstance(obj, ExactArray) and obj.shape == self.shape:
            self._error, self._nodes, self._unit = obj._error, obj._nodes, obj._unit
        else:
            self._error = np.full(self.shape, math.nan)
            self._nodes = np.zeros(self.shape, dtype=int)
            self._unit = getattr(obj, "_unit", "bit")

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        plain = tuple(np.asarray(a) if isinstance(a, ExactArray) else a for a in inputs)
        if "out" in kwargs:
            kwargs["out"] = tuple(np.asarray(a) if isinstance(a, ExactArray) else a
                                  for a in kwargs["out"])
        return getattr(ufunc, method)(*plain, **kwargs)

    def __getitem__(self, key):
        v = np.asarray(self)[key]
        n = self._nodes[key]
        if callable(self._error):   # still lazy: the element's error is read on demand

            def e():
                return self.error[key]
        else:
            e = self._error[key]
        if np.ndim(v) == 0:
            return ExactValue(float(v), e if callable(e) else float(e), int(n), self._unit)
        return ExactArray(v, e, n, self._unit)

    @property
    def value(self) -> np.ndarray:
        """The plain ndarray."""
        return np.asarray(self).copy()

    @property
    def error(self) -> np.ndarray:
        """Per-value grid-refinement error estimates (same unit; ``nan`` if not computed)."""
        if callable(self._error):
            self._set_error(self._error())
        return self._error

    @property
    def nodes(self) -> np.ndarray:
        """Per-value grid size (nodes per axis)."""
        return self._nodes

    @property
    def unit(self) -> str:
        """The unit of the values and errors."""
        return self._unit

    def __repr__(self) -> str:
        v = np.asarray(self)
        if v.size == 0:
            return f"ExactArray(shape {v.shape}, {self.unit})"
        e = self.error
        emax = float(np.nanmax(e)) if np.any(np.isfinite(e)) else math.nan
        return (f"ExactArray(shape {v.shape}, {self.unit}, values {np.min(v):.6g}.."
                f"{np.max(v):.6g}, max error {emax:.2g})")

    def __str__(self) -> str:
        return str(np.asarray(self))

    def __reduce__(self):
        return (type(self), (np.asarray(self).copy(), self.error, self.nodes, self.unit))


def _ndim(v) -> int:
    try:
        return np.ndim(v)
    except (TypeError, ValueError):  # ragged nesting: the scalar checks refuse it
        return 0


def broadcast(route, args: dict, *, unit: str, core: dict | None = None,
              progress: bool = False, desc: str = "exact route") -> ExactResult:
    """Evaluate ``route(**scalars) -> ExactValue`` over numpy-broadcast ``args``.

    ``args`` maps argument names to values; ``core`` gives the trailing dimensions that
    belong to one element (``{"C": 2}``: a 2x2 controller per element).  All scalar (no
    batch dimension): ``route(**args)`` itself.  Otherwise every array is validated (real,
    finite: errors name the argument), the batch shapes are broadcast, and the route runs
    once per distinct element (equal elements share one solve); the result is an
    :class:`ExactArray` of the broadcast shape whose ``error`` is gathered lazily.
    ``progress``: a bar over the elements (``desc``), shown once the call has run a few
    seconds.
    """
    check_flag("progress", progress)
    core = core or {}
    if all(_ndim(v) <= core.get(k, 0) for k, v in args.items()):
        return route(**args)
    arrays, batch = {}, {}
    for k, v in args.items():
        a = as_finite_array(k, v)
        d = core.get(k, 0)
        if a.ndim < d or (d == 2 and a.shape[-2:] != (2, 2)):
            raise ValueError(f"{k} must be a 2x2 matrix or an array of them (shape "
                             f"(..., 2, 2)), got shape {a.shape}")
        arrays[k], batch[k] = a, a.shape[:a.ndim - d]
    try:
        shape = np.broadcast_shapes(*batch.values())
    except ValueError:
        shapes = ", ".join(f"{k} {s}" for k, s in batch.items())
        raise ValueError(f"{' and '.join(args)} must broadcast together, got batch shapes "
                         f"{shapes}") from None
    b = {k: np.broadcast_to(a, shape + a.shape[len(batch[k]):]) for k, a in arrays.items()}
    memo: dict = {}
    flat = []
    bar = progress_bar(progress, math.prod(shape), desc, unit="value")
    try:
        for idx in np.ndindex(shape):
            elem = {k: (float(a[idx]) if core.get(k, 0) == 0 else np.array(a[idx]))
                    for k, a in b.items()}
            key = tuple(v if isinstance(v, float) else tuple(v.ravel()) for v in elem.values())
            if key not in memo:
                memo[key] = route(**elem)
            flat.append(memo[key])
            bar.update(1)
    finally:
        bar.close()
    if not flat:
        return ExactArray(np.zeros(shape), math.nan, 0, unit)

    def errors():
        return np.array([r.error for r in flat], dtype=float).reshape(shape)

    return ExactArray(np.array([float(r) for r in flat]).reshape(shape), errors,
                      np.array([r.nodes for r in flat], dtype=int).reshape(shape),
                      flat[0].unit)
