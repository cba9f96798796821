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

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._common import judged as _judged
from paper_checks.checks._common import largest_below, smallest_above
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
    smooth = bool(np.isfinite(i1) and abs(slopes[0] - slopes[1]) <= 0.05 * abs(slopes[1]))
    ok = rising and smooth
    return Outcome(
        _judged(ok),
        claim="the increase of I given by eq. (25) (with c = L) extends smoothly beyond c = 1",
        observed=(f"sigma = {SIGMA}: exact MI {mi[0]:.3f} bit at c = {cs[0]:g}, {i1:.3f} bit at "
                  f"c = 1 (finite, where eq. 25 diverges), {mi[-1]:.3f} bit at c = {cs[-1]:.3f}; "
                  f"{'strictly increasing' if rising else 'NOT increasing'} on [{cs[0]:g}, "
                  f"c* = {c_star:.4f}); dI/dc at c = 1 by central differences {slopes[0]:.3f} "
                  f"(h = 2e-3) and {slopes[1]:.3f} (h = 1e-3): "
                  f"{'differentiable' if smooth else 'NOT smooth'} at the BP"),
        tolerance="exact MI strictly increasing on 41 gains from 0.9 to the maximum c*, finite "
                  "at c = 1, and its two central-difference slopes at c = 1 within 5 %",
        values={"mi_c1": i1, "c_star": c_star, "slopes_c1": slopes, "rising": rising})


