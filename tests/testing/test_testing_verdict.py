"""Issue 21 item 4: check_estimator's verdict accounts for its own noise.

Bias with its standard error and interval, repeats sized until the verdict is resolved,
"biased" apart from "inconclusive" (too noisy to tell), and cases wider than an estimator
accepts skipped with a message.
"""

import math
import warnings

import numpy as np
import pytest
from scipy import stats

from predinfo_theory.information import KSG, Gaussian, ShortSeriesWarning
from predinfo_theory.testing import check_estimator, exact_cases
from predinfo_theory.testing.check import _looks
from predinfo_theory.testing.report import bias_interval, repeats_to_resolve, verdict_of

GAUSS_MI = exact_cases(kind="mi", tags="gaussian")
MI = exact_cases(kind="mi")
_gauss = Gaussian()


def _shifted(estimator, shift_bits):
    """estimator's MI / CMI in bits plus a constant: a planted bias of ``shift_bits``."""
    def f(*blocks):
        kind = "mi" if len(blocks) == 2 else "cmi"
        prepared = [estimator._prepare(f"block {i}", b) for i, b in enumerate(blocks)]
        return estimator.query(kind, prepared, base=2) + shift_bits
    return f


# ---------------------------------------------------------------- the statistics
def test_verdict_is_defined_by_the_interval_and_the_band():
    assert verdict_of(-0.01, 0.02, 0.025) == "pass"
    assert verdict_of(-0.025, 0.025, 0.025) == "pass"           # closed band
    assert verdict_of(0.026, 0.04, 0.025) == "biased"
    assert verdict_of(-0.08, -0.03, 0.025) == "biased"
    assert verdict_of(0.01, 0.03, 0.025) == "inconclusive"       # straddles +tol
    assert verdict_of(-0.03, 0.03, 0.025) == "inconclusive"      # wider than the band


def test_bias_interval_is_student_t():
    e = np.array([1.0, 1.2, 0.9, 1.1, 1.3])
    bias, sd, se, half = bias_interval(e, 1.0, 0.95)
    assert bias == pytest.approx(0.1) and sd == pytest.approx(np.std(e, ddof=1))
    assert se == pytest.approx(sd / math.sqrt(5))
    assert half == pytest.approx(stats.t.ppf(0.975, 4) * se)
    # a planted +0.03 with SE 0.005 against 0.025 is 1 SE from the edge: z^2 = 3.84 repeats
    # at sd 0.005 * sqrt(R)... here directly: sd 0.05, gap 0.005 -> (1.96 * 10)^2 = 385
    assert repeats_to_resolve(0.03, 0.05, 0.025, 0.95) == 385
    assert repeats_to_resolve(0.025, 0.05, 0.025, 0.95) == math.inf


def test_looks_double_up_to_the_cap():
    assert _looks(10, 160) == [10, 20, 40, 80, 160]
    assert _looks(10, 100) == [10, 20, 40, 80, 100]
    assert _looks(5, 5) == [5]


# ---------------------------------------------------------------- sizing and determinism
def test_sizing_reuses_the_first_repeats_and_is_deterministic():
    case = "gaussian/ar1(0.8)/mi"
    small = check_estimator(_gauss, case, lengths=(200, 1000), n_repeats=4, max_repeats=4,
                            rng=3)
    big = check_estimator(_gauss, case, lengths=(200, 1000), n_repeats=4, max_repeats=160,
                          rng=3)
    assert big == check_estimator(_gauss, case, lengths=(200, 1000), n_repeats=4,
                                  max_repeats=160, rng=3)
    # repeat r of the largest length is the same stream however many are run
    assert big.row(case).estimates[:4] == small.row(case).estimates
    assert small.row(case, 200) == big.row(case, 200)
    # 4 repeats cannot resolve 0.025 bits at n = 1000 (sd ~ 0.06): inconclusive, with its SE
    r = small.row(case)
    assert small.verdict == "inconclusive" and small.inconclusive == (case,)
    assert r.se == pytest.approx(r.sd / 2) and r.ci[0] < -0.025 < 0.025 < r.ci[1]
    assert "too noisy to tell at 4 repeats" in small.table()
    assert "repeats would resolve it" in small.table()
    # the sizing doubles the repeats until it is resolved (here at 128: bias -0.006 +- 0.006)
    assert big.verdict == "pass" and 4 < big.row(case).n_repeats <= 160


