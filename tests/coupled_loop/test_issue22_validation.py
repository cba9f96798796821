"""Issue 22 (findings 3, 4, 6, 7, 8) in the coupled loop: tolerances, choices, tuples and
extreme sigma are refused up front with a ValueError naming the argument."""

import math

import numpy as np
import pytest

from predinfo_theory import coupled_loop as L

C = np.diag([0.5, 0.5])


@pytest.mark.parametrize("gtol", [math.inf, math.nan, 0.0, -1e-5, "1e-5", 1e-5 + 0j, True])
def test_gradient_ascent_refuses_bad_gtol(gtol):
    # finding 3: gtol=inf used to return the start with converged=True
    with pytest.raises(ValueError, match="gtol"):
        L.loop_gradient_ascent(C, 0.3, gtol=gtol)


@pytest.mark.parametrize("xatol", [math.inf, math.nan, 0.0, 1e-4 + 1j, "x"])
def test_mi_maximum_refuses_bad_xatol(xatol):
    with pytest.raises(ValueError, match="xatol"):
        L.loop_mi_maximum(0.3, xatol=xatol)


@pytest.mark.parametrize("refine", [math.inf, math.nan, "abc", 1, None, np.array([True])])
@pytest.mark.parametrize("fn", [L.loop_mutual_information, L.loop_entropy,
                                L.loop_stationary_density, L.loop_mixing_time,
                                L.loop_grid_size])
def test_refine_must_be_a_bool(fn, refine):
    with pytest.raises(ValueError, match="refine"):
        fn(C, 0.3, refine=refine)


@pytest.mark.parametrize("sigma", [1e308, 1e-320, 5e-324, math.inf, -0.1, 1e7])
def test_extreme_sigma_is_refused_by_name(sigma):
    # finding 8: scipy / Overflow / ZeroDivision errors at 1e308 and 1e-320
    for call in (lambda: L.loop_mutual_information(C, sigma, refine=False),
                 lambda: L.loop_gaussian_information(C, sigma),
                 lambda: L.loop_mi_family("symmetric", [0.5], [0.0], sigma),
                 lambda: L.loop_ground_truth(sigma),
                 lambda: L.loop_rule_endpoints(sigma, [C], C_star=C, mi_star=0.1)):
        with pytest.raises(ValueError, match="sigma"):
            call()


@pytest.mark.parametrize("c_range", [0.5, (0.5,), (1.0, 0.5), (math.nan, 1.0), "ab",
                                     (0.0, 1e308)])
def test_mi_maximum_ranges_are_validated(c_range):
    with pytest.raises(ValueError, match="c_range"):
        L.loop_mi_maximum(0.3, c_range=c_range)


@pytest.mark.parametrize("n_scan", [7, (7,), (2, 7), (7.5, 7), "77", (10**12, 3)])
def test_mi_maximum_n_scan_is_validated(n_scan):
    with pytest.raises(ValueError, match="n_scan"):
        L.loop_mi_maximum(0.3, n_scan=n_scan)


@pytest.mark.parametrize("family", [np.array(["symmetric"]), 1, None, "sym"])
def test_family_choice_is_validated_before_comparison(family):
    # finding 6: an array used to give numpy's "truth value of an array is ambiguous"
    with pytest.raises(ValueError, match="family"):
        L.loop_controller(family, 1.0)
    with pytest.raises(ValueError, match="family"):
        L.loop_mi_family(family, [0.5], [0.0], 0.3)


@pytest.mark.parametrize("quantity", [np.array(["mi"]), 1, "total"])
def test_quantity_choice_is_validated(quantity):
    with pytest.raises(ValueError, match="quantity"):
        L.loop_mi_maximum(0.3, quantity=quantity)


@pytest.mark.parametrize("wheel", [0, 3, 1.0, "1", None, np.array([1])])
def test_marginal_wheel_is_validated(wheel):
    # finding 7: LoopDensity.marginal(0) raised a bare KeyError
    d = L.loop_stationary_density(C, 0.3, refine=False)
    with pytest.raises(ValueError, match="wheel"):
        d.marginal(wheel)


def test_marginals_of_a_diagonal_loop_are_equal():
    d = L.loop_stationary_density(C, 0.3, refine=False)
    np.testing.assert_allclose(d.marginal(1), d.marginal(2), rtol=1e-10, atol=1e-12)
    assert abs(float(d.weights @ d.marginal(1)) - 1.0) < 1e-10


@pytest.mark.parametrize("kwargs, name", [
    ({"eps": math.nan}, "eps"), ({"eps": "abc"}, "eps"), ({"eps": -1.0}, "eps"),
    ({"mi_star": math.nan}, "mi_star"), ({"rules": ["nope"]}, "rules"),
    ({"rules": 1}, "rules"), ({"rules": np.array(["local"])}, "rules"),
    ({"starts": [[0.5, 0.0]]}, "starts"), ({"starts": [[[math.nan, 0], [0, 0.5]]]}, "starts"),
])
def test_rule_endpoints_raise_instead_of_failure_rows(kwargs, name):
    # finding 4: bad arguments came back as NaN rows carrying the error text
    args = dict(starts=[C], C_star=C, mi_star=0.1, rules=["local"], n_steps=50, rng=1)
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        L.loop_rule_endpoints(0.3, **args)


def test_rule_endpoints_valid_call_gives_finite_rows():
    rows = L.loop_rule_endpoints(0.3, [C], C_star=C, mi_star=0.1, rules="local",
                                 n_steps=50, rng=1)
    assert len(rows) == 1 and rows[0]["failure"] == ""
    assert np.all(np.isfinite(rows[0]["C_end"])) and math.isfinite(rows[0]["mi_end"])


@pytest.mark.parametrize("names", [5, [], ["nope"], [1]])
def test_ground_truth_names_are_validated(names):
    with pytest.raises(ValueError, match="names"):
        L.loop_ground_truth(0.3, names=names)


def test_gaussian_information_refuses_a_spectral_radius_at_one():
    with pytest.raises(ValueError, match="spectral radius"):
        L.loop_gaussian_information(np.diag([1.0 - 1e-12, 0.0]))
