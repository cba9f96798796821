"""Checks of the learning rule running online (Sec. 5): map, exact gradient and arena.

Rule (30) runs on the noisy tanh map (:func:`predinfo_theory.learn_map`); where it ends up
is compared with the maximum of the exact MI (:func:`predinfo_theory.exact_gradient_ascent`,
cross-checked with :func:`predinfo_theory.mi_maximum`); the rule on the robot is in
:mod:`paper_checks.checks.arena_learning`.  Computations are cached by input; plotting
is separate (Agg backend).
"""

from __future__ import annotations

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._common import judged as _judged
from paper_checks.checks._common import smallest_above
from paper_checks.plotting import pyplot, savefig
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_PRINTED = paper.value("c_learned")  # stationary c of rule (30), Sec. 5

GAP = 0.05  # "vicinity" / "region": |c_learned - c_maxMI| below this (in c)
MI_LOSS = 0.05  # ... and the MI lost by stopping there below this many bits
MODERATE = 0.2  # "moderate noise": sigma up to a fifth of the sensor range's half-width


def _plt():
    return pyplot()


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
    plt = _plt()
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
    ok = bool(np.all(err < 1e-4)) and abs(round(c_star, 3) - C_PRINTED) < 1e-12
    rows = ", ".join(f"eps={e:g}: {err[i].max():.1e}" for i, e in enumerate(d["eps"]))
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim=f"the stationary point c = {C_PRINTED} (1 = 2cx^2, x = tanh cx) of rule (30)",
        observed=f"learn_map, sigma = 0, x0 = 0.5, 60/eps steps, c0 in {{0.8, 1.6}}: "
                 f"max |c_final - {c_star:.8f}|: {rows}",
        tolerance="1e-4 for every eps", artefacts=(rel,),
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


def _table(d):
    return "; ".join(f"sigma={s:g}: c_rule={a:.4f}, c_maxMI={b:.4f}, gap={a - b:+.3f}, "
                     f"MI loss={m - q:.3f} bit"
                     for s, a, b, m, q in zip(d["sigma"], d["c_rule"], d["c_max"],
                                              d["mi_max"], d["mi_rule"], strict=True))


def _near(d):
    gap = d["c_rule"] - d["c_max"]
    loss = d["mi_max"] - d["mi_rule"]
    return gap, loss, (np.abs(gap) <= GAP) & (loss <= MI_LOSS)


