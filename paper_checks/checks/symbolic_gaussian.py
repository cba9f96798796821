"""Checks of the linear Gaussian channel: eqs (11)-(22), (31)-(32), App. A.1 and A.2.

Each row runs a derivation of :mod:`predinfo_theory.derivations.gaussian` (sympy
integration, restricted symbol w = 1 - c^2 > 0) against the transcriptions; the MI and
entropy rows add an independent numeric route of :mod:`predinfo_theory.quadrature`
(scipy quadrature, or block-covariance log-determinants for App. A.1).  Eqs 11-14, 17-22
and 31-32 are lost in the extracted text: their rows are ``extraction`` (the reading is a
reconstruction; they claim nothing about the paper).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import evalf_at
from paper_checks.checks._derived import DerivationCheck, derivation_row, measured_row, register
from paper_checks.checks._derived import row as _row
from paper_checks.records import Record
from predinfo_theory import paper
from predinfo_theory.derivations import derive

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2
BIN_RANGE = paper.value("bin_range")  # [-1, 1]: the simulation's sensor range

LOG2E = math.log2(math.e)
CASES = ((0.1, 0.7), (0.5, 0.3), (0.9, 1.3), (-0.6, SIGMA))
QUAD = "numeric quadrature"


#: the rows that are a derivation against the transcriptions and nothing else
register((
    DerivationCheck("eq11", "Eq. (11), Sec. 3.1 (lost)",
                    "(lost) x_{t+1} = c x_t + xi_{t+1} (linear / linearised channel)"),
    DerivationCheck("eq12", "Eq. (12), Sec. 3.1 (lost)", "(lost) xi white Gaussian N(0, sigma^2)"),
    DerivationCheck("eq14", "Eq. (14), Sec. 3.1 (lost)",
                    "(lost) p(x_{t+1}|x_t) = N(c x_t, sigma^2)"),
    DerivationCheck("eq16", "Eq. (16), Sec. 3.2", "I = <log2 p(x1,x)/(p(x1)p(x))> = "
                    "<log2 p(x1|x)/p(x1)> = int int p(x,s) log2 p(x|s)/p(x) dx ds"),
    DerivationCheck("eq21", "Eq. (21), Sec. 3.2 / App. A (lost)",
                    "(lost) I = H(X_{t+1}) - H(X_{t+1}|X_t) = -1/2 log2(1-c^2)"),
    DerivationCheck("eq22", "Eq. (22), Sec. 3.2 / App. A (lost)",
                    "(lost) general expression I = 2H(X) - H(X_{t+1},X_t)"),
    DerivationCheck("eq31", "Eq. (31), App. A.1 (lost)",
                    "(lost) stationary Markov chain: predictive information = one-step MI"),
    DerivationCheck("A.1.symbolic", "App. A.1",
                    "I(past_k; future_l) = I(X_{t+1};X_t) for all k, l"),
    DerivationCheck("A.2", "App. A.2 (start lost)",
                    "(lost start) H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))",
                    message="H(X) of eq. (13) by integration; the printed lines of A.2 are the "
                            "sub-rows (quadratic form, inner integral, H(X,S), MI)."),
    DerivationCheck("A.2.quadratic_form", "App. A.2",
                    "1/2 int int dx ds p(x,s) ((x-cs)^2 + (1-c^2)s^2)/sigma^2 = 1"),
    DerivationCheck("A.2.inner_integral", "App. A.2",
                    "= 1/2 int ds (1/sqrt(2 sigma^2 pi)) sqrt(1-c^2) exp(-(1-c^2)s^2/(2 sigma^2))"
                    " (1 + (1-c^2) s^2/sigma^2) = 1"),
), source=__file__)


@check("eq13", paper_ref="Eq. (13), Sec. 3.1 (lost)")
def eq13(ctx):
    d = derive("eq13")
    st = d.steps
    return derivation_row(d, "(lost) p(x) = N(0, sigma^2/(1-c^2))",
                          extra=f"v = {st['v = c^2 v + sigma^2 solved']}, int p = "
                                f"{st['int p']}, E x^2 = {st['E x^2']}, invariant under (14): "
                                f"{st['invariant']}",
                          tolerance="exact (sympy), 0 < c < 1 via w = 1 - c^2 > 0")


@check("eq15")
def eq15(ctx):
    d = derive("eq15")
    return derivation_row(
        d, "p(x_{t+1},x_t) = sqrt(1-c^2)/(2 sigma^2 pi) exp(-((x_{t+1}-c x_t)^2 + "
           "(1-c^2) x_t^2)/(2 sigma^2))",
        extra=f"printed / (p14 p13) = {d.steps['printed / (p14 p13)']}, int int p = "
              f"{d.steps['int int p']}; the root over the whole fraction would give ratio "
              f"{d.steps['other reading sqrt((1-c^2)/(2 sigma^2 pi)) / product']}")


@check("eq16.binned", paper_ref="Eq. (16) and Sec. 4.2")
def eq16_binned(ctx):
    from predinfo_theory import simulate_map
    from predinfo_theory.information import Binned
    from predinfo_theory.simulate import binned_run_task
    from predinfo_theory.sweeps import sweep
    from predinfo_theory.transfer import binned_quantities

    c, sigma, n = 0.8, 0.1, 100_000
    exact = binned_quantities(c, sigma).mi
    # four independent runs as sweep replicates (streamed 30-bin estimator), and the
    # Binned estimator on one run twice as long; measured over 13 seeds: |bias| < 0.005
    # bit, sd ~0.004 bit per 1e5-step run (heavy tails from sparsely filled edge bins), so
    # 0.02 bit is the bias plus more than 3.5 sd
    grid = {"c": [c], "sigma": [sigma], "n_steps": [n], "burn_in": [1000], "seed": range(4)}
    res = sweep(binned_run_task, grid, executor="serial", progress=False,
                rng=ctx.stream_seed("eq16.binned-sweep"))
    reps = np.asarray(res.to_array("mi"), dtype=float).ravel()
    independent = len(set(reps.tolist())) == len(reps)
    x = simulate_map(c, sigma, 2 * n, burn_in=1000, rng=ctx.rng("eq16.binned"))[:, 0]
    est = Binned(bins=N_BINS, value_range=BIN_RANGE).estimate(x[:-1], x[1:])
    errs = np.append(reps - exact, est - exact)
    # Issue 19: a definition row, not "verified": it checks that the 30-bin estimator of
    # Sec. 4.2's procedure converges to the library's own 30-bin limit (an implementation
    # check), not a derivation of a printed form.
    d = derive("eq16")
    tol = "bias < 0.005 bit plus > 3.5 sd of a 1e5-step run"
    R = functools.partial(Record, unit=" bit", fmt="+.4f", basis=tol)
    records = [
        *(R(f"replicate {k}", float(e), "abs<", 0.02, key=f"replicate_error_{k}",
            group=f"4 sweep replicates of {n} steps (streamed estimator) minus it")
          for k, e in enumerate(errs[:-1])),
        Record("replicates pairwise different", independent, "true", key="independent"),
        R(f"the Binned estimator on a run of {2 * n} steps minus it", float(errs[-1]), "abs<",
          0.02, key="binned_error")]
    return measured_row(
        d, records, Status.DEFINITION,
        claim=f"the MI of Sec. 4.2 is estimated by the plug-in of eq. (16) over {N_BINS} bins "
              f"on {list(BIN_RANGE)} (the integral replaced by a sum over bins)",
        preface=f"the exact {N_BINS}-bin limit of x' = tanh(cx) + xi (transfer operator, c = "
                f"{c}, sigma = {sigma}) is {exact:.4f} bit",
        message="Implementation check of the estimation procedure of Sec. 4.2 (a modelling "
                "choice of the paper: 30 bins, the values outside clamped to the edge bins): "
                "the streamed and the batch 30-bin estimators converge to the exact 30-bin "
                "limit of the transfer operator. Eq. (16) itself is judged by eq16.",
        values={"exact_binned": exact, "replicate_errors": errs[:-1].tolist()})


@check("eq17", paper_ref="Eq. (17), Sec. 3.2 (lost)")
def eq17(ctx):
    from predinfo_theory.closed_form import mi_gaussian
    from predinfo_theory.quadrature import linear_channel_expectation as E
    from predinfo_theory.quadrature import linear_channel_log_densities

    errs = []
    for c, sigma in CASES:
        l13, l14 = linear_channel_log_densities(c, sigma)
        num = E(lambda xn, xo, l13=l13, l14=l14: (l14(xn, xo) - l13(xn)) / math.log(2),
                c, sigma)
        errs.append(abs(num - mi_gaussian(c)))
    worst = max(errs)
    return _row("eq17", "(lost) I(X_{t+1};X_t) = -1/2 log2(1-c^2)", records=[Record(
        f"scipy dblquad of eq. (16) vs closed_form.mi_gaussian at (c, sigma) in {CASES}: "
        "max |diff|", worst, "<", 1e-8, unit=" bit", basis=QUAD, key="max_abs_diff_bits",
        fmt=".2g")])


#: issue 19: for the lost entropies the row gives the correct (bits) form, not a "likely
#: reading" of a text we do not have
_CORRECT_FORM = ("The row states the correct form in bits; given App. A.2 and A.3 (which "
                 "print these entropies with the nats constants '+1/2' and '+1' for "
                 "log2(e)/2 and log2(e)), the lost printed forms probably carried the same "
                 "constants.")


def _entropy_row(pid, claim, integrand, message=""):
    from predinfo_theory.quadrature import linear_channel_expectation as E
    from predinfo_theory.quadrature import linear_channel_log_densities

    d = derive(pid)
    errs = []
    for c, sigma in CASES:
        l13, l14 = linear_channel_log_densities(c, sigma)
        num = E(integrand(l13, l14), c, sigma)
        errs.append(abs(num - evalf_at(d.derived, c=abs(c), sigma=sigma)))
    worst = max(errs)
    return derivation_row(d, claim, message=message, records=[Record(
        f"scipy dblquad vs the derived form at (c, sigma) in {CASES}: max |diff|", worst, "<",
        1e-8, unit=" bit", basis=QUAD, key="max_abs_diff_bits", fmt=".2g")])


@check("eq18", paper_ref="Eq. (18), Sec. 3.2 / App. A (lost)")
def eq18(ctx):
    return _entropy_row("eq18", "(lost) H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))",
                        lambda l13, l14: lambda xn, xo: -l13(xo) / math.log(2),
                        message=_CORRECT_FORM)


@check("eq19", paper_ref="Eq. (19), Sec. 3.2 / App. A (lost)")
def eq19(ctx):
    return _entropy_row("eq19", "(lost) H(X_{t+1}|X_t) = 1/2 log2(2 pi e sigma^2)",
                        lambda l13, l14: lambda xn, xo: -l14(xn, xo) / math.log(2))


@check("eq20", paper_ref="Eq. (20), Sec. 3.2 / App. A (lost)")
def eq20(ctx):
    return _entropy_row(
        "eq20", "(lost) H(X_{t+1},X_t) = log2(2 pi e sigma^2) - 1/2 log2(1-c^2)",
        lambda l13, l14: lambda xn, xo: -(l14(xn, xo) + l13(xo)) / math.log(2),
        message=_CORRECT_FORM)


@check("eq32", paper_ref="Eq. (32), App. A.1-A.2 (lost)")
def eq32(ctx):
    from predinfo_theory.quadrature import gaussian_entropy_quad

    d = derive("eq32")
    errs = [abs(gaussian_entropy_quad(m, v) - evalf_at(d.derived, var=v))
            for m, v in ((0.0, 1.0), (1.5, 0.01), (-2.0, 7.0))]
    worst = max(errs)
    return derivation_row(d, "(lost) H = 1/2 log2(2 pi e v)", records=[Record(
        "scipy quad vs the derived form at (mean, var) = (0, 1), (1.5, 0.01), (-2, 7): max "
        "|diff|", worst, "<", 1e-9, unit=" bit", basis=QUAD, key="max_abs_diff_bits",
        fmt=".2g")])


@check("A.1")
def a1(ctx):
    d = derive("A.1")
    return derivation_row(d, "full predictive information = one-step MI (Markov)",
                          extra=f"Var(x_n | x_1..x_(n-1)) = {d.steps['Var(x_n | past)']} "
                                "(Schur, n = 2..4)")


@check("A.1.numeric")
def a1_numeric(ctx):
    from predinfo_theory.closed_form import mi_gaussian
    from predinfo_theory.quadrature import block_mi

    d = derive("A.1")
    cs = np.linspace(-0.95, 0.95, 20)
    worst = max(abs(block_mi(cv, k, l) - mi_gaussian(cv))
                for cv in cs for k in range(1, 21) for l in range(1, 21))
    return derivation_row(d, "I(past_k; future_l) = -1/2 log2(1-c^2) for all k, l",
                          tolerance="", records=[Record(
                              "max |I_kl - I_11|", float(worst), "<", 1e-12, unit=" bit",
                              basis="float64 log-determinants", key="max_abs_diff_bits",
                              fmt=".2g", group=f"block-covariance log-determinants (numpy "
                              f"slogdet), k, l = 1..20, {len(cs)} values of c in [-0.95, 0.95]")])


@check("A.2.joint_entropy")
def a2_joint(ctx):
    from predinfo_theory.quadrature import linear_channel_expectation as E
    from predinfo_theory.quadrature import linear_channel_log_densities

    d = derive("A.2.joint_entropy")
    c, sigma = 0.5, 1.0
    l13, l14 = linear_channel_log_densities(c, sigma)
    num = E(lambda xn, xo: -(l14(xn, xo) + l13(xo)) / math.log(2), c, sigma)
    printed = evalf_at(d.printed["A.2.joint_entropy"], c=c, sigma=sigma)
    corrected = evalf_at(d.corrected, c=c, sigma=sigma)
    size = printed - num
    return derivation_row(
        d, "H(X,S) = log2(2 pi sigma^2) - 1/2 log2(1-c^2) + 1",
        extra=f"the printed form is off by {size:+.4f} bit (1 - log2 e = {1 - LOG2E:+.4f}, "
              f"at every c and sigma); at c = 0.5, sigma = 1: quadrature {num:.10f}, printed "
              f"{printed:.10f}, corrected {corrected:.10f} bits",
        records=[Record("quadrature - corrected", num - corrected, "abs<", 1e-8, unit=" bit",
                        basis=QUAD, key="numeric_minus_corrected_bits", fmt=".2g"),
                 Record("|printed - quadrature|", abs(size), ">", 1e-3, unit=" bit",
                        basis="the printed form measurably wrong", key="abs_error_bits")],
        message="The quadratic-form term (= 1) enters as log2(e) * 1 in bits; the printed +1 "
                "is right only in nats (with ln everywhere).",
        values={"numeric_bits": num, "printed_bits": printed, "corrected_bits": corrected,
                "error_bits": size})


@check("A.2.mi")
def a2_mi(ctx):
    d = derive("A.2.mi")
    return derivation_row(d, "I = 2H(X) - H(X,S) = -1/2 log2(1-c^2)",
                          extra=f"with the printed H(X,S) and H(X) in bits it would be off by "
                                f"{d.steps['offset from the printed H(X,S)']}")
