"""KSG algorithms 1 and 2, max-norm and Euclidean, Frenzel-Pompe CMI, Kozachenko-Leonenko.

Each estimator is checked against an O(n^2) brute-force transcription of its formula
(an independent route: no k-d tree, no sorted search), against published values
(Kraskov et al. 2004 on correlated Gaussians) and for the degenerate inputs (ties,
constants) that must not give a large number.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.special import digamma, gammaln

from predinfo_theory.information import (
    KSG,
    KozachenkoLeonenko,
    conditional_entropy,
    conditional_mutual_information,
    entropy,
)


def _norm(a, metric):
    return np.max(np.abs(a), axis=-1) if metric == "max" else np.sqrt(np.sum(a * a, axis=-1))


def _dist(blocks, i, metric):
    """Distances from sample i: the max over the variables' norms (KSG 2004, Sec. II)."""
    return np.max([_norm(b - b[i], metric) for b in blocks], axis=0)


def _brute_mi(x, y, k, algorithm, metric, theiler=0):
    n = len(x)
    t = np.arange(n)
    acc = 0.0
    for i in range(n):
        ok = np.abs(t - i) > theiler
        d = _dist([x, y], i, metric)
        d[~ok] = np.inf
        nbr = np.argsort(d, kind="stable")[:k]
        dx, dy = _norm(x - x[i], metric), _norm(y - y[i], metric)
        if algorithm == 1:
            e = d[nbr[-1]]
            acc += digamma(np.sum((dx < e) & ok) + 1) + digamma(np.sum((dy < e) & ok) + 1)
        else:  # all samples within the k-th joint distance (ties included)
            within = (d <= d[nbr[-1]]) & ok
            ex, ey = dx[within].max(), dy[within].max()
            acc += digamma(np.sum((dx <= ex) & ok)) + digamma(np.sum((dy <= ey) & ok))
    if algorithm == 1:
        return digamma(k) + digamma(n) - acc / n
    return digamma(k) - 1 / k + digamma(n) - acc / n


def _brute_cmi(x, y, z, k, metric, algorithm=1, theiler=0):
    n = len(x)
    t = np.arange(n)
    acc = 0.0
    for i in range(n):
        ok = np.abs(t - i) > theiler
        d = _dist([x, y, z], i, metric)
        d[~ok] = np.inf
        e = np.sort(d)[k - 1]
        if algorithm == 1:
            dxz, dyz, dz = (_dist([x, z], i, metric), _dist([y, z], i, metric),
                            _dist([z], i, metric))
            cnt = [np.sum((v < e) & ok) for v in (dxz, dyz, dz)]
            acc += digamma(cnt[0] + 1) + digamma(cnt[1] + 1) - digamma(cnt[2] + 1)
            continue
        # algorithm 2 (Wibral et al. 2014): one radius per variable, the largest marginal
        # distance among the joint neighbours (ties with the k-th included)
        dx, dy, dz = (_norm(v - v[i], metric) for v in (x, y, z))
        within = d <= e
        in_z = (dz <= dz[within].max()) & ok
        nz, nxz, nyz = (np.sum(in_z), np.sum(in_z & (dx <= dx[within].max())),
                        np.sum(in_z & (dy <= dy[within].max())))
        acc -= digamma(nz) - digamma(nxz) + 1 / nxz - digamma(nyz) + 1 / nyz
    if algorithm == 1:
        return digamma(k) - acc / n
    return digamma(k) - 2 / k - acc / n


def _brute_kl(a, k, metric):
    n, d = a.shape
    eps = np.array([np.sort(np.delete(_norm(a - a[i], metric), i))[k - 1] for i in range(n)])
    logv = d * math.log(2) if metric == "max" else 0.5 * d * math.log(math.pi) - gammaln(
        d / 2 + 1)
    return digamma(n) - digamma(k) + logv + d * np.mean(np.log(eps))


def _data(n, dx, dy, seed):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal((n, dx))
    y = 0.7 * x[:, :1] + rng.standard_normal((n, dy))
    return x, y


@pytest.mark.parametrize("algorithm", [1, 2])
@pytest.mark.parametrize("metric", ["max", "euclidean"])
@pytest.mark.parametrize("dx, dy, k, theiler", [(1, 1, 4, 0), (2, 1, 3, 0), (2, 3, 5, 0),
                                                (2, 2, 3, 2)])
def test_ksg_matches_brute_force(algorithm, metric, dx, dy, k, theiler):
    x, y = _data(240, dx, dy, 10 * dx + dy + k)
    ours = KSG(k, theiler=theiler, algorithm=algorithm, metric=metric).estimate(
        x, y, base=math.e)
    # same counts, same digammas: the sums agree to round-off
    assert ours == pytest.approx(_brute_mi(x, y, k, algorithm, metric, theiler), abs=1e-11)


@pytest.mark.parametrize("algorithm", [1, 2])
@pytest.mark.parametrize("metric", ["max", "euclidean"])
@pytest.mark.parametrize("dims, k, theiler", [((1, 1, 1), 4, 0), ((1, 1, 2), 4, 0),
                                              ((2, 1, 2), 4, 0), ((2, 2, 3), 3, 2)])
def test_frenzel_pompe_cmi_matches_brute_force(algorithm, metric, dims, k, theiler):
    rng = np.random.default_rng(sum(dims))
    z = rng.standard_normal((220, dims[2]))
    x = z[:, :1] + rng.standard_normal((220, dims[0]))
    y = z[:, :1] + 0.5 * x[:, :1] + rng.standard_normal((220, dims[1]))
    est = KSG(k, theiler=theiler, algorithm=algorithm, metric=metric)
    ours = conditional_mutual_information(x, y, z, est, base=math.e)
    assert ours == pytest.approx(_brute_cmi(x, y, z, k, metric, algorithm, theiler), abs=1e-11)


