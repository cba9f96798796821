"""Issue 22 findings 2, 6, 7 in the estimators: singular and ill-conditioned covariances,
the query protocol's arguments, choices given arrays."""

import math
import warnings

import numpy as np
import pytest

import predinfo_theory as P
from predinfo_theory.information import Gaussian

RNG = np.random.default_rng(22)
X = RNG.normal(size=400)


def test_conditional_entropy_of_an_exact_function_is_warned_minus_inf():
    # finding 2: H(X | Y) with X = Y (cov all 0.5) used to be +inf; exactly: -inf
    with pytest.warns(P.DegenerateCovarianceWarning):
        h = Gaussian.entropy_from_covariance(np.full((2, 2), 0.5), x=[0], given=[1])
    assert h == -math.inf


def test_mi_of_x_with_itself_is_a_warned_plus_inf():
    with pytest.warns(P.DegenerateCovarianceWarning, match="singular"):
        assert P.mutual_information(X, X, "gaussian") == math.inf
    with pytest.warns(P.DegenerateCovarianceWarning):
        assert P.mutual_information(X, 2 * X + 1, "gaussian") == math.inf


@pytest.mark.parametrize("eps", [1e-11, 5e-11])
def test_ill_conditioned_covariance_is_an_error_not_a_rounding_entropy(eps):
    # smallest correlation eigenvalue ~eps: log det would be rounding (the -12.4 bit case)
    cov = np.full((2, 2), 0.5)
    cov[0, 0] += eps
    with pytest.raises(ValueError, match="ill-conditioned"):
        Gaussian.entropy_from_covariance(cov)
    with pytest.raises(ValueError, match="ill-conditioned"):
        Gaussian.mi_from_covariance(cov, [0], [1])


def test_well_conditioned_covariance_keeps_its_exact_value():
    rho = 0.6
    cov = np.array([[1.0, rho], [rho, 1.0]])
    assert math.isclose(Gaussian.mi_from_covariance(cov, [0], [1]),
                        -0.5 * math.log2(1 - rho ** 2), rel_tol=1e-13)
    # H(X | Y) = 1/2 log2(2 pi e (1 - rho^2)) for unit variances
    assert math.isclose(Gaussian.entropy_from_covariance(cov, x=[0], given=[1]),
                        0.5 * math.log2(2 * math.pi * math.e * (1 - rho ** 2)), rel_tol=1e-13)


def test_no_gaussian_entropy_is_rounding_noise_near_singularity():
    # sweep the smallest eigenvalue down to 0: every finite answer is the exact value
    for eps in 10.0 ** -np.arange(1, 17):
        cov = np.array([[1.0, 1.0 - eps], [1.0 - eps, 1.0]])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", P.DegenerateCovarianceWarning)
            try:
                h = Gaussian.entropy_from_covariance(cov)
            except ValueError:
                continue
        exact = 0.5 * math.log2((2 * math.pi * math.e) ** 2 * (1 - (1 - eps) ** 2))
        assert math.isclose(h, exact, rel_tol=1e-6, abs_tol=1e-6), eps


@pytest.mark.parametrize("est", [P.KSG(), P.Gaussian(), P.Binned(), P.Discrete()])
@pytest.mark.parametrize("kind, blocks, name", [
    ("nope", None, "kind"), (np.array(["mi"]), None, "kind"), (None, None, "kind"),
    ("mi", "x", "blocks"), ("mi", 1.0, "blocks"), ("mi", [np.ones((10, 1))], "blocks"),
    ("mi", [np.ones((10, 1)), np.ones((9, 1))], "blocks"),
    ("mi", [np.ones((10, 1)), np.full((10, 1), np.nan)], "blocks"),
    ("mi", [np.ones((10, 1)), np.ones((10, 1)) + 1j], "blocks"),
    ("mi", [np.ones((10, 1)), np.ones((10, 1, 1))], "blocks"),
])
def test_query_validates_kind_and_blocks(est, kind, blocks, name):
    # finding 7: KSG.query raised a bare KeyError
    if blocks is None:
        blocks = [np.ones((10, 1)), np.ones((10, 1))]
    for method in (est.query, est.local_query):
        with pytest.raises(ValueError, match=name):
            method(kind, blocks)


def test_query_on_prepared_blocks_matches_estimate():
    y = X + RNG.normal(size=X.size)
    est = P.KSG()
    assert est.query("mi", [X[:, None], y[:, None]]) == est.estimate(X, y)


def test_binned_digits_of_a_denormal_range_do_not_overflow():
    # found by the widened fuzz: b / width overflowed for a denormal width
    x = np.linspace(-1, 1, 300) * 5e-324 * 4
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        digits = P.Binned(bins=4).digits(x[:, None])
    assert digits.min() == 0 and digits.max() == 3


@pytest.mark.parametrize("what", [1, "", ["mi"]])
def test_query_what_must_be_a_name(what):
    with pytest.raises(ValueError, match="what"):
        P.KSG().query("mi", [X[:, None], X[::-1, None]], what=what)


def test_shuffles_and_permutations_are_capped_up_front():
    with pytest.raises(P.WorkTooLargeError, match="n_shuffles"):
        P.Binned().shuffle_bias(X, X, n_shuffles=10**12, rng=1)
    with pytest.raises(ValueError, match="progress"):
        P.permutation_test(X, X[::-1], "gaussian", 5, rng=1, progress=1)
    res = P.TransferEntropy(1, 1).significance(X, X[::-1], "gaussian", 5, rng=1,
                                               progress=False)
    assert 0 < res.p_value <= 1
