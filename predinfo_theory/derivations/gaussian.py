"""Derivations of the linear Gaussian channel: eqs (11)-(22), (31)-(32), App. A.1, A.2.

Equations 11-14, 17-22 and 31-32 are lost in the extracted text; they are reconstructed
from the surrounding text (Sec. 3.1: the channel x_{t+1} = c x_t + xi_{t+1} with white
Gaussian noise xi ~ N(0, sigma^2), line 233; eq. 15, its joint density; App. A.2, which
prints the stationary density N(0, sigma^2/(1 - c^2)) under its integral and ends with
I = -1/2 log2(1 - c^2), "the result used in the main text"), each with the evidence and
the reading in :mod:`predinfo_theory.paper` (kind ``reconstruction``), and each
reconstruction is *derived* here, by sympy integration, not restated.

The sympy model (densities, moments, the restricted symbol ``w = 1 - c^2``, :func:`mi_expr`)
is :mod:`.gaussian_model`; eqs 31-32 and App. A.1 (predictive information of Markov chains)
are derived in :mod:`.markov`.  Both are re-exported here, and :data:`STATEMENTS` lists
every statement of eqs 11-22, 31-32, A.1 and A.2.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..symbols import c, s, sigma, x, x1, xi
from ._exact import zero
from .gaussian_model import (
    _D,
    LOG2,
    OO,
    _log2,
    _mi_w,
    _nice,
    _same,
    _to_c,  # noqa: F401  (re-exported)
    _to_w,
    expect13,
    expect_joint,
    gauss,
    joint_moment,
    mi_expr,
    moment13,
    p13,
    p14,
    p15,
    stationary_variance,
    w,
)
from .markov import STATEMENTS as _MARKOV_STATEMENTS
from .markov import _markov_mi, autocovariance, block_mi_ratio  # noqa: F401  (re-exported)

__all__ = ["STATEMENTS", "mi_expr", "w", "gauss", "p13", "p14", "p15",
           "stationary_variance", "joint_moment", "expect_joint", "expect13",
           "autocovariance", "block_mi_ratio"]


# -- eqs 11-15: the channel and its densities ------------------------------------------

def eq11(printed):
    lin = sp.series(sp.tanh(c * x), x, 0, 3).removeO()
    return _D("eq11", printed, sp.Eq(x1, lin + xi),
              zero(lin + xi - printed["eq11"]), {"tanh(cx) to first order": lin},
              note="Eq. (8) for one channel linearised at x = 0: tanh(cx) = cx + O(x^3).")


def eq12(printed):
    p = printed["eq12"]
    m = [sp.integrate(xi**n * p, (xi, -OO, OO)) for n in range(3)]
    ok = m[0] == 1 and m[1] == 0 and sp.simplify(m[2] - sigma**2) == 0
    return _D("eq12", printed, p, ok,
              {"int p": m[0], "E xi": m[1], "E xi^2": m[2]},
              note="The noise density is normalised with mean 0 and variance sigma^2.")


def eq13(printed):
    v = stationary_variance()
    p = printed["eq13"]
    derived = gauss(x, 0, v)
    norm = moment13(0)
    var13 = moment13(2)
    # invariance: int p(x1 | s) p(s) ds = p(x1)
    kernel = gauss(x1, c * s, sigma**2) * p13(s)
    pushed = sp.integrate(kernel, (s, -OO, OO), conds="none")
    invariant = sp.simplify(_to_w(pushed) - p13(x1)) == 0
    ok = (_same(derived, p) and norm == 1 and _same(var13, v) and invariant
          and sp.simplify(v - sigma**2 / (1 - c**2)) == 0)
    return _D("eq13", printed, derived, ok,
              {"v = c^2 v + sigma^2 solved": v, "int p": norm, "E x^2": var13,
               "int p(x1|s) p(s) ds": sp.simplify(_to_w(pushed)), "invariant": invariant},
              note="Variance sigma^2/(1-c^2) from the recursion; the density is normalised, "
                   "has that variance and is invariant under the kernel (14) (0 < c < 1).")


def eq14(printed):
    pxi = gauss(xi, 0, sigma**2)
    jac = sp.diff(x1 - c * x, x1)  # xi = x1 - c x, |d xi / d x1| = 1
    derived = pxi.subs(xi, x1 - c * x) * jac
    norm = sp.integrate(derived, (x1, -OO, OO))
    mean = sp.simplify(sp.integrate(x1 * derived, (x1, -OO, OO)))
    ok = (zero(derived - printed["eq14"]) and zero(derived - p14()) and norm == 1
          and zero(mean - c * x))
    return _D("eq14", printed, derived, ok,
              {"change of variables xi = x1 - c x": jac, "int dx1": norm, "mean": mean},
              note="Density of x1 = c x + xi given x, by change of variables (Jacobian 1).")


def eq15(printed):
    derived = p15()
    ratio = sp.simplify(_to_w(printed["eq15"] / derived))
    norm = joint_moment(0, 0)
    alt = sp.sqrt((1 - c**2) / (2 * sigma**2 * sp.pi)) * sp.exp(
        -((x1 - c * x) ** 2 + (1 - c**2) * x**2) / (2 * sigma**2))
    alt_ratio = sp.simplify(_to_w(alt / derived))  # negative control: another reading
    return _D("eq15", printed, derived, ratio == 1 and norm == 1,
              {"printed / (p14 p13)": ratio, "int int p": norm,
               "other reading sqrt((1-c^2)/(2 sigma^2 pi)) / product": alt_ratio},
              note="The printed prefactor sqrt(1-c^2)/(2 sigma^2 pi) and exponent equal the "
                   "product of (13) and (14) exactly; the square root must cover (1-c^2) only "
                   "(over the whole fraction the density would not be normalised).")


# -- eqs 16-22: mutual information and entropies -----------------------------------------

def eq16(printed):
    first = _log2(p15()) - _log2(p13(x1)) - _log2(p13(x))
    second = _log2(p14()) - _log2(p13(x1))
    forms_equal = _same(first, second)
    i_first = expect_joint(first)
    i_second = _mi_w()
    return _D("eq16", printed, i_second, forms_equal and _same(i_first, i_second),
              {"integrands equal": forms_equal, "<log2 p/(p p)>": i_first,
               "int int p log2 p(x|s)/p(x)": i_second},
              note="Both integrands are equal (p15 = p14 p13) and both double integrals give "
                   "-log2(w)/2 with w = 1 - c^2; sigma drops out.")


def eq17(printed):
    derived = mi_expr().rewrite(sp.log)
    return _D("eq17", printed, derived, _same(derived, printed["eq17"]),
              {"double integral (w = 1-c^2)": _mi_w()},
              note="(lost, reconstructed) I(X_{t+1};X_t) = -1/2 log2(1 - c^2), from eq. (16).")


@cache
def entropies():
    """H(X), H(X_{t+1}|X_t), H(X_{t+1}, X_t), H(X_{t+1}) in bits, by integration (in w)."""
    hx = expect13(-_log2(p13(x)))
    hcond = expect_joint(-_log2(p14()))
    hjoint = expect_joint(-_log2(p15()))
    marg = sp.integrate(p15(), (x, -OO, OO), conds="none")  # p(x1) from the joint
    marg_ok = sp.simplify(_to_w(marg) - p13(x1)) == 0
    hnext = expect_joint(-_log2(p13(x1))) if marg_ok else None
    return {"H(X)": hx, "H(X1|X)": hcond, "H(X1,X)": hjoint, "H(X1)": hnext,
            "p(x1) = p13(x1)": marg_ok}


def _entropy(pid, key, printed, note):
    h = entropies()[key]
    return _D(pid, printed, _nice(h), _same(h, printed[pid]), {"-int p log2 p": h},
              note=note)


def eq18(printed):
    return _entropy("eq18", "H(X)", printed, "By integrating (13).")


def eq19(printed):
    return _entropy("eq19", "H(X1|X)", printed,
                    "-int int p log2 p(x1|x) over (15); independent of c.")


def eq20(printed):
    return _entropy("eq20", "H(X1,X)", printed, "By integrating -p log2 p over (15).")


def eq21(printed):
    e = entropies()
    i = e["H(X1)"] - e["H(X1|X)"]
    return _D("eq21", printed, _nice(i),
              e["p(x1) = p13(x1)"] and _same(i, _mi_w()),
              {"H(X1)": e["H(X1)"], "p(x1) from the joint is (13)": e["p(x1) = p13(x1)"]},
              note="The marginal of x1 integrated from (15) is (13); the difference equals (17).")


def eq22(printed):
    e = entropies()
    i = 2 * e["H(X)"] - e["H(X1,X)"]
    return _D("eq22", printed, _nice(i),
              _same(i, _mi_w()), {"2H(X) - H(X1,X)": i},
              note="Stationarity gives H(X_{t+1}) = H(X_t); the result equals (17).")


# -- App. A.2 ------------------------------------------------------------------------------

def A2(printed):
    h = entropies()["H(X)"]
    return _D("A.2", printed, _nice(h), _same(h, printed["eq18"]), {"H(X)": h},
              note="H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2)) by integration (same as eq. 18).")


def A2_quadratic_form(printed):
    val = expect_joint(printed["A.2.quadratic_form"])
    return _D("A.2.quadratic_form", printed, val, zero(val - 1), {"value": val},
              note="E(x-cs)^2 = sigma^2 and (1-c^2) E s^2 = sigma^2: half their sum over sigma^2.")


def A2_inner_integral(printed):
    inner = sp.integrate(p14() * (x1 - c * x) ** 2 / sigma**2, (x1, -OO, OO), conds="none")
    integrand = p13(x) * (inner + (1 - c**2) * x**2 / sigma**2) / 2
    val = sp.simplify(_to_w(sp.integrate(sp.expand(_to_w(integrand)), (x, -OO, OO),
                                         conds="none")))
    return _D("A.2.inner_integral", printed, val,
              _same(integrand, printed["A.2.inner_integral"]) and val == 1,
              {"int dx p(x|s)(x-cs)^2/sigma^2": sp.simplify(inner), "value": val},
              note="After the x-integration the printed single integral is exact and equals 1.")


def A2_joint_entropy(printed):
    h = entropies()["H(X1,X)"]
    p = printed["A.2.joint_entropy"]
    corrected = _log2(2 * sp.pi * sigma**2) - _log2(1 - c**2) / 2 + _log2(sp.E)
    nats = sp.log(2 * sp.pi * sigma**2) - sp.log(1 - c**2) / 2 + 1
    nats_ok = _same(h * LOG2, nats)
    agrees, corrected_ok = _same(h, p), _same(h, corrected)
    return _D("A.2.joint_entropy", printed, _nice(h), agrees, corrected=corrected,
              erratum=not agrees and corrected_ok,
              steps={"H(X,S) bits": h, "corrected verified": corrected_ok,
                     "printed form right in nats (ln, +1)": nats_ok,
                     "printed - derived (bits)": sp.simplify(_to_w(p - h))},
              note="-int p log2 p = log2(2 pi sigma^2/sqrt(1-c^2)) + log2(e) x (quadratic-form "
                   "value 1): the last term is log2(e), not 1 (the +1 holds only in nats).")


def A2_mi(printed):
    e = entropies()
    i = 2 * e["H(X)"] - e["H(X1,X)"]
    with_printed_h = 2 * e["H(X)"] - printed["A.2.joint_entropy"]
    return _D("A.2.mi", printed, _nice(i), _same(i, printed["A.2.mi"]),
              {"2H(X) - H(X,S)": i,
               "with the printed H(X,S)": _nice(with_printed_h),
               "offset from the printed H(X,S)": _nice(with_printed_h - i)},
              note="With the derived entropies the MI is -1/2 log2(1-c^2); the printed +1 in "
                   "H(X,S) would leave an offset log2(e) - 1 unless H(X) is also in nats.")


STATEMENTS = {
    "eq11": eq11, "eq12": eq12, "eq13": eq13, "eq14": eq14, "eq15": eq15, "eq16": eq16,
    "eq17": eq17, "eq18": eq18, "eq19": eq19, "eq20": eq20, "eq21": eq21, "eq22": eq22,
    **_MARKOV_STATEMENTS,
    "A.2": A2, "A.2.quadratic_form": A2_quadratic_form,
    "A.2.inner_integral": A2_inner_integral, "A.2.joint_entropy": A2_joint_entropy,
    "A.2.mi": A2_mi,
}
