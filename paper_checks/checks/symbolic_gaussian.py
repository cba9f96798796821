"""Checks of the linear Gaussian channel: eqs (11)-(22), (31)-(32), App. A.1 and A.2.

Each row runs a derivation of :mod:`predinfo_theory.derivations.gaussian` (sympy
integration, restricted symbol w = 1 - c^2 > 0); the MI and entropy rows add an independent
numeric route (scipy quadrature, or block-covariance log-determinants for App. A.1).
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._derived import EXACT, derivation_row, status_of

LOG2E = math.log2(math.e)


def _derive(pid):
    """Run this module's derivation directly (independent of the other derivation modules)."""
    from predinfo_theory.derivations import gaussian

    return gaussian.STATEMENTS[pid]()


def _row(pid, claim, **kw):
    return derivation_row(_derive(pid), claim, **kw)


def _evalf(expr, **vals):
    """Evaluate a sympy expression in c (and sigma) at numbers (no lambdify: not a twin)."""
    from predinfo_theory import symbols

    return float(expr.subs({getattr(symbols, k): v for k, v in vals.items()}).evalf(30))


def _densities(c, sigma):
    v = sigma**2 / (1 - c**2)

    def p13(q):
        return np.exp(-q**2 / (2 * v)) / np.sqrt(2 * np.pi * v)

    def p14(xn, xo):
        return np.exp(-(xn - c * xo) ** 2 / (2 * sigma**2)) / np.sqrt(2 * np.pi * sigma**2)

    return v, p13, p14


def _dbl(f, c, sigma):
    """int int p15(x1, x) f(x1, x) dx1 dx by scipy dblquad on +-14 standard deviations."""
    from scipy.integrate import dblquad

    v, p13, p14 = _densities(c, sigma)
    R = 14 * math.sqrt(v)
    val, _ = dblquad(lambda xn, xo: p14(xn, xo) * p13(xo) * f(xn, xo), -R, R,
                     lambda xo: c * xo - 14 * sigma, lambda xo: c * xo + 14 * sigma,
                     epsabs=1e-11, epsrel=1e-11)
    return val


CASES = ((0.1, 0.7), (0.5, 0.3), (0.9, 1.3), (-0.6, 0.06))


@check("eq11", paper_ref="Eq. (11), Sec. 3.1 (lost)")
def eq11(ctx):
    return _row("eq11", "(lost) x_{t+1} = c x_t + xi_{t+1} (linear / linearised channel)",
                observed="tanh(c x) = c x + O(x^3): eq. (8) linearised at 0 gives "
                         "x_{t+1} = c x_t + xi_{t+1}")


@check("eq12", paper_ref="Eq. (12), Sec. 3.1 (lost)")
def eq12(ctx):
    return _row("eq12", "(lost) xi white Gaussian N(0, sigma^2)",
                observed="int p = 1, E xi = 0, E xi^2 = sigma^2 (sympy integration)")


@check("eq13", paper_ref="Eq. (13), Sec. 3.1 (lost)")
def eq13(ctx):
    d = _derive("eq13")
    return Outcome(status_of(d), claim="(lost) p(x) = N(0, sigma^2/(1-c^2))",
                   observed="v = c^2 v + sigma^2 solved: v = sigma^2/(1-c^2); the density "
                            "N(0, v) is normalised, has variance v and is invariant under the "
                            "kernel (14); equals the reconstructed form exactly",
                   tolerance=EXACT + ", 0 < c < 1 via w = 1 - c^2 > 0", message=d.note)


@check("eq14", paper_ref="Eq. (14), Sec. 3.1 (lost)")
def eq14(ctx):
    return _row("eq14", "(lost) p(x_{t+1}|x_t) = N(c x_t, sigma^2)",
                observed="p_xi(x_{t+1} - c x_t) (change of variables, Jacobian 1) = "
                         "N(c x_t, sigma^2); normalised, mean c x_t")


