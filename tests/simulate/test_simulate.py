"""Tests of the noisy tanh map simulator (predinfo_theory.simulate), eqs (6)-(15)."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from predinfo_theory.information import StreamingBinnedMI
from predinfo_theory.simulate import (
    map_statistics,
    simulate_linear,
    simulate_loop,
    simulate_map,
    stream_map,
)


def _ar1_var_sd(c, n):
    """Standard deviation of the sample variance / true variance of an AR(1) of n samples.

    For a Gaussian AR(1) with coefficient c, Var(s^2)/sigma_x^4 ~ 2 (1 + c^2)/(1 - c^2)/n
    (sum of the squared autocorrelations 1 + 2 sum c^{2k}).
    """
    return math.sqrt(2 * (1 + c * c) / (1 - c * c) / n)


# ------------------------------------------------------------------ physics


def test_stationary_variance_linear_regime():
    # eq 13 by linearisation: var = sigma^2/(1-c^2).  The cubic term of tanh changes the
    # variance by a relative O(c^2 var) ~ 1e-4 at sigma = 0.01 (negligible); the sampling
    # sd of the variance over 4 chains x 50 000 steps is ~0.4 %, so 2 % is 5 sd.
    c, sigma, n, k = 0.5, 0.01, 50_000, 4
    x = simulate_map(c, sigma, n, n_chains=k, burn_in=100, rng=11)
    theory = sigma**2 / (1 - c**2)
    sd = _ar1_var_sd(c, n * k)
    assert abs(x.var() / theory - 1) < 5 * sd
    assert sd < 0.005


def test_lag1_autocorrelation_is_c():
    # linear regime: corr(x_t, x_{t+1}) = c; sd of the sample value ~ sqrt((1-c^2)/N)
    for c in (0.3, 0.8):
        x = simulate_map(c, 0.01, 50_000, n_chains=4, burn_in=200, rng=12)
        xc = x - x.mean(axis=0)
        r = float((xc[:-1] * xc[1:]).sum() / (xc * xc).sum())
        assert abs(r - c) < 5 * math.sqrt((1 - c * c) / x.size)


@pytest.mark.parametrize("c", [0.3, 0.9, 1.2, 2.0, 3.0])
def test_deterministic_map_converges_to_fixed_points(c):
    # sigma = 0: eq. 9; x* = 0 for c < 1, x* = sign(x0) u with u = tanh(c u) for c > 1
    x0 = np.array([-0.7, -0.05, 0.05, 0.7])
    x = simulate_map(c, 0.0, 3000, n_chains=4, x0=x0)
    if c < 1:
        np.testing.assert_allclose(x[-1], 0.0, atol=1e-12)
    else:
        u = brentq(lambda v: v - math.tanh(c * v), 1e-6, 1.0, xtol=1e-15)
        np.testing.assert_allclose(x[-1], np.sign(x0) * u, rtol=1e-10)


def test_linear_channel_is_stationary_from_the_start():
    # default x0 drawn from N(0, sigma^2/(1-c^2)) (eq 13): the first row over 10 000 chains
    # has relative sd of the variance sqrt(2/10000) = 1.4 %; 7 % is 5 sd
    c, sigma = 0.7, 0.3
    x = simulate_linear(c, sigma, 3, n_chains=10_000, rng=5)
    theory = sigma**2 / (1 - c * c)
    for row in x:
        assert abs(row.var() / theory - 1) < 0.07
    # lag-1 joint density (eqs 14-15): x_1 - c x_0 is N(0, sigma^2) and independent of x_0
    resid = x[1] - c * x[0]
    assert abs(resid.std() / sigma - 1) < 0.035  # sd of a sample sd: 1/sqrt(2N) = 0.7 %
    assert abs(np.corrcoef(resid, x[0])[0, 1]) < 5 / math.sqrt(10_000)


def test_two_channel_diagonal_equals_two_maps_in_distribution():
    # C = diag(a, b): the channels are independent copies of eq. 9 (Sec. 2.4)
    a, b, sigma, n, k = 0.5, 0.9, 0.1, 40_000, 2
    y = simulate_loop(np.diag([a, b]), sigma, n, n_chains=k, burn_in=200, rng=3)
    assert y.shape == (n, k, 2)
    one = simulate_map([a, b], sigma, n, n_chains=k, burn_in=200, rng=4)  # (n, 2, k)
    for j, cj in enumerate((a, b)):
        u, v = y[:, :, j], one[:, j, :]
        sd = _ar1_var_sd(cj, n * k)  # both sample variances fluctuate: sqrt(2) sd each
        assert abs(u.var() / v.var() - 1) < 5 * math.sqrt(2) * sd
        uc, vc = u - u.mean(), v - v.mean()
        r_u = (uc[:-1] * uc[1:]).sum() / (uc * uc).sum()
        r_v = (vc[:-1] * vc[1:]).sum() / (vc * vc).sum()
        assert abs(r_u - r_v) < 5 * math.sqrt(2 * (1 - cj**2) / (n * k))
    # no cross-correlation; sd ~ 1/sqrt(N_eff), N_eff >= N (1 - ab)/(1 + ab)
    cross = np.corrcoef(y[:, :, 0].ravel(), y[:, :, 1].ravel())[0, 1]
    assert abs(cross) < 5 / math.sqrt(n * k * (1 - a * b) / (1 + a * b))


def test_two_channel_general_matrix_one_step():
    C = np.array([[1.2, -0.4], [0.3, 0.8]])
    x0 = np.array([[0.2, -0.5], [0.9, 0.1]])
    y = simulate_loop(C, 0.0, 3, n_chains=2, x0=x0)
    np.testing.assert_array_equal(y[0], x0)
    np.testing.assert_allclose(y[1], np.tanh(x0 @ C.T), rtol=1e-15)
    np.testing.assert_allclose(y[2], np.tanh(np.tanh(x0 @ C.T) @ C.T), rtol=1e-15)


def test_restarts_bring_back_the_extra_bit():
    # c = 1.4, sigma = 0.06: the mode-switching time is astronomically long, so one chain
    # stays in one mode; restarts every 1000 steps visit both (100 restarts: the mode
    # imbalance has sd 0.05, costing < 0.01 bit).  The binned MI rises by about one bit
    # (eq. 26 versus eq. 25 at the same L), here checked to 0.1 bit.
    kw = dict(n_chains=1, rng=8, track_every=None)
    plain = map_statistics(1.4, 0.06, 100_000, **kw)
    restart = map_statistics(1.4, 0.06, 100_000, restart_every=1000, **kw)
    assert abs((restart.mi - plain.mi) - 1.0) < 0.1
    x = simulate_map(1.4, 0.06, 100_000, rng=8)
    assert np.all(x[1000:] > 0) or np.all(x[1000:] < 0)


def test_restart_rows_are_fresh_uniform_states_shared_by_the_gains():
    r = 60
    x = simulate_map([0.5, 2.0], 0.0, r * 400 + 1, n_chains=3, restart_every=r, rng=9)
    rows = x[r::r]  # global rows 7, 14, ...: fresh states
    np.testing.assert_array_equal(rows[:, 0], rows[:, 1])  # same state stream per chain
    assert np.all(np.abs(rows) <= 1)
    # uniform on [-1, 1]: mean 0, var 1/3 (1200 draws: sd of var 0.0086, of mean 0.017)
    assert abs(rows[:, 0].mean()) < 0.07 and abs(rows[:, 0].var() - 1 / 3) < 0.04
    # between restarts the deterministic map runs: c = 2 -> sign(restart) x* (the slowest
    # start, |x| ~ 1e-4, doubles per step and needs ~14 steps; then |L| = 0.17 per step)
    before = x[2 * r - 1::r, 1]  # the row before each following restart
    np.testing.assert_allclose(before, np.sign(rows[: len(before), 1]) * 0.9575040240772687,
                               rtol=1e-9)
    np.testing.assert_allclose(x[2 * r - 1::r, 0], 0.0, atol=1e-12)  # c = 0.5 -> 0


def test_default_x0_uniform_and_shared_by_the_gains():
    x = simulate_map([0.3, 1.5], 0.1, 1, n_chains=3000, rng=10)
    np.testing.assert_array_equal(x[0, 0], x[0, 1])
    assert np.all(np.abs(x[0]) <= 1)
    assert abs(x[0, 0].var() - 1 / 3) < 0.03  # sd of var of 3000 uniforms: 0.0054


# ------------------------------------------------------------------ determinism


def test_same_seed_same_numbers():
    a = simulate_map([0.9, 1.1], 0.06, 500, n_chains=3, restart_every=50, rng=42)
    b = simulate_map([0.9, 1.1], 0.06, 500, n_chains=3, restart_every=50, rng=42)
    c = simulate_map([0.9, 1.1], 0.06, 500, n_chains=3, restart_every=50, rng=43)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    g = np.random.default_rng(42)
    assert not np.array_equal(simulate_map(1.0, 0.1, 50, rng=g), simulate_map(1.0, 0.1, 50, rng=g))
    s = np.random.SeedSequence(42)
    np.testing.assert_array_equal(simulate_map(1.0, 0.1, 50, rng=s),
                                  simulate_map(1.0, 0.1, 50, rng=np.random.SeedSequence(42)))


# ------------------------------------------------------------------ streamed statistics


def test_map_statistics_equals_the_direct_route_and_ignores_chunking():
    gains = [0.5, 1.07, 1.3]
    kw = dict(n_chains=3, restart_every=997, rng=21)
    s = map_statistics(gains, 0.06, 30_000, chunk_steps=777, track_every=1000, **kw)
    t = map_statistics(gains, 0.06, 30_000, chunk_steps=4096, track_every=1000, **kw)
    x = simulate_map(gains, 0.06, 30_000, **kw)
    acc = StreamingBinnedMI(bins=30, value_range=(-1, 1)).update(x)
    np.testing.assert_array_equal(s.mi, acc.estimate(axis=-1))
    np.testing.assert_array_equal(s.mi_chains, acc.estimate())
    np.testing.assert_array_equal(s.conditional_entropy, acc.conditional_entropy(axis=-1))
    for name in ("mi", "entropy", "conditional_entropy", "mi_chains", "history_n",
                 "history_mi", "mean", "var", "autocorr"):  # moments: per-series sums
        np.testing.assert_array_equal(getattr(s, name), getattr(t, name))
    # against numpy's pairwise sums of the whole run: equal to round-off
    np.testing.assert_allclose(s.mean, x.mean(axis=0), atol=1e-13)
    np.testing.assert_allclose(s.var, x.var(axis=0), rtol=1e-11)
    xc = x - x.mean(axis=0)
    np.testing.assert_allclose(s.autocorr, (xc[:-1] * xc[1:]).sum(0) / (xc * xc).sum(0),
                               rtol=1e-10)
    assert s.n_pairs == 29_999
    np.testing.assert_array_equal(s.history_n, np.arange(1000, 30_000, 1000))
    assert s.history_mi.shape == (29, 3) and s.history_mi_chains.shape == (29, 3, 3)
    np.testing.assert_array_equal(
        s.history_mi_chains[-1], StreamingBinnedMI().update(x[:29_001]).estimate())
    np.testing.assert_allclose(s.history_mi[-1],
                               StreamingBinnedMI().update(x[:29_001]).estimate(axis=-1))


def test_map_statistics_no_history_and_base():
    s = map_statistics(0.8, 0.1, 1000, track_every=None, rng=1)
    assert s.history_n.shape == (0,) and s.history_mi.shape == (0,)
    e = map_statistics(0.8, 0.1, 1000, track_every=None, rng=1, base=math.e)
    assert e.mi == pytest.approx(s.mi * math.log(2), rel=1e-12)


# ------------------------------------------------------------------ bad input

BAD = [
    (dict(sigma=-0.1), "sigma"),
    (dict(sigma=math.nan), "sigma"),
    (dict(c=math.inf), "c"),
    (dict(c=[0.5, math.nan]), "c"),
    (dict(c="a"), "c"),
    (dict(n_steps=0), "n_steps"),
    (dict(n_steps=2.5), "n_steps"),
    (dict(n_chains=0), "n_chains"),
    (dict(burn_in=-1), "burn_in"),
    (dict(restart_every=0), "restart_every"),
    (dict(restart_scale=0.0), "restart_scale"),
    (dict(x0=math.nan), "x0"),
    (dict(x0=[0.1, 0.2, 0.3]), "x0"),
    (dict(rng="seed"), "rng"),
]


@pytest.mark.parametrize(("kw", "name"), BAD)
def test_bad_input_raises_naming_the_argument(kw, name):
    args = dict(c=1.0, sigma=0.1, n_steps=10, n_chains=2) | kw
    with pytest.raises(ValueError, match=name):
        simulate_map(**args)
    with pytest.raises(ValueError, match=name):
        stream_map(**args)  # eagerly, not at the first next()


@pytest.mark.parametrize(("fn", "kw", "name"), [
    (stream_map, dict(chunk_steps=0), "chunk_steps"),
    (map_statistics, dict(n_steps=1), "n_steps"),
    (map_statistics, dict(track_every=0), "track_every"),
    (map_statistics, dict(bins=1), "bins"),
    (simulate_linear, dict(c=1.0), "c"),
    (simulate_linear, dict(sigma=-1.0), "sigma"),
])
def test_bad_input_other_functions(fn, kw, name):
    args = dict(c=0.5, sigma=0.1, n_steps=10) | kw
    with pytest.raises(ValueError, match=name):
        fn(**args)


@pytest.mark.parametrize(("C", "name"), [([[1.0, 0.0]], "C"), (np.eye(3), "C"),
                                         ([[1.0, math.nan], [0.0, 1.0]], "C")])
def test_bad_loop_matrix(C, name):
    with pytest.raises(ValueError, match=name):
        simulate_loop(C, 0.1, 10)
    with pytest.raises(ValueError, match="x0"):
        simulate_loop(np.eye(2), 0.1, 10, n_chains=2, x0=np.zeros((3, 2)))
