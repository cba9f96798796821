"""Definitions (MutualInformation, PredictiveInformation), the functional API, significance."""

import math

import numpy as np
import pytest
from scipy.signal import lfilter

import predinfo_theory as pt
from predinfo_theory.information import (
    KSG,
    Binned,
    Gaussian,
    MutualInformation,
    PredictiveInformation,
    ShortSeriesWarning,
    StreamingBinnedMI,
    mutual_information,
    permutation_test,
    predictive_information,
)


def ar1(c, n, seed, d=1):
    """Stationary Gaussian AR(1) x_{t+1} = c x_t + xi_{t+1}, xi ~ N(0, 1) (paper eqs 11-14)."""
    e = np.random.default_rng(seed).standard_normal((n, d))
    e[0] /= math.sqrt(1 - c * c)  # start in the stationary law N(0, 1/(1-c^2))
    return lfilter([1.0], [1.0, -c], e, axis=0)[:, 0] if d == 1 else lfilter(
        [1.0], [1.0, -c], e, axis=0)


def pi_ar1(c):
    # Markov chain: I(past_k; future_l) = I(X_t; X_{t+1}) = -1/2 log2(1 - c^2) (eq. 17)
    return -0.5 * math.log2(1 - c * c)


X08 = ar1(0.8, 20000, 0)


@pytest.mark.parametrize("past", [1, 2, 3])
@pytest.mark.parametrize("future", [1, 2, 3])
def test_predictive_information_ar1_gaussian(past, future):
    # sd of the Gaussian estimate at n = 2e4 measured 0.008 bits (c = 0.8): tol ~ 4 sd
    est = predictive_information(X08, past, future, "gaussian")
    assert est == pytest.approx(pi_ar1(0.8), abs=0.035)


@pytest.mark.parametrize("past, future", [(1, 1), (2, 2), (3, 3), (1, 3), (3, 1)])
def test_predictive_information_ar1_ksg(past, future):
    # KSG at n = 5000: sd 0.01-0.03 bits, bias down to -0.04 in 6 dimensions (measured)
    x = ar1(0.6, 5000, 1)
    assert predictive_information(x, past, future, KSG()) == pytest.approx(pi_ar1(0.6), abs=0.08)


def test_predictive_information_two_channels_adds():
    # two independent AR(1) channels (the robot's two wheels): PI adds up
    x = np.column_stack([ar1(0.8, 20000, 2), ar1(0.5, 20000, 3)])
    value = predictive_information(x, 2, 1, Gaussian())
    assert value == pytest.approx(pi_ar1(0.8) + pi_ar1(0.5), abs=0.04)


def test_binned_pi_equals_streaming_one_step_mi():
    # two routes to the paper's measurement (30 bins on [-1, 1], clamped): identical counts
    x = np.tanh(1.05 * ar1(0.5, 30000, 4) * 0.3)
    stream = StreamingBinnedMI(bins=30, value_range=(-1, 1)).update(x).estimate()
    batch = predictive_information(x, 1, 1, Binned(bins=30, value_range=(-1, 1)))
    assert batch == pytest.approx(stream, abs=1e-12)


def test_binned_pi_bins_the_series_once():
    # Binned embeds the bin numbers of the whole series: equal to MI of embedded digits
    x = ar1(0.7, 3000, 5)
    est = Binned(bins=6)
    pb, fb = PredictiveInformation(2, 2).embed(est.digits(x[:, None]).astype(float))
    with pytest.warns(ShortSeriesWarning):  # 6^4 joint cells need 6480 samples
        ref = Binned(bins=6, value_range=(-0.5, 5.5)).estimate(pb, fb)
    with pytest.warns(ShortSeriesWarning) as rec:
        assert predictive_information(x, 2, 2, est) == pytest.approx(ref, abs=1e-12)
    assert rec[0].filename == __file__  # the warning points at the caller


def test_embed_layout():
    x = np.arange(12.0).reshape(6, 2)
    pb, fb = PredictiveInformation(past=2, future=2).embed(x)
    np.testing.assert_array_equal(pb, [[0, 1, 2, 3], [2, 3, 4, 5], [4, 5, 6, 7]])
    np.testing.assert_array_equal(fb, [[4, 5, 6, 7], [6, 7, 8, 9], [8, 9, 10, 11]])


def test_definitions_units_and_objects():
    assert MutualInformation().unit == "bit"
    assert MutualInformation(base=math.e).unit == "nat"
    assert PredictiveInformation(base=10).unit == "ban"
    x, y = ar1(0.8, 4000, 6)[:-1], ar1(0.8, 4000, 6)[1:]
    bits = MutualInformation().estimate(x, y, "gaussian")
    nats = MutualInformation(base=math.e).estimate(x, y, Gaussian())
    assert nats == pytest.approx(bits * math.log(2), rel=1e-12)
    assert mutual_information(x, y, "gaussian", base=math.e) == pytest.approx(nats, rel=1e-12)
    loc = PredictiveInformation(1, 1).local(ar1(0.8, 4000, 6), "gaussian")
    assert loc.shape == (3999,) and loc.mean() == pytest.approx(bits, abs=1e-10)


