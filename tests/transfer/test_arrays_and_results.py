"""Issue 21 items 1 and 5: the exact routes over arrays, their result type, small things.

Analytic truth used here:
* linear limit: for c < 1 and sigma -> 0 the map is x' = c x + noise, so
  I = -1/2 log2(1 - c^2) (eq. 25) and the relaxation time is 1 / (1 - c);
* the conditional entropy is exactly 1/2 log2(2 pi e sigma^2) (eq. 19);
* for C = diag(c1, c2) the loop is two independent maps: I_loop = I(c1) + I(c2).
The array routes must give the scalar routes' numbers exactly (same grid, same solver).
"""

import json
import math
import pickle
import warnings

import numpy as np
import pytest

import predinfo_theory as P
from predinfo_theory import transfer as T
from predinfo_theory.transfer import ExactArray, ExactResult, ExactValue

SCALAR_ROUTES = [T.exact_mutual_information, T.exact_entropy, T.exact_conditional_entropy,
                 T.mixing_time, T.log_mixing_time]


# ------------------------------------------------------------------ scalar in, scalar out

@pytest.mark.parametrize("route", SCALAR_ROUTES)
def test_scalar_in_scalar_out_behaves_as_float(route):
    r = route(0.9, 0.06)
    assert isinstance(r, ExactValue) and isinstance(r, float) and isinstance(r, ExactResult)
    assert r.value == float(r) and type(r.value) is float
    assert r + 1.0 == float(r) + 1.0 and r * 2 == 2 * float(r)
    assert (r < float(r) + 1) and r == float(r)
    assert np.isclose(np.exp(r), math.exp(float(r)))
    assert json.loads(json.dumps(r)) == float(r)             # the report's json
    assert f"{r:.4f}" == f"{float(r):.4f}" and str(r) == repr(float(r))
    back = pickle.loads(pickle.dumps(r))
    assert back == r and back.unit == r.unit and back.nodes == r.nodes
    assert isinstance(r.error, float) and r.error >= 0
    assert "\n" not in repr(r) and len(repr(r)) < 100 and r.unit in repr(r)


def test_units():
    assert T.exact_mutual_information(0.9, 0.06).unit == "bit"
    assert T.exact_mutual_information(0.9, 0.06, base="nats").unit == "nat"
    assert T.mixing_time(0.9, 0.06).unit == "steps"
    assert P.loop_mutual_information(np.diag([0.5, 0.5]), 0.3, refine=False).unit == "bit"


def test_refinement_error_is_the_grid_difference():
    # error = |H_n - H_{2n-1}|, and below 1e-9 bit at the paper's sigma (module docstring)
    c, s = 1.07, 0.06
    r = T.exact_mutual_information(c, s)
    d = T.stationary_density(c, s)
    assert r.nodes == (d.nodes.size + 1) // 2
    assert r.error == pytest.approx(d.error, abs=1e-15) and r.error < 1e-9
    assert T.exact_conditional_entropy(c, s).error == 0.0


# ------------------------------------------------------------------ arrays

def test_mi_curve_matches_scalar_calls_and_eq25():
    c = np.linspace(0.5, 2, 61)
    i = T.exact_mutual_information(c, 0.06)
    assert isinstance(i, ExactArray) and isinstance(i, np.ndarray) and i.shape == (61,)
    assert np.array_equal(i.value, [T.exact_mutual_information(v, 0.06) for v in c])
    assert i.error.shape == (61,) and np.all(i.error < 1e-9)
    assert i.nodes.shape == (61,) and i.unit == "bit"
    # eq. 25 at small sigma (the correction is O(sigma^2), here < 1e-4 bit)
    cs = np.array([0.2, 0.5, 0.7])
    assert np.allclose(T.exact_mutual_information(cs, 0.003), -0.5 * np.log2(1 - cs**2),
                       atol=1e-4)


def test_broadcasting_like_numpy():
    c = np.array([[0.5], [1.0], [1.5]])
    s = np.array([0.05, 0.1])
    r = T.exact_entropy(c, s)
    assert r.shape == (3, 2)
    for j in range(3):
        for k in range(2):
            assert r[j, k] == T.exact_entropy(float(c[j, 0]), float(s[k]))
    h = T.exact_conditional_entropy([0.1, 2.0], s)
    assert np.allclose(h, 0.5 * np.log2(2 * np.pi * np.e * s**2), atol=1e-14)
    assert T.exact_mutual_information([], 0.1).shape == (0,)
    with pytest.raises(ValueError, match="broadcast"):
        T.exact_mutual_information([0.5, 0.6, 0.7], [0.1, 0.2])


