"""Figure 3's model curves (sigma = 0.06) and the extra bit with random restarts, eq. (26).

The "theory" curves of Fig. 3 are binned (30 bins on [-1, 1]) estimates of the MI of the
noisy tanh map from 600 000-step runs, with and without random restarts.  Here they are
simulated by a sweep (:func:`predinfo_theory.sweeps.sweep`) of
:func:`predinfo_theory.simulate.binned_run_task`, one task per run, and set against
the exact numerics of :mod:`predinfo_theory.transfer`: the differential MI and entropies,
their exact 30-bin limits, and the mode-switching time that explains the drop near c = 1.2.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import argmax_refined
from paper_checks.plotting import pyplot, savefig
from paper_checks.records import Record, measured
from predinfo_theory import paper

SIGMA = paper.value("sigma")  # the paper's printed numbers (predinfo_theory.paper)
RUN = paper.value("n_steps")  # steps per run (Fig. 3 caption)
C_MI = paper.value("c_mi_max")  # the experiment's maximum, c_MI ~ 1.07 (Sec. 4.3)
RESTART = 5_000  # steps between random restarts: 120 restarts per run


BASE_TOL = 0.02  # bit: plug-in sampling noise and bias at 6e5 pairs (~0.005) with room


def loss99(n_eff):
    """99th percentile of the binned-MI loss from an unequal visit of the two modes.

    With n_eff independent mode samples the fraction of time in one mode is 1/2 + d with
    E[d^2] = 1/(4 n_eff); the loss is H_2(1/2) - H_2(1/2 + d) ~ (2/ln 2) d^2, a scaled
    chi^2_1 whose 99th percentile is 6.63 (2/ln 2)/(4 n_eff).  n_eff = number of restarts,
    or run/(2 tau) for mode switching with relaxation time tau (two-state chain).
    """
    return 6.63 / (2 * math.log(2) * np.asarray(n_eff, dtype=float))


_MEMO: dict = {}


def _fig3_runs(ctx):
    """Fig. 3 grid and runs, shared by fig3.model and eq26.restarts (computed once)."""
    gains = np.round(np.linspace(0.5, 1.5, 101 if ctx.paper_size else 41), 6)
    n_chains = 4 if ctx.paper_size else 1
    key = (ctx.mode, ctx.seed, str(ctx.out_dir), ctx.use_cache)
    if key not in _MEMO:
        _MEMO.clear()
        _MEMO[key] = _runs(ctx, "fig3.model", gains, n_chains, ctx.stream_seed("fig3.model"))
    return gains, n_chains, _MEMO[key]


def _runs(ctx, key, gains, n_chains, seed):
    """Per-run binned MI, H(X), H(X'|X) without and with restarts, (n_gains, n_chains) each.

    One sweep task per (restart setting, run), each run covering every gain (common random
    numbers across the gains of a run: one step is one vectorised update of all of them).
    Task k draws from the k-th child of ``seed`` whatever the executor
    (``ctx.sweep_executor()``: in-process with ``--quick``, a local process pool at paper
    size, or ``--executor``).  Finished tasks are stored under ``cache/sweeps/<hash of this
    module's code>/`` (not with ``--no-cache``), so an interrupted run resumes without
    recomputing them; the assembled arrays are cached, and a cached entry whose arrays
    are not ``(n_gains, n_chains)`` is healed (recomputed).
    """
    from predinfo_theory.simulate import binned_run_task
    from predinfo_theory.sweeps import sweep

    def compute():
        grid = {"c": [tuple(float(g) for g in gains)], "sigma": [SIGMA], "n_steps": [RUN],
                "restart_every": [None, RESTART], "seed": range(n_chains)}
        res = sweep(binned_run_task, grid, executor=ctx.sweep_executor(), rng=seed,
                    store=ctx.sweep_store(__name__), progress=ctx.progress)
        if res.errors:
            raise RuntimeError(next(iter(res.errors.values())))
        out = {}
        for name, field in (("mi", "mi"), ("h", "entropy"), ("hc", "conditional_entropy")):
            per_run = res.to_array(field)[0, 0, 0]  # (restart setting, run, gain)
            for i, tag in enumerate(("plain", "restart")):
                out[f"{name}_{tag}"] = per_run[i].T
        return out

    expect = {f"{name}_{tag}": (len(gains), n_chains) for name in ("mi", "h", "hc")
              for tag in ("plain", "restart")}
    return ctx.cached(key, compute, expect=expect, gains=[float(g) for g in gains],
                      n_chains=n_chains, run=RUN, restart=RESTART,
                      seed=seed)


def _exact(gains):
    from predinfo_theory import (
        exact_conditional_entropy,
        exact_entropy,
        exact_mutual_information,
        mixing_time,
    )
    from predinfo_theory.transfer import binned_quantities

    bins, value_range = paper.value("n_bins"), tuple(paper.value("bin_range"))
    b = [binned_quantities(c, SIGMA, bins=bins, value_range=value_range) for c in gains]
    return {
        "mi": np.array([exact_mutual_information(c, SIGMA) for c in gains]),
        "h": np.array([exact_entropy(c, SIGMA) for c in gains]),
        "hc": np.array([exact_conditional_entropy(c, SIGMA) for c in gains]),
        "mi_bin": np.array([q.mi for q in b]),
        "h_bin": np.array([q.entropy for q in b]),
        "hc_bin": np.array([q.conditional_entropy for q in b]),
        "tau": np.array([mixing_time(c, SIGMA) for c in gains]),
    }


def _crossing(gains, tau, level):
    """c where log(tau) crosses log(level) (linear interpolation on the grid; nan if none)."""
    lt = np.log(np.minimum(tau, 1e300))
    above = np.nonzero(lt > math.log(level))[0]
    if above.size == 0 or above[0] == 0:
        return math.nan
    i = above[0]
    f = (math.log(level) - lt[i - 1]) / (lt[i] - lt[i - 1])
    return float(gains[i - 1] + f * (gains[i] - gains[i - 1]))


def _plot(path, gains, sim, ex, c_mix):
    plt = pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(7, 9.5), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 1.3]})
    ax = axes[0]
    ax.plot(gains, sim["mi_plain"].mean(-1), "o-", ms=3, label="MI - theory (simulation, "
            "30 bins)")
    ax.plot(gains, sim["mi_restart"].mean(-1), "s-", ms=3,
            label=f"MI - theory with random restarts (every {RESTART})")
    ax.plot(gains, ex["mi_bin"], "k--", lw=1, label="exact 30-bin limit (transfer operator)")
    ax.plot(gains, ex["mi"], "k:", lw=1.2, label="exact differential MI")
    ax.set_ylabel("I(X_{t+1}; X_t) [bit]")
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 3 model curves: tanh map, sigma = {SIGMA}, runs of {RUN} steps")
    ax = axes[1]
    ax.plot(gains, sim["h_plain"].mean(-1), "o-", ms=3, label="H(X) simulation")
    ax.plot(gains, sim["h_restart"].mean(-1), "s-", ms=3, label="H(X) with restarts")
    ax.plot(gains, ex["h_bin"], "k--", lw=1, label="exact 30-bin limits")
    ax.plot(gains, sim["hc_plain"].mean(-1), "o-", ms=3, label="H(X_{t+1}|X_t) simulation")
    ax.plot(gains, sim["hc_restart"].mean(-1), "s-", ms=3, label="H(X_{t+1}|X_t) restarts")
    ax.plot(gains, ex["hc_bin"], "k--", lw=1)
    ax.set_ylabel("binned entropy [bit]")
    ax.legend(fontsize=7, ncol=2)
    ax = axes[2]
    ax.semilogy(gains, np.minimum(ex["tau"], 1e30), "k-")
    ax.axhline(RUN, color="r", lw=0.8)
    ax.set_ylabel("mixing time [steps]")
    ax.set_xlabel("c")
    for a in axes:
        if math.isfinite(c_mix):
            a.axvline(c_mix, color="r", lw=0.8, ls=":")
    savefig(fig, path)


@check("fig3.model", paper_ref="Fig. 3, Sec. 4.3", kind="figure")
def fig3_model(ctx):
    from predinfo_theory import mi_maximum

    gains, n_chains, sim = _fig3_runs(ctx)
    ex = _exact(gains)
    step = float(gains[1] - gains[0])
    mi_plain, mi_rs = sim["mi_plain"].mean(-1), sim["mi_restart"].mean(-1)
    am_sim = argmax_refined(gains, mi_plain)
    am_bin = argmax_refined(gains, ex["mi_bin"])
    am_exact = mi_maximum(SIGMA).c
    c_mix = _crossing(gains, ex["tau"], RUN)  # relaxation time = run length
    c_res = _crossing(gains, ex["tau"], RUN / 2)  # mean residence time 2 tau = run length
    dropped = np.nonzero((mi_plain < mi_rs - 0.5) & (gains > 1.0))[0]
    c_drop = float(gains[dropped[0]]) if dropped.size else math.nan
    fast = ex["tau"] < RUN / 100  # >= 50 mode samples per run
    tol_plain = BASE_TOL + loss99(RUN / (2 * ex["tau"][fast]))
    tol_rs = BASE_TOL + float(loss99(RUN / RESTART))
    d_plain = np.abs(mi_plain[fast] - ex["mi_bin"][fast])
    dev_rs = float(np.max(np.abs(mi_rs - ex["mi_bin"])))
    path, rel = ctx.figure_path("fig3_model.png")
    _plot(path, gains, sim, ex, c_mix)
    tol_c = 0.05  # in c: a factor ~50 in the mixing time near c = 1.2
    R3 = functools.partial(Record, fmt=".3f")
    # the paper's explanation: the drop comes where a run stops switching modes
    records = [
        R3("simulation", am_sim, group="MI maximum at c", key="argmax_sim"),
        R3("exact 30-bin limit", am_bin, group="MI maximum at c", key="argmax_exact_binned"),
        R3("exact differential MI", am_exact, group="MI maximum at c", key="argmax_exact"),
        R3("paper's experiment", C_MI, fmt="g", group="MI maximum at c", key="argmax_paper"),
        R3("simulated", float(mi_plain.max()), unit=" bit", group="max MI",
           key="mi_max_sim"),
        R3("exact", float(ex["mi"].max()), unit=" bit", group="max MI", key="mi_max_exact"),
        R3("drop (plain < restarts - 0.5 bit) first at c", c_drop, key="c_drop"),
        R3("mixing time exceeds the run length at c", c_mix, key="c_mixing_eq_run"),
        R3("drop - mixing-time crossing", c_drop - c_mix, "in", (-tol_c, tol_c), fmt="+.3f",
           key="c_drop_minus_c_mixing"),
        R3("mean residence time 2 tau exceeds it at c", c_res, key="c_residence_eq_run"),
        R3("binned H(X) with restarts - exact limit, max", float(np.max(np.abs(
            sim["h_restart"].mean(-1) - ex["h_bin"]))), unit=" bit", key="max_dev_h_restart"),
        R3("binned H(X'|X) with restarts - exact limit, max", float(np.max(np.abs(
            sim["hc_restart"].mean(-1) - ex["hc_bin"]))), unit=" bit",
           key="max_dev_hc_restart")]
    # library consistency: simulation against the exact numerics of the same quantity
    routes = [
        R3("argmax simulation - exact 30-bin", am_sim - am_bin, "in", (-step, step),
           fmt="+.3f", key="argmax_sim_minus_exact_binned"),
        R3("max |sim - exact 30-bin| without restarts where tau < run/100",
           float(np.max(d_plain)), key="max_dev_plain", unit=" bit"),
        R3("max over those gains of |sim - exact 30-bin| - local tol",
           float(np.max(d_plain - tol_plain)), "<=", 0.0, fmt="+.3f", unit=" bit",
           key="max_dev_plain_minus_tol"),
        R3("max |sim - exact 30-bin| with restarts", dev_rs, "<=", tol_rs, unit=" bit",
           key="max_dev_restart")]
    size = (f"{len(gains)} gains x {n_chains} run(s) of {RUN} steps"
            + ("" if ctx.paper_size else " (--quick: paper run length; paper size: 101 "
                                         "gains x 4 runs)"))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=routes,
        claim="model MI from 600 000-step runs (sigma = 0.06, 30 bins) has its maximum near "
              "the effective bifurcation point and drops off at c ~ 1.2 because a finite run "
              "no longer switches between the modes; random restarts restore the extra bit",
        tolerance=f"argmax within one grid step ({step:.3f}); curves within {BASE_TOL} bit "
                  "+ the 99th percentile of the mode-imbalance loss (6.63/(2 ln2 n_eff); "
                  f"n_eff = run/(2 tau) without restarts, judged where tau < run/100: tol <= "
                  f"{np.max(tol_plain):.3f}; n_eff = {RUN // RESTART} restarts: tol "
                  f"{tol_rs:.3f}) of the exact 30-bin limit (else failed); reproduced if the "
                  f"drop lies within {tol_c} of the mixing-time crossing",
        message=(f"{size}; restarts every {RESTART} steps from uniform[-1, 1].  The exact "
                 "differential MI lies "
                 + ("above" if bool(np.all(ex["mi"] >= ex["mi_bin"])) else "NOT everywhere above")
                 + " the exact 30-bin limit (binning loses the information finer than a bin, "
                 "0.07 wide vs sigma = 0.06)."),
        artefacts=(rel,),
        values={"gains": gains.tolist(),
                "mi_plain": mi_plain.tolist(), "mi_restart": mi_rs.tolist(),
                "mi_exact": ex["mi"].tolist(), "mi_exact_binned": ex["mi_bin"].tolist()})


@check("eq26.restarts", paper_ref="Eq. (26), Sec. 4.3", kind="equation")
def eq26_restarts(ctx):
    from predinfo_theory import linear_gain, mi_bimodal, mi_unimodal

    all_gains, n_chains, runs = _fig3_runs(ctx)  # the runs of fig3.model, c >= 1.2
    sel = all_gains >= 1.2 - 1e-9
    gains = all_gains[sel]
    sim = {k: v[sel] for k, v in runs.items()}
    ex = _exact(gains)
    mi_plain, mi_rs = sim["mi_plain"].mean(-1), sim["mi_restart"].mean(-1)
    extra = mi_rs - mi_plain
    L = np.asarray(linear_gain(gains))
    eq26 = np.asarray(mi_bimodal(L))
    eq25 = np.asarray(mi_unimodal(L))
    judged = ex["tau"] > 10 * RUN  # no switch expected within a run
    tol_extra = tol_dev = BASE_TOL + float(loss99(RUN / RESTART))
    dev = float(np.max(np.abs(mi_rs - ex["mi_bin"])))
    err_extra = np.abs(extra[judged] - 1.0)
    records = [Record("gains with mixing time > 10x the run", int(judged.sum()), ">", 0,
                      key="n_judged")]
    for c, p, r, e, b, m, q, u, t, j in zip(gains, mi_plain, mi_rs, extra, ex["mi_bin"],
                                            ex["mi"], eq26, eq25, ex["tau"], judged,
                                            strict=True):
        R = functools.partial(Record, group=f"c={c:.3f}", fmt=".3f", unit=" bit")
        records += [
            R("plain", p, key=f"plain_c{c:.3f}"), R("restarts", r, key=f"restarts_c{c:.3f}"),
            R("extra - 1" if j else "extra - 1 (not judged: tau <= 10 run)", e - 1.0,
              *(("in", (-tol_extra, tol_extra)) if j else (None, None)), fmt="+.3f",
              key=f"extra_minus_1_c{c:.3f}"),
            R("exact 30-bin", b, key=f"exact_binned_c{c:.3f}"),
            R("exact MI", m, key=f"exact_mi_c{c:.3f}"), R("eq. 26", q, key=f"eq26_c{c:.3f}"),
            R("eq. 25", u, key=f"eq25_c{c:.3f}"),
            R("tau", float(t), fmt=".2g", unit=" steps", key=f"tau_c{c:.3f}")]
    # the restart runs against the exact binned limit
    routes = [Record("restarts vs exact 30-bin limit, max", dev, "<=", tol_dev, unit=" bit",
                     fmt=".3f", key="max_dev_restart_vs_binned_limit")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=routes,
        claim="random restarts introduce the additional bit of eq. (26): I = 1 - 1/2 "
              "log2(1 - L^2) instead of the unimodal -1/2 log2(1 - L^2) seen by a run "
              "that stays in one mode",
        tolerance=f"(restarts - plain) within {tol_extra:.3f} bit of 1 bit at every c whose "
                  f"mixing time exceeds 10x the run, and the restart curve within "
                  f"{tol_dev:.3f} bit of the exact 30-bin limit (else failed): {BASE_TOL} bit "
                  "plug-in noise + "
                  f"the 99th percentile of the loss from unequal mode visits with "
                  f"{RUN // RESTART} restarts, 6.63/(2 ln2 n)",
        message=(f"sigma = {SIGMA}, {n_chains} run(s) of {RUN} steps per c (those of "
                 f"fig3.model), restarts every {RESTART} steps from uniform[-1, 1].  Exact "
                 f"differential MI - eq. 26 ranges over "
                 f"[{np.min(ex['mi'] - eq26):+.3f}, {np.max(ex['mi'] - eq26):+.3f}] bit here "
                 "(eq. 26 neglects the mode overlap and the non-Gaussian mode shape)."),
        values={"gains": gains.tolist(), "extra_bit": extra.tolist(),
                "max_abs_extra_minus_1": float(err_extra.max()) if err_extra.size else None,
                "exact_minus_eq26": (ex["mi"] - eq26).tolist()})
