"""Cross-checks against the peers on the same data: pyinform, infomeasure, scikit-learn.

Where the algorithm is the same the values agree to round-off (asserted at 1e-10):
discrete plug-in TE / AIS / entropy rate / conditional entropy / MI with pyinform
(0.2, also on ensembles = pyinform's 2-D "initial conditions", and the local values);
discrete TE with lag, CMI and Miller-Madow entropy / MI with infomeasure (0.6,
``approach="discrete"`` / ``"miller_madow"``, base 2); KSG algorithm 1 MI and
Frenzel-Pompe CMI / TE and the Kozachenko-Leonenko entropy with infomeasure (same k,
max-norm, ``noise_level=0``; KL also Euclidean); KSG with scikit-learn (in
test_information_estimators.py).  Where the peers differ by convention the test says so.
"""

import math
import warnings

import numpy as np
import pytest

from predinfo_theory.information import (
    KSG,
    ActiveInformationStorage,
    Discrete,
    EntropyRate,
    KozachenkoLeonenko,
    ShortSeriesWarning,
    TransferEntropy,
    active_information_storage,
    conditional_entropy,
    conditional_mutual_information,
    entropy,
    entropy_rate,
    mutual_information,
    transfer_entropy,
)

pyinform = pytest.importorskip("pyinform")
im = pytest.importorskip("infomeasure")

TOL = 1e-10  # same algorithm on the same data: round-off only (measured <= 2e-15)


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortSeriesWarning)
        yield


def _driven(n, seed, states=3, flip=0.3):
    """x i.i.d. uniform on `states`; y_{t+1} = x_t, or x_t + 1 (mod states) w.p. flip."""
    rng = np.random.default_rng(seed)
    x = rng.integers(0, states, n)
    y = np.zeros(n, dtype=int)
    y[1:] = (x[:-1] + (rng.random(n - 1) < flip)) % states
    return x, y


X, Y = _driven(3000, 0)


# ---------------------------------------------------------------- pyinform
@pytest.mark.parametrize("k", [1, 2, 3])
def test_discrete_vs_pyinform(k):
    assert transfer_entropy(X, Y, k, 1, "discrete") == pytest.approx(
        pyinform.transfer_entropy(X, Y, k), abs=TOL)
    assert transfer_entropy(Y, X, k, 1, "discrete") == pytest.approx(
        pyinform.transfer_entropy(Y, X, k), abs=TOL)
    assert active_information_storage(Y, k, "discrete") == pytest.approx(
        pyinform.active_info(Y, k), abs=TOL)
    assert entropy_rate(Y, k, "discrete") == pytest.approx(pyinform.entropy_rate(Y, k),
                                                           abs=TOL)
    # pyinform.conditional_entropy(xs, ys) is H(ys | xs)
    assert conditional_entropy(Y, X, "discrete") == pytest.approx(
        pyinform.conditional_entropy(X, Y), abs=TOL)
    assert mutual_information(X, Y, "discrete") == pytest.approx(
        pyinform.mutual_info(X, Y), abs=TOL)


def test_discrete_locals_vs_pyinform():
    np.testing.assert_allclose(TransferEntropy(k=2).local(X, Y, "discrete"),
                               pyinform.transfer_entropy(X, Y, 2, local=True).ravel(),
                               rtol=0, atol=TOL)
    np.testing.assert_allclose(ActiveInformationStorage(k=2).local(Y, "discrete"),
                               pyinform.active_info(Y, 2, local=True).ravel(), rtol=0, atol=TOL)
    np.testing.assert_allclose(EntropyRate(k=2).local(Y, "discrete"),
                               pyinform.entropy_rate(Y, 2, local=True).ravel(), rtol=0, atol=TOL)


def test_ensembles_vs_pyinform_initial_conditions():
    # pyinform pools the rows of a 2-D array (n_trials, n_steps) without crossing rows;
    # ours: time-first (n_steps, n_trials) with trials=True, or a list of trials
    rng = np.random.default_rng(1)
    xs = rng.integers(0, 2, (6, 250))
    ys = np.roll(xs, 1, axis=1) ^ (rng.random((6, 250)) < 0.2)
    assert transfer_entropy(xs.T, ys.T, 2, estimator="discrete", trials=True) == \
        pytest.approx(pyinform.transfer_entropy(xs, ys, 2), abs=TOL)
    assert transfer_entropy(list(xs), list(ys), 2, estimator="discrete", trials=True) == \
        pytest.approx(pyinform.transfer_entropy(xs, ys, 2), abs=TOL)
    assert active_information_storage(ys.T, 3, "discrete", trials=True) == pytest.approx(
        pyinform.active_info(ys, 3), abs=TOL)
    assert entropy_rate(ys.T, 2, "discrete", trials=True) == pytest.approx(
        pyinform.entropy_rate(ys, 2), abs=TOL)
    np.testing.assert_allclose(
        TransferEntropy(k=2).local(xs.T, ys.T, "discrete", trials=True),
        pyinform.transfer_entropy(xs, ys, 2, local=True).ravel(), rtol=0, atol=TOL)
    # pooling is not concatenation: the concatenated series has boundary pairs
    joined = transfer_entropy(xs.ravel(), ys.ravel(), 2, estimator="discrete")
    assert abs(joined - pyinform.transfer_entropy(xs, ys, 2)) > 1e-6


