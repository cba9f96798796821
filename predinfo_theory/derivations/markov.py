"""Predictive information of Markov chains and of the AR(1) channel: eqs (31)-(32), App. A.1.

Eqs 31-32 and App. A.1 are lost in the extracted text; Sec. 3.1 (line 295) states their
result, and :mod:`predinfo_theory.paper` holds that evidence (kind ``reconstruction``): for a
stationary Markov chain the full predictive information equals the one-step MI (checked
exactly for a symbolic two-state chain and, through block covariance determinants, for the
Gaussian AR(1) of eq. 11), and the entropy of a Gaussian.  The statements are registered
through :data:`predinfo_theory.derivations.gaussian.STATEMENTS` (this module's
:data:`STATEMENTS` is merged there), and the names are re-exported by :mod:`.gaussian`.
"""

from __future__ import annotations

import itertools
from functools import cache

import sympy as sp

from ..symbols import c, sigma, var, x
from ._exact import zero
from .gaussian_model import (
    _D,
    OO,
    _log2,
    _mi_w,
    _poly_expect,
    _same,
    gauss,
    stationary_variance,
)

__all__ = ["STATEMENTS", "autocovariance", "block_mi_ratio"]


def _markov_mi(n: int, A, B):
    """I(X_A; X_B) (nats) of a symbolic stationary two-state Markov chain X_0..X_{n-1}."""
    al, be = sp.symbols("alpha beta", positive=True)  # a = al/(1+al) in (0, 1)
    a, b = al / (1 + al), be / (1 + be)
    P = [[1 - a, a], [b, 1 - b]]
    pi = [b / (a + b), a / (a + b)]
    joint = {st: pi[st[0]] * sp.Mul(*[P[st[i]][st[i + 1]] for i in range(n - 1)])
             for st in itertools.product((0, 1), repeat=n)}

    def H(idx):
        m: dict = {}
        for st, p in joint.items():
            key = tuple(st[i] for i in idx)
            m[key] = m.get(key, 0) + p
        return -sum(p * sp.expand_log(sp.log(sp.factor(p)), force=True) for p in m.values())

    return H(tuple(A)) + H(tuple(B)) - H(tuple(A) + tuple(B))


def eq31(printed):
    one_step = _markov_mi(2, (0,), (1,))
    i23 = sp.expand(_markov_mi(5, (0, 1), (2, 3, 4)) - one_step)
    gap = sp.expand(_markov_mi(3, (0,), (2,)) - one_step)  # negative control: I(X_{t-1};X_{t+1})
    return _D("eq31", printed,
              sp.Eq(sp.Symbol("I(X_{t-1},X_t; X_{t+1..t+3}) - I(X_t;X_{t+1})"), i23),
              i23 == 0 and gap != 0,
              {"two-state chain, past 2, future 3, minus one-step MI": i23,
               "control I(X_{t-1}; X_{t+1}) - I(X_t; X_{t+1}) is nonzero": gap != 0},
              note="Chain rule + Markov property: I(past; future) = I(X_t; X_{t+1}); checked "
                   "exactly for a symbolic two-state chain (transition probabilities "
                   "a = alpha/(1+alpha), b = beta/(1+beta)); a gap of two steps differs.")


def eq32(printed):
    m = sp.Symbol("m", real=True)
    p = gauss(x, m, var)

    h = _poly_expect(-_log2(p), (x,),
                     lambda n: sp.integrate(x**n * p, (x, -OO, OO), conds="none"))
    return _D("eq32", printed, h, _same(h, printed["eq32"]),
              {"-int p log2 p": h}, note="Differential entropy of a Gaussian, by integration.")


@cache
def autocovariance(n: int):
    """Cov(x_{t+k}, x_t) for k < n from the recursion gamma(k) = c gamma(k-1), gamma(0) = v."""
    g = sp.Function("gamma")
    kk = sp.Symbol("kappa", integer=True, nonnegative=True)
    sol = sp.rsolve(g(kk + 1) - c * g(kk), g(kk), {g(0): stationary_variance()})
    return [sp.simplify(sol.subs(kk, j)) for j in range(n)], sol


def _cov(n: int):
    gam, _ = autocovariance(n)
    return sp.Matrix(n, n, lambda i, j: gam[abs(i - j)])


@cache
def block_mi_ratio(k: int, l: int):
    """det(S_past) det(S_future) / det(S_joint) for past k, future l (AR(1) of eq. 11)."""
    return sp.factor(sp.simplify(_cov(k).det() * _cov(l).det() / _cov(k + l).det()))


def A1(printed):
    gam, sol = autocovariance(4)
    # Schur complement: Var(x_n | x_1..x_{n-1}) = sigma^2 for n = 2..4 (Markov)
    schur = []
    for n in range(2, 5):
        S = _cov(n)
        b = S[: n - 1, n - 1]
        schur.append(sp.simplify(S[n - 1, n - 1] - (b.T * S[: n - 1, : n - 1].inv() * b)[0]))
    ok = all(zero(q - sigma**2) for q in schur) and _same(
        _log2(block_mi_ratio(1, 1)) / 2, _mi_w())
    return _D("A.1", printed,
              sp.Eq(sp.Symbol("gamma(k)"), sol), ok,
              {"autocovariance": gam, "Var(x_n | past)": schur},
              note="gamma(k) = c^k sigma^2/(1-c^2); the conditional variance of x_n given all "
                   "earlier values is sigma^2 (Markov), so det S_n = v sigma^(2(n-1)).")


def A1_symbolic(printed, kmax: int = 3):
    ratios = {(k, l): block_mi_ratio(k, l) for k in range(1, kmax + 1)
              for l in range(1, kmax + 1)}
    ok = all(zero(r - 1 / (1 - c**2)) for r in ratios.values())
    return _D("A.1.symbolic", printed,
              ratios, ok, {"det ratios": ratios},
              note=f"1/2 log2(det S_past det S_future / det S_joint) with S_ij = v c^|i-j|: "
                   f"the ratio is 1/(1-c^2) exactly for k, l <= {kmax}.")


STATEMENTS = {"eq31": eq31, "eq32": eq32, "A.1": A1, "A.1.symbolic": A1_symbolic}
