"""Checks of the learning rule running online (Sec. 5): map, exact gradient and arena.

Rule (30) runs on the noisy tanh map (:func:`predinfo_theory.learn_map`); where it ends up
is compared with the maximum of the exact MI (:func:`predinfo_theory.exact_gradient_ascent`,
cross-checked with :func:`predinfo_theory.mi_maximum`), and the rule is run in the arena
robot (:func:`predinfo_theory.learn_arena`).  Computations are cached by input; plotting
is separate (Agg backend).
"""

from __future__ import annotations

import numpy as np

from paper_checks import Outcome, Status, check

C_PRINTED = 1.191
GAP = 0.05  # "vicinity": |c_learned - c_maxMI| below this (in c)
MI_LOSS = 0.05  # ... and the MI lost by stopping there below this many bits


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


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

    return ctx.cached("eq30.running_rule", compute, v=1)


@check("eq30.running_rule", paper_ref="Eq. (30), Sec. 5", kind="claim")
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
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    ok = bool(np.all(err < 1e-4)) and abs(round(c_star, 3) - C_PRINTED) < 1e-12
    rows = ", ".join(f"eps={e:g}: {err[i].max():.1e}" for i, e in enumerate(d["eps"]))
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="the stationary point c = 1.191 (1 = 2cx^2, x = tanh cx) of rule (30)",
        observed=f"learn_map, sigma = 0, x0 = 0.5, 60/eps steps, c0 in {{0.8, 1.6}}: "
                 f"max |c_final - {c_star:.8f}|: {rows}",
        tolerance="1e-4 for every eps", artefacts=(rel,),
        message="Without noise the joint fixed point of (x, c) is the stationary point for any "
                "eps, so the running rule reaches it to machine precision once it has "
                "converged; eps sets the learning time only (x-axis eps t).",
        values={"eps": d["eps"].tolist(), "max_err": err.max(axis=1).tolist()})


# ------------------------------------------------------------ sec5: learned c vs MI max
def _sigmas(ctx):
    if ctx.full:
        return np.array([0.005, 0.01, 0.02, 0.04, 0.06, 0.1, 0.15, 0.2, 0.3])
    return np.array([0.01, 0.02, 0.04, 0.06, 0.1, 0.15, 0.2])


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


@check("sec5.vicinity", paper_ref="Sec. 5", kind="claim")
def sec5_vicinity(ctx):
    d = _vicinity(ctx)
    gap = d["c_rule"] - d["c_max"]
    loss = d["mi_max"] - d["mi_rule"]
    cross = float(np.max(np.abs(d["c_max"] - d["c_ref"])))
    near = (np.abs(gap) <= GAP) & (loss <= MI_LOSS)
    plt = _plt()
    path, rel = ctx.figure_path("sec5_vicinity.png")
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    ax.errorbar(d["sigma"], d["c_rule"], yerr=d["c_std"], fmt="o-",
                label="rule (30): long-run mean of c (+- sd of c)")
    ax.plot(d["sigma"], d["c_max"], "s-", label="maximum of the exact MI")
    ax.axhline(1.191049, color="k", ls=":", lw=0.8, label="1.191 (sigma -> 0)")
    ax.set_xlabel("sigma")
    ax.set_ylabel("c")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    adiab = np.abs(d["c_rule"] - d["c_adiab"])
    adiab_tol = 3e-3 + 4 * d["se"]
    ok_num = bool(np.all(d["converged"])) and cross < 1e-5 and bool(np.all(adiab <= adiab_tol))
    found = bool(near.any())
    status = Status.REPRODUCED if ok_num and found else Status.FAILED
    where = (f"vicinity (|gap| <= {GAP} and MI loss <= {MI_LOSS} bit) holds for sigma in "
             f"{d['sigma'][near].tolist()}" if found else "vicinity holds for no sigma")
    return Outcome(
        status, claim="it drives c into the vicinity of the maximum mutual information; this "
                      "might be appropriate for some moderate noise",
        observed=f"{where}; {_table(d)}; exact ascent vs mi_maximum: max |dc| = {cross:.1e};"
                 f" running rule vs its eps -> 0 limit (2c E[x tanh cx] = 1 under the exact "
                 f"stationary density): max |dc| = {adiab.max():.1e}",
        tolerance=f"|gap| <= {GAP} in c and MI loss <= {MI_LOSS} bit; exact maximum to 1e-5;"
                  f" rule vs eps -> 0 limit within 3e-3 + 4 SE",
        artefacts=(rel,),
        message="The learned c rises slowly with sigma (1.191 -> 1.24) while the MI maximum "
                "moves from 1 towards 1.25 and beyond; they meet only at fairly large noise. "
                "At the paper's sigma = 0.06 the map's gap is about 0.14 in c.",
        values={k: np.asarray(v).tolist() for k, v in d.items()})


