"""Simulation routes for the linear channel and the noisy tanh map, eqs (13)-(17), A.1, Sec. 4.2.

Every number comes from :mod:`predinfo_theory.simulate` (vectorised chains, own streams)
measured by the estimators of :mod:`predinfo_theory.information` and compared with closed
forms or the exact numerics of :mod:`predinfo_theory.transfer`; tolerances are multiples
of the sampling sd, stated with each row.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._common import argmax_refined
from paper_checks.checks._common import judged as _judged
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
N_STEPS = paper.value("n_steps")  # runs of Figs. 3-4
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2

LN2 = math.log(2)


def _agree(ok: bool) -> str:
    return "agree" if ok else "do NOT agree"


def _var_rel_sd(c, n):
    """sd of s^2 / var for a Gaussian AR(1): sqrt(2 (1 + c^2) / ((1 - c^2) n)) (Bartlett)."""
    return math.sqrt(2 * (1 + c * c) / ((1 - c * c) * n))


def _gauss_mi_sd(c, n):
    """sd of the Gaussian-estimator MI -1/2 log2(1 - r^2) of an AR(1), delta method.

    Var(r_1) = (1 - c^2)/n (Bartlett) and dI/dr = r / ((1 - r^2) ln 2).
    """
    return abs(c) / (LN2 * math.sqrt((1 - c * c) * n))


def _corr(a, b):
    a = a - a.mean()
    b = b - b.mean()
    return float((a * b).sum() / math.sqrt((a * a).sum() * (b * b).sum()))


def _lag1(x):
    xc = x - x.mean()
    return float((xc[:-1] * xc[1:]).sum() / (xc * xc).sum())


# ----------------------------------------------------------------------------- eq. 13


@check("eq13.simulation", paper_ref="Eqs. (13)-(15), Sec. 3.1", kind="equation")
def eq13_simulation(ctx):
    from scipy.stats import kstest

    from predinfo_theory.simulate import simulate_linear, simulate_map
    from predinfo_theory.transfer import stationary_density

    cs = (0.3, 0.6, 0.9)
    sigma, n, k = 0.1, (500_000 if ctx.full else 50_000), 8
    s = ctx.seeds("eq13.simulation", 3)
    x = simulate_linear(cs, sigma, n, n_chains=k, rng=s[0])  # (n, 3, k)
    rows, ok = [], True
    vals = {"c": list(cs), "n_samples": n * k}
    for j, c in enumerate(cs):
        xj = x[:, j, :]
        big_n = xj.size
        v_th = sigma**2 / (1 - c * c)
        e_var = float(xj.var() / v_th - 1)
        t_var = 5 * _var_rel_sd(c, big_n)
        r1 = float(np.mean([_lag1(xj[:, i]) for i in range(k)]))
        t_r1 = 5 * math.sqrt((1 - c * c) / big_n)
        resid = (xj[1:] - c * xj[:-1]).ravel()  # eq 14: x_{t+1} | x_t ~ N(c x_t, sigma^2)
        past = xj[:-1].ravel()
        e_sd = float(resid.std() / sigma - 1)
        t_sd = 5 / math.sqrt(2 * resid.size)
        cr1, cr2 = _corr(resid, past), _corr(resid, past**2)
        t_cr = 5 / math.sqrt(resid.size)  # r_t is i.i.d. and independent of x_t
        thin = max(1, math.ceil(math.log(0.01) / math.log(c)))  # c^thin < 0.01
        p_marg = float(kstest(xj[::thin].ravel() / math.sqrt(v_th), "norm").pvalue)
        p_res = float(kstest(resid / sigma, "norm").pvalue)
        good = (abs(e_var) < t_var and abs(r1 - c) < t_r1 and abs(e_sd) < t_sd
                and abs(cr1) < t_cr and abs(cr2) < t_cr and p_marg > 1e-3 and p_res > 1e-3)
        ok &= good
        rows.append(f"c={c}: var/theory-1 = {e_var:+.4f} (tol {t_var:.4f}), lag-1 corr "
                    f"{r1:.4f} (tol {t_r1:.4f}), residual sd/sigma-1 = {e_sd:+.4f}, "
                    f"corr(resid, x, x^2) = {cr1:+.4f}, {cr2:+.4f} (tol {t_cr:.4f}), KS p "
                    f"marginal {p_marg:.2g}, transition {p_res:.2g}")
        vals[f"lin_var_rel_err_c{c}"] = e_var
        vals[f"lin_lag1_c{c}"] = r1
    # the tanh map at the paper's sigma and a small one: deviation from the linearisation
    tanh_rows, n_t, k_t = [], (200_000 if ctx.full else 40_000), 8
    nonlin = {}
    for m, sg in enumerate((0.01, SIGMA)):
        y = simulate_map(cs, sg, n_t, n_chains=k_t, burn_in=300, rng=s[1 + m])
        for j, c in enumerate(cs):
            var_sim = float(y[:, j].var())
            d = stationary_density(c, sg)
            var_exact = float(np.sum(d.weights * d.values * d.nodes**2))
            var_lin = sg**2 / (1 - c * c)
            e_exact = var_sim / var_exact - 1
            # AR(1) sd at gain c bounds the tanh chain (effective gain < c); x1.5 for its
            # non-Gaussian marginal (excess kurtosis enters Var(s^2))
            t_exact = 5 * 1.5 * _var_rel_sd(c, n_t * k_t)
            ok &= abs(e_exact) < t_exact
            nonlin[(sg, c)] = var_exact / var_lin - 1
            tanh_rows.append(f"sigma={sg}, c={c}: sim/exact-1 = {e_exact:+.4f} (tol "
                             f"{t_exact:.4f}); exact/linearised-1 = {var_exact / var_lin - 1:+.4f}")
            vals[f"tanh_var_nonlinearity_s{sg}_c{c}"] = var_exact / var_lin - 1
    worst = max(nonlin.items(), key=lambda kv: abs(kv[1]))
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="linear channel x' = c x + sigma xi: stationary density N(0, sigma^2/(1-c^2)) "
              "(13), transition N(c x, sigma^2) (14), hence the Gaussian joint density (15)",
        observed="; ".join(rows) + ". tanh map vs linearisation: " + "; ".join(tanh_rows),
        tolerance="5 sampling sd (Bartlett AR(1) formulas; 1.5x for the tanh map); KS p > 1e-3 "
                  "on thinned (c^k < 0.01) marginal samples and on the i.i.d. residuals",
        message=(f"Linear channel and tanh map: the measured moments and densities "
                 f"{_agree(ok)} with eqs 13-15 and the exact transfer-operator variance "
                 f"within the tolerances ({n * k} samples per c); the tanh map's deviation "
                 f"from the "
                 f"linearised sigma^2/(1-c^2) (the nonlinearity) is largest at sigma="
                 f"{worst[0][0]}, c={worst[0][1]}: {worst[1]:+.3f}."),
        values=vals)


# ----------------------------------------------------------------------------- eq. 17


@check("eq17.simulation", paper_ref="Eq. (17), Sec. 3.2", kind="equation")
def eq17_simulation(ctx):
    from predinfo_theory import mutual_information
    from predinfo_theory.information import KSG, Binned
    from predinfo_theory.simulate import simulate_linear

    cs = (0.3, 0.6, 0.9)
    n = 1_000_000 if ctx.full else 200_000
    s = ctx.seeds("eq17.simulation", len(cs))
    rows, ok, vals = [], True, {"c": list(cs), "n_steps": n}
    for j, c in enumerate(cs):
        x = simulate_linear(c, 1.0, n, rng=s[j])[:, 0]
        exact = -0.5 * math.log2(1 - c * c)
        g = mutual_information(x[:-1], x[1:], "gaussian")
        t_g = 5 * _gauss_mi_sd(c, n)
        # KSG on 2e4 pairs taken every 10th step (cost); sd ~0.01 bit at this size
        ksg = mutual_information(x[:-1:10][:20_000], x[1::10][:20_000], KSG(k=4))
        t_k = 0.04
        b = mutual_information(x[:-1], x[1:], Binned(bins=N_BINS))
        ok &= abs(g - exact) < t_g and abs(ksg - exact) < t_k
        rows.append(f"c={c}: exact {exact:.4f}; Gaussian {g:.4f} (err {g - exact:+.4f}, tol "
                    f"{t_g:.4f}); KSG {ksg:.4f} ({ksg - exact:+.4f}, tol {t_k}); {N_BINS}-bin "
                    f"{b:.4f} ({b - exact:+.4f})")
        vals[f"gaussian_err_c{c}"] = g - exact
        vals[f"ksg_err_c{c}"] = ksg - exact
        vals[f"binned_err_c{c}"] = b - exact
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="I(X_{t+1}; X_t) = -1/2 log2(1 - c^2) for the linear Gaussian channel (17)",
        observed="; ".join(rows),
        tolerance="Gaussian estimator: 5 sd, sd = c/(ln2 sqrt((1-c^2) N)); KSG (k=4, 2e4 "
                  "thinned pairs): 0.04 bit (about 4 sd); binned: reported only",
        message=f"The Gaussian and KSG estimates of simulated runs {_agree(ok)} with eq. 17 "
                f"within the tolerances; the {N_BINS}-bin plug-in over the data range is biased by "
                "the binning (reported only).",
        values=vals)


# ----------------------------------------------------------------------------- A.1


@check("A.1.simulation", paper_ref="App. A.1", kind="equation")
def a1_simulation(ctx):
    from predinfo_theory import exact_mutual_information, predictive_information
    from predinfo_theory.information import KSG
    from predinfo_theory.simulate import simulate_linear, simulate_map

    cs = (0.5, 0.9)
    n = 1_000_000 if ctx.full else 200_000
    n_ksg = 20_000
    s = ctx.seeds("A.1.simulation", len(cs) + 1)
    rows, ok, vals = [], True, {"c": list(cs), "n_steps": n, "n_ksg": n_ksg}
    worst_g = worst_k = 0.0
    for j, c in enumerate(cs):
        x = simulate_linear(c, 1.0, n, rng=s[j])[:, 0]
        exact = -0.5 * math.log2(1 - c * c)
        errs = {}
        for k in (1, 2, 3):
            for m in (1, 2, 3):
                v = predictive_information(x, past=k, future=m, estimator="gaussian")
                tol = 5 * _gauss_mi_sd(c, n) + k * m / (2 * n * LN2)  # + chi^2 bias
                errs[(k, m)] = v - exact
                ok &= abs(v - exact) < tol
        kerr = {}
        for k, m in ((1, 1), (1, 2), (2, 1), (2, 2)):
            v = predictive_information(x[:n_ksg], past=k, future=m, estimator=KSG(k=4))
            kerr[(k, m)] = v - exact
            ok &= abs(v - exact) < 0.04
        flat = max(abs(e - errs[(1, 1)]) for e in errs.values())
        worst_g = max(worst_g, max(abs(e) for e in errs.values()))
        worst_k = max(worst_k, max(abs(e) for e in kerr.values()))
        rows.append(f"AR(1) c={c} (I = {exact:.4f}): Gaussian I(k,l) - I, k,l <= 3, in "
                    f"[{min(errs.values()):+.4f}, {max(errs.values()):+.4f}] (tol "
                    f"{5 * _gauss_mi_sd(c, n):.4f}); max |I(k,l) - I(1,1)| = {flat:.1e}; KSG "
                    f"k,l <= 2 errors in [{min(kerr.values()):+.4f}, {max(kerr.values()):+.4f}]")
        vals[f"gauss_flatness_c{c}"] = flat
    # the Markov property of the nonlinear model itself (non-Gaussian: KSG only)
    c, sg = 0.9, SIGMA
    y = simulate_map(c, sg, n_ksg, burn_in=300, rng=s[-1])[:, 0]
    ex = exact_mutual_information(c, sg)
    terr = {km: predictive_information(y, past=km[0], future=km[1], estimator=KSG(k=4)) - ex
            for km in ((1, 1), (1, 2), (2, 1), (2, 2))}
    ok &= all(abs(e) < 0.04 for e in terr.values())
    rows.append(f"tanh map c={c}, sigma={sg} (exact I = {ex:.4f}): KSG k,l <= 2 errors in "
                f"[{min(terr.values()):+.4f}, {max(terr.values()):+.4f}]")
    vals.update(gauss_max_err=worst_g, ksg_max_err=worst_k,
                tanh_ksg_max_err=max(abs(e) for e in terr.values()))
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="for a stationary Markov chain the predictive information I(past; future) "
              "equals the one-step MI I(X_{t+1}; X_t)",
        observed="; ".join(rows),
        tolerance="Gaussian: 5 sd of the one-step estimate + k l/(2 N ln 2) (chi^2 bias); "
                  "KSG (k=4, 2e4 steps): 0.04 bit (about 3-4 sd)",
        message=f"Estimated I(past_k; future_l) and the one-step MI {_agree(ok)} within the "
                "tolerances, for the linear channel (Gaussian, KSG) and for the tanh map (KSG "
                "against the exact transfer-operator MI).",
        values=vals)


# ----------------------------------------------------------------------------- Sec. 4.2


BINS = tuple(sorted((N_BINS, *paper.value("n_bins.compared"))))  # 10, 20, 30, 50
LIMIT_TOL = 0.02  # bit: plug-in noise of a 6e5-step run (~0.005) and mode imbalance near 1.1


def _bins_data(ctx, gains, n_steps, seed):
    from predinfo_theory.information import StreamingBinnedMI
    from predinfo_theory.simulate import stream_map
    from predinfo_theory.transfer import binned_quantities

    def compute():
        accs = [StreamingBinnedMI(bins=b, value_range=(-1.0, 1.0)) for b in BINS]
        chunks = stream_map(gains, SIGMA, n_steps, n_chains=1, rng=seed, chunk_steps=32768)
        if ctx.progress:
            from tqdm.auto import tqdm

            chunks = tqdm(chunks, total=-(-n_steps // 32768), desc="sec4.2.bins",
                          leave=False)
        for ch in chunks:
            for a in accs:
                a.update(ch)
        sim = np.stack([a.estimate()[:, 0] for a in accs])
        limit = np.array([[binned_quantities(c, SIGMA, bins=b).mi for c in gains]
                          for b in BINS])
        return {"sim": sim, "limit": limit}

    return ctx.cached("sec4.2.bins", compute, gains=list(gains), n_steps=n_steps,
                      seed=int(seed.generate_state(1)[0]))


@check("sec4.2.bins", paper_ref="Sec. 4.2", kind="claim")
def sec42_bins(ctx):
    from predinfo_theory import exact_mutual_information

    gains = np.linspace(0.5, 1.5, 41 if ctx.full else 21)
    n_steps = N_STEPS
    d = _bins_data(ctx, gains, n_steps, ctx.seeds("sec4.2.bins", 1)[0])
    sim, limit = d["sim"], d["limit"]
    exact = np.array([exact_mutual_information(c, SIGMA) for c in gains])
    step = float(gains[1] - gains[0])
    ref = BINS.index(N_BINS)
    rows, ok, vals = [], True, {"gains": gains.tolist(), "bins": list(BINS)}
    am_exact = argmax_refined(gains, exact)
    for name, curves in (("simulation", sim), ("exact binned limit", limit)):
        am = [argmax_refined(gains, y) for y in curves]
        r = [_corr(y, curves[ref]) for y in curves]
        dmax = [float(np.max(np.abs(y - curves[ref]))) for y in curves]
        good = [abs(a - am[ref]) <= step and rr >= 0.95 for a, rr in zip(am, r, strict=True)]
        ok &= all(good)
        rows.append(f"{name}: argmax c " + ", ".join(
            f"{b} bins {a:.3f}" for b, a in zip(BINS, am, strict=True))
            + f"; corr with {N_BINS} bins " + ", ".join(f"{rr:.3f}" for rr in r)
            + "; max |I_b - I_30| " + ", ".join(f"{x:.3f}" for x in dmax) + " bit")
        key = "sim" if name == "simulation" else "limit"
        vals[f"argmax_{key}"] = am
        vals[f"corr_{key}"] = r
        vals[f"maxdiff_{key}"] = dmax
    below = gains < 1.15  # where a 6e5-step run samples the stationary process
    dev = np.max(np.abs(sim[:, below] - exact[below]), axis=1)
    vals["max_dev_from_exact_below_1.15"] = dev.tolist()
    # library consistency: each simulated binned curve against its exact binned limit
    dev_lim = np.max(np.abs(sim[:, below] - limit[:, below]), axis=1)
    consistent = bool(np.all(dev_lim <= LIMIT_TOL))
    vals["max_dev_sim_vs_limit_below_1.15"] = dev_lim.tolist()
    vals["argmax_exact"] = am_exact
    size = "paper size" if ctx.full else f"reduced grid ({len(gains)} gains; paper size: 41)"
    return Outcome(
        _judged(ok, consistent=consistent),
        claim=f"{N_BINS} bins on [-1, 1] proved sufficiently accurate by comparison with "
              "10, 20 and 50 bins (the same MI-versus-c picture)",
        observed="; ".join(rows) + f"; exact (differential) MI argmax {am_exact:.3f}; max "
                 "|I_b - exact| for c < 1.15: " + ", ".join(
                     f"{b} bins {x:.3f}" for b, x in zip(BINS, dev, strict=True)) + " bit"
                 + "; simulation vs its exact binned limit for c < 1.15: " + ", ".join(
                     f"{b} bins {x:.3f}" for b, x in zip(BINS, dev_lim, strict=True))
                 + f" bit ({'consistent' if consistent else 'INCONSISTENT'}); same picture: "
                 + ("yes" if ok else "NO"),
        tolerance=f"argmax within one grid step ({step:.3f}) of the {N_BINS}-bin argmax and "
                  f"Pearson correlation >= 0.95 with the {N_BINS}-bin curve, for simulation and "
                  f"for the exact binned limit; failed if a simulated curve is more than "
                  f"{LIMIT_TOL} bit from its exact binned limit for c < 1.15",
        message=f"Model tanh map, sigma = {SIGMA}, one {n_steps}-step run per c, {size}, clamped "
                "edge bins.  The levels differ (coarse bins lose the information finer than "
                f"a bin: the {BINS[int(np.argmin(sim.mean(axis=1)))]}-bin curve lies lowest).",
        values=vals)


def _first_stay(n, est, target, tol):
    """Smallest n[k] such that |est[j] - target| <= tol for every j >= k (inf if none)."""
    bad = np.abs(est - target) > tol  # (m, ...)
    out = np.full(est.shape[1:], np.inf)
    any_bad = bad.any(axis=0)
    last_bad = bad.shape[0] - 1 - np.argmax(bad[::-1], axis=0)
    nxt = np.where(any_bad, last_bad + 1, 0)
    inside = nxt < len(n)
    out[inside] = n[nxt[inside]]
    return out


@check("sec4.2.convergence", paper_ref="Sec. 4.2", kind="claim")
def sec42_convergence(ctx):
    from predinfo_theory import mixing_time
    from predinfo_theory.simulate import map_statistics
    from predinfo_theory.transfer import binned_quantities

    gains = (1.0, 1.04, C_MI, 1.1, 1.15) if ctx.full else (1.0, C_MI, 1.15)
    n_chains = 16 if ctx.full else 6
    n_steps, every, tol = 1_000_000, 1000, 0.01
    seed = ctx.seeds("sec4.2.convergence", 1)[0]

    def compute():
        s = map_statistics(gains, SIGMA, n_steps, n_chains=n_chains, track_every=every,
                           rng=seed, progress=ctx.progress)
        return {"n": s.history_n, "est": s.history_mi_chains, "final": s.mi_chains}

    d = ctx.cached("sec4.2.convergence", compute, gains=list(gains), n_chains=n_chains,
                   n_steps=n_steps, every=every, seed=int(seed.generate_state(1)[0]))
    n, est, final = d["n"], d["est"], d["final"]
    limit = np.array([binned_quantities(c, SIGMA).mi for c in gains])
    to_final = _first_stay(n, est, final[None], tol)  # (G, chains)
    to_limit = _first_stay(n, est, limit[None, :, None], tol)
    med_final = np.median(to_final, axis=1)
    med_limit = np.median(to_limit, axis=1)
    lo, hi = 10**4.5, 10**6.5
    taus = [mixing_time(c, SIGMA) for c in gains]
    fast_mixing = np.array(taus) < n_steps / 100  # the run sees many mode switches
    judged = med_limit[fast_mixing]
    ok = bool(judged.size and np.all((judged >= lo) & (judged <= hi)))
    meds = {t: np.median(_first_stay(n, est, limit[None, :, None], t), axis=1)[fast_mixing]
            for t in (0.005, 0.01, 0.02)}
    sens = {(t, w): bool(m.size and np.all((m >= 10**(5 - w)) & (m <= 10**(6 + w))))
            for t, m in meds.items() for w in (0.0, 0.5, 1.0)}
    sens_text = "; ".join(f"tol {t:g} bit, widening {w:g} decade: {'met' if v else 'NOT met'}"
                          for (t, w), v in sens.items())
    rows = [f"c={c}: median steps to stay within {tol} bit of the exact binned limit "
            f"{ml:.3g} (runs: {np.min(tl):.3g}-{np.max(tl):.3g}; inf = not within 1e6), of "
            f"the run's own final value {mf:.3g}; mean final - limit {np.mean(f) - li:+.4f} "
            f"bit; mixing time {tau:.3g} steps"
            for c, mf, tl, ml, f, li, tau in zip(gains, med_final, to_limit, med_limit,
                                                 final, limit, taus, strict=True)]
    return Outcome(
        _judged(ok),
        claim="convergence of the MI estimate after about 1e5 to 1e6 steps, depending on c",
        observed="; ".join(rows),
        tolerance=f"'converged' = stays within {tol} bit of the exact binned limit "
                  "(transfer.binned_quantities); the median over runs must lie in "
                  "[10^4.5, 10^6.5] (the claimed 1e5-1e6 widened by half a decade) at every "
                  "c whose mixing time is < 1% of the run (rows above it are reported only, "
                  "as the paper's own caveat for large c)",
        message=f"Model tanh map, sigma = {SIGMA}, {N_BINS} bins on [-1, 1], {n_chains} "
                f"independent runs of {n_steps} steps per c, estimate recorded every {every} "
                "steps.  "
                "Median steps to converge by c: "
                + ", ".join(f"{c}: {m:.3g}" for c, m in zip(gains, med_limit, strict=True))
                + "; mixing time from " + f"{min(taus):.3g} to {max(taus):.3g} steps. "
                + f"Sensitivity of the verdict to its two free choices: {sens_text}.",
        values={"gains": list(gains), "judged": fast_mixing.tolist(),
                "median_steps_to_final": med_final.tolist(),
                "median_steps_to_limit": med_limit.tolist(), "mixing_time": taus,
                "sensitivity": {str(k): v for k, v in sens.items()}})  # (tol, widening)
