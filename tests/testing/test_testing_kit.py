"""The public test kit: exact values, the registry, check_estimator, hypothesis strategies."""

import math

import numpy as np
import pytest
from hypothesis import given, settings

import predinfo_theory as pt
from predinfo_theory.information import (
    KSG,
    ActiveInformationStorage,
    Binned,
    Entropy,
    EntropyRate,
    Gaussian,
    KozachenkoLeonenko,
    PredictiveInformation,
    TransferEntropy,
)
from predinfo_theory.testing import (
    EstimatorReport,
    ExactCase,
    LinearGaussian,
    TanhMap,
    ar_process,
    check_estimator,
    exact_cases,
    get_exact_case,
    register_exact_case,
)
from predinfo_theory.testing import strategies as pst


# ---------------------------------------------------------------- exact values
def test_map_exact_values_follow_the_markov_structure():
    m = TanhMap(1.5, 0.3)
    mi = pt.exact_mutual_information(1.5, 0.3)
    # Appendix A.1: every past/future length and every AIS history gives the one-step MI
    for d in (PredictiveInformation(1, 1), PredictiveInformation(3, 2),
              ActiveInformationStorage(4)):
        assert m.exact(d) == mi
    assert m.exact(EntropyRate(3)) == pytest.approx(0.5 * math.log2(2 * math.pi * math.e
                                                                    * 0.09), rel=1e-14)
    assert m.exact(Entropy()) == pt.exact_entropy(1.5, 0.3)
    assert m.exact(Entropy()) - m.exact(EntropyRate(1)) == pytest.approx(mi, abs=1e-12)
    with pytest.raises(ValueError, match="one-series measure"):
        m.exact(TransferEntropy())


def test_linear_gaussian_exact_values_are_the_closed_forms():
    # AR(1): PI(k, l) = -1/2 log2(1 - c^2) for every k, l (eq. 17); h(k) = 1/2 log2(2 pi e)
    ar1 = ar_process([0.8])
    for k, l in [(1, 1), (2, 3), (4, 1)]:
        assert ar1.exact(PredictiveInformation(k, l)) == pytest.approx(
            -0.5 * math.log2(0.36), rel=1e-12)
    assert ar1.exact(EntropyRate(2)) == pytest.approx(0.5 * math.log2(2 * math.pi * math.e),
                                                      rel=1e-12)
    # AR(2) is Markov of order 2: AIS(k) grows until k = 2, then stays
    ar2 = ar_process([0.5, 0.3])
    a1, a2, a3 = (ar2.exact(ActiveInformationStorage(k)) for k in (1, 2, 3))
    assert a1 < a2 and a3 == pytest.approx(a2, abs=1e-12)
    # AIS(2) = H(X) - h(2): 1/2 log2(var x / 1), var x from the Yule-Walker equations
    rho1 = 0.5 / (1 - 0.3)
    var = 1 / (1 - 0.5 * rho1 - 0.3 * (0.5 * rho1 + 0.3))
    assert a2 == pytest.approx(0.5 * math.log2(var), rel=1e-12)
    # VAR(1) TE x -> y equals the residual-variance formula; y -> x is 0
    case = get_exact_case("gaussian/var1/te(1,1)")
    s = case.process.sigma
    te = 0.5 * math.log2(1 + 0.36 * (s[0, 0] - s[0, 1] ** 2 / s[1, 1]))
    assert case.exact_bits == pytest.approx(te, rel=1e-12)
    assert get_exact_case("gaussian/var1/te(1,1)-reverse").exact_bits == pytest.approx(
        0.0, abs=1e-12)
    with pytest.raises(ValueError, match="spectral radius"):
        LinearGaussian([[1.0]], [[1.0]])


def test_case_samples_are_deterministic_and_have_the_embedding_shape():
    case = get_exact_case("tanh-map/bimodal/pi(2,2)")
    a = case.sample(300, rng=5)
    b = case.sample(300, rng=5)
    assert [x.shape for x in a] == [(300, 2), (300, 2)]
    np.testing.assert_array_equal(a[0], b[0])
    assert case.dims == (2, 2) and case.kind == "mi"
    assert case.exact(math.e) == pytest.approx(case.exact_bits * math.log(2))


