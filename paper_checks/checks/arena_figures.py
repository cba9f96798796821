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

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._arena_plots import plot_fig3
from paper_checks.plotting import (
    draw_arena,
    draw_grid,
    draw_robot,
    draw_trajectory,
    pyplot,
    savefig,
)
from paper_checks.records import Record, failing, measured, tolerance_text
from predinfo_theory import paper

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2

ROUNDING = 0.005  # the paper prints c = 1.07: two decimals
AGREE_BIT = 0.05  # "nice agreement": |experiment - model| below the peak, plus 3 SE
SHARP_BIT = 0.5  # a "sharp" maximum rises this much above both ends of [0.7, 1.4]
STUCK = 0.2  # Fig. 4's c = 1.15 "caught in deadlocks": blocked more than this of the time
N_BOXES = 16  # the boxes of the lpzrobots layout (ode_robots/simulations/entropy/main.cpp)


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
    records = [
        Record("boxes", len(arena.boxes), "in", (N_BOXES, N_BOXES), fmt="d", key="n_boxes",
               basis="the boxes of the lpzrobots layout, as read from its source "
                     "ode_robots/simulations/entropy/main.cpp"),
        Record("robot heading", th, unit=" rad", fmt=".2f", key="heading"),
        Record("start clearance", clearance, ">", extent, fmt=".3f", key="clearance",
               basis="the robot's extent (bounding radius + centre-of-mass offset): a start "
                     "clear of every obstacle for any heading")]
    return measured(
        records, met=Status.DEFINITION, unmet=Status.FAILED,
        claim="a blind two-wheel robot in a rectangular walled arena with several obstacles, "
              "at its start (Fig. 2)",
        preface=(f"arena {2 * hw:g} x {2 * hh:g} (walls {t:g}), robot at ({arena.start[0]:g}, "
                 f"{arena.start[1]:g}); {p.describe()}"),
        tolerance=tolerance_text(records) + "; grid lines: the 10 x 10 cells of the spatial "
                                            "entropy",
        message="A modelling choice (the paper's arena is ODE's): the row checks that the code "
                "builds the layout of that lpzrobots source.  Departures: 2-D (no tumbling), "
                "body box as a "
                "capsule (corner error 0.056), wheels carry 85.6 % of the weight (rear skid), "
                "frictionless contacts.",
        artefacts=(rel,))


