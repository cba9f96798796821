"""Derivations of the learning rule (eqs 29-30, 34-35, App. A.4) and their numeric twins."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory import closed_form
from predinfo_theory.derivations import derive, statements
from predinfo_theory.derivations import learning_rule as lr
from predinfo_theory.derivations import multichannel as mc
from predinfo_theory.symbols import L, c, eps, eps0, x

FAST_IDS = [k for k in lr.STATEMENTS if not k.startswith("eq35.multichannel")]


@pytest.mark.parametrize("pid", FAST_IDS)
def test_statement_agrees(pid):
    d = derive(pid)
    assert d.id == pid
    assert d.agrees, d.note


def test_multichannel_statements_agree():
    for pid in ("eq35.multichannel.lyapunov", "eq35.multichannel.gradient",
                "eq35.multichannel.reduction"):
        assert derive(pid).agrees, pid


def test_registered_in_package_table():
    table = statements()
    for pid in lr.STATEMENTS:
        assert pid in table
    assert derive("eq30").agrees


def test_zero_test_can_fail():
    # the printed dI/dL without its ln 2, and dL/dc with a wrong sign, must be rejected
    assert not lr._zero(lr.dI_dL_expr() - L / (1 - L**2))
    assert not lr._zero(lr.dL_dc_expr() - (1 + 2 * c * x * sp.tanh(c * x))
                        * (1 - sp.tanh(c * x) ** 2))


def test_dI_dL_closed_form():
    assert sp.simplify(lr.dI_dL_expr() - L / ((1 - L**2) * sp.log(2))) == 0


def test_eq34_absorbed_constant_is_one_over_ln2():
    ratio = sp.simplify(eps0 * lr.dI_dc_expr()
                        / (lr.eps_expr() * (1 - 2 * c * x * sp.tanh(c * x))))
    assert sp.simplify(ratio - 1 / sp.log(2)) == 0


def test_stationary_point_digits():
    import mpmath as mp

    cs, xs = lr.rule_stationary_point(prec=40)
    with mp.workdps(40):
        xm = mp.findroot(lambda v: v - mp.tanh(1 / (2 * v)), mp.mpf("0.65"))
        assert abs(xs - xm) < mp.mpf(10) ** -35
        assert abs(cs - 1 / (2 * xm**2)) < mp.mpf(10) ** -35
    assert round(float(cs), 3) == 1.191


def test_total_derivative_against_finite_differences():
    from predinfo_theory.dynamics import linear_gain, stable_fixed_point

    f = closed_form.numeric("A.4.total_dL_dc")
    cs = np.array([1.05, 1.191, 1.7, 2.5])
    h = 1e-6
    fd = (np.asarray(linear_gain(cs + h)) - np.asarray(linear_gain(cs - h))) / (2 * h)
    # central differences: error ~ h^2 L''' + 1e-16/h ~ 1e-10
    assert np.allclose(f(cs * np.asarray(stable_fixed_point(cs))), fd, atol=1e-8)
    assert np.all(f(np.linspace(1e-3, 15, 500)) < 0)
    # near the BP (z -> 0): L = 1 - 2 delta + ..., so dL/dc -> -2
    assert abs(f(1e-4) + 2) < 1e-6


finite = dict(allow_nan=False, allow_infinity=False)


@given(st.floats(1e-4, 1.0, **finite), st.floats(0.05, 3.0, **finite),
       st.floats(-1.2, 1.2, **finite), st.floats(-1.0, 1.0, **finite))
def test_rule_twins_match_numpy(e, cc, xx, yy):
    assert math.isclose(closed_form.numeric("eq30")(e, cc, xx, yy), e - 2 * e * cc * xx * yy,
                        rel_tol=1e-12, abs_tol=1e-15)
    r35 = closed_form.numeric("eq35")(e, cc, xx)
    assert math.isclose(r35, e * (1 - 2 * cc * xx * math.tanh(cc * xx)), rel_tol=1e-12,
                        abs_tol=1e-15)
    assert r35 <= e  # c x g(cx) = z tanh z >= 0


@given(st.floats(0.05, 3.0, **finite), st.floats(-1.0, 1.0, **finite))
def test_dI_dc_twin_matches_numpy(cc, xx):
    gp = 1 - math.tanh(cc * xx) ** 2
    Lv = cc * gp
    if abs(Lv) > 0.999:
        return
    expect = Lv / ((1 - Lv * Lv) * math.log(2)) * gp * (1 - 2 * cc * xx * math.tanh(cc * xx))
    assert math.isclose(closed_form.numeric("A.4.dI_dc")(cc, xx), expect, rel_tol=1e-9,
                        abs_tol=1e-12)
    eps_val = closed_form.numeric("eq34")(1.0, cc, xx)
    assert math.isclose(eps_val, cc * gp**2 / (1 - Lv * Lv), rel_tol=1e-9)


def test_lyapunov_gradient_numeric_vs_symbolic():
    from predinfo_theory.learning import loop_mi_gradient

    K, Kadj, J = mc.lyapunov_gradient()
    Jv = np.array([[0.3, -0.2], [0.25, 0.4]])
    sub = {J[i, j]: sp.Rational(str(Jv[i, j])) for i in range(2) for j in range(2)}
    Ks = np.array(K.subs(sub).evalf(20), dtype=float)
    # loop_mi_gradient takes C and x; with x = 0 the gains are g'(0) = 1, so J = C
    _, _, Kn = loop_mi_gradient(Jv, np.zeros(2))
    assert np.allclose(Kn, Ks, rtol=1e-12, atol=1e-14)


def test_online_rule_symbols():
    assert lr.online_rule_expr().free_symbols == {eps, c, x, sp.Symbol("y", real=True)}
