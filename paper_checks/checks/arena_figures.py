"""The embodied experiment (Sec. 4, Figs. 2-4) in the numpy arena of predinfo_theory.arena.

One sweep over the controller gain c (robots of lpzrobots' Nimm2 geometry in the paper's
arena, sensor noise sigma = 0.06, 30-bin MI of each wheel channel, spatial entropy on the
10 x 10 floor grid) feeds fig3.experiment, fig3.argmax and fig4.trajectories; it is
computed once per size and cached.  Fast mode runs a reduced sweep (fewer gains and
steps); ``--full`` the paper's 600 000-step runs.  Our physics is a stand-in for ODE
(planar rigid body, velocity servo, Coulomb traction, frictionless impulse contacts), so a
shifted optimum is a finding, not a failure of the check.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check

SIGMA = 0.06
C_PAPER = 1.07
FIG4_GAINS = (0.8, 1.0, 1.075, 1.15)
FAST = dict(n_steps=12_000, n_robots=3,
            gains=(0.7, 0.8, 0.9, 1.0, 1.05, 1.075, 1.1, 1.15, 1.2, 1.3, 1.4))
FULL = dict(n_steps=600_000, n_robots=5,
            gains=tuple(np.round(np.r_[np.arange(0.7, 0.951, 0.05), np.arange(0.975, 1.2001,
                                                                               0.025),
                                       np.arange(1.25, 1.401, 0.05)], 4).tolist()))
TRACK_POINTS = 30_000  # trajectory points kept per Fig. 4 panel
LOOSE = 0.05  # in c: "c ~ 1.07" read loosely, for an approximation status
CELL = 1.8  # side of a cell of the 10 x 10 grid over the 18 x 18 floor


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _size(ctx):
    return FULL if ctx.full else FAST


#: the gain sweep is cut into this many blocks of interleaved gains, one sweep task each
#: (fixed, so the numbers never depend on the number of cores)
N_BLOCKS_FULL = 4

_MEASURES = ("mi", "h", "hc", "mi_clean", "spatial", "cells", "gyration", "distance",
             "contact", "blocked", "deadlock", "longest", "penetration")


def gain_block_task(gains, n_steps, n_robots, sigma, decimate, rng=None) -> dict:
    """One block of gains of the Fig. 3 sweep as a :func:`predinfo_theory.sweep` task.

    Runs ``n_robots`` robots per gain (:func:`predinfo_theory.arena.run`) and returns the
    per-gain, per-robot measures (leading axis: the block's gains) and the decimated
    (x, y) track of robot 0 of every gain, as plain arrays (picklable for process pools
    and the sweep store).
    """
    from predinfo_theory.arena import run

    r = run(np.asarray(gains, float), sigma, n_steps, n_chains=n_robots, rng=rng,
            decimate=decimate, record_sensors=False, progress=False)
    values = dict(mi=r.mutual_information(), h=r.entropy(), hc=r.conditional_entropy(),
                  mi_clean=r.mutual_information(source="clean"),
                  spatial=r.spatial_entropy(10), cells=r.cells_visited(10),
                  gyration=r.radius_of_gyration(), distance=r.distance(),
                  contact=r.contact_fraction(), blocked=r.blocked_fraction(),
                  deadlock=r.deadlock_fraction(), longest=r.longest_blocked(),
                  penetration=r.max_penetration())
    out = {k: np.asarray(v) for k, v in values.items()}
    out["track"] = np.moveaxis(r.poses[:, :, 0, :2], 1, 0)  # (gain, time, 2)
    return out


def _sweep(ctx) -> dict:
    """The gain sweep (cached): per gain and robot the MI, entropies and behaviour.

    The gains are cut into blocks of interleaved gains (one block in fast mode, run
    in-process; ``N_BLOCKS_FULL`` with ``--full``, on a local process pool), each a task of
    :func:`predinfo_theory.sweep` with its own child stream of the check's seed, so the
    numbers do not depend on the executor.  Finished blocks are stored under
    ``cache/sweeps/<source hash>/``, so an interrupted ``--full`` run resumes.
    """
    size = _size(ctx)
    gains = np.asarray(size["gains"], float)
    n_steps, n_robots = size["n_steps"], size["n_robots"]
    seed = int(ctx.rng("fig3.experiment").integers(2 ** 63))
    n_blocks = N_BLOCKS_FULL if ctx.full else 1

    def compute():
        from predinfo_theory.simulate import map_statistics
        from predinfo_theory.sweeps import sweep

        decimate = max(1, n_steps // TRACK_POINTS)
        blocks = [tuple(gains[b::n_blocks].tolist()) for b in range(n_blocks)]
        store = None
        if ctx.use_cache:
            from paper_checks.cache import source_hash

            store = ctx.cache_dir / "sweeps" / source_hash()
        res = sweep(gain_block_task, {"gains": blocks, "n_steps": [n_steps],
                                      "n_robots": [n_robots], "sigma": [SIGMA],
                                      "decimate": [decimate]},
                    executor=None if ctx.full else "serial", rng=seed, store=store,
                    progress=ctx.progress)
        if res.errors:
            raise RuntimeError(next(iter(res.errors.values())))
        parts = [res.values.reshape(-1)[b] for b in range(n_blocks)]
        order = np.argsort(np.concatenate([gains[b::n_blocks] for b in range(n_blocks)]),
                           kind="stable")
        out = {k: np.concatenate([p[k] for p in parts])[order] for k in _MEASURES}
        track = np.concatenate([p["track"] for p in parts])[order]
        out.update(gains=gains, decimate=np.array(decimate))
        for k, c in enumerate(FIG4_GAINS):
            out[f"track{k}"] = track[int(np.argmin(np.abs(gains - c)))]
        model = map_statistics(gains, SIGMA, n_steps, n_chains=n_robots, track_every=None,
                               rng=seed + 1, progress=False)
        out["model_mi"] = model.mi_chains
        return out

    return ctx.cached("arena.fig3_sweep", compute, gains=gains.tolist(), n_steps=n_steps,
                      n_robots=n_robots, sigma=SIGMA, seed=seed, n_blocks=n_blocks, v=3)


def _exact_curves(gains):
    """Exact stationary MI of the model (differential and 30-bin limit)."""
    from predinfo_theory import binned_quantities, exact_mutual_information

    fine = np.linspace(gains.min(), gains.max(), 36)
    return dict(c=fine, mi=np.array([exact_mutual_information(c, SIGMA) for c in fine]),
                mi_bin=np.array([binned_quantities(c, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi
                                 for c in fine]))


def _argmax(x, y):
    """Argmax of y(x) refined by the parabola through the largest point and its neighbours
    (non-uniform grid); an end point is returned as it is."""
    i = int(np.argmax(y))
    if i in (0, len(y) - 1):
        return float(x[i])
    a, b, c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    if a >= 0:
        return float(x[i])
    return float(np.clip(-b / (2 * a), x[i - 1], x[i + 1]))


def _argmax_with_spread(gains, per_robot, rng, n_boot=2000):
    """Argmax of the robot-mean curve, its bootstrap sd over robots, and per-robot argmaxes."""
    mean = per_robot.mean(axis=1)
    best = _argmax(gains, mean)
    n = per_robot.shape[1]
    idx = rng.integers(0, n, size=(n_boot, n))
    boot = np.array([_argmax(gains, per_robot[:, k].mean(axis=1)) for k in idx])
    each = np.array([_argmax(gains, per_robot[:, j]) for j in range(n)])
    # the grid also limits the resolution: a quarter of the local spacing as a floor
    i = int(np.argmin(np.abs(gains - best)))
    spacing = float(np.diff(gains)[min(i, len(gains) - 2)])
    return best, max(float(boot.std()), spacing / 4), each


def _size_text(ctx, d):
    n_steps = _size(ctx)["n_steps"]
    g, r = d["mi"].shape[:2]
    text = f"{g} gains x {r} robots x {n_steps} steps"
    return text + (" (paper size)" if ctx.full else " (fast reduced sweep; --full: paper's "
                   "600 000-step runs, 20 gains x 5 robots)")


# ------------------------------------------------------------------------------ Fig. 2
@check("fig2.arena", paper_ref="Fig. 2, Sec. 4.1", kind="figure", cost="fast")
def fig2_arena(ctx):
    from predinfo_theory.arena import Arena, RobotParams, World

    arena = Arena.paper()
    p = RobotParams()
    world = World(arena, 1, rng=ctx.rng("fig2.arena"))
    body, wheels, rw = world.outline(0)
    clearance = arena.clearance(*arena.start)
    plt = _plt()
    path, rel = ctx.figure_path("fig2_arena.png")
    fig, ax = plt.subplots(figsize=(5.6, 5.6))
    hw, hh, t = arena.half_width, arena.half_height, arena.wall_thickness
    ax.add_patch(plt.Rectangle((-hw - t, -hh - t), 2 * (hw + t), 2 * (hh + t), color="0.35",
                               zorder=0))
    ax.add_patch(plt.Rectangle((-hw, -hh), 2 * hw, 2 * hh, color="0.97", zorder=0.1))
    for cx, cy, bx, by in arena.boxes:
        ax.add_patch(plt.Rectangle((cx - bx, cy - by), 2 * bx, 2 * by, color="0.55"))
    ax.add_patch(plt.Polygon(body, color="C1", zorder=3))
    for wx, wy in wheels:
        ax.add_patch(plt.Circle((wx, wy), rw, color="C0", alpha=0.8, zorder=4))
    x, y, th = world.pose[0]
    ax.annotate("", xy=(x + 1.6 * np.cos(th), y + 1.6 * np.sin(th)), xytext=(x, y),
                arrowprops=dict(arrowstyle="->", color="k"), zorder=5)
    for k in range(1, 10):
        v = -hw + k * 2 * hw / 10
        ax.plot([v, v], [-hh, hh], color="0.8", lw=0.5, zorder=0.5)
        w = -hh + k * 2 * hh / 10
        ax.plot([-hw, hw], [w, w], color="0.8", lw=0.5, zorder=0.5)
    ax.set_xlim(-hw - 0.6, hw + 0.6)
    ax.set_ylim(-hh - 0.6, hh + 0.6)
    ax.set_aspect("equal")
    ax.set_title("Fig. 2: arena (18 x 18, 16 boxes) and the blind robot at its start",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    ok = len(arena.boxes) == 16 and clearance > p.bounding_radius + p.com_offset
    return Outcome(
        Status.REPRODUCED if ok else Status.FAILED,
        claim="a blind two-wheel robot in a rectangular walled arena with several obstacles, "
              "at its start (Fig. 2)",
        observed=(f"arena {2 * hw:g} x {2 * hh:g} (walls {t:g}), {len(arena.boxes)} boxes of "
                  f"side 1.5 at x in {{-6,-2,2,6}}, y in {{-5,-1,3,7}}; robot (body 2.13 x 0.27 "
                  f"along the driving direction, wheels r = 0.4 at +-0.56) at (-5, 5), heading "
                  f"{th:.2f} rad; start clearance {clearance:.3f} > robot extent "
                  f"{p.bounding_radius + p.com_offset:.3f} (every heading fits). "
                  f"{p.describe()}"),
        tolerance="layout as read from the lpzrobots source (NOTES.md); grid lines: the "
                  "10 x 10 cells of the spatial entropy",
        message="Departures: 2-D (no tumbling), body box as a capsule (corner error 0.056), "
                "wheels carry 85.6 % of the weight (rear skid), frictionless contacts.",
        artefacts=(rel,), values={"clearance": clearance, "heading": float(th)})


# ------------------------------------------------------------------------------ Fig. 3
def _plot_fig3(path, d, exact, size_text):
    plt = _plt()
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
    ax.plot(exact["c"], exact["mi_bin"], "k--", lw=1, label="exact model, 30-bin limit")
    ax.plot(exact["c"], exact["mi"], "k:", lw=1, label="exact model, differential MI")
    ax.axvline(C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("I(X_{t+1}; X_t) [bit]")
    ax.legend(fontsize=7)
    ax.set_title(f"Fig. 3, arena experiment: sigma = {SIGMA}, "
                 f"{size_text.split(' (')[0]}", fontsize=9)
    ax = axes[1]
    for key, lab, col in (("h", "H(X) - experiment", "C3"),
                          ("hc", "H(X_{t+1}|X_t) - experiment", "C4")):
        m = d[key].mean(-1)
        ax.errorbar(gains, m.mean(1), yerr=m.std(1), fmt="o-", ms=3, color=col, lw=1,
                    capsize=2, label=lab)
    ax.set_ylabel("binned entropy [bit]")
    ax.legend(fontsize=7)
    ax = axes[2]
    s = d["spatial"]
    ax.errorbar(gains, s.mean(1), yerr=s.std(1), fmt="o-", ms=3, color="C5", lw=1,
                capsize=2, label="spatial entropy (10 x 10 cells)")
    ax.axvline(C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("spatial entropy [bit]")
    ax.set_xlabel("c")
    ax.legend(fontsize=7, loc="upper left")
    ax2 = ax.twinx()
    ax2.plot(gains, d["deadlock"].mean(1), "x:", color="0.4", lw=1)
    ax2.set_ylim(0, 1)
    ax2.set_ylabel("fraction of time deadlocked (x)", color="0.4")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


@check("fig3.experiment", paper_ref="Fig. 3, Sec. 4.2-4.3", kind="figure", cost="fast")
def fig3_experiment(ctx):
    d = _sweep(ctx)
    gains = d["gains"]
    exact = _exact_curves(gains)
    path, rel = ctx.figure_path("fig3_experiment.png")
    size_text = _size_text(ctx, d)
    _plot_fig3(path, d, exact, size_text)
    mi = d["mi"].mean(axis=(1, 2))
    sp = d["spatial"].mean(axis=1)
    i_mi, i_sp = int(np.argmax(mi)), int(np.argmax(sp))
    rise = mi[i_mi] - max(mi[0], mi[-1])
    interior = 0 < i_mi < len(gains) - 1 and 0 < i_sp < len(gains) - 1
    dev_model = float(np.max(np.abs(mi - d["model_mi"].mean(axis=1))))
    ok = interior and rise > 0.5
    hc = d["hc"].mean(axis=(1, 2))
    return Outcome(
        Status.REPRODUCED if ok else Status.FAILED,
        claim="MI of the sensor channels against c has a sharp maximum (near 1.07) that "
              "coincides with the maximum of the spatial entropy; H(X) and H(X_{t+1}|X_t) "
              "shown alongside; the model MI agrees",
        observed=(f"{size_text}: MI maximum {mi[i_mi]:.3f} bit at grid c = {gains[i_mi]:g} "
                  f"({rise:.2f} bit above the ends), spatial entropy maximum "
                  f"{sp[i_sp]:.2f} bit at c = {gains[i_sp]:g}; H(X_{{t+1}}|X_t) from "
                  f"{hc.min():.2f} to {hc.max():.2f} bit; |MI experiment - map simulation "
                  f"of the same length| <= {dev_model:.3f} bit over the grid; largest "
                  f"penetration {d['penetration'].max():.4f}"),
        tolerance="interior maxima of both curves and an MI rise > 0.5 bit over both ends "
                  "of [0.7, 1.4] (a 'sharp' maximum); positions: see fig3.argmax",
        message="The MI is measured on the noisy sensor values the controller sees. Away "
                "from obstacles the loop is exactly eq. (8), so the experiment tracks the "
                "model until collisions and deadlocks set in above c ~ 1.1.",
        artefacts=(rel,),
        values={"gains": gains.tolist(), "mi": mi.tolist(), "spatial": sp.tolist(),
                "h": d["h"].mean(axis=(1, 2)).tolist(), "hc": hc.tolist(),
                "model_mi": d["model_mi"].mean(axis=1).tolist(), "max_dev_model": dev_model})


@check("fig3.argmax", paper_ref="Fig. 3 caption, Sec. 4.3", kind="claim", cost="fast")
def fig3_argmax(ctx):
    d = _sweep(ctx)
    gains = d["gains"]
    rng = ctx.rng("fig3.argmax")
    c_mi, u_mi, each_mi = _argmax_with_spread(gains, d["mi"].mean(axis=-1), rng)
    c_sp, u_sp, each_sp = _argmax_with_spread(gains, d["spatial"], rng)
    near_paper = abs(c_mi - C_PAPER) <= 2 * u_mi
    together = abs(c_mi - c_sp) <= 2 * math.hypot(u_mi, u_sp)
    loose = abs(c_mi - C_PAPER) <= LOOSE and abs(c_mi - c_sp) <= LOOSE
    if near_paper and together:
        status = Status.REPRODUCED
    elif loose:
        status = Status.APPROXIMATION
    else:
        status = Status.FAILED
    return Outcome(
        status,
        claim="sharp MI maximum at c ~ 1.07, its position agrees (nearly exactly) with the "
              "maximum of the spatial entropy",
        observed=(f"{_size_text(ctx, d)}: MI argmax c = {c_mi:.3f} +- {u_mi:.3f} "
                  f"(per robot {np.round(each_mi, 3).tolist()}), spatial-entropy argmax "
                  f"c = {c_sp:.3f} +- {u_sp:.3f} (per robot {np.round(each_sp, 3).tolist()}); "
                  f"offset from 1.07: {c_mi - C_PAPER:+.3f}; MI - spatial: {c_mi - c_sp:+.3f}"),
        tolerance=("reproduced: |c_MI - 1.07| <= 2u_MI and |c_MI - c_S| <= 2 sqrt(u_MI^2 + "
                   "u_S^2), u = bootstrap sd over robots of the parabola-refined argmax of "
                   f"the robot-mean curve (floor: a quarter grid step); approximation: both "
                   f"within {LOOSE} in c"),
        message="Our physics is a stand-in for ODE: where the maxima fall is a measured "
                "property of this model, reported as it is.",
        values={"c_mi": c_mi, "u_mi": u_mi, "c_spatial": c_sp, "u_spatial": u_sp,
                "per_robot_mi": each_mi.tolist(), "per_robot_spatial": each_sp.tolist()})


# ------------------------------------------------------------------------------ Fig. 4
@check("fig4.trajectories", paper_ref="Fig. 4, Sec. 4.3", kind="figure", cost="fast")
def fig4_trajectories(ctx):
    from predinfo_theory.arena import Arena

    d = _sweep(ctx)
    gains = d["gains"]
    arena = Arena.paper()
    idx = [int(np.argmin(np.abs(gains - c))) for c in FIG4_GAINS]
    cells = d["cells"][idx].mean(axis=1)
    rg = d["gyration"][idx].mean(axis=1)
    dist = d["distance"][idx].mean(axis=1)
    dead = d["deadlock"][idx].mean(axis=1)
    longest = d["longest"][idx].max(axis=1) * 0.01
    plt = _plt()
    path, rel = ctx.figure_path("fig4_trajectories.png")
    fig, axes = plt.subplots(2, 2, figsize=(8, 8))
    for k, (ax, c) in enumerate(zip(axes.ravel(), FIG4_GAINS, strict=True)):
        hw, hh = arena.half_width, arena.half_height
        ax.add_patch(plt.Rectangle((-hw, -hh), 2 * hw, 2 * hh, fill=False, lw=2))
        for cx, cy, bx, by in arena.boxes:
            ax.add_patch(plt.Rectangle((cx - bx, cy - by), 2 * bx, 2 * by, color="0.6"))
        tr = d[f"track{k}"]
        ax.plot(tr[:, 0], tr[:, 1], lw=0.3, color="C0")
        ax.plot(*arena.start, "r.", ms=6)
        ax.set_xlim(-hw - 0.3, hw + 0.3)
        ax.set_ylim(-hh - 0.3, hh + 0.3)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"c = {c}: {cells[k]:.0f} cells, {dist[k]:.0f} m, deadlocked "
                     f"{100 * dead[k]:.0f} %", fontsize=8)
    fig.suptitle(f"Fig. 4: trajectories of robot 0 ({_size_text(ctx, d)})", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    on_spot = rg[0] == rg.min() and rg[0] < CELL and cells[0] == cells.min()
    covers = int(np.argmax(cells)) == 2 and int(np.argmax(rg)) in (1, 2)
    deadlocked = dead[3] == dead.max() and dead[3] > 0.2
    ok = on_spot and covers and deadlocked
    rows = "; ".join(f"c={c}: {cells[k]:.1f} cells, radius of gyration {rg[k]:.2f} m, "
                     f"{dist[k]:.0f} m path, deadlocked {dead[k]:.3f} of the time, longest "
                     f"blocked spell {longest[k]:.0f} s" for k, c in enumerate(FIG4_GAINS))
    return Outcome(
        Status.REPRODUCED if ok else Status.FAILED,
        claim="c = 0.8 fluctuates on the spot; c = 1.075 (near the MI maximum) covers the "
              "arena; c = 1.15 is caught in deadlocks (Fig. 4)",
        observed=f"{_size_text(ctx, d)}, means over robots: {rows}",
        tolerance=f"on the spot: the fewest cells and the smallest radius of gyration of the "
                  f"four, below one cell side ({CELL} m); covering: the most cells of the "
                  f"four (and the largest or second largest radius of gyration); deadlocks: "
                  f"the largest fraction of time in blocked spells >= 3 s, above 0.2",
        message="Blocked: touching a wall or box, body speed < 0.2 m/s and yaw rate "
                "< 0.36 rad/s while a wheel turns (> 2 rad/s, slipping).",
        artefacts=(rel,),
        values={"cells": cells.tolist(), "gyration": rg.tolist(), "distance": dist.tolist(),
                "deadlock": dead.tolist(), "longest_s": longest.tolist()})
