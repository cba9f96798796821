"""Derivations of eqs 23-28, 33 and App. A.3 (predinfo_theory.derivations.bimodal/asymptotics)."""

import math

import numpy as np
import pytest
import sympy as sp

from predinfo_theory.derivations import Derivation, derive
from predinfo_theory.derivations import asymptotics as asy
from predinfo_theory.derivations import bimodal as bi
from predinfo_theory.symbols import L, c, delta, sigma, u, z

ERRATA = {"A.3.line2", "A.3.line3"}
STATEMENTS = {**bi.STATEMENTS, **asy.STATEMENTS}


def _zero(e):
    return sp.simplify(sp.expand_log(bi._as_log(e), force=True)) == 0


@pytest.mark.parametrize("pid", sorted(STATEMENTS))
def test_statements_agree_or_are_errata(pid):
    d = derive(pid)
    assert isinstance(d, Derivation) and d.id == pid
    if pid in ERRATA:
        assert not d.agrees and d.corrected is not None
    else:
        assert d.agrees, d.note


def test_registered_through_the_package_table():
    from predinfo_theory.derivations import statements

    assert set(STATEMENTS) <= set(statements())


def test_mi_expressions_exact():
    uni, bim = bi.mi_unimodal_expr(), bi.mi_bimodal_expr()
    assert uni.free_symbols == {L} and bim.free_symbols == {L}
    assert _zero(uni + sp.log(1 - L**2) / (2 * sp.log(2)))
    assert _zero(bim - uni - 1)                                        # the extra bit
    assert _zero(bi.mi_unimodal_log1p_expr().rewrite(sp.log) - uni)


def test_gaussian_entropy_and_mode_variance():
    # H(N(u, v)) = 1/2 log2(2 pi e v), independent of the mean
    assert _zero(bi.gaussian_entropy_expr() - sp.log(2 * sp.pi * sp.E * bi.var, 2) / 2)
    assert sp.simplify(bi.mode_variance_expr() - sigma**2 / (1 - L**2)) == 0


def test_eq24_gain_at_fixed_point():
    d = derive("eq24")
    assert sp.simplify(d.steps["at_fixed_point"].rhs - c * (1 - bi.xstar**2)) == 0
    assert d.derived.rhs.subs(bi.xstar, 0) == c


def test_printed_lines_exact_offsets():
    d2 = derive("A.3.line2")
    # printed (1 + int p log2 p) - derived (1 - int p log2 p) = 2 int p log2 p = -2 H(p+)
    h = sp.log(2 * sp.pi * sp.E * sigma**2 / (1 - L**2), 2) / 2
    assert _zero(d2.steps["printed_minus_derived"] + 2 * h)
    d3 = derive("A.3.line3")
    assert _zero(d3.derived - d3.printed["A.3.line3"] - (1 / (2 * sp.log(2)) - sp.Rational(1, 2)))
    assert _zero(d3.corrected - d3.derived)
    assert _zero(d3.steps["I_with_printed_constants"] - bi.mi_bimodal_expr())


def test_mixture_gap_bound_and_joint_separation():
    b = bi.mixture_gap_bound()
    assert sp.limit(b, bi.a, sp.oo) == 0
    # bound >= the gap integral at a few separations (scipy quad of the positive integrand)
    from scipy.integrate import quad

    for av in (0.3, 1.0, 2.5):
        gap = quad(lambda y, a=av: math.log1p(math.exp(-2 * a * y))
                   * math.exp(-0.5 * (y - a) ** 2) / math.sqrt(2 * math.pi), -30, 30)[0]
        assert 0 < gap <= float(b.subs(bi.a, av))
    assert sp.simplify(bi.joint_separation_expr() - 2 * u**2 * (1 - L) / sigma**2) == 0


