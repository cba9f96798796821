"""Claims of Sec. 3.3 and App. A.4 judged on the exact numerics of the noisy tanh map.

Rows added by issue 19 (section 4): the increase of I extends smoothly beyond c = 1
(``eq25.beyond_bp``), the bimodality is felt only somewhat above the BP
(``eq26.onset``), gamma(z) = tanh(z)/z is the smaller the larger z
(``eq27.gamma_decreasing``), the rule is valid only far from the BP
(``A.4.far_from_bp``), eps influences only the magnitude, not the direction
(``A.4.eps_direction``), and the stated ranges of App. A.3: "sufficiently far from the
bifurcation point" (``A.3.far_from_bp``) and "0 < delta << 1" (``A.3.small_delta``).
Every number comes from :mod:`predinfo_theory` (transfer operator, stationary density,
mean field, learning rule, closed forms); a row here only reduces it.
May import: numpy, scipy, sympy, :mod:`predinfo_theory`, :mod:`paper_checks` and
:mod:`paper_checks.checks._common`.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import largest_below, smallest_above
from paper_checks.records import Record, failing, measured
from predinfo_theory import paper

SIGMA = paper.value("sigma")  # the paper's noise, Sec. 4.3
EPS_TOL = 0.002  # in c: the floor of sec5.eps_speed's tolerance on the learned value


def _drifts(c, sigma):
    """Mean increments per unit eps of rule (35) under the exact stationary density p_c:
    constant eps, ``E[1 - 2 c x y]``, and eps of eq. (34) taken at the current state
    through its factor (1 - y^2)^2, ``E[(1 - y^2)^2 (1 - 2 c x y)]`` (y = tanh(c x))."""
    from predinfo_theory.transfer import stationary_density

    d = stationary_density(c, sigma, refine=False)
    x, w = d.nodes, d.weights * d.values
    y = np.tanh(c * x)
    inc = 1.0 - 2.0 * c * x * y
    return float(np.sum(w * inc)), float(np.sum(w * (1 - y * y) ** 2 * inc))


def _root(f, lo, hi):
    from scipy.optimize import brentq

    return float(brentq(f, lo, hi, xtol=1e-10))


@check("eq25.beyond_bp", paper_ref="Sec. 3.3, before Eq. (27)", kind="claim")
def eq25_beyond_bp(ctx):
    from predinfo_theory import exact_mutual_information, mi_maximum

    c_star = mi_maximum(SIGMA).c
    cs = np.linspace(0.9, c_star - 0.002, 41)
    mi = np.array([exact_mutual_information(c, SIGMA) for c in cs])
    rising = bool(np.all(np.diff(mi) > 0))
    i1 = exact_mutual_information(1.0, SIGMA)
    slopes = [(exact_mutual_information(1 + h, SIGMA) - exact_mutual_information(1 - h, SIGMA))
              / (2 * h) for h in (2e-3, 1e-3)]
    R = functools.partial(Record, group=f"exact MI at sigma = {SIGMA}", unit=" bit", fmt=".3f")
    records = [
        R(f"at c = {cs[0]:g}", float(mi[0]), key="mi_c0.9"),
        R("at c = 1 (where eq. 25 diverges)", i1, key="mi_c1"),
        R(f"at c = {cs[-1]:.3f}", float(mi[-1]), key="mi_c_end"),
        R(f"smallest increment on {len(cs)} gains from {cs[0]:g} to c* = {c_star:.4f}",
          float(np.min(np.diff(mi))), ">", 0, fmt=".3g", key="min_increment"),
        Record("I(c = 1) finite", bool(np.isfinite(i1)), "true", key="finite_c1"),
        Record("dI/dc at c = 1, central difference h = 2e-3", slopes[0], fmt=".3f",
               key="slope_h2e-3"),
        Record("h = 1e-3", slopes[1], fmt=".3f", key="slope_h1e-3"),
        Record("|difference of the two slopes|", abs(slopes[0] - slopes[1]), "<=",
               0.05 * abs(slopes[1]), fmt=".2g", key="slope_difference")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the increase of I given by eq. (25) (with c = L) extends smoothly beyond c = 1",
        tolerance="exact MI strictly increasing on 41 gains from 0.9 to the maximum c*, finite "
                  "at c = 1, and its two central-difference slopes at c = 1 within 5 %",
        values={"c_star": c_star, "slopes_c1": slopes, "rising": rising})


@check("eq26.onset", paper_ref="Sec. 3.3, after Eq. (28)", kind="claim")
def eq26_onset(ctx):
    from predinfo_theory import bimodal_onset, mi_maximum

    sig = (0.02, SIGMA, 0.1)
    onset = np.array([bimodal_onset(s) for s in sig])
    c_star = mi_maximum(SIGMA).c
    k = sig.index(SIGMA)
    R = functools.partial(Record, group="the exact stationary density turns bimodal "
                          "(p''(0) = 0) at c", fmt=".5f")
    # increasing with the noise: each onset above the one of the next smaller sigma
    records = [R(f"sigma = {s:g}", float(o), *((">", float(onset[i - 1])) if i else (None, None)),
                 key=f"onset_s{s:g}") for i, (s, o) in enumerate(zip(sig, onset, strict=True))]
    R = functools.partial(Record, group=f"at sigma = {SIGMA}", fmt=".5f")
    records += [R("onset", float(onset[k]), ">", 1.0, key="onset_above_bp"),
                R("onset", float(onset[k]), "<", c_star, key="onset_below_c_star")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="with noise, the bimodality is felt only somewhat above the actual bifurcation "
              "point",
        tolerance=f"1 < onset < c* at sigma = {SIGMA} ('somewhat above': above the BP, below "
                  "where the MI peaks, the exact MI maximum c*) and the onset increasing with "
                  "sigma (0.02, 0.06, 0.1)",
        values={"sigma": list(sig), "onset": onset.tolist(), "c_star": c_star})


@check("eq27.gamma_decreasing", paper_ref="Sec. 3.3, Eq. (27)", kind="claim")
def eq27_gamma_decreasing(ctx):
    import sympy as sp

    from predinfo_theory.meanfield import gamma_mean

    z = sp.symbols("z", positive=True)
    dg = sp.diff(sp.tanh(z) / z, z)
    # d/dz tanh(z)/z = (2z - sinh(2z)) / (2 z^2 cosh(z)^2) < 0 for z > 0 (sinh(2z) > 2z)
    sym_ok = sp.simplify(dg - (2 * z - sp.sinh(2 * z)) / (2 * z**2 * sp.cosh(z) ** 2)) == 0
    # the library's gamma through gamma_mean at vanishing spread: <gamma> of N(0, v)
    # decreases with the variance v exactly when gamma decreases in |z|
    v = np.geomspace(1e-6, 25.0, 60)
    g = np.array([gamma_mean(x) for x in v])
    records = [
        Record("sympy: d gamma/dz = (2z - sinh 2z)/(2 z^2 cosh^2 z), negative for z > 0 since "
               "sinh 2z > 2z", bool(sym_ok), "true", key="symbolic"),
        Record("the library's <gamma> over N(0, v), v = 1e-6", float(g[0]), fmt=".9g",
               key="gamma_mean_first"),
        Record("v = 25", float(g[-1]), fmt=".4f", key="gamma_mean_last"),
        Record(f"largest step of <gamma> over {len(v)} variances", float(np.max(np.diff(g))),
               "<", 0, fmt=".3g", key="max_step"),
        Record("smallest <gamma>", float(g.min()), ">", 0, key="gamma_min"),
        Record("largest <gamma>", float(g.max()), "<", 1, fmt=".9g", key="gamma_max")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="gamma(z) = tanh(z)/z < 1 acts as a reduction factor on c which is the smaller "
              "the larger x",
        tolerance="the derivative identity exact (sympy) and <gamma> strictly decreasing in v "
                  "inside (0, 1) on 60 variances (eq27 checks only 0 < gamma < 1)")


def _rule_rows(ctx):
    """The exact MI maximum, the roots of both mean drifts, and the drifts on a grid."""
    from predinfo_theory import mi_maximum
    from predinfo_theory.learning import rule_adiabatic_point, rule_mean_drift

    c_max = mi_maximum(SIGMA).c
    c_rule = rule_adiabatic_point(SIGMA)
    c_state = _root(lambda c: _drifts(c, SIGMA)[1], 1.05, 1.6)
    grid = np.round(np.arange(0.8, 1.601, 0.02), 4)
    const = np.array([_drifts(c, SIGMA)[0] for c in grid])
    lib = np.array([rule_mean_drift(c, SIGMA) for c in grid])
    route = float(np.max(np.abs(const - lib)))
    return c_max, c_rule, c_state, grid, const, route


def _route(dev):
    """The consistency record: own density route vs learning.rule_mean_drift."""
    return Record("own density route vs learning.rule_mean_drift, max |drift difference|",
                  dev, "<", 1e-8, fmt=".1e", key="route_max_drift_difference")


@check("A.4.far_from_bp", paper_ref="App. A.4, Sec. 5", kind="claim",
       title="the stated range of rule (35): 'valid only far away from the BP'")
def a4_far_from_bp(ctx):
    c_max, c_rule, _, grid, drift, route = _rule_rows(ctx)
    ascent = np.sign(c_max - grid)  # sign of the exact dI/dc (one maximum at c_max)
    wrong = np.sign(drift) != ascent
    bad = grid[wrong]
    lo, hi = (float(bad.min()), float(bad.max())) if bad.size else (np.nan, np.nan)
    records = [
        Record("the MI maximum c_max", c_max, fmt=".4f", key="c_max"),
        Record("the rule's stop c_rule", c_rule, fmt=".4f", key="c_rule"),
        Record("width", c_rule - c_max, fmt=".3f", key="band_width"),
        Record(f"gains of the grid {grid[0]:g}..{grid[-1]:g} (step 0.02) with the wrong sign",
               int(bad.size), ">", 0, key="n_wrong"),
        Record("lowest", lo, ">", c_max, fmt=".4g", key="wrong_lowest"),
        Record("highest", hi, "<", c_rule, fmt=".4g", key="wrong_highest"),
        Record("c_rule - 1", c_rule - 1.0, "<=", 0.25, fmt=".3f", key="c_rule_minus_1")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=[_route(route)],
        claim="the learning rule involves approximations valid only sufficiently far away from "
              "the bifurcation point",
        preface=(f"sigma = {SIGMA}: the rule's mean drift E[1 - 2cxy] (exact stationary "
                 "density) against the sign of the exact dI/dc"),
        tolerance="the wrong-sign set is one interval (c_max, c_rule) next to the BP (c_rule "
                  "- 1 <= 0.25) and the signs agree at every other gain of the grid; own "
                  "density route vs learning.rule_mean_drift within 1e-8 (else failed)",
        message="So the rule is valid (it climbs I) far from the BP and wrong on a band just "
                "above it: the band is the gap of sec5.bifurcation.",
        values={"wrong_gains": bad.tolist()})


@check("A.4.eps_direction", paper_ref="App. A.4, Sec. 5", kind="claim",
       title="eps influences only the magnitude, not the direction")
def a4_eps_direction(ctx):
    c_max, c_rule, c_state, _, _, route = _rule_rows(ctx)
    shift = c_state - c_rule
    R = functools.partial(Record, group="the mean drift of rule (35) vanishes at c", fmt=".4f")
    records = [
        R("with constant eps", c_rule, key="c_rule_const"),
        R("with eps of eq. (34) taken at the current state through its factor (1 - y_t^2)^2",
          c_state, key="c_rule_state"),
        Record("shift", shift, "in", (-EPS_TOL, EPS_TOL), fmt="+.4f", key="shift"),
        Record("the MI maximum", c_max, fmt=".4f", key="c_max")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=[_route(route)],
        claim="eps > 0 may be taken constant since it influences only the magnitude but not "
              "the direction of the gradient",
        preface=(f"sigma = {SIGMA}; on ({min(c_rule, c_state):.4f}, "
                 f"{max(c_rule, c_state):.4f}) the two drifts have opposite signs"),
        tolerance=f"|endpoint(state eps) - endpoint(constant eps)| <= {EPS_TOL} (the floor of "
                  "sec5.eps_speed's tolerance); both endpoints are exact roots (Brent, 1e-10)",
        message="Step by step eps > 0 never changes the sign of an increment, and a constant "
                "eps does not move the endpoint (sec5.eps_speed); but eps of eq. (34) varies "
                "with the state, so it reweights the increments and moves the averaged "
                "drift's root: the claim holds exactly only with eps taken at the fixed point.")


#: odd sigmoids with range (-1, 1) and slope 1 at 0 (so the BP stays at c = 1); the
#: logistic scaled this way, 2 / (1 + exp(-2z)) - 1, is tanh itself, so it is not listed
SIGMOIDS = {
    "tanh": np.tanh,
    "arctan": lambda z: (2 / np.pi) * np.arctan(np.pi * z / 2),
    "algebraic": lambda z: z / np.sqrt(1 + z * z),
}


@check("eq2.sigmoids", paper_ref="Sec. 2.1, Eq. (2)", kind="claim",
       title="any other sigmoid gives qualitatively similar results")
def sec21_sigmoids(ctx):
    from predinfo_theory.transfer import auto_nodes, nystrom_entropy

    cs = np.round(np.arange(0.8, 1.5001, 0.01), 4)
    const = 0.5 * np.log2(2 * np.pi * np.e * SIGMA * SIGMA)
    n = auto_nodes(2.0, SIGMA)
    out, records = {}, []
    for name, g in SIGMOIDS.items():
        mi = np.array([nystrom_entropy(lambda x, c=c, g=g: g(c * x), SIGMA,
                                       half_width=1 + 10 * SIGMA, nodes=n) - const
                       for c in cs])
        i = int(np.argmax(mi))
        c_at, top, drop = float(cs[i]), float(mi[i]), float(mi[i] - mi[-1])
        R = functools.partial(Record, group=name, fmt=".2f")
        rec = [R("MI maximum", top, unit=" bit", fmt=".3f", key=f"{name}_mi_max"),
               R("interior", 0 < i < len(cs) - 1, "true", key=f"{name}_interior"),
               R("at c", c_at, ">", 1.0, key=f"{name}_c_max"),
               R("at c", c_at, "<=", 1.15, key=f"{name}_c_max_le"),
               R("lower at c = 1.5 by", drop, ">=", 0.5, unit=" bit", key=f"{name}_drop")]
        records += rec
        out[name] = {"c_max": c_at, "mi_max": top, "drop_to_1.5": drop,
                     "similar": not failing(rec)}
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="instead of tanh any other sigmoid function may be used, giving qualitatively "
              "similar results",
        preface=f"sigma = {SIGMA}, exact stationary MI (Nystrom, {n} half-grid nodes, gains "
                f"0.8..1.5 step 0.01)",
        tolerance="for every sigmoid an interior MI maximum at 1 < c <= 1.15 (just above the "
                  "BP, as for tanh) and a drop of >= 0.5 bit from it to c = 1.5",
        message="Sigmoids scaled to range (-1, 1) and slope 1 at 0; the logistic so scaled is "
                "tanh. Judged on the MI curve only: the bimodal onset and the rule's "
                "endpoint for other sigmoids are not computed here.",
        values=out)


@check("eq25.near_bp", paper_ref="Sec. 3.3, after Eq. (26)", kind="claim",
       title="the stated range: 'approaching the BP too closely (depending on the noise) the "
             "expressions fail'")
def eq25_near_bp(ctx):
    from predinfo_theory import exact_mutual_information
    from predinfo_theory.closed_form import mi_gaussian

    tol = 0.1  # bit, the tolerance of the approximation rows (eq28.validity)
    cs = 1 - np.geomspace(0.3, 1e-3, 40)  # approaching the BP from below
    sig = (0.02, SIGMA, 0.1)
    fail = {}
    for s in sig:
        err = np.abs(np.asarray(mi_gaussian(cs)) - [exact_mutual_information(c, s) for c in cs])
        bad = np.flatnonzero(err > tol)
        fail[s] = float(cs[bad[0]]) if bad.size else None
    found = all(v is not None for v in fail.values())
    records = [Record(f"for each sigma a gain where eq. (25) misses by more than {tol} bit",
                      found, "true", key="found")]
    for i, s in enumerate(sig):  # the distance 1 - c growing with the noise
        prev = 1 - fail[sig[i - 1]] if i and fail[sig[i - 1]] is not None else math.nan
        R = functools.partial(Record, group=f"sigma = {s:g}", fmt=".4f")
        records += [
            R("first such c", math.nan if fail[s] is None else fail[s], key=f"c_fail_s{s:g}"),
            R("distance 1 - c", math.nan if fail[s] is None else 1 - fail[s],
              *((">", prev) if i else (None, None)), key=f"distance_s{s:g}")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="when approaching the bifurcation point too closely (depending on the noise) "
              "the expressions (25)-(26) fail",
        preface=f"eq. (25) vs the exact MI, approaching c = 1 from below (to c = {cs[-1]:.3f})",
        tolerance=f"for each sigma a gain below 1 where |eq. 25 - exact| > {tol} bit, and the "
                  "distance 1 - c of the first such gain increasing with sigma (0.02, 0.06, 0.1)",
        values={"sigma": list(sig), "c_fail": [fail[s] for s in sig]})


FAR_TV = 0.05  # total variation between the exact density and the two-Gaussian mixture


def _mixture_tv(c, sigma):
    """Total variation 1/2 int |p_c - (p+ + p-)/2| between the exact stationary density and
    the mixture of A.3 (two Gaussians at +-x*, variance sigma^2 / (1 - L^2))."""
    from predinfo_theory import linear_gain, stable_fixed_point
    from predinfo_theory.transfer import stationary_density

    d = stationary_density(c, sigma, refine=False)
    x = d.nodes
    xs, L = float(stable_fixed_point(c)), float(linear_gain(c))
    sd = sigma / np.sqrt(1.0 - L * L)
    mix = sum(np.exp(-(x - m) ** 2 / (2 * sd * sd)) for m in (xs, -xs)) / (
        2 * np.sqrt(2 * np.pi) * sd)
    return 0.5 * float(np.sum(d.weights * np.abs(d.values - mix)))


@check("A.3.far_from_bp", kind="claim",
       title="the stated range: 'sufficiently far from the bifurcation point' the density is "
             "two Gaussians of negligible overlap")
def a3_far_from_bp(ctx):
    cs = np.round(np.r_[np.arange(1.02, 1.5, 0.02), np.arange(1.5, 3.01, 0.1)], 4)
    sig = (0.02, SIGMA, 0.1)
    tv = {s: np.array([_mixture_tv(c, s) for c in cs]) for s in sig}
    c0 = {s: smallest_above(cs, tv[s], FAR_TV) for s in sig}
    near = {s: float(tv[s][0]) for s in sig}
    records = []
    for i, s in enumerate(sig):  # c0 found, near the BP it fails, c0 non-decreasing in sigma
        c = math.nan if c0[s] is None else c0[s]
        prev = math.nan if i and c0[sig[i - 1]] is None else (c0[sig[i - 1]] if i else None)
        R = functools.partial(Record, group=f"sigma = {s:g}", fmt=".3f")
        records += [
            R(f"TV at c = {cs[0]:g}", near[s], ">", FAR_TV, key=f"tv_near_bp_s{s:g}"),
            R(f"TV at c = {cs[-1]:g}", float(tv[s][-1]), fmt=".4f", key=f"tv_far_s{s:g}"),
            R(f"c0 (TV <= {FAR_TV} for every c >= c0)", c, "<", float(cs[-1]), fmt="g",
              key=f"c0_s{s:g}"),
            *([R(f"c0, not below sigma = {sig[i - 1]:g}'s", c, ">=", prev, fmt="g",
                 key=f"c0_order_s{s:g}")] if i else [])]
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.NOT_REPRODUCED,
        claim="sufficiently far from the bifurcation point the stationary density is "
              "approximately (p+ + p-)/2, two Gaussians at +-x* with variance sigma^2/(1-L^2) "
              "and negligible overlap",
        preface="total variation (TV) exact density vs mixture",
        tolerance=f"for each sigma (0.02, 0.06, 0.1) a c0 < {cs[-1]:g} with total variation "
                  f"<= {FAR_TV} for every gain >= c0 (grid to 3), above {FAR_TV} at c = "
                  f"{cs[0]:g} (near the BP it fails), c0 non-decreasing in sigma (so "
                  "'sufficiently far' depends on sigma)",
        values={"sigma": list(sig), "c0": [c0[s] for s in sig],
                "tv_near_bp": [near[s] for s in sig]})


SMALL_ERR = (0.1, 0.1)  # relative error of 1 - L, error of eq. (33) in bit


@check("A.3.small_delta", paper_ref="App. A.3, Eq. (33)", kind="claim",
       title="the stated range '0 < delta << 1' of L = 1 - 2 delta and eq. (33)")
def a3_small_delta(ctx):
    from predinfo_theory import linear_gain
    from predinfo_theory.closed_form import numeric

    deltas = np.geomspace(1e-4, 0.5, 60)
    L = np.asarray(linear_gain(1 + deltas), float)
    e_gain = np.abs(numeric("eq33_gain")(deltas) - L) / (1 - L)  # error of 1 - L, relative
    e_mi = np.abs(numeric("eq33")(deltas) - numeric("eq26")(L))  # bit, against eq. 26
    worst = np.maximum(e_gain / SMALL_ERR[0], e_mi / SMALL_ERR[1])
    d_max = largest_below(deltas, worst, 1.0)
    R = functools.partial(Record, group="relative error of 1 - L", fmt=".3f")
    records = [
        R(f"at delta = {deltas[0]:g}", float(e_gain[0]), "<", 1e-3, fmt=".1e",
          key="err_gain_start"),
        R("at 0.01", float(np.interp(0.01, deltas, e_gain)), key="err_gain_0.01"),
        R(f"at {deltas[-1]:g}", float(e_gain[-1]), fmt=".2f", key="err_gain_end")]
    R = functools.partial(Record, group="|eq. 33 - eq. 26 (exact L)|", fmt=".3f", unit=" bit")
    records += [
        R(f"at delta = {deltas[0]:g}", float(e_mi[0]), "<", 1e-3, fmt=".1e",
          key="err_mi_start"),
        R("at 0.01", float(np.interp(0.01, deltas, e_mi)), key="err_mi_0.01"),
        R(f"at {deltas[-1]:g}", float(e_mi[-1]), fmt=".2f", key="err_mi_end"),
        Record(f"largest d_max with both within ({SMALL_ERR[0]:.0%}, {SMALL_ERR[1]} bit) for "
               "every delta <= d_max", math.nan if d_max is None else d_max, ">=", 0.01,
               fmt=".3g", key="delta_max"),
        Record(f"the larger error / its tolerance at delta = {deltas[-1]:g}", float(worst[-1]),
               ">", 1.0, fmt=".2f", key="worst_end")]
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.NOT_REPRODUCED,
        claim="for c = 1 + delta with 0 < delta << 1: L = 1 - 2 delta + O(delta^2) and I = "
              "-ln(delta)/(2 ln 2) + O(delta)",
        preface="noiseless (the lower end set by the noise is judged in eq33.exact)",
        tolerance=f"a range delta <= d_max with d_max >= 0.01 (two decades below 1) where the "
                  f"relative error of 1 - L < {SMALL_ERR[0]:.0%} and eq. 33 within "
                  f"{SMALL_ERR[1]} bit of eq. 26 at the exact L; both errors < 1e-3 at delta = "
                  f"1e-4, and outside the tolerance at delta = {deltas[-1]:g}",
        values={"delta_max": d_max})