def test_registry():
    names = [c.name for c in exact_cases()]
    assert len(names) == len(set(names)) >= 20
    assert {c.kind for c in exact_cases()} == {"mi", "cmi", "entropy", "cond_entropy"}
    assert all(c.measure == "TransferEntropy" for c in exact_cases(kind="cmi"))
    assert {c.name for c in exact_cases(tags=("map", "bimodal"))} >= {
        "tanh-map/bimodal/mi", "tanh-map/bimodal/entropy"}
    assert all(max(c.dims) == 1 for c in exact_cases(max_dim=1))
    # an extension registers its own cases (the coupled-loop TE cases will)
    proc = LinearGaussian([[0.3, 0.0], [0.4, 0.2]], np.eye(2), {"source": [0], "target": [1]})
    case = ExactCase("test/extra-te", proc, TransferEntropy(2, 1), ("extension",))
    try:
        register_exact_case(case)
        assert get_exact_case("test/extra-te") is case
        assert exact_cases(tags="extension") == (case,)
        with pytest.raises(ValueError, match="already registered"):
            register_exact_case(case)
    finally:
        from predinfo_theory.testing import exact as _exact

        _exact._REGISTRY.pop("test/extra-te", None)
    with pytest.raises(ValueError, match="name must be a registered case"):
        get_exact_case("nope")


# ---------------------------------------------------------------- check_estimator
MI_1D = exact_cases(kind="mi", max_dim=1)


def test_check_estimator_on_three_of_ours_and_sklearn():
    sk = pytest.importorskip("sklearn.feature_selection")

    def sklearn_ksg(x, y):
        return sk.mutual_info_regression(x, y[:, 0], n_neighbors=3, random_state=0)[0]

    # short series and a 0.05-bit band (the defaults, 0.025 bit at n = 4000, are tested in
    # test_testing_verdict.py); the repeats at n = 1000 are sized from 3 up to 40
    lengths, kw = (250, 1000), dict(n_repeats=3, max_repeats=40, tolerance=0.05)
    reports = {
        "ksg": check_estimator(KSG(k=3), MI_1D, lengths=lengths, **kw),
        "sklearn": check_estimator(sklearn_ksg, MI_1D, lengths=lengths, **kw,
                                   estimator_base=math.e, name="sklearn"),
        "gaussian": check_estimator(Gaussian(), MI_1D, lengths=lengths, **kw),
        "binned": check_estimator(Binned(bins=8), MI_1D, lengths=lengths,
                                  **(kw | dict(tolerance=0.02))),
    }
    for rep in reports.values():
        assert isinstance(rep, EstimatorReport)
        assert len(rep.rows) == len(MI_1D) * 2 and rep.lengths == lengths
        assert "bias within" in rep.table() and rep.verdict in ("pass", "biased",
                                                                 "inconclusive")
    # sklearn's KSG is algorithm 1 too but scales each variable to unit variance (the
    # max-norm joint neighbours change) and adds 1e-10 noise: close, not equal (<= 0.01 bits
    # over these cases, measured 2e-3)
    for r_ours, r_sk in zip(reports["ksg"].rows, reports["sklearn"].rows, strict=True):
        assert r_ours.mean == pytest.approx(r_sk.mean, abs=0.01)
    # KSG: no case biased beyond 0.05 bits at n = 1000, the non-Gaussian ones included.
    # Not all "pass": the bimodal MI (bias -0.025, sd 0.07 at n = 1000) needs ~50 repeats
    # to clear -0.05 and stays "inconclusive" at 40 (the defaults pass it at n = 4000)
    for rep in (reports["ksg"], reports["sklearn"]):
        assert rep.failures == () and set(rep.inconclusive) <= {"tanh-map/bimodal/mi"}, \
            rep.table()
    # the Gaussian estimator is right for the AR cases; on the bimodal map it is biased
    # upwards (+0.10 bits for the MI at n = 2e5, measured), and for the entropy of the
    # bimodal density by +0.27 bits: the kit catches it (what non-Gaussian truth is for)
    g = reports["gaussian"]
    assert not {"gaussian/ar1(0.8)/mi", "gaussian/ar2(0.5,0.3)/pi(1,1)"} & set(g.failures)
    assert g.row("tanh-map/bimodal/mi").bias > 0.03
    h = check_estimator(Gaussian(), ["tanh-map/bimodal/entropy", "tanh-map/unimodal/entropy"],
                        lengths=(500, 2000), n_repeats=3, tolerance=0.05)
    assert h.failures == ("tanh-map/bimodal/entropy",)
    assert h.row("tanh-map/bimodal/entropy").bias == pytest.approx(0.27, abs=0.05)
    # 8 bins: the binned MI of the unimodal map is biased by ~ +0.03 bits (discretisation
    # and (m-1)^2/2N), not passing a 0.02-bit tolerance (biased, or too noisy to tell)
    assert not reports["binned"].passed


