"""Labelled views of a :class:`~predinfo_theory.SweepResult`: xarray and pandas.

:meth:`SweepResult.to_xarray` and :meth:`SweepResult.to_dataframe` are thin wrappers
around the functions here.  Each imports its library only when called (``pip install
"predinfo_theory[xarray]"`` or ``[pandas]``), so the sweep itself needs neither.  Values
are those of :meth:`SweepResult.stack` (floats, NaN where a task failed); an array-valued
result adds trailing dimensions ``<name>_dim_0, <name>_dim_1, ...``.

May import: numpy; xarray and pandas inside the function that needs each.
"""

from __future__ import annotations

import numpy as np

__all__ = ["to_xarray", "to_dataframe"]


def _arrays(result, key) -> dict[str, np.ndarray]:
    if key is not None:
        return {str(key): result.to_array(key)}
    return result.stack()


def _coord(values) -> np.ndarray:
    arr = np.empty(len(values), dtype=object)
    arr[:] = list(values)
    try:  # numbers and strings keep their dtype; anything else stays object
        typed = np.asarray(list(values))
        if typed.shape == (len(values),) and typed.dtype != object:
            return typed
    except (TypeError, ValueError):
        pass
    return arr


def _attrs(result) -> dict:
    return {"n_computed": int(result.n_computed), "n_loaded": int(result.n_loaded),
            "n_failed": len(result.errors)}


def to_xarray(result, key=None):
    """The sweep as an ``xarray.DataArray`` (one result) or ``xarray.Dataset`` (dicts).

    Parameters
    ----------
    result : SweepResult
    key : str, optional
        For dict results, the entry to return as a DataArray; by default dict results
        give a Dataset with one variable per key, and numbers or arrays a DataArray named
        ``"value"``.

    Returns
    -------
    xarray.DataArray or xarray.Dataset
        Dimensions: the grid axes in grid order (labelled with the grid values), then
        ``<name>_dim_i`` for array-valued results.  ``attrs`` holds ``n_computed``,
        ``n_loaded`` and ``n_failed``.
    """
    import xarray as xr

    coords = {a: _coord(result.coords[a]) for a in result.axes}
    variables = {}
    for name, arr in _arrays(result, key).items():
        dims = list(result.axes) + [f"{name}_dim_{i}" for i in range(arr.ndim - len(result.axes))]
        variables[name] = xr.DataArray(arr, dims=dims, coords=coords, name=name,
                                       attrs=_attrs(result))
    if key is not None or list(variables) == ["value"]:
        return next(iter(variables.values()))
    return xr.Dataset(variables, attrs=_attrs(result))


def to_dataframe(result, key=None):
    """The sweep as a long-format ``pandas.DataFrame``: one row per task (and element).

    Parameters
    ----------
    result : SweepResult
    key : str, optional
        For dict results, the one entry to return; by default every entry is a column.

    Returns
    -------
    pandas.DataFrame
        Columns: one per grid axis (the task's parameters), then ``<name>_dim_i`` indices
        for array-valued results, then one value column per result (``"value"`` for
        numbers or arrays, the dict keys otherwise).  Rows in C order of the grid (the
        task order).  ``attrs`` holds ``n_computed``, ``n_loaded``, ``n_failed``.

    Raises
    ------
    ValueError
        If the dict entries have different shapes (pick one with ``key=``).
    """
    import pandas as pd

    arrays = _arrays(result, key)
    shapes = {name: a.shape[len(result.axes):] for name, a in arrays.items()}
    if len(set(shapes.values())) > 1:
        raise ValueError(f"key must pick one entry when the entries' shapes differ, got "
                         f"key={key!r} with shapes {shapes}")
    inner = next(iter(shapes.values()))
    first = next(iter(arrays))
    dims = list(result.axes) + [f"{first}_dim_{i}" for i in range(len(inner))]
    grid = np.indices(result.shape + inner).reshape(len(dims), -1)
    columns = {}
    for i, d in enumerate(dims):
        if i < len(result.axes):
            columns[d] = _coord(result.coords[d])[grid[i]]
        else:
            columns[d] = grid[i]
    for name, arr in arrays.items():
        columns[name] = arr.reshape(-1)
    df = pd.DataFrame(columns)
    df.attrs.update(_attrs(result))
    return df
