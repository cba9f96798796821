"""StreamingBinnedMI: chunking invariance, agreement with a histogram2d route, merging."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory.information import StreamingBinnedMI, entropy_from_counts, mi_from_counts


def _series(n=2000, shape=(3, 2), seed=0):
    """A noisy tanh map x_{t+1} = tanh(c x_t) + 0.3 xi (values leave [-1, 1] now and then)."""
    rng = np.random.default_rng(seed)
    x = np.zeros((n, *shape))
    for t in range(1, n):
        x[t] = np.tanh(1.1 * x[t - 1]) + 0.3 * rng.standard_normal(shape)
    return x


X = _series()


def _feed(acc, x, cuts):
    start = 0
    for stop in [*sorted(cuts), len(x)]:
        acc.update(x[start:stop])
        start = stop
    return acc


XS = X[:500]


@given(st.lists(st.integers(0, len(XS)), max_size=12), st.integers(1, 4),
       st.sampled_from([None, 1, 7, 250]))
def test_chunking_invariance(cuts, lag, track_every):
    one = StreamingBinnedMI(bins=12, lag=lag, track_every=track_every).update(XS)
    many = _feed(StreamingBinnedMI(bins=12, lag=lag, track_every=track_every), XS, cuts)
    np.testing.assert_array_equal(many.joint_counts, one.joint_counts)
    assert many.n_pairs == one.n_pairs == len(XS) - lag
    h1, h2 = one.history, many.history
    np.testing.assert_array_equal(h1.n_pairs, h2.n_pairs)
    np.testing.assert_array_equal(h1.estimate, h2.estimate)


def test_counts_match_histogram2d_with_clamping():
    # independent route: clip to the range (paper's clamp), then np.histogram2d per series
    acc = StreamingBinnedMI(bins=30, value_range=(-1, 1)).update(X)
    xc = np.clip(X, -1, 1)
    for i in range(3):
        for j in range(2):
            h, _, _ = np.histogram2d(xc[:-1, i, j], xc[1:, i, j], bins=30, range=[[-1, 1]] * 2)
            np.testing.assert_array_equal(acc.joint_counts[i, j], h)
            assert acc.estimate()[i, j] == pytest.approx(mi_from_counts(h), abs=1e-13)
    assert np.any(np.abs(X) > 1)  # the clamping branch was exercised


def test_entropies_and_identity():
    acc = StreamingBinnedMI(bins=20).update(X)
    c = acc.joint_counts
    np.testing.assert_allclose(acc.entropy(), entropy_from_counts(c.sum(-1)), atol=1e-13)
    # I = H(X_t) + H(X_{t+1}) - H(X_t, X_{t+1}); H(X_{t+1}|X_t) = H(joint) - H(X_t)
    h_next = entropy_from_counts(c.sum(-2))
    np.testing.assert_allclose(acc.estimate(), acc.entropy() + h_next - acc.joint_entropy(),
                               atol=1e-12)
    np.testing.assert_allclose(acc.conditional_entropy(), h_next - acc.estimate(), atol=1e-12)


def test_scalar_series_and_base():
    x = np.array([-0.5, 0.5] * 50 + [-0.5])
    acc = StreamingBinnedMI(bins=2, base=math.e).update(x)
    assert acc.unit == "nat"
    assert acc.estimate() == pytest.approx(math.log(2))
    assert acc.joint_counts.shape == (2, 2)
    assert acc.entropy() == pytest.approx(math.log(2))
    assert acc.conditional_entropy() == pytest.approx(0.0, abs=1e-15)


def test_lag_pairs():
    x = np.arange(10.0) / 10  # bins of width 0.1 on [0, 1): value k/10 lands in bin k
    acc = StreamingBinnedMI(bins=10, value_range=(0, 1), lag=3).update(x[:2]).update(x[2:])
    c = acc.joint_counts
    assert acc.n_pairs == 7
    assert all(c[k, k + 3] == 1 for k in range(7)) and c.sum() == 7


def test_merge_pools_chains_and_axis_pooling():
    a = StreamingBinnedMI(bins=15).update(X[:, :, 0])
    b = StreamingBinnedMI(bins=15).update(X[:, :, 1])
    both = StreamingBinnedMI(bins=15).update(X)
    np.testing.assert_array_equal(both.joint_counts[:, 0] + both.joint_counts[:, 1],
                                  a.merge(b).joint_counts)
    assert a.n_pairs == 2 * (len(X) - 1)
    np.testing.assert_allclose(a.estimate(), both.estimate(axis=1), atol=1e-13)
    np.testing.assert_allclose(both.estimate(axis=(0, 1)), mi_from_counts(
        both.joint_counts.sum(axis=(0, 1))), atol=1e-13)
    with pytest.raises(ValueError, match="same"):
        a.merge(StreamingBinnedMI(bins=10))
    with pytest.raises(ValueError, match="series shape"):
        a.merge(StreamingBinnedMI(bins=15).update(X))


def test_history_records_every_track_every():
    acc = StreamingBinnedMI(bins=10, track_every=500).update(X[:1234]).update(X[1234:])
    h = acc.history
    np.testing.assert_array_equal(h.n_pairs, [500, 1000, 1500])
    assert h.estimate.shape == (3, 3, 2)
    ref = StreamingBinnedMI(bins=10).update(X[:1001]).estimate()
    np.testing.assert_array_equal(h.estimate[1], ref)
    assert StreamingBinnedMI().history.n_pairs.shape == (0,)


def test_bad_input():
    with pytest.raises(ValueError, match="bins must be >= 2"):
        StreamingBinnedMI(bins=1)
    with pytest.raises(ValueError, match=r"value_range must be increasing \(low < high\)"):
        StreamingBinnedMI(value_range=(1, -1))
    with pytest.raises(ValueError, match="value_range must be a pair"):
        StreamingBinnedMI(value_range=(0, 1, 2))
    with pytest.raises(TypeError, match="range"):  # its name up to 0.2.0 (issue 10)
        StreamingBinnedMI(range=(-1, 1))
    with pytest.raises(ValueError, match="lag"):
        StreamingBinnedMI(lag=0)
    with pytest.raises(ValueError, match="track_every"):
        StreamingBinnedMI(track_every=0)
    acc = StreamingBinnedMI()
    with pytest.raises(ValueError, match="no data"):
        _ = acc.joint_counts
    with pytest.raises(ValueError, match="chunk must be finite"):
        acc.update([0.1, np.nan])
    acc.update(np.zeros((5, 2)))
    with pytest.raises(ValueError, match="series shape"):
        acc.update(np.zeros((5, 3)))
    with pytest.raises(ValueError, match="no pairs"):
        StreamingBinnedMI().update([0.3]).estimate()
    with pytest.raises(ValueError, match="clamp=False"):
        StreamingBinnedMI(clamp=False).update([0.0, 1.5])
    with pytest.raises(ValueError, match="axis"):
        acc.estimate(axis=2)


def test_value_is_the_old_name_of_estimate():
    # issue 20 sec. 4: one verb for an estimate; value() still works, warned
    acc = StreamingBinnedMI(bins=4).update(np.tile([0.1, 0.9], 50))
    with pytest.warns(DeprecationWarning, match="renamed estimate"):
        old = acc.value()
    assert old == acc.estimate()