def test_check_estimator_entropy_and_te_cases_and_convergence():
    rep = check_estimator(Gaussian(), exact_cases(tags="gaussian"), lengths=(300, 3000),
                          n_repeats=4)
    assert rep.passed  # the closed forms are the Gaussian estimator's own model
    conv = dict(rep.convergence)
    # RMSE ~ n^-1/2 for an unbiased estimator: slope -0.5 (sd of a slope from 4 repeats
    # at two lengths ~ 0.3)
    assert np.median(list(conv.values())) == pytest.approx(-0.5, abs=0.3)
    kl = check_estimator(KozachenkoLeonenko(), lengths=(400, 1600), n_repeats=3,
                         tolerance=0.12)
    assert {r.case for r in kl.rows} == {c.name for c in exact_cases()
                                         if c.kind in ("entropy", "cond_entropy")}
    assert kl.passed


def test_check_estimator_determinism_and_validation():
    a = check_estimator(Gaussian(), MI_1D[:2], lengths=(100, 200), n_repeats=2, rng=1)
    b = check_estimator(Gaussian(), MI_1D[:2], lengths=(100, 200), n_repeats=2, rng=1)
    assert a == b
    with pytest.raises(ValueError, match="lengths must be non-empty and increasing"):
        check_estimator(Gaussian(), lengths=(200, 100))
    with pytest.raises(ValueError, match="n_repeats must be >= 2"):
        check_estimator(Gaussian(), n_repeats=1)
    with pytest.raises(ValueError, match="cases must be of a kind the estimator supports"):
        check_estimator(Binned(), "tanh-map/bimodal/entropy")  # discrete vs differential
    with pytest.raises(ValueError, match="estimator must be an Estimator or a callable"):
        check_estimator(3)


@pytest.mark.parametrize("kwargs, match", [
    (dict(cases=1), "cases must be None, an ExactCase, a case name or an iterable"),
    (dict(cases="no/such/case"), "cases must name registered cases, got 'no/such/case'"),
    (dict(cases=[2.5]), "cases must hold ExactCase objects or names, got 2.5"),
    (dict(lengths=100), "lengths must be an iterable of integers, got 100"),
    (dict(lengths=None), "lengths must be an iterable of integers, got None"),
    (dict(lengths=(100, 2.5)), "lengths must be an integer, got 2.5"),
    (dict(n_repeats=10**12), "n_repeats would materialise"),
    (dict(lengths=(100, 10**13)), "lengths would materialise"),
    (dict(estimator_base=1), "estimator_base must be > 0 and != 1, got 1"),
    (dict(estimator_base=float("nan")), "estimator_base must be finite, got nan"),
    (dict(kinds="x"), "kinds must be a non-empty tuple of queries"),
    (dict(kinds=()), "kinds must be a non-empty tuple of queries"),
    (dict(kinds=None), "kinds must be a non-empty tuple of queries"),
    (dict(name=""), "name must be a non-empty string or None, got ''"),
    (dict(name=float("nan")), "name must be a non-empty string or None, got nan"),
])
def test_check_estimator_names_the_bad_argument(kwargs, match):
    # regression (the fuzz table's last known gap): TypeErrors without the argument's name,
    # 'base' for estimator_base, OverflowError for a huge n_repeats, bad kinds/name accepted
    call = dict(lengths=(100, 200), n_repeats=2) | kwargs
    with pytest.raises(ValueError, match=match):
        check_estimator(Binned(), **call)
    with pytest.raises(ValueError, match=match):  # a callable (kinds is used) too
        check_estimator(lambda x, y: 0.0, **call)


