"""The measures of information dynamics: a conformance harness over (measure, estimator).

Every measure with every estimator that answers its query: base / units, local values
averaging to the estimate, determinism, the permutation test (a dependent case is
significant and the null is reproducible from the seed), trials pooled without crossing
boundaries; then analytic truth (Gaussian closed forms for transfer entropy, AIS and the
entropy rate) and the embedding conventions (k, l, tau, lag).
"""

import math
import warnings

import numpy as np
import pytest

from predinfo_theory.exceptions import DegenerateCovarianceWarning
from predinfo_theory.information import (
    KSG,
    ActiveInformationStorage,
    Binned,
    ConditionalEntropy,
    ConditionalMutualInformation,
    Discrete,
    Entropy,
    EntropyRate,
    Gaussian,
    KozachenkoLeonenko,
    PredictiveInformation,
    ShortSeriesWarning,
    TransferEntropy,
    transfer_entropy,
)


@pytest.fixture(autouse=True)
def _quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortSeriesWarning)
        yield


def _coupled(n, seed, discrete=False):
    """x AR(1) driving y: y_{t+1} = 0.5 y_t + 0.6 x_t + noise (binarised if discrete)."""
    rng = np.random.default_rng(seed)
    x = np.zeros(n)
    y = np.zeros(n)
    e = rng.standard_normal((n, 2))
    for t in range(1, n):
        x[t] = 0.6 * x[t - 1] + e[t, 0]
        y[t] = 0.5 * y[t - 1] + 0.6 * x[t - 1] + e[t, 1]
    if discrete:
        return (x > 0).astype(int), (y > 0).astype(int)
    return x, y


XC, YC = _coupled(800, 0)
XD, YD = _coupled(3000, 1, discrete=True)

# (id, definition, which data, permutation tail matters, estimators)
MEASURES = [
    ("te", TransferEntropy(k=1, l=1), "pair"),
    ("te-k2-l2-tau2", TransferEntropy(k=2, l=2, tau=2), "pair"),
    ("te-lag2", TransferEntropy(k=1, l=2, lag=2), "pair"),
    ("ais", ActiveInformationStorage(k=2), "one"),
    ("entropy-rate", EntropyRate(k=2), "one"),
    ("pi", PredictiveInformation(2, 2), "one"),
    ("cmi", ConditionalMutualInformation(), "triple"),
    ("cond-entropy", ConditionalEntropy(), "xy"),
    ("entropy", Entropy(), "x"),
]
ESTIMATORS = [("discrete", Discrete()), ("discrete-mm", Discrete(miller_madow=True)),
              ("binned", Binned(bins=4)), ("gaussian", Gaussian()), ("ksg", KSG(4)),
              ("ksg2", KSG(4, algorithm=2)), ("kl", KozachenkoLeonenko(4))]


def _args(data, discrete):
    x, y = (XD, YD) if discrete else (XC, YC)
    return {"pair": (x, y), "one": (y,), "triple": (x[:-1], y[1:], y[:-1]),
            "xy": (y[1:], x[:-1]), "x": (y,)}[data]


def _combos():
    for mid, d, data in MEASURES:
        kind = d.kind
        for eid, est in ESTIMATORS:
            if kind not in est.kinds:
                continue
            yield pytest.param(d, data, est, id=f"{mid}-{eid}")


@pytest.mark.parametrize("definition, data, est", list(_combos()))
def test_measure_conformance(definition, data, est):
    args = _args(data, isinstance(est, Discrete))
    value = definition.estimate(*args, est)
    assert isinstance(value, float) and math.isfinite(value)
    # base: the same estimate in nats is ln 2 times the bits
    nats = type(definition)(**{**_fields(definition), "base": math.e}).estimate(*args, est)
    assert nats == pytest.approx(value * math.log(2), rel=1e-12, abs=1e-15)
    # local values: one per embedded sample, mean = estimate (exact identities)
    loc = definition.local(*args, est)
    assert loc.ndim == 1 and np.all(np.isfinite(loc))
    assert loc.mean() == pytest.approx(value, abs=1e-9)
    # determinism
    assert definition.estimate(*[np.copy(a) for a in args], est) == value
    if hasattr(definition, "significance"):
        res = definition.significance(*args, est, 9, rng=3)
        again = definition.significance(*args, est, 9, rng=3)
        np.testing.assert_array_equal(res.null_distribution, again.null_distribution)
        assert res.estimate == value and res.unit == "bit"
        # every measure here is far from its null (x drives y, y has memory): p = 1/10
        assert res.p_value == pytest.approx(1 / 10)


def _fields(definition):
    return {k: getattr(definition, k) for k in definition.__dataclass_fields__}


