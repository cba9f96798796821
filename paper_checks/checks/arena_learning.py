"""Rule (30) run on the robot (Sec. 5 with Sec. 4): where it stops, and what that is worth.

:func:`predinfo_theory.learn_arena` runs the rule in the closed loop of the arena robot;
where it ends is judged against the rule's stationary point 1.191, against the robot's
exploration (the fixed-gain sweep of :mod:`paper_checks.checks._arena_sweep`: spatial
entropy, deadlocks) and against the experiment's effective bifurcation point.
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks.learning_loop import GAP
from paper_checks.records import Record, measured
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
    k115 = int(np.argmin(np.abs(gains - 1.15)))
    sweep = functools.partial(Record, group=f"fixed-gain sweep ({S.size_text(ctx, sw)})")
    records = [
        Record("long-run c", c_end, fmt=".3f", key="c_learned", group=size),
        sweep("spatial-entropy maximum", h_max, unit=" bit", fmt=".2f", key="h_max"),
        sweep("at c_S", c_s, fmt=".3f", key="c_spatial_max"),
        sweep("u", u_s, fmt=".3f", key="u_spatial"),
        sweep("learned c - c_S", c_end - c_s, "in", (-GAP, GAP), fmt="+.3f",
              key="c_learned_minus_c_spatial",
              basis="the learned c near the spatial-entropy maximum c_S"),
        sweep("spatial entropy at the learned c", h_at, unit=" bit", fmt=".2f", key="h_at"),
        sweep("its fraction of the maximum", h_at / h_max, ">=", H_FRACTION, fmt=".0%",
              key="h_fraction", basis="spatial entropy near its best, sweep interpolated"),
        sweep("deadlocked at the learned c", S.interp(c_end, gains, dead_c), "<", DEADLOCK,
              fmt=".0%", key="deadlock_at_learned", basis="rarely deadlocked, sweep interpolated"),
        sweep(f"at c = {gains[k115]:g}", float(dead_c[k115]), fmt=".0%",
              key="deadlock_c1.15"),
        Record(f"spatial entropy measured over {n_eval} steps at the learned c",
               float(np.mean(d["h"])), unit=" bit", fmt=".2f", key="h_learned_measured")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the rule (30), run on the robot, drives c into the working regime of the "
              "experiments, where the robot explores best (Sec. 5 with Fig. 3)",
        message=f"Same finding as sec5.bifurcation (the rule stops near {C_PRINTED}, about "
                "0.13 above the MI maximum), seen in the arena; not an independent "
                f"contradiction. Whether the rule stops at {C_PRINTED} on the robot is judged "
                "in sec5.arena.stationary.",
        values={"same_finding_as": "sec5.bifurcation"})


@check("sec5.arena.stationary", kind="claim")
def sec5_arena_stationary(ctx):
    from predinfo_theory import learning_rule_fixed_point

    d, _, size, _ = _learned(ctx)
    c_star, _ = learning_rule_fixed_point()
    c_end = float(np.mean(d["c_mean"]))
    records = [Record("long-run mean c", c_end, fmt=".4f", key="c_learned"),
               Record("stationary point", c_star, fmt=".4f", key="c_star"),
               Record("long-run mean c - stationary point", c_end - c_star, "in", (-GAP, GAP),
                      fmt="+.4f", key="c_learned_minus_c_star",
                      basis="the rule stops at its stationary point")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim=f"learning stops at c = {C_PRINTED} (the rule's stationary point, here on the robot)",
        preface=f"{size}, final c {np.round(d['c_final'], 4).tolist()}",
        values={"contact_fraction": np.asarray(d["contact"]).tolist()})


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
    exp = functools.partial(Record, fmt=".3f", group="effective bifurcation point of our arena "
                            f"experiment (MI maximum, {S.size_text(ctx, sw)})")
    model = functools.partial(Record, fmt=".4f", group=f"the model at sigma = {SIGMA}")
    records = [
        Record("stationary point", c_star, fmt=".4f", key="c_star"),
        exp("c_MI", c_mi, key="c_mi_experiment"),
        exp("u", u_mi, key="u"),
        exp("stationary point - c_MI", c_star - c_mi, "in", (-tol, tol), fmt="+.3f",
            key="c_star_minus_c_mi_experiment",
            basis=f"|{C_PRINTED} - c_MI(experiment)| <= {GAP} + 2u: the vicinity criterion "
                  "of sec5.vicinity, widened by the argmax uncertainty"),
        Record(f"the paper's own experiment: stationary point - {C_MI}", c_star - C_MI,
               fmt="+.3f", key="c_star_minus_c_mi_paper"),
        model("MI maximum", c_model, key="c_mi_model"),
        model("stationary point - MI maximum", c_star - c_model, fmt="+.3f",
              key="c_star_minus_c_mi_model"),
        model("bimodal onset", onset, key="bimodal_onset")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim=f"c = {C_PRINTED} is in the region of the effective bifurcation point (dependent on "
              "the noise) found in the experiments",
        message=(f"ONE FINDING, shared with sec5.vicinity and sec5.arena (which refer to it): "
                 f"the rule's stationary point {c_star:.3f} lies about "
                 f"{c_star - c_model:.2f} above the MI maximum ({c_model:.3f} in the model at "
                 f"sigma = {SIGMA}). The 'effective bifurcation point' was defined in Sec. 2.4, "
                 f"which is lost; the paper's own experimental maximum {C_MI} is already "
                 f"{c_star - C_MI:.3f} from {c_star:.3f}; by sec5.small_noise sigma = {SIGMA} "
                 "is itself 'small noise', where the paper says the rule 'is not correct'; and "
                 "the paper never reports running the rule on the robot (the claim is implied), "
                 "while its Fig. 4 shows the robot deadlocked at c = 1.15, which supports the "
                 "finding."))
