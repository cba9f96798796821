"""The counterexamples of issue 11 (and of the fuzz test's first runs), pinned as plain tests.

Each asserts either the exact answer (with the reason in a comment) or a clear error
naming the argument.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

import predinfo_theory as pt
from predinfo_theory import arena
from predinfo_theory._validation import WorkTooLargeError
from predinfo_theory.information import delay_embed

RNG = np.random.default_rng(11)
X = RNG.standard_normal(500)


def test_mi_maximum_refuses_a_nan_tolerance():
    with pytest.raises(ValueError, match="xatol must be finite"):
        pt.mi_maximum(0.06, xatol=float("nan"))
    with pytest.raises(ValueError, match="xatol must be > 0"):
        pt.mi_maximum(0.06, xatol=0.0)


def test_ksg_of_two_constants_is_zero_not_twelve_bits():
    # I(X; Y) = 0 when X is constant (H(X) = 0 bounds it); the raw KSG formula gives
    # psi(k) + psi(N) - 2 psi(1) ~ 12 bits here
    assert pt.mutual_information(np.ones(500), np.ones(500), estimator="ksg") == 0.0


@pytest.mark.parametrize("value", [1e308, 5e-324, 1.0])
def test_two_equal_counts_are_one_bit_whatever_their_size(value):
    # p = (1/2, 1/2) exactly, H = 1 bit; summing 1e308 + 1e308 overflowed to inf (H = 0)
    assert pt.entropy_from_counts(np.array([value, value])) == 1.0
    assert pt.mi_from_counts(np.array([[value, 0.0], [0.0, value]])) == 1.0


def test_miller_madow_refuses_non_integer_counts():
    with pytest.raises(ValueError, match="counts must be integer counts"):
        pt.entropy_from_counts([1.5, 2.5], miller_madow=True)
    with pytest.raises(ValueError, match="miller_madow must be True or False"):
        pt.entropy_from_counts([1, 2], miller_madow=1)


def test_complex_series_are_refused_not_truncated():
    with pytest.raises(ValueError, match="x must be real"):
        pt.mutual_information(X + 1e-3j, X)
    with pytest.raises(ValueError, match="c must be real"):
        pt.simulate_map(np.array([0.5 + 1j]), 0.06, 10)


def test_gaussian_estimator_on_an_exact_linear_relation_is_infinite():
    # Y = 2X + 1 with X continuous: I(X; Y) = +inf exactly (H(Y | X) = -inf); the
    # estimator says so with inf (the information helpers' choice, issue 13), not a
    # large finite number from a nearly singular determinant; warned (issue 22)
    with pytest.warns(pt.DegenerateCovarianceWarning):
        assert pt.mutual_information(X, 2 * X + 1, estimator="gaussian") == math.inf


def test_gaussian_estimator_has_no_overflow_near_the_float_limit():
    # MI is scale-free: the same samples times 1e300 give the same value
    y = X + 0.5 * RNG.standard_normal(500)
    ref = pt.mutual_information(X, y, estimator="gaussian")
    assert pt.mutual_information(1e300 * X, 1e300 * y, estimator="gaussian") == \
        pytest.approx(ref, rel=1e-9)  # round-off of the rescaled moments only


def test_cell_index_of_nan_is_an_error_not_a_huge_negative_index():
    with pytest.raises(ValueError, match="x must be finite"):
        arena.Arena.paper().cell_index(float("nan"), float("nan"))


@pytest.mark.parametrize("name", ["wheel_mass", "body_mass"])
def test_denormal_masses_are_refused(name):
    with pytest.raises(ValueError, match=f"{name} must be >= 0.001"):
        arena.RobotParams(**{name: 5e-324})


def test_a_non_finite_robot_state_stops_the_world_naming_the_robot(monkeypatch):
    w = arena.World(n_chains=3, rng=1)
    real_advance = arena.World._advance   # the compiled step World.step runs (issue 18)

    def broken(self, target):  # the physics returning NaN for robot 2 (a fault)
        real_advance(self, target)
        self.state.vx[2] = np.nan

    monkeypatch.setattr(arena.World, "_advance", broken)
    with pytest.raises(ValueError, match="robot 2: its state became non-finite by step 1"):
        w.step(np.zeros((3, 2)))


def test_transfer_operator_names_its_resolvable_range():
    with pytest.raises(ValueError, match=r"at c = 1.07 it resolves sigma in \[0.000538, 93"):
        pt.exact_mutual_information(1.07, 1e-320)
    # the stated lower end is the true one (to the grid's integer rounding): just above it
    # the operator is built, just below it is refused
    assert math.isfinite(pt.exact_conditional_entropy(1.07, 0.000545))
    assert pt.exact_mutual_information(1.07, 0.000545) > 0
    with pytest.raises(ValueError, match="MAX_NODES"):
        pt.exact_mutual_information(1.07, 0.000530)
    with pytest.raises(ValueError, match=r"at sigma = 0.06 it resolves \|c\| <= 74.98"):
        pt.exact_entropy(1e308, 0.06)


def test_arpack_failure_at_c_near_zero_falls_back_to_the_exact_answer():
    # c ~ 0: the odd operator vanishes (ARPACK's start vector is annihilated), lambda_2 = 0
    # and the mixing time 1 / (1 - lambda_2) is exactly one step
    assert pt.mixing_time(5e-324, 0.06) == 1.0


def test_run_with_no_gains_is_an_error():
    with pytest.raises(ValueError, match="c must hold at least one gain"):
        arena.run([], 0.06, 100)


def test_delay_embed_validates_and_takes_a_1d_series():
    pb, fb = delay_embed(np.arange(5.0), 2, 1)
    np.testing.assert_array_equal(pb, [[0, 1], [1, 2], [2, 3]])
    np.testing.assert_array_equal(fb, [[2], [3], [4]])
    for kwargs, match in [({"past": 0}, "past must be >= 1"), ({"future": 1.5}, "future"),
                          ({"past": 5}, "past \\+ future must be <= the series length")]:
        with pytest.raises(ValueError, match=match):
            delay_embed(np.arange(5.0), **{"past": 2, "future": 1, **kwargs})
    with pytest.raises(ValueError, match="series must be finite"):
        delay_embed(np.array([1.0, np.nan, 2.0]), 1, 1)


@pytest.mark.parametrize("kwargs, match", [
    ({"n_steps": 100, "n_chains": 10**12}, "n_chains"),
    ({"n_steps": 10**12}, "n_steps .*stream_map"),
])
def test_oversized_simulations_are_refused_up_front(kwargs, match):
    t0 = time.perf_counter()
    with pytest.raises(WorkTooLargeError, match=match):
        pt.simulate_map(0.9, 0.06, **kwargs)
    # refused before any work (no timing assertion: the value is for the reader)
    assert math.isfinite(time.perf_counter() - t0)


def test_meanfield_names_c_and_sigma_where_it_cannot_resolve():
    with pytest.raises(ValueError, match="sigma = 5e-324 is too small to resolve c_eff"):
        pt.effective_gain(1.2, 5e-324)
    with pytest.raises(ValueError, match=r"\|c\| \* sigma must be <= 1e\+100"):
        pt.mi_meanfield(1e308, 0.06)
