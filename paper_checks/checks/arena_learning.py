"""Rule (30) run on the robot (Sec. 5 with Sec. 4): where it stops, and what that is worth.

:func:`predinfo_theory.learn_arena` runs the rule in the closed loop of the arena robot;
where it ends is judged against the rule's stationary point 1.191, against the robot's
exploration (the fixed-gain sweep of :mod:`paper_checks.checks._arena_sweep`: spatial
entropy, deadlocks) and against the experiment's effective bifurcation point.
"""

from __future__ import annotations

import numpy as np

from paper_checks import Outcome, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._common import judged as _judged
from paper_checks.checks.learning_loop import GAP
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
C_PRINTED = paper.value("c_learned")  # stationary c of rule (30), Sec. 5

H_FRACTION = 0.8  # exploration "near its best": spatial entropy >= this x its maximum
DEADLOCK = 0.2  # ... and deadlocked less than this fraction of the time


# ----------------------------------------------------------------------------- arena
def _learned(ctx):
    """Rule (30) run on the robot (cached), and the fixed-gain Fig. 3 sweep beside it."""
    from predinfo_theory import learn_arena

    n_learn, n_eval, n_rob = (100_000, 100_000, 2) if ctx.full else (3000, 3000, 1)

    def compute():
        r = learn_arena(1.0, SIGMA, n_learn, eps=3e-3, n_chains=n_rob,
                        rng=ctx.rng("arena"), entropy_steps=n_eval, progress=False)
        return dict(t=r.t, c=r.c_trace, c_final=r.c_final, c_mean=r.c_mean,
                    h=r.spatial_entropy, contact=r.contact_fraction)

    d = ctx.cached("sec5.arena", compute, n=n_learn, m=n_eval, r=n_rob)
    size = (f"learn_arena ({n_rob} robot(s), {n_learn} steps, eps = 3e-3, sigma = {SIGMA}, from "
            "c = 1.0)")
    return d, S.sweep(ctx), size, n_eval


@check("sec5.arena", paper_ref="Sec. 5 (with Sec. 4, Fig. 3)", kind="claim")
def sec5_arena(ctx):

    d, sw, size, n_eval = _learned(ctx)
    gains = sw["gains"]
    c_end = float(np.mean(d["c_mean"]))
    h_c = sw["spatial"].mean(axis=1)
    dead_c = sw["deadlock"].mean(axis=1)
    c_s, u_s, _ = S.argmax_with_spread(gains, sw["spatial"], ctx.rng("fig3.argmax"))
    h_max = float(h_c.max())
    h_at = S.interp(c_end, gains, h_c)
    dead_at = S.interp(c_end, gains, dead_c)
    frac = h_at / h_max
    k115 = int(np.argmin(np.abs(gains - 1.15)))
    checks = {"near the spatial-entropy maximum": abs(c_end - c_s) <= GAP,
              f"spatial entropy >= {H_FRACTION} of its maximum": frac >= H_FRACTION,
              f"deadlocked < {DEADLOCK} of the time": dead_at < DEADLOCK}
    ok = all(checks.values())
    return Outcome(
        _judged(ok),
        claim="the rule (30), run on the robot, drives c into the working regime of the "
              "experiments, where the robot explores best (Sec. 5 with Fig. 3)",
        observed=(f"{size}: long-run c = {c_end:.3f}; fixed-gain sweep ({S.size_text(ctx, sw)})"
                  f": spatial-entropy maximum {h_max:.2f} bit at c = {c_s:.3f} +- {u_s:.3f} "
                  f"({c_end - c_s:+.3f} from the learned c); at the learned c the sweep's "
                  f"spatial entropy is {h_at:.2f} bit = {100 * frac:.0f} % of its maximum and "
                  f"the robot is deadlocked {100 * dead_at:.0f} % of the time (at c = 1.15: "
                  f"{100 * dead_c[k115]:.0f} %); spatial entropy measured over {n_eval} steps "
                  f"at the learned c: {float(np.mean(d['h'])):.2f} bit. Judged: "
                  + ", ".join(f"{k} {'yes' if v else 'NO'}" for k, v in checks.items())),
        tolerance=f"|c_learned - c_S| <= {GAP}, spatial entropy at c_learned >= {H_FRACTION} "
                  f"x its maximum and deadlock fraction < {DEADLOCK} (sweep interpolated)",
        message=f"Same finding as sec5.bifurcation (the rule stops near {C_PRINTED}, about "
                "0.13 above the MI maximum), seen in the arena; not an independent "
                f"contradiction. Whether the rule stops at {C_PRINTED} on the robot is judged "
                "in sec5.arena.stationary.",
        values={"same_finding_as": "sec5.bifurcation",
                "c_learned": c_end, "c_spatial_max": c_s, "h_fraction": frac,
                "deadlock_at_learned": dead_at, "deadlock_c1.15": float(dead_c[k115]),
                "h_learned_measured": float(np.mean(d["h"]))})


