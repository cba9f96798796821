"""Derivations of the learning rule: eqs (29)-(30), (34)-(35) and Appendix A.4.

Every function of :data:`STATEMENTS` *derives* its result with sympy (``diff``, implicit
differentiation, ``solve`` of the Lyapunov equation, ``nsolve``) and compares it with the
formula as printed.  The ``*_expr`` functions return the expressions that
:mod:`predinfo_theory.closed_form` lambdifies (entries ``eq30``, ``eq35``,
``A.4.total_dL_dc``).

Conventions: ``z = c x`` with ``x`` the fixed point (held fixed, as the paper does, except
in :func:`total_dL_dc_expr`, statement ``A.4.total_derivative``), ``g = tanh``,
``g' = 1 - g^2``, ``L = c g'(z)`` (eq. 24), ``I = theta + I~`` with
``I~ = -1/2 log2(1 - L^2)`` (eqs 25-26; theta = 0 below, 1 above the bifurcation point).
"""

from __future__ import annotations

import sympy as sp

from ..symbols import Itilde, L, c, eps, eps0, g_f, theta, x, y, z
from . import Derivation
from ._exact import as_log, with_g, zero

__all__ = [
    "STATEMENTS",
    "mi_tilde_expr",
    "dI_dL_expr",
    "dL_dc_expr",
    "dI_dc_expr",
    "eps_expr",
    "rule_expr",
    "online_rule_expr",
    "total_dL_dc_expr",
    "rule_stationary_point",
]

LN2 = sp.log(2)
_theta = theta
_t = sp.Symbol("t", positive=True)  # t = tanh(z) on the stable branch, z > 0


def _g(arg):
    return sp.tanh(arg)


def _gp(arg):
    return 1 - sp.tanh(arg) ** 2


_zero = zero


def _rsimp(expr):
    """Cheap simplification: tanh atoms as symbols, cancel and factor, tanh put back."""
    expr = sp.sympify(expr)
    atoms = sorted(expr.atoms(sp.tanh), key=sp.default_sort_key)
    repl = {a: sp.Symbol(f"_t{i}") for i, a in enumerate(atoms)}
    back = {v: k for k, v in repl.items()}
    return sp.factor(sp.cancel(sp.together(expr.xreplace(repl)))).xreplace(back)


# --------------------------------------------------------------- expressions (numeric twins)
def mi_tilde_expr():
    """``I~(L) = -1/2 log2(1 - L^2)`` (eq. 25; eq. 26 without the extra bit), bits: the
    Gaussian-channel MI *derived* by integration (:func:`.bimodal_model.mi_unimodal_expr`)."""
    from .bimodal_model import mi_unimodal_expr

    return as_log(mi_unimodal_expr())


def _L_of_cx():
    return c * _gp(c * x)


def dI_dL_expr():
    """``dI/dL`` derived by ``diff`` of ``theta + I~(L)`` (App. A.4), in terms of ``L``."""
    return sp.simplify(sp.diff(_theta + mi_tilde_expr(), L))


def dL_dc_expr():
    """``dL/dc`` at fixed ``x`` for ``L = c g'(c x)``, derived (App. A.4)."""
    return sp.diff(_L_of_cx(), c)


def dI_dc_expr():
    """``dI/dc = dI/dL * dL/dc`` at fixed ``x`` as a function of ``(c, x)``, derived."""
    return dI_dL_expr().subs(L, _L_of_cx()) * dL_dc_expr()


def eps_expr():
    """Effective learning rate of eq. (34) as printed: ``eps0 e^{2 ln2 I~} (1 - g^2)^2 c``."""
    itilde = mi_tilde_expr().subs(L, _L_of_cx())
    return eps0 * sp.exp(2 * LN2 * itilde) * (1 - _g(c * x) ** 2) ** 2 * c


def rule_expr():
    """Rule (35) as printed: ``Delta c = eps - 2 eps c x g(c x)``."""
    return eps - 2 * eps * c * x * _g(c * x)


def online_rule_expr():
    """Rule (30) as printed: ``Delta c = eps - 2 eps c x_t y_t`` (``x`` is x_t, ``y`` is y_t)."""
    return eps - 2 * eps * c * x * y


def _stable_branch():
    """The stable fixed point for c > 1 parametrised by ``z = c x* > 0``: x* = tanh z."""
    xs = sp.tanh(z)
    cs = z / sp.tanh(z)
    return cs, xs


