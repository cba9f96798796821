"""The linear Gaussian channel of eqs (11)-(16) as sympy objects, and exact comparison.

Densities (eqs 13-15), moments and expectations under them, the MI double integral of
eq. (16) and its result :func:`mi_expr` (eq. 17, lambdified by
:mod:`predinfo_theory.closed_form`), shared by the statements of :mod:`.gaussian` and
:mod:`.markov` (and re-exported by :mod:`.gaussian`).

Restricted symbol
-----------------
The stationary state exists only for ``|c| < 1``; ``symbols.c`` is merely positive.  Every
integral is therefore taken with the positive symbol ``w`` standing for ``1 - c^2`` (so
``0 < c < 1``): the stationary variance is ``sigma^2 / w``.  After integrating, ``c`` is
replaced by ``sqrt(1 - w)`` to simplify, and ``w`` by ``1 - c^2`` for results in ``c``
(:func:`mi_expr`).  Logarithms are expanded with ``force=True``, legitimate because all
their arguments (``w, sigma, pi, e``) are positive.  Information is in bits (``log2``).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..symbols import c, sigma, var, x, x1
from . import Derivation
from ._exact import zero

__all__ = ["mi_expr", "w", "gauss", "p13", "p14", "p15",
           "stationary_variance", "joint_moment", "moment13", "expect_joint", "expect13"]

#: restricted symbol: w = 1 - c^2 > 0, i.e. 0 < c < 1 (substituted, see module notes)
w = sp.Symbol("w", positive=True)
OO = sp.oo
LOG2 = sp.log(2)


def _to_w(expr):
    return expr.subs(c, sp.sqrt(1 - w))


def _to_c(expr):
    return expr.subs(w, 1 - c**2)


def _nice(expr_w):
    """Simplify an expression in w (logs expanded; arguments positive), then return it in c."""
    return _to_c(sp.simplify(sp.expand_log(sp.expand(_to_w(expr_w)), force=True)))


def _same(a, b) -> bool:
    """Exact equality in the restricted domain 0 < c < 1 (logs expanded, args positive)."""
    return zero(sp.expand_log(sp.expand(_to_w(sp.sympify(a) - sp.sympify(b))), force=True))


def gauss(q, mean, variance):
    """Normal density N(mean, variance) at ``q``."""
    return sp.exp(-(q - mean) ** 2 / (2 * variance)) / sp.sqrt(2 * sp.pi * variance)


@cache
def stationary_variance():
    """Solve the variance recursion v = c^2 v + sigma^2 of x' = c x + xi (eq. 11)."""
    (v,) = sp.solve(sp.Eq(var, c**2 * var + sigma**2), var)
    return v


def p13(q=x):
    """Stationary density N(0, sigma^2 / w), eq. (13), w = 1 - c^2."""
    return gauss(q, 0, sigma**2 / w)


def p14():
    """Transition density p(x1 | x) = N(c x, sigma^2), eq. (14)."""
    return gauss(x1, c * x, sigma**2)


def p15():
    """Joint stationary density p(x1, x) = p(x1 | x) p(x), eq. (15)."""
    return p14() * p13(x)


@cache
def joint_moment(i: int, j: int):
    """E[x1^i x^j] under eq. (15): the double integral, inner over x1, then over x."""
    inner = sp.integrate(x1**i * x**j * p15(), (x1, -OO, OO), conds="none")
    outer = sp.integrate(sp.expand(inner), (x, -OO, OO), conds="none")
    return sp.simplify(_to_w(outer))


@cache
def moment13(n: int):
    """E[x^n] under the stationary density (13), by integration."""
    return sp.simplify(sp.integrate(x**n * p13(x), (x, -OO, OO), conds="none"))


def _poly_expect(f, gens, moment):
    f = sp.expand(sp.expand_log(sp.expand(f), force=True))
    poly = sp.Poly(f, *gens)
    return sp.simplify(_to_w(sum(coef * moment(*mon) for mon, coef in poly.terms())))


def expect_joint(f):
    """E[f(x1, x)] under eq. (15) for f polynomial in x1, x after expanding logs."""
    return _poly_expect(f, (x1, x), joint_moment)


def expect13(f):
    """E[f(x)] under eq. (13) for f polynomial in x after expanding logs."""
    return _poly_expect(f, (x,), moment13)


def _log2(e):
    return sp.log(e) / LOG2


def _D(id_, printed, derived, agrees, steps=None, corrected=None, note="", erratum=False):
    return Derivation(id_, printed, derived, bool(agrees), steps or {}, corrected, note,
                      bool(erratum))


_TWO_PI_E = 2 * sp.pi * sp.E


@cache
def _mi_w():
    """I(X_{t+1}; X_t) in bits from the double integral of eq. (16), in w."""
    integrand = _log2(p14()) - _log2(p13(x1))
    return expect_joint(integrand)


def mi_expr():
    """I(X_{t+1}; X_t) in bits (eq. 17), from the double integral of eq. (16), in ``c``.

    ``log(1 - c^2)`` is rewritten as ``log1p(-c^2)`` (checked equal) so that the numpy twin
    keeps full relative precision for small ``c``.
    """
    from sympy.codegen.cfunctions import log1p

    expr = sp.simplify(_to_c(_mi_w()))
    if expr.free_symbols != {c}:
        raise RuntimeError(f"eq. 16 did not reduce to a function of c: {expr}")
    stable = expr.replace(lambda e: isinstance(e, sp.log) and e.args[0].has(c),
                          lambda e: log1p(sp.expand(e.args[0] - 1)))
    if sp.simplify(stable.rewrite(sp.log) - expr) != 0:  # pragma: no cover - guard
        raise RuntimeError(f"log1p rewrite changed eq. 17: {stable} != {expr}")
    return stable

