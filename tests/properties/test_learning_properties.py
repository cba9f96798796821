"""Hypothesis properties of learning (the rule, eq. 30).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from predinfo_theory import learn_map


@settings(max_examples=20)
@given(st.floats(0.2, 3.0), st.floats(0.0, 0.3), st.floats(1e-4, 0.05))
def test_increment_never_exceeds_eps(c0, sigma, eps):
    # c x y = z tanh z >= 0, so c_{t+1} - c_t <= eps at every step
    r = learn_map(c0, sigma, 300, eps=eps, decimate=1, rng=0)
    assert np.all(np.diff(r.c_trace[:, 0]) <= eps * (1 + 1e-12))
