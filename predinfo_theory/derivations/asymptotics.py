"""Asymptotics of App. A.3: near the bifurcation point (eq. 33), large ``c``, monotonicity.

:data:`STATEMENTS` holds ``eq33``, ``eq33.gain``, ``A.3.large_c_gain``, ``A.3.large_c_mi``
and ``A.3.monotone``.  Expression functions
(numeric twins in :mod:`predinfo_theory.closed_form`): :func:`near_bp_mi_expr`
(``eq33``), :func:`near_bp_gain_expr` (``eq33_gain``), :func:`large_c_gain_expr`
(``large_c_gain``), :func:`large_c_mi_expr` (``large_c_mi``), :func:`large_c_excess_expr`
(``large_c_mi_excess``, the same minus the extra bit, for full precision).

Both expansions use the identity ``g'(c x*) = 1 - tanh^2(c x*) = 1 - x*^2`` at a fixed point,
so ``L = c (1 - x*^2)``.  Near the bifurcation point (``c = 1 + delta``) the fixed point is
expanded as ``x*^2 = w1 delta + w2 delta^2 + ...`` with coefficients solved order by order
from ``c gamma(c x*) = 1``, ``gamma(z) = tanh(z)/z``.  For large ``c`` the small parameter is
``q = e^{-2c}`` (with ``c`` kept as a separate symbol), and ``eta = 1 - x*`` solves
``eta = 2E/(1+E)``, ``E = e^{-2 c x*} = q e^{2 c eta}``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..symbols import L, c, delta, u, x, z
from . import Derivation
from ._exact import zero

__all__ = [
    "STATEMENTS",
    "fixed_point_series_near_bp",
    "near_bp_gain_expr",
    "near_bp_mi_expr",
    "large_c_series",
    "large_c_gain_expr",
    "large_c_excess_expr",
    "large_c_mi_expr",
    "gain_slope_expr",
]

LN2 = sp.log(2)
#: q = e^{-2c}, the small parameter for large c
q = sp.Symbol("q", positive=True)


_zero = zero


def _truncate(expr, var, order):
    """Polynomial part of ``expr`` in ``var`` up to and including ``var**order``."""
    e = sp.expand(expr)
    return sum(e.coeff(var, k) * var**k for k in range(order + 1))


# ------------------------------------------------------------------ near the BP
@cache
def fixed_point_series_near_bp(order: int = 3):
    """``x*^2`` at ``c = 1 + delta`` as a polynomial in ``delta`` (exact to ``delta**order``).

    Solved order by order from ``c gamma(z) = 1``, ``z^2 = c^2 x*^2``, with
    ``gamma = tanh(z)/z`` expanded to ``z**(2 order)``.

    Examples
    --------
    >>> fixed_point_series_near_bp(2)
    -27*delta**2/5 + 3*delta
    """
    ws = sp.symbols(f"w1:{order + 1}")
    w = sum(wk * delta ** (k + 1) for k, wk in enumerate(ws))
    gam = sp.series(sp.tanh(z) / z, z, 0, 2 * order + 1).removeO()
    t = sp.Symbol("t")
    gam_t = sum(gam.coeff(z, 2 * k) * t**k for k in range(order + 1))
    cc = 1 + delta
    eqn = _truncate(cc * gam_t.subs(t, cc**2 * w) - 1, delta, order + 1)
    sol: dict = {}
    for k, wk in enumerate(ws):
        (val,) = sp.solve(sp.expand(eqn.coeff(delta, k + 1)).subs(sol), wk)
        sol[wk] = val
    return sp.expand(w.subs(sol))


def _near_bp_gains(order=3):
    w = fixed_point_series_near_bp(order)
    gp = 1 - w                                               # g'(z*) = 1 - x*^2
    gain = _truncate((1 + delta) * gp, delta, order)
    return w, gp, gain


def near_bp_gain_expr():
    """``L = 1 - 2 delta`` (eq. 33's order), from the fixed-point series."""
    return _truncate(_near_bp_gains()[2], delta, 1)


@cache
def _near_bp_mi_series(order=2):
    """``I + ln(delta)/(2 ln 2)`` from eq. 26 with the series ``L``, to ``delta**(order-1)``."""
    from .bimodal import mi_bimodal_expr

    gain = _near_bp_gains(order + 1)[2]
    one_minus = sp.expand(1 - gain**2)
    ratio = sp.expand(one_minus / delta)                       # analytic: 4 - 44/5 delta ...
    rest = sp.simplify(mi_bimodal_expr().subs(L, gain) + sp.log(delta) / (2 * LN2)
                       - (1 - sp.log(ratio) / (2 * LN2)))
    if rest != 0:
        raise ArithmeticError(f"eq26 does not split as expected: {rest}")
    ser = sp.expand(sp.series(1 - sp.log(ratio) / (2 * LN2), delta, 0, order).removeO())
    return sum(sp.simplify(sp.expand_log(ser.coeff(delta, k), force=True)) * delta**k
               for k in range(order))


def near_bp_mi_expr():
    """Eq. (33): leading term ``-ln(delta) / (2 ln 2)`` of eq. 26 near the BP (bits)."""
    return -sp.log(delta) / (2 * LN2) + _near_bp_mi_series().subs(delta, 0)


def eq33_gain(printed):
    w, gp, gain = _near_bp_gains()
    eq10 = printed["eq10"] ** 2                              # "using equation (10)"
    eq10_w = sp.series(eq10.subs(c, 1 + delta), delta, 0, 3).removeO()
    gp_series = sp.series(1 - sp.tanh(z) ** 2, z, 0, 8).removeO()
    gp_direct = _truncate(gp_series.subs(z, sp.sqrt((1 + delta) ** 2 * w)), delta, 3)
    ok = (_zero(_truncate(gp, delta, 1) - printed["eq33.gprime"])
          and _zero(_truncate(gain, delta, 1) - printed["eq33.gain"])
          and _zero(_truncate(eq10_w - w, delta, 1))
          and _zero(gp_direct - _truncate(gp, delta, 3)))
    return Derivation(
        "eq33.gain", printed, sp.Eq(L, gain + sp.O(delta**4)),
        ok, steps={"x*^2": w, "x*^2 from eq. 10": eq10_w, "g'(z*)": gp,
                   "g'(z*) from the tanh series": gp_direct, "L": gain},
        note="g'(z*) = 1 - x*^2 = 1 - 3 delta + 27/5 delta^2 and L = (1 + delta) g'(z*) = "
             "1 - 2 delta + 12/5 delta^2: the printed lines hold to O(delta); eq. 10 has the "
             "right leading order but the wrong delta^2 term (-9 instead of -27/5).")


def eq33(printed):
    from .bimodal import mi_bimodal_expr

    ser = _near_bp_mi_series()
    derived = -sp.log(delta) / (2 * LN2) + ser
    ok = _zero(ser.subs(delta, 0)) and _zero(near_bp_mi_expr() - printed["eq33"])
    return Derivation(
        "eq33", printed, derived + sp.O(delta**2), ok,
        steps={"eq26": mi_bimodal_expr(), "1-L^2": sp.expand(1 - _near_bp_gains(3)[2] ** 2),
               "next_coefficient": sp.simplify(ser.coeff(delta, 1))},
        note="From eq. 26 with L = 1 - 2 delta + 12/5 delta^2: 1 - L^2 = 4 delta(1 - 11/5 delta "
             "+ ...), so I = -ln(delta)/(2 ln 2) + 11 delta/(10 ln 2) + O(delta^2); the extra "
             "bit cancels against -1/2 log2 4.")


# ------------------------------------------------------------------ large c
@cache
def large_c_series(order: int = 2):
    """``(eta, L, I - 1)`` for large ``c`` as polynomials in ``q = e^{-2c}`` (c kept apart).

    ``eta = 1 - x*``; ``L = c (2 eta - eta^2)``; ``I - 1`` from eq. 26, to ``q**(order+1)``.

    Examples
    --------
    >>> large_c_series()[1]
    4*c*q + q**2*(16*c**2 - 8*c)
    """
    from .bimodal import mi_bimodal_expr

    coeffs = sp.symbols(f"e1:{order + 1}")
    eta = sum(ek * q ** (k + 1) for k, ek in enumerate(coeffs))
    big_e = q * sp.exp(2 * c * eta)
    eqn = sp.series(eta - 2 * big_e / (1 + big_e), q, 0, order + 1).removeO()
    sol: dict = {}
    for k, ek in enumerate(coeffs):
        (val,) = sp.solve(sp.expand(eqn.coeff(q, k + 1)).subs(sol), ek)
        sol[ek] = val
    eta = sp.expand(eta.subs(sol))
    gain = _truncate(c * (2 * eta - eta**2), q, order)
    excess = sp.series(mi_bimodal_expr() - 1, L, 0, 5).removeO()
    excess_q = _truncate(excess.subs(L, gain), q, order + 1)
    return eta, gain, sp.expand(excess_q)


def large_c_gain_expr():
    """``L = 4 c e^{-2c}`` (App. A.3, large c): leading term of :func:`large_c_series`."""
    gain = large_c_series()[1]
    return (gain.coeff(q, 1) * q).subs(q, sp.exp(-2 * c))


def large_c_excess_expr():
    """``I - 1 = 8 c^2 e^{-4c} / ln 2`` (App. A.3, large c): leading term, bits."""
    excess = large_c_series()[2]
    return (excess.coeff(q, 2) * q**2).subs(q, sp.exp(-2 * c))


def large_c_mi_expr():
    """``I = 1 + 8 c^2 e^{-4c} / ln 2`` (App. A.3, large c), bits."""
    return 1 + large_c_excess_expr()


def large_c_gain(printed):
    eta, gain, _ = large_c_series()
    zp = sp.Symbol("z_pos", positive=True)
    sech2 = 1 - sp.tanh(zp) ** 2
    exact_form = 4 * sp.exp(-2 * zp) / (1 + sp.exp(-2 * zp)) ** 2
    tanh_form = _zero(sp.tanh(zp) - (1 - sp.exp(-2 * zp)) / (1 + sp.exp(-2 * zp)))
    big_e = q * sp.exp(2 * c * eta)
    via_sech = _truncate(sp.series(c * 4 * big_e / (1 + big_e) ** 2, q, 0, 3).removeO(), q, 2)
    rel = sp.expand(sp.cancel(gain / (4 * c * q) - 1))
    zstar = sp.expand(c * (1 - eta))
    lead_gp = sp.limit(exact_form / printed["A.3.large_c_gprime"].subs(z, zp), zp, sp.oo)
    lead_gain = (gain.coeff(q, 1) * q).subs(q, sp.exp(-2 * c))
    ok = (_zero(sech2 - exact_form) and tanh_form and _zero(via_sech - gain)
          and lead_gp == 1 and _zero(lead_gain - printed["A.3.large_c_gain"]))
    return Derivation(
        "A.3.large_c_gain", printed, sp.Eq(L, gain.subs(q, sp.exp(-2 * c))), ok,
        steps={"g'(z) exact": exact_form, "g'/(4e^{-2z}) - 1 in t = e^{-2z}": sp.series(
            1 / (1 + q) ** 2 - 1, q, 0, 3).removeO().subs(q, sp.Symbol("t")),
            "x*": sp.expand(1 - eta), "z*": zstar, "L/(4c e^{-2c}) - 1": rel},
        note="g'(z) = 4e^{-2|z|}/(1 + e^{-2|z|})^2; x* = 1 - 2e^{-2c} - (8c - 2)e^{-4c}, so "
             "z* = c - 2c e^{-2c} + ...: 'z* ~ c' is enough at leading order, and "
             "L = 4c e^{-2c} [1 + (4c - 2) e^{-2c} + O(c^2 e^{-4c})].")


def large_c_mi(printed):
    _, gain, excess = large_c_series()
    from .bimodal import mi_bimodal_expr

    step1 = sp.series(mi_bimodal_expr() - 1, L, 0, 3).removeO()
    printed1 = printed["A.3.large_c_mi"] - 1
    printed2 = printed["A.3.large_c_mi.c"] - 1
    algebra = _zero(printed1.subs(L, 4 * c * sp.exp(-2 * c)) - printed2)
    rel = sp.expand(sp.cancel(excess / excess.coeff(q, 2) / q**2 - 1))
    lead = (excess.coeff(q, 2) * q**2).subs(q, sp.exp(-2 * c))
    ok = _zero(step1 - printed1) and algebra and _zero(lead - printed2)
    return Derivation(
        "A.3.large_c_mi", printed,
        sp.Eq(sp.Symbol("I"), 1 + excess.subs(q, sp.exp(-2 * c))), ok,
        steps={"I - 1 in L": step1, "L^2/(2 ln 2) at L = 4c e^{-2c}": sp.simplify(
            printed1.subs(L, 4 * c * sp.exp(-2 * c))), "relative correction": rel},
        note="I - 1 = -1/2 log2(1 - L^2) = L^2/(2 ln 2) + O(L^4); with L = 4c e^{-2c}: "
             "8 c^2 e^{-4c}/ln 2 (algebra right), relative correction (8c - 4) e^{-2c}.")


# ------------------------------------------------------------------ monotonicity
@cache
def gain_slope_expr():
    """``dL/dc`` along the stable branch ``x*(c)``, by implicit differentiation, in ``(c, u)``.

    Equals ``(1 - u^2)(1 - c - c u^2) / (1 - c (1 - u^2))`` with ``u = x*``.
    """
    fp = sp.tanh(c * u) - u                    # F(u, c) = 0 on the branch u = x*(c)
    du_dc = -sp.diff(fp, c) / sp.diff(fp, u)    # implicit function theorem
    gain = c * (1 - sp.tanh(c * u) ** 2)        # L = c g'(c u), eq. 24
    slope = sp.diff(gain, c) + sp.diff(gain, u) * du_dc
    return sp.factor(sp.simplify(slope.subs(sp.tanh(c * u), u)))


def monotone(printed):
    below = sp.simplify(sp.diff(-sp.log(1 - c**2) / (2 * LN2), c))
    below_set = sp.solveset(below > 0, c, sp.Interval.open(0, 1))
    from .bimodal import mi_bimodal_expr

    dI_dL = sp.simplify(sp.diff(mi_bimodal_expr(), L))
    lp = sp.Symbol("L_pos", positive=True)
    dI_dL_pos = sp.solveset(dI_dL.subs(L, lp) > 0, lp, sp.Interval.open(0, 1))
    slope = gain_slope_expr()
    target = (1 - u**2) * (1 - c - c * u**2) / (1 - c * (1 - u**2))
    numer_neg = sp.expand((1 - c - c * u**2).subs(c, 1 + sp.Symbol("d", positive=True)))
    h2 = sp.simplify(sp.diff(sp.tanh(c * x), x, 2) + 2 * c**2 * sp.tanh(c * x)
                     * (1 - sp.tanh(c * x) ** 2))
    ok = (below_set == sp.Interval.open(0, 1) and dI_dL_pos == sp.Interval.open(0, 1)
          and _zero(slope - target) and bool(numer_neg.is_negative) and h2 == 0)
    return Derivation(
        "A.3.monotone", printed,
        sp.And(sp.Gt(below, 0), sp.Lt(sp.Symbol("dL/dc"), 0)), ok,
        steps={"dI25/dc (L = c)": below, "dI26/dL": dI_dL, "dL/dc": slope,
               "1 - c - c u^2 at c = 1 + d": numer_neg,
               "d2/dx2 tanh(cx) + 2c^2 tanh sech^2": h2},
        note="Below: dI/dc = c/((1 - c^2) ln 2) > 0 on (0, 1).  Above: dI/dL = L/((1 - L^2) ln 2)"
             " > 0 and dL/dc = (1-u^2)(1-c-cu^2)/(1-L) < 0, since 1-c-cu^2 < 0 for c > 1 and "
             "L < 1 at the stable branch (tanh(cx) - x is strictly concave on x > 0, vanishes at "
             "0 and u, so its slope c(1-u^2) - 1 at u is negative).")


STATEMENTS = {
    "eq33": eq33, "eq33.gain": eq33_gain, "A.3.large_c_gain": large_c_gain,
    "A.3.large_c_mi": large_c_mi, "A.3.monotone": monotone,
}
