"""SweepResult.to_xarray / to_dataframe: labelled grid axes, long format, lazy imports.

Expected values come from the sweep's own ``to_array`` / ``params`` (the grid layout the
other sweep tests pin down) and, for the long format, from xarray's independent
``DataArray.to_dataframe``; no tolerance is needed, the numbers are the same floats.
"""

import subprocess
import sys
import warnings

import numpy as np
import pytest

from predinfo_theory import SweepResult, sweep

GRID = {"c": [0.5, 0.9], "label": ["a", "b", "c"], "seed": range(2)}


def number(c, label, seed, rng=None):
    return c + 10 * "abc".index(label) + 100 * seed + rng.random()


def record(c, label, seed, rng=None):
    """A dict result: a number and a length-3 array."""
    if label == "c" and seed == 1 and c == 0.9:
        raise RuntimeError("planted failure")
    return {"mean": c + rng.random(), "trace": np.arange(3.0) * c}


@pytest.fixture(scope="module")
def numbers() -> SweepResult:
    return sweep(number, GRID, executor="serial", rng=3, progress=False)


@pytest.fixture(scope="module")
def records() -> SweepResult:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return sweep(record, GRID, executor="serial", rng=3, progress=False)


def test_to_xarray_labels_the_grid(numbers):
    xr = pytest.importorskip("xarray")
    da = numbers.to_xarray()
    assert isinstance(da, xr.DataArray) and da.name == "value"
    assert da.dims == ("c", "label", "seed")
    assert list(da.coords["c"].values) == [0.5, 0.9]
    assert list(da.coords["label"].values) == ["a", "b", "c"]
    assert list(da.coords["seed"].values) == [0, 1]
    np.testing.assert_array_equal(da.values, numbers.to_array())
    # label-based selection hits the task with those parameters
    v = float(da.sel(c=0.9, label="b", seed=1))
    assert v == numbers.to_array()[1, 1, 1] and 110.9 < v < 111.9
    assert da.attrs["n_failed"] == 0 and da.attrs["n_computed"] == 12


def test_to_xarray_dict_results_give_a_dataset(records):
    xr = pytest.importorskip("xarray")
    ds = records.to_xarray()
    assert isinstance(ds, xr.Dataset) and set(ds.data_vars) == {"mean", "trace"}
    assert ds["mean"].dims == ("c", "label", "seed")
    assert ds["trace"].dims == ("c", "label", "seed", "trace_dim_0")
    np.testing.assert_array_equal(ds["trace"].sel(c=0.5, label="a", seed=0), [0, 0.5, 1])
    # the failed task is NaN in every variable and counted
    assert np.isnan(ds["mean"].sel(c=0.9, label="c", seed=1))
    assert np.isnan(ds["trace"].sel(c=0.9, label="c", seed=1)).all()
    assert ds.attrs["n_failed"] == 1
    one = records.to_xarray(key="mean")
    assert isinstance(one, xr.DataArray) and one.name == "mean"


def test_to_dataframe_long_format(numbers):
    pd = pytest.importorskip("pandas")
    df = numbers.to_dataframe()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["c", "label", "seed", "value"] and len(df) == 12
    for k, row in df.iterrows():  # row k is task k, with its parameters
        assert row[["c", "label", "seed"]].to_dict() == numbers.params(k)
    np.testing.assert_array_equal(df["value"], numbers.to_array().ravel())
    assert df["label"].tolist() == ["a", "a", "b", "b", "c", "c"] * 2
    assert df["seed"].dtype.kind == "i" and df["c"].dtype.kind == "f"


def test_to_dataframe_matches_xarray_route(records):
    pytest.importorskip("pandas")
    pytest.importorskip("xarray")
    ours = records.to_dataframe(key="trace")
    theirs = records.to_xarray(key="trace").to_dataframe().reset_index()
    assert list(ours.columns) == list(theirs.columns)
    np.testing.assert_array_equal(ours["trace"], theirs["trace"])
    assert (ours[["c", "label", "seed", "trace_dim_0"]].values
            == theirs[["c", "label", "seed", "trace_dim_0"]].values).all()


def test_to_dataframe_mixed_shapes_need_a_key(records):
    pytest.importorskip("pandas")
    with pytest.raises(ValueError, match="key must pick one entry"):
        records.to_dataframe()
    assert list(records.to_dataframe(key="mean").columns) == ["c", "label", "seed", "mean"]


def test_sweep_does_not_import_pandas_or_xarray():
    code = ("import sys; import predinfo_theory as pt\n"
            "from predinfo_theory.sweeps import demo_task\n"
            "r = pt.sweep(demo_task, {'c': [0.5], 'sigma': [1.0]}, executor='serial', "
            "rng=1, progress=False)\n"
            "r.to_array(); r.to_dict()\n"
            "assert 'pandas' not in sys.modules and 'xarray' not in sys.modules, "
            "sorted(m for m in sys.modules if m in ('pandas', 'xarray'))\n")
    subprocess.run([sys.executable, "-c", code], check=True)
