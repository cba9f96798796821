import math

import numpy as np
import pytest

from predinfo_theory import _validation as v


@pytest.mark.parametrize("bad", [math.nan, math.inf, "1", None, [1.0], True])
def test_check_finite_rejects(bad):
    with pytest.raises(ValueError, match="sigma"):
        v.check_finite("sigma", bad)


def test_check_positive_message_names_argument_and_value():
    with pytest.raises(ValueError, match=r"sigma must be > 0, got -0.1"):
        v.check_positive("sigma", -0.1)
    assert v.check_positive("sigma", 0, allow_zero=True) == 0.0


def test_check_int():
    assert v.check_int("n_steps", np.int64(5), minimum=2) == 5
    for bad in (1.5, True, "3"):
        with pytest.raises(ValueError, match="n_steps"):
            v.check_int("n_steps", bad)
    with pytest.raises(ValueError, match="n_steps must be >= 2, got 1"):
        v.check_int("n_steps", 1, minimum=2)


def test_as_finite_array():
    with pytest.raises(ValueError, match="x must be finite"):
        v.as_finite_array("x", [1.0, np.nan])


def test_check_int_takes_integral_floats():
    # issue 21 item 5: n_steps=1e5 is a count; 2.5, nan, inf and floats beyond 2**53 are not
    from predinfo_theory._validation import check_int

    assert check_int("n_steps", 1e5) == 100000 and type(check_int("n", 3.0)) is int
    assert check_int("n", np.float64(7.0)) == 7
    for bad in (2.5, math.nan, math.inf, 1e300, True):
        with pytest.raises(ValueError, match="n must be an integer"):
            check_int("n", bad)
    with pytest.raises(ValueError, match="wheel must be an integer, got 1.0"):
        check_int("wheel", 1.0, integral_float=False)
    with pytest.raises(ValueError, match="n must be >= 2, got 1"):
        check_int("n", 1.0, minimum=2)

