"""The learning rule running: learn_map, learn_loop, exact_gradient_ascent, learn_arena."""

import math

import numpy as np
import pytest

from predinfo_theory import (
    exact_gradient_ascent,
    learn_arena,
    learn_loop,
    learn_map,
    learning_rule_fixed_point,
)
from predinfo_theory.learning import LearningDiverged, loop_mi_gradient, rule_adiabatic_point

C_STAR = 1.1910489389454203803  # sympy nsolve at 40 digits (test_derivations_learning)


def test_fixed_point_to_machine_precision():
    c, x = learning_rule_fixed_point()
    assert abs(c - C_STAR) < 1e-14
    assert abs(2 * c * x * x - 1) < 1e-15 and abs(x - math.tanh(c * x)) < 1e-15


@pytest.mark.parametrize("eps", [0.1, 0.01, 0.002])
def test_noiseless_rule_reaches_stationary_point(eps):
    # the joint (x, c) fixed point is the stationary point for every eps; 40/eps steps
    # are ~40 relaxation times
    r = learn_map([0.8, 1.6], 0.0, int(40 / eps), eps=eps)
    assert np.all(np.abs(r.c_final - C_STAR) < 1e-9)


def test_x0_zero_without_noise_never_learns_the_fixed_point():
    r = learn_map(0.5, 0.0, 100, eps=0.01, x0=0.0)
    assert r.c_final[0] == pytest.approx(0.5 + 100 * 0.01)  # Delta c = eps when x = 0


def test_trace_shapes_and_mean():
    r = learn_map(1.2, 0.1, 1000, eps=0.01, n_chains=3, decimate=1, average_last=0.5, rng=1)
    assert r.c_trace.shape == (1001, 3) and r.t.shape == (1001,)
    assert np.array_equal(r.c_trace[-1], r.c_final)
    # with decimate = 1 the recorded rows are every step: the mean of the last 500 steps
    assert np.allclose(r.c_mean, r.c_trace[501:].mean(axis=0), rtol=1e-13)
    assert np.allclose(r.c_std, r.c_trace[501:].std(axis=0), rtol=1e-8)


def test_chain_i_independent_of_n_chains():
    a = learn_map(1.2, 0.06, 5000, eps=0.01, n_chains=1, rng=7)
    b = learn_map(1.2, 0.06, 5000, eps=0.01, n_chains=4, rng=7)
    assert np.array_equal(a.c_trace[:, 0], b.c_trace[:, 0])
    assert not np.array_equal(b.c_trace[:, 0], b.c_trace[:, 1])
    c = learn_map(1.2, 0.06, 5000, eps=0.01, n_chains=1, rng=8)
    assert not np.array_equal(a.c_final, c.c_final)


def test_per_chain_parameters_match_separate_runs():
    both = learn_map([1.0, 1.4], [0.05, 0.1], 3000, eps=[0.01, 0.003], rng=3)
    one = learn_map([1.0, 1.4], 0.05, 3000, eps=0.01, rng=3)
    assert both.c_final[0] == one.c_final[0]


def test_noisy_rule_matches_adiabatic_limit():
    # eps -> 0 limit: 2 c E[x tanh(cx)] = 1 under the exact stationary density.  4 chains
    # of 1e5 steps at eps = 1e-3: SE of the mean ~3e-4, O(eps) bias ~1e-4 (measured)
    target = rule_adiabatic_point(0.1)
    r = learn_map(1.2, 0.1, 100_000, eps=1e-3, n_chains=4, rng=11)
    assert abs(r.c_mean.mean() - target) < 2e-3
    assert rule_adiabatic_point(0.0) == learning_rule_fixed_point()[0]


def test_divergence_raises_with_trace():
    with pytest.raises(LearningDiverged) as info:
        learn_map(-2.0, 0.1, 1000, eps=0.5, rng=1)
    err = info.value
    assert isinstance(err, RuntimeError) and not isinstance(err, ValueError)  # issue 20
    assert err.step < 1000 and not (-10 <= err.value <= 10)
    assert err.trace.shape[0] == err.t.shape[0] and err.t[-1] <= err.step


@pytest.mark.parametrize("kwargs, match", [
    (dict(c0=1.0, sigma=0.1, eps=0.0), "eps"),
    (dict(c0=1.0, sigma=0.1, eps=-1e-3), "eps"),
    (dict(c0=float("nan"), sigma=0.1, eps=1e-3), "c0"),
    (dict(c0=1.0, sigma=-0.1, eps=1e-3), "sigma"),
    (dict(c0=20.0, sigma=0.1, eps=1e-3), "c0"),
    (dict(c0=[1.0, 1.1], sigma=[0.1, 0.1, 0.1], eps=1e-3), "shape"),
])
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        learn_map(n_steps=10, **kwargs)


