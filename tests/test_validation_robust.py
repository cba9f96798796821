"""The shared validators of issue 11: types, flags, pairs, tolerances and work size."""

import math

import numpy as np
import pytest

from predinfo_theory import _validation as v


@pytest.mark.parametrize("bad", [np.bool_(True), 1 + 2j, np.complex128(1), np.array(1j),
                                 2**2000, "0.1", None])
def test_check_finite_refuses_bool_complex_huge_int(bad):
    with pytest.raises(ValueError, match="xatol"):
        v.check_finite("xatol", bad)


@pytest.mark.parametrize("bad", [math.nan, 0.0, -1e-9, math.inf, True, None])
def test_check_tolerance(bad):
    with pytest.raises(ValueError, match="xatol"):
        v.check_tolerance("xatol", bad)
    assert v.check_tolerance("xatol", 1e-300) == 1e-300


def test_check_flag_accepts_real_booleans_only():
    assert v.check_flag("clamp", np.bool_(False)) is False
    for bad in (1, 0, "yes", None, math.nan, np.array([True])):
        with pytest.raises(ValueError, match="clamp must be True or False"):
            v.check_flag("clamp", bad)


@pytest.mark.parametrize("bad", [(0.0,), (1.0, 0.0), (0.5, 0.5), (math.nan, 1.0),
                                 "ab", 1.0, (0.0, math.inf), (True, 2.0), None])
def test_check_pair(bad):
    with pytest.raises(ValueError, match="c_range"):
        v.check_pair("c_range", bad)
    assert v.check_pair("c_range", np.array([0.5, 2.0])) == (0.5, 2.0)


def test_check_choice():
    assert v.check_choice("source", "noisy", ("noisy", "clean")) == "noisy"
    with pytest.raises(ValueError, match=r"source must be one of \['clean', 'noisy'\]"):
        v.check_choice("source", 1, ("noisy", "clean"))


@pytest.mark.parametrize("bad", [np.array([1 + 1j, 2]), [True, False], ["a", "b"],
                                 np.array([1.0, np.nan])])
def test_as_finite_array_never_casts_silently(bad):
    with pytest.raises(ValueError, match="series"):
        v.as_finite_array("series", bad)


def test_as_finite_array_shape_checks():
    with pytest.raises(ValueError, match="series must have at least 2 element"):
        v.as_finite_array("series", [1.0], min_size=2)
    with pytest.raises(ValueError, match=r"series must have \(1, 2\) dimension"):
        v.as_finite_array("series", np.ones((2, 2, 2)), ndim=(1, 2))
    assert v.as_finite_array("series", [True, False], allow_bool=True).tolist() == [1.0, 0.0]


def test_check_memory_refuses_up_front_with_size_and_alternative():
    assert v.available_memory() > 0
    with pytest.raises(v.WorkTooLargeError, match=r"n_steps \* n_chains.*TiB.*stream_map"):
        v.check_memory("n_steps * n_chains", 8e12, alternative="stream_map")
    with pytest.raises(MemoryError):   # also a MemoryError for callers that catch that
        v.check_memory("n_steps", 8e18, alternative="stream_map")
    v.check_memory("n_steps", 8e3, alternative="stream_map")   # small work passes