# ---------------------------------------------------------------- infomeasure, discrete
def test_discrete_vs_infomeasure():
    X, Y = _driven(1000, 3)  # infomeasure's discrete TE is slow: a shorter series
    z = np.random.default_rng(2).integers(0, 2, X.size)
    assert transfer_entropy(X, Y, 2, 2, "discrete") == pytest.approx(
        im.transfer_entropy(X, Y, approach="discrete", src_hist_len=2, dest_hist_len=2,
                            base=2), abs=TOL)
    # lag u = prop_time + 1
    assert transfer_entropy(X, Y, 1, 1, "discrete", lag=3) == pytest.approx(
        im.transfer_entropy(X, Y, approach="discrete", prop_time=2, base=2), abs=TOL)
    assert conditional_mutual_information(X, Y, z, "discrete") == pytest.approx(
        im.conditional_mutual_information(X, Y, cond=z, approach="discrete", base=2), abs=TOL)
    mm = Discrete(miller_madow=True)
    assert entropy(X, mm) == pytest.approx(im.entropy(X, approach="miller_madow", base=2),
                                           abs=TOL)
    assert mutual_information(X, Y, mm) == pytest.approx(
        im.mutual_information(X, Y, approach="miller_madow", base=2), abs=TOL)
    assert entropy(Y, "discrete", base=math.e) == pytest.approx(
        im.entropy(Y, approach="discrete", base="e"), abs=TOL)


# ---------------------------------------------------------------- infomeasure, continuous
def _continuous(n, seed):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    y = 0.6 * x + 0.8 * rng.standard_normal(n)
    z = x + rng.standard_normal(n)
    return x, y, z


@pytest.mark.parametrize("k", [1, 4, 7])
def test_ksg_vs_infomeasure(k):
    x, y, z = _continuous(800, k)
    kw = dict(approach="ksg", k=k, noise_level=0, minkowski_p=np.inf, base="e")
    assert KSG(k).estimate(x, y, base=math.e) == pytest.approx(
        im.mutual_information(x, y, **kw), abs=TOL)
    assert conditional_mutual_information(x, y, z, KSG(k), base=math.e) == pytest.approx(
        im.conditional_mutual_information(x, y, cond=z, **kw), abs=TOL)
    # infomeasure's src_hist_len = l, dest_hist_len = k (target)
    kw.pop("minkowski_p")
    assert transfer_entropy(x, z, 2, 1, KSG(k), base=math.e) == pytest.approx(
        im.transfer_entropy(x, z, src_hist_len=1, dest_hist_len=2, **kw), abs=TOL)
    assert transfer_entropy(x, z, 1, 2, KSG(k), base=math.e) == pytest.approx(
        im.transfer_entropy(x, z, src_hist_len=2, dest_hist_len=1, **kw), abs=TOL)


def test_ksg_multivariate_vs_infomeasure():
    rng = np.random.default_rng(5)
    x = rng.standard_normal((600, 2))
    y = x @ [[0.5], [0.3]] + rng.standard_normal((600, 1))
    assert KSG(4).estimate(x, y, base=math.e) == pytest.approx(
        im.mutual_information(x, y, approach="ksg", k=4, noise_level=0, base="e"), abs=TOL)


@pytest.mark.parametrize("metric, p", [("max", np.inf), ("euclidean", 2)])
@pytest.mark.parametrize("d", [1, 3])
def test_kozachenko_leonenko_vs_infomeasure(metric, p, d):
    a = np.random.default_rng(6 + d).standard_normal((700, d))
    ours = entropy(a, KozachenkoLeonenko(4, metric=metric), base=math.e)
    ref = im.entropy(a, approach="kl", k=4, noise_level=0, minkowski_p=p, base="e")
    assert ours == pytest.approx(ref, abs=TOL)


def test_conventions_that_differ_from_infomeasure():
    # documented, not hidden: infomeasure's Euclidean KSG uses the norm of the stacked
    # (x, y) coordinates; KSG (and ours) the max of the marginal norms.  With 1-D
    # variables our Euclidean KSG equals the max-norm KSG, infomeasure's does not.
    x, y, _ = _continuous(500, 9)
    ours = KSG(4, metric="euclidean").estimate(x, y, base=math.e)
    assert ours == KSG(4).estimate(x, y, base=math.e)
    theirs = im.mutual_information(x, y, approach="ksg", k=4, noise_level=0, minkowski_p=2,
                                   base="e")
    assert abs(ours - theirs) > 1e-3