@check("eq26.onset", paper_ref="Sec. 3.3, after Eq. (28)", kind="claim")
def eq26_onset(ctx):
    from predinfo_theory import bimodal_onset, mi_maximum

    sig = (0.02, SIGMA, 0.1)
    onset = np.array([bimodal_onset(s) for s in sig])
    c_star = mi_maximum(SIGMA).c
    k = sig.index(SIGMA)
    above = bool(1.0 < onset[k] < c_star)
    grows = bool(np.all(np.diff(onset) > 0))
    ok = above and grows
    return Outcome(
        _judged(ok),
        claim="with noise, the bimodality is felt only somewhat above the actual bifurcation "
              "point",
        observed=("the exact stationary density turns bimodal (p''(0) = 0) at c = "
                  + ", ".join(f"{o:.5f} (sigma = {s:g})" for s, o in zip(sig, onset, strict=True))
                  + f"; at sigma = {SIGMA}: {onset[k] - 1:+.5f} above the BP, "
                  f"{'below' if onset[k] < c_star else 'NOT below'} the exact MI maximum "
                  f"c* = {c_star:.4f}; the onset {'grows' if grows else 'does NOT grow'} "
                  "with the noise"),
        tolerance=f"1 < onset < c* at sigma = {SIGMA} ('somewhat above': above the BP, below "
                  "where the MI peaks) and the onset increasing with sigma (0.02, 0.06, 0.1)",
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
    num_ok = bool(np.all(np.diff(g) < 0) and 0 < g.min() and g.max() < 1)
    ok = bool(sym_ok) and num_ok
    return Outcome(
        _judged(ok),
        claim="gamma(z) = tanh(z)/z < 1 acts as a reduction factor on c which is the smaller "
              "the larger x",
        observed=(f"sympy: d gamma/dz = (2z - sinh 2z)/(2 z^2 cosh^2 z) "
                  f"({'shown' if sym_ok else 'NOT shown'}), negative for z > 0 since sinh 2z "
                  f"> 2z; the library's <gamma> over N(0, v) for v from 1e-6 to 25: from "
                  f"{g[0]:.6f} to {g[-1]:.4f}, "
                  f"{'strictly decreasing' if num_ok else 'NOT strictly decreasing in (0, 1)'}"),
        tolerance="the derivative identity exact (sympy) and <gamma> strictly decreasing in v "
                  "inside (0, 1) on 60 variances (eq27 checks only 0 < gamma < 1)",
        values={"symbolic": bool(sym_ok), "gamma_mean_first": float(g[0]),
                "gamma_mean_last": float(g[-1])})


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
    consistent = bool(np.max(np.abs(const - lib)) < 1e-8)
    return c_max, c_rule, c_state, grid, const, consistent


@check("A.4.far_from_bp", paper_ref="App. A.4, Sec. 5", kind="claim",
       title="the stated range of rule (35): 'valid only far away from the BP'")
def a4_far_from_bp(ctx):
    c_max, c_rule, _, grid, drift, consistent = _rule_rows(ctx)
    ascent = np.sign(c_max - grid)  # sign of the exact dI/dc (one maximum at c_max)
    wrong = np.sign(drift) != ascent
    bad = grid[wrong]
    inside = bool(bad.size and np.all((bad > c_max) & (bad < c_rule)))
    near = bool(c_rule - 1.0 <= 0.25)
    ok = inside and near
    return Outcome(
        _judged(ok, consistent=consistent),
        claim="the learning rule involves approximations valid only sufficiently far away from "
              "the bifurcation point",
        observed=(f"sigma = {SIGMA}: the rule's mean drift E[1 - 2cxy] (exact stationary "
                  f"density) has the wrong sign relative to the exact dI/dc exactly between the "
                  f"MI maximum c = {c_max:.4f} and the rule's stop c = {c_rule:.4f} (width "
                  f"{c_rule - c_max:.3f}); on the grid {grid[0]:g}..{grid[-1]:g} (step 0.02) "
                  f"wrong at {bad.size} gains, {bad.min() if bad.size else float('nan'):g}.."
                  f"{bad.max() if bad.size else float('nan'):g}, right at every other"),
        tolerance="the wrong-sign set is one interval (c_max, c_rule) next to the BP (c_rule "
                  "- 1 <= 0.25) and the signs agree at every other gain of the grid; own "
                  "density route vs learning.rule_mean_drift within 1e-8 (else failed)",
        message="So the rule is valid (it climbs I) far from the BP and wrong on a band just "
                "above it: the band is the gap of sec5.bifurcation.",
        values={"c_max": c_max, "c_rule": c_rule, "wrong_gains": bad.tolist()})


@check("A.4.eps_direction", paper_ref="App. A.4, Sec. 5", kind="claim",
       title="eps influences only the magnitude, not the direction")
def a4_eps_direction(ctx):
    c_max, c_rule, c_state, _, _, consistent = _rule_rows(ctx)
    shift = c_state - c_rule
    ok = abs(shift) <= EPS_TOL
    return Outcome(
        _judged(ok, consistent=consistent),
        claim="eps > 0 may be taken constant since it influences only the magnitude but not "
              "the direction of the gradient",
        observed=(f"sigma = {SIGMA}: the mean drift of rule (35) vanishes at c = {c_rule:.4f} "
                  f"with constant eps and at c = {c_state:.4f} with eps of eq. (34) taken at "
                  f"the current state through its factor (1 - y_t^2)^2 (shift {shift:+.4f}): "
                  f"on ({min(c_rule, c_state):.4f}, {max(c_rule, c_state):.4f}) the two "
                  "drifts have opposite signs"),
        tolerance=f"|endpoint(state eps) - endpoint(constant eps)| <= {EPS_TOL} (the floor of "
                  "sec5.eps_speed's tolerance); both endpoints are exact roots (Brent, 1e-10)",
        message="Step by step eps > 0 never changes the sign of an increment, and a constant "
                "eps does not move the endpoint (sec5.eps_speed); but eps of eq. (34) varies "
                "with the state, so it reweights the increments and moves the averaged "
                "drift's root: the claim holds exactly only with eps taken at the fixed point.",
        values={"c_rule_const": c_rule, "c_rule_state": c_state, "shift": shift,
                "c_max": c_max})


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
    out, ok = {}, True
    for name, g in SIGMOIDS.items():
        mi = np.array([nystrom_entropy(lambda x, c=c, g=g: g(c * x), SIGMA,
                                       half_width=1 + 10 * SIGMA, nodes=n) - const
                       for c in cs])
        i = int(np.argmax(mi))
        c_at, top, drop = float(cs[i]), float(mi[i]), float(mi[i] - mi[-1])
        good = 0 < i < len(cs) - 1 and 1.0 < c_at <= 1.15 and drop >= 0.5
        ok &= good
        out[name] = {"c_max": c_at, "mi_max": top, "drop_to_1.5": drop, "similar": good}
    rows = "; ".join(f"{k}: MI maximum {v['mi_max']:.3f} bit at c = {v['c_max']:.2f}, "
                     f"{v['drop_to_1.5']:.2f} bit lower at c = 1.5" for k, v in out.items())
    return Outcome(
        _judged(ok),
        claim="instead of tanh any other sigmoid function may be used, giving qualitatively "
              "similar results",
        observed=f"sigma = {SIGMA}, exact stationary MI (Nystrom, {n} half-grid nodes, gains "
                 f"0.8..1.5 step 0.01): {rows}",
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
    ordered = found and bool(np.all(np.diff([1 - fail[s] for s in sig]) > 0))
    ok = found and ordered
    return Outcome(
        _judged(ok),
        claim="when approaching the bifurcation point too closely (depending on the noise) "
              "the expressions (25)-(26) fail",
        observed="eq. (25) vs the exact MI, approaching c = 1 from below: it first misses by "
                 f"more than {tol} bit at " + ", ".join(
                     f"c = {v:.4f} (sigma = {s:g})" if v is not None else
                     f"no c >= {cs[-1]:.3f} (sigma = {s:g})" for s, v in fail.items())
                 + f"; the failing distance from the BP {'grows' if ordered else 'does NOT grow'}"
                 " with the noise",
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
    found = all(v is not None and v < cs[-1] for v in c0.values())
    restricts = all(near[s] > FAR_TV for s in sig)  # near the BP it does not hold
    ordered = found and bool(np.all(np.diff([c0[s] for s in sig]) >= 0))
    ok = found and restricts and ordered
    return Outcome(
        _judged(ok, met=Status.APPROXIMATION),
        claim="sufficiently far from the bifurcation point the stationary density is "
              "approximately (p+ + p-)/2, two Gaussians at +-x* with variance sigma^2/(1-L^2) "
              "and negligible overlap",
        observed="total variation exact density vs mixture: " + "; ".join(
            f"sigma = {s:g}: {near[s]:.3f} at c = {cs[0]:g}, {tv[s][-1]:.4f} at c = {cs[-1]:g}, "
            + (f"<= {FAR_TV} for every c >= {c0[s]:g}" if c0[s] is not None else
               f"above {FAR_TV} at c = {cs[-1]:g}") for s in sig)
        + f"; the range {'starts the later the larger the noise' if ordered else 'does NOT'}"
          " (so 'sufficiently far' depends on sigma)",
        tolerance=f"for each sigma (0.02, 0.06, 0.1) a c0 < {cs[-1]:g} with total variation "
                  f"<= {FAR_TV} for every gain >= c0 (grid to 3), above {FAR_TV} at c = "
                  f"{cs[0]:g} (near the BP it fails), c0 non-decreasing in sigma",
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
    vanish = bool(e_gain[0] < 1e-3 and e_mi[0] < 1e-3)
    ok = d_max is not None and d_max >= 0.01 and vanish and worst[-1] > 1.0
    return Outcome(
        _judged(ok, met=Status.APPROXIMATION),
        claim="for c = 1 + delta with 0 < delta << 1: L = 1 - 2 delta + O(delta^2) and I = "
              "-ln(delta)/(2 ln 2) + O(delta)",
        observed=(f"relative error of 1 - L: {e_gain[0]:.1e} at delta = {deltas[0]:g}, "
                  f"{np.interp(0.01, deltas, e_gain):.3f} at 0.01, {e_gain[-1]:.2f} at "
                  f"{deltas[-1]:g}; |eq. 33 - eq. 26 (exact L)|: {e_mi[0]:.1e} bit, "
                  f"{np.interp(0.01, deltas, e_mi):.3f}, {e_mi[-1]:.2f}; both within "
                  f"({SMALL_ERR[0]:.0%}, {SMALL_ERR[1]} bit) for delta <= "
                  + (f"{d_max:.3g}" if d_max is not None else "none")
                  + " (noiseless: the lower end set by the noise is judged in eq33.exact)"),
        tolerance=f"a range delta <= d_max with d_max >= 0.01 (two decades below 1) where the "
                  f"relative error of 1 - L < {SMALL_ERR[0]:.0%} and eq. 33 within "
                  f"{SMALL_ERR[1]} bit of eq. 26 at the exact L; both errors < 1e-3 at delta = "
                  f"1e-4, and outside the tolerance at delta = {deltas[-1]:g}",
        values={"delta_max": d_max, "err_gain_end": float(e_gain[-1]),
                "err_mi_end": float(e_mi[-1])})