@check("eq15", paper_ref="Eq. (15), Sec. 3.1")
def eq15(ctx):
    d = _derive("eq15")
    return Outcome(status_of(d),
                   claim="p(x_{t+1},x_t) = sqrt(1-c^2)/(2 sigma^2 pi) "
                         "exp(-((x_{t+1}-c x_t)^2 + (1-c^2) x_t^2)/(2 sigma^2))",
                   observed=f"printed / (p14 p13) = {d.steps['printed / (p14 p13)']}, "
                            f"int int p = {d.steps['int int p']}",
                   tolerance=EXACT, message=d.note)


@check("eq16", paper_ref="Eq. (16), Sec. 3.2")
def eq16(ctx):
    d = _derive("eq16")
    return Outcome(status_of(d), claim="I = <log2 p(x1,x)/(p(x1)p(x))> = <log2 p(x1|x)/p(x1)> "
                                       "= int int p(x,s) log2 p(x|s)/p(x) dx ds",
                   observed=f"both integrands equal; double integral = {d.derived} "
                            "(w = 1 - c^2)", tolerance=EXACT, message=d.note)


@check("eq17", paper_ref="Eq. (17), Sec. 3.2 (lost)")
def eq17(ctx):
    from predinfo_theory.closed_form import mi_gaussian

    d = _derive("eq17")
    errs = []
    for c, sigma in CASES:
        _, p13, p14 = _densities(c, sigma)
        num = _dbl(lambda xn, xo, p13=p13, p14=p14: np.log2(p14(xn, xo) / p13(xn)), c, sigma)
        errs.append(abs(num - mi_gaussian(c)))
    worst = max(errs)
    return Outcome(status_of(d, worst < 1e-8), claim="(lost) I(X_{t+1};X_t) = -1/2 log2(1-c^2)",
                   observed=f"I = {d.derived} from the double integral (16); scipy dblquad vs "
                            f"closed_form.mi_gaussian: max |diff| {worst:.1e} bits at "
                            f"(c, sigma) in {CASES}",
                   tolerance="exact (sympy); numeric 1e-8 bits", message=d.note,
                   values={"max_abs_diff_bits": worst})


def _entropy_row(pid, claim, integrand):
    d = _derive(pid)
    errs = []
    for c, sigma in CASES:
        num = _dbl(integrand(c, sigma), c, sigma)
        errs.append(abs(num - _evalf(d.derived, c=abs(c), sigma=sigma)))
    worst = max(errs)
    return Outcome(status_of(d, worst < 1e-8), claim=claim,
                   observed=f"{d.derived} (by integration); scipy dblquad agrees to {worst:.1e}",
                   tolerance="exact (sympy); numeric 1e-8 bits", message=d.note,
                   values={"max_abs_diff_bits": worst})


@check("eq18", paper_ref="Eq. (18), Sec. 3.2 / App. A (lost)")
def eq18(ctx):
    def f(c, sigma):
        _, p13, _ = _densities(c, sigma)
        return lambda xn, xo: -np.log2(p13(xo))

    return _entropy_row("eq18", "(lost) H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))", f)


@check("eq19", paper_ref="Eq. (19), Sec. 3.2 / App. A (lost)")
def eq19(ctx):
    def f(c, sigma):
        _, _, p14 = _densities(c, sigma)
        return lambda xn, xo: -np.log2(p14(xn, xo))

    return _entropy_row("eq19", "(lost) H(X_{t+1}|X_t) = 1/2 log2(2 pi e sigma^2)", f)


@check("eq20", paper_ref="Eq. (20), Sec. 3.2 / App. A (lost)")
def eq20(ctx):
    def f(c, sigma):
        _, p13, p14 = _densities(c, sigma)
        return lambda xn, xo: -np.log2(p14(xn, xo) * p13(xo))

    return _entropy_row("eq20", "(lost) H(X_{t+1},X_t) = log2(2 pi e sigma^2) - 1/2 log2(1-c^2)",
                        f)