# ------------------------------------------------------------------------------ Fig. 3
@check("fig3.experiment", paper_ref="Fig. 3, Sec. 4.2-4.3", kind="figure", cost="fast")
def fig3_experiment(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    path, rel = ctx.figure_path("fig3_experiment.png")
    size_text = S.size_text(ctx, d)
    plot_fig3(path, d, S.exact_curves(gains), size_text)
    mi = d["mi"].mean(axis=(1, 2))
    i_mi = int(np.argmax(mi))
    lo, hi = float(mi[0]), float(mi[-1])
    records = [
        Record("MI maximum", float(mi[i_mi]), unit=" bit", fmt=".3f", key="mi_max"),
        Record("at grid c", float(gains[i_mi]), "in", (float(gains[1]), float(gains[-2])),
               fmt="g", key="c_grid_max",
               basis="an interior maximum of the robot-mean MI, not at an end of the grid"),
        Record(f"MI at c = {gains[0]:g}", lo, unit=" bit", fmt=".3f", key="mi_first"),
        Record(f"MI at c = {gains[-1]:g}", hi, unit=" bit", fmt=".3f", key="mi_last"),
        Record("rise over the higher end", float(mi[i_mi] - max(lo, hi)), ">", SHARP_BIT,
               unit=" bit", fmt=".2f", key="rise",
               basis="a sharp maximum: it rises over both ends of the grid"),
        Record("largest penetration", float(d["penetration"].max()), fmt=".4f",
               key="max_penetration")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the MI between successive sensor values as a function of c shows a clear "
              "(sharp) maximum",
        preface=size_text,
        tolerance=tolerance_text(records) + "; its position: fig3.argmax",
        message=f"The MI is measured on the noisy sensor values the controller sees ({N_BINS} bins "
                "on [-1, 1]). Position, coincidence, model agreement and entropy curves are "
                "judged in their own rows.",
        artefacts=(rel,),
        values={"gains": gains.tolist(), "mi": mi.tolist(),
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
    tol = 2 * u_mi + ROUNDING
    records = [
        Record("MI argmax c", c_mi, fmt=".3f", key="c_mi"),
        Record("u", u_mi, fmt=".3f", key="u_mi"),
        Record(f"offset from {C_MI}", c_mi - S.C_PAPER, "in", (-tol, tol), fmt="+.3f",
               key="offset",
               basis=f"|c_MI - {C_MI}| <= 2u + {ROUNDING}: u = bootstrap sd over robots of "
                     "the parabola-refined argmax of the robot-mean curve, floored at a "
                     f"quarter grid step; {ROUNDING} = the printed precision")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim=f"the MI shows a clear maximum at c = {C_MI}",
        preface=(f"{S.size_text(ctx, d)}, per-robot argmaxes "
                 f"{np.round(each_mi, 3).tolist()}"),
        message="Our physics is a stand-in for ODE: where the maximum falls is a measured "
                "property of this model.",
        values={"per_robot_mi": each_mi.tolist()})


COINCIDE_MARGIN = 0.025  # in c: one step of the paper-size gain grid near the maximum


@check("fig3.coincidence", paper_ref="Fig. 3 caption", kind="claim", cost="fast")
def fig3_coincidence(ctx):
    d = S.sweep(ctx)
    (c_mi, u_mi, _), (c_sp, u_sp, each_sp) = _maxima(ctx, d)
    diff, u = c_mi - c_sp, math.hypot(u_mi, u_sp)
    # issue 19: a fixed equivalence margin (|diff| + 2u <= MARGIN), so noisier data can only
    # make the claim harder to meet, never easier (a tolerance of 2u widened with the noise);
    # shown apart only if even |diff| - 2u exceeds the margin; between the two the interval
    # straddles the margin and the data do not decide (too short a run, too few robots)
    records = [
        Record("MI argmax", c_mi, fmt=".3f", key="c_mi"),
        Record("u_MI", u_mi, fmt=".3f", key="u_mi"),
        Record("spatial-entropy argmax", c_sp, fmt=".3f", key="c_spatial"),
        Record("u_S", u_sp, fmt=".3f", key="u_spatial"),
        Record("difference", diff, fmt="+.3f", key="difference"),
        Record("u", u, fmt=".3f", key="u_difference"),
        Record("|diff| + 2u", abs(diff) + 2 * u, "<=", COINCIDE_MARGIN, fmt=".3f",
               key="upper"),
        Record(f"|diff| - 2u (apart if > {COINCIDE_MARGIN})", abs(diff) - 2 * u, fmt="+.3f",
               key="lower")]
    ok, apart = records[-2].holds, records[-1].value > COINCIDE_MARGIN
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=ok or apart,
        claim="the position of the MI maximum agrees nearly exactly with the maximum of the "
              "spatial entropy",
        preface=(f"{S.size_text(ctx, d)}, per-robot spatial-entropy argmaxes "
                 f"{np.round(each_sp, 3).tolist()}"),
        tolerance=(f"equivalence: |c_MI - c_S| + 2u <= {COINCIDE_MARGIN} in c, u = "
                   "sqrt(u_MI^2 + u_S^2) (bootstrap over robots, as fig3.argmax); 'nearly "
                   "exactly' read as one grid step of the paper-size sweep; not-reproduced if "
                   f"|c_MI - c_S| - 2u > {COINCIDE_MARGIN}, inconclusive in between"),
        message=("" if ok or apart else
                 "Inconclusive: the difference's 2u interval straddles the margin; what would "
                 "decide it: more robots or longer runs (a smaller u)."),
        values={"per_robot_spatial": each_sp.tolist()})


def _below_peak(d):
    """Grid points at or below the experiment's MI maximum, and that maximum's index."""
    mi = d["mi"].mean(axis=(1, 2))
    i = int(np.argmax(mi))
    return np.arange(len(mi)) <= i, i


def _deviation(exp, mod, sel):
    """|robot mean - model mean| over ``sel`` and the SE of that difference there."""
    dev = np.abs(exp.mean(1) - mod.mean(1))[sel]
    se = np.sqrt(S.se(exp) ** 2 + S.se(mod) ** 2)[sel]
    return dev, se


def _agree_records(gains, dev, se, basis, key, **kw):
    """One record per gain below the peak: ``|robot - model| <= AGREE_BIT + 3 SE``."""
    return [Record(f"c={c:g}", float(x), "<=", AGREE_BIT + 3 * float(e), unit=" bit",
                   fmt=".3f", basis=basis, key=f"{key}_c{c:g}", **kw)
            for c, x, e in zip(gains, dev, se, strict=True)]


@check("fig3.agreement", paper_ref="Fig. 3, Sec. 4.3", kind="claim", cost="fast")
def fig3_agreement(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    sel, i = _below_peak(d)
    exp = d["mi"].mean(axis=-1)
    dev, se = _deviation(exp, d["model_mi"], sel)
    above = np.abs(exp.mean(1) - d["model_mi"].mean(1))[~sel]
    basis = (f"|robot - model| <= {AGREE_BIT} bit + 3 SE (robots and chains) at every gain up "
             f"to the experiment's MI maximum; model = the tanh map at sigma = {SIGMA} run as "
             "long, with as many chains")
    records = _agree_records(gains[sel], dev, se, basis, "dev",
                             group=f"|MI robot - MI map simulation| up to the peak "
                                   f"(c <= {gains[i]:g})")
    records.append(Record("above the peak, max |MI robot - MI map simulation| (judged in "
                          "sec4.3.faster_decay)",
                          float(above.max()) if above.size else float("nan"), unit=" bit",
                          fmt=".3f", key="max_dev_above_peak"))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the nice agreement of the experiment (robot's sensor MI) with the model "
              f"dynamics (white Gaussian noise, sigma = {SIGMA}) accounts for most of the "
              "empirical behaviour",
        preface=S.size_text(ctx, d),
        values={"max_dev_below_peak": float(dev.max()), "dev_below_peak": dev.tolist(),
                "se_below_peak": se.tolist()})


@check("fig3.entropies", paper_ref="Fig. 3, Sec. 4.3", kind="extension", cost="fast")
def fig3_entropies(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    sel, i = _below_peak(d)
    basis = (f"each curve within {AGREE_BIT} bit + 3 SE of the map simulation's at every gain "
             "up to the experiment's MI maximum")
    records, vals = [], {}
    for key, name in (("h", "H(X)"), ("hc", "H(X_{t+1}|X_t)")):
        exp = d[key].mean(axis=-1)
        dev, se = _deviation(exp, d[f"model_{key}"], sel)
        m = exp.mean(1)
        R = functools.partial(Record, group=name, unit=" bit", fmt=".2f")
        records += [R("robot minimum", float(m.min()), key=f"min_{key}"),
                    R("robot maximum", float(m.max()), key=f"max_{key}"),
                    R("at c", float(gains[int(np.argmax(m))]), unit="", fmt="g",
                      key=f"argmax_{key}")]
        records += _agree_records(gains[sel], dev, se, basis, f"dev_{key}",
                                  group=f"{name}, |robot - model| up to the peak "
                                        f"(c <= {gains[i]:g})")
        vals[f"max_dev_{key}"] = float(dev.max())
    mi = d["mi"].mean(axis=-1).mean(1)
    ident = float(np.max(np.abs(d["h"].mean(-1).mean(1) - d["hc"].mean(-1).mean(1) - mi)))
    records.append(Record("max |H(X) - H(X_{t+1}|X_t) - MI| (plug-in, H(X) of the marginal "
                          "of X_t)", ident, unit=" bit", fmt=".3f", key="identity_residual"))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the entropy of the sensor values H(X) and the conditional entropy "
              "H(X_{t+1}|X_t) (Fig. 3), as the model accounts for them",
        preface=S.size_text(ctx, d),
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
    g4 = S.FIG4_GAINS
    records = []
    for k, c in enumerate(g4):
        R = functools.partial(Record, group=f"c={c}")
        records += [R("cells", float(cells[k]), fmt=".1f", key=f"cells_c{c}"),
                    R("radius of gyration", float(rg[k]), unit=" m", fmt=".2f",
                      key=f"gyration_c{c}"),
                    R("path", float(dist[k]), unit=" m", fmt=".0f", key=f"distance_c{c}"),
                    R("deadlocked", float(dead[k]), fmt=".3f", key=f"deadlock_c{c}"),
                    R("longest blocked spell", float(longest[k]), unit=" s", fmt=".0f",
                      key=f"longest_s_c{c}")]
    spot = functools.partial(
        Record, group=f"c={g4[0]} on the spot",
        basis=f"on the spot: the fewest cells and the smallest radius of gyration of the "
              f"four, below one cell side ({S.CELL} m)")
    cover = functools.partial(
        Record, group=f"c={g4[2]} covers", fmt="g",
        basis="covering: the most cells of the four (and the largest or second largest "
              "radius of gyration)")
    stuck = functools.partial(
        Record, group=f"c={g4[3]} deadlocked", fmt=".3f",
        basis="deadlocks: the largest fraction of time in blocked spells >= 3 s of the four, "
              f"above {STUCK}")
    judged = {
        "on_spot": [spot("cells", float(cells[0]), "<=", float(cells[1:].min()), fmt=".1f",
                         key="on_spot_cells"),
                    spot("radius of gyration", float(rg[0]), "<=", float(rg[1:].min()),
                         unit=" m", fmt=".2f", key="on_spot_gyration"),
                    spot("radius of gyration", float(rg[0]), "<", S.CELL, unit=" m",
                         fmt=".2f", key="on_spot_gyration_vs_cell")],
        # np.argmax: the first of equal maxima (the gains are in increasing order)
        "covers": [cover("gain with the most cells", g4[int(np.argmax(cells))], "in",
                         (g4[2], g4[2]), key="covers_c_most_cells"),
                   cover("gain with the largest radius of gyration", g4[int(np.argmax(rg))],
                         "in", (g4[1], g4[2]), key="covers_c_largest_gyration")],
        "deadlocked": [stuck("deadlocked", float(dead[3]), ">=", float(dead[:3].max()),
                             key="deadlocked_vs_others"),
                       stuck("deadlocked", float(dead[3]), ">", STUCK,
                             key=f"deadlocked_vs_{STUCK}")]}
    return measured(
        [r for rs in judged.values() for r in rs] + records,
        met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="c = 0.8 fluctuates on the spot; c = 1.075 (near the MI maximum) covers the "
              "arena; c = 1.15 is caught in deadlocks (Fig. 4)",
        preface=f"{S.size_text(ctx, d)}, means over robots",
        message="Blocked: touching a wall or box, body speed < 0.2 m/s and yaw rate "
                "< 0.36 rad/s while a wheel turns (> 2 rad/s, slipping).",
        artefacts=(rel,),
        values={"cells": cells.tolist(), "gyration": rg.tolist(), "distance": dist.tolist(),
                "deadlock": dead.tolist(), "longest_s": longest.tolist(),
                **{k: not failing(rs) for k, rs in judged.items()}})