def test_trials_never_pair_across_boundaries():
    # two trials whose concatenation would pair the end of one with the start of the next
    a = np.array([0, 1] * 20)
    b = np.array([1, 1, 0, 0] * 10)
    ais = ActiveInformationStorage(k=1)
    pooled_locals = ais.local([a, b], "discrete", trials=True)
    assert pooled_locals.size == (a.size - 1) + (b.size - 1)
    # reference: the pairs of each trial, pooled by hand
    past = np.concatenate([a[:-1], b[:-1]])
    nxt = np.concatenate([a[1:], b[1:]])
    ref = Discrete().local(past, nxt)
    np.testing.assert_allclose(pooled_locals, ref, atol=1e-14)
    # array form (n_steps, n_trials) == list form; multivariate trials (n, n_trials, dim)
    arr = np.column_stack([a, b])
    assert ais.estimate(arr, "discrete", trials=True) == ais.estimate([a, b], "discrete",
                                                                      trials=True)
    x3 = np.stack([arr, 1 - arr], axis=2)
    assert ActiveInformationStorage(1).estimate(x3, "discrete", trials=True) == \
        pytest.approx(ais.estimate(arr, "discrete", trials=True), abs=1e-12)
    # trials of different lengths are fine; Binned bins all trials on one common range
    tr = [XC[:300], XC[300:550], XC[550:]]
    v = EntropyRate(1).estimate(tr, Binned(bins=6), trials=True)
    dig = Binned(bins=6).digits(XC[:, None])
    blocks_n = np.concatenate([d[1:] for d in np.split(dig, [300, 550])])
    blocks_p = np.concatenate([d[:-1] for d in np.split(dig, [300, 550])])
    from predinfo_theory.information import conditional_entropy
    assert v == pytest.approx(conditional_entropy(blocks_n, blocks_p, "discrete"), abs=1e-12)


def test_embedding_conventions_k_l_tau_lag():
    # y copies x with a delay of 3 steps: only lag u = 3 carries the bit
    x = np.random.default_rng(4).integers(0, 2, 4000)
    y = np.roll(x, 3)
    for u in (1, 2, 4):
        assert transfer_entropy(x, y, 1, 1, "discrete", lag=u) < 0.01
    assert transfer_entropy(x, y, 1, 1, "discrete", lag=3) == pytest.approx(1.0, abs=0.01)
    # source history l = 3 with tau = 1 reaches back to lag 3 (offsets -2, -1, 0 at u = 1)
    assert transfer_entropy(x, y, 1, 3, "discrete") == pytest.approx(1.0, abs=0.02)
    # tau = 2, l = 2: offsets -2, 0 at u = 1 miss lag 3 (offset -2 is lag 3: they hit it)
    assert transfer_entropy(x, y, 1, 2, "discrete", tau=2) == pytest.approx(1.0, abs=0.02)
    assert transfer_entropy(x, y, 1, 2, "discrete", tau=3) < 0.01  # offsets -3, 0: lags 4, 1
    # the embedded rows: TE(k=2, l=1, tau=2, u=2) on 20 steps has 20 - 3 rows
    te = TransferEntropy(k=2, l=1, tau=2, lag=2)
    assert te.local(x[:20], y[:20], "discrete").size == 17
    assert te.embedding_spec() == ("cmi", [("source", [-1]), ("target", [1]),
                                           ("target", [-2, 0])])


def test_gaussian_closed_forms_of_information_dynamics():
    # y_{t+1} = 0.5 y_t + 0.6 x_t + eta, x AR(1) 0.6, unit noises.  With (X_t, Y_t) known
    # the residual variance of Y_{t+1} is 1; knowing Y_t only it is 1 + 0.36 var(X_t | Y_t).
    # var(X) = 1/(1-0.36); cov(X_t, Y_t) and var(Y) from the stationary Lyapunov equation
    import scipy.linalg

    a = np.array([[0.6, 0.0], [0.6, 0.5]])
    s = scipy.linalg.solve_discrete_lyapunov(a, np.eye(2))
    var_x_given_y = s[0, 0] - s[0, 1] ** 2 / s[1, 1]
    te_exact = 0.5 * math.log2(1 + 0.36 * var_x_given_y)
    x, y = _coupled(40000, 7)
    # Gaussian estimator at n = 4e4: sd ~ 0.004 bits (measured over 20 seeds)
    assert transfer_entropy(x, y, estimator=Gaussian()) == pytest.approx(te_exact, abs=0.02)
    assert transfer_entropy(y, x, estimator=Gaussian()) == pytest.approx(0.0, abs=0.005)
    # entropy rate of x (AR(1)): 1/2 log2(2 pi e) for every k (paper eq. 19 with sigma = 1)
    for k in (1, 3):
        assert EntropyRate(k).estimate(x, Gaussian()) == pytest.approx(
            0.5 * math.log2(2 * math.pi * math.e), abs=0.02)
    # AIS of x (Markov): the one-step MI -1/2 log2(1 - 0.36) for every k (paper eq. 17)
    assert ActiveInformationStorage(3).estimate(x, Gaussian()) == pytest.approx(
        -0.5 * math.log2(0.64), abs=0.02)


