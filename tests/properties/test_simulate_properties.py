"""Hypothesis properties of simulate (determinism under chunking).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from predinfo_theory.simulate import (
    map_statistics,
    simulate_linear,
    simulate_loop,
    simulate_map,
    stream_map,
)


@given(n_steps=st.integers(1, 120), chunk=st.integers(1, 50), chains=st.integers(1, 5),
       restart=st.one_of(st.none(), st.integers(1, 30)), burn=st.integers(0, 20),
       seed=st.integers(0, 2**32 - 1))
def test_chunking_chains_and_gains_invariance(n_steps, chunk, chains, restart, burn, seed):
    gains = [0.7, 1.05, 1.6]
    kw = dict(burn_in=burn, restart_every=restart, rng=seed)
    full = simulate_map(gains, 0.07, n_steps, n_chains=chains, **kw)
    parts = list(stream_map(gains, 0.07, n_steps, n_chains=chains, chunk_steps=chunk, **kw))
    assert all(len(p) <= chunk for p in parts)
    np.testing.assert_array_equal(np.concatenate(parts), full)
    more = simulate_map(gains, 0.07, n_steps, n_chains=chains + 2, **kw)
    np.testing.assert_array_equal(more[..., :chains], full)
    alone = simulate_map(gains[1], 0.07, n_steps, n_chains=chains, **kw)
    np.testing.assert_array_equal(alone, full[:, 1])


@given(n_steps=st.integers(2, 80), chunk=st.integers(1, 30), seed=st.integers(0, 2**16))
def test_loop_and_linear_invariance(n_steps, chunk, seed):
    C = [[1.1, 0.2], [-0.3, 0.9]]
    a = simulate_loop(C, 0.05, n_steps, n_chains=4, rng=seed)
    np.testing.assert_array_equal(simulate_loop(C, 0.05, n_steps, n_chains=2, rng=seed),
                                  a[:, :2])
    b = simulate_linear([0.2, 0.6], 0.5, n_steps, n_chains=3, rng=seed)
    np.testing.assert_array_equal(simulate_linear(0.6, 0.5, n_steps, n_chains=1, rng=seed),
                                  b[:, 1, :1])


@settings(max_examples=25, deadline=None)
@given(n_steps=st.integers(2, 400), chunk=st.integers(1, 100), chains=st.integers(1, 4),
       restart=st.one_of(st.none(), st.integers(1, 60)), seed=st.integers(0, 2**16))
def test_streamed_moments_are_the_same_bits_whatever_chunks_chains_and_gains(
        n_steps, chunk, chains, restart, seed):
    # issue 22 item 12: the moments are per-series sums in time order, so neither the
    # chunking nor the other chains or gains of the call change a bit of them
    kw = dict(restart_every=restart, rng=seed, track_every=None, progress=False)
    a = map_statistics([0.6, 1.3], 0.1, n_steps, n_chains=chains, chunk_steps=chunk, **kw)
    b = map_statistics([0.6, 1.3], 0.1, n_steps, n_chains=chains + 1, **kw)
    c = map_statistics(1.3, 0.1, n_steps, n_chains=chains, chunk_steps=chunk + 7, **kw)
    for name in ("mean", "var", "autocorr"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name)[..., :chains])
        np.testing.assert_array_equal(getattr(a, name)[1], getattr(c, name))