def _total_dL_dc_general():
    """``dL/dc`` including ``dx*/dc`` by implicit differentiation of ``x = tanh(c x)``."""
    F = x - _g(c * x)
    dxdc = -sp.diff(F, c) / sp.diff(F, x)  # implicit function theorem
    Lcx = _L_of_cx()
    total = sp.diff(Lcx, c) + sp.diff(Lcx, x) * dxdc
    return total, dxdc


def total_dL_dc_expr():
    """Total ``dL/dc`` on the stable branch (c > 1) as a function of ``z = c x* > 0``.

    Derived by implicit differentiation and reduced to
    ``g'(z) (t - z (1 + t^2)) / (t (1 - L))`` with ``t = tanh z``, ``L = z (1 - t^2)/t``.
    """
    total, _ = _total_dL_dc_general()
    cs, xs = _stable_branch()
    # on the branch tanh(c x*) = tanh(z): write it as t, cancel, and put tanh(z) back
    expr = total.subs({c: cs, x: xs}).subs(sp.tanh(z), _t)
    return sp.factor(sp.cancel(sp.together(expr))).subs(_t, sp.tanh(z))


def rule_stationary_point(prec: int = 30):
    """Stationary point of rule (30) at the fixed point: ``1 = 2 c x^2``, ``x = tanh(c x)``.

    Solved by ``sympy.nsolve`` at ``prec`` decimal digits; returns ``(c, x)`` as sympy
    Floats.  The positive root is unique: with ``c = 1/(2 x^2)`` the remaining equation
    ``x = tanh(1/(2x))`` has an increasing left and a decreasing right side on ``x > 0``.
    """
    eqs = [1 - 2 * c * x**2, x - sp.tanh(c * x)]
    sol = sp.nsolve(eqs, [c, x], [sp.Float("1.2"), sp.Float("0.65")], prec=prec)
    return sol[0], sol[1]


# ----------------------------------------------------------------------------- statements
def _p(printed, key):
    """A printed form with g = tanh (line 156), I~ = the derived MI, L = c g'(c x), z = c x."""
    e = with_g(printed[key], printed["eq2.g"], g_f, z)
    return e.subs({Itilde: mi_tilde_expr(), L: _L_of_cx()}).subs(z, c * x)


def _A4_dI_dL(printed) -> Derivation:
    derived = dI_dL_expr()
    itilde = mi_tilde_expr()
    first = printed["A.4.dI_dL"]
    second = printed["A.4.dI_dL.exp"].subs(Itilde, itilde)
    exp_form = sp.simplify(sp.exp(2 * LN2 * itilde))
    ok = _zero(derived - first) and _zero(derived - second)
    return Derivation(
        "A.4.dI_dL", printed=printed, derived=derived, agrees=ok,
        steps={"I": _theta + itilde, "dI/dL (diff; theta constant)": derived,
               "e^{2 ln2 I~}": exp_form, "second printed form": sp.simplify(second)},
        note="diff of theta + I~ with I~ derived by integration; e^{(2 ln 2) I~} = "
             "1/(1-L^2), so both printed forms equal the derivative.")


def _A4_dL_dc(printed) -> Derivation:
    derived = sp.expand(dL_dc_expr())
    g = printed["eq2.g"]
    gp_d, gpp_d = sp.diff(g, z), sp.diff(g, z, 2)
    line1 = _p(printed, "A.4.dL_dc")
    line2 = _p(printed, "A.4.dL_dc.line2")
    ok_gp = _zero(gp_d - with_g(printed["A.4.g_prime"], g, g_f, z))
    ok_gpp = _zero(gpp_d - with_g(printed["A.4.g_second"], g, g_f, z))
    ok = ok_gp and ok_gpp and _zero(derived - line1) and _zero(derived - line2)
    return Derivation(
        "A.4.dL_dc", printed=printed, derived=derived, agrees=ok,
        steps={"L": _L_of_cx(), "g'": gp_d, "g''": gpp_d,
               "printed g' = 1 - g^2": ok_gp, "printed g'' = -2 g g'": ok_gpp,
               "line 1 (g' + c x g'')": line1, "line 2 ((1-2zg) g')": line2},
        note="diff of c g'(c x) in c at fixed x; both printed lines and the printed "
             "identities for g = tanh equal the derivatives.")


def _A4_dI_dc(printed) -> Derivation:
    derived = dI_dc_expr()
    product = _p(printed, "A.4.dI_dc")
    ok = _zero(derived - product)
    return Derivation(
        "A.4.dI_dc", printed=printed, derived=derived, agrees=ok,
        steps={"chain rule dI/dL * dL/dc": derived, "printed product": product},
        note="chain rule of the derived dI/dL and dL/dc, compared with the printed product.")