def test_string_estimators_are_the_defaults():
    x = ar1(0.8, 6000, 7)
    for name, obj in [("binned", Binned()), ("gaussian", Gaussian()), ("ksg", KSG(k=4))]:
        assert (predictive_information(x, 1, 1, name)
                == predictive_information(x, 1, 1, obj))
    assert mutual_information(x, x ** 3, "BINNED") == mutual_information(x, x ** 3, Binned(30))
    with pytest.raises(ValueError, match="estimator must be an Estimator or one of"):
        mutual_information(x, x, "histogram")
    with pytest.raises(ValueError, match="estimator"):
        predictive_information(x, 1, 1, estimator=3)


def test_public_api_lazy_names():
    for name in ["MutualInformation", "PredictiveInformation", "Binned", "Gaussian", "KSG",
                 "StreamingBinnedMI", "mutual_information", "predictive_information",
                 "permutation_test", "mi_from_counts", "entropy_from_counts"]:
        assert getattr(pt, name) is getattr(pt.information, name)


def test_validation_of_definitions():
    x = np.arange(10.0)
    with pytest.raises(ValueError, match="past must be >= 1, got 0"):
        PredictiveInformation(past=0)
    with pytest.raises(ValueError, match="future must be an integer"):
        predictive_information(x, 1, 1.5)
    with pytest.raises(ValueError, match="series must have at least past \\+ future \\+ 1"):
        predictive_information(x[:4], 2, 2)
    with pytest.raises(ValueError, match="series must be finite"):
        predictive_information(np.append(x, np.nan))
    with pytest.raises(ValueError, match="base"):
        MutualInformation(base=-1)
    with pytest.raises(ValueError, match="k must be < the number of samples n = 8, got 8"):
        predictive_information(x, 1, 2, KSG(k=8))


def test_short_series_warning_carries_estimate():
    x = ar1(0.8, 1000, 8)  # 1000 < 5 * 30^2 = 4500 samples for 30 x 30 joint bins
    with pytest.warns(ShortSeriesWarning, match="4500") as rec:
        value = predictive_information(x)
    assert rec[0].message.estimate == value and issubclass(ShortSeriesWarning, UserWarning)
    with pytest.warns(ShortSeriesWarning):
        mutual_information(x[:-1], x[1:])
    with pytest.warns(ShortSeriesWarning) as rec:
        value = predictive_information(x, 3, 3, "binned")  # 30^6 joint bins
    assert rec[0].message.min_samples == 5 * 30**6


def test_permutation_test():
    x = ar1(0.5, 600, 9)
    dep = permutation_test(x[:-1], x[1:], "gaussian", 99, rng=1)
    assert dep.p_value == 0.01 and dep.n_permutations == 99 and dep.unit == "bit"
    again = permutation_test(x[:-1], x[1:], "gaussian", 99, rng=1)
    np.testing.assert_array_equal(again.null_distribution, dep.null_distribution)
    rng = np.random.default_rng(10)
    a, b = rng.standard_normal((2, 600))
    ind = permutation_test(a, b, KSG(), 49, rng=np.random.default_rng(2))
    # under H0 the p-value is uniform on {1/50, ..., 1}; P(p <= 0.02) = 0.02 for this seed
    assert 0.02 < ind.p_value <= 1.0
    assert np.mean(ind.null_distribution) == pytest.approx(0.0, abs=0.02)  # KSG: ~unbiased
    nats = permutation_test(x[:-1], x[1:], "gaussian", 99, rng=1, base=math.e)
    np.testing.assert_allclose(nats.null_distribution, dep.null_distribution * math.log(2))
    with pytest.raises(ValueError, match="n_permutations must be >= 1"):
        permutation_test(a, b, n_permutations=0)
    with pytest.raises(ValueError, match="rng"):
        permutation_test(a, b, rng="seed")


def test_permutation_test_binned_null_is_shuffle_bias():
    rng = np.random.default_rng(11)
    a, b = rng.standard_normal((2, 5000))
    est = Binned(bins=10)
    res = permutation_test(a, b, est, 40, rng=5)
    # same permutations as shuffle_bias with the same seed -> the same mean
    assert np.mean(res.null_distribution) == pytest.approx(est.shuffle_bias(a, b, 40, rng=5),
                                                           rel=1e-12)


def test_a_measure_built_on_the_public_protocol_equals_the_library_s():
    # issue 20 sec. 3: prepare / pair, require / supports, query: no private hook needed
    from predinfo_theory.information import KSG, Binned, MutualInformation

    rng = np.random.default_rng(3)
    x = rng.standard_normal(2000)
    y = 0.6 * x + 0.8 * rng.standard_normal(2000)
    for est in (Binned(bins=8), KSG(k=4)):
        assert est.supports("mi") and est.supports("cmi") in (True, False)
        est.require("mi")
        blocks = est.pair(x, y)
        assert blocks[0].shape == (2000, 1)
        assert est.query("mi", blocks) == MutualInformation().estimate(x, y, est)
        assert est.query("mi", [est.prepare("a", x), est.prepare("b", y)]) == \
            est.estimate(x, y)
    with pytest.raises(ValueError, match="kind must be one of"):
        KSG().supports("mutual")
    with pytest.raises(ValueError, match="name must be a non-empty string"):
        KSG().prepare("", x)
