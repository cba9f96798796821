"""Derivations of the linear Gaussian channel: eqs (11)-(22), (31)-(32), App. A.1, A.2.

Equations 11-14, 17-22 and 31-32 are lost in the extracted text; they are reconstructed
from the surrounding text (``paper/NOTES.md``), and each reconstruction is *derived* here,
by sympy integration, not restated.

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

import itertools
from functools import cache

import sympy as sp

from ..symbols import c, s, sigma, var, x, x1, xi
from . import Derivation

__all__ = ["STATEMENTS", "mi_expr", "w", "gauss", "p13", "p14", "p15", "p15_printed",
           "stationary_variance", "joint_moment", "expect_joint", "expect13"]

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
    d = sp.expand_log(sp.expand(_to_w(sp.sympify(a) - sp.sympify(b))), force=True)
    return sp.simplify(d) == 0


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


def p15_printed():
    """Eq. (15) as printed: sqrt(1 - c^2)/(2 sigma^2 pi) exp(-((x1-cx)^2 + (1-c^2)x^2)/2sigma^2)."""
    return (sp.sqrt(1 - c**2) / (2 * sigma**2 * sp.pi)
            * sp.exp(-((x1 - c * x) ** 2 + (1 - c**2) * x**2) / (2 * sigma**2)))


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


def _D(id_, printed, derived, agrees, steps=None, corrected=None, note=""):
    return Derivation(id_, printed, derived, bool(agrees), steps or {}, corrected, note)


# -- eqs 11-15: the channel and its densities ------------------------------------------

def eq11():
    lin = sp.series(sp.tanh(c * x), x, 0, 3).removeO()
    return _D("eq11", "(lost) x_{t+1} = c x_t + xi_{t+1}", sp.Eq(x1, lin + xi),
              sp.simplify(lin - c * x) == 0, {"tanh(cx) to first order": lin},
              note="Eq. (8) for one channel linearised at x = 0: tanh(cx) = cx + O(x^3).")


def eq12():
    p = gauss(xi, 0, sigma**2)
    m = [sp.integrate(xi**n * p, (xi, -OO, OO)) for n in range(3)]
    ok = m[0] == 1 and m[1] == 0 and sp.simplify(m[2] - sigma**2) == 0
    return _D("eq12", "(lost) xi ~ N(0, sigma^2), white", p, ok,
              {"int p": m[0], "E xi": m[1], "E xi^2": m[2]},
              note="The noise density is normalised with mean 0 and variance sigma^2.")


def eq13():
    v = stationary_variance()
    printed = sp.sqrt((1 - c**2) / (2 * sp.pi * sigma**2)) * sp.exp(-(1 - c**2) * x**2
                                                                   / (2 * sigma**2))
    derived = gauss(x, 0, v)
    norm = moment13(0)
    var13 = moment13(2)
    # invariance: int p(x1 | s) p(s) ds = p(x1)
    kernel = gauss(x1, c * s, sigma**2) * p13(s)
    pushed = sp.integrate(kernel, (s, -OO, OO), conds="none")
    invariant = sp.simplify(_to_w(pushed) - p13(x1)) == 0
    ok = (_same(derived, printed) and norm == 1 and _same(var13, v) and invariant
          and sp.simplify(v - sigma**2 / (1 - c**2)) == 0)
    return _D("eq13", "(lost) p(x) = sqrt((1-c^2)/(2 pi sigma^2)) exp(-(1-c^2) x^2/(2 sigma^2))",
              derived, ok,
              {"v = c^2 v + sigma^2 solved": v, "int p": norm, "E x^2": var13,
               "int p(x1|s) p(s) ds": sp.simplify(_to_w(pushed)), "invariant": invariant},
              note="Variance sigma^2/(1-c^2) from the recursion; the density is normalised, "
                   "has that variance and is invariant under the kernel (14) (0 < c < 1).")


def eq14():
    pxi = gauss(xi, 0, sigma**2)
    jac = sp.diff(x1 - c * x, x1)  # xi = x1 - c x, |d xi / d x1| = 1
    derived = pxi.subs(xi, x1 - c * x) * jac
    norm = sp.integrate(derived, (x1, -OO, OO))
    mean = sp.simplify(sp.integrate(x1 * derived, (x1, -OO, OO)))
    ok = sp.simplify(derived - p14()) == 0 and norm == 1 and sp.simplify(mean - c * x) == 0
    return _D("eq14", "(lost) p(x_{t+1} | x_t) = N(c x_t, sigma^2)", derived, ok,
              {"change of variables xi = x1 - c x": jac, "int dx1": norm, "mean": mean},
              note="Density of x1 = c x + xi given x, by change of variables (Jacobian 1).")


def eq15():
    derived = p15()
    printed = p15_printed()
    ratio = sp.simplify(_to_w(printed / derived))
    norm = joint_moment(0, 0)
    alt = sp.sqrt((1 - c**2) / (2 * sigma**2 * sp.pi)) * sp.exp(
        -((x1 - c * x) ** 2 + (1 - c**2) * x**2) / (2 * sigma**2))
    alt_ratio = sp.simplify(_to_w(alt / derived))
    return _D("eq15", printed, derived, ratio == 1 and norm == 1,
              {"printed / (p14 p13)": ratio, "int int p": norm,
               "other reading sqrt((1-c^2)/(2 sigma^2 pi)) / product": alt_ratio},
              note="The printed prefactor sqrt(1-c^2)/(2 sigma^2 pi) and exponent equal the "
                   "product of (13) and (14) exactly; the square root must cover (1-c^2) only "
                   "(over the whole fraction the density would not be normalised).")


# -- eqs 16-22: mutual information and entropies -----------------------------------------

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


def eq16():
    first = _log2(p15()) - _log2(p13(x1)) - _log2(p13(x))
    second = _log2(p14()) - _log2(p13(x1))
    forms_equal = _same(first, second)
    i_first = expect_joint(first)
    i_second = _mi_w()
    return _D("eq16", "I = <log2 p(x1,x)/(p(x1)p(x))> = <log2 p(x1|x)/p(x1)> = int int ...",
              i_second, forms_equal and _same(i_first, i_second),
              {"integrands equal": forms_equal, "<log2 p/(p p)>": i_first,
               "int int p log2 p(x|s)/p(x)": i_second},
              note="Both integrands are equal (p15 = p14 p13) and both double integrals give "
                   "-log2(w)/2 with w = 1 - c^2; sigma drops out.")


def eq17():
    printed = -_log2(1 - c**2) / 2
    derived = mi_expr().rewrite(sp.log)
    return _D("eq17", printed, derived, _same(derived, printed),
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


_TWO_PI_E = 2 * sp.pi * sp.E


def _entropy(pid, key, printed, claim, note):
    h = entropies()[key]
    return _D(pid, claim, _nice(h), _same(h, printed), {"-int p log2 p": h}, note=note)


def eq18():
    return _entropy("eq18", "H(X)", _log2(_TWO_PI_E * sigma**2 / (1 - c**2)) / 2,
                    "(lost) H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))", "By integrating (13).")


def eq19():
    return _entropy("eq19", "H(X1|X)", _log2(_TWO_PI_E * sigma**2) / 2,
                    "(lost) H(X_{t+1}|X_t) = 1/2 log2(2 pi e sigma^2)",
                    "-int int p log2 p(x1|x) over (15); independent of c.")


def eq20():
    return _entropy("eq20", "H(X1,X)", _log2(_TWO_PI_E * sigma**2) - _log2(1 - c**2) / 2,
                    "(lost) H(X_{t+1},X_t) = log2(2 pi e sigma^2) - 1/2 log2(1-c^2)",
                    "By integrating -p log2 p over (15).")


def eq21():
    e = entropies()
    i = e["H(X1)"] - e["H(X1|X)"]
    return _D("eq21", "(lost) I = H(X_{t+1}) - H(X_{t+1}|X_t)", _nice(i),
              e["p(x1) = p13(x1)"] and _same(i, _mi_w()),
              {"H(X1)": e["H(X1)"], "p(x1) from the joint is (13)": e["p(x1) = p13(x1)"]},
              note="The marginal of x1 integrated from (15) is (13); the difference equals (17).")


def eq22():
    e = entropies()
    i = 2 * e["H(X)"] - e["H(X1,X)"]
    return _D("eq22", "(lost) I = 2 H(X) - H(X_{t+1}, X_t) (stationary)", _nice(i),
              _same(i, _mi_w()), {"2H(X) - H(X1,X)": i},
              note="Stationarity gives H(X_{t+1}) = H(X_t); the result equals (17).")


# -- eqs 31-32 and App. A.1 ---------------------------------------------------------------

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


def eq31():
    one_step = _markov_mi(2, (0,), (1,))
    i23 = sp.expand(_markov_mi(5, (0, 1), (2, 3, 4)) - one_step)
    gap = sp.expand(_markov_mi(3, (0,), (2,)) - one_step)  # negative control: I(X_{t-1};X_{t+1})
    return _D("eq31", "(lost) Markov chain: I(past; future) = I(X_{t+1}; X_t)",
              sp.Eq(sp.Symbol("I(X_{t-1},X_t; X_{t+1..t+3}) - I(X_t;X_{t+1})"), i23),
              i23 == 0 and gap != 0,
              {"two-state chain, past 2, future 3, minus one-step MI": i23,
               "control I(X_{t-1}; X_{t+1}) - I(X_t; X_{t+1}) is nonzero": gap != 0},
              note="Chain rule + Markov property: I(past; future) = I(X_t; X_{t+1}); checked "
                   "exactly for a symbolic two-state chain (transition probabilities "
                   "a = alpha/(1+alpha), b = beta/(1+beta)); a gap of two steps differs.")


def eq32():
    m = sp.Symbol("m", real=True)
    p = gauss(x, m, var)

    h = _poly_expect(-_log2(p), (x,),
                     lambda n: sp.integrate(x**n * p, (x, -OO, OO), conds="none"))
    printed = _log2(_TWO_PI_E * var) / 2
    return _D("eq32", "(lost) H(N(m, v)) = 1/2 log2(2 pi e v)", h, _same(h, printed),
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


def A1():
    gam, sol = autocovariance(4)
    # Schur complement: Var(x_n | x_1..x_{n-1}) = sigma^2 for n = 2..4 (Markov)
    schur = []
    for n in range(2, 5):
        S = _cov(n)
        b = S[: n - 1, n - 1]
        schur.append(sp.simplify(S[n - 1, n - 1] - (b.T * S[: n - 1, : n - 1].inv() * b)[0]))
    ok = all(sp.simplify(q - sigma**2) == 0 for q in schur) and _same(
        _log2(block_mi_ratio(1, 1)) / 2, _mi_w())
    return _D("A.1", "full predictive information = one-step MI (Markov chain)",
              sp.Eq(sp.Symbol("gamma(k)"), sol), ok,
              {"autocovariance": gam, "Var(x_n | past)": schur},
              note="gamma(k) = c^k sigma^2/(1-c^2); the conditional variance of x_n given all "
                   "earlier values is sigma^2 (Markov), so det S_n = v sigma^(2(n-1)).")


def A1_symbolic(kmax: int = 3):
    ratios = {(k, l): block_mi_ratio(k, l) for k in range(1, kmax + 1)
              for l in range(1, kmax + 1)}
    ok = all(sp.simplify(r - 1 / (1 - c**2)) == 0 for r in ratios.values())
    return _D("A.1.symbolic", "I(past_k; future_l) = I(X_{t+1}; X_t) for all k, l",
              ratios, ok, {"det ratios": ratios},
              note=f"1/2 log2(det S_past det S_future / det S_joint) with S_ij = v c^|i-j|: "
                   f"the ratio is 1/(1-c^2) exactly for k, l <= {kmax}.")


# -- App. A.2 ------------------------------------------------------------------------------

def A2():
    return _D("A.2", "(lost start of A.2) H(X) of the stationary density (13)",
              _nice(entropies()["H(X)"]), eq18().agrees, {"H(X)": entropies()["H(X)"]},
              note="H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2)) by integration (same as eq. 18).")


def A2_quadratic_form():
    q = ((x1 - c * x) ** 2 + (1 - c**2) * x**2) / sigma**2 / 2
    val = expect_joint(q)
    return _D("A.2.quadratic_form", "1/2 int int p(x,s) ((x-cs)^2 + (1-c^2)s^2)/sigma^2 = 1",
              val, sp.simplify(val - 1) == 0, {"value": val},
              note="E(x-cs)^2 = sigma^2 and (1-c^2) E s^2 = sigma^2: half their sum over sigma^2.")


def A2_inner_integral():
    inner = sp.integrate(p14() * (x1 - c * x) ** 2 / sigma**2, (x1, -OO, OO), conds="none")
    integrand = p13(x) * (inner + (1 - c**2) * x**2 / sigma**2) / 2
    printed = (sp.sqrt(1 - c**2) / sp.sqrt(2 * sigma**2 * sp.pi)
               * sp.exp(-(1 - c**2) * x**2 / (2 * sigma**2))
               * (1 + (1 - c**2) * x**2 / sigma**2) / 2)
    val = sp.simplify(_to_w(sp.integrate(sp.expand(_to_w(integrand)), (x, -OO, OO),
                                         conds="none")))
    return _D("A.2.inner_integral",
              "1/2 int ds sqrt(1-c^2)/sqrt(2 sigma^2 pi) exp(-(1-c^2)s^2/2sigma^2)"
              "(1 + (1-c^2)s^2/sigma^2) = 1", val,
              _same(integrand, printed) and val == 1,
              {"int dx p(x|s)(x-cs)^2/sigma^2": sp.simplify(inner), "value": val},
              note="After the x-integration the printed single integral is exact and equals 1.")


def A2_joint_entropy():
    h = entropies()["H(X1,X)"]
    printed = _log2(2 * sp.pi * sigma**2) - _log2(1 - c**2) / 2 + 1
    corrected = _log2(2 * sp.pi * sigma**2) - _log2(1 - c**2) / 2 + _log2(sp.E)
    nats = sp.log(2 * sp.pi * sigma**2) - sp.log(1 - c**2) / 2 + 1
    nats_ok = _same(h * LOG2, nats)
    return _D("A.2.joint_entropy", "H(X,S) = log2(2 pi sigma^2) - 1/2 log2(1-c^2) + 1",
              _nice(h), _same(h, printed), corrected=corrected,
              steps={"H(X,S) bits": h, "corrected verified": _same(h, corrected),
                     "printed form right in nats (ln, +1)": nats_ok,
                     "printed - derived (bits)": sp.simplify(_to_w(printed - h))},
              note="-int p log2 p = log2(2 pi sigma^2/sqrt(1-c^2)) + log2(e) x (quadratic-form "
                   "value 1): the last term is log2(e), not 1 (the +1 holds only in nats).")


def A2_mi():
    e = entropies()
    i = 2 * e["H(X)"] - e["H(X1,X)"]
    printed = -_log2(1 - c**2) / 2
    with_printed_h = 2 * e["H(X)"] - (_log2(2 * sp.pi * sigma**2) - _log2(1 - c**2) / 2 + 1)
    return _D("A.2.mi", "I = 2H(X) - H(X,S) = -1/2 log2(1 - c^2)", _nice(i), _same(i, printed),
              {"2H(X) - H(X,S)": i,
               "with the printed H(X,S)": _nice(with_printed_h),
               "offset from the printed H(X,S)": _nice(with_printed_h - i)},
              note="With the derived entropies the MI is -1/2 log2(1-c^2); the printed +1 in "
                   "H(X,S) would leave an offset log2(e) - 1 unless H(X) is also in nats.")


STATEMENTS = {
    "eq11": eq11, "eq12": eq12, "eq13": eq13, "eq14": eq14, "eq15": eq15, "eq16": eq16,
    "eq17": eq17, "eq18": eq18, "eq19": eq19, "eq20": eq20, "eq21": eq21, "eq22": eq22,
    "eq31": eq31, "eq32": eq32, "A.1": A1, "A.1.symbolic": A1_symbolic,
    "A.2": A2, "A.2.quadratic_form": A2_quadratic_form,
    "A.2.inner_integral": A2_inner_integral, "A.2.joint_entropy": A2_joint_entropy,
    "A.2.mi": A2_mi,
}
