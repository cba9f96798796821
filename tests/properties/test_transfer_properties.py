"""Hypothesis properties of transfer (exact MI).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import math

from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory import transfer as T


@given(st.floats(0.0, 3.0), st.floats(0.03, 1.0))
def test_mi_nonnegative_and_bounded(c, s):
    i = T.exact_mutual_information(c, s)
    # 0 <= I; and I <= H(Y) - H(Y|X) with Var Y <= 1 + s^2 -> I <= 1/2 log2(1 + 1/s^2)
    assert -1e-12 <= i <= 0.5 * math.log2(1 + 1 / (s * s)) + 1e-12