# ---------------------------------------------------------------- declared dimensions
def test_cases_wider_than_max_dim_are_skipped_with_a_message():
    calls = []

    def one_dim(x, y):
        calls.append((x.shape[1], y.shape[1]))
        return _gauss.estimate(x[:, 0], y[:, 0])

    one_dim.max_dim = 1
    rep = check_estimator(one_dim, GAUSS_MI, lengths=(200, 400), n_repeats=3,
                          max_repeats=3, rng=1)
    assert set(calls) == {(1, 1)}                       # never handed a wider block
    wide = {c.name for c in GAUSS_MI if max(c.dims) > 1}
    assert wide and {s[0] for s in rep.skipped} == wide
    assert {r.case for r in rep.rows} == {c.name for c in GAUSS_MI} - wide
    assert all("the estimator takes at most 1" in why for _, why in rep.skipped)
    assert "skipped (blocks of widths (2, 2)" in rep.table()
    # the keyword overrides the attribute; a bad declaration names itself
    rep2 = check_estimator(_gauss, GAUSS_MI, lengths=(200, 400), n_repeats=3, max_repeats=3,
                           max_dim=2, rng=1)
    assert {s[0] for s in rep2.skipped} == {c.name for c in GAUSS_MI if max(c.dims) > 2}
    with pytest.raises(ValueError, match="max_dim must leave at least one case, got 1"):
        check_estimator(one_dim, "gaussian/ar2(0.5,0.3)/pi(2,2)")
    with pytest.raises(ValueError, match="max_dim must be >= 1, got 0"):
        check_estimator(_gauss, max_dim=0)
    one_dim.max_dim = 1.5
    with pytest.raises(ValueError, match=r"max_dim \(the estimator's attribute\)"):
        check_estimator(one_dim)


def test_a_callable_returning_several_numbers_is_refused_not_truncated():
    def per_column(x, y):            # what sklearn's mutual_info_regression returns
        return np.array([_gauss.estimate(x[:, i], y[:, 0]) for i in range(x.shape[1])])

    with pytest.raises(ValueError, match=r"estimator must return one number per call, got "
                                         r"shape \(2,\).*declare max_dim=1"):
        check_estimator(per_column, "gaussian/ar2(0.5,0.3)/ais(2)", lengths=(100, 200),
                        n_repeats=2)


@pytest.mark.parametrize("kwargs, match", [
    (dict(max_repeats=2), "max_repeats must be >= 3, got 2"),
    (dict(max_repeats=2.5), "max_repeats must be an integer"),
    (dict(max_repeats=10**12), "max_repeats would materialise"),
    (dict(confidence=1.0), "confidence must be in"),
    (dict(confidence=0.0), "confidence must be in"),
    (dict(confidence=math.nan), "confidence must be finite"),
    (dict(max_dim=True), "max_dim must be an integer"),
])
def test_new_arguments_are_validated_by_name(kwargs, match):
    with pytest.raises(ValueError, match=match):
        check_estimator(_gauss, **(dict(lengths=(100, 200), n_repeats=3) | kwargs))