@pytest.mark.parametrize("metric", ["max", "euclidean"])
@pytest.mark.parametrize("d", [1, 2, 4])
def test_kozachenko_leonenko_matches_brute_force(metric, d):
    a = np.random.default_rng(d).standard_normal((300, d))
    assert entropy(a, KozachenkoLeonenko(3, metric=metric), base=math.e) == pytest.approx(
        _brute_kl(a, 3, metric), abs=1e-11)


@pytest.mark.parametrize("algorithm", [1, 2])
@pytest.mark.parametrize("r", [0.3, 0.9])
def test_ksg_correlated_gaussians_published(algorithm, r):
    # Kraskov, Stoegbauer, Grassberger, PRE 69, 066138 (2004), Figs. 4-5: for bivariate
    # Gaussians with correlation r, k = 4..5 and N = 1000..10000 the error of both
    # algorithms is below ~0.01 nats (|I_est - I| N^{1/2} < 1 for r = 0.9).  Mean over
    # 10 samples of N = 2000 (sd of the mean ~ 0.005 nats)
    exact = -0.5 * math.log(1 - r * r)
    rng = np.random.default_rng(int(100 * r) + algorithm)
    est = []
    for _ in range(10):
        x = rng.standard_normal(2000)
        y = r * x + math.sqrt(1 - r * r) * rng.standard_normal(2000)
        est.append(KSG(4, algorithm=algorithm).estimate(x, y, base=math.e))
    assert np.mean(est) == pytest.approx(exact, abs=0.02)


def test_kl_gaussian_entropy_and_conditional_entropy():
    # H(N(0, S)) = 1/2 log((2 pi e)^d det S); H(Y | X) for y = 0.6 x + 0.8 e: 1/2 log(2 pi e 0.64)
    rng = np.random.default_rng(20)
    x = rng.standard_normal(20000)
    y = 0.6 * x + 0.8 * rng.standard_normal(20000)
    h = entropy(np.column_stack([x, y]), KozachenkoLeonenko(), base=math.e)
    assert h == pytest.approx(math.log(2 * math.pi * math.e) + 0.5 * math.log(0.64), abs=0.03)
    hc = conditional_entropy(y, x, KozachenkoLeonenko(), base=math.e)
    # difference of two KL estimates: sd ~ 0.01 nats at n = 2e4, bias ~ 0.01 (measured)
    assert hc == pytest.approx(0.5 * math.log(2 * math.pi * math.e * 0.64), abs=0.04)


def test_ties_raise_instead_of_a_large_number():
    x = np.repeat(np.arange(20.0), 10)  # each value 10 times: k-th neighbour distance 0
    y = x + np.random.default_rng(0).standard_normal(200)
    for est in (KSG(4), KSG(4, algorithm=2), KSG(4, metric="euclidean")):
        with pytest.raises(ValueError, match="exact duplicates"):
            est.estimate(x, x)
    with pytest.raises(ValueError, match="exact duplicates"):
        entropy(x, KozachenkoLeonenko())
    for est in (KSG(), KSG(algorithm=2)):
        with pytest.raises(ValueError, match="exact duplicates"):
            conditional_mutual_information(x, x, x, est)
    assert math.isfinite(KSG(4).estimate(x, y))  # ties in x alone: eps > 0, a finite value


def test_constant_variable_gives_exact_zero():
    rng = np.random.default_rng(1)
    y = rng.standard_normal(300)
    c = np.full(300, 2.5)
    for est in (KSG(4), KSG(4, algorithm=2), KSG(3, metric="euclidean")):
        assert est.estimate(c, y) == 0.0 and est.estimate(y, c) == 0.0
        np.testing.assert_array_equal(est.local(c, y), np.zeros(300))
    x = y + rng.standard_normal(300)
    for est in (KSG(), KSG(algorithm=2)):
        assert conditional_mutual_information(c, y, x, est) == 0.0
        # conditioning on a constant is no conditioning
        assert conditional_mutual_information(x, y, c, est) == est.estimate(x, y)


def test_validation_of_knn_estimators():
    with pytest.raises(ValueError, match="algorithm must be 1 or 2, got 3"):
        KSG(algorithm=3)
    with pytest.raises(ValueError, match="metric must be one of"):
        KSG(metric="manhattan")
    with pytest.raises(ValueError, match="does not estimate entropies"):
        entropy(np.arange(10.0), KSG())
    with pytest.raises(ValueError, match="does not estimate mutual information"):
        KozachenkoLeonenko().estimate(np.arange(10.0), np.arange(10.0))
    with pytest.raises(ValueError, match="k must be <= n - 1"):
        entropy(np.arange(5.0), KozachenkoLeonenko(k=5))


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([1, 2]), st.sampled_from(["max", "euclidean"]),
       st.integers(1, 3), st.integers(0, 1))
def test_ksg_matches_brute_force_with_marginal_ties(seed, algorithm, metric, dy, theiler):
    # x on a coarse grid (many exact ties and boundary points at distance exactly eps),
    # y continuous so that the joint k-th neighbour distance stays > 0
    rng = np.random.default_rng(seed)
    n = 60
    x = rng.integers(-3, 4, (n, 2)) / 4
    y = x[:, :1] + rng.standard_normal((n, dy))
    ours = KSG(3, theiler=theiler, algorithm=algorithm, metric=metric).estimate(
        x, y, base=math.e)
    assert ours == pytest.approx(_brute_mi(x, y, 3, algorithm, metric, theiler), abs=1e-11)
