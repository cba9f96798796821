"""The compiled kernels of simulate and learning (issue 18): one step equals the reference
step, the reductions are the same bits whatever the chunking, chains or executor, and
importing the package does not load numba."""

import math
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from predinfo_theory import learn_loop, learn_map
from predinfo_theory.simulate import (
    _kernel,
    _rule_kernel,
    binned_run_task,
    map_statistics,
    simulate_linear,
    simulate_loop,
    simulate_map,
)

ULP = np.finfo(float).eps


def _states(n, seed=0):
    g = np.random.default_rng(seed)
    return g.uniform(-1.5, 1.5, n), g.standard_normal(n)


# ------------------------------------------------------------------ one step = reference


def test_map_kernel_step_equals_the_reference_step():
    # eq. (6): one row from given states against numpy; the only difference is the C
    # library's tanh against numpy's SIMD tanh (measured: <= 3 ulp of tanh, i.e.
    # <= 3 * 2^-53 absolute, as |tanh| < 1): 1e-15 << the 1e-12 of issue 18
    gains = np.array([0.5, 1.07, 2.0, -3.0])
    x, xi = _states(257)
    prev = np.tile(x, (gains.size, 1))
    out = np.empty((1, gains.size, x.size))
    _kernel.map_rows(out, xi[:, None], 0, 0.06, gains, prev.copy())
    ref = np.tanh(gains[:, None] * x) + 0.06 * xi
    np.testing.assert_allclose(out[0], ref, rtol=0, atol=4 * ULP)
    assert np.max(np.abs(out[0] - ref)) < 1e-12


def test_tanh_of_the_kernels_is_the_c_library_tanh():
    # the kernels' tanh is math.tanh bit for bit; numpy's vectorised tanh differs from it
    # in the last bits (measured on this machine: up to 3 ulp on N(0, 4) arguments)
    z = np.random.default_rng(1).normal(0, 2, 4000)
    out = np.empty((z.size, 1, 1))
    _kernel.map_rows(out, np.zeros((1, z.size)), 0, 0.0, np.ones(1), z[:1].reshape(1, 1))
    x = np.empty((1, 1))
    got = np.empty(z.size)
    for k, v in enumerate(z):  # one step from each z with gain 1 and no noise
        x[0, 0] = v
        _kernel.map_rows(out[:1], np.zeros((1, 1)), 0, 0.0, np.ones(1), x)
        got[k] = out[0, 0, 0]
    np.testing.assert_array_equal(got, [math.tanh(v) for v in z])
    ulps = np.abs(got - np.tanh(z)) / np.spacing(np.abs(np.tanh(z)))
    assert ulps.max() <= 4


def test_linear_and_loop_kernel_steps_equal_the_reference():
    x, xi = _states(64, seed=2)
    out = np.empty((1, 1, x.size))
    _kernel.linear_rows(out, xi[:, None], 0, 0.3, np.array([0.7]), x[None].copy())
    np.testing.assert_array_equal(out[0, 0], 0.3 * xi + 0.7 * x)  # the same arithmetic
    C = np.array([[1.2, -0.4], [0.3, 0.8]])
    p = np.random.default_rng(3).uniform(-1, 1, (50, 2))
    nz = np.random.default_rng(4).standard_normal((50, 2))
    out = np.empty((1, 50, 2))
    _kernel.loop_rows(out, nz, 0, 0.05, np.ascontiguousarray(C.T), p.copy())
    np.testing.assert_allclose(out[0], np.tanh(p @ C.T) + 0.05 * nz, rtol=0, atol=1e-15)


def test_rule_kernel_step_equals_rule_30():
    # one step of eq. (30): c' = c + eps (1 - 2 c x y), y = tanh(c x), x' = y + sigma xi
    c, x = np.array([0.8, 1.2, 1.9]), np.array([0.3, -0.6, 0.9])
    xi, eps, sig = np.array([[0.5], [-1.0], [2.0]]), np.full(3, 0.01), np.full(3, 0.1)
    cc, xx = c.copy(), x.copy()
    rec, sums, comp = np.empty((2, 3)), np.zeros((2, 3)), np.zeros((2, 3))
    bad, val = np.full(3, -1, dtype=np.int64), np.zeros(3)
    _rule_kernel.learn_map_block(cc, xx, eps, 2 * eps, sig, xi, 0, 1, 1, 0, -10.0, 10.0,
                                 rec, sums, comp, bad, val)
    y = np.tanh(c * x)
    np.testing.assert_allclose(cc, c + eps * (1 - 2 * c * x * y), rtol=0, atol=1e-15)
    np.testing.assert_allclose(xx, y + 0.1 * xi[:, 0], rtol=0, atol=1e-15)
    assert np.all(bad == -1) and np.array_equal(rec[1], cc)


# ------------------------------------------------------------------ reductions: same bits


def test_map_statistics_moments_are_the_same_bits_whatever_the_chunking_and_chains():
    gains = [0.5, 1.07, 1.3]
    kw = dict(restart_every=997, rng=21, track_every=None, progress=False)
    a = map_statistics(gains, 0.06, 20_000, n_chains=3, chunk_steps=777, **kw)
    b = map_statistics(gains, 0.06, 20_000, n_chains=5, chunk_steps=4096, **kw)
    c = map_statistics(gains[1], 0.06, 20_000, n_chains=2, chunk_steps=1, **kw)
    for name in ("mean", "var", "autocorr", "mi_chains"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name)[..., :3])
        np.testing.assert_array_equal(getattr(c, name), getattr(a, name)[1, :2])