# ---------------------------------------------------------------- planted biases
def test_a_planted_bias_is_flagged_and_noise_is_not_a_pass():
    # the Gaussian estimator is unbiased on the Gaussian cases (O(d^2/n): < 1e-3 bit at
    # n = 4000), so Gaussian + delta has bias delta.  At the default 0.025-bit tolerance:
    # +0.10 is resolved as biased at the first look; +0.03 is 0.005 bit beyond the band and
    # the sizing doubles the repeats (10, 20, 40, 80) until the interval clears +0.025 (or
    # the case stays inconclusive at 80, with its SE, never "pass")
    big = check_estimator(_shifted(_gauss, 0.10), GAUSS_MI, n_repeats=10, max_repeats=10,
                          rng=2)
    assert big.verdict == "biased" and set(big.failures) == {c.name for c in GAUSS_MI}
    small = check_estimator(_shifted(_gauss, 0.03), GAUSS_MI, rng=2)
    assert not small.passed and small.verdict == "biased", small.table()
    for c in GAUSS_MI:
        r = small.row(c.name)
        assert r.bias == pytest.approx(0.03, abs=4 * r.se + 1e-3)
        assert r.verdict in ("biased", "inconclusive") and r.ci[1] > 0.025
    unshifted = check_estimator(_gauss, GAUSS_MI, rng=2)
    assert unshifted.verdict == "pass", unshifted.table()


# ---------------------------------------------------------------- issue 21's Done-when
# At the defaults (lengths 1000 and 4000, 10 to 80 repeats, tolerance 0.025 bit, 95 %
# confidence), on the one-dimensional MI cases (sklearn takes only those; the defaults
# on every MI / CMI case are measured in changes/21.testkit.md: KSG passes all 22 in about
# 60 s on a loaded 2-core machine, KSG + 0.03 is biased on 11 and too noisy to tell on the
# other 11 at 80 repeats, in about 190 s).
MI_1D = exact_cases(kind="mi", max_dim=1)


def _ksg_plus(shift_bits):
    """A third party's MI in bits: the library's KSG (k = 4) plus a constant."""
    ksg = KSG()

    def ksg_plus(x, y):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ShortSeriesWarning)
            return ksg.estimate(x, y) + shift_bits
    return ksg_plus


@pytest.mark.slow
def test_defaults_flag_ksg_plus_003_bit_as_biased():
    rep = check_estimator(_ksg_plus(0.03), MI_1D, name="KSG + 0.03 bit")
    table = rep.table()
    assert rep.verdict == "biased" and not rep.passed, table
    assert rep.failures and {r.case for r in rep.rows} == {c.name for c in MI_1D}
    for c in MI_1D:
        r = rep.row(c.name)
        # KSG's own bias at n = 4000 is within +-0.013 bit on these cases (measured)
        assert r.bias == pytest.approx(0.03, abs=0.013 + 4 * r.se), table
        assert 0 < r.se < 0.01 and r.ci[0] < r.bias < r.ci[1]
        # never a pass: biased, or too noisy to tell with its SE and the repeats it needs
        assert r.verdict in ("biased", "inconclusive"), table
        if r.verdict == "inconclusive":
            assert r.n_repeats == rep.max_repeats == 80
            assert (f"{c.name}: too noisy to tell at 80 repeats (bias {r.bias:+.4f} +- "
                    f"{r.se:.4f} SE") in table
    assert "-> BIASED" in table


@pytest.mark.slow
def test_defaults_pass_the_librarys_ksg():
    rep = check_estimator(KSG(), MI_1D)
    assert rep.verdict == "pass", rep.table()
    assert rep.failures == () and rep.inconclusive == () and rep.skipped == ()
    assert all(-0.025 <= r.ci[0] < r.ci[1] <= 0.025 for r in rep.rows if r.n == 4000)


@pytest.mark.slow
def test_defaults_pass_sklearns_mutual_info_regression():
    sk = pytest.importorskip("sklearn.feature_selection")

    def sklearn_ksg(x, y):
        """scikit-learn's KSG (k = 3) in nats; one MI per column of x, so 1-D only."""
        return sk.mutual_info_regression(x, y.ravel(), n_neighbors=3, random_state=0)[0]

    sklearn_ksg.max_dim = 1
    rep = check_estimator(sklearn_ksg, estimator_base=math.e, name="sklearn")
    assert rep.verdict == "pass", rep.table()
    one_d = {c.name for c in MI if max(c.dims) == 1}
    assert {r.case for r in rep.rows} == one_d and len(rep.rows) == 2 * len(one_d)
    assert {s[0] for s in rep.skipped} == {c.name for c in MI} - one_d
    assert all("the estimator takes at most 1" in why for _, why in rep.skipped)