# ------------------------------------------------------------------------ two channels
def test_loop_gradient_finite_differences():
    rng = np.random.default_rng(0)
    for _ in range(5):
        C = rng.uniform(-0.7, 0.7, (2, 2))
        x = rng.uniform(-0.5, 0.5, 2)
        _, g, _ = loop_mi_gradient(C, x)
        h = 1e-6
        for i in range(2):
            for j in range(2):
                e = np.zeros((2, 2))
                e[i, j] = h
                fd = (loop_mi_gradient(C + e, x)[0] - loop_mi_gradient(C - e, x)[0]) / (2 * h)
                assert abs(fd - g[i, j]) < 1e-7  # central differences, error ~ h^2


def test_loop_gradient_diagonal_is_one_dimensional():
    cc, xx = 1.5, 0.8
    _, g, _ = loop_mi_gradient(np.diag([cc, cc]), np.array([xx, xx]))
    gp = 1 - math.tanh(cc * xx) ** 2
    Lv = cc * gp
    dIdc = Lv / ((1 - Lv**2) * math.log(2)) * gp * (1 - 2 * cc * xx * math.tanh(cc * xx))
    assert np.allclose(np.diag(g), dIdc, rtol=1e-12)


def test_loop_rules_reduce_to_rule_35():
    r = learn_loop(np.diag([1.5, 0.9]), 0.0, 20000, eps=0.01, rule="diagonal")
    assert np.allclose(np.diag(r.C_final[0]), C_STAR, atol=1e-10)
    # one step from C = c 1 with equal channel states: all three rules give the same C
    steps = [learn_loop(1.3 * np.eye(2), 0.0, 1, eps=0.01, rule=rule, x0=(0.6, 0.6)).C_final
             for rule in ("local", "lyapunov")]
    assert np.allclose(steps[0], steps[1], atol=1e-12)
    d = learn_loop(1.3 * np.eye(2), 0.0, 1, eps=0.01, rule="diagonal", x0=(0.6, 0.6)).C_final
    one = learn_map(1.3, 0.0, 1, eps=0.01, x0=0.6).c_final[0]
    assert np.allclose(np.diag(d[0]), one, atol=1e-15)


def test_loop_local_rule_decorrelates_with_noise():
    # off-diagonal increments -2 eps c y_k x_l average to zero for independent channels;
    # 3e4 steps at eps = 1e-3: fluctuation of C_12 ~0.01
    r = learn_loop(1.2 * np.eye(2), 0.06, 30000, eps=1e-3, n_chains=2, rng=2)
    assert np.max(np.abs(r.C_mean[:, [0, 1], [1, 0]])) < 0.05
    assert r.C_trace.shape[1:] == (2, 2, 2)


def test_loop_bad_input():
    with pytest.raises(ValueError, match="rule"):
        learn_loop(np.eye(2), 0.1, 10, eps=0.01, rule="hebb")
    with pytest.raises(ValueError, match="C0"):
        learn_loop(np.eye(3), 0.1, 10, eps=0.01)
    with pytest.raises(ValueError, match="eps"):
        learn_loop(np.eye(2), 0.1, 10, eps=0.0)


# ---------------------------------------------------------------------- exact gradient
def test_exact_gradient_ascent_finds_mi_maximum():
    from predinfo_theory import mi_maximum

    ref = mi_maximum(0.1, xatol=1e-9)
    for c0 in (0.8, 1.5):
        r = exact_gradient_ascent(c0, 0.1)
        assert r.converged
        assert abs(r.c_final - ref.c) < 1e-5  # both to ~1e-7; Brent vs Newton
        assert np.all(np.diff(r.mi_path) >= -1e-12)  # ascent never lowers I


def test_exact_gradient_ascent_bad_input():
    with pytest.raises(ValueError, match="sigma"):
        exact_gradient_ascent(1.0, 0.0)
    with pytest.raises(ValueError, match="c0"):
        exact_gradient_ascent(float("inf"), 0.1)


# ------------------------------------------------------------------------------ arena
def test_learn_arena_small():
    a = learn_arena(1.0, 0.06, 150, eps=0.01, n_chains=2, rng=4, entropy_steps=0, decimate=10)
    b = learn_arena(1.0, 0.06, 150, eps=0.01, n_chains=1, rng=4, entropy_steps=0, decimate=10)
    assert a.c_trace.shape == (16, 2) and a.poses.shape == (16, 2, 3)
    assert np.array_equal(a.c_trace[:, 0], b.c_trace[:, 0])  # robot 0 the same
    assert np.all(np.isnan(a.spatial_entropy))
    assert np.all(np.diff(a.c_trace[:, 0]) <= 10 * 0.01 + 1e-12)  # Delta c <= eps per step


def test_learn_arena_bad_input():
    with pytest.raises(ValueError, match="channels"):
        learn_arena(1.0, 0.06, 10, eps=0.01, channels="both")
    with pytest.raises(ValueError, match="eps"):
        learn_arena(1.0, 0.06, 10, eps=-1.0)