def test_map_statistics_moments_are_accurate_sums():
    # compensated sums: the moments agree with exactly rounded sums (math.fsum) to a few
    # ulp, far better than the n * eps ~ 4e-12 of a plain running sum of 20 000 values
    x = simulate_map(0.9, 0.3, 20_000, rng=3)[:, 0]
    s = map_statistics(0.9, 0.3, 20_000, rng=3, track_every=None, progress=False)
    n = x.size
    mean = math.fsum(x) / n
    var = math.fsum((x - mean) ** 2) / n
    r1 = math.fsum((x[:-1] - mean) * (x[1:] - mean)) / (n * var)
    assert abs(s.mean[0] - mean) < 1e-16 + 4 * ULP * abs(mean)
    assert abs(s.var[0] / var - 1) < 1e-13 and abs(s.autocorr[0] - r1) < 1e-13


def test_binned_run_task_the_same_whatever_the_executor():
    from predinfo_theory.sweeps import sweep

    grid = {"c": [(0.5, 1.2)], "sigma": [0.1], "n_steps": [3000], "seed": range(3)}
    serial = sweep(binned_run_task, grid, executor="serial", rng=4, progress=False)
    with ThreadPoolExecutor(2) as ex:
        threads = sweep(binned_run_task, grid, executor=ex, rng=4, progress=False)
    for name in ("mi", "mean", "var", "autocorr"):
        np.testing.assert_array_equal(serial.to_array(name), threads.to_array(name))


def test_learn_map_reductions_the_same_bits_whatever_the_chains_and_blocks(monkeypatch):
    from predinfo_theory.learning import rule

    kw = dict(eps=1e-3, rng=7, progress=False, decimate=7)
    one = learn_map(1.2, 0.06, 20_000, n_chains=1, **kw)
    four = learn_map(1.2, 0.06, 20_000, n_chains=4, **kw)
    monkeypatch.setattr(rule, "block_steps", lambda n: 333)  # kernel blocks of 333 steps
    small = learn_map(1.2, 0.06, 20_000, n_chains=2, **kw)
    for name in ("c_mean", "c_std", "c_final", "x_final", "c_trace"):
        a = getattr(one, name)
        np.testing.assert_array_equal(a, getattr(four, name)[..., :1])
        np.testing.assert_array_equal(a, getattr(small, name)[..., :1])
    np.testing.assert_array_equal(one.t, np.arange(0, 20_001, 7))


def test_learn_loop_reductions_the_same_bits_whatever_the_chains_and_blocks(monkeypatch):
    from predinfo_theory.learning import loop

    kw = dict(eps=1e-3, rng=2, decimate=5)
    one = learn_loop(1.2 * np.eye(2), 0.06, 10_000, n_chains=1, **kw)
    three = learn_loop(1.2 * np.eye(2), 0.06, 10_000, n_chains=3, **kw)
    monkeypatch.setattr(loop, "block_steps", lambda n: 101)
    small = learn_loop(1.2 * np.eye(2), 0.06, 10_000, n_chains=2, **kw)
    for name in ("C_mean", "C_final", "x_final"):
        np.testing.assert_array_equal(getattr(one, name), getattr(three, name)[:1])
        np.testing.assert_array_equal(getattr(one, name), getattr(small, name)[:1])
    np.testing.assert_array_equal(one.C_trace, small.C_trace[:, :1])


def test_learn_map_divergence_in_a_later_block_reports_the_first_step(monkeypatch):
    from predinfo_theory.learning import LearningDiverged, rule

    monkeypatch.setattr(rule, "block_steps", lambda n: 4)
    with pytest.raises(LearningDiverged) as info:
        learn_map([1.0, -2.0], 0.1, 1000, eps=[1e-3, 2.0], rng=1, decimate=1,
                  progress=False)
    err = info.value
    # chain 1 leaves [-10, 10] at step 6, in the second block of 4 steps (steps 4-7), and
    # was inside one step before: the first step out is reported, not the block's end
    assert err.chain == 1 and err.step == 6 and not (-10 <= err.value <= 10)
    assert err.t[-1] == err.step and err.trace[-1, 1] == err.value
    assert -10 <= err.trace[-2, 1] <= 10


def test_simulators_keep_their_shapes_for_many_gain_shapes():
    x = simulate_map(np.array([[0.5, 1.0, 1.5], [0.7, 0.9, 1.1]]), 0.1, 5, n_chains=2, rng=0)
    assert x.shape == (5, 2, 3, 2)
    np.testing.assert_array_equal(x[:, 1, 2], simulate_map(1.1, 0.1, 5, n_chains=2, rng=0))
    assert simulate_linear([0.1, 0.2], 1.0, 4, n_chains=3, rng=0).shape == (4, 2, 3)
    assert simulate_loop(np.eye(2), 0.1, 4, n_chains=3, rng=0).shape == (4, 3, 2)


def test_importing_the_package_does_not_load_numba():
    code = ("import sys, predinfo_theory, predinfo_theory.simulate, predinfo_theory.learning;"
            "from predinfo_theory import simulate_map, learn_map;"
            "assert 'numba' not in sys.modules, 'numba imported';"
            "simulate_map(1.0, 0.1, 3); assert 'numba' in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=300)