# ---------------------------------------------------------------- strategies
@settings(max_examples=15, deadline=None)
@given(pst.map_parameters())
def test_map_parameters_are_resolved_by_the_exact_numerics(params):
    c, sigma = params
    d = pt.stationary_density(c, sigma)
    assert d.error < 1e-10  # refinement error of the exact numerics
    assert 0 <= c <= 3 and 0.05 <= sigma <= 0.5


@settings(max_examples=10, deadline=None)
@given(pst.map_parameters("bimodal"), pst.map_parameters("unimodal"))
def test_regimes_are_what_they_say(bimodal, unimodal):
    # bimodal: the stationary density has a minimum at 0; unimodal: a maximum
    from predinfo_theory.transfer import stationary_density

    for (c, s), two_modes in ((bimodal, True), (unimodal, False)):
        d = stationary_density(c, s)
        mode = abs(d.nodes[np.argmax(d.values)])
        assert (mode > 0.05) == two_modes, (c, s, mode)


@settings(max_examples=5, deadline=None)
@given(pst.map_series(400, "near-bifurcation", max_mixing_time=200.0))
def test_map_series(drawn):
    c, sigma, x = drawn
    assert x.shape == (400,) and np.all(np.isfinite(x))
    assert pt.mixing_time(c, sigma) <= 200.0


@settings(max_examples=10, deadline=None)
@given(pst.ar_series(3000, order=2))
def test_ar_series_exact_pi_matches_gaussian_estimate(drawn):
    coef, x = drawn
    exact = ar_process(coef).exact(PredictiveInformation(2, 1))
    # n = 3000, 3-dimensional Gaussian estimate.  Its spread grows with the correlation: for
    # AR(1) the estimated rho has variance (1 - rho^2)/n, so by the delta method
    # sd(PI) ~ |rho| / (ln 2 sqrt((1 - rho^2) n)) <= 2**PI / (ln 2 sqrt(n)) (with
    # 1 - rho^2 = 2**(-2 PI)); measured 0.067 bit at rho = -0.9375 (300 seeds) against the
    # bound's 0.076.  Five such sd, plus 0.02 bit for the small-sample bias.
    n = len(x)
    tol = 5 * 2.0**exact / (math.log(2) * math.sqrt(n)) + 0.02
    assert pt.predictive_information(x, 2, 1, "gaussian") == pytest.approx(exact, abs=tol)


@settings(max_examples=30, deadline=None)
@given(pst.gains("unimodal", 0.3))
def test_gains_are_never_subnormal(c):
    # regression: hypothesis drew c = 1e-300, for which mixing_time raised ArpackError
    # ("starting vector is zero"); the strategy rounds gains to 1e-6
    assert c == 0.0 or c >= 1e-6
    assert pt.mixing_time(c, 0.3) >= 1.0


def test_strategies_validate():
    with pytest.raises(ValueError, match="regime must be None or one of"):
        pst.map_parameters("chaotic")
    with pytest.raises(ValueError, match="order must be 1 or 2"):
        pst.ar_coefficients(3)


@settings(max_examples=4, deadline=None)
@given(pst.map_parameters(max_mixing_time=50.0))
def test_drawn_map_parameters_as_exact_cases(params):
    # the kit's intended use: draw a process, wrap it as an ExactCase, check an estimator.
    # KSG at n = 2000: sd <= 0.05 bits on these maps (table of check_estimator), mean of 2
    # samples: sd <= 0.035; tolerance 0.15 ~ 4 sd
    c, sigma = params
    case = ExactCase(f"drawn c={c:.3f} sigma={sigma}", TanhMap(c, sigma),
                     PredictiveInformation(1, 1))
    rep = check_estimator(KSG(), case, lengths=(500, 2000), n_repeats=2, tolerance=0.15)
    assert rep.passed, rep.table()
