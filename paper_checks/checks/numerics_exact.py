"""Exact numerics of the stationary noisy tanh map against the paper's approximations.

Every exact value comes from :mod:`predinfo_theory.transfer` (Nystrom transfer operator,
error < 1e-10 bits by grid refinement) and :mod:`predinfo_theory.meanfield`; the checks
compare the printed closed forms (eqs. 25, 26, 28, 33 and the large-c law of App. A.3)
with it and report the measured error and where each form holds.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._common import argmax_refined, largest_below, smallest_above
from paper_checks.checks._common import judged as _judged
from paper_checks.checks._routes import c_eff_quadrature as _c_eff_quadrature
from paper_checks.plotting import pyplot, savefig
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


def _fmt(x, digits=3):
    return f"{x:.{digits}g}"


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
    holds = max_err[0.005] < 1e-3 and max_err[0.01] < 5e-3 and 3.5 < rate < 4.5
    status = Status.APPROXIMATION if holds else Status.FAILED
    table = "; ".join(f"sigma={s}: max|err|(c<=0.9)={_fmt(max_err[s])} bit, "
                      f"|err|<0.01 for c<={c_valid[s]:.2f}" for s in sigmas)
    return Outcome(
        status,
        claim="I(X_{t+1};X_t) = -1/2 log2(1 - L^2) with L = c below the bifurcation point",
        observed=f"exact - eq25: {table}; error at c=0.5 scales as sigma^2 "
                 f"(ratio {rate:.3f} for sigma 0.01 -> 0.005)",
        tolerance="approximation: small-noise limit, error O(sigma^2) away from c = 1; "
                  "fails as c -> 1 (the exact MI stays finite)",
        message="eq. 25 is the sigma -> 0 limit of the exact MI for c < 1; the noise "
                f"strength of Fig. 3 ({SIGMA}) gives 0.01-bit accuracy only up to "
                f"c = {c_valid[SIGMA]:.2f}.",
        values={"max_err_c_le_0.9": {str(k): v for k, v in max_err.items()},
                "c_valid_0.01bit": {str(k): v for k, v in c_valid.items()},
                "sigma2_rate": rate},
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
    holds = (res[0.02]["max_err_c_ge_1.5"] < 2e-3
             and res[SIGMA]["max_err_c_ge_1.5"] < 2e-2
             and 0.99 < res[0.02]["extra_bit_range"][0] and res[0.02]["extra_bit_range"][1] < 1.01)
    return Outcome(
        Status.APPROXIMATION if holds else Status.FAILED,
        claim="above the BP: I = 1 - 1/2 log2(1 - L^2), one extra bit for the branch",
        observed="; ".join(
            f"sigma={s}: max|exact - eq26| = {_fmt(r['max_err_c_ge_1.5'])} bit for c in "
            f"[1.5, 3] ({_fmt(r['max_err'])} from c = 1.2), exact - (-1/2 log2(1-L^2)) in "
            f"[{r['extra_bit_range'][0]:.4f}, {r['extra_bit_range'][1]:.4f}]"
            for s, r in res.items())
        + f"; the extra bit is there with mode-switching times 10^{log10_tau['c=2,sigma=0.02']:.0f}"
          f" (c=2, sigma=0.02) and 10^{log10_tau[f'c=3,sigma={SIGMA}']:.0f} steps "
          f"(c=3, sigma={SIGMA})",
        tolerance="approximation: two equal-weight Gaussians, error -> 0 as sigma -> 0 "
                  f"and as c grows; 2e-3 bit (sigma=0.02), 2e-2 bit (sigma={SIGMA}) for c >= 1.5",
        message="The stationary density (symmetric) carries the extra bit however rarely the "
                "modes switch; a finite run that never switches does not (Fig. 3's drop).",
        values={"by_sigma": {str(k): v for k, v in res.items()}, "log10_mixing_time": log10_tau},
    )


def _figure(ctx, curves):
    plt = pyplot()
    path, rel = ctx.figure_path("numerics_exact_mi.png")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, (s, cur) in zip(axes, curves.items(), strict=True):
        c = cur["c"]
        ax.plot(c, cur["exact"], "k-", lw=2, label="exact (transfer operator)")
        below, above = c < 1, c > 1
        ax.plot(c[below], _eq25(c[below]), "b--", label="eq. 25")
        ax.plot(c[above], _eq26(c[above]), "r--", label="eq. 26")
        ax.plot(c, cur["meanfield"], "g:", lw=2, label="eq. 28 (mean field)")
        if "binned" in cur:
            ax.plot(c, cur["binned"], "m-.", label=f"{N_BINS} bins, infinite run")
        ax.set_title(f"sigma = {s}")
        ax.set_xlabel("c")
        ax.set_ylim(0, 5)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("I(X_{t+1}; X_t) [bit]")
    savefig(fig, path)
    return rel


MF_SIGMAS = (0.02, SIGMA, 0.1, 0.2)


def _round(x, digits=4):
    return None if x is None else round(x, digits)

MF_TOL = 0.1  # bit: the tolerance of "approximately"


def _meanfield(ctx):
    from predinfo_theory import effective_gain, mi_meanfield

    key = (ctx.seed, ctx.full, str(ctx.out_dir))
    if key in _MF_MEMO:
        return _MF_MEMO[key]
    cs = np.linspace(0.5, 1.5, 101)
    stats, curves = {}, {}
    for s in MF_SIGMAS:
        ex, mf = _exact(cs, s), np.asarray(mi_meanfield(cs, s))
        err = mf - ex
        stats[s] = {"max_err": float(np.max(np.abs(err))),
                    "max_err_c_le_0.9": float(np.max(np.abs(err[cs <= 0.9]))),
                    "err_at_c1": float(err[np.argmin(np.abs(cs - 1.0))]),
                    "err_at_c1.05": float(err[np.argmin(np.abs(cs - 1.05))]),
                    "err_at_c1.1": float(err[np.argmin(np.abs(cs - 1.1))]),
                    "c_within_0.1bit": _round(largest_below(cs, err, MF_TOL))}
        curves[s] = {"c": cs, "exact": ex, "meanfield": mf}
    probe = [(c, s) for s in MF_SIGMAS for c in (0.6, 0.9, 1.0, 1.1, 1.3)]
    route = max(abs(float(effective_gain(c, s)) - _c_eff_quadrature(c, s)) for c, s in probe)
    _MF_MEMO.clear()
    _MF_MEMO[key] = stats, curves, cs, route
    return _MF_MEMO[key]


_MF_MEMO: dict = {}


@check("eq28.meanfield_error", paper_ref="Eqs. (27)-(28), Sec. 3.3", kind="equation",
       cost="fast", title="mean-field MI -1/2 log2(1 - c_eff^2) vs the exact MI")
def eq28_meanfield_error(ctx):
    from predinfo_theory.transfer import binned_quantities

    stats, curves, cs, route = _meanfield(ctx)
    curves = {s: dict(curves[s]) for s in (0.02, SIGMA)}
    curves[SIGMA]["binned"] = np.array([binned_quantities(c, SIGMA).mi for c in cs])
    rel = _figure(ctx, curves)
    routes_agree = route < 1e-6
    below = all(stats[s]["max_err_c_le_0.9"] < MF_TOL for s in (0.02, SIGMA, 0.1))
    status = _judged(below, consistent=routes_agree, met=Status.APPROXIMATION)
    c_ok = {s: v["c_within_0.1bit"] for s, v in stats.items()}
    return Outcome(
        status,
        claim="I ~ -1/2 log2(1 - c_eff^2), c_eff = c <gamma(cx)> made self-consistent with "
              "the density of eq. (13) at c_eff",
        observed="; ".join(
            f"sigma={s}: |err| <= {_fmt(v['max_err_c_le_0.9'])} bit for c <= 0.9, "
            f"err(c=1) = {v['err_at_c1']:+.3f}, err(c=1.1) = {v['err_at_c1.1']:+.3f}, "
            f"within {MF_TOL} bit up to c = {v['c_within_0.1bit']}, max |err| on [0.5, 1.5] "
            f"= {_fmt(v['max_err'])} bit" for s, v in stats.items())
        + f"; c_eff of meanfield vs Gauss-Hermite quadrature of eqs 27/13: max |dc| = "
          f"{route:.1e} ({'agree' if routes_agree else 'DISAGREE'})",
        tolerance=f"approximation: within {MF_TOL} bit for c <= 0.9 at sigma <= 0.1; the "
                  "library's c_eff against an independent quadrature of the self-consistency "
                  "to 1e-6 (else failed)",
        message=(f"Valid to {MF_TOL} bit up to c = "
                 + ", ".join(f"{c_ok[s]} (sigma={s})" for s in MF_SIGMAS)
                 + "; the paper's range 'even for c >~ 1' is judged in eq28.validity."),
        artefacts=(rel,),
        values={"by_sigma": {str(k): v for k, v in stats.items()}, "route_max_dc": route},
    )


@check("eq28.validity", paper_ref="Sec. 3.3, after Eq. (28)", kind="claim", cost="fast",
       title="the stated range of the mean field: 'valid approximately even for c >~ 1'")
def eq28_validity(ctx):
    stats, curves, cs, _ = _meanfield(ctx)
    v = stats[SIGMA]
    errs = {1.0: v["err_at_c1"], 1.05: v["err_at_c1.05"]}
    ok = all(abs(e) <= MF_TOL for e in errs.values())
    ex, mf = curves[SIGMA]["exact"], curves[SIGMA]["meanfield"]
    at = {c: int(np.argmin(np.abs(cs - c))) for c in (1.0, 1.05, 1.1)}  # relative errors
    rel = {c: float((mf - ex)[k] / ex[k]) for c, k in at.items()}
    mf_monotone = bool(np.all(np.diff(mf) > 0))
    others = "; ".join(f"sigma={s}: err(c=1) = {w['err_at_c1']:+.3f}, err(1.05) = "
                       f"{w['err_at_c1.05']:+.3f}" for s, w in stats.items() if s != SIGMA)
    return Outcome(
        _judged(ok),
        claim="the mean-field MI (28) is valid approximately even for c >~ 1",
        observed=(f"sigma = {SIGMA} (the paper's): mean field - exact MI = {errs[1.0]:+.3f} "
                  f"bit at c = 1 and {errs[1.05]:+.3f} bit at c = 1.05 "
                  f"({'within' if ok else 'OUTSIDE'} {MF_TOL} bit); relative errors "
                  + ", ".join(f"{100 * r:+.0f} % at c = {c:g}" for c, r in rel.items())
                  + "; the mean-field MI "
                  + ("rises monotonically on" if mf_monotone else "is not monotone on")
                  + f" [{cs[0]:g}, {cs[-1]:g}]"
                  + (" (no maximum)" if mf_monotone else "")
                  + f"; it holds to {MF_TOL} bit only up to c = {v['c_within_0.1bit']}. "
                  f"Other noise: {others}"),
        tolerance=f"|error| <= {MF_TOL} bit (the approximation row's tolerance) at c = 1 and "
                  f"1.05 for sigma = {SIGMA}",
        message="0.1 bit absolute is stricter than the paper's 'crude approximation' (Sec. "
                "3.3); under any reading the mean-field curve has no maximum where the exact "
                "MI has one.",
        values={"err_sigma0.06": {str(k): e for k, e in errs.items()}, "meanfield_monotone":
                mf_monotone, "rel_err_sigma0.06": {str(k): e for k, e in rel.items()},
                "c_within_0.1bit": {str(s): w["c_within_0.1bit"] for s, w in stats.items()}})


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
    windows = [res[s]["delta_window"] for s in (0.02, 0.01, 0.005)]
    shrinking = all(w is not None for w in windows) and \
        windows[0][0] > windows[1][0] > windows[2][0]
    status = Status.APPROXIMATION if shrinking else Status.FAILED

    def win(w):
        if w is None:
            return "nowhere"
        kind = " (a mere crossing)" if w[1] / w[0] < 2 else ""
        return f"delta in [{w[0]:.3g}, {w[1]:.3g}]{kind}"

    w06 = res[SIGMA]["delta_window"]

    return Outcome(
        status,
        claim="c = 1 + delta, 0 < delta << 1: L = 1 - 2 delta, I = -ln(delta)/(2 ln 2) + O(delta);"
              " the expressions fail too close to the BP, depending on the noise",
        observed="; ".join(f"sigma={s}: |exact - eq33| < 0.15 bit for {win(r['delta_window'])}"
                           f", at delta=1e-3 exact - eq33 = {r['err_at_delta_1e-3']:+.2f} bit"
                           for s, r in res.items())
        + f"; the O(delta) term alone (eq. 26 with exact L minus eq. 33) is "
          f"{intrinsic[np.argmin(np.abs(deltas - 0.05))]:+.3f} bit at delta = 0.05 and "
          f"{intrinsic[-1]:+.3f} at delta = 0.5",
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
    holds = all(r["c_from_1e-3bit"] is not None and r["c_from_1e-3bit"] <= 2.5
                for r in res.values())
    return Outcome(
        Status.APPROXIMATION if holds else Status.FAILED,
        claim="for large c: g'(z) ~ 4 e^{-2|z|}, z* ~ c, L = 4 c e^{-2c}, "
              "I ~ 1 + 8 c^2 e^{-4c} / ln 2",
        observed="; ".join(
            f"sigma={s}: |exact - law| < 1e-3 bit for c >= {r['c_from_1e-3bit']}, "
            f"(I-1)/(law-1) = {r['excess_ratio_c1.5']:.2f} at c=1.5 and "
            f"{r['excess_ratio_c4']:.3f} at c=4" for s, r in res.items()),
        tolerance="approximation: 1e-3 bit absolute; the excess over 1 bit is right to "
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
    dist = abs(m.c - C_MI)
    # library consistency: the exact-MI curve on a fine grid peaks where mi_maximum says
    fine = np.linspace(m.c - 0.02, m.c + 0.02, 21)
    c_grid = argmax_refined(fine, _exact(fine, s))
    consistent = abs(c_grid - m.c) < 2e-3
    status = _judged(dist <= 0.03, consistent=consistent)
    return Outcome(
        status,
        claim=f"sharp MI maximum at c ~ {C_MI} (robot experiment, sigma = {SIGMA}, "
              f"{N_STEPS_TEXT} steps); "
              "the model curve drops at c ~ 1.2 because a finite run no longer switches modes",
        observed=f"model (exact, stationary): maximum I* = {m.mi:.4f} bit at c* = {m.c:.4f} "
                 f"(|c* - {C_MI}| = {dist:.3f}); {N_BINS}-bin infinite-run MI peaks at "
                 f"c = {cb:.3f} "
                 f"({binned.max():.3f} bit); density bimodal from c = {onset:.4f}; relaxation "
                 f"time 1/(1 - lambda_2) at c = 1.2: {tau12:.3g} steps (mean residence "
                 f"{2 * tau12:.3g}) vs run length {run}; a {N_STEPS_TEXT}-step run sees one "
                 "switch "
                 f"on average at c = {c_run:.3f}; parabola through the exact MI on a "
                 f"0.002-grid: c = {c_grid:.4f} ({'consistent' if consistent else 'INCONSISTENT'}"
                 f" with mi_maximum)",
        tolerance=f"reproduced if the model's maximum is within 0.03 of the robot's {C_MI} "
                  "(c* to 1e-6 by bounded Brent); failed if the grid argmax of the exact MI "
                  "differs from c* by 2e-3 or more",
        message=(f"The claim {C_MI} is about the robot; the model's exact maximum lies "
                 f"{m.c - C_MI:+.3f} from it, {m.c - onset:+.3f} from the (noise-shifted) "
                 f"bimodal onset. One mode switch per run at c = {c_run:.3f}: beyond it a "
                 "finite run stays in one mode (the finite-run drop, judged in fig3.model)."),
        values={"c_star": m.c, "mi_star": m.mi, "bimodal_onset": onset,
                "mixing_time_c1.2": tau12, "c_binned_max": cb,
                "binned_mi_max": float(binned.max()), "c_one_switch_per_run": float(c_run)},
    )
