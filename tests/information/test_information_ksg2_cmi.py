"""KSG algorithm-2 conditional MI (Wibral, Vicente & Lindner 2014; JIDT's Kraskov2 CMI).

The formula is checked against an O(n^2) transcription in test_information_knn.py; here:
JIDT's published values on fixed data, the Gaussian closed form of a trivariate normal,
the reduction to algorithm-2 MI for an independent condition, determinism and sample-order
invariance, transfer entropy through the measure API on the exact cases of
predinfo_theory.testing, and how infomeasure's ``ksg_id=2`` CMI differs.
"""

import math
import warnings

import numpy as np
import pytest

from predinfo_theory.information import (
    KSG,
    ConditionalMutualInformation,
    Gaussian,
    ShortSeriesWarning,
    conditional_mutual_information,
)
from predinfo_theory.testing import get_exact_case


def _xyz(n, dims, seed):
    rng = np.random.default_rng(seed)
    z = rng.standard_normal((n, dims[2]))
    x = z[:, :1] + rng.standard_normal((n, dims[0]))
    y = z[:, :1] + 0.5 * x[:, :1] + rng.standard_normal((n, dims[1]))
    return x, y, z


# JIDT (github.com/jlizier/jidt, commit d773508c, 2025-04-01), built from source:
# ConditionalMutualInfoCalculatorMultiVariateKraskov2 with k, DYN_CORR_EXCL = theiler,
# NORM_TYPE, NORMALISE=false, NOISE_LEVEL_TO_ADD=0, NUM_THREADS=1, on _xyz(700, dims,
# 7 + sum(dims) + k); computeAverageLocalOfObservations() (nats).  Ours differed by
# <= 3e-15.  (JIDT returned NaN for dims (2, 1, 2) with EUCLIDEAN; ours matches the brute
# force there.)
JIDT = [((1, 1, 1), 4, 0, "max", 0.12215598780750966),
        ((1, 1, 1), 3, 2, "max", 0.16589092409339035),
        ((2, 1, 2), 4, 0, "max", 0.18052543813633837),
        ((2, 2, 3), 5, 1, "max", 0.2545126844331767),
        ((2, 2, 3), 3, 1, "euclidean", 0.22660208533337994)]


@pytest.mark.parametrize("dims, k, theiler, metric, value", JIDT)
def test_values_computed_by_jidt(dims, k, theiler, metric, value):
    x, y, z = _xyz(700, dims, 7 + sum(dims) + k)
    est = KSG(k, theiler=theiler, algorithm=2, metric=metric)
    assert conditional_mutual_information(x, y, z, est, base=math.e) == pytest.approx(
        value, abs=1e-12)


# z ~ N(0, 1), x = z + e1, y = z + 0.5 x + e2 (e1, e2 i.i.d. N(0, 1)): rows of A give
# (z, x, y) in terms of (z, e1, e2)
A = np.array([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.5, 0.5, 1.0]])


def test_gaussian_cmi_truth_and_independent_condition():
    cov = (A @ A.T)[np.ix_([1, 2, 0], [1, 2, 0])]  # (x, y, z)
    truth = Gaussian.mi_from_covariance(cov, [0], [1], [2], base=math.e)  # 0.1116 nats
    n, est = 2000, KSG(4, algorithm=2)
    cmi, diff = [], []
    for seed in range(1000, 1010):
        rng = np.random.default_rng(seed)
        z, x, y = (rng.standard_normal((n, 3)) @ A.T).T
        cmi.append(conditional_mutual_information(x, y, z, est, base=math.e))
        z_ind = rng.standard_normal(n)
        diff.append(conditional_mutual_information(x, y, z_ind, est, base=math.e)
                    - est.estimate(x, y, base=math.e))
    # measured over 20 seeds (1000..1019) at n = 2000: CMI bias +0.024 nats, sd 0.019
    # (algorithm 1: bias +0.003, sd 0.017); tolerance on the 10-seed mean = bias + 3 sd/√10
    assert np.mean(cmi) == pytest.approx(truth, abs=0.045)
    # an independent z: CMI - MI (same x, y) has mean +0.026, sd 0.024 (20 seeds), the
    # estimator's positive bias on the extra dimension (JIDT's formula gives the same)
    assert np.mean(diff) == pytest.approx(0.0, abs=0.05)
    assert np.all(np.abs(np.array(cmi) - truth) < 0.1)  # single runs: max |err| 0.068