def test_mixing_time_array_linear_limit():
    c = np.array([0.25, 0.5])
    t = T.mixing_time(c, 0.01)
    assert t.unit == "steps" and np.allclose(t, 1 / (1 - c), rtol=1e-3)
    assert np.allclose(T.log_mixing_time(c, 0.01), np.log(t), rtol=1e-12)


def test_array_result_arithmetic_is_plain_and_indexing_keeps_error():
    r = T.exact_mutual_information([0.5, 1.0, 1.5], 0.06)
    for derived in (r * 2, r - r, np.log(r + 1), r > 1):
        assert type(derived) is np.ndarray
    assert type(r.max()) is not ExactArray and int(np.argmax(r)) == 1   # I peaks near 1.07
    e = r[1]
    assert isinstance(e, ExactValue) and e.error == r.error[1] and e.unit == "bit"
    assert isinstance(r[1:], ExactArray) and np.array_equal(r[1:].error, r.error[1:])
    back = pickle.loads(pickle.dumps(r))
    assert np.array_equal(back, r) and np.array_equal(back.error, r.error)
    assert "\n" not in repr(r) and "shape (3,)" in repr(r)


@pytest.mark.parametrize("bad, match", [
    ([0.5, float("nan")], "c must be finite"),
    ([0.5, 1 + 1j], "c must be real"),
    (["a", "b"], "c must be numeric"),
])
def test_bad_array_elements_name_the_argument(bad, match):
    with pytest.raises(ValueError, match=match):
        T.exact_mutual_information(bad, 0.1)


def test_complex_sigma_is_refused_by_name_without_a_complex_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")     # no ComplexWarning from the swapped-order check
        with pytest.raises(ValueError, match="sigma must be real"):
            T.exact_mutual_information(0.5, np.array([0.5 + 0j, 1 + 1j]))


def test_exact_array_refuses_non_numbers_naming_value():
    for bad in (None, "x", [1 + 1j]):
        with pytest.raises(ValueError, match="value must be an array of real numbers"):
            ExactArray(bad, [1e-15, 2e-15])
    with pytest.raises(ValueError, match="the shape of value"):
        ExactArray(0.5, [1e-15, 2e-15])


def test_indexing_keeps_the_error_lazy():
    r = T.exact_mutual_information([0.5, 1.0], 0.06)
    e = r[0]
    assert callable(r._error) and callable(e._error)     # no refinement solve yet
    assert e.error == r.error[0] and not callable(r._error)


def test_bad_sigma_element_names_sigma_and_value():
    with pytest.raises(ValueError, match=r"sigma must be > 0, got -0.1"):
        T.exact_mutual_information(0.5, [0.1, -0.1])


# ------------------------------------------------------------------ two channels

def test_loop_routes_return_the_same_type_and_broadcast():
    Cs = np.stack([np.diag([0.7, 1.1]), np.diag([0.5, 0.5])])
    r = P.loop_mutual_information(Cs, 0.3)
    assert isinstance(r, ExactArray) and r.shape == (2,)
    one = P.loop_mutual_information(Cs[0], 0.3)
    assert isinstance(one, ExactValue) and isinstance(one, P.LoopValue)
    assert r[0] == one and r.error[0] == one.error
    # diagonal C: two independent one-channel maps (Notes of loop_mutual_information)
    ref = T.exact_mutual_information([0.7, 0.5], 0.3) + T.exact_mutual_information([1.1, 0.5],
                                                                                   0.3)
    assert np.allclose(r, ref, atol=1e-10)
    # sigma as an array against one C
    s = P.loop_wheel_mutual_information(np.diag([0.7, 1.1]), [0.3, 0.4], wheel=2,
                                        refine=False)
    assert np.allclose(s, T.exact_mutual_information(1.1, np.array([0.3, 0.4])), atol=1e-10)
    assert one + 1 == float(one) + 1            # the old LoopValue could not do this
    assert one.value == float(one)
    with pytest.raises(ValueError, match=r"C must be a 2x2 matrix"):
        P.loop_mutual_information(np.ones((3, 2)), 0.3)


def test_loop_value_old_constructor_still_works():
    v = P.LoopValue(0.5, 1e-12, 31, "bit")
    assert (v.value, v.error, v.nodes, v.unit) == (0.5, 1e-12, 31, "bit")
    with pytest.raises(ValueError, match="unit"):
        P.LoopValue(0.5, 1e-12, 31, None)
    with pytest.raises(ValueError, match="value"):
        P.LoopValue(None)


# ------------------------------------------------------------------ item 5

