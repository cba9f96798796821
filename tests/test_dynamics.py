"""Fixed points, linear gain and stability of x -> tanh(cx) (eqs 7-10, 24)."""

import math

import numpy as np
import pytest

from predinfo_theory import dynamics as dyn
from predinfo_theory.dynamics import (
    eq10_error,
    eq10_fixed_point,
    fixed_points,
    is_stable,
    jacobian,
    linear_gain,
    stable_fixed_point,
)


@pytest.mark.parametrize("c", [1 + 1e-9, 1 + 1e-15, 1.07, 2.0, 19.0, 50.0, 1e6])
def test_fixed_points_regression(c):
    fp = fixed_points(c)
    assert len(fp) == 3
    assert abs(np.tanh(c * fp[2]) - fp[2]) <= 1e-12
    assert 0 < fp[2] <= 1.0


def test_known_value():
    # u(2) = 0.9575040240772687 (x = tanh(2x)), independent: fixed-point iteration
    u = 0.5
    for _ in range(200):
        u = math.tanh(2 * u)
    assert abs(fixed_points(2.0)[2] - u) < 1e-15


def test_stable_fixed_point_vectorised():
    cs = np.array([[-1.0, 0.0, 0.5], [1.0, 1.5, 3.0]])
    xs = stable_fixed_point(cs)
    assert xs.shape == cs.shape
    assert np.all(xs[0] == 0) and xs[1, 0] == 0
    for cv, xv in zip(cs[1, 1:], xs[1, 1:], strict=True):
        assert xv == fixed_points(cv)[2]
    assert isinstance(stable_fixed_point(2.0), float)


@pytest.mark.parametrize("c", [8.0, 12.0, 20.0, 50.0])
def test_linear_gain_large_c_no_cancellation(c):
    # App. A.3: L ~ 4 c e^{-2c} (relative corrections O(c e^{-2c})); 1 - u^2 would cancel to 0
    L = linear_gain(c)
    assert abs(L / (4 * c * math.exp(-2 * c)) - 1) < 20 * c * math.exp(-2 * c) + 1e-12


def test_is_stable():
    assert is_stable(0.5, 0.0) and not is_stable(1.5, 0.0)
    assert not is_stable(1.0, 0.0)  # marginal: |L| = 1
    assert not is_stable(-1.5, 0.0)  # unstable under the map (2-cycle attracts)
    fp = fixed_points(1.3)
    assert is_stable(1.3, fp).tolist() == [True, False, True]
    with pytest.raises(ValueError, match="fixed point"):
        is_stable(2.0, 0.3)


def test_jacobian_against_finite_differences():
    rng = np.random.default_rng(7)
    C = rng.normal(size=(2, 2))
    x = rng.normal(size=(4, 2))
    J = jacobian(C, x)
    assert J.shape == (4, 2, 2)
    h = 1e-6
    for j in range(2):
        e = np.zeros(2)
        e[j] = h
        fd = (np.tanh((x + e) @ C.T) - np.tanh((x - e) @ C.T)) / (2 * h)
        np.testing.assert_allclose(J[..., :, j], fd, atol=1e-9)  # central difference O(h^2)
    Jd = jacobian(np.diag([1.5, 1.5]), x)  # eq. 3: channels decouple
    assert np.all(Jd[..., 0, 1] == 0) and np.all(Jd[..., 1, 0] == 0)


def test_eq10_approximation():
    c = np.array([1 + 1e-6, 1.01, 1.1])
    np.testing.assert_allclose(eq10_fixed_point(c), np.sqrt(3 * (c - 1) / c**3), rtol=1e-9)
    e = eq10_error(c)
    d = c - 1
    # derived series: rel = 3d/5 - 3d^2/7 + O(d^3); the d^3 coefficient measures ~0.35
    assert np.all(np.abs(e.rel_error - (0.6 * d - 3 * d**2 / 7)) <= 0.5 * d**3 + 1e-9)
    assert np.all(e.approx < e.exact)
    assert eq10_fixed_point(1.0) == 0.0


@pytest.mark.parametrize("fn", [fixed_points, stable_fixed_point, linear_gain])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, "2"])
def test_bad_c(fn, bad):
    with pytest.raises(ValueError, match="c must"):
        fn(bad)


def test_no_stable_point_below_minus_one():
    assert fixed_points(-3.0).tolist() == [0.0]
    for fn in (stable_fixed_point, linear_gain):
        with pytest.raises(ValueError, match="c must be >= -1"):
            fn([0.5, -1.5])


def test_bad_inputs_other():
    with pytest.raises(ValueError, match="c must be >= 1"):
        eq10_fixed_point(0.9)
    with pytest.raises(ValueError, match="c must be > 1"):
        eq10_error(1.0)
    with pytest.raises(ValueError, match="square"):
        jacobian(np.ones((2, 3)), [0.0, 0.0])
    with pytest.raises(ValueError, match="x must have shape"):
        jacobian(np.eye(2), [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="c must be a finite real number"):
        fixed_points([1.0, 2.0])
    assert dyn.__all__