@check("eq21", paper_ref="Eq. (21), Sec. 3.2 / App. A (lost)")
def eq21(ctx):
    return _row("eq21", "(lost) I = H(X_{t+1}) - H(X_{t+1}|X_t) = -1/2 log2(1-c^2)")


@check("eq22", paper_ref="Eq. (22), Sec. 3.2 / App. A (lost)")
def eq22(ctx):
    return _row("eq22", "(lost) general expression I = 2H(X) - H(X_{t+1},X_t)")


@check("eq31", paper_ref="Eq. (31), App. A.1 (lost)")
def eq31(ctx):
    return _row("eq31", "(lost) stationary Markov chain: predictive information = one-step MI",
                observed="I(X_{t-1},X_t; X_{t+1},X_{t+2},X_{t+3}) - I(X_t;X_{t+1}) = 0 exactly "
                         "for a symbolic two-state chain; control I(X_{t-1};X_{t+1}) differs")


@check("eq32", paper_ref="Eq. (32), App. A.1-A.2 (lost)")
def eq32(ctx):
    from scipy.integrate import quad

    d = _derive("eq32")
    errs = []
    for m, v in ((0.0, 1.0), (1.5, 0.01), (-2.0, 7.0)):
        def f(q, m=m, v=v):
            p = math.exp(-(q - m) ** 2 / (2 * v)) / math.sqrt(2 * math.pi * v)
            return -p * math.log2(p) if p > 0 else 0.0
        R = 14 * math.sqrt(v)
        num = quad(f, m - R, m + R, epsabs=1e-12, epsrel=1e-12, limit=200)[0]
        errs.append(abs(num - 0.5 * math.log2(2 * math.pi * math.e * v)))
    worst = max(errs)
    return Outcome(status_of(d, worst < 1e-9), claim="(lost) H = 1/2 log2(2 pi e v)",
                   observed=f"{d.derived} by integration; scipy quad agrees to {worst:.1e}",
                   tolerance="exact (sympy); numeric 1e-9 bits", message=d.note,
                   values={"max_abs_diff_bits": worst})


@check("A.1", paper_ref="App. A.1")
def a1(ctx):
    d = _derive("A.1")
    return Outcome(status_of(d), claim="full predictive information = one-step MI (Markov)",
                   observed="gamma(k) = c^k sigma^2/(1-c^2) (recursion); Var(x_n|x_1..x_{n-1}) "
                            "= sigma^2 (Schur, n <= 4); 1/2 log2 of the det ratio for k = l = 1 "
                            "equals eq. (17)", tolerance=EXACT, message=d.note)


@check("A.1.symbolic", paper_ref="App. A.1")
def a1_symbolic(ctx):
    d = _derive("A.1.symbolic")
    return Outcome(status_of(d), claim="I(past_k; future_l) = I(X_{t+1};X_t) for all k, l",
                   observed="det S_k det S_l / det S_{k+l} = 1/(1-c^2) exactly for "
                            "k, l in {1, 2, 3}", tolerance=EXACT, message=d.note)


def block_mi_numeric(c: float, k: int, l: int) -> float:
    """1/2 log2(det S_k det S_l / det S_{k+l}) of the stationary AR(1), S_ij = c^|i-j|/(1-c^2)."""
    def logdet(n):
        i = np.arange(n)
        sign, val = np.linalg.slogdet(c ** np.abs(i[:, None] - i[None, :]) / (1 - c * c))
        if sign <= 0:
            raise ValueError(f"covariance not positive definite for c={c}, n={n}")
        return val

    return 0.5 * (logdet(k) + logdet(l) - logdet(k + l)) / math.log(2)