def test_near_bp_fixed_point_series_solves_eq9():
    w = asy.fixed_point_series_near_bp(3)
    assert sp.expand(w - (3 * delta - sp.Rational(27, 5) * delta**2
                          + sp.Rational(1377, 175) * delta**3)) == 0
    # residual of tanh(c x)/x = 1 with x^2 = w, c = 1 + delta, is O(delta^4)
    t = sp.Symbol("t", positive=True)
    ser = sp.series(sp.tanh((1 + delta) * t) / t - 1, t, 0, 8).removeO()
    resid = sp.expand(ser.subs(t, sp.sqrt(w)))
    assert all(resid.coeff(delta, k) == 0 for k in range(4))
    # against the root-finder: (u^2 - w) / delta^4 stays bounded
    from predinfo_theory.dynamics import stable_fixed_point

    for dv in (1e-3, 3e-3, 1e-2):
        ur = stable_fixed_point(1 + dv)
        assert abs(ur**2 - float(w.subs(delta, dv))) < 20 * dv**4


def test_eq33_coefficients():
    d = derive("eq33")
    assert sp.simplify(d.steps["next_coefficient"] - sp.Rational(11, 10) / sp.log(2)) == 0
    gain = derive("eq33.gain").steps["L"]
    assert gain.coeff(delta, 1) == -2 and gain.coeff(delta, 2) == sp.Rational(12, 5)
    assert _zero(asy.near_bp_mi_expr() + sp.log(delta) / (2 * sp.log(2)))


def test_large_c_series():
    q = asy.q
    eta, gain, excess = asy.large_c_series()
    assert sp.expand(eta - (2 * q + (8 * c - 2) * q**2)) == 0
    assert sp.expand(gain - (4 * c * q + (16 * c**2 - 8 * c) * q**2)) == 0
    assert sp.simplify(excess.coeff(q, 2) - 8 * c**2 / sp.log(2)) == 0
    assert _zero(asy.large_c_mi_expr() - 1 - 8 * c**2 * sp.exp(-4 * c) / sp.log(2))
    from predinfo_theory.dynamics import linear_gain

    for cv in (5.0, 8.0):
        # remainder 4c(24c^2 - 20c + 3) q^3, relative to L: ~ 24 c^2 q^2
        lser = float(gain.subs({q: math.exp(-2 * cv), c: cv}))
        assert abs(lser / linear_gain(cv) - 1) < 50 * cv**2 * math.exp(-4 * cv)


def test_gain_slope_matches_finite_differences():
    from predinfo_theory.dynamics import linear_gain, stable_fixed_point

    slope = asy.gain_slope_expr()
    target = (1 - u**2) * (1 - c - c * u**2) / (1 - c * (1 - u**2))
    assert sp.simplify(slope - target) == 0
    for cv in (1.1, 1.7, 4.0):
        h = 1e-6
        fd = (linear_gain(cv + h) - linear_gain(cv - h)) / (2 * h)
        sv = float(slope.subs({c: cv, u: stable_fixed_point(cv)}))
        assert sv < 0 and abs(fd / sv - 1) < 1e-6   # central difference error ~ h^2


def test_gamma_below_one():
    zs = np.concatenate([np.linspace(-50, -1e-3, 400), np.linspace(1e-3, 50, 400)])
    gam = sp.lambdify(z, sp.tanh(z) / z, "numpy")(zs)
    assert np.all((gam > 0) & (gam < 1))


def test_checks_report_expected_statuses(tmp_path):
    from paper_checks import runner
    from paper_checks.registry import REGISTRY, CheckContext

    runner.load_checks()
    ctx = CheckContext(out_dir=tmp_path, progress=False)
    want = {"A.3.line2": "erratum", "A.3.line3": "erratum", "A.3.mixture_entropy":
            "approximation", "A.3.joint": "approximation", "eq33.error": "approximation",
            "A.3.large_c_gain": "approximation", "A.3.large_c_mi": "approximation",
            "eq23": "extraction", "eq24": "extraction",  # eqs 23-24 are lost in the text
            "eq27.meanfield": "definition"}
    got = {s.id: runner.run_one(s, ctx) for s in REGISTRY
           if s.source.endswith("symbolic_bimodal.py")}
    assert set(STATEMENTS) | {"eq33.error", "eq27.meanfield"} == set(got)
    for cid, row in got.items():
        assert row.status.value == want.get(cid, "verified"), (cid, row.observed, row.message)
    assert 0.005 < got["eq33.error"].values["delta_err_below_0.01"] < 0.008
    assert 3.3 < got["A.3.large_c_gain"].values["c_rel_below_0.01"] < 3.8
