"""Estimator-specific tests: peers (scikit-learn), brute force, bias corrections."""

import importlib
import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.special import digamma

from predinfo_theory.exceptions import DegenerateCovarianceWarning
from predinfo_theory.information import KSG, Binned, Gaussian, ShortSeriesWarning
from predinfo_theory.information.ksg import count_strictly_closer_1d

sk_mi = importlib.import_module("sklearn.feature_selection._mutual_info")
sk_metrics = importlib.import_module("sklearn.metrics")


def _pair(n, seed, a=0.5):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    return x, a * x + rng.standard_normal(n)


def _quiet(fn, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortSeriesWarning)
        return fn(*args, **kw)


def _ksg_brute(x, y, k, theiler=0):
    """KSG algorithm 1 by brute force, O(n^2): an independent route."""
    x, y = x.reshape(len(x), -1), y.reshape(len(y), -1)
    n = len(x)
    z = np.hstack([x, y])
    t = np.arange(n)
    psi = 0.0
    for i in range(n):
        ok = np.abs(t - i) > theiler
        e = np.sort(np.max(np.abs(z - z[i]), axis=1)[ok])[k - 1]
        nx = np.sum((np.max(np.abs(x - x[i]), axis=1) < e) & ok)
        ny = np.sum((np.max(np.abs(y - y[i]), axis=1) < e) & ok)
        psi += digamma(nx + 1) + digamma(ny + 1)
    return digamma(k) + digamma(n) - psi / n


# ---------------------------------------------------------------- KSG
@pytest.mark.parametrize("n, k, seed", [(60, 1, 0), (500, 4, 1), (3000, 4, 2), (2000, 10, 3)])
def test_ksg_matches_sklearn_compute_mi_cc(n, k, seed):
    # sklearn's own KSG (no jitter at this level) in nats, clipped at 0
    x, y = _pair(n, seed)
    ours = max(_quiet(KSG(k).estimate, x, y, base=math.e), 0.0)
    assert ours == pytest.approx(sk_mi._compute_mi_cc(x, y, k), abs=1e-10)


def test_ksg_matches_sklearn_near_zero_clip():
    rng = np.random.default_rng(4)
    x, y = rng.standard_normal((2, 400))
    ours = KSG(4).estimate(x, y, base=math.e)
    assert max(ours, 0.0) == pytest.approx(sk_mi._compute_mi_cc(x, y, 4), abs=1e-10)


@pytest.mark.parametrize("dx, dy, k, theiler", [(2, 1, 3, 0), (1, 2, 4, 0), (2, 2, 2, 0),
                                                (1, 1, 4, 3), (2, 1, 3, 2)])
def test_ksg_matches_brute_force(dx, dy, k, theiler):
    rng = np.random.default_rng(10 * dx + dy + theiler)
    x = rng.standard_normal((250, dx))
    y = x[:, :1] * 0.7 + rng.standard_normal((250, dy))
    ours = _quiet(KSG(k, theiler).estimate, x, y, base=math.e)
    assert ours == pytest.approx(_ksg_brute(x, y, k, theiler), abs=1e-12)


@given(hnp.arrays(np.float64, st.integers(2, 60), elements=st.integers(-8, 8).map(lambda v: v / 4)),
       st.integers(0, 2**32 - 1))
def test_count_strictly_closer_1d_with_ties(v, seed):
    # values on a coarse grid: many ties and boundary points at exactly eps
    eps = np.random.default_rng(seed).integers(0, 6, size=v.size) / 4
    brute = np.array([np.sum(np.abs(v - v[i]) < eps[i]) - (eps[i] > 0) for i in range(v.size)])
    np.testing.assert_array_equal(count_strictly_closer_1d(v, eps), brute)


def test_ksg_validation():
    x, y = _pair(10, 5)
    with pytest.raises(ValueError, match="k must be < the number of samples n = 10, got 10"):
        KSG(k=10).estimate(x, y)
    with pytest.raises(ValueError, match="theiler"):
        KSG(k=4, theiler=3).estimate(x, y)
    with pytest.raises(ValueError, match="k must be >= 1"):
        KSG(k=0)
    with pytest.raises(ValueError, match="theiler must be >= 0"):
        KSG(theiler=-1)