def test_predictive_information_and_ais_vs_infomeasure_on_the_embedded_blocks():
    # PI(k, l) is the MI of the delay-embedded past and future blocks (paper Sec. 2)
    from predinfo_theory.information import PredictiveInformation

    x, _, _ = _continuous(900, 11)
    x = np.convolve(x, [1.0, 0.6, 0.3], mode="same")  # some memory
    pb, fb = PredictiveInformation(2, 3).embed(x)
    assert PredictiveInformation(2, 3).estimate(x, KSG(4)) == pytest.approx(
        im.mutual_information(pb, fb, approach="ksg", k=4, noise_level=0, base=2), abs=TOL)
    xd = (x > 0).astype(int)
    # discrete AIS(k) = pyinform's active_info; infomeasure's MI with offset 1 is AIS(1)
    assert active_information_storage(xd, 1, "discrete") == pytest.approx(
        im.mutual_information(xd, xd, approach="discrete", offset=1, base=2), abs=TOL)


# ---------------------------------------------------------------- published values
# Expected values printed (6 decimals) in pyinform's own test suite, ELIFE-ASU/PyInform,
# test/test_transferentropy.py and test/test_activeinfo.py (binary series, bits, k = 2);
# pyinform's transfer_entropy(source, target, k): our TE(k=2, l=1) from source to target.
PYINFORM_TE = [  # (source, target, expected)
    ([1, 1, 0, 0, 1], [1, 1, 1, 0, 0], 0.666667),
    ([1, 1, 1, 0, 0], [1, 1, 0, 0, 1], 0.000000),
    ([1, 1, 0, 0, 0, 0, 0, 0, 1, 1], [0, 0, 1, 1, 1, 0, 0, 0, 0, 1], 0.500000),
    ([0, 0, 1, 1, 1, 0, 0, 0, 0, 1], [1, 1, 0, 0, 0, 0, 0, 0, 1, 1], 0.106844),
    ([0, 0, 1, 0, 1, 1, 1, 0, 1, 1], [0, 1, 0, 1, 0, 0, 1, 1, 0, 0], 0.344361),
    ([0, 1, 0, 1, 0, 0, 1, 1, 0, 0], [0, 0, 1, 0, 1, 1, 1, 0, 1, 1], 0.250000),
]
TE_XS = [[1, 1, 1, 0, 0, 1, 1, 0, 1, 0], [0, 1, 0, 1, 1, 1, 0, 0, 0, 0],
         [0, 0, 0, 1, 0, 0, 0, 1, 0, 0], [0, 0, 1, 0, 0, 0, 1, 0, 0, 1],
         [0, 0, 1, 1, 1, 1, 1, 0, 0, 0]]
TE_YS = [[0, 1, 0, 0, 0, 1, 0, 1, 1, 0], [0, 0, 0, 1, 1, 1, 0, 1, 0, 0],
         [1, 0, 1, 0, 1, 0, 0, 0, 1, 0], [0, 1, 1, 0, 1, 1, 1, 1, 1, 1],
         [0, 0, 1, 1, 0, 0, 0, 0, 0, 1]]
PYINFORM_AIS = [([1, 1, 0, 0, 1, 0, 0, 1], 0.918296), ([1, 0, 0, 0, 0, 0, 0, 0, 0], 0.0),
                ([0, 0, 1, 1, 1, 1, 0, 0, 0], 0.305958), ([1, 0, 0, 0, 0, 0, 0, 1, 1], 0.347458),
                ([0, 0, 0, 0, 0, 1, 1, 0, 0], 0.399533), ([1, 1, 1, 0, 0, 0, 0, 1, 1], 0.305958)]


@pytest.mark.parametrize("source, target, expected", PYINFORM_TE)
def test_transfer_entropy_published_by_pyinform(source, target, expected):
    assert transfer_entropy(source, target, 2, 1, "discrete") == pytest.approx(expected,
                                                                              abs=5e-7)


def test_ensemble_values_published_by_pyinform():
    xs, ys = np.array(TE_XS).T, np.array(TE_YS).T  # ours: time first
    te = TransferEntropy(k=2)
    assert te.estimate(ys, xs, "discrete", trials=True) == pytest.approx(0.091141, abs=5e-7)
    assert te.estimate(xs, ys, "discrete", trials=True) == pytest.approx(0.107630, abs=5e-7)
    assert te.estimate(ys[:, :-1], xs[:, :-1], "discrete", trials=True) == pytest.approx(
        0.134536, abs=5e-7)
    assert te.estimate(xs, xs, "discrete", trials=True) == pytest.approx(0.0, abs=5e-7)
    ais = ActiveInformationStorage(k=2)
    two = [[1, 1, 0, 0, 1, 0, 0, 1], [0, 0, 0, 1, 0, 0, 0, 1]]
    assert ais.estimate(two, "discrete", trials=True) == pytest.approx(0.459148, abs=5e-7)


@pytest.mark.parametrize("series, expected", PYINFORM_AIS)
def test_active_information_published_by_pyinform(series, expected):
    assert active_information_storage(series, 2, "discrete") == pytest.approx(expected,
                                                                             abs=5e-7)
