"""Hypothesis properties of dynamics (eqs. 9, 23-25).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory.dynamics import fixed_points, linear_gain, stable_fixed_point

gains = st.floats(-50, 50, allow_nan=False, allow_infinity=False)


near_one = st.floats(1e-12, 1e-3).map(lambda d: 1.0 + d)


@given(gains)
def test_fixed_points_solve_eq9(c):
    fp = fixed_points(c)
    assert len(fp) == (3 if c > 1 else 1)
    assert np.all(np.diff(fp) > 0)  # sorted, distinct
    assert np.max(np.abs(np.tanh(c * fp) - fp)) <= 1e-12
    assert 0.0 in fp and np.allclose(fp, -fp[::-1], atol=0)  # antisymmetric set (eq. 8)


@given(near_one)
def test_fixed_point_near_bifurcation_full_precision(c):
    # the brentq target artanh(u)/u - 1 = c - 1 is well conditioned: compare with the
    # derived series u = sqrt(3 d)(1 - 9 d/10 + 1269 d^2/1400), error O(d^3) <= 1e-9 relative
    d = c - 1.0
    u = fixed_points(c)[2]
    series = math.sqrt(3 * d) * (1 - 0.9 * d + 1269 / 1400 * d**2)
    assert abs(u / series - 1) < 1e-9 + 2 * d**3


@given(st.floats(-1, 30))
def test_linear_gain_formula(c):
    L = linear_gain(c)
    x = stable_fixed_point(c)
    assert abs(L - c * (1 - math.tanh(c * x) ** 2)) <= 1e-12
    if c <= 1:
        assert L == c  # g'(0) = 1
    else:
        assert 0 < L < 1  # eq9.stability: L = 2z/sinh(2z) < 1