# ---------------------------------------------------------------- Binned
@pytest.mark.parametrize("est", [Binned(bins=30), Binned(bins=12, value_range=(-2, 2)),
                                 Binned(bins=7, value_range=(-1, 1))])
def test_binned_matches_sklearn_mutual_info_score_on_bin_labels(est):
    x, y = _pair(5000, 6)
    lx = est.digits(x[:, None])[:, 0]
    ly = est.digits(y[:, None])[:, 0]
    assert np.all(np.diff(np.sort(lx)) >= 0) and lx.max() < est.bins
    ref = sk_metrics.mutual_info_score(lx, ly)  # nats
    assert est.estimate(x, y, base=math.e) == pytest.approx(ref, abs=1e-12)


def test_binned_labels_match_histogram_edges():
    # independent route: np.histogram's bin assignment (equal bins over the data range)
    x, _ = _pair(3000, 7)
    edges = np.histogram_bin_edges(x, bins=30)
    ref = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, 29)
    mism = np.flatnonzero(Binned(30).digits(x[:, None])[:, 0] != ref)
    # at most round-off disagreements exactly at an edge
    assert mism.size <= 2 and all(np.min(np.abs(edges - x[i])) < 1e-12 for i in mism)


def test_binned_clamp_and_strict_range():
    x = np.array([-5.0, -1.0, -0.99, 0.0, 0.99, 1.0, 5.0])
    d = Binned(bins=4, value_range=(-1, 1)).digits(x[:, None])[:, 0]
    np.testing.assert_array_equal(d, [0, 0, 0, 2, 3, 3, 3])
    with pytest.raises(ValueError, match=r"x must lie in range \[-1.0, 1.0\]"):
        Binned(bins=4, value_range=(-1, 1), clamp=False).estimate(x, x)


def test_binned_multidim_sparse_equals_dense_route():
    rng = np.random.default_rng(8)
    x = rng.standard_normal((3000, 3))
    y = x[:, :2] + 0.5 * rng.standard_normal((3000, 2))
    est = Binned(bins=25)  # 25^3 * 25^2 joint cells: sparse counting
    lx = est.digits(x) @ (25 ** np.arange(3))
    ly = est.digits(y) @ (25 ** np.arange(2))
    ref = sk_metrics.mutual_info_score(lx, ly)
    assert _quiet(est.estimate, x, y, base=math.e) == pytest.approx(ref, abs=1e-12)
    loc = _quiet(est.local, x, y, base=math.e)
    assert loc.mean() == pytest.approx(ref, abs=1e-12)


def _discrete_pair(n, rng):
    """x uniform on 8 values; y = x w.p. 1/2 else uniform: I = H(Y) - H(Y|X) exactly."""
    x = rng.integers(0, 8, n)
    y = np.where(rng.random(n) < 0.5, x, rng.integers(0, 8, n))
    p_same = 0.5 + 0.5 / 8
    h_cond = -(p_same * math.log2(p_same) + 7 * (0.5 / 8) * math.log2(0.5 / 8))
    return x + 0.5, y + 0.5, 3.0 - h_cond


def test_miller_madow_reduces_bias():
    # n = 1000 samples in 64 cells: plug-in bias ~ (7*7)/(2*1000*ln2) = 0.035 bits
    rng = np.random.default_rng(9)
    plain, mm = [], []
    for _ in range(100):
        x, y, truth = _discrete_pair(1000, rng)
        est = Binned(bins=8, value_range=(0, 8))
        plain.append(_quiet(est.estimate, x, y) - truth)
        mm_est = Binned(bins=8, value_range=(0, 8), miller_madow=True)
        mm.append(_quiet(mm_est.estimate, x, y) - truth)
    bias_plain, bias_mm = np.mean(plain), np.mean(mm)
    # sd of each mean over 100 replicates ~ 0.047 / 10 = 0.005 bits
    assert 0.02 < bias_plain < 0.05  # first-order theory 0.035 bits
    assert abs(bias_mm) < 0.5 * bias_plain  # MM leaves O(1/N^2) + noise (measured -0.004)