def _A4(printed) -> Derivation:
    """End to end: diff of the printed I = theta + I~(L(c, x)) in c equals the printed dI/dc."""
    full = printed["A.4"].subs(L, _L_of_cx())
    derived = sp.diff(full, c)
    product = _p(printed, "A.4.dI_dc")
    ok = _zero(derived - product) and _zero(full - _theta - mi_tilde_expr().subs(
        L, _L_of_cx()))
    return Derivation(
        "A.4", printed=printed, derived=derived, agrees=ok,
        steps={"I(c) at fixed x": full, "d/dc directly": derived},
        note="direct diff in c of the printed I at fixed x equals the printed chain-rule "
             "product of App. A.4; the printed I~ equals the derived MI.")


def _learning_step():
    """eps0 dI/dc at fixed x, dI/dc derived by diff of I = theta + I~(c g'(c x))."""
    full = _theta + mi_tilde_expr().subs(L, _L_of_cx())
    return eps0 * sp.diff(full, c)


def _eq34(printed) -> Derivation:
    grad = _learning_step()
    eps_printed = _p(printed, "eq34")
    ratio = _rsimp(grad / (eps_printed * (1 - 2 * c * x * sp.tanh(c * x))))
    ok = _zero(ratio - 1 / LN2)
    return Derivation(
        "eq34", printed=printed, derived=ratio, agrees=ok,
        steps={"eps0 dI/dc": grad, "printed eps": eps_printed,
               "ratio (the absorbed constant)": ratio},
        note="eps0 dI/dc (diff of the derived I) = (1/ln 2) * eps_printed * (1 - 2cxg(cx)) "
             "exactly: the printed eps holds with the constant 1/ln 2 absorbed into eps0.")


def _eq35(printed) -> Derivation:
    step = _learning_step()
    eps_printed = _p(printed, "eq34")
    derived = sp.expand(_rsimp(step * LN2 / eps_printed) * eps)  # eq 29 in units of eps
    rule = _p(printed, "eq35")
    ok = _zero(derived - rule)
    return Derivation(
        "eq35", printed=printed, derived=derived, agrees=ok,
        steps={"eps0 dI/dc": step, "eps0 dI/dc * ln 2 / eps_printed": derived / eps},
        note="eq (29) with dI/dc derived by diff, written with the printed eps of eq (34) "
             "(1/ln 2 absorbed), is eps - 2 eps c x g(cx).")


def _eq29(printed) -> Derivation:
    h = sp.Symbol("h", positive=True)  # stands for eps0
    G = sp.Symbol("G", real=True)  # the gradient, a constant during the step
    full = mi_tilde_expr().subs(L, _L_of_cx())
    grad = sp.diff(full, c)
    first = sp.diff(full.subs(c, c + h * G), h).subs(h, 0).subs(G, grad)
    ok = _zero(first - grad**2)
    step = h * _rsimp(first)
    return Derivation(
        "eq29", printed=printed, derived=step, agrees=ok,
        steps={"dI/dc": grad, "I(c + eps0 dI/dc) - I(c) to O(eps0)": step},
        note="eq. (29) defines the rule; to first order in eps0 a step raises I by "
             "eps0 (dI/dc)^2 >= 0 (h stands for eps0).")


def _eq30(printed) -> Derivation:
    xt, yt = sp.symbols("x_t y_t", real=True)
    d35 = _eq35(printed)
    online = d35.derived.subs(sp.tanh(c * x), yt).subs(x, xt)
    rule30 = printed["eq30"].subs({x: xt, y: yt})
    ok = _zero(online - rule30)
    return Derivation(
        "eq30", printed=printed, derived=online, agrees=ok and d35.agrees,
        steps={"rule 35 (derived)": d35.derived, "x -> x_t, g(cx) -> y_t": online},
        note="the derived rule (35) with the fixed point replaced by the current sensor value "
             "x_t and g(cx) by the motor value y_t = g(c x_t).")