def _numerics_ok(d):
    """The library's own consistency: exact ascent = mi_maximum, rule = its eps -> 0 limit."""
    cross = float(np.max(np.abs(d["c_max"] - d["c_ref"])))
    adiab = np.abs(d["c_rule"] - d["c_adiab"])
    ok = bool(np.all(d["converged"])) and cross < 1e-5 and bool(
        np.all(adiab <= 3e-3 + 4 * d["se"]))
    text = (f"exact ascent vs mi_maximum: max |dc| = {cross:.1e}; running rule vs its eps -> 0 "
            f"limit (2c E[x tanh cx] = 1 under the exact stationary density): max |dc| = "
            f"{adiab.max():.1e} ({'consistent' if ok else 'INCONSISTENT'})")
    return ok, text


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
    plt = _plt()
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
    ok_num, num_text = _numerics_ok(d)
    k = int(np.argmin(np.abs(sig - SIGMA)))
    here = bool(near[k])
    s_from = smallest_above(sig, np.where(near, 0.0, 1.0), 0.5)
    s_interp = sigma_from(d)
    status = _judged(here, consistent=ok_num)
    return Outcome(
        status, claim="the rule drives c into the vicinity of the maximum mutual information "
                      f"(at the paper's noise sigma = {SIGMA})",
        observed=(f"sigma = {sig[k]:g}: c_rule = {d['c_rule'][k]:.4f}, exact MI maximum at "
                  f"c = {d['c_max'][k]:.4f}, gap {gap[k]:+.3f}, MI lost "
                  f"{loss[k]:.3f} bit ({'near' if here else 'NOT near'}); vicinity holds "
                  + (f"for every sigma >= {s_from:g} of the grid (interpolated: from sigma "
                     f"= {s_interp:.3f})" if s_from is not None and s_interp is not None
                     else "at no sigma from which it holds for all larger ones")
                  + f"; {_table(d)}; {num_text}"),
        tolerance=f"|gap| <= {GAP} in c and MI loss <= {MI_LOSS} bit at sigma = {SIGMA};"
                  " exact maximum to 1e-5 and rule vs eps -> 0 limit within 3e-3 + 4 SE (else "
                  "failed)",
        artefacts=(rel,),
        message=("Same finding as sec5.bifurcation (the rule's stationary point lies about "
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
    ok_num, num_text = _numerics_ok(d)
    status = _judged(bool(where.size), consistent=ok_num)
    s_interp = sigma_from(d)
    holds = (f"the vicinity holds for sigma >~ {s_interp:.2f} (interpolated); whether that "
             "is 'moderate' is left to the reader"
             if s_interp is not None else "the vicinity holds at no sigma of the grid")
    return Outcome(
        status, claim="this might be appropriate for some moderate noise",
        observed=(f"{holds}; vicinity (|gap| <= {GAP}, MI loss <= {MI_LOSS} bit) holds for "
                  f"sigma in {where.tolist()} of the moderate range sigma <= {MODERATE} "
                  f"(grid {sig[moderate].tolist()}); " + "; ".join(
                      f"sigma={s:g}: gap {g:+.3f}, loss {q:.3f} bit"
                      for s, g, q in zip(sig, gap, loss, strict=True)) + f"; {num_text}"),
        tolerance=f"the vicinity criterion met at some sigma <= {MODERATE} of the grid",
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
    limit_ok = abs(gap[0] - (c_star - 1.0)) < 0.02 + 2 * sig[0]
    ok = bool(np.all(big[:k])) and k >= 2 and limit_ok
    return Outcome(
        _judged(ok),
        claim="(the rule) is not correct if the noise is small",
        observed=f"gap c_rule - c_maxMI exceeds {GAP} for sigma < {s_cross:.3f} "
                 f"(interpolated); at sigma = {sig[0]:g} the gap is {gap[0]:.3f} "
                 f"(limit c* - 1 = {c_star - 1:.3f}: "
                 f"{'within' if limit_ok else 'NOT within'} 0.02 + 2 sigma); {_table(d)}",
        tolerance=f"gap > {GAP} in c for the two smallest sigma at least and below the "
                  f"crossing; small-sigma gap within 0.02 + 2 sigma of c* - 1 (the rule stops "
                  f"at {C_PRINTED} while the MI maximum tends to the BP c = 1)",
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
    ok = spread <= tol and tau_ratio <= 1.5
    plt = _plt()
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
    rows = "; ".join(f"eps={e:g}: <c>={m:.4f} (SE {s:.1e}), eps*t_reach={t:.2f}"
                     for e, m, s, t in zip(levels, m_by, se_by, tau, strict=True))
    return Outcome(
        _judged(ok),
        claim="eps may be kept constant since it influences only the learning speed",
        observed=f"sigma = {SIGMA}, c0 in {{0.8, 1.6}}: {rows}; spread of <c> over eps "
                 f"{spread:.4f}; eps * t_reach constant within a factor {tau_ratio:.2f}",
        tolerance=f"spread of <c> <= {tol:.4f} (0.002 + 3 SE); eps t_reach within a factor 1.5",
        artefacts=(rel,),
        message=(f"The learned value {'does not depend' if spread <= tol else 'DEPENDS'} on "
                 f"eps (spread {spread:.4f} vs {tol:.4f}); the time to learn "
                 f"{'scales' if tau_ratio <= 1.5 else 'does NOT scale'} as 1/eps (eps t_reach "
                 f"within a factor {tau_ratio:.2f}). Only constant eps is tested here; eps "
                 "of eq. (34) taken at the current state moves the endpoint (row "
                 "A.4.eps_direction gives both, from the exact stationary density): the "
                 "claim holds exactly only with eps taken at the fixed point."),
        values={"eps": levels.tolist(), "c_mean": m_by.tolist(), "eps_t_reach": tau.tolist(),
                "c_std": [float(d["std"][eps == e].mean()) for e in levels]})