def test_shuffle_bias_matches_first_order_theory_and_is_deterministic():
    x, y = _pair(4000, 10, a=0.0)
    est = Binned(bins=10)
    b = est.shuffle_bias(x, y, 30, rng=3)
    expected = 81 / (2 * 4000 * math.log(2))  # (m-1)^2 / (2N) nats -> bits: 0.0146
    assert b == pytest.approx(expected, rel=0.2)  # sd of the 30-shuffle mean ~ 5 %
    assert b == est.shuffle_bias(x, y, 30, rng=3)
    assert est.shuffle_bias(x, y, 30, rng=3, base=math.e) == pytest.approx(b * math.log(2))


def test_binned_validation():
    with pytest.raises(ValueError, match="bins must be >= 2, got 1"):
        Binned(bins=1)
    with pytest.raises(ValueError, match="bins must be an integer"):
        Binned(bins=2.5)
    with pytest.raises(ValueError, match=r"value_range must be increasing \(low < high\)"):
        Binned(value_range=(0, 0))
    with pytest.raises(TypeError, match="range"):  # its name up to 0.2.0 (issue 10)
        Binned(range=(-1, 1))
    with pytest.raises(ValueError, match="miller_madow must be a bool"):
        Binned(miller_madow="yes")
    with pytest.raises(ValueError, match="n_shuffles"):
        Binned().shuffle_bias([1, 2], [1, 2], 0)


def test_binned_constant_input_gives_zero():
    x = np.zeros(1000)
    y = np.random.default_rng(0).standard_normal(1000)
    assert _quiet(Binned(bins=4).estimate, x, y) == 0.0


# ---------------------------------------------------------------- Gaussian
def test_gaussian_local_values_closed_form():
    # bivariate normal with the sample's correlation r (ML): the local MI is
    # -1/2 ln(1-r^2) - (u^2 - 2 r u v + v^2) / (2 (1-r^2)) + (u^2 + v^2)/2 (standardised u, v)
    x, y = _pair(2000, 11)
    u = (x - x.mean()) / x.std()
    v = (y - y.mean()) / y.std()
    r = np.mean(u * v)
    ref = (-0.5 * np.log(1 - r**2) - (u**2 - 2 * r * u * v + v**2) / (2 * (1 - r**2))
           + (u**2 + v**2) / 2)
    np.testing.assert_allclose(Gaussian().local(x, y, base=math.e), ref, atol=1e-10)


def test_gaussian_multivariate_truth():
    # y = x1 + x2 + e with x1, x2, e iid N(0,1): I(X; Y) = 1/2 log2(var y / var e) = 1/2 log2 3
    rng = np.random.default_rng(12)
    x = rng.standard_normal((40000, 2))
    y = x.sum(axis=1) + rng.standard_normal(40000)
    # sd of the estimate ~ 0.005 bits at this n
    assert Gaussian().estimate(x, y) == pytest.approx(0.5 * math.log2(3), abs=0.02)


def test_gaussian_degenerate_inputs():
    x, _ = _pair(100, 13)
    with pytest.warns(DegenerateCovarianceWarning):
        assert Gaussian().estimate(x, 2 * x + 1) == math.inf
    with pytest.raises(ValueError, match="x must not be constant"):
        Gaussian().estimate(np.ones(100), x)
    with pytest.raises(ValueError, match="y must have a non-singular covariance"):
        Gaussian().estimate(x, np.column_stack([x, 2 * x]))


def test_ksg_refuses_duplicated_samples():
    # each value 10 times > k = 4: k-th neighbour distance 0; the digamma sums would give
    # psi(4) + psi(200) - 2 psi(10) = 3.1 nats for 4.3 bits of true MI: refused instead
    x = np.repeat(np.arange(20.0), 10)
    with pytest.raises(ValueError, match="exact duplicates"):
        KSG(4).estimate(x, x)


def test_binned_rejects_unbinnable_range():
    with pytest.raises(ValueError, match="x must have a finite range"):
        Binned().estimate([-1e308, 1e308, 0.0], [1.0, 2.0, 3.0])