@check("sec5.small_noise", paper_ref="Sec. 5", kind="claim")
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
        Status.REPRODUCED if ok else Status.FAILED,
        claim="(the rule) is not correct if the noise is small",
        observed=f"gap c_rule - c_maxMI exceeds {GAP} for sigma < {s_cross:.3f} "
                 f"(interpolated); at sigma = {sig[0]:g} the gap is {gap[0]:.3f} "
                 f"(limit c* - 1 = {c_star - 1:.3f}: the rule stops at 1.191 while the MI "
                 f"maximum tends to the BP c = 1); {_table(d)}",
        tolerance=f"gap > {GAP} in c below the crossing; small-sigma gap within "
                  f"0.02 + 2 sigma of c* - 1",
        message="Small noise: the rule's stationary point 1.191 lies well above the MI "
                "maximum (which approaches the BP), so the rule misses it.",
        values={"sigma_cross": s_cross, "gap": gap.tolist(), "sigma": sig.tolist()})


# ------------------------------------------------------------------------ eps influence
def _eps_runs(ctx):
    from predinfo_theory import learn_map

    eps = np.array([3e-3, 1e-3, 3e-4])
    c0 = np.array([0.8, 1.6])
    sigmas = np.array([0.02, 0.06, 0.2])
    n_steps = 300_000 if not ctx.full else 3_000_000

    def compute():
        E = np.repeat(eps, 2 * 2)
        C0 = np.tile(np.repeat(c0, 2), eps.size)
        r = learn_map(C0, 0.06, n_steps, eps=E, x0=0.5, decimate=10, rng=ctx.rng("eps"),
                      progress=False)
        rs = learn_map(np.repeat(c0, sigmas.size), np.tile(sigmas, c0.size), 20_000,
                       eps=3e-3, x0=0.5, decimate=10, rng=ctx.rng("eps-sig"),
                       progress=False)
        return dict(eps=E, c0=C0, t=r.t, c=r.c_trace, mean=r.c_mean, std=r.c_std,
                    st=rs.t, sc=rs.c_trace, s_c0=np.repeat(c0, sigmas.size),
                    s_sigma=np.tile(sigmas, c0.size))

    return ctx.cached("sec5.eps_speed", compute, n=n_steps, v=1)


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
    axes[0].set_title("sigma = 0.06, c0 = 0.8 / 1.6")
    axes[0].legend(fontsize=8)
    for j in range(d["s_c0"].size):
        axes[1].plot(d["st"], d["sc"][:, j], lw=0.7,
                     color=f"C{list(np.unique(d['s_sigma'])).index(d['s_sigma'][j])}",
                     label=f"sigma={d['s_sigma'][j]:g}" if d["s_c0"][j] == d["s_c0"][0] else None)
    axes[1].set_xlabel("t")
    axes[1].set_title("eps = 3e-3, c0 = 0.8 / 1.6")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    rows = "; ".join(f"eps={e:g}: <c>={m:.4f} (SE {s:.1e}), eps*t_reach={t:.2f}"
                     for e, m, s, t in zip(levels, m_by, se_by, tau, strict=True))
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="eps may be kept constant since it influences only the learning speed",
        observed=f"sigma = 0.06, c0 in {{0.8, 1.6}}: {rows}; spread of <c> over eps "
                 f"{spread:.4f}; eps * t_reach constant within a factor {tau_ratio:.2f}",
        tolerance=f"spread of <c> <= {tol:.4f} (0.002 + 3 SE); eps t_reach within a factor 1.5",
        artefacts=(rel,),
        message="The learned value does not depend on eps (within the statistical error); "
                "the time to learn scales as 1/eps and the fluctuations of c as sqrt(eps).",
        values={"eps": levels.tolist(), "c_mean": m_by.tolist(), "eps_t_reach": tau.tolist(),
                "c_std": [float(d["std"][eps == e].mean()) for e in levels]})


