"""Hypothesis properties of learning (the rule, eq. 30).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from predinfo_theory import learn_loop, learn_map


@settings(max_examples=20)
@given(st.floats(0.2, 3.0), st.floats(0.0, 0.3), st.floats(1e-4, 0.05))
def test_increment_never_exceeds_eps(c0, sigma, eps):
    # c x y = z tanh z >= 0, so c_{t+1} - c_t <= eps at every step
    r = learn_map(c0, sigma, 300, eps=eps, decimate=1, rng=0)
    assert np.all(np.diff(r.c_trace[:, 0]) <= eps * (1 + 1e-12))


@settings(max_examples=15, deadline=None)
@given(n_steps=st.integers(1, 3000), chains=st.integers(1, 4), decimate=st.integers(1, 50),
       avg=st.floats(0.01, 1.0), seed=st.integers(0, 2**16))
def test_chain_zero_the_same_bits_whatever_the_other_chains(n_steps, chains, decimate, avg,
                                                            seed):
    # issue 22 item 12: c_mean and c_std are per-chain sums in time order
    kw = dict(decimate=decimate, average_last=avg, rng=seed)
    one = learn_map(1.1, 0.08, n_steps, eps=2e-3, progress=False, **kw)
    more = learn_map(1.1, 0.08, n_steps, eps=2e-3, n_chains=chains, progress=False, **kw)
    for name in ("c_trace", "c_final", "c_mean", "c_std", "x_final"):
        np.testing.assert_array_equal(getattr(one, name), getattr(more, name)[..., :1])
    lone = learn_loop(1.1 * np.eye(2), 0.08, n_steps, eps=2e-3, **kw)
    lmore = learn_loop(1.1 * np.eye(2), 0.08, n_steps, eps=2e-3, n_chains=chains, **kw)
    np.testing.assert_array_equal(lone.C_mean, lmore.C_mean[:1])
    np.testing.assert_array_equal(lone.C_trace, lmore.C_trace[:, :1])