def test_base_names():
    i = T.exact_mutual_information(0.9, 0.06)
    assert T.exact_mutual_information(0.9, 0.06, base="nats") == pytest.approx(
        float(i) * math.log(2), rel=1e-14)
    assert T.exact_mutual_information(0.9, 0.06, base="bits") == i
    assert P.loop_entropy(np.diag([0.5, 0.5]), 0.3, base="nats", refine=False).unit == "nat"
    with pytest.raises(ValueError, match=r"base must be .*'bits'.*got 'furlongs'"):
        T.exact_mutual_information(0.9, 0.06, base="furlongs")


@pytest.mark.parametrize("route", SCALAR_ROUTES)
def test_swapped_c_and_sigma_warns(route):
    with pytest.warns(UserWarning, match="were c and sigma swapped"):
        route(0.06, 1.07)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        route(1.07, 0.06)            # the paper's order: no warning


def test_swapped_warns_in_loop_and_arena():
    with pytest.warns(UserWarning, match="swapped"):
        P.loop_mutual_information(np.diag([0.06, 0.06]), 1.07, refine=False)
    from predinfo_theory import arena
    with pytest.warns(UserWarning, match="swapped"):
        arena.run(0.06, 1.07, 10, rng=1)


def test_integral_float_counts():
    assert T.exact_mutual_information(0.9, 0.06, nodes=100.0) == \
        T.exact_mutual_information(0.9, 0.06, nodes=100)
    x = P.simulate_map(0.9, 0.06, 1e3, rng=1)
    assert x.shape == (1000, 1)
    assert np.array_equal(x, P.simulate_map(0.9, 0.06, 1000, rng=1))
    with pytest.raises(ValueError, match=r"n_steps must be an integer, got 1000.5"):
        P.simulate_map(0.9, 0.06, 1000.5, rng=1)
    with pytest.raises(ValueError, match=r"wheel must be an integer, got 1.0"):
        P.loop_wheel_mutual_information(np.diag([0.5, 0.5]), 0.3, wheel=1.0)
    m = P.PredictiveInformation(past=3.0, future=1.0)     # a measure's block lengths too
    assert (m.past, m.future) == (3, 1) and type(m.past) is int


def test_loop_gradient_ascent_names_a_bound_too_large_for_its_grid():
    with pytest.raises(ValueError, match=r"bound=83.0 is too large"):
        P.loop_gradient_ascent(0.5 * np.eye(2), 0.3, bound=83)


def test_short_reprs():
    objs = [T.stationary_density(0.9, 0.06), T.binned_quantities(0.9, 0.06),
            P.loop_stationary_density(np.diag([0.5, 0.5]), 0.3, refine=False),
            T.exact_mutual_information(np.linspace(0.5, 1, 50), 0.06)]
    for o in objs:
        assert "\n" not in repr(o) and len(repr(o)) < 120, repr(o)


def test_short_reprs_of_the_run_and_learning_results():
    from predinfo_theory import arena

    x = P.simulate_map(0.9, 0.06, 5000, rng=1)[:, 0]
    objs = [arena.run([1.0, 1.1], 0.06, 50, rng=1),
            P.permutation_test(x[:-1], x[1:], n_permutations=5, rng=1),
            P.exact_gradient_ascent(0.8, 0.06),
            P.learn_map(0.5, 0.06, 200, eps=0.01, rng=1),
            P.learn_loop(0.5 * np.eye(2), 0.1, 200, eps=0.01, rng=1),
            T.mi_maximum(0.06)]
    for o in objs:
        r = repr(o)
        assert "\n" not in r and len(r) < 120 and r.startswith(type(o).__name__), r
    assert "c (2,) 1..1.1" in repr(objs[0]) and "n_steps=50" in repr(objs[0])
    sw = P.sweep(_add, {"a": [1, 2, 3], "b": [0.5, 1.0]}, executor="serial", rng=1,
                 progress=False)
    assert repr(sw) == "SweepResult(shape (3, 2) over a (3), b (2), 6 computed, 0 loaded, 0 errors)"


def _add(a, b, rng):
    return a + b


def test_mixing_time_over_an_array_shows_progress_and_keeps_its_numbers():
    # issue 22: the last fuzz known gap (long array calls without a progress bar)
    c = np.array([0.5, 0.9, 1.1])
    with_bar = P.mixing_time(c, 0.3, progress=True)
    quiet = P.mixing_time(c, 0.3, progress=False)
    np.testing.assert_array_equal(with_bar, quiet)
    assert float(P.mixing_time(0.9, 0.3, progress=False)) == float(quiet[1])
    with pytest.raises(ValueError, match="progress must be True or False"):
        P.mixing_time(c, 0.3, progress=1)