def test_gaussian_covariance_input_and_drop_redundant():
    cov = np.array([[1.0, 0.5, 0.2], [0.5, 1.0, 0.3], [0.2, 0.3, 1.0]])
    # I(X;Y|Z) from the partial correlation: -1/2 log2(1 - rho_{xy.z}^2)
    rho = (0.5 - 0.2 * 0.3) / math.sqrt((1 - 0.04) * (1 - 0.09))
    assert Gaussian.mi_from_covariance(cov, [0], [1], [2]) == pytest.approx(
        -0.5 * math.log2(1 - rho * rho), rel=1e-13)
    assert Gaussian.entropy_from_covariance(4 * np.eye(2)) == pytest.approx(
        math.log2(2 * math.pi * math.e * 4), rel=1e-13)
    assert Gaussian.entropy_from_covariance(cov, [0], [1, 2], base=math.e) == pytest.approx(
        0.5 * math.log(2 * math.pi * math.e * np.linalg.det(cov) / np.linalg.det(
            cov[1:, 1:])), rel=1e-13)
    # a redundant column (x2 = 2 x1) and a constant one: refused, or dropped with a warning
    rng = np.random.default_rng(8)
    x1 = rng.standard_normal(3000)
    y = x1 + rng.standard_normal(3000)
    x = np.column_stack([x1, 2 * x1, np.ones(3000)])
    with pytest.raises(ValueError, match="x must have a non-singular covariance"):
        Gaussian().estimate(x[:, :2], y)
    with pytest.raises(ValueError, match="x must not be constant"):
        Gaussian().estimate(x[:, [0, 2]], y)
    with pytest.warns(UserWarning, match=r"x\[1\] \(linear combination.*x\[2\] \(constant"):
        dropped = Gaussian(drop_redundant=True).estimate(x, y)
    assert dropped == pytest.approx(Gaussian().estimate(x1, y), abs=1e-12)
    singular = np.array([[1.0, 1.0], [1.0, 1.0]])
    with pytest.warns(UserWarning, match="dropped"):
        assert Gaussian.entropy_from_covariance(singular, drop_redundant=True) == \
            pytest.approx(0.5 * math.log2(2 * math.pi * math.e), rel=1e-13)
    with pytest.warns(DegenerateCovarianceWarning):
        assert Gaussian.mi_from_covariance(singular, [0], [1]) == math.inf
    with pytest.raises(ValueError, match="cov must be symmetric"):
        Gaussian.mi_from_covariance([[1, 0.2], [0.1, 1]], [0], [1])
    with pytest.raises(ValueError, match="y must be a non-empty list of integer indices"):
        Gaussian.mi_from_covariance(cov, [0], [5])


def test_discrete_estimator_inputs():
    assert Discrete().entropy(np.array([1.0, 2.0, 3.0, 4.0] * 5)) == 2.0  # integral floats
    assert Discrete().estimate(["a", "b"] * 10, [True, False] * 10) == 1.0
    with pytest.raises(ValueError, match="x must hold integer or categorical values for "
                                         "Discrete, got 0.5"):
        Discrete().estimate([0.5, 1.0, 2.0], [0, 1, 0])
    with pytest.raises(ValueError, match="miller_madow must be a bool"):
        Discrete(miller_madow=1)
    with pytest.raises(ValueError, match="trials must be a bool"):
        ActiveInformationStorage().estimate([0, 1, 0], "discrete", trials="yes")
    with pytest.raises(ValueError, match=r"series must have more than 2 steps.*\(trial 1\)"):
        ActiveInformationStorage(k=2).estimate([[0, 1, 0, 1], [0, 1]], "discrete",
                                               trials=True)
    with pytest.raises(ValueError, match="source must have the same number of trials"):
        TransferEntropy().estimate([[0, 1, 0]], [[0, 1, 0], [1, 0, 1]], "discrete",
                                   trials=True)


def test_miller_madow_refuses_non_integer_counts():
    from predinfo_theory.information import entropy_from_counts, mi_from_counts

    assert entropy_from_counts([0.5, 0.5]) == 1.0  # plug-in on weights is fine
    with pytest.raises(ValueError, match="counts must be integer counts for miller_madow"):
        entropy_from_counts([0.5, 0.5], miller_madow=True)
    with pytest.raises(ValueError, match="joint must be integer counts for miller_madow"):
        mi_from_counts([[0.2, 0.3], [0.1, 0.4]], miller_madow=True)
    # Miller-Madow on integer counts: (m - 1)/(2N) nats added
    assert entropy_from_counts([5, 5], miller_madow=True, base=math.e) == pytest.approx(
        math.log(2) + 1 / 20)


@pytest.mark.parametrize("call, name", [
    (lambda c: Gaussian.mi_from_covariance(c, 0, [1]), "x"),            # a scalar, not a list
    (lambda c: Gaussian.mi_from_covariance(c, [0], [True]), "y"),       # a bool as an index
    (lambda c: Gaussian.mi_from_covariance(c, [0], [0]), "x, y"),       # overlapping blocks
    (lambda c: Gaussian.entropy_from_covariance(c, [0], 1), "given"),
    (lambda c: Gaussian.entropy_from_covariance(c, [0], [0]), "x, given"),  # H(X|X): not -inf
])
def test_covariance_index_lists_are_validated(call, name):
    cov = np.array([[1.0, 0.5], [0.5, 1.0]])
    with pytest.raises(ValueError, match=f"^{name} must be"):
        call(cov)