@check("A.1.numeric", paper_ref="App. A.1")
def a1_numeric(ctx):
    from predinfo_theory.closed_form import mi_gaussian

    cs = np.linspace(-0.95, 0.95, 20)
    worst = max(abs(block_mi_numeric(cv, k, l) - mi_gaussian(cv))
                for cv in cs for k in range(1, 21) for l in range(1, 21))
    ok = worst < 1e-12
    return Outcome(Status.VERIFIED if ok else Status.FAILED,
                   claim="I(past_k; future_l) = -1/2 log2(1-c^2) for all k, l",
                   observed=f"block-covariance log-determinants (numpy slogdet), k, l = 1..20, "
                            f"{len(cs)} values of c in [-0.95, 0.95]: "
                            f"max |I_kl - I_11| = {worst:.1e} bits",
                   tolerance="1e-12 bits", values={"max_abs_diff_bits": worst},
                   message="Independent numeric route to App. A.1 for long blocks.")


@check("A.2", paper_ref="App. A.2 (start lost)")
def a2(ctx):
    return _row("A.2", "(lost start) H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))",
                message="H(X) of eq. (13) by integration; the printed lines of A.2 are the "
                        "sub-rows (quadratic form, inner integral, H(X,S), MI).")


@check("A.2.quadratic_form", paper_ref="App. A.2")
def a2_quadratic(ctx):
    return _row("A.2.quadratic_form",
                "1/2 int int dx ds p(x,s) ((x-cs)^2 + (1-c^2)s^2)/sigma^2 = 1")


@check("A.2.inner_integral", paper_ref="App. A.2")
def a2_inner(ctx):
    return _row("A.2.inner_integral",
                "= 1/2 int ds (1/sqrt(2 sigma^2 pi)) sqrt(1-c^2) exp(-(1-c^2)s^2/(2 sigma^2)) "
                "(1 + (1-c^2) s^2/sigma^2) = 1",
                observed="the x-integral gives 1 + (1-c^2)s^2/sigma^2 exactly; the remaining "
                         "integral is 1")


@check("A.2.joint_entropy", paper_ref="App. A.2")
def a2_joint(ctx):
    d = _derive("A.2.joint_entropy")
    c, sigma = 0.5, 1.0
    _, p13, p14 = _densities(c, sigma)
    num = _dbl(lambda xn, xo: -np.log2(p14(xn, xo) * p13(xo)), c, sigma)
    printed = math.log2(2 * math.pi * sigma**2) - 0.5 * math.log2(1 - c**2) + 1
    corrected = printed - 1 + LOG2E
    ok = abs(num - corrected) < 1e-8 and abs(num - printed) > 1e-3
    return Outcome(status_of(d, ok),
                   claim="H(X,S) = log2(2 pi sigma^2) - 1/2 log2(1-c^2) + 1",
                   observed="H(X,S) = log2(2 pi sigma^2) - 1/2 log2(1-c^2) + log2(e) "
                            "= log2(2 pi e sigma^2) - 1/2 log2(1-c^2) bits (sympy); at c = 0.5, "
                            f"sigma = 1: numeric {num:.10f}, printed {printed:.10f}, corrected "
                            f"{corrected:.10f}",
                   tolerance="exact (sympy); numeric 1e-8 bits",
                   message="The quadratic-form term (= 1) enters as log2(e) * 1 in bits; the "
                           "printed +1 is right only in nats (with ln everywhere). Printed line "
                           "is off by log2(e) - 1 = 0.4427 bits.",
                   values={"numeric_bits": num, "printed_bits": printed,
                           "corrected_bits": corrected, "offset_bits": LOG2E - 1})


@check("A.2.mi", paper_ref="App. A.2")
def a2_mi(ctx):
    d = _derive("A.2.mi")
    return Outcome(status_of(d), claim="I = 2H(X) - H(X,S) = -1/2 log2(1-c^2)",
                   observed=f"{d.derived} from the derived entropies; with the printed H(X,S) "
                            f"and H(X) in bits it would be off by "
                            f"{d.steps['offset from the printed H(X,S)']} = log2(e) - 1",
                   tolerance=EXACT, message=d.note)
