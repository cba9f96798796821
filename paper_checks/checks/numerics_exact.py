"""Exact numerics of the stationary noisy tanh map against the paper's approximations.

Every exact value comes from :mod:`predinfo_theory.transfer` (Nystrom transfer operator,
error < 1e-10 bits by grid refinement); the checks compare the printed closed forms (eqs.
25, 26, 33 and the large-c law of App. A.3) with it and report the measured error and where
each form holds (the mean field of eq. 28: :mod:`paper_checks.checks.numerics_meanfield`).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import argmax_refined, largest_below, smallest_above
from paper_checks.records import Record, failing, measured, tolerance_text
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
N_STEPS = paper.value("n_steps")  # runs of Figs. 3-4
N_STEPS_TEXT = f"{N_STEPS:,}".replace(",", " ")  # "600 000"
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2

_LN2 = math.log(2)


def _exact(cs, sigma):
    from predinfo_theory import exact_mutual_information

    return np.array([exact_mutual_information(float(c), sigma) for c in cs])


def _eq25(c):
    return -0.5 * np.log2(1 - np.asarray(c) ** 2)


def _eq26(c):
    from predinfo_theory import linear_gain

    L = np.asarray(linear_gain(np.asarray(c, dtype=float)))
    return 1 - 0.5 * np.log2(1 - L * L)


@check("eq25.exact", kind="equation", cost="fast",
       title="unimodal MI -1/2 log2(1 - c^2) vs the exact MI of the tanh map")
def eq25_exact(ctx):
    cs = np.linspace(0.05, 0.98, 32)
    sigmas = (0.005, 0.01, 0.03, SIGMA, 0.1)
    max_err, c_valid = {}, {}
    for s in sigmas:
        err = _exact(cs, s) - _eq25(cs)
        max_err[s] = float(np.max(np.abs(err[cs <= 0.9])))
        c_valid[s] = largest_below(cs, err, 0.01) or 0.0  # every c' <= c within 0.01 bit
    # O(sigma^2) convergence: the error at c = 0.5 shrinks 4x when sigma halves
    e1 = _exact([0.5], 0.01)[0] - _eq25(0.5)
    e2 = _exact([0.5], 0.005)[0] - _eq25(0.5)
    rate = float(e1 / e2)
    lim = {0.005: 1e-3, 0.01: 5e-3}  # the max error at the two smallest noises
    records = []
    for s in sigmas:
        R = functools.partial(Record, group=f"sigma={s}", fmt=".3g")
        records += [
            R("max |err| for c <= 0.9", max_err[s], *(("<", lim[s]) if s in lim else
                                                     (None, None)), unit=" bit",
              key=f"max_err_c_le_0.9_s{s}"),
            R("|err| < 0.01 bit up to c", c_valid[s], fmt=".2f", key=f"c_valid_s{s}")]
    R = functools.partial(Record, group="error at c=0.5, ratio for sigma 0.01 -> 0.005",
                          fmt=".3f")
    records += [R("ratio", rate, ">", 3.5, key="sigma2_rate"),
                R("ratio", rate, "<", 4.5, key="sigma2_rate_below")]
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.FAILED,
        claim="I(X_{t+1};X_t) = -1/2 log2(1 - L^2) with L = c below the bifurcation point",
        preface="err = exact - eq25",
        tolerance="approximation: small-noise limit, error O(sigma^2) away from c = 1; "
                  "fails as c -> 1 (the exact MI stays finite); max |err| for c <= 0.9 < "
                  + " and < ".join(f"{t:g} bit at sigma = {k}" for k, t in lim.items())
                  + "; error ratio at c = 0.5 for sigma halved in (3.5, 4.5)",
        message="eq. 25 is the sigma -> 0 limit of the exact MI for c < 1; the noise "
                f"strength of Fig. 3 ({SIGMA}) gives 0.01-bit accuracy only up to "
                f"c = {c_valid[SIGMA]:.2f}.",
        values={"max_err_c_le_0.9": {str(k): v for k, v in max_err.items()},
                "c_valid_0.01bit": {str(k): v for k, v in c_valid.items()}},
    )


@check("eq26.extra_bit", paper_ref="Eq. (26), Sec. 3.3 / App. A.3", kind="equation",
       cost="fast", title="bimodal MI 1 - 1/2 log2(1 - L^2): the extra bit")
def eq26_extra_bit(ctx):
    from predinfo_theory import linear_gain
    from predinfo_theory.transfer import log_mixing_time

    cs = np.linspace(1.2, 3.0, 19)
    res = {}
    for s in (0.02, SIGMA):
        ex = _exact(cs, s)
        L = np.asarray(linear_gain(cs))
        extra = ex + 0.5 * np.log2(1 - L * L)  # exact MI minus the unimodal form at L
        err = ex - _eq26(cs)
        res[s] = {"max_err_c_ge_1.5": float(np.max(np.abs(err[cs >= 1.5]))),
                  "max_err": float(np.max(np.abs(err))),
                  "extra_bit_range": [float(extra.min()), float(extra.max())]}
    log10_tau = {"c=2,sigma=0.02": log_mixing_time(2.0, 0.02) / math.log(10),
                 f"c=3,sigma={SIGMA}": log_mixing_time(3.0, SIGMA) / math.log(10)}
    lim = {0.02: 2e-3, SIGMA: 2e-2}  # for c >= 1.5
    records = []
    for s, r in res.items():
        R = functools.partial(Record, group=f"sigma={s}", fmt=".3g")
        lo, hi = r["extra_bit_range"]
        judged = s == 0.02  # the extra bit itself: at the small noise
        records += [
            R("max |exact - eq26| for c in [1.5, 3]", r["max_err_c_ge_1.5"], "<", lim[s],
              unit=" bit", key=f"max_err_c_ge_1.5_s{s}"),
            R("from c = 1.2", r["max_err"], unit=" bit", key=f"max_err_s{s}"),
            R("exact - (-1/2 log2(1-L^2)), min", lo, *((">", 0.99) if judged else (None, None)),
              fmt=".4f", key=f"extra_bit_min_s{s}"),
            R("max", hi, *(("<", 1.01) if judged else (None, None)), fmt=".4f",
              key=f"extra_bit_max_s{s}")]
    R = functools.partial(Record, group="log10 of the mode-switching time in steps", fmt=".0f")
    records += [R(k, v, key=f"log10_mixing_time_{k}") for k, v in log10_tau.items()]
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.FAILED,
        claim="above the BP: I = 1 - 1/2 log2(1 - L^2), one extra bit for the branch",
        tolerance="approximation: two equal-weight Gaussians, error -> 0 as sigma -> 0 "
                  f"and as c grows; 2e-3 bit (sigma=0.02), 2e-2 bit (sigma={SIGMA}) for c >= 1.5"
                  "; the extra bit in (0.99, 1.01) at sigma=0.02",
        message="The stationary density (symmetric) carries the extra bit however rarely the "
                "modes switch; a finite run that never switches does not (Fig. 3's drop).",
        values={"by_sigma": {str(k): v for k, v in res.items()}, "log10_mixing_time": log10_tau},
    )


@check("eq33.exact", kind="equation", cost="fast",
       title="near-BP law I = -ln(delta)/(2 ln 2) vs the exact MI")
def eq33_exact(ctx):
    deltas = np.logspace(-3, -0.3, 28)
    law = -np.log(deltas) / (2 * _LN2)
    intrinsic = _eq26(1 + deltas) - law  # the O(delta) term: eq. 26 (exact L) vs eq. 33
    res = {}
    for s in (SIGMA, 0.02, 0.01, 0.005):
        err = _exact(1 + deltas, s) - law
        ok = np.abs(err) < 0.15
        res[s] = {"delta_window": ([float(deltas[ok].min()), float(deltas[ok].max())]
                                   if ok.any() else None),
                  "err_at_delta_1e-3": float(err[0]),
                  "min_abs_err": float(np.min(np.abs(err)))}
    order = (0.02, 0.01, 0.005)  # delta_min must shrink along these
    records = []
    for s, r in res.items():
        w = r["delta_window"] or (math.nan, math.nan)
        tag = " (nowhere)" if r["delta_window"] is None else (
            " (a mere crossing)" if w[1] / w[0] < 2 else "")
        R = functools.partial(Record, group=f"sigma={s}{tag}", fmt=".3g")
        nxt = order[order.index(s) + 1] if s in order[:-1] else None
        lo_next = (res[nxt]["delta_window"] or (math.nan,))[0] if nxt else None
        records += [
            R("delta_min", w[0], *((">", lo_next) if nxt else (None, None)),
              basis="delta_min shrinking with the noise (> that of the next smaller sigma)",
              key=f"delta_min_s{s}"),
            R("delta_max", w[1], key=f"delta_max_s{s}"),
            R("exact - eq33 at delta=1e-3", r["err_at_delta_1e-3"], unit=" bit", fmt="+.2f",
              key=f"err_at_delta_1e-3_s{s}")]
    R = functools.partial(Record, group="the O(delta) term alone (eq. 26 with exact L minus "
                          "eq. 33)", fmt="+.3f", unit=" bit")
    records += [R("at delta = 0.05", intrinsic[np.argmin(np.abs(deltas - 0.05))],
                  key="o_delta_at_0.05"),
                R("at delta = 0.5", intrinsic[-1], key="o_delta_at_0.5")]
    shrinking = not failing(records)
    w06 = res[SIGMA]["delta_window"]
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.FAILED,
        claim="c = 1 + delta, 0 < delta << 1: L = 1 - 2 delta, I = -ln(delta)/(2 ln 2) + O(delta);"
              " the expressions fail too close to the BP, depending on the noise",
        preface="|exact - eq33| < 0.15 bit for delta in [delta_min, delta_max]",
        tolerance="approximation: 0.15 bit; window of validity delta_min(sigma) < delta < ~0.1,"
                  " delta_min shrinking with the noise",
        message=("As the paper says, eq. 33 fails close to the BP (the exact MI saturates "
                 "where the noise smears the two modes into one), the more so the larger the "
                 "noise; " if shrinking else "The window of validity does NOT shrink with the "
                 "noise as the paper's remark implies; ")
                + (f"at the paper's sigma = {SIGMA} it holds nowhere to 0.15 bit except where "
                   "the curves cross." if w06 is None or w06[1] / w06[0] < 2 else
                   f"at sigma = {SIGMA} it holds in the window above."),
        values={"by_sigma": {str(k): v for k, v in res.items()}},
    )


@check("A.3.exact_large_c", kind="equation", cost="fast",
       title="large-c law I = 1 + 8 c^2 e^{-4c} / ln 2 vs the exact MI")
def a3_exact_large_c(ctx):
    cs = np.linspace(1.5, 4.0, 11)
    law = 1 + 8 * cs ** 2 * np.exp(-4 * cs) / _LN2
    res = {}
    for s in (0.02, 0.01):
        ex = _exact(cs, s)
        err = ex - law
        res[s] = {"abs_err": [float(e) for e in err],
                  "c_from_1e-3bit": smallest_above(cs, err, 1e-3),
                  "excess_ratio_c4": float((ex[-1] - 1) / (law[-1] - 1)),
                  "excess_ratio_c1.5": float((ex[0] - 1) / (law[0] - 1))}
    records = []
    for s, r in res.items():
        R = functools.partial(Record, group=f"sigma={s}")
        c0 = r["c_from_1e-3bit"]
        records += [
            R("|exact - law| < 1e-3 bit from c", math.nan if c0 is None else c0, "<=", 2.5,
              fmt="g", basis="within it for every c >= c0",
              key=f"c_from_1e-3bit_s{s}"),
            R("(I-1)/(law-1) at c=1.5", r["excess_ratio_c1.5"], fmt=".2f",
              key=f"excess_ratio_c1.5_s{s}"),
            R("at c=4", r["excess_ratio_c4"], fmt=".3f", key=f"excess_ratio_c4_s{s}")]
    holds = not failing(records)
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.FAILED,
        claim="for large c: g'(z) ~ 4 e^{-2|z|}, z* ~ c, L = 4 c e^{-2c}, "
              "I ~ 1 + 8 c^2 e^{-4c} / ln 2",
        tolerance="approximation: 1e-3 bit absolute, " + tolerance_text(records)
                  + "; the excess over 1 bit is right to "
                  "~5% only at c = 4 (z* = c and g' ~ 4e^{-2z} are leading-order)",
        message=(f"At sigma = 0.02 the exact excess over one bit is "
                 f"{res[0.02]['excess_ratio_c1.5']:.2f}x the law's at c = 1.5 and "
                 f"{res[0.02]['excess_ratio_c4']:.3f}x at c = 4: the law "
                 + ("captures" if holds else "does NOT capture")
                 + " the exponential decay towards one bit from c = 2.5 on."),
        values={"by_sigma": {str(k): v for k, v in res.items()}, "c": [float(c) for c in cs]},
    )


@check("fig3.exact_maximum", paper_ref="Fig. 3, Secs. 4.2 and 5", kind="figure", cost="fast",
       title=f"the model's exact MI maximum, bimodal onset and mixing time at sigma = {SIGMA}")
def fig3_exact_maximum(ctx):
    from scipy.optimize import brentq

    from predinfo_theory import bimodal_onset, mi_maximum, mixing_time
    from predinfo_theory.transfer import binned_quantities, log_mixing_time

    s, run = SIGMA, N_STEPS
    m = mi_maximum(s, c_range=(0.8, 1.6))
    onset = bimodal_onset(s)
    tau12 = mixing_time(1.2, s)
    # binned (30 bins on [-1, 1]) infinite-run MI: where its maximum lies
    cs = np.linspace(0.95, 1.25, 61)
    binned = np.array([binned_quantities(c, s).mi for c in cs])
    cb = float(cs[np.argmax(binned)])
    # gain at which the mean residence time in one mode (2 tau) equals the run length
    c_run = brentq(lambda c: log_mixing_time(c, s) - math.log(run / 2), 1.05, 1.5, xtol=1e-6)
    fine = np.linspace(m.c - 0.02, m.c + 0.02, 21)
    c_grid = argmax_refined(fine, _exact(fine, s))
    R = functools.partial(Record, group="model (exact, stationary)")
    records = [
        R("maximum I*", m.mi, unit=" bit", fmt=".4f", key="mi_star"),
        R("at c*", m.c, fmt=".4f", key="c_star"),
        R(f"c* - {C_MI}", m.c - C_MI, "in", (-0.03, 0.03), fmt="+.3f", key="c_star_minus_paper"),
        Record(f"{N_BINS}-bin infinite-run MI peaks at c", cb, fmt=".3f", key="c_binned_max"),
        Record("its peak", float(binned.max()), unit=" bit", fmt=".3f", key="binned_mi_max"),
        Record("density bimodal from c", onset, fmt=".4f", key="bimodal_onset"),
        Record("relaxation time 1/(1 - lambda_2) at c = 1.2", tau12, unit=" steps", fmt=".3g",
               key="mixing_time_c1.2"),
        Record("mean residence 2 tau", 2 * tau12, unit=" steps", fmt=".3g",
               key="residence_time_c1.2"),
        Record(f"a {N_STEPS_TEXT}-step run sees one switch on average at c", float(c_run),
               fmt=".3f", key="c_one_switch_per_run")]
    # library consistency: the exact-MI curve on a fine grid peaks where mi_maximum says
    routes = [Record("parabola through the exact MI on a 0.002-grid - c*", c_grid - m.c, "abs<",
                     2e-3, fmt="+.1e", key="c_grid_minus_c_star")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=routes,
        claim=f"sharp MI maximum at c ~ {C_MI} (robot experiment, sigma = {SIGMA}, "
              f"{N_STEPS_TEXT} steps); "
              "the model curve drops at c ~ 1.2 because a finite run no longer switches modes",
        preface=f"sigma = {s}, run length {run} steps",
        tolerance=f"reproduced if the model's maximum is within 0.03 of the robot's {C_MI} "
                  "(c* to 1e-6 by bounded Brent); failed if the grid argmax of the exact MI "
                  "differs from c* by 2e-3 or more",
        message=(f"The claim {C_MI} is about the robot; the model's exact maximum lies "
                 f"{m.c - C_MI:+.3f} from it, {m.c - onset:+.3f} from the (noise-shifted) "
                 f"bimodal onset. One mode switch per run at c = {c_run:.3f}: beyond it a "
                 "finite run stays in one mode (the finite-run drop, judged in fig3.model)."),
    )