def test_learn_arena_accepts_one_gain_per_robot():
    # regression: the documented (n_chains,) array of initial gains used to be rejected
    r = learn_arena([0.9, 1.0, 1.1], 0.06, 20, eps=1e-3, rng=1, entropy_steps=0, decimate=1)
    assert r.c_trace.shape == (21, 3)
    np.testing.assert_array_equal(r.c_trace[0], [0.9, 1.0, 1.1])
    with pytest.raises(ValueError, match="c0 must be a scalar or have shape"):
        learn_arena([0.9, 1.0, 1.1], 0.06, 20, eps=1e-3, n_chains=2, entropy_steps=0)


def test_exact_gradient_ascent_reports_every_information_value_in_base():
    # regression: base=e converted mi_final and mi_path but not gradient
    bits = exact_gradient_ascent(1.3, 0.1, max_iter=3)
    nats = exact_gradient_ascent(1.3, 0.1, max_iter=3, base=math.e)
    # same iterations (the ascent runs in bits); only the units differ: 1 bit = ln 2 nats
    assert nats.c_final == bits.c_final
    assert nats.mi_final == pytest.approx(bits.mi_final * math.log(2), rel=1e-12)
    assert nats.gradient == pytest.approx(bits.gradient * math.log(2), rel=1e-12)
    np.testing.assert_allclose(nats.mi_path, bits.mi_path * math.log(2), rtol=1e-12)


def test_learn_map_random_x0_is_the_simulators_x0():
    # one convention for x0: default drawn from the chain's state stream, as simulate_map
    from predinfo_theory import simulate_map

    r = learn_map(1.0, 0.1, 1, eps=1e-9, n_chains=3, rng=5, decimate=1)
    x = simulate_map(1.0, 0.1, 1, n_chains=3, rng=5)
    np.testing.assert_array_equal(r.settings["x0"], x[0])


def test_loop_lyapunov_divergence_raises_learning_diverged_at_its_step():
    # regression: past the stability edge the exact gradient is NaN; C became NaN and the
    # next step's gradient raised a plain "C must be finite" instead of LearningDiverged
    kwargs = dict(eps=0.05, rule="lyapunov", rng=0, decimate=1)
    with pytest.raises(LearningDiverged, match="rule = 'lyapunov'") as info:
        learn_loop(0.5 * np.eye(2), 0.1, 3000, **kwargs)
    err = info.value
    assert err.chain == 0 and not (-10 <= err.value <= 10)  # here nan
    assert err.t[-1] == err.step and err.trace.shape == (err.step + 1, 1, 2, 2)
    bad = err.trace[-1, 0]
    assert not np.all(np.isfinite(bad) & (np.abs(bad) <= 10))
    # the same run one step shorter is fine: the error names the first step out of bounds
    before = learn_loop(0.5 * np.eye(2), 0.1, err.step - 1, **kwargs)
    assert np.all(np.abs(before.C_trace) <= 10)
    np.testing.assert_array_equal(before.C_trace, err.trace[:-1])


def test_loop_gradient_refuses_unstable_linearisation():
    """Issue 22: J = diag(g'(Cx)) C with spectral radius >= 1 has no stationary covariance.
    Before, C = 2*1 at x = 0 gave a finite, wrong MI (-1.585 bit from the negative solution
    S = -1/3) and diag(2, 1/2) a LinAlgError; a stack with one unstable C returned NaN."""
    for C, x in [(2 * np.eye(2), np.zeros(2)), (np.diag([2.0, 0.5]), np.zeros(2)),
                 (np.ones((3, 2, 2)), np.array([0.1, 0.2]))]:
        with pytest.raises(ValueError, match="spectral radius of J"):
            loop_mi_gradient(C, x)
    with pytest.raises(ValueError, match="do not broadcast"):
        loop_mi_gradient(np.stack([0.5 * np.eye(2)] * 3), np.zeros((2, 2)))
    # a stable stack: each entry equals its own call (two channels of eq. 17 at x = 0)
    cs = np.array([0.2, 0.5, 0.9])
    mi, _, _ = loop_mi_gradient(cs[:, None, None] * np.eye(2), np.zeros(2))
    np.testing.assert_allclose(mi, -np.log2(1 - cs**2), rtol=1e-13)


def test_learning_diverged_is_public_and_not_a_bad_argument():
    """Issue 20 §3: a diverged run is not a bad argument (RuntimeError, not ValueError);
    one class, exported from predinfo_theory and predinfo_theory.exceptions."""
    import predinfo_theory as P
    from predinfo_theory import exceptions

    assert P.LearningDiverged is exceptions.LearningDiverged is LearningDiverged
    assert issubclass(LearningDiverged, RuntimeError)
    assert not issubclass(LearningDiverged, ValueError)
    with pytest.raises(LearningDiverged) as info:
        P.learn_map(1.0, 0.0, 1000, eps=50.0, c_bounds=(-5.0, 5.0), rng=0, progress=False)
    assert info.value.step >= 0 and len(info.value.t) == len(info.value.trace)
