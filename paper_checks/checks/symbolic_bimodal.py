"""Checks of eqs (23)-(28), (33) and App. A.3: sympy derivations plus numeric routes.

Every row runs a derivation of :mod:`predinfo_theory.derivations.bimodal` (or its
:mod:`.asymptotics`) and, where the paper states an approximation, measures its error:
mixture entropies by the quadrature of :mod:`predinfo_theory.quadrature` (trapezoid grids,
exponentially accurate for these smooth rapidly decaying integrands), the asymptotic
lines against eq. 26 at the exact linear gain (their numbers and row:
:mod:`paper_checks.checks._bimodal_large_c`); eq27.meanfield checks the mean-field code.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._bimodal_large_c import large_c_errors, large_c_row
from paper_checks.checks._common import largest_below as _largest_below
from paper_checks.checks._common import smallest_above as _smallest_above
from paper_checks.checks._derived import (
    EXACT,
    DerivationCheck,
    derivation_row,
    measured_row,
    register,
)
from paper_checks.checks._derived import row as _row
from paper_checks.records import Record, tolerance_text
from predinfo_theory import paper
from predinfo_theory.derivations import derive as _derive
from predinfo_theory.quadrature import joint_gap_direct
from predinfo_theory.quadrature import mixture_gap as gap_lemma
from predinfo_theory.quadrature import mixture_gap_bound as gap_bound
from predinfo_theory.quadrature import mixture_gap_direct as gap_direct
from predinfo_theory.quadrature import mode_entropy_lines as _line_numbers

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3

LN2 = math.log(2.0)
QUAD = "quadrature accuracy"


def _numeric(name):
    from predinfo_theory.closed_form import numeric

    return numeric(name)


#: the rows that are a derivation against the transcriptions and nothing else
register((
    DerivationCheck("eq23", "Eq. (23), Sec. 3.3", "(lost) linearisation of x' = tanh(cx) + xi "
                    "about a fixed point x*: dx' = L dx + xi"),
    DerivationCheck("eq25", "Eq. (25), Sec. 3.3",
                    "I = -1/2 log2(1 - L^2), L = c below the BP (x* = 0)"),
    DerivationCheck("eq33", "Eq. (33), App. A.3",
                    "c = 1 + delta: I = -ln(delta)/(2 ln 2) + O(delta)"),
    DerivationCheck("eq28", "Eq. (28), Sec. 3.3",
                    "I ~ -1/2 log2(1 - c_eff^2) (eq. 17 with c -> c_eff)"),
), source=__file__)


# ------------------------------------------------------------------ eq 24
@check("eq24")
def eq24(ctx):
    from predinfo_theory.dynamics import linear_gain, stable_fixed_point

    cs = np.linspace(0.05, 6.0, 120)
    xs = np.asarray(stable_fixed_point(cs))
    err = float(np.max(np.abs(np.asarray(linear_gain(cs)) - cs * (1 - xs**2))))
    return _row("eq24", "(lost) L = c g'(c x*)", records=[Record(
        "max |dynamics.linear_gain - c(1 - x*^2)| on c in [0.05, 6]", err, "<", 1e-12,
        basis="float64 rounding", key="max_abs_diff_linear_gain", fmt=".2g")])


# ------------------------------------------------------------------ App. A.3
@check("A.3.density")
def a3_density(ctx):
    return _row(
        "A.3.density", "p(x) = (p+ + p-)/2, p+-(x) = sqrt((1-L^2)/(2 pi sigma^2)) "
                       "exp(-(x +- |x*|)^2 (1-L^2)/(2 sigma^2)), normalised",
        extra="; ".join(f"{k}: " + ", ".join(f"{n} {v}" for n, v in m.items())
                        for k, m in _derive("A.3.density").steps.items()))


@check("A.3.mixture_entropy")
def a3_mixture_entropy(ctx):
    d = _derive("A.3.mixture_entropy")
    seps = np.array([0.5, 1, 2, 3, 4, 5, 6, 8, 10, 12], dtype=float)   # 2a = separation / sd
    direct = np.array([gap_direct(r / 2) for r in seps]) / LN2
    lemma = np.array([gap_lemma(r / 2) for r in seps]) / LN2
    bound = np.array([gap_bound(r / 2) for r in seps]) / LN2
    fine = np.linspace(0.2, 12, 237)
    gfine = np.array([gap_lemma(r / 2) for r in fine]) / LN2
    r01, r001 = _smallest_above(fine, gfine, 0.01), _smallest_above(fine, gfine, 0.001)
    R = functools.partial(Record, unit=" bit", fmt=".2g")
    records = [
        R("max |direct quadrature - lemma|", float(np.max(np.abs(direct - lemma))), "<", 1e-9,
          basis=QUAD, key="max_direct_minus_lemma_bits"),
        R("min gap", float(lemma.min()), ">=", 0.0, basis="0 <= Delta <= B(a)",
          key="min_gap_bits"),
        R("max (gap - B(a))", float(np.max(lemma - bound)), "<=", 1e-15,
          basis="0 <= Delta <= B(a)", key="max_gap_minus_bound_bits"),
        Record("gap strictly decreasing in 2a", bool(np.all(np.diff(lemma) < 0)), "true",
               key="gap_decreasing"),
        R("gap at 2a = 12", float(lemma[-1]), "<", 1e-6, basis="negligible overlap",
          key="gap_at_12_bits"),
        Record("gap < 0.01 bit from 2a", r01, key="sep_gap_below_0.01", fmt=".2f"),
        Record("gap < 0.001 bit from 2a", r001, key="sep_gap_below_0.001", fmt=".2f")]
    return measured_row(
        d, records, Status.APPROXIMATION,
        claim="H(X) = -int p log2 p = -2 int (p+/2) log2(p+/2) (negligible overlap)",
        preface=f"exact H(X) = 1 + H(p+) - Delta(a)/ln 2, a = |x*| sqrt(1-L^2)/sigma; "
                f"0 <= Delta <= B(a) -> 0 (sympy limit {d.steps['bound_limit']}). Gap in "
                f"bits at separation/sd = 2a = {seps.tolist()}: "
                + ", ".join(f"{g:.2e}" for g in lemma),
        message="Direct quadrature of the mixture entropy and the 1-D lemma integral agree "
                f"(max diff {np.max(np.abs(direct - lemma)):.1e} bit). " + d.note,
        values={"separation_over_sd": seps, "gap_bits": lemma, "gap_direct_bits": direct,
                "bound_bits": bound})


@check("A.3.line2")
def a3_line2(ctx):
    d = _derive("A.3.line2")
    v, ip, lhs = _line_numbers()
    size = (1 + ip) - lhs
    return derivation_row(
        d, "-2 int (p+/2) log2(p+/2) = 1 + int p+ log2 p+",
        extra=f"the printed line is off by {size:+.4f} bit at L = 0.5, sigma = {SIGMA} "
              f"(2 int p+ log2 p+ = -2 H(p+): depends on sigma and L); quadrature there: "
              f"lhs = {lhs:.6f}, 1 - int = {1 - ip:.6f}, printed 1 + int = {1 + ip:.6f}",
        records=[Record("lhs - (1 - int)", lhs - (1 - ip), "abs<", 1e-9, unit=" bit",
                        basis=QUAD, key="lhs_minus_one_minus_int", fmt=".2g"),
                 Record("|printed - lhs|", abs(size), ">", 0.1, unit=" bit",
                        basis="the printed line measurably wrong", key="abs_error_bits")],
        values={"lhs": lhs, "one_minus_int": 1 - ip, "printed": 1 + ip, "error_bits": size})


@check("A.3.line3")
def a3_line3(ctx):
    d = _derive("A.3.line3")
    gain, sigma = 0.5, SIGMA
    v, ip, lhs = _line_numbers(gain, sigma)
    printed = float(1.5 + 0.5 * math.log2(2 * math.pi * v))
    corrected = float(1 + 0.5 * math.log2(2 * math.pi * math.e * v))
    i_ok = _zero_str(d.steps["I_with_printed_constants"], "1 - log(1 - L**2)/(2*log(2))")
    return derivation_row(
        d, "H(X) = 1 + 1/2 + 1/2 log2(2 pi sigma^2/(1 - L^2))",
        extra=f"the printed form is off by {-d.steps['offset_bits']:+.4f} bit at every L, "
              f"sigma (1/2 for log2(e)/2); quadrature at L = 0.5, sigma = {SIGMA}: {lhs:.6f} vs "
              f"corrected {corrected:.6f}, printed {printed:.6f}. With the printed constants "
              f"in A.2's H(X,S) as well, 2H(X) - H(X,S) = "
              f"{d.steps['I_with_printed_constants']} (cancels: {i_ok})",
        records=[Record("quadrature - corrected", lhs - corrected, "abs<", 1e-9, unit=" bit",
                        basis=QUAD, key="quadrature_minus_corrected", fmt=".2g"),
                 Record("|quadrature - printed|", abs(lhs - printed), ">", 0.1, unit=" bit",
                        basis="the printed form measurably wrong",
                        key="abs_quadrature_minus_printed")],
        values={"quadrature": lhs, "corrected": corrected, "printed": printed,
                "error_bits": -d.steps["offset_bits"]})


def _zero_str(expr, target):
    import sympy as sp

    from predinfo_theory.symbols import L

    return sp.simplify(expr - sp.sympify(target, locals={"L": L})) == 0


@check("A.3.joint")
def a3_joint(ctx):
    d = _derive("A.3.joint")
    gain = 0.5
    us = np.array([0.5, 1.0, 1.5, 2.0, 3.0, 4.0])                   # |x*|/sigma
    direct = np.array([joint_gap_direct(u, gain) for u in us]) / LN2
    dd = np.sqrt(2 * us**2 * (1 - gain))
    lemma = np.array([gap_lemma(x) for x in dd]) / LN2
    records = [
        Record("max |2-D quadrature - lemma|", float(np.max(np.abs(direct - lemma))), "<",
               1e-7, unit=" bit", basis=QUAD, key="max_direct_minus_lemma_bits", fmt=".2g"),
        Record("gap strictly decreasing in |x*|/sigma", bool(np.all(np.diff(lemma) < 0)),
               "true", key="gap_decreasing"),
        Record("gap at |x*|/sigma = 4", float(lemma[-1]), "<", 1e-3, unit=" bit",
               basis="negligible overlap", key="gap_at_4_bits", fmt=".2g")]
    return measured_row(
        d, records, Status.APPROXIMATION,
        claim="(not printed; 'altogether') H(X_{t+1}, X_t) = 1 + H(q+) for persisting modes",
        preface=f"H = 1 + H(q+) - Delta(d)/ln 2, H(q+) = {d.steps['H(q+)']}, d^2 = "
                f"{d.steps['d2']} (= 2a^2/(1+L) >= a^2). Gap at L = 0.5, |x*|/sigma = "
                f"{us.tolist()}: " + ", ".join(f"{g:.2e}" for g in lemma) + " bit",
        values={"u_over_sigma": us, "gap_bits": lemma, "gap_direct_bits": direct})


@check("eq26", paper_ref="Eq. (26), Sec. 3.3 and App. A.3")
def eq26(ctx):
    from predinfo_theory.closed_form import mi_bimodal
    from predinfo_theory.dynamics import linear_gain, stable_fixed_point

    d = _derive("eq26")
    # finite-overlap correction of the two-Gaussian model at the paper's sigma = 0.06
    sigma = SIGMA
    cs = np.linspace(1.0025, 1.4, 160)
    us, ls = np.asarray(stable_fixed_point(cs)), np.asarray(linear_gain(cs))
    a = us * np.sqrt(1 - ls**2) / sigma
    dj = np.sqrt(2 * a**2 / (1 + ls))
    corr = np.array([(2 * gap_lemma(x) - gap_lemma(y)) / LN2 for x, y in zip(a, dj, strict=True)])
    c001 = _smallest_above(cs, corr, 0.01)
    model = np.asarray(mi_bimodal(ls)) - corr
    return _row(
        "eq26", "I = 1 - 1/2 log2(1 - L^2) (two equal Gaussians, negligible overlap)",
        extra=f"minus eq. 25 = {d.steps['minus_eq25']}",
        message=(f"Two-Gaussian model at sigma = {SIGMA} with exact x*, L: I_model = eq26 - "
                 f"(2 Delta(a) - Delta(d))/ln 2 is within 0.01 bit of eq. 26 for c >= {c001:.4g}"
                 " (model only; the real dynamics' mode switching is checked by "
                 "eq26.extra_bit)."),
        values={"c": cs, "overlap_correction_bits": corr, "I_model": model,
                "c_correction_below_0.01": c001})


@check("A.3.monotone", paper_ref="Sec. 3.3 and App. A.3", kind="claim")
def a3_monotone(ctx):
    from predinfo_theory.closed_form import mi_bimodal, mi_unimodal
    from predinfo_theory.dynamics import linear_gain, stable_fixed_point

    d = _derive("A.3.monotone")
    below = np.linspace(0.01, 0.999, 500)
    inc = bool(np.all(np.diff(mi_unimodal(below)) > 0))
    above = np.linspace(1.0 + 1e-4, 10.0, 2000)
    ls = np.asarray(linear_gain(above))
    dec_l = bool(np.all(np.diff(ls) < 0))
    # I - 1 of eq. 26 (log1p form): mi_bimodal itself rounds to 1.0 once I - 1 < 1e-16
    excess = _numeric("eq25_log1p")(ls)
    # symbolic dL/dc against central differences of dynamics.linear_gain

    cs = np.array([1.05, 1.2, 1.5, 2.0, 3.0])
    h = 1e-6
    fd = (np.asarray(linear_gain(cs + h)) - np.asarray(linear_gain(cs - h))) / (2 * h)
    u = np.asarray(stable_fixed_point(cs))
    sym = (1 - u**2) * (1 - cs - cs * u**2) / (1 - cs * (1 - u**2))
    rel = float(np.max(np.abs(fd / sym - 1)))
    mono = "strict monotonicity on grids of 500 / 2000 points"
    records = [
        Record("I25 increasing on [0.01, 0.999]", inc, "true", basis=mono, key="I25_increasing"),
        Record("L(c) decreasing on (1, 10]", dec_l, "true", basis=mono, key="L_decreasing"),
        Record("eq. 26 at L(c): its excess I - 1 decreasing",
               bool(np.all(np.diff(excess) < 0)), "true", basis=mono, key="I26_decreasing"),
        Record("I itself non-increasing", bool(np.all(np.diff(mi_bimodal(ls)) <= 0)), "true",
               key="I26_nonincreasing"),
        Record("max L(c) on (1, 10]", float(ls.max()), "<", 1, key="L_max", fmt=".6g"),
        Record("symbolic dL/dc vs finite differences: max rel. err", rel, "<", 1e-5,
               basis="central differences, h = 1e-6", key="dLdc_fd_rel_err", fmt=".2g")]
    return measured_row(
        d, records, Status.VERIFIED,
        claim="the MI increases when approaching the BP from below and from above",
        preface=f"dI/dc = {d.steps['dI25/dc (L = c)']} > 0 on (0,1); dL/dc = "
                f"{d.steps['dL/dc']} < 0 on the branch; numerically",
        tolerance=EXACT + "; " + tolerance_text(records))


# ------------------------------------------------------------------ eq 33
@check("eq33.gain", paper_ref="App. A.3")
def eq33_gain(ctx):
    from predinfo_theory.dynamics import linear_gain

    ds = np.array([1e-4, 3e-4, 1e-3, 3e-3])
    ls = np.asarray(linear_gain(1 + ds))
    c2 = (ls - _numeric("eq33_gain")(ds)) / ds**2          # -> 12/5 - 432/175 delta
    pred = 12 / 5 - 432 / 175 * ds
    err = float(np.max(np.abs(c2 - pred) / ds**2))           # O(delta^2) remainder / delta^2
    return _row(
        "eq33.gain", "g'(z*) = 1 - 3 delta + O(delta^2), L = 1 - 2 delta + O(delta^2)",
        extra=f"(L_exact - (1 - 2 delta))/delta^2 at delta = {ds.tolist()}: "
              + ", ".join(f"{v:.5f}" for v in c2) + " (series 12/5 - 432/175 delta)",
        records=[Record("max |measured - series| / delta^2", err, "<", 50,
                        basis="O(delta^2) remainder of the second coefficient",
                        key="remainder_scale", fmt=".3g")],
        values={"delta": ds, "second_coefficient_measured": c2})


@check("eq33.error")
def eq33_error(ctx):
    from predinfo_theory.closed_form import mi_bimodal
    from predinfo_theory.dynamics import linear_gain

    ds = np.logspace(-6, math.log10(0.5), 300)
    exact = np.asarray(mi_bimodal(np.asarray(linear_gain(1 + ds))))
    approx = _numeric("eq33")(ds)
    err = exact - approx
    pred = 11 * ds / (10 * LN2)
    small = ds < 1e-3
    d01, d001 = _largest_below(ds, err, 0.1), _largest_below(ds, err, 0.01)
    R = functools.partial(Record, unit=" bit")
    records = [
        R("err(1e-6)", float(err[0]), "abs<", 0.01, basis="0.01 bit near the BP",
          key="err_at_1e-6", fmt=".3g"),
        R("err(0.01)", float(np.interp(0.01, ds, err)), key="err_at_0.01", fmt=".4f"),
        R("err(0.1)", float(np.interp(0.1, ds, err)), key="err_at_0.1", fmt=".4f"),
        R("err(0.5)", float(err[-1]), key="err_at_0.5", fmt=".4f"),
        Record("max |err / (11 delta/(10 ln 2)) - 1| for delta < 1e-3",
               float(np.max(np.abs(err[small] / pred[small] - 1))), "<", 0.01,
               basis="the dropped O(delta) term within 1%", key="slope_rel_dev", fmt=".2g"),
        Record("|error| < 0.01 bit up to delta", math.nan if d001 is None else d001,
               key="delta_err_below_0.01", fmt=".3g"),
        Record("< 0.1 bit up to delta", math.nan if d01 is None else d01,
               key="delta_err_below_0.1", fmt=".3g")]
    return measured_row(
        _derive("eq33"), records, Status.APPROXIMATION,
        claim="I = -ln(delta)/(2 ln 2) + O(delta) (against eq. 26 at the exact L)",
        preface="error err(delta) = eq26(L_exact) - eq33",
        message="Eq. 33 drops the O(delta) term 11 delta/(10 ln 2) = 1.587 delta bit; the "
                "comparison is within eq. 26 (the exact-dynamics comparison is eq33.exact).")


# ------------------------------------------------------------------ large c
@check("A.3.large_c_gain")
def a3_large_c_gain(ctx):
    d = _derive("A.3.large_c_gain")
    cs, _, rel, _ = large_c_errors()
    return large_c_row(
        d, rel, -(4 * cs - 2) * np.exp(-2 * cs),            # printed/exact - 1
        claim="g'(z) = 4 e^{-2|z|}, z* ~ c, L = 4 c e^{-2c}",
        head=f"L = {d.derived.rhs} + O(c^3 e^{{-6c}}); x* = {d.steps['x*']} (q = e^{{-2c}}).",
        what="4c e^{-2c} vs exact L", pred_text="-(4c-2)e^{-2c}")


@check("A.3.large_c_mi")
def a3_large_c_mi(ctx):
    d = _derive("A.3.large_c_mi")
    cs, _, _, rel = large_c_errors()
    return large_c_row(
        d, rel, -(8 * cs - 4) * np.exp(-2 * cs),
        claim="I = 1 - 1/2 log2(1 - L^2) ~ 1 + L^2/(2 ln 2) ~ 1 + 8 c^2 e^{-4c} / ln 2",
        head=f"I = {d.derived.rhs} + O(c^4 e^{{-8c}}); the algebra L^2/(2 ln 2) -> "
             f"8c^2 e^{{-4c}}/ln 2 is right.",
        what="the excess I - 1 vs eq. 26 at the exact L", pred_text="-(8c-4)e^{-2c}",
        of=" of I - 1",
        note=" Excess evaluated as -log1p(-L^2)/(2 ln 2) (closed_form eq25_log1p).")


# ------------------------------------------------------------------ eqs 27-28
@check("eq27")
def eq27(ctx):
    z = np.concatenate([-np.logspace(-6, 2, 200), np.logspace(-6, 2, 200)])
    gam = np.tanh(z) / z
    R = functools.partial(Record, group="grid 1e-6 <= |z| <= 100", fmt=".2g")
    return _row(
        "eq27", "x_{t+1} = gamma(cx) c x + xi, gamma(z) = tanh(z)/z positive, even, < 1; "
                "c_eff = <gamma> c < c",
        records=[R("min gamma", float(gam.min()), ">", 0, key="min_gamma"),
                 R("min (1 - gamma)", float(np.min(1 - gam)), ">", 0,
                   key="min_one_minus_gamma")])


@check("eq27.meanfield")
def eq27_meanfield(ctx):
    from numpy.polynomial.hermite_e import hermegauss

    from predinfo_theory import effective_gain

    # c_eff = c <gamma(c x)>, x ~ p of eq. 13 at c_eff: N(0, sigma^2/(1 - c_eff^2)); the
    # average by 80-node Gauss-Hermite quadrature (converged to ~1e-15 for these c sigma)
    y, w = hermegauss(80)
    w = w / w.sum()
    rows, worst = [], 0.0
    for c, s in ((0.5, SIGMA), (0.9, SIGMA), (1.0, SIGMA), (1.1, SIGMA), (0.9, 0.3)):
        k = float(effective_gain(c, s))
        z = c * s / math.sqrt(1 - k * k) * y
        resid = abs(c * float(np.sum(w * np.tanh(z) / z)) - k)
        worst = max(worst, resid)
        rows.append(f"c = {c}, sigma = {s}: c_eff = {k:.6f}")
    return _row(
        "eq27", "c_eff from the self-consistent mean field: p(x) of eq. (13) with c replaced "
                "by c_eff (lines 383-386)", definition=True,
        extra="code: meanfield.effective_gain " + "; ".join(rows), tolerance="",
        records=[Record("max |c <gamma(c x)> - c_eff| under N(0, sigma^2/(1 - c_eff^2))",
                        worst, "<", 1e-10, basis="Gauss-Hermite quadrature",
                        key="max_residual", fmt=".2g")])
