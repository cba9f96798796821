"""Hypothesis properties of meanfield.

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory import meanfield as M


@given(st.floats(0.01, 3.0), st.floats(0.005, 1.0))
def test_c_eff_below_c_and_one_and_solves_equation(c, s):
    ce = M.effective_gain(c, s)
    assert 0 < ce < min(c, 1.0)
    # residual f(k) = c G(c^2 s^2/(1-k^2)) - k; near k -> 1 one ulp of k changes f by
    # ~ |f'(k)| eps with |f'(k)| ~ 1/(2(1-k)): allow that many ulps
    slope = 1 + 1 / (2 * (1 - ce))
    assert abs(M._residual(ce, c, s)) <= 1e-12 * max(1.0, slope * 1e-3)