def test_determinism_order_invariance_and_locals():
    x, y, z = _xyz(500, (1, 2, 1), 3)
    # coarse x: marginal ties, boundary points exactly at a marginal radius
    x = np.round(x * 4) / 4
    est = KSG(4, algorithm=2)
    value = conditional_mutual_information(x, y, z, est, base=math.e)
    assert conditional_mutual_information(x.copy(), y.copy(), z.copy(), est,
                                          base=math.e) == value
    perm = np.random.default_rng(0).permutation(500)
    assert conditional_mutual_information(x[perm], y[perm], z[perm], est,
                                          base=math.e) == pytest.approx(value, abs=1e-12)
    loc = ConditionalMutualInformation(base=math.e).local(x, y, z, est)
    assert loc.shape == (500,) and np.all(np.isfinite(loc))
    assert loc.mean() == pytest.approx(value, abs=1e-12)
    np.testing.assert_allclose(loc[perm], ConditionalMutualInformation(base=math.e).local(
        x[perm], y[perm], z[perm], est), atol=1e-12)


# (case, tolerance in bits on the mean of 4 runs at n = 4000).  Measured with
# check_estimator(KSG(4, algorithm=2), ..., lengths=(1000, 4000), n_repeats=20, rng=123):
# bias at n = 4000 +0.042, +0.029, +0.033, +0.020 bits, sd 0.021, 0.013, 0.022, 0.015
# (algorithm 1 on the same cases: |bias| <= 0.01); tolerance = bias + 3 sd/√4, rounded up
TE_CASES = [("gaussian/var1/te(1,1)", 0.075), ("gaussian/var1/te(1,1)-reverse", 0.05),
            ("coupled-loop/one_way/te(2->1)", 0.07), ("coupled-loop/one_way/te(1->2)", 0.045)]


def test_transfer_entropy_through_the_measure_api_on_exact_cases():
    est, means = KSG(4, algorithm=2), {}
    for name, tol in TE_CASES:
        case = get_exact_case(name)
        values = []
        for seed in range(4):
            series = case.process.simulate(4000, rng=np.random.default_rng(seed))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ShortSeriesWarning)
                values.append(case.definition.estimate(series["source"], series["target"],
                                                       est))
        means[name] = np.mean(values)
        assert means[name] == pytest.approx(case.exact_bits, abs=tol), name
    assert means["coupled-loop/one_way/te(2->1)"] - means["coupled-loop/one_way/te(1->2)"] > 0.1


def test_infomeasure_ksg_id_2_cmi_is_another_estimator():
    # infomeasure 0.6's ksg_id=2 CMI uses the joint radius eps_i for every marginal space
    # and psi(k) - 1/k + <psi(n_z) - psi(n_xz) - psi(n_yz)> (self counted): not the
    # Wibral et al. / JIDT form (one radius per variable, -2/k and the 1/n terms), so
    # there is no peer value to compare ours with; the two differ on the same data
    im = pytest.importorskip("infomeasure")
    x, y, z = _xyz(800, (1, 1, 1), 11)
    ours = conditional_mutual_information(x, y, z, KSG(4, algorithm=2), base=math.e)
    theirs = im.conditional_mutual_information(x[:, 0], y[:, 0], cond=z[:, 0], approach="ksg",
                                               k=4, ksg_id=2, noise_level=0,
                                               minkowski_p=np.inf, base="e")
    assert abs(ours - theirs) > 1e-3
