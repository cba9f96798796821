"""The result of :func:`predinfo_theory.sweeps.sweep` laid out on its grid, and its warning.

Re-exported by :mod:`predinfo_theory.sweeps`.  May import: numpy, :mod:`.labelled` (inside
the methods that need xarray or pandas).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["SweepResult", "SweepTaskWarning"]


class SweepTaskWarning(UserWarning):
    """A sweep task raised; the message names its parameters. The other tasks go on."""


@dataclass
class SweepResult:
    """Results of :func:`~predinfo_theory.sweeps.sweep`, laid out on the grid.

    Attributes
    ----------
    axes : tuple of str
        Parameter names, in grid order.
    coords : dict
        ``name -> list of values`` of every axis.
    values : numpy.ndarray of object, shape ``(len(v1), len(v2), ...)``
        Task results; ``None`` where a task failed.
    errors : dict
        Multi-index -> formatted exception (parameters, message, traceback).
    n_computed, n_loaded : int
        Tasks run by this call, and tasks read back from the store.
    store : pathlib.Path or None
        The directory holding this sweep's task files.
    """

    axes: tuple
    coords: dict
    values: np.ndarray
    errors: dict = field(default_factory=dict)
    n_computed: int = 0
    n_loaded: int = 0
    store: Path | None = None

    def __repr__(self) -> str:
        axes = ", ".join(f"{a} ({len(self.coords[a])})" for a in self.axes)
        return (f"SweepResult(shape {self.values.shape} over {axes or 'no axes'}, "
                f"{self.n_computed} computed, {self.n_loaded} loaded, "
                f"{len(self.errors)} errors)")

    @property
    def shape(self) -> tuple:
        return self.values.shape

    def params(self, index) -> dict:
        """Parameters of a task, given its multi-index (tuple) or flat position (int)."""
        if isinstance(index, (int, np.integer)) and not isinstance(index, bool):
            if not 0 <= index < self.values.size:
                raise ValueError(f"index must be in [0, {self.values.size}), got {index!r}")
            index = np.unravel_index(int(index), self.shape)
        if isinstance(index, (str, bytes)) or not isinstance(index, (tuple, list)) or not all(
                isinstance(i, (int, np.integer)) and not isinstance(i, bool) for i in index):
            raise ValueError(f"index must be a flat position (int) or a tuple of ints, got "
                             f"{index!r}")
        index = tuple(int(i) for i in index)
        if len(index) != len(self.axes) or not all(0 <= i < n for i, n in
                                                   zip(index, self.shape, strict=True)):
            raise ValueError(f"index must be a position in a grid of shape {self.shape}, "
                             f"got {index!r}")
        return {a: self.coords[a][i] for a, i in zip(self.axes, index, strict=True)}

    def to_array(self, key=None) -> np.ndarray:
        """Float array of shape ``grid shape + result shape`` (NaN where a task failed).

        Results must be numbers or equal-shaped arrays; for dict results, ``key`` picks
        the entry.  Raises ValueError otherwise.
        """
        arrays, inner = [], None
        for pos, v in enumerate(self.values.flat):
            if v is None:
                arrays.append(None)
                continue
            if isinstance(v, Mapping):
                if key is None or key not in v:
                    raise ValueError(f"results are dicts with keys {sorted(v)}; "
                                     f"pass key= one of them, got key={key!r}")
                v = v[key]
            elif key is not None:
                raise ValueError(f"key={key!r} given but result {pos} is not a dict")
            try:
                a = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"result {pos} is not numeric: {v!r}") from None
            if inner is not None and a.shape != inner:
                raise ValueError(f"results have shapes {inner} and {a.shape}")
            inner = a.shape
            arrays.append(a)
        inner = () if inner is None else inner
        out = np.full(self.shape + inner, np.nan)
        flat = out.reshape((-1, *inner))
        for pos, a in enumerate(arrays):
            if a is not None:
                flat[pos] = a
        return out

    def stack(self) -> dict:
        """``{key: float array}`` for dict results, ``{"value": array}`` for numbers."""
        first = next((v for v in self.values.flat if v is not None), None)
        if isinstance(first, Mapping):
            return {k: self.to_array(k) for k in first}
        return {"value": self.to_array()}

    def to_xarray(self, key=None):
        """The results on the labelled grid, as an ``xarray`` object (needs xarray).

        Parameters
        ----------
        key : str, optional
            For dict results, the entry to return as a DataArray.

        Returns
        -------
        xarray.DataArray or xarray.Dataset
            Dimensions: the grid axes in grid order, labelled with the grid values, then
            ``<name>_dim_i`` for array-valued results; NaN where a task failed.  Dict
            results give a Dataset (one variable per key), numbers or arrays a DataArray
            named ``"value"``.  ``attrs``: ``n_computed``, ``n_loaded``, ``n_failed``.
        """
        from .labelled import to_xarray

        return to_xarray(self, key)

    def to_dataframe(self, key=None):
        """The results in long format, a row per task (needs pandas).

        Parameters
        ----------
        key : str, optional
            For dict results, the one entry to return; by default each is a column.

        Returns
        -------
        pandas.DataFrame
            A column per grid axis (the task's parameters), ``<name>_dim_i`` indices for
            array-valued results (then a row per element), and a value column per result
            (``"value"``, or the dict keys).  Rows in task (C grid) order.

        Raises
        ------
        ValueError
            If dict entries have different shapes and no ``key`` picks one.
        """
        from .labelled import to_dataframe

        return to_dataframe(self, key)

    def to_dict(self) -> dict:
        """JSON-ready summary: axes, coords, stacked values (NaN -> None), errors."""
        def clean(x):
            if isinstance(x, list):
                return [clean(y) for y in x]
            return None if isinstance(x, float) and not np.isfinite(x) else x
        try:
            values = {k: clean(a.tolist()) for k, a in self.stack().items()}
        except ValueError:
            values = {"repr": [repr(v) for v in self.values.flat]}
        coords = {a: [v if isinstance(v, (int, float, str, bool)) else repr(v) for v in vs]
                  for a, vs in self.coords.items()}
        return {"axes": list(self.axes), "shape": list(self.shape), "coords": coords,
                "values": values, "n_computed": self.n_computed, "n_loaded": self.n_loaded,
                "errors": {",".join(map(str, k)): e for k, e in self.errors.items()}}
