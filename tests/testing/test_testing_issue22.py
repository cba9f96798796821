"""Issue 22 finding 7 in the public test kit: every argument validated, by name."""

import math

import numpy as np
import pytest

import predinfo_theory as P
from predinfo_theory.testing import (
    EstimatorReport,
    ExactCase,
    LinearGaussian,
    TanhMap,
    check_estimator,
    exact_cases,
    get_exact_case,
    register_exact_case,
)


@pytest.mark.parametrize("name", [[1], {"a": 1}, None, 3, "no/such/case"])
def test_get_exact_case_refuses_unknown_or_unhashable_names(name):
    with pytest.raises(ValueError, match="name"):
        get_exact_case(name)


@pytest.mark.parametrize("kwargs, name", [
    ({"max_dim": math.nan}, "max_dim"), ({"max_dim": 0}, "max_dim"),
    ({"max_dim": 1.5}, "max_dim"), ({"kind": ["mi"]}, "kind"), ({"measure": 3}, "measure"),
    ({"tags": 5}, "tags"), ({"tags": [1]}, "tags"),
])
def test_exact_cases_filters_are_validated(kwargs, name):
    with pytest.raises(ValueError, match=name):
        exact_cases(**kwargs)


def test_exact_cases_filter_by_dimension():
    cases = exact_cases(max_dim=1)
    assert cases and all(max(c.dims) <= 1 for c in cases)


@pytest.mark.parametrize("kwargs, name", [
    ({"name": ""}, "name"), ({"name": 3}, "name"), ({"process": 1.0}, "process"),
    ({"definition": "pi"}, "definition"), ({"tags": (1,)}, "tags"),
])
def test_exact_case_is_validated_at_construction(kwargs, name):
    args = {"name": "fuzz/pi", "process": TanhMap(0.5, 0.3),
            "definition": P.PredictiveInformation(1, 1)}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        ExactCase(**args)


def test_exact_case_exact_validates_base_and_converts():
    case = get_exact_case("gaussian/ar1(0.8)/mi")
    assert math.isclose(case.exact(math.e), case.exact_bits * math.log(2), rel_tol=1e-14)
    with pytest.raises(ValueError, match="base"):
        case.exact(1)
    with pytest.raises(ValueError, match="replace"):
        register_exact_case(case, replace="yes")


@pytest.mark.parametrize("observe", [math.inf, "series", {}, {"a": [5]}, {"a": []},
                                     {"a": [0.5]}, {1: [0]}])
def test_linear_gaussian_observe_is_validated(observe):
    with pytest.raises(ValueError, match="observe"):
        LinearGaussian([[0.5]], [[1.0]], observe)


@pytest.mark.parametrize("A, Q, name", [
    ([0.5], [[1.0]], "A"), ([[0.5]], [[-1.0]], "Q"), ([[0.5]], [[0.0]], "Q"),
    ([[0.5, 0.1], [0.0, 0.5]], [[1.0, 0.3], [0.0, 1.0]], "Q"), ([[1 - 1e-12]], [[1.0]], "A"),
    ([[0.5]], [[1e300]], "Q"),
])
def test_linear_gaussian_matrices_are_validated(A, Q, name):
    with pytest.raises(ValueError, match=name):
        LinearGaussian(A, Q)


def test_report_row_validates_case_and_n():
    report = check_estimator(P.Gaussian(), "gaussian/ar1(0.8)/mi", lengths=(100, 200),
                             n_repeats=2)
    assert isinstance(report, EstimatorReport)
    assert report.row("gaussian/ar1(0.8)/mi").n == 200
    for case, n, name in [(["x"], None, "case"), ("gaussian/ar1(0.8)/mi", math.nan, "n"),
                          ("gaussian/ar1(0.8)/mi", 150, "case"), ("nope", None, "case")]:
        with pytest.raises(ValueError, match=name):
            report.row(case, n)
    assert np.isfinite(report.row("gaussian/ar1(0.8)/mi", 100).bias)


@pytest.mark.parametrize("call, name", [
    (lambda S: S.noises("x"), "low"), (lambda S: S.noises(np.ones(2)), "low"),
    (lambda S: S.gains(None, 0.3), "regime"), (lambda S: S.gains("bimodal", []), "sigma"),
    (lambda S: S.map_parameters(sigma_range=None), "sigma_range"),
    (lambda S: S.map_parameters(sigma_range=(0.5, 0.5)), "sigma_range"),
    (lambda S: S.map_series(math.nan), "n_steps"), (lambda S: S.ar_coefficients(True), "order"),
    (lambda S: S.ar_coefficients(margin=math.nan), "margin"),
    # margin 0 would admit the unit roots (a non-stationary "stationary AR"); a range with
    # no point of the 0.01 grid was a Hypothesis InvalidArgument deep in the draw
    (lambda S: S.ar_coefficients(margin=0.0), "margin"),
    (lambda S: S.ar_coefficients(2, margin=0.0), "margin"),
    (lambda S: S.noises(0.051, 0.059), "low, high"),
    (lambda S: S.ar_series(order=np.ones(2)), "order"),
])
def test_strategies_validate_their_arguments(call, name):
    from predinfo_theory.testing import strategies

    with pytest.raises(ValueError, match=name):
        call(strategies)


@pytest.mark.parametrize("coefficients", [1.0, [0.5, 0.6], [1e300], np.ones(300)])
def test_ar_process_refuses_nonstationary_or_huge_orders(coefficients):
    with pytest.raises(ValueError, match="coefficients"):
        P.testing.ar_process(coefficients)