# ----------------------------------------------------------------------------- arena
@check("sec5.arena", paper_ref="Sec. 5 (with Sec. 4, Fig. 3)", kind="claim")
def sec5_arena(ctx):
    from predinfo_theory import learn_arena, learning_rule_fixed_point
    from predinfo_theory.arena import run

    c_star, _ = learning_rule_fixed_point()

    n_learn, n_eval, n_rob = (100_000, 100_000, 2) if ctx.full else (3000, 3000, 1)
    grid = np.array([0.8, 1.0, 1.075, 1.15, 1.3])

    def compute():
        r = learn_arena(1.0, 0.06, n_learn, eps=3e-3, n_chains=n_rob, rng=ctx.rng("arena"),
                        entropy_steps=n_eval, progress=False)
        sweep = run(grid, 0.06, n_eval, n_chains=n_rob, rng=ctx.rng("arena-sweep"),
                    record_sensors=False, record_poses=False, progress=False)
        return dict(t=r.t, c=r.c_trace, c_final=r.c_final, c_mean=r.c_mean,
                    h=r.spatial_entropy, h_sweep=sweep.spatial_entropy(10).mean(axis=-1),
                    contact=r.contact_fraction)

    d = ctx.cached("sec5.arena", compute, n=n_learn, m=n_eval, r=n_rob, v=1)
    h_sweep, h = d["h_sweep"], float(np.mean(d["h"]))
    c_end = float(np.mean(d["c_mean"]))
    best = float(grid[int(np.argmax(h_sweep))])
    interp = float(np.interp(c_end, grid, h_sweep))
    ok = abs(c_end - c_star) <= GAP
    sweep_txt = ", ".join(f"c={c:g}: {v:.2f}" for c, v in zip(grid, h_sweep, strict=True))
    return Outcome(
        Status.REPRODUCED if ok else Status.FAILED,
        claim="learning stops at c = 1.191, in the region of the effective bifurcation point "
              "found in the experiments (rule 30 run on the robot; Sec. 5 with Fig. 3)",
        observed=f"learn_arena ({n_rob} robot(s), {n_learn} steps, eps = 3e-3, sigma = 0.06, "
                 f"shared c): long-run c = {c_end:.3f} (from 1.0); spatial entropy at c_final "
                 f"{h:.2f} bit vs fixed-c sweep ({n_eval} steps) {sweep_txt} "
                 f"(sweep maximum at c = {best:g}, {c_end - best:+.3f} from the learned c; "
                 f"sweep interpolated at the learned c {interp:.2f})",
        tolerance=f"|c_learned - {c_star:.4f}| <= {GAP}; spatial entropies measured (short "
                  "runs in the fast variant are far from converged: Fig. 3 needs ~1e5 steps)",
        message="Status from where the rule ends on the robot (the map's stationary point "
                "1.191 carries over when the wheel rates follow the motor values).  The "
                "spatial entropy there is compared with the fixed-gain sweep, whose maximum "
                "(Fig. 3: c ~ 1.07) lies below the learned c, as on the map at sigma = 0.06.",
        values={"c_learned": c_end, "h_learned": h, "grid": grid.tolist(),
                "h_sweep": h_sweep.tolist(), "contact_fraction": d["contact"].tolist()})
