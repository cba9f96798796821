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


def test_to_base_converts_bits():
    assert v.to_base(1.0, 2) == 1.0
    assert v.to_base(1.0, math.e) == pytest.approx(math.log(2))
    with pytest.raises(ValueError, match="base"):
        v.to_base(1.0, 1)

def test_as_finite_array():
    with pytest.raises(ValueError, match="x must be finite"):
        v.as_finite_array("x", [1.0, np.nan])
