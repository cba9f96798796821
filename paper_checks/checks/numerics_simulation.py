"""Simulation routes for the linear channel and the noisy tanh map, eqs (13)-(17) and A.1
(Sec. 4.2's binning: :mod:`paper_checks.checks.numerics_binning`).

Every number comes from :mod:`predinfo_theory.simulate` (vectorised chains, own streams)
measured by the estimators of :mod:`predinfo_theory.information` and compared with closed
forms or the exact numerics of :mod:`predinfo_theory.transfer`; tolerances are multiples
of the sampling sd, stated with each row.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import corr as _corr
from paper_checks.records import Record, failing, measured, tolerance_text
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
    sd5 = "5 sampling sd (Bartlett's AR(1) formulas)"
    ind5 = "5 sd of the correlation of independent series, 5/sqrt(n)"
    ks = "KS test of N(0, 1) on thinned (c^k < 0.01) marginal samples and on the residuals"
    records = []
    for j, c in enumerate(cs):
        xj = x[:, j, :]
        big_n = xj.size
        v_th = sigma**2 / (1 - c * c)
        r1 = float(np.mean([_lag1(xj[:, i]) for i in range(k)]))
        t_r1 = 5 * math.sqrt((1 - c * c) / big_n)
        resid = (xj[1:] - c * xj[:-1]).ravel()  # eq 14: x_{t+1} | x_t ~ N(c x_t, sigma^2)
        past = xj[:-1].ravel()
        t_cr = 5 / math.sqrt(resid.size)  # r_t is i.i.d. and independent of x_t
        thin = max(1, math.ceil(math.log(0.01) / math.log(c)))  # c^thin < 0.01
        R = functools.partial(Record, group=f"linear c={c}")
        records += [
            R("var/theory - 1", float(xj.var() / v_th - 1), "abs<",
                   5 * _var_rel_sd(c, big_n), basis=sd5, key=f"lin_var_rel_err_c{c}",
                   fmt="+.4f"),
            R("lag-1 corr", r1, "in", (c - t_r1, c + t_r1), basis=sd5,
                   key=f"lin_lag1_c{c}", fmt=".4f"),
            R("residual sd/sigma - 1", float(resid.std() / sigma - 1), "abs<",
                   5 / math.sqrt(2 * resid.size), basis=sd5, key=f"lin_resid_sd_c{c}",
                   fmt="+.4f"),
            R("corr(resid, x)", _corr(resid, past), "abs<", t_cr, basis=ind5,
                   key=f"lin_corr_resid_x_c{c}", fmt="+.4f"),
            R("corr(resid, x^2)", _corr(resid, past**2), "abs<", t_cr,
                   basis=ind5, key=f"lin_corr_resid_x2_c{c}", fmt="+.4f"),
            R("KS p marginal",
                   float(kstest(xj[::thin].ravel() / math.sqrt(v_th), "norm").pvalue), ">",
                   1e-3, basis=ks, key=f"lin_ks_marginal_c{c}", fmt=".2g"),
            R("KS p transition", float(kstest(resid / sigma, "norm").pvalue),
                   ">", 1e-3, basis=ks, key=f"lin_ks_transition_c{c}", fmt=".2g"),
        ]
    # the tanh map at the paper's sigma and a small one: deviation from the linearisation
    n_t, k_t = (200_000 if ctx.full else 40_000), 8
    # AR(1) sd at gain c bounds the tanh chain (effective gain < c); x1.5 for its
    # non-Gaussian marginal (excess kurtosis enters Var(s^2))
    sd75 = "7.5 sampling sd for the tanh map (5 AR(1) sd x 1.5 for its non-Gaussian marginal)"
    nonlin = {}
    for m, sg in enumerate((0.01, SIGMA)):
        y = simulate_map(cs, sg, n_t, n_chains=k_t, burn_in=300, rng=s[1 + m])
        for j, c in enumerate(cs):
            d = stationary_density(c, sg)
            var_exact = float(np.sum(d.weights * d.values * d.nodes**2))
            nonlin[(sg, c)] = var_exact / (sg**2 / (1 - c * c)) - 1
            R = functools.partial(Record, group=f"tanh sigma={sg}, c={c}")
            records += [
                R("sim/exact var - 1",
                       float(y[:, j].var()) / var_exact - 1, "abs<",
                       5 * 1.5 * _var_rel_sd(c, n_t * k_t), basis=sd75,
                       key=f"tanh_var_rel_err_s{sg}_c{c}", fmt="+.4f"),
                R("exact/linearised var - 1", nonlin[(sg, c)],
                       key=f"tanh_var_nonlinearity_s{sg}_c{c}", fmt="+.4f"),
            ]
    ok = not failing(records)
    worst = max(nonlin.items(), key=lambda kv: abs(kv[1]))
    return measured(
        records, met=Status.VERIFIED,
        claim="linear channel x' = c x + sigma xi: stationary density N(0, sigma^2/(1-c^2)) "
              "(13), transition N(c x, sigma^2) (14), hence the Gaussian joint density (15)",
        preface=f"linear channel, sigma = {sigma}, {n * k} samples per c; tanh map, "
                f"{n_t * k_t} samples per (sigma, c)",
        message=(f"Linear channel and tanh map: the measured moments and densities "
                 f"{_agree(ok)} with eqs 13-15 and the exact transfer-operator variance "
                 f"within the tolerances ({n * k} samples per c); the tanh map's deviation "
                 f"from the linearised sigma^2/(1-c^2) (the nonlinearity) is largest at "
                 f"sigma={worst[0][0]}, c={worst[0][1]}: {worst[1]:+.3f}."),
        values={"c": list(cs), "n_samples": n * k})


# ----------------------------------------------------------------------------- eq. 17


@check("eq17.simulation", kind="equation")
def eq17_simulation(ctx):
    from predinfo_theory import mutual_information
    from predinfo_theory.information import KSG, Binned
    from predinfo_theory.simulate import simulate_linear

    cs = (0.3, 0.6, 0.9)
    n = 1_000_000 if ctx.full else 200_000
    s = ctx.seeds("eq17.simulation", len(cs))
    sd5 = "Gaussian estimator: 5 sd, sd = c/(ln2 sqrt((1-c^2) N))"
    k4 = "KSG (k=4, 2e4 thinned pairs): 0.04 bit (about 4 sd)"
    records = []
    for j, c in enumerate(cs):
        x = simulate_linear(c, 1.0, n, rng=s[j])[:, 0]
        exact = -0.5 * math.log2(1 - c * c)
        g = mutual_information(x[:-1], x[1:], "gaussian")
        # KSG on 2e4 pairs taken every 10th step (cost); sd ~0.01 bit at this size
        ksg = mutual_information(x[:-1:10][:20_000], x[1::10][:20_000], KSG(k=4))
        b = mutual_information(x[:-1], x[1:], Binned(bins=N_BINS))
        R = functools.partial(Record, group=f"c={c} (exact {exact:.4f} bit)", fmt="+.4f")
        records += [
            R("Gaussian - exact", g - exact, "abs<", 5 * _gauss_mi_sd(c, n), basis=sd5,
              key=f"gaussian_err_c{c}"),
            R("KSG - exact", ksg - exact, "abs<", 0.04, basis=k4, key=f"ksg_err_c{c}"),
            R(f"{N_BINS}-bin - exact", b - exact, key=f"binned_err_c{c}"),
        ]
    ok = not failing(records)
    return measured(
        records, met=Status.VERIFIED,
        claim="I(X_{t+1}; X_t) = -1/2 log2(1 - c^2) for the linear Gaussian channel (17)",
        preface=f"linear channel, sigma = 1, {n} steps per c",
        tolerance=f"{tolerance_text(records)}; {N_BINS}-bin: reported only",
        message=f"The Gaussian and KSG estimates of simulated runs {_agree(ok)} with eq. 17 "
                f"within the tolerances; the {N_BINS}-bin plug-in over the data range is biased by "
                "the binning (reported only).",
        values={"c": list(cs), "n_steps": n})


# ----------------------------------------------------------------------------- A.1


@check("A.1.simulation", kind="equation")
def a1_simulation(ctx):
    from predinfo_theory import exact_mutual_information, predictive_information
    from predinfo_theory.information import KSG
    from predinfo_theory.simulate import simulate_linear, simulate_map

    cs = (0.5, 0.9)
    n = 1_000_000 if ctx.full else 200_000
    n_ksg = 20_000
    s = ctx.seeds("A.1.simulation", len(cs) + 1)
    gauss = "Gaussian: 5 sd of the one-step estimate + k l/(2 N ln 2) (chi^2 bias)"
    k4 = "KSG (k=4, 2e4 steps): 0.04 bit (about 3-4 sd)"
    records, gerr, kerr = [], [], []
    for j, c in enumerate(cs):
        x = simulate_linear(c, 1.0, n, rng=s[j])[:, 0]
        exact = -0.5 * math.log2(1 - c * c)
        R = functools.partial(Record, group=f"AR(1) c={c} (I = {exact:.4f}), Gaussian",
                              fmt="+.4f", basis=gauss)
        errs = {}
        for k in (1, 2, 3):
            for m in (1, 2, 3):
                v = predictive_information(x, past=k, future=m, estimator="gaussian")
                errs[(k, m)] = v - exact
                records.append(R(f"I({k},{m}) - I", v - exact, "abs<",
                                 5 * _gauss_mi_sd(c, n) + k * m / (2 * n * LN2),  # + chi^2 bias
                                 key=f"gauss_err_c{c}_k{k}_l{m}"))
        flat = max(abs(e - errs[(1, 1)]) for e in errs.values())
        records.append(R("max |I(k,l) - I(1,1)|", flat, None, basis="", fmt=".1e",
                         key=f"gauss_flatness_c{c}"))
        R = functools.partial(Record, group=f"AR(1) c={c}, KSG", fmt="+.4f", basis=k4)
        for k, m in ((1, 1), (1, 2), (2, 1), (2, 2)):
            v = predictive_information(x[:n_ksg], past=k, future=m, estimator=KSG(k=4))
            kerr.append(v - exact)
            records.append(R(f"I({k},{m}) - I", v - exact, "abs<", 0.04,
                             key=f"ksg_err_c{c}_k{k}_l{m}"))
        gerr += errs.values()
    # the Markov property of the nonlinear model itself (non-Gaussian: KSG only)
    c, sg = 0.9, SIGMA
    y = simulate_map(c, sg, n_ksg, burn_in=300, rng=s[-1])[:, 0]
    ex = exact_mutual_information(c, sg)
    R = functools.partial(Record, group=f"tanh map c={c}, sigma={sg} (exact I = {ex:.4f}), KSG",
                          fmt="+.4f", basis=k4)
    terr = []
    for k, m in ((1, 1), (1, 2), (2, 1), (2, 2)):
        terr.append(predictive_information(y, past=k, future=m, estimator=KSG(k=4)) - ex)
        records.append(R(f"I({k},{m}) - I", terr[-1], "abs<", 0.04,
                         key=f"tanh_ksg_err_k{k}_l{m}"))
    ok = not failing(records)
    return measured(
        records, met=Status.VERIFIED,
        claim="for a stationary Markov chain the predictive information I(past; future) "
              "equals the one-step MI I(X_{t+1}; X_t)",
        preface=f"I(k,l) = I(past_k; future_l) against the one-step MI I; linear channel: "
                f"{n} steps (Gaussian), the first {n_ksg} (KSG)",
        message=f"Estimated I(past_k; future_l) and the one-step MI {_agree(ok)} within the "
                "tolerances, for the linear channel (Gaussian, KSG) and for the tanh map (KSG "
                "against the exact transfer-operator MI).",
        values={"c": list(cs), "n_steps": n, "n_ksg": n_ksg,
                "gauss_max_err": max(abs(e) for e in gerr),
                "ksg_max_err": max(abs(e) for e in kerr),
                "tanh_ksg_max_err": max(abs(e) for e in terr)})
