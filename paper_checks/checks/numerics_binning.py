"""Sec. 4.2's binning of the simulated map: the 30-bin MI against 10, 20 and 50 bins and
the run length at which the 30-bin estimate settles (split from
:mod:`paper_checks.checks.numerics_simulation` along the seam between the channel's moments
and the paper's binned estimator).

Every number comes from :mod:`predinfo_theory.simulate` measured by the streamed binned
estimator and compared with the exact 30-bin limit of :mod:`predinfo_theory.transfer`.
May import: numpy, tqdm, :mod:`predinfo_theory`, :mod:`paper_checks`.
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import argmax_refined
from paper_checks.checks._common import corr as _corr
from paper_checks.records import Record, measured
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
N_STEPS = paper.value("n_steps")  # runs of Figs. 3-4
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2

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


@check("sec4.2.bins", kind="claim")
def sec42_bins(ctx):
    from predinfo_theory import exact_mutual_information

    gains = np.linspace(0.5, 1.5, 41 if ctx.full else 21)
    n_steps = N_STEPS
    d = _bins_data(ctx, gains, n_steps, ctx.seeds("sec4.2.bins", 1)[0])
    sim, limit = d["sim"], d["limit"]
    exact = np.array([exact_mutual_information(c, SIGMA) for c in gains])
    step = float(gains[1] - gains[0])
    ref = BINS.index(N_BINS)
    records, vals = [], {"gains": gains.tolist(), "bins": list(BINS)}
    am_exact = argmax_refined(gains, exact)
    for name, curves in (("simulation", sim), ("exact binned limit", limit)):
        key = "sim" if name == "simulation" else "limit"
        am = [argmax_refined(gains, y) for y in curves]
        r = [_corr(y, curves[ref]) for y in curves]
        dmax = [float(np.max(np.abs(y - curves[ref]))) for y in curves]
        records.append(Record("argmax c", am[ref], group=f"{name}, {N_BINS} bins", fmt=".3f",
                              key=f"argmax_{key}_{N_BINS}bins"))
        for i, b in enumerate(BINS):
            if i == ref:  # the reference itself: argmax difference 0, correlation 1
                continue
            R = functools.partial(Record, group=f"{name}, {b} bins")
            records += [
                R(f"argmax c - {N_BINS}-bin argmax", am[i] - am[ref], "in", (-step, step),
                  fmt="+.3f", basis=f"argmax within one grid step ({step:.3f}) of the "
                                    f"{N_BINS}-bin argmax", key=f"argmax_{key}_{b}bins_shift"),
                R(f"corr with {N_BINS} bins", r[i], ">=", 0.95, fmt=".3f",
                  basis=f"Pearson correlation with the {N_BINS}-bin curve",
                  key=f"corr_{key}_{b}bins"),
                R(f"max |I_b - I_{N_BINS}|", dmax[i], unit=" bit", fmt=".3f",
                  key=f"maxdiff_{key}_{b}bins")]
        vals[f"argmax_{key}"] = am
        vals[f"corr_{key}"] = r
        vals[f"maxdiff_{key}"] = dmax
    below = gains < 1.15  # where a 6e5-step run samples the stationary process
    dev = np.max(np.abs(sim[:, below] - exact[below]), axis=1)
    records.append(Record("exact (differential) MI argmax c", am_exact, fmt=".3f",
                          key="argmax_exact"))
    records += [Record(f"{b} bins", float(x), unit=" bit", fmt=".3f", key=f"dev_exact_{b}bins",
                       group="max |I_b - exact| for c < 1.15")
                for b, x in zip(BINS, dev, strict=True)]
    vals["max_dev_from_exact_below_1.15"] = dev.tolist()
    # library consistency: each simulated binned curve against its exact binned limit
    dev_lim = np.max(np.abs(sim[:, below] - limit[:, below]), axis=1)
    routes = [Record(f"{b} bins", float(x), "<=", LIMIT_TOL, unit=" bit", fmt=".3f",
                     key=f"dev_limit_{b}bins",
                     group="max |simulation - its exact binned limit| for c < 1.15",
                     basis="failed if a simulated curve is more than "
                           f"{LIMIT_TOL} bit from its exact binned limit for c < 1.15")
              for b, x in zip(BINS, dev_lim, strict=True)]
    vals["max_dev_sim_vs_limit_below_1.15"] = dev_lim.tolist()
    size = "paper size" if ctx.full else f"reduced grid ({len(gains)} gains; paper size: 41)"
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=routes,
        claim=f"{N_BINS} bins on [-1, 1] proved sufficiently accurate by comparison with "
              "10, 20 and 50 bins (the same MI-versus-c picture)",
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


@check("sec4.2.convergence", kind="claim")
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
    rng_ = (10**4.5, 10**6.5)
    taus = [mixing_time(c, SIGMA) for c in gains]
    fast_mixing = np.array(taus) < n_steps / 100  # the run sees many mode switches
    meds = {t: np.median(_first_stay(n, est, limit[None, :, None], t), axis=1)[fast_mixing]
            for t in (0.005, 0.01, 0.02)}
    sens = {(t, w): bool(m.size and np.all((m >= 10**(5 - w)) & (m <= 10**(6 + w))))
            for t, m in meds.items() for w in (0.0, 0.5, 1.0)}
    sens_text = "; ".join(f"tol {t:g} bit, widening {w:g} decade: {'met' if v else 'NOT met'}"
                          for (t, w), v in sens.items())
    records = [Record("gains with mixing time < 1% of the run", int(fast_mixing.sum()), ">", 0,
                      key="n_judged")]
    for c, mf, tl, ml, f, li, tau, fm in zip(gains, med_final, to_limit, med_limit, final, limit,
                                             taus, fast_mixing, strict=True):
        R = functools.partial(Record, group=f"c={c}", fmt=".3g")
        records += [
            R("median to the limit" if fm else "median to the limit (not judged: slow mixing)",
              float(ml), *(("in", rng_) if fm else (None, None)),
              key=f"median_steps_to_limit_c{c}"),
            R("fastest run", float(np.min(tl)), key=f"min_steps_to_limit_c{c}"),
            R("slowest run", float(np.max(tl)), key=f"max_steps_to_limit_c{c}"),
            R("median to the run's own final value", float(mf),
              key=f"median_steps_to_final_c{c}"),
            R("mean final - limit", float(np.mean(f) - li), unit=" bit", fmt="+.4f",
              key=f"final_minus_limit_c{c}"),
            R("mixing time", float(tau), unit=" steps", key=f"mixing_time_c{c}")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="convergence of the MI estimate after about 1e5 to 1e6 steps, depending on c",
        preface=f"steps until the estimate stays within {tol} bit of the exact binned limit "
                f"(of {n_chains} runs; inf = not within it by {n_steps} steps)",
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
