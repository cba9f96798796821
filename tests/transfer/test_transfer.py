"""Exact numerics of the stationary noisy tanh map (predinfo_theory.transfer)."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from predinfo_theory import transfer as T
from predinfo_theory.transfer.operator import _half_grid
from predinfo_theory.transfer.spectral import _log_gap_flux


def eq25(c):
    return -0.5 * math.log2(1 - c * c)


def eq26(c):
    # L = c g'(c u) at the stable fixed point u = tanh(c u), found here independently
    u = brentq(lambda x: x - math.tanh(c * x), 1e-9, 1.0)
    L = c * (1 - math.tanh(c * u) ** 2)
    return 1 - 0.5 * math.log2(1 - L * L)


# ---------------------------------------------------------------- the machinery itself

@pytest.mark.parametrize("c", [0.0, 0.3, 0.7, 0.95])
def test_linear_kernel_recovers_gaussian_mi(c):
    # x' = c x + N(0, s^2): stationary N(0, s^2/(1-c^2)) (eq. 13), so
    # I = H(X) - 1/2 log2(2 pi e s^2) = -1/2 log2(1 - c^2) exactly (eq. 17).
    s = 0.1
    sd = s / math.sqrt(1 - c * c)
    n = int(12 * sd / (s / 2)) + 1  # spacing s/2 on [0, 12 sd]
    h = T.nystrom_entropy(lambda x: c * x, s, half_width=12 * sd, nodes=n)
    assert abs(h - 0.5 * math.log2(2 * math.pi * math.e * s * s) - eq25(c)) < 1e-10


@pytest.mark.parametrize("c,s", [(0.5, 0.05), (1.0, 0.06), (1.2, 0.06), (2.0, 0.03),
                                 (0.9, 0.5)])
def test_refinement_error_small(c, s):
    # trapezoid Nystrom is spectrally accurate: halving the spacing changes H by < 1e-10 bits
    d = T.stationary_density(c, s)
    assert d.error < 1e-10
    assert d.density_error < 1e-9 * d.values.max()
    assert abs(np.sum(d.weights * d.values) - 1) < 1e-12
    assert np.all(d.values >= 0)
    assert np.allclose(d.values, d.values[::-1], rtol=0, atol=1e-14)  # p(-x) = p(x)


def test_interpolant_matches_nodes_and_is_stationary():
    d = T.stationary_density(1.1, 0.08, refine=False)
    assert np.allclose(d(d.nodes), d.values, rtol=1e-10, atol=1e-12)
    # the interpolant integrates to 1 on a finer grid too
    x = np.linspace(d.nodes[0], d.nodes[-1], 5001)
    assert abs(np.trapezoid(d(x), x) - 1) < 1e-10


def test_even_subspace_equals_full_grid_solution():
    # independent route: the full (unfolded) grid, eigenvector of eigenvalue 1 by numpy.eig
    c, s = 1.1, 0.1
    d = T.stationary_density(c, s, refine=False)
    x, w = d.nodes, d.weights
    k = np.exp(-0.5 * ((x[:, None] - np.tanh(c * x)[None, :]) / s) ** 2) / (s * np.sqrt(
        2 * np.pi)) * w[None, :]
    vals, vecs = np.linalg.eig(k)
    p = np.abs(vecs[:, np.argmax(vals.real)].real)
    p /= np.sum(w * p)
    assert np.max(np.abs(p - d.values)) < 1e-10


def test_second_moment_against_simulation():
    # E[x^2] of the exact density vs a simulated ensemble (well-mixed: c=1.05, s=0.1,
    # relaxation time ~ 30 steps). 2000 chains x 300 recorded steps, sampled every 10
    # steps -> ~6e4 roughly independent samples; std error of E[x^2] ~ 0.3% of the value.
    c, s = 1.05, 0.1
    d = T.stationary_density(c, s, refine=False)
    m2 = float(np.sum(d.weights * d.values * d.nodes ** 2))
    rng = np.random.default_rng(12)
    x = rng.normal(0, 0.3, 2000)
    acc = []
    for t in range(3500):
        x = np.tanh(c * x) + s * rng.standard_normal(x.size)
        if t >= 500 and t % 10 == 0:
            acc.append(np.mean(x * x))
    est, se = np.mean(acc), np.std(acc) / math.sqrt(len(acc)) * 3  # x3: correlated samples
    assert abs(est - m2) < 4 * se + 1e-4, (est, m2, se)


# ------------------------------------------------------------------- the paper's limits

def test_eq25_small_noise_limit_and_sigma_squared_rate():
    c = 0.5
    e1 = T.exact_mutual_information(c, 0.01) - eq25(c)
    e2 = T.exact_mutual_information(c, 0.005) - eq25(c)
    assert abs(e2) < 5e-6
    assert 3.6 < e1 / e2 < 4.4  # correction O(sigma^2) (tanh curvature)


def test_eq26_extra_bit_in_disconnected_regime():
    # c = 2, s = 0.02: the modes are practically disconnected (mixing time e^775 steps),
    # yet the symmetric density, hence the extra bit, is found.
    i = T.exact_mutual_information(3.0, 0.02)
    assert abs(i - eq26(3.0)) < 1e-4
    assert T.log_mixing_time(2.0, 0.02) > 700
    e1 = T.exact_mutual_information(2.0, 0.02) - eq26(2.0)
    e2 = T.exact_mutual_information(2.0, 0.01) - eq26(2.0)
    assert abs(e2) < abs(e1) / 3  # -> eq. 26 as sigma -> 0


def test_conditional_entropy_and_identity():
    c, s = 1.3, 0.07
    h, hc = T.exact_entropy(c, s), T.exact_conditional_entropy(c, s)
    assert hc == pytest.approx(0.5 * math.log2(2 * math.pi * math.e * s * s), abs=1e-15)
    assert T.exact_mutual_information(c, s) == pytest.approx(h - hc, abs=1e-14)


def test_base_and_sign_of_c():
    i = T.exact_mutual_information(0.8, 0.1)
    assert T.exact_mutual_information(0.8, 0.1, base=math.e) == pytest.approx(i * math.log(2))
    assert T.exact_mutual_information(-0.8, 0.1) == pytest.approx(i, abs=1e-14)
    assert T.exact_entropy(0.8, 0.1, base=math.e) == pytest.approx(
        T.exact_entropy(0.8, 0.1) * math.log(2))


# -------------------------------------------------------------------------- mixing time

def test_mixing_time_linear_limit():
    # small noise, c < 1: odd eigenfunction ~ x p(x), lambda_2 -> c
    assert T.mixing_time(0.5, 0.003) == pytest.approx(2.0, rel=1e-4)
    assert T.mixing_time(0.0, 0.1) == 1.0


def test_flux_identity_matches_eigenvalue():
    from scipy.sparse.linalg import eigs

    c, s = 1.1, 0.06
    n = T.auto_nodes(c, s)
    x, w = _half_grid(s, n)
    m = np.tanh(c * x)
    o = (np.exp(-0.5 * ((x[1:, None] - m[1:]) / s) ** 2)
         - np.exp(-0.5 * ((x[1:, None] + m[1:]) / s) ** 2)) / (s * math.sqrt(2 * math.pi)) * w[1:]
    vals, vecs = eigs(o, k=1, which="LR", tol=0)
    gap = 1 - vals[0].real  # ~1.3e-3: eigenvalue good to ~1e-13 relative here
    lf = _log_gap_flux(c, x, w, m, s, np.abs(vecs[:, 0].real))
    assert abs(lf - math.log(gap)) < 1e-9
    # and the flux value is grid independent where the eigenvalue is not resolvable
    assert T.log_mixing_time(2.0, 0.05) == pytest.approx(
        T.log_mixing_time(2.0, 0.05, nodes=int(1.5 * T.auto_nodes(2.0, 0.05))), rel=1e-10)


def test_mixing_time_against_simulated_sign_decay():
    # chains started in the + mode: E[sign x_t] ~ A lambda_2^t after the within-mode
    # transient. 20000 chains: std of the mean sign ~ 0.007, i.e. ~5% of its value at
    # t = 1500 -> the fitted time is good to a few percent; tolerance 10%.
    c, s = 1.1, 0.06
    tau = T.mixing_time(c, s)
    rng = np.random.default_rng(7)
    x = np.full(20000, 0.5)
    means = {}
    for t in range(1, 1501):
        x = np.tanh(c * x) + s * rng.standard_normal(x.size)
        if t in (300, 1500):
            means[t] = np.mean(np.sign(x))
    tau_sim = 1200 / math.log(means[300] / means[1500])
    assert tau_sim == pytest.approx(tau, rel=0.1), (tau_sim, tau)


def test_mixing_time_overflow_is_inf():
    assert T.mixing_time(2.0, 0.02) == math.inf
    assert 709 < T.log_mixing_time(2.0, 0.02) < 2000


# ------------------------------------------------------------------ maximum and onset

def test_mi_maximum_is_a_maximum():
    m = T.mi_maximum(0.06)
    n = T.auto_nodes(2.0, 0.06)
    for dc in (-1e-3, 1e-3):
        assert T.exact_mutual_information(m.c + dc, 0.06, nodes=n) < m.mi
    assert 1.0 < m.c < 1.1


def test_bimodal_onset_is_a_sign_change():
    s = 0.06
    c0 = T.bimodal_onset(s)
    for c, bimodal in ((c0 - 1e-3, False), (c0 + 1e-3, True)):
        d = T.stationary_density(c, s, refine=False)
        h = 0.005
        second = (d(np.array([h]))[0] + d(np.array([-h]))[0] - 2 * d(np.array([0.0]))[0])
        assert bool(second > 0) == bimodal
    assert T.bimodal_onset(0.3) > c0 > 1.0  # more noise, later onset


# ---------------------------------------------------------------------------- binned

def test_binned_consistency_and_data_processing():
    c, s = 1.07, 0.06
    b = T.binned_quantities(c, s)
    assert b.joint.shape == (30, 30)
    assert abs(b.joint.sum() - 1) < 1e-12
    assert np.allclose(b.joint.sum(0), b.joint.sum(1), atol=1e-12)  # stationarity
    assert 0 < b.mi < T.exact_mutual_information(c, s)  # binning loses information
    assert b.mi == pytest.approx(b.entropy - b.conditional_entropy, abs=1e-12)
    assert b.entropy <= math.log2(30) + 1e-12


def test_binned_against_long_simulation():
    # plug-in 30-bin MI of 200 chains x 5000 steps (1e6 pairs) at c=0.9, s=0.1 (mixing in
    # ~10 steps); plug-in bias ~ (B-1)^2/(2 N ln 2) ~ 6e-4 bits, std ~ 2e-3 bits.
    c, s = 0.9, 0.1
    b = T.binned_quantities(c, s)
    rng = np.random.default_rng(3)
    x = rng.normal(0, 0.2, 200)
    for _ in range(100):
        x = np.tanh(c * x) + s * rng.standard_normal(x.size)
    traj = np.empty((5001, 200))
    traj[0] = x
    for t in range(1, 5001):
        traj[t] = np.tanh(c * traj[t - 1]) + s * rng.standard_normal(200)
    idx = np.clip(((traj + 1) / (2 / 30)).astype(int), 0, 29)
    joint = np.zeros((30, 30))
    np.add.at(joint, (idx[:-1].ravel(), idx[1:].ravel()), 1.0)
    joint /= joint.sum()
    pa, pb = joint.sum(1), joint.sum(0)
    nz = joint > 0
    mi = np.sum(joint[nz] * np.log2(joint[nz] / np.outer(pa, pb)[nz]))
    assert abs(mi - b.mi) < 8e-3, (mi, b.mi)


# ------------------------------------------------------------------------- validation

@pytest.mark.parametrize("sigma", [0.0, -0.1, math.nan, math.inf])
def test_bad_sigma(sigma):
    with pytest.raises(ValueError, match="sigma"):
        T.exact_mutual_information(1.0, sigma)


@pytest.mark.parametrize("c", [math.nan, math.inf, "1"])
def test_bad_c(c):
    with pytest.raises(ValueError, match="c"):
        T.exact_entropy(c, 0.1)


def test_bad_n_and_too_small_sigma():
    with pytest.raises(ValueError, match="nodes=20 too small"):
        T.stationary_density(2.0, 0.05, nodes=20)
    with pytest.raises(ValueError, match="MAX_NODES"):
        T.exact_mutual_information(1.0, 1e-5)
    with pytest.raises(ValueError, match="nodes must be an integer"):
        T.mixing_time(1.0, 0.1, nodes=100.5)
    with pytest.raises(ValueError, match="bins"):
        T.binned_quantities(1.0, 0.1, bins=1)