def _eq30_stationary(printed) -> Derivation:
    cs, xs = rule_stationary_point(prec=40)
    rule30 = printed["eq30"]
    stationary = sp.solve(sp.Eq(rule30.subs(y, x), 0), c)[0]
    printed_cond = sp.solve(sp.Eq(printed["eq30.stationary"], 1), c)[0]
    value = printed["eq30.value"]
    digits = len(str(value).rstrip("0").split(".")[1]) if "." in str(value) else 0
    half_ulp = sp.Rational(1, 2 * 10**digits)
    ok = (_zero(stationary - printed_cond) and abs(cs - value) <= half_ulp
          and abs(2 * cs * xs**2 - 1) < 1e-30 and abs(xs - sp.tanh(cs * xs)) < 1e-30)
    return Derivation(
        "eq30.stationary", printed=printed, derived=sp.Eq(c, cs), agrees=bool(ok),
        steps={"Delta c = 0 at y = x": sp.Eq(c, stationary), "c": cs, "x": xs,
               "printed value": value, "rounding half-width": half_ulp},
        note=f"nsolve at 40 digits; the printed {value} is the correct {digits}-decimal "
             "rounding iff |c - printed| <= half a unit of its last digit.")


def _eq30_anti_hebbian(printed) -> Derivation:
    xy = sp.Symbol("xy", real=True)
    rule = eps - 2 * eps * c * xy
    slope = sp.diff(rule, xy)
    # with y_t = g(c x_t): c x_t y_t = z tanh z (z = c x_t), even in z and > 0 for z > 0
    w = sp.Symbol("w", positive=True)
    term = (c * x * y).subs(y, _g(c * x)).subs(x, z / c)
    even = sp.simplify(term.subs(z, -z) - term) == 0
    positive = bool((w * sp.tanh(w)).is_positive)
    ok = sp.simplify(slope + 2 * eps * c) == 0 and even and positive
    return Derivation(
        "eq30.anti_hebbian", printed=printed, derived=slope, agrees=ok,
        steps={"d(Delta c)/d(x_t y_t)": slope, "c x_t y_t with y_t = g(c x_t)": term,
               "even in z": even, "positive for z > 0": positive},
        note="the increment falls with the pre x post product x_t y_t (slope -2 eps c < 0 for "
             "c > 0): anti-Hebbian; and c x_t y_t = z tanh z >= 0, so Delta c <= eps always.")


def _A4_total_derivative(printed) -> Derivation:
    total, dxdc = _total_dL_dc_general()
    reduced = total_dL_dc_expr()
    t = sp.tanh(z)
    Lz = z * (1 - t**2) / t
    closed = (1 - t**2) * (t - z * (1 + t**2)) / (t * (1 - Lz))
    ok_closed = _zero(reduced - closed)
    # signs on z > 0: z - tanh z > 0 (derivative tanh^2 >= 0, zero at 0) and
    # 1 - L > 0 <=> sinh(2z) > 2z (derivative 2 cosh 2z - 2 > 0, zero at 0)
    ok_num = _zero(sp.diff(z - sp.tanh(z), z) - sp.tanh(z) ** 2)
    ok_den = _zero(sp.diff(sp.sinh(2 * z) - 2 * z, z) - 2 * (sp.cosh(2 * z) - 1))
    ok_link = _zero((1 - Lz) * t * sp.cosh(z) ** 2 * 2 - (sp.sinh(2 * z) - 2 * z))
    ok_dx = _zero(dxdc - x * _gp(c * x) / (1 - c * _gp(c * x)))
    ok = ok_closed and ok_num and ok_den and ok_link and ok_dx
    return Derivation(
        "A.4.total_derivative",
        printed=printed,
        derived=reduced, agrees=ok,
        steps={"dx*/dc (implicit)": dxdc, "dL/dc total": total,
               "on the branch, z = c x*": closed,
               "numerator t - z(1+t^2) < 0 (z > tanh z)": ok_num,
               "1 - L = (sinh 2z - 2z)/(2 t cosh^2 z) > 0": ok_link and ok_den,
               "below the BP (x* = 0): L = c, dL/dc": 1},
        note="dL/dc = g'(z)(t - z(1+t^2))/(t(1-L)) < 0 for every c > 1 and dL/dc = 1 > 0 for "
             "c < 1; with dI/dL > 0 the exact gradient ascent moves c to c = 1 from both "
             "sides (the text's 'gradient descent' means ascent of I).")


STATEMENTS = {
    "A.4": _A4,
    "A.4.dI_dL": _A4_dI_dL,
    "A.4.dL_dc": _A4_dL_dc,
    "A.4.dI_dc": _A4_dI_dc,
    "A.4.total_derivative": _A4_total_derivative,
    "eq29": _eq29,
    "eq30": _eq30,
    "eq30.stationary": _eq30_stationary,
    "eq30.anti_hebbian": _eq30_anti_hebbian,
    "eq34": _eq34,
    "eq35": _eq35,
}