@check("sec5.arena.stationary", kind="claim")
def sec5_arena_stationary(ctx):
    from predinfo_theory import learning_rule_fixed_point

    d, _, size, _ = _learned(ctx)
    c_star, _ = learning_rule_fixed_point()
    c_end = float(np.mean(d["c_mean"]))
    ok = abs(c_end - c_star) <= GAP
    return Outcome(
        _judged(ok),
        claim=f"learning stops at c = {C_PRINTED} (the rule's stationary point, here on the robot)",
        observed=(f"{size}: long-run mean c = {c_end:.4f}, final "
                  f"{np.round(d['c_final'], 4).tolist()}"
                  f"; {c_end - c_star:+.4f} from the stationary point {c_star:.4f}"),
        tolerance=f"|c_learned - {c_star:.4f}| <= {GAP}",
        values={"c_learned": c_end, "c_star": c_star,
                "contact_fraction": np.asarray(d["contact"]).tolist()})


@check("sec5.bifurcation", kind="claim")
def sec5_bifurcation(ctx):
    from predinfo_theory import bimodal_onset, learning_rule_fixed_point, mi_maximum

    sw = S.sweep(ctx)
    c_star, _ = learning_rule_fixed_point()
    c_mi, u_mi, _ = S.argmax_with_spread(sw["gains"], sw["mi"].mean(axis=-1),
                                         ctx.rng("fig3.argmax"))
    c_model = mi_maximum(SIGMA).c
    onset = bimodal_onset(SIGMA)
    tol = GAP + 2 * u_mi
    ok = abs(c_star - c_mi) <= tol
    return Outcome(
        _judged(ok),
        claim=f"c = {C_PRINTED} is in the region of the effective bifurcation point (dependent on "
              "the noise) found in the experiments",
        observed=(f"stationary point {c_star:.4f}; effective bifurcation point of our arena "
                  f"experiment (MI maximum, {S.size_text(ctx, sw)}) {c_mi:.3f} +- {u_mi:.3f}: "
                  f"distance {c_star - c_mi:+.3f} ({'within' if ok else 'OUTSIDE'} "
                  f"{tol:.3f}); the paper's own experiment: {C_MI} ({c_star - C_MI:+.3f}); the "
                  f"model at sigma = {SIGMA}: MI maximum {c_model:.4f} ({c_star - c_model:+.3f}),"
                  f" bimodal onset {onset:.4f}"),
        tolerance=f"|{C_PRINTED} - c_MI(experiment)| <= {GAP} + 2u (the vicinity criterion of "
                  "sec5.vicinity, widened by the argmax uncertainty)",
        message=(f"ONE FINDING, shared with sec5.vicinity and sec5.arena (which refer to it): "
                 f"the rule's stationary point {c_star:.3f} lies about "
                 f"{c_star - c_model:.2f} above the MI maximum ({c_model:.3f} in the model at "
                 f"sigma = {SIGMA}). The 'effective bifurcation point' was defined in Sec. 2.4, "
                 f"which is lost; the paper's own experimental maximum {C_MI} is already "
                 f"{c_star - C_MI:.3f} from {c_star:.3f}; by sec5.small_noise sigma = {SIGMA} "
                 "is itself 'small noise', where the paper says the rule 'is not correct'; and "
                 "the paper never reports running the rule on the robot (the claim is implied), "
                 "while its Fig. 4 shows the robot deadlocked at c = 1.15, which supports the "
                 "finding."),
        values={"c_star": c_star, "c_mi_experiment": c_mi, "u": u_mi,
                "c_mi_model": c_model, "bimodal_onset": onset})
