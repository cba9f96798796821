"""The embodied experiment (Sec. 4, Figs. 2-4) in the numpy arena of predinfo_theory.arena.

Rows: the arena (Fig. 2); Fig. 3 split into its claims, each judged on the gain sweep of
:mod:`paper_checks.checks._arena_sweep`: a sharp MI maximum, its position (c ~ 1.07), its
coincidence with the spatial-entropy maximum, the agreement of the experiment with the
model below the peak, and the entropy curves H(X), H(X_{t+1}|X_t); the trajectories
(Fig. 4).  Our physics is a stand-in for ODE (planar rigid body, velocity servo, Coulomb
traction, frictionless impulse contacts), so a shifted optimum is a finding
(``not-reproduced``), not a failure of the check.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._common import judged as _judged
from paper_checks.plotting import (
    draw_arena,
    draw_grid,
    draw_robot,
    draw_trajectory,
    pyplot,
    savefig,
)
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2

ROUNDING = 0.005  # the paper prints c = 1.07: two decimals
AGREE_BIT = 0.05  # "nice agreement": |experiment - model| below the peak, plus 3 SE
SHARP_BIT = 0.5  # a "sharp" maximum rises this much above both ends of [0.7, 1.4]


# ------------------------------------------------------------------------------ Fig. 2
@check("fig2.arena", paper_ref="Fig. 2, Sec. 4.1", kind="figure", cost="fast")
def fig2_arena(ctx):
    from predinfo_theory.arena import Arena, RobotParams, World

    arena = Arena.paper()
    p = RobotParams()
    world = World(arena, 1, rng=ctx.rng("fig2.arena"))
    clearance = arena.clearance(*arena.start)
    extent = p.bounding_radius + p.com_offset
    plt = pyplot()
    path, rel = ctx.figure_path("fig2_arena.png")
    fig, ax = plt.subplots(figsize=(5.6, 5.6))
    draw_arena(ax, arena, margin=0.6)
    draw_grid(ax, arena, 10)
    draw_robot(ax, world, 0)
    ax.set_title("Fig. 2: arena (18 x 18, 16 boxes) and the blind robot at its start",
                 fontsize=9)
    savefig(fig, path)
    hw, hh, t = arena.half_width, arena.half_height, arena.wall_thickness
    th = float(world.pose[0][2])
    n_box, fits = len(arena.boxes), clearance > extent
    ok = n_box == 16 and fits
    return Outcome(
        Status.DEFINITION if ok else Status.FAILED,
        claim="a blind two-wheel robot in a rectangular walled arena with several obstacles, "
              "at its start (Fig. 2)",
        observed=(f"arena {2 * hw:g} x {2 * hh:g} (walls {t:g}), {n_box} boxes "
                  f"({'the 16 of' if n_box == 16 else 'NOT the 16 of'} the lpzrobots layout); "
                  f"robot at ({arena.start[0]:g}, {arena.start[1]:g}), heading {th:.2f} rad; "
                  f"start clearance {clearance:.3f} {'>' if fits else '<='} robot extent "
                  f"{extent:.3f} ({'every heading fits' if fits else 'the start collides'}). "
                  f"{p.describe()}"),
        tolerance="16 boxes as read from the lpzrobots source (ode_robots/simulations/entropy/"
                  "main.cpp) and a start clear of "
                  "every obstacle for any heading; grid lines: the 10 x 10 cells of the "
                  "spatial entropy",
        message="A modelling choice (the paper's arena is ODE's): the row checks that the code "
                "builds the layout of that lpzrobots source.  Departures: 2-D (no tumbling), "
                "body box as a "
                "capsule (corner error 0.056), wheels carry 85.6 % of the weight (rear skid), "
                "frictionless contacts.",
        artefacts=(rel,), values={"clearance": clearance, "heading": th, "n_boxes": n_box})


# ------------------------------------------------------------------------------ Fig. 3
def _plot_fig3(path, d, exact, size_text):
    plt = pyplot()
    gains = d["gains"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 10), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 2]})
    ax = axes[0]
    for ch, (lab, col) in enumerate((("left wheel", "C0"), ("right wheel", "C1"))):
        m = d["mi"][..., ch]
        ax.errorbar(gains + (ch - 0.5) * 0.004, m.mean(1), yerr=m.std(1), fmt="o-", ms=3,
                    color=col, capsize=2, lw=1, label=f"MI - experiment, {lab}")
    ax.plot(gains, d["model_mi"].mean(1), "s--", ms=3, color="C2", lw=1,
            label="MI - theory (map simulation, same run length)")
    ax.plot(exact["c"], exact["mi_bin"], "k--", lw=1, label=f"exact model, {N_BINS}-bin limit")
    ax.plot(exact["c"], exact["mi"], "k:", lw=1, label="exact model, differential MI")
    ax.axvline(S.C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("I(X_{t+1}; X_t) [bit]")
    ax.legend(fontsize=7)
    ax.set_title(f"Fig. 3, arena experiment: sigma = {S.SIGMA}, {size_text.split(' (')[0]}",
                 fontsize=9)
    ax = axes[1]
    for key, lab, col in (("h", "H(X)", "C3"), ("hc", "H(X_{t+1}|X_t)", "C4")):
        m = d[key].mean(-1)
        ax.errorbar(gains, m.mean(1), yerr=m.std(1), fmt="o-", ms=3, color=col, lw=1,
                    capsize=2, label=f"{lab} - experiment")
        ax.plot(gains, d[f"model_{key}"].mean(1), "s--", ms=3, color=col, lw=0.8,
                label=f"{lab} - map simulation")
    ax.set_ylabel("binned entropy [bit]")
    ax.legend(fontsize=7)
    ax = axes[2]
    s = d["spatial"]
    ax.errorbar(gains, s.mean(1), yerr=s.std(1), fmt="o-", ms=3, color="C5", lw=1,
                capsize=2, label="spatial entropy (10 x 10 cells)")
    ax.axvline(S.C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("spatial entropy [bit]")
    ax.set_xlabel("c")
    ax.legend(fontsize=7, loc="upper left")
    ax2 = ax.twinx()
    ax2.plot(gains, d["deadlock"].mean(1), "x:", color="0.4", lw=1)
    ax2.set_ylim(0, 1)
    ax2.set_ylabel("fraction of time deadlocked (x)", color="0.4")
    savefig(fig, path)


@check("fig3.experiment", paper_ref="Fig. 3, Sec. 4.2-4.3", kind="figure", cost="fast")
def fig3_experiment(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    path, rel = ctx.figure_path("fig3_experiment.png")
    size_text = S.size_text(ctx, d)
    _plot_fig3(path, d, S.exact_curves(gains), size_text)
    mi = d["mi"].mean(axis=(1, 2))
    i_mi = int(np.argmax(mi))
    rise = float(mi[i_mi] - max(mi[0], mi[-1]))
    interior = 0 < i_mi < len(gains) - 1
    ok = interior and rise > SHARP_BIT
    return Outcome(
        _judged(ok),
        claim="the MI between successive sensor values as a function of c shows a clear "
              "(sharp) maximum",
        observed=(f"{size_text}: MI maximum {mi[i_mi]:.3f} bit at grid c = {gains[i_mi]:g} "
                  f"({'interior' if interior else 'at an END of the grid'}), {rise:.2f} bit "
                  f"above the higher end of [{gains[0]:g}, {gains[-1]:g}] (MI "
                  f"{mi[0]:.3f} and {mi[-1]:.3f} bit there); largest penetration "
                  f"{d['penetration'].max():.4f}"),
        tolerance=f"an interior maximum of the robot-mean MI that rises > {SHARP_BIT} bit "
                  f"over both ends of the grid; its position: fig3.argmax",
        message=f"The MI is measured on the noisy sensor values the controller sees ({N_BINS} bins "
                "on [-1, 1]). Position, coincidence, model agreement and entropy curves are "
                "judged in their own rows.",
        artefacts=(rel,),
        values={"gains": gains.tolist(), "mi": mi.tolist(), "rise": rise,
                "spatial": d["spatial"].mean(axis=1).tolist(),
                "h": d["h"].mean(axis=(1, 2)).tolist(), "hc": d["hc"].mean(axis=(1, 2)).tolist(),
                "model_mi": d["model_mi"].mean(axis=1).tolist()})


def _maxima(ctx, d):
    rng = ctx.rng("fig3.argmax")
    gains = d["gains"]
    return (S.argmax_with_spread(gains, d["mi"].mean(axis=-1), rng),
            S.argmax_with_spread(gains, d["spatial"], rng))


@check("fig3.argmax", paper_ref="Fig. 3 caption, Sec. 4.3", kind="claim", cost="fast")
def fig3_argmax(ctx):
    d = S.sweep(ctx)
    (c_mi, u_mi, each_mi), _ = _maxima(ctx, d)
    off = c_mi - S.C_PAPER
    tol = 2 * u_mi + ROUNDING
    return Outcome(
        _judged(abs(off) <= tol),
        claim=f"the MI shows a clear maximum at c = {C_MI}",
        observed=(f"{S.size_text(ctx, d)}: MI argmax c = {c_mi:.3f} +- {u_mi:.3f} (per robot "
                  f"{np.round(each_mi, 3).tolist()}); offset from {C_MI}: {off:+.3f} "
                  f"({'within' if abs(off) <= tol else 'OUTSIDE'} +-{tol:.3f})"),
        tolerance=f"|c_MI - {C_MI}| <= 2u + {ROUNDING} (u = bootstrap sd over robots of the "
                  "parabola-refined argmax of the robot-mean curve, floored at a quarter grid "
                  f"step; {ROUNDING}: the printed precision)",
        message="Our physics is a stand-in for ODE: where the maximum falls is a measured "
                "property of this model.",
        values={"c_mi": c_mi, "u_mi": u_mi, "offset": off, "per_robot_mi": each_mi.tolist()})


COINCIDE_MARGIN = 0.025  # in c: one step of the paper-size gain grid near the maximum


@check("fig3.coincidence", paper_ref="Fig. 3 caption", kind="claim", cost="fast")
def fig3_coincidence(ctx):
    d = S.sweep(ctx)
    (c_mi, u_mi, _), (c_sp, u_sp, each_sp) = _maxima(ctx, d)
    diff, u = c_mi - c_sp, math.hypot(u_mi, u_sp)
    # issue 19: a fixed equivalence margin (|diff| + 2u <= MARGIN), so noisier data can only
    # make the claim harder to meet, never easier (a tolerance of 2u widened with the noise)
    ok = abs(diff) + 2 * u <= COINCIDE_MARGIN
    # shown apart only if even |diff| - 2u exceeds the margin; between the two the interval
    # straddles the margin and the data do not decide (too short a run, too few robots)
    apart = abs(diff) - 2 * u > COINCIDE_MARGIN
    verdict = "within" if ok else ("OUTSIDE" if apart else "straddling")
    return Outcome(
        _judged(ok, decided=ok or apart),
        claim="the position of the MI maximum agrees nearly exactly with the maximum of the "
              "spatial entropy",
        observed=(f"{S.size_text(ctx, d)}: MI argmax {c_mi:.3f} +- {u_mi:.3f}, spatial-entropy "
                  f"argmax {c_sp:.3f} +- {u_sp:.3f} (per robot {np.round(each_sp, 3).tolist()})"
                  f"; difference {diff:+.3f} +- {u:.3f} ({abs(diff) / u:.1f} u): |diff| + 2u = "
                  f"{abs(diff) + 2 * u:.3f}, |diff| - 2u = {abs(diff) - 2 * u:+.3f} ({verdict} "
                  f"the margin {COINCIDE_MARGIN})"),
        tolerance=f"equivalence: |c_MI - c_S| + 2u <= {COINCIDE_MARGIN} in c, u = "
                  "sqrt(u_MI^2 + u_S^2) (bootstrap over robots, as fig3.argmax); 'nearly "
                  "exactly' read as one grid step of the paper-size sweep; not-reproduced if "
                  f"|c_MI - c_S| - 2u > {COINCIDE_MARGIN}, inconclusive in between",
        message=("" if ok or apart else
                 "Inconclusive: the difference's 2u interval straddles the margin; what would "
                 "decide it: more robots or longer runs (a smaller u)."),
        values={"c_mi": c_mi, "u_mi": u_mi, "c_spatial": c_sp, "u_spatial": u_sp,
                "difference": diff, "u_difference": u, "per_robot_spatial": each_sp.tolist()})


def _below_peak(d):
    """Grid points at or below the experiment's MI maximum, and that maximum's index."""
    mi = d["mi"].mean(axis=(1, 2))
    i = int(np.argmax(mi))
    return np.arange(len(mi)) <= i, i


def _deviation(exp, mod, sel):
    """max |robot mean - model mean| over ``sel`` and its allowance AGREE_BIT + 3 SE there."""
    dev = np.abs(exp.mean(1) - mod.mean(1))[sel]
    se = np.sqrt(S.se(exp) ** 2 + S.se(mod) ** 2)[sel]
    excess = dev - (AGREE_BIT + 3 * se)
    k = int(np.argmax(excess))
    return dev, se, excess, k


@check("fig3.agreement", paper_ref="Fig. 3, Sec. 4.3", kind="claim", cost="fast")
def fig3_agreement(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    sel, i = _below_peak(d)
    exp = d["mi"].mean(axis=-1)
    dev, se, excess, k = _deviation(exp, d["model_mi"], sel)
    ok = bool(np.all(excess <= 0))
    above = np.abs(exp.mean(1) - d["model_mi"].mean(1))[~sel]
    return Outcome(
        _judged(ok),
        claim="the nice agreement of the experiment (robot's sensor MI) with the model "
              f"dynamics (white Gaussian noise, sigma = {SIGMA}) accounts for most of the "
              "empirical behaviour",
        observed=(f"{S.size_text(ctx, d)}: below the peak (c <= {gains[i]:g}) max |MI robot - "
                  f"MI map simulation| = {dev.max():.3f} bit (worst at c = {gains[sel][k]:g}: "
                  f"{dev[k]:.3f} vs allowance {AGREE_BIT + 3 * se[k]:.3f}); above the peak "
                  f"max |diff| = {above.max() if above.size else float('nan'):.3f} bit "
                  "(judged in sec4.3.faster_decay)"),
        tolerance=f"|robot - model| <= {AGREE_BIT} bit + 3 SE (robots and chains) at every "
                  "gain up to the experiment's MI maximum; model = the tanh map at sigma = "
                  f"{SIGMA} run as long, with as many chains",
        values={"max_dev_below_peak": float(dev.max()), "dev_below_peak": dev.tolist(),
                "se_below_peak": se.tolist()})


@check("fig3.entropies", paper_ref="Fig. 3, Sec. 4.3", kind="extension", cost="fast")
def fig3_entropies(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    sel, i = _below_peak(d)
    parts, ok, vals = [], True, {}
    for key, name in (("h", "H(X)"), ("hc", "H(X_{t+1}|X_t)")):
        exp = d[key].mean(axis=-1)
        dev, se, excess, k = _deviation(exp, d[f"model_{key}"], sel)
        good = bool(np.all(excess <= 0))
        ok &= good
        m = exp.mean(1)
        parts.append(f"{name}: robot from {m.min():.2f} to {m.max():.2f} bit (maximum at c = "
                     f"{gains[int(np.argmax(m))]:g}), max |robot - model| below the peak "
                     f"{dev.max():.3f} bit (worst c = {gains[sel][k]:g}, allowance "
                     f"{AGREE_BIT + 3 * se[k]:.3f}): {'agrees' if good else 'DISAGREES'}")
        vals[f"max_dev_{key}"] = float(dev.max())
    mi = d["mi"].mean(axis=-1).mean(1)
    ident = float(np.max(np.abs(d["h"].mean(-1).mean(1) - d["hc"].mean(-1).mean(1) - mi)))
    vals["identity_residual"] = ident
    return Outcome(
        _judged(ok),
        claim="the entropy of the sensor values H(X) and the conditional entropy "
              "H(X_{t+1}|X_t) (Fig. 3), as the model accounts for them",
        observed=f"{S.size_text(ctx, d)}: " + "; ".join(parts)
                 + f"; |H(X) - H(X_{{t+1}}|X_t) - MI| <= {ident:.3f} bit (plug-in, H(X) of "
                   "the marginal of X_t)",
        tolerance=f"each curve within {AGREE_BIT} bit + 3 SE of the map simulation's at every "
                  "gain up to the experiment's MI maximum",
        message="Extension (issue 19): the paper shows these curves without a statement of its "
                "own, so the row is not counted among the paper's claims; it compares them "
                "with the model as fig3.agreement does the MI.",
        values=vals)


# ------------------------------------------------------------------------------ Fig. 4
@check("fig4.trajectories", paper_ref="Fig. 4, Sec. 4.3", kind="figure", cost="fast")
def fig4_trajectories(ctx):
    from predinfo_theory.arena import Arena

    d = S.sweep(ctx)
    gains = d["gains"]
    arena = Arena.paper()
    idx = [int(np.argmin(np.abs(gains - c))) for c in S.FIG4_GAINS]
    cells = d["cells"][idx].mean(axis=1)
    rg = d["gyration"][idx].mean(axis=1)
    dist = d["distance"][idx].mean(axis=1)
    dead = d["deadlock"][idx].mean(axis=1)
    longest = d["longest"][idx].max(axis=1) * 0.01
    plt = pyplot()
    path, rel = ctx.figure_path("fig4_trajectories.png")
    fig, axes = plt.subplots(2, 2, figsize=(8, 8))
    for k, (ax, c) in enumerate(zip(axes.ravel(), S.FIG4_GAINS, strict=True)):
        draw_trajectory(ax, arena, d[f"track{k}"], lw=0.3,
                        title=f"c = {c}: {cells[k]:.0f} cells, {dist[k]:.0f} m, deadlocked "
                              f"{100 * dead[k]:.0f} %")
    fig.suptitle(f"Fig. 4: trajectories of robot 0 ({S.size_text(ctx, d)})", fontsize=8)
    savefig(fig, path)
    on_spot = rg[0] == rg.min() and rg[0] < S.CELL and cells[0] == cells.min()
    covers = int(np.argmax(cells)) == 2 and int(np.argmax(rg)) in (1, 2)
    deadlocked = dead[3] == dead.max() and dead[3] > 0.2
    ok = on_spot and covers and deadlocked
    rows = "; ".join(f"c={c}: {cells[k]:.1f} cells, radius of gyration {rg[k]:.2f} m, "
                     f"{dist[k]:.0f} m path, deadlocked {dead[k]:.3f} of the time, longest "
                     f"blocked spell {longest[k]:.0f} s" for k, c in enumerate(S.FIG4_GAINS))
    verdicts = ", ".join(f"{name} {'yes' if v else 'NO'}" for name, v in
                         (("c=0.8 on the spot", on_spot), ("c=1.075 covers", covers),
                          ("c=1.15 deadlocked", deadlocked)))
    return Outcome(
        _judged(ok),
        claim="c = 0.8 fluctuates on the spot; c = 1.075 (near the MI maximum) covers the "
              "arena; c = 1.15 is caught in deadlocks (Fig. 4)",
        observed=f"{S.size_text(ctx, d)}, means over robots: {rows}. Judged: {verdicts}",
        tolerance=f"on the spot: the fewest cells and the smallest radius of gyration of the "
                  f"four, below one cell side ({S.CELL} m); covering: the most cells of the "
                  f"four (and the largest or second largest radius of gyration); deadlocks: "
                  f"the largest fraction of time in blocked spells >= 3 s, above 0.2",
        message="Blocked: touching a wall or box, body speed < 0.2 m/s and yaw rate "
                "< 0.36 rad/s while a wheel turns (> 2 rad/s, slipping).",
        artefacts=(rel,),
        values={"cells": cells.tolist(), "gyration": rg.tolist(), "distance": dist.tolist(),
                "deadlock": dead.tolist(), "longest_s": longest.tolist(),
                "on_spot": bool(on_spot), "covers": bool(covers),
                "deadlocked": bool(deadlocked)})
