"""Checks of the learning rule running online (Sec. 5): map, exact gradient and arena.

Rule (30) runs on the noisy tanh map (:func:`predinfo_theory.learn_map`); where it ends up
is compared with the maximum of the exact MI (:func:`predinfo_theory.exact_gradient_ascent`,
cross-checked with :func:`predinfo_theory.mi_maximum`); the rule on the robot is in
:mod:`paper_checks.checks.arena_learning`.  Computations are cached by input; plotting
is separate (Agg backend).
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import smallest_above
from paper_checks.plotting import pyplot, savefig
from paper_checks.records import Record, measured, tolerance_text
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_PRINTED = paper.value("c_learned")  # stationary c of rule (30), Sec. 5

GAP = 0.05  # "vicinity" / "region": |c_learned - c_maxMI| below this (in c)
MI_LOSS = 0.05  # ... and the MI lost by stopping there below this many bits
MODERATE = 0.2  # "moderate noise": sigma up to a fifth of the sensor range's half-width


# ------------------------------------------------------------------------- eq30 running
def _running(ctx):
    from predinfo_theory import learn_map

    def compute():
        eps = np.array([0.1, 0.03, 0.01, 0.003, 0.001])
        c0 = np.array([0.8, 1.6])
        out = {"eps": eps, "c0": c0}
        finals = np.empty((eps.size, c0.size))
        for i, e in enumerate(eps):
            n = int(round(60 / e))
            r = learn_map(c0, 0.0, n, eps=e, x0=0.5, decimate=max(1, n // 400), progress=False)
            finals[i] = r.c_final
            out[f"t{i}"], out[f"c{i}"] = r.t, r.c_trace
        out["finals"] = finals
        return out

    return ctx.cached("eq30.running_rule", compute)


@check("eq30.running_rule", kind="claim")
def eq30_running_rule(ctx):
    from predinfo_theory import learning_rule_fixed_point

    d = _running(ctx)
    c_star, _ = learning_rule_fixed_point()
    err = np.abs(d["finals"] - c_star)
    plt = pyplot()
    path, rel = ctx.figure_path("eq30_running_rule.png")
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for i, e in enumerate(d["eps"]):
        t, c = d[f"t{i}"], d[f"c{i}"]
        for j in range(c.shape[1]):
            ax.plot(t * e, c[:, j], lw=1, color=f"C{i}", label=f"eps={e:g}" if j == 0 else None)
    ax.axhline(c_star, color="k", ls="--", lw=0.8, label=f"c* = {c_star:.5f}")
    ax.set_xlim(0, 10)
    ax.set_xlabel("eps * t (learning time)")
    ax.set_ylabel("c")
    ax.set_title("rule (30) on the map, sigma = 0, c0 = 0.8 and 1.6")
    ax.legend(fontsize=8)
    savefig(fig, path)
    R = functools.partial(Record, group=f"max |c_final - {c_star:.8f}|", fmt=".1e")
    records = [R(f"eps={e:g}", float(err[i].max()), "<", 1e-4, basis="every eps",
                 key=f"max_err_eps{e:g}") for i, e in enumerate(d["eps"])]
    records.append(Record(f"c* to 3 decimals - printed {C_PRINTED}", round(c_star, 3) - C_PRINTED,
                          "abs<", 1e-12, fmt=".1e", basis="the printed digits",
                          key="rounded_minus_printed"))
    ok = all(r.holds for r in records)
    return measured(
        records, met=Status.VERIFIED,
        claim=f"the stationary point c = {C_PRINTED} (1 = 2cx^2, x = tanh cx) of rule (30)",
        preface="learn_map, sigma = 0, x0 = 0.5, 60/eps steps, c0 in {0.8, 1.6}",
        artefacts=(rel,),
        message=("Without noise the joint fixed point of (x, c) is the stationary point for "
                 "any eps: the running rule "
                 + ("reaches it within 1e-4 at every eps" if ok else "does NOT reach it")
                 + "; eps sets the learning time only (x-axis eps t)."),
        values={"eps": d["eps"].tolist(), "max_err": err.max(axis=1).tolist()})


# ------------------------------------------------------------ sec5: learned c vs MI max
def _sigmas(ctx):
    if ctx.full:
        return np.array([0.005, 0.01, 0.02, 0.04, SIGMA, 0.1, 0.15, 0.2, 0.3])
    return np.array([0.01, 0.02, 0.04, SIGMA, 0.1, 0.15, 0.2])


def _vicinity(ctx):
    from predinfo_theory import (
        exact_gradient_ascent,
        exact_mutual_information,
        learn_map,
        mi_maximum,
    )
    from predinfo_theory.learning import rule_adiabatic_point

    sig = _sigmas(ctx)
    n_rep, n_steps, eps = (8, 2_000_000, 3e-4) if ctx.full else (4, 200_000, 1e-3)

    def compute():
        r = learn_map(1.2, np.repeat(sig, n_rep), n_steps, eps=eps, x0=0.5,
                      rng=ctx.rng("sec5"), progress=False)
        cm = r.c_mean.reshape(sig.size, n_rep)
        c_rule = cm.mean(axis=1)
        se = cm.std(axis=1, ddof=1) / np.sqrt(n_rep)
        asc = [exact_gradient_ascent(1.19, s) for s in sig]
        c_max = np.array([a.c_final for a in asc])
        mi_max = np.array([a.mi_final for a in asc])
        c_ref = np.array([mi_maximum(s).c for s in sig])
        mi_rule = np.array([exact_mutual_information(c, s)
                            for c, s in zip(c_rule, sig, strict=True)])
        c_adiab = np.array([rule_adiabatic_point(s) for s in sig])
        return dict(sigma=sig, c_rule=c_rule, se=se, c_max=c_max, mi_max=mi_max, c_ref=c_ref,
                    c_adiab=c_adiab,
                    mi_rule=mi_rule, converged=np.array([a.converged for a in asc]),
                    c_std=r.c_std.reshape(sig.size, n_rep).mean(axis=1))

    key = (ctx.seed, ctx.full, str(ctx.out_dir))
    if key not in _MEMO:  # shared by sec5.vicinity and sec5.small_noise (also uncached)
        _MEMO[key] = ctx.cached("sec5.vicinity", compute, sig=sig.tolist(), n=n_steps,
                                eps=eps, rep=n_rep)
    return _MEMO[key]


_MEMO: dict = {}


def _table(d, *, full=True):
    """The per-sigma table as records (reported): c_rule, c_maxMI (``full``), gap, MI loss."""
    out = []
    for s, a, b, m, q in zip(d["sigma"], d["c_rule"], d["c_max"], d["mi_max"], d["mi_rule"],
                             strict=True):
        R = functools.partial(Record, group=f"sigma={s:g}")
        out += ([R("c_rule", float(a), fmt=".4f", key=f"sigma={s:g}.c_rule"),
                 R("c_maxMI", float(b), fmt=".4f", key=f"sigma={s:g}.c_maxMI")] if full else [])
        out += [R("gap", float(a - b), fmt="+.3f", key=f"sigma={s:g}.gap"),
                R("MI loss", float(m - q), unit=" bit", fmt=".3f", key=f"sigma={s:g}.mi_loss")]
    return out


def _near(d):
    gap = d["c_rule"] - d["c_max"]
    loss = d["mi_max"] - d["mi_rule"]
    return gap, loss, (np.abs(gap) <= GAP) & (loss <= MI_LOSS)


def _numerics(d):
    """The library's own consistency as records: exact ascent = mi_maximum, rule = its
    eps -> 0 limit (``adiab <= 3e-3 + 4 SE`` at every sigma as the largest excess <= 0)."""
    adiab = np.abs(d["c_rule"] - d["c_adiab"])
    return [Record("exact ascents converged", bool(np.all(d["converged"])), "true",
                   key="ascents_converged"),
            Record("exact ascent vs mi_maximum: max |dc|",
                   float(np.max(np.abs(d["c_max"] - d["c_ref"]))), "<", 1e-5, fmt=".1e",
                   basis="exact maximum: ascent vs mi_maximum", key="ascent_vs_mi_maximum"),
            Record("running rule vs its eps -> 0 limit (2c E[x tanh cx] = 1 under the exact "
                   "stationary density): max |dc|", float(adiab.max()), fmt=".1e",
                   key="rule_vs_limit"),
            Record("largest |dc| - (3e-3 + 4 SE)", float(np.max(adiab - (3e-3 + 4 * d["se"]))),
                   "<=", 0, fmt="+.1e", basis="rule vs its eps -> 0 limit within 3e-3 + 4 SE",
                   key="rule_vs_limit_excess")]


def _tolerance(records, consistency):
    return (f"{tolerance_text(records)}; library routes (else failed): "
            f"{tolerance_text(consistency)}")


def _crossing_from(sig, y, level):
    """Smallest sigma above which ``y <= level`` on the rest of the grid, interpolated
    linearly between the last grid point above ``level`` and the next (None if never)."""
    bad = np.flatnonzero(y > level)
    if not bad.size:
        return float(sig[0])
    j = bad[-1]
    if j == len(sig) - 1:
        return None
    return float(np.interp(level, [y[j + 1], y[j]], [sig[j + 1], sig[j]]))


def sigma_from(d):
    """sigma from which both vicinity criteria hold (interpolated), or None."""
    gap, loss, _ = _near(d)
    a = _crossing_from(d["sigma"], np.abs(gap), GAP)
    b = _crossing_from(d["sigma"], loss, MI_LOSS)
    return None if a is None or b is None else max(a, b)


@check("sec5.vicinity", kind="claim")
def sec5_vicinity(ctx):
    d = _vicinity(ctx)
    gap, loss, near = _near(d)
    sig = d["sigma"]
    plt = pyplot()
    path, rel = ctx.figure_path("sec5_vicinity.png")
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    ax.errorbar(sig, d["c_rule"], yerr=d["c_std"], fmt="o-",
                label="rule (30): long-run mean of c (+- sd of c)")
    ax.plot(sig, d["c_max"], "s-", label="maximum of the exact MI")
    ax.axhline(1.191049, color="k", ls=":", lw=0.8, label=f"{C_PRINTED} (sigma -> 0)")
    ax.axvline(SIGMA, color="r", ls=":", lw=0.8)
    ax.set_xlabel("sigma")
    ax.set_ylabel("c")
    ax.legend(fontsize=8)
    savefig(fig, path)
    k = int(np.argmin(np.abs(sig - SIGMA)))
    here = bool(near[k])
    s_from = smallest_above(sig, np.where(near, 0.0, 1.0), 0.5)
    s_interp = sigma_from(d)
    R = functools.partial(Record, group=f"sigma = {sig[k]:g}", fmt=".4f")
    records = [R("c_rule", float(d["c_rule"][k]), key="paper_sigma.c_rule"),
               R("exact MI maximum at c", float(d["c_max"][k]), key="paper_sigma.c_maxMI"),
               # |gap| <= GAP as the interval [-GAP, GAP] (the vicinity of _near)
               R("gap", float(gap[k]), "in", (-GAP, GAP), fmt="+.3f", key="paper_sigma.gap",
                 basis=f"vicinity at sigma = {SIGMA}: gap in c"),
               R("MI lost", float(loss[k]), "<=", MI_LOSS, unit=" bit", fmt=".3f",
                 key="paper_sigma.mi_lost", basis="MI lost by stopping there")]
    both = s_from is not None and s_interp is not None
    if both:
        R = functools.partial(Record, group="vicinity holds for every larger sigma from")
        records += [R("grid sigma", s_from, fmt="g", key="sigma_from_grid"),
                    R("interpolated", s_interp, fmt=".3f", key="sigma_from")]
    consistency = _numerics(d)
    return measured(
        records + _table(d), met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        consistency=consistency,
        claim="the rule drives c into the vicinity of the maximum mutual information "
              f"(at the paper's noise sigma = {SIGMA})",
        tolerance=_tolerance(records, consistency),
        artefacts=(rel,),
        message=("" if both else "The vicinity holds at no sigma from which it holds for "
                                 "all larger ones. ")
        + ("Same finding as sec5.bifurcation (the rule's stationary point lies about "
                 "0.13 above the MI maximum), here in the model; not an independent "
                 "contradiction. "
                 f"The learned c rises slowly with sigma ({d['c_rule'][0]:.3f} at sigma = "
                 f"{sig[0]:g} -> {d['c_rule'][-1]:.3f} at {sig[-1]:g}) while the MI maximum "
                 f"moves from {d['c_max'][0]:.3f} to {d['c_max'][-1]:.3f}."),
        values={**{k2: np.asarray(v).tolist() for k2, v in d.items()},
                "sigma_from_grid": s_from, "sigma_from": s_interp,
                "same_finding_as": "sec5.bifurcation",
                "near_at_paper_sigma": here})


@check("sec5.vicinity.moderate", kind="claim")
def sec5_vicinity_moderate(ctx):
    d = _vicinity(ctx)
    gap, loss, near = _near(d)
    sig = d["sigma"]
    moderate = sig <= MODERATE + 1e-12
    where = sig[near & moderate]
    s_interp = sigma_from(d)
    holds = (f"the vicinity holds for sigma >~ {s_interp:.2f} (interpolated); whether that "
             "is 'moderate' is left to the reader"
             if s_interp is not None else "the vicinity holds at no sigma of the grid")
    records = [Record(f"grid sigmas <= {MODERATE} where it holds", int(where.size), ">", 0,
                      fmt="d", key="n_sigma_near",
                      basis=f"the vicinity criterion met at some sigma <= {MODERATE} of the "
                            "grid")]
    consistency = _numerics(d)
    return measured(
        records + _table(d, full=False), met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        consistency=consistency,
        claim="this might be appropriate for some moderate noise",
        preface=(f"{holds}; vicinity (|gap| <= {GAP}, MI loss <= {MI_LOSS} bit) holds for "
                 f"sigma in {where.tolist()} of the moderate range sigma <= {MODERATE} "
                 f"(grid {sig[moderate].tolist()})"),
        tolerance=_tolerance(records, consistency),
        values={"sigma_near": where.tolist(), "gap": gap.tolist(), "loss": loss.tolist(),
                "sigma_from": s_interp})


@check("sec5.small_noise", kind="claim")
def sec5_small_noise(ctx):
    from predinfo_theory import learning_rule_fixed_point

    d = _vicinity(ctx)
    gap = d["c_rule"] - d["c_max"]
    sig = d["sigma"]
    big = gap > GAP
    # sigma below which the gap exceeds GAP: linear interpolation at the first crossing
    k = int(np.argmax(~big)) if (~big).any() else sig.size
    if 0 < k < sig.size:
        s_cross = float(np.interp(GAP, [gap[k], gap[k - 1]], [sig[k], sig[k - 1]]))
    else:
        s_cross = float("nan")
    c_star, _ = learning_rule_fixed_point()
    # k >= 2 (below k the gap exceeds GAP by k's definition): the two smallest sigma
    basis = f"gap > {GAP} in c for the two smallest sigma at least (and below the crossing)"
    records = [
        Record(f"sigma below which the gap c_rule - c_maxMI exceeds {GAP} (interpolated)",
               s_cross, fmt=".3f", key="sigma_cross"),
        Record(f"gap at sigma = {sig[0]:g}", float(gap[0]), ">", GAP, fmt="+.3f", basis=basis,
               key="gap_smallest_sigma"),
        Record(f"gap at sigma = {sig[1]:g}", float(gap[1]), ">", GAP, fmt="+.3f", basis=basis,
               key="gap_second_sigma"),
        Record(f"gap at sigma = {sig[0]:g} - (c* - 1 = {c_star - 1:.3f})",
               float(gap[0] - (c_star - 1.0)), "abs<", float(0.02 + 2 * sig[0]), fmt="+.3f",
               basis=f"small-sigma gap within 0.02 + 2 sigma of c* - 1 (the rule stops at "
                     f"{C_PRINTED} while the MI maximum tends to the BP c = 1)",
               key="gap_vs_limit")]
    return measured(
        records + _table(d), met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="(the rule) is not correct if the noise is small",
        values={"sigma_cross": s_cross, "gap": gap.tolist(), "sigma": sig.tolist()})


# ------------------------------------------------------------------------ eps influence
def _eps_runs(ctx):
    from predinfo_theory import learn_map

    eps = np.array([3e-3, 1e-3, 3e-4])
    c0 = np.array([0.8, 1.6])
    sigmas = np.array([0.02, SIGMA, 0.2])
    n_steps = 300_000 if not ctx.full else 3_000_000

    def compute():
        E = np.repeat(eps, 2 * 2)
        C0 = np.tile(np.repeat(c0, 2), eps.size)
        r = learn_map(C0, SIGMA, n_steps, eps=E, x0=0.5, decimate=10, rng=ctx.rng("eps"),
                      progress=False)
        rs = learn_map(np.repeat(c0, sigmas.size), np.tile(sigmas, c0.size), 20_000,
                       eps=3e-3, x0=0.5, decimate=10, rng=ctx.rng("eps-sig"),
                       progress=False)
        return dict(eps=E, c0=C0, t=r.t, c=r.c_trace, mean=r.c_mean, std=r.c_std,
                    st=rs.t, sc=rs.c_trace, s_c0=np.repeat(c0, sigmas.size),
                    s_sigma=np.tile(sigmas, c0.size))

    return ctx.cached("sec5.eps_speed", compute, n=n_steps)


@check("sec5.eps_speed", paper_ref="Sec. 5, App. A.4", kind="claim")
def sec5_eps_speed(ctx):
    d = _eps_runs(ctx)
    eps, c0, mean = d["eps"], d["c0"], d["mean"]
    # time to get 90% of the way from c0 to the long-run mean
    t_reach = np.array([d["t"][np.argmax(np.abs(d["c"][:, j] - mean[j])
                                         <= 0.1 * abs(c0[j] - mean[j]))]
                        for j in range(eps.size)])
    levels = np.unique(eps)[::-1]
    m_by = np.array([mean[eps == e].mean() for e in levels])
    se_by = np.array([mean[eps == e].std(ddof=1) / np.sqrt((eps == e).sum()) for e in levels])
    tau = np.array([(t_reach * eps)[eps == e].mean() for e in levels])
    spread = float(m_by.max() - m_by.min())
    tol = 0.002 + 3 * float(se_by.max())
    tau_ratio = float(tau.max() / tau.min())
    records = []
    for e, m, se, t in zip(levels, m_by, se_by, tau, strict=True):
        R = functools.partial(Record, group=f"eps={e:g}")
        records += [R("<c>", float(m), fmt=".4f", key=f"eps={e:g}.c_mean"),
                    R("SE", float(se), fmt=".1e", key=f"eps={e:g}.se"),
                    R("eps*t_reach", float(t), fmt=".2f", key=f"eps={e:g}.eps_t_reach")]
    same = Record("spread of <c> over eps", spread, "<=", tol, fmt=".4f", key="spread",
                  basis="0.002 + 3 SE (the largest SE over eps)")
    scales = Record("eps * t_reach max/min", tau_ratio, "<=", 1.5, fmt=".2f", key="tau_ratio",
                    basis="eps t_reach constant within a factor")
    plt = pyplot()
    path, rel = ctx.figure_path("sec5_learning_traces.png")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for j in range(eps.size):
        axes[0].plot(d["t"] * eps[j], d["c"][:, j], lw=0.7, color=f"C{list(levels).index(eps[j])}",
                     label=f"eps={eps[j]:g}" if j % 4 == 0 else None)
    axes[0].set_xlim(0, 20)
    axes[0].set_xlabel("eps * t")
    axes[0].set_ylabel("c")
    axes[0].set_title(f"sigma = {SIGMA}, c0 = 0.8 / 1.6")
    axes[0].legend(fontsize=8)
    for j in range(d["s_c0"].size):
        axes[1].plot(d["st"], d["sc"][:, j], lw=0.7,
                     color=f"C{list(np.unique(d['s_sigma'])).index(d['s_sigma'][j])}",
                     label=f"sigma={d['s_sigma'][j]:g}" if d["s_c0"][j] == d["s_c0"][0] else None)
    axes[1].set_xlabel("t")
    axes[1].set_title("eps = 3e-3, c0 = 0.8 / 1.6")
    axes[1].legend(fontsize=8)
    savefig(fig, path)
    return measured(
        [*records, same, scales], met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="eps may be kept constant since it influences only the learning speed",
        preface=f"sigma = {SIGMA}, c0 in {{0.8, 1.6}}",
        artefacts=(rel,),
        message=(f"The learned value {'does not depend' if same.holds else 'DEPENDS'} on "
                 f"eps (spread {spread:.4f} vs {tol:.4f}); the time to learn "
                 f"{'scales' if scales.holds else 'does NOT scale'} as 1/eps (eps t_reach "
                 f"within a factor {tau_ratio:.2f}). Only constant eps is tested here; eps "
                 "of eq. (34) taken at the current state moves the endpoint (row "
                 "A.4.eps_direction gives both, from the exact stationary density): the "
                 "claim holds exactly only with eps taken at the fixed point."),
        values={"eps": levels.tolist(), "c_mean": m_by.tolist(), "eps_t_reach": tau.tolist(),
                "c_std": [float(d["std"][eps == e].mean()) for e in levels]})
