"""The gain sweep of the embodied experiment (Sec. 4, Figs. 3-4), shared by the arena rows.

One sweep over the controller gain c (robots of lpzrobots' Nimm2 geometry in the paper's
arena, sensor noise sigma = 0.06, 30-bin MI of each wheel channel, spatial entropy on the
10 x 10 floor grid), and beside it the noisy tanh map run as long with as many chains (the
model of Fig. 3).  Computed once per size and cached; read by fig3.*, fig4.*, sec4.3.* and
sec5.* rows.  ``predinfo check`` runs the paper's 600 000-step runs (``PAPER``); ``--quick`` a
reduced sweep (``QUICK``: fewer gains and steps).  The sweep's tasks run on the run's
executor (``--executor``, :meth:`paper_checks.CheckContext.sweep_executor`) with the same
numbers on every executor.  May import: predinfo_theory, numpy and
:mod:`paper_checks.checks._common`.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks.checks._common import argmax_refined
from predinfo_theory import paper

SIGMA = paper.value("sigma")  # the paper's printed numbers (predinfo_theory.paper)
C_PAPER = paper.value("c_mi_max")
FIG4_GAINS = tuple(paper.value("fig4_gains"))
QUICK = dict(n_steps=12_000, n_chains=3,
            gains=(0.7, 0.8, 0.9, 1.0, 1.05, 1.075, 1.1, 1.15, 1.2, 1.3, 1.4))
PAPER = dict(n_steps=paper.value("n_steps"), n_chains=5,
            gains=tuple(np.round(np.r_[np.arange(0.7, 0.951, 0.05),
                                       np.arange(0.975, 1.2001, 0.025),
                                       np.arange(1.25, 1.401, 0.05)], 4).tolist()))
TRACK_POINTS = 30_000  # trajectory points kept per Fig. 4 panel
_CELLS = paper.value("grid_cells")  # the 10 x 10 grid of Sec. 4.2 over the 18 x 18 floor
CELL = 18.0 / _CELLS  # side of a cell

#: the gain sweep is cut into this many blocks of interleaved gains, one sweep task each
#: (fixed, so the numbers never depend on the number of cores)
N_BLOCKS_PAPER = 4

_MEASURES = ("mi", "h", "hc", "mi_clean", "spatial", "cells", "gyration", "distance",
             "contact", "blocked", "deadlock", "longest", "penetration")


def size(ctx) -> dict:
    """The sweep's sizes for the run's mode: :data:`PAPER` or, with ``--quick``, :data:`QUICK`."""
    return PAPER if ctx.paper_size else QUICK


def gain_block_task(gains, n_steps, n_chains, sigma, decimate, rng=None) -> dict:
    """One block of gains of the Fig. 3 sweep as a :func:`predinfo_theory.sweep` task.

    Runs ``n_chains`` robots per gain (:func:`predinfo_theory.arena.run`) and returns the
    per-gain, per-robot measures (leading axis: the block's gains) and the decimated
    (x, y) track of robot 0 of every gain, as plain arrays (picklable for process pools
    and the sweep store).
    """
    from predinfo_theory.arena import run

    r = run(np.asarray(gains, float), sigma, n_steps, n_chains=n_chains, rng=rng,
            decimate=decimate, record_sensors=False, progress=False)
    values = dict(mi=r.mutual_information(), h=r.entropy(), hc=r.conditional_entropy(),
                  mi_clean=r.mutual_information(source="clean"),
                  spatial=r.spatial_entropy(_CELLS), cells=r.cells_visited(_CELLS),
                  gyration=r.radius_of_gyration(), distance=r.distance(),
                  contact=r.contact_fraction(), blocked=r.blocked_fraction(),
                  deadlock=r.deadlock_fraction(), longest=r.longest_blocked(),
                  penetration=r.max_penetration())
    out = {k: np.asarray(v) for k, v in values.items()}
    out["track"] = np.moveaxis(r.poses[:, :, 0, :2], 1, 0)  # (gain, time, 2)
    return out


def sweep(ctx) -> dict:
    """The gain sweep (cached): per gain and robot the MI, entropies and behaviour, and
    the model's (tanh map) MI and entropies per chain for the same run length.

    The gains are cut into blocks of interleaved gains (one block with ``--quick``;
    ``N_BLOCKS_PAPER`` at paper size), each a task of :func:`predinfo_theory.sweep` with
    its own child stream of the check's seed, run on ``ctx.sweep_executor()`` (default:
    in-process with ``--quick``, a local process pool at paper size; ``--executor``: any
    other), so the numbers do not depend on the executor.  Finished blocks are stored
    under ``cache/sweeps/<hash of this module's code>/``, so an interrupted run resumes.
    """
    sz = size(ctx)
    gains = np.asarray(sz["gains"], float)
    n_steps, n_chains = sz["n_steps"], sz["n_chains"]
    seed = ctx.stream_seed("fig3.experiment")
    n_blocks = N_BLOCKS_PAPER if ctx.paper_size else 1

    def compute():
        from predinfo_theory.simulate import map_statistics
        from predinfo_theory.sweeps import sweep as run_sweep

        decimate = max(1, n_steps // TRACK_POINTS)
        blocks = [tuple(gains[b::n_blocks].tolist()) for b in range(n_blocks)]
        res = run_sweep(gain_block_task, {"gains": blocks, "n_steps": [n_steps],
                                          "n_chains": [n_chains], "sigma": [SIGMA],
                                          "decimate": [decimate]},
                        executor=ctx.sweep_executor(), rng=seed,
                        store=ctx.sweep_store(__name__), progress=ctx.progress)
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
        model = map_statistics(gains, SIGMA, n_steps, n_chains=n_chains, track_every=None,
                               rng=ctx.stream_seed("fig3.experiment.model"),
                               progress=False)
        out["model_mi"] = model.mi_chains
        out["model_h"] = model.entropy_chains
        out["model_hc"] = model.conditional_entropy_chains
        return out

    g, r = len(gains), n_chains  # what the rows index: a cache entry must have these
    expect = {"gains": (g,), "mi": (g, r, None), "spatial": (g, r), "model_mi": (g, r),
              **{f"track{k}": (None, 2) for k in range(len(FIG4_GAINS))}}
    return ctx.cached("arena.fig3_sweep", compute, expect=expect, gains=gains.tolist(),
                      n_steps=n_steps, n_chains=n_chains, sigma=SIGMA, seed=seed,
                      n_blocks=n_blocks)


def exact_curves(gains) -> dict:
    """Exact stationary MI of the model on a fine grid: differential and 30-bin limit."""
    from predinfo_theory import binned_quantities, exact_mutual_information

    fine = np.linspace(gains.min(), gains.max(), 36)
    return dict(c=fine, mi=np.array([exact_mutual_information(c, SIGMA) for c in fine]),
                mi_bin=np.array([binned_quantities(c, SIGMA, bins=paper.value("n_bins"),
                                                   value_range=tuple(paper.value("bin_range"))).mi
                                 for c in fine]))


def argmax_with_spread(gains, per_robot, rng, n_boot=2000):
    """Argmax of the robot-mean curve ``per_robot`` (gain, robot), its uncertainty u and
    the per-robot argmaxes.  u = the bootstrap sd over robots, floored at a quarter of the
    local grid spacing (the grid limits the resolution too)."""
    mean = per_robot.mean(axis=1)
    best = argmax_refined(gains, mean)
    n = per_robot.shape[1]
    idx = rng.integers(0, n, size=(n_boot, n))
    boot = np.array([argmax_refined(gains, per_robot[:, k].mean(axis=1)) for k in idx])
    each = np.array([argmax_refined(gains, per_robot[:, j]) for j in range(n)])
    i = int(np.argmin(np.abs(gains - best)))
    spacing = float(np.diff(gains)[min(i, len(gains) - 2)])
    return best, max(float(boot.std()), spacing / 4), each


def size_text(ctx, d) -> str:
    n_steps = size(ctx)["n_steps"]
    g, r = d["mi"].shape[:2]
    text = f"{g} gains x {r} robots x {n_steps} steps"
    return text + (" (paper size)" if ctx.paper_size else
                   " (--quick; paper size: 600 000 steps)")


def interp(c, gains, y) -> float:
    """``y`` (per gain) linearly interpolated at ``c`` (clamped to the grid)."""
    return float(np.interp(c, gains, y))


def se(per_robot) -> np.ndarray:
    """Standard error of the robot mean, per gain (ddof = 1)."""
    n = per_robot.shape[1]
    return per_robot.std(axis=1, ddof=1) / math.sqrt(n)
