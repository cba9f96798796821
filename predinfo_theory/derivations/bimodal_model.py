"""The two-mode picture of eqs (23)-(26) as sympy objects: building blocks and expressions.

The linearised mode (variance ``sigma^2 / (1 - L^2)``), the entropies of one mode, of the
two-mode mixture and of the joint of a persisting mode, the mixture gap ``Delta(a)`` and
its bound, and the expression functions with numeric twins in
:mod:`predinfo_theory.closed_form`: :func:`mi_unimodal_expr` (``eq25``),
:func:`mi_bimodal_expr` (``eq26``), :func:`mi_unimodal_log1p_expr` (``eq25_log1p``).
The statements comparing them with the paper are in :mod:`.bimodal`, which re-exports
every name here.

Conventions: ``u = |x*|``; integrals that need ``1 - L^2 > 0`` are done in the positive
symbol ``omega = 1 - L^2`` and mapped back (all densities depend on ``L`` only via
``L^2``); entropies in bits.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..symbols import L, c, s, sigma, u, var, x
from ._exact import as_log, zero

__all__ = [
    "mi_unimodal_expr",
    "mi_bimodal_expr",
    "mi_unimodal_log1p_expr",
    "gaussian_entropy_expr",
    "mode_variance_expr",
    "mixture_gap_integral",
    "mixture_gap_bound",
    "joint_separation_expr",
    "omega",
    "a",
]

LN2 = sp.log(2)
#: omega = 1 - L^2 > 0 (|L| < 1)
omega = sp.Symbol("omega", positive=True)
#: half-separation of the two modes over their width, a = |x*| / sd (> 0)
a = sp.Symbol("a", positive=True)
_y = sp.Symbol("y", real=True)
_r = sp.Symbol("r", real=True)
_w = sp.Symbol("w", real=True)


def _normal(arg, mean, variance):
    return sp.exp(-(arg - mean) ** 2 / (2 * variance)) / sp.sqrt(2 * sp.pi * variance)


def _ln(expr):
    return sp.expand(sp.expand_log(sp.log(expr), force=True))


def _expect(expr, mean, variance, arg=x):
    """``int N(arg; mean, variance) expr darg`` after the substitution
    ``arg = mean + sqrt(variance) y`` (unit-normal ``y``; sympy integrates that fast)."""
    g = sp.expand(expr.subs(arg, mean + sp.sqrt(variance) * _y))
    return sp.integrate(sp.expand(_normal(_y, 0, 1) * g), (_y, -sp.oo, sp.oo))


_as_log = as_log
_zero = zero


def _to_L(expr):
    """Map an expression in omega = 1 - L^2 back to L."""
    return sp.expand_log(expr.subs(omega, 1 - L**2), force=True)


# ------------------------------------------------------------------ building blocks
@cache
def gaussian_entropy_expr():
    """``H(N(u, v))`` in bits by integration, ``-int p log2 p dx`` (in ``symbols.var``)."""
    p = _normal(x, u, var)
    return sp.simplify(-_expect(_ln(p), u, var) / LN2)


@cache
def mode_variance_expr():
    """Stationary variance of the linearised channel, solved from ``v = L^2 v + sigma^2``."""
    (sol,) = sp.solve(sp.Eq(var, L**2 * var + sigma**2), var)
    return sol


def _mode_var_omega():
    return mode_variance_expr().subs(L, sp.sqrt(1 - omega))


def mixture_gap_integral(sep=a):
    """``Delta(a) = E_{Y~N(a,1)}[ln(1 + e^{-2aY})]`` (nats), unevaluated.

    The exact entropy of ``(N(u, v) + N(-u, v))/2`` is ``1 + H(N(0, v)) - Delta(a)/ln 2``
    bits with ``a = u / sqrt(v)`` (see :func:`.bimodal.mixture_entropy`).
    """
    return sp.Integral(sp.log(1 + sp.exp(-2 * sep * _y)) * _normal(_y, sep, 1),
                       (_y, -sp.oo, sp.oo))


@cache
def mixture_gap_bound():
    """Closed-form upper bound ``B(a) >= Delta(a)`` from ``ln(1+t) <= t`` (t = e^{-2ay} for
    y > 0; ``ln(1 + e^{-2ay}) <= ln 2 - 2ay`` for y < 0)."""
    phi = _normal(_y, a, 1)
    b_pos = sp.integrate(sp.exp(-2 * a * _y) * phi, (_y, 0, sp.oo))
    b_neg = sp.integrate((LN2 - 2 * a * _y) * phi, (_y, -sp.oo, 0))
    return sp.simplify(b_pos + b_neg)


def _q_plus(mean_sign=1):
    """Joint density of (x_{t+1}, x_t) = (x, s) in one persisting mode centred at +-u.

    The variance of x_t is written ``sigma^2/omega``; ``omega = 1 - L^2`` is imposed where
    needed (the regression coefficient ``L`` enters with its sign).
    """
    m = mean_sign * u
    v = _mode_var_omega()
    return _normal(s, m, v) * _normal(x, m + L * (s - m), sigma**2)


@cache
def _joint_mode_entropy():
    """H(q+) in bits, integrated in (r, w) = (s - u, x - u - L (s - u)) (unit Jacobian)."""
    v = _mode_var_omega()
    dens = _normal(_r, 0, v) * _normal(_w, 0, sigma**2)
    inner = _expect(_ln(dens), 0, sigma**2, _w)
    return sp.simplify(-_expect(inner, 0, v, _r) / LN2)


@cache
def joint_separation_expr():
    """``d^2``: the joint's log-ratio is ``ln(q-/q+) = -2 d (d + Z)``, Z ~ N(0, 1) under q+.

    Returns ``d^2`` in terms of ``u, sigma, L``.

    Examples
    --------
    >>> sp.simplify(joint_separation_expr() - 2 * u**2 * (1 - L) / sigma**2)
    0
    """
    lr = sp.expand(_ln(_q_plus(-1)) - _ln(_q_plus(1)))
    lin = sp.expand(lr.subs({s: u + _r, x: u + L * _r + _w}).subs(omega, 1 - L**2))
    mean = lin.subs({_r: 0, _w: 0}).subs(omega, 1 - L**2)
    varl = (lin.coeff(_r) ** 2 * _mode_var_omega()
            + lin.coeff(_w) ** 2 * sigma**2).subs(omega, 1 - L**2)
    if not _zero(varl + 2 * mean) or not _zero(lin - mean - _r * lin.coeff(_r)
                                               - _w * lin.coeff(_w)):
        raise ArithmeticError("joint log-ratio is not of the form -2d(d+Z)")
    return sp.factor(sp.simplify(_to_L(-mean / 2)))


# ------------------------------------------------------------------ expressions
def mi_unimodal_expr():
    """Eq. (25): the Gaussian-channel MI (eq. 17, from :mod:`.gaussian`) at gain ``L``, bits.

    Examples
    --------
    >>> _zero(mi_unimodal_expr() + sp.log(1 - L**2, 2) / 2)
    True
    """
    from .gaussian import mi_expr

    return mi_expr().subs(c, L)


def mi_unimodal_log1p_expr():
    """Eq. (25) with ``log(1 - L^2)`` written ``log1p(-L^2)``: full precision for tiny ``L``
    (the excess ``I - 1`` of eq. 26 at large ``c``)."""
    from sympy.codegen.cfunctions import log1p

    return _as_log(mi_unimodal_expr()).replace(
        lambda e: isinstance(e, sp.log) and e.has(L), lambda e: log1p(sp.expand(e.args[0] - 1)))


@cache
def _bimodal_parts():
    hp = gaussian_entropy_expr().subs(var, _mode_var_omega())
    hq = _joint_mode_entropy()
    h_x = 1 + hp            # mixture limit, A.3.mixture_entropy
    h_xs = 1 + hq           # joint limit, A.3.joint
    return hp, hq, h_x, h_xs


def mi_bimodal_expr():
    """Eq. (26): ``2 H(X) - H(X_{t+1}, X_t)`` of the two-mode mixture in the limit of
    negligible overlap, ``H(X) = 1 + H(p+)``, ``H(X_{t+1}, X_t) = 1 + H(q+)``; bits.

    Examples
    --------
    >>> sp.simplify(mi_bimodal_expr() - _as_log(mi_unimodal_expr()))
    1
    """
    _, _, h_x, h_xs = _bimodal_parts()
    return sp.expand(sp.simplify(_to_L(2 * h_x - h_xs)))
