"""Beyond the paper: the Fig. 3 curve on a second embodiment, the robot in MuJoCo (issue 23).

The same closed loop y = tanh(c (x + sigma xi)) (sigma = 0.06) runs on the MuJoCo model of
:mod:`predinfo_theory.arena.mujoco` (3-D rigid bodies, soft contacts, velocity servos with
the same force cap) over a few gains; these rows (kind ``extension``) judge Fig. 3's
claims there with the numpy arena's criteria (:mod:`.arena_figures`) and give the numpy
arena's numbers beside them.  MuJoCo runs about 10^4 robot-steps/s (the compiled numpy
arena about 10^6), so the sweep is far below the paper's 600 000 steps; each row names its
size, and where the spread at that size is too wide for the criterion to decide, the row
is ``inconclusive`` saying so and what would decide it.

The rows declare ``requires=("mujoco",)``: without mujoco the runner does not run them and
lists them as skipped with the reason (``pip install "predinfo_theory[mujoco]"``); the
baseline comparison leaves them out.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks.arena_mass import drop_comparison
from paper_checks.records import Record, failing, measured, tolerance_text
from predinfo_theory import paper

SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
ROUNDING = 0.005  # as arena_figures: the paper prints two decimals
AGREE_BIT = 0.05  # as arena_figures: "nice agreement" below the peak, plus 3 SE
#: a row decides only if its allowance is below this (gain units): wider, the spread at
#: the size run cannot tell a peak at 1.07 from one a grid step away
DECIDE_GAIN = 0.1
#: the agreement row decides only where 3 SE stays below this (bits)
DECIDE_BIT = 0.1
#: fewer robots than this and the bootstrap spread over robots means nothing: undecided
MIN_ROBOTS = 3

QUICK = dict(n_steps=3_000, n_chains=3, gains=(0.8, 1.0, 1.1, 1.2, 1.4))
PAPER = dict(n_steps=30_000, n_chains=3, gains=(0.8, 0.9, 1.0, 1.05, 1.1, 1.15, 1.2, 1.3))

_REF = "Fig. 3, Sec. 4.2-4.3 (beyond the paper: a second physics engine, MuJoCo)"


def _size(ctx):
    return PAPER if ctx.paper_size else QUICK


def _size_text(ctx):
    sz = _size(ctx)
    return (f"MuJoCo {len(sz['gains'])} gains x {sz['n_chains']} robots x {sz['n_steps']} "
            f"steps{'' if ctx.paper_size else ' (--quick)'}; paper: 600 000 steps")


#: the sweeps computed in this process: the three rows share one even with ``--no-cache``
#: (as the planted faults run them), so a run costs one sweep, not three
_SWEEPS: dict = {}


def sweep(ctx) -> dict:
    """The MuJoCo gain sweep (cached): per gain and robot the sensor MI (mean over the two
    wheels), spatial entropy and contact fraction, and the tanh map's MI per chain."""
    sz = _size(ctx)
    gains = np.asarray(sz["gains"], float)
    n_steps, n_chains = sz["n_steps"], sz["n_chains"]
    seed = ctx.stream_seed("fig3.mujoco")

    def compute():
        from predinfo_theory.arena.mujoco import run_mujoco
        from predinfo_theory.simulate import map_statistics

        r = run_mujoco(gains, SIGMA, n_steps, n_chains=n_chains, rng=seed, layout="shared",
                       record_sensors=False, record_poses=False, progress=ctx.progress)
        from predinfo_theory.arena import run

        ref = run(gains, SIGMA, n_steps, n_chains=n_chains, rng=seed, record_sensors=False,
                  record_poses=False, progress=False)  # same gains, robots, noise: numpy
        model = map_statistics(gains, SIGMA, n_steps, n_chains=n_chains, track_every=None,
                               rng=ctx.stream_seed("fig3.mujoco.model"),
                               progress=False)
        return {"gains": gains, "mi": r.mutual_information().mean(axis=-1),
                "spatial": r.spatial_entropy(10), "contact": r.contact_fraction(),
                "model_mi": model.mi_chains, "np_mi": ref.mutual_information().mean(axis=-1),
                "np_spatial": ref.spatial_entropy(10), "np_contact": ref.contact_fraction()}

    g, n = len(gains), n_chains
    key = (ctx.mode, seed, str(ctx.out_dir), ctx.use_cache)
    if key not in _SWEEPS:
        _SWEEPS[key] = _cached(ctx, compute, g, n, gains, n_steps, n_chains, seed)
    return _SWEEPS[key]


def _cached(ctx, compute, g, n, gains, n_steps, n_chains, seed):
    return ctx.cached("mujoco.fig3_sweep", compute,
                      expect={"gains": (g,), "mi": (g, n), "spatial": (g, n),
                              "model_mi": (g, n), "np_mi": (g, n)},
                      gains=gains.tolist(), n_steps=n_steps, n_chains=n_chains, sigma=SIGMA,
                      seed=seed)


def _numpy_maxima(ctx, d):
    """The numpy arena's MI and spatial-entropy argmaxes on the same gains, robots, noise
    and steps (common random numbers), for the side-by-side text."""
    rng = ctx.rng("fig3.mujoco.numpy")
    mi, _, _ = S.argmax_with_spread(d["gains"], d["np_mi"], rng)
    sp, _, _ = S.argmax_with_spread(d["gains"], d["np_spatial"], rng)
    return mi, sp, "same gains, robots, noise and steps"


def _maxima(ctx, d):
    rng = ctx.rng("fig3.mujoco.argmax")
    return (S.argmax_with_spread(d["gains"], d["mi"], rng),
            S.argmax_with_spread(d["gains"], d["spatial"], rng))


_CLAIM_ARGMAX = f"the MI shows a clear maximum at c = {C_MI} (the robot in MuJoCo)"
_UNDECIDED = "what would decide it: more robots or longer runs"


@check("fig3.mujoco.argmax", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Fig. 3 MI argmax on the MuJoCo robot, beside the numpy arena's")
def mujoco_argmax(ctx):
    d = sweep(ctx)
    (c_mi, u_mi, each), _ = _maxima(ctx, d)
    np_mi, _, np_size = _numpy_maxima(ctx, d)
    tol = 2 * u_mi + ROUNDING
    R = functools.partial(Record, fmt=".3f", group="MuJoCo")
    N = functools.partial(Record, fmt=".3f", group=f"numpy arena ({np_size})")
    # |off| <= tol as the interval [-tol, tol]
    offset = R(f"offset c_MI - {C_MI}", c_mi - C_MI, "in", (-tol, tol), key="offset",
               fmt="+.3f", basis=f"as fig3.argmax: |c_MI - {C_MI}| <= 2u + {ROUNDING}")
    # a peak outside the allowance is a finding at any size; inside a too-wide one, none
    decided = not offset.holds or (tol <= DECIDE_GAIN and d["mi"].shape[1] >= MIN_ROBOTS)
    return measured(
        [R("MI argmax c_MI", c_mi, key="c_mi"), R("u", u_mi, key="u_mi"), offset,
         N("MI argmax", np_mi, key="numpy_c_mi")],
        met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim=_CLAIM_ARGMAX,
        preface=(f"{_size_text(ctx)}; MI per gain "
                 f"{np.round(d['mi'].mean(axis=1), 3).tolist()} (numpy arena "
                 f"{np.round(d['np_mi'].mean(axis=1), 3).tolist()}), MI argmax per robot "
                 f"{np.round(each, 3).tolist()}"),
        tolerance=f"{tolerance_text([offset])}; decided only if 2u + {ROUNDING} <= "
                  f"{DECIDE_GAIN} and >= {MIN_ROBOTS} robots (u: bootstrap sd over robots)",
        message=("" if decided else
                 f"Undecided: within +-{tol:.3f}, but that allowance exceeds {DECIDE_GAIN} "
                 f"or fewer than {MIN_ROBOTS} robots (spread too wide at this size); "
                 f"{_UNDECIDED}, until the allowance is <= {DECIDE_GAIN}. ")
        + "Decided by more robots and steps (u shrinks as 1/sqrt(robots)); MuJoCo "
          "runs ~10^4 robot-steps/s, so a paper-size sweep is hours.",
        values={"decided": decided, "per_robot": each.tolist()})


_CLAIM_COINC = ("the position of the MI maximum agrees nearly exactly with the maximum of "
                "the spatial entropy (the robot in MuJoCo)")


@check("fig3.mujoco.coincidence", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Fig. 3 MI and spatial-entropy maxima coincide on the MuJoCo robot")
def mujoco_coincidence(ctx):
    d = sweep(ctx)
    (c_mi, u_mi, _), (c_sp, u_sp, each) = _maxima(ctx, d)
    np_mi, np_sp, np_size = _numpy_maxima(ctx, d)
    u = math.hypot(u_mi, u_sp)
    R = functools.partial(Record, fmt=".3f", group="MuJoCo")
    N = functools.partial(Record, fmt=".3f", group=f"numpy arena ({np_size})")
    # |diff| <= 2u as the interval [-2u, 2u]
    diff = R("difference c_MI - c_S", c_mi - c_sp, "in", (-2 * u, 2 * u), key="difference",
             fmt="+.3f", basis="as fig3.coincidence: |c_MI - c_S| <= 2 sqrt(u_MI^2 + u_S^2)")
    decided = not diff.holds or (2 * u <= DECIDE_GAIN and d["mi"].shape[1] >= MIN_ROBOTS)
    return measured(
        [R("MI argmax c_MI", c_mi, key="c_mi"), R("u_MI", u_mi, key="u_mi"),
         R("spatial-entropy argmax c_S", c_sp, key="c_spatial"),
         R("u_S", u_sp, key="u_spatial"), diff, R("u", u, key="u_difference"),
         N("MI argmax", np_mi, key="numpy_c_mi"),
         N("spatial-entropy argmax", np_sp, key="numpy_c_spatial")],
        met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim=_CLAIM_COINC,
        preface=(f"{_size_text(ctx)}; spatial entropy per gain "
                 f"{np.round(d['spatial'].mean(axis=1), 2).tolist()} bit, its argmax per "
                 f"robot {np.round(each, 3).tolist()}"),
        tolerance=f"{tolerance_text([diff])}; decided only if that allowance <= "
                  f"{DECIDE_GAIN} and >= {MIN_ROBOTS} robots",
        message=("" if decided else
                 f"Undecided: 2u = {2 * u:.3f} > {DECIDE_GAIN} or fewer than {MIN_ROBOTS} "
                 f"robots; {_UNDECIDED}. ")
        + "The spatial entropy needs long runs to fill the 10 x 10 grid; at short runs "
          "it is limited by the distance covered, not by the exploration pattern.",
        values={"decided": decided})


_CLAIM_AGREE = ("the robot's sensor MI agrees with the model dynamics (tanh map, white "
                f"Gaussian noise sigma = {SIGMA}) below the peak (the robot in MuJoCo)")


@check("fig3.mujoco.agreement", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Fig. 3 agreement of the MuJoCo robot's MI with the map below the peak")
def mujoco_agreement(ctx):
    d = sweep(ctx)
    gains, exp, mod = d["gains"], d["mi"], d["model_mi"]
    i = int(np.argmax(exp.mean(axis=1)))
    sel = np.arange(len(gains)) <= i
    dev = np.abs(exp.mean(1) - mod.mean(1))[sel]
    se = np.sqrt(S.se(exp) ** 2 + S.se(mod) ** 2)[sel]
    np_dev = np.abs(d["np_mi"].mean(1) - mod.mean(1))[sel]
    records = []
    for j, c in enumerate(gains[sel]):
        R = functools.partial(Record, group=f"c={c:g}", unit=" bit", fmt=".3f")
        records += [R("|MI robot - MI map|", float(dev[j]), "<=", float(AGREE_BIT + 3 * se[j]),
                      basis=f"{AGREE_BIT} bit + 3 SE at every gain up to the MI maximum (as "
                            "fig3.agreement)", key=f"dev_c{c:g}"),
                    R("3 SE", float(3 * se[j]), key=f"3se_c{c:g}"),
                    R("numpy arena", float(np_dev[j]), key=f"numpy_dev_c{c:g}")]
    ok = not failing(records)
    # a deviation beyond 0.05 bit + 3 SE is significant at any size; agreement inside a
    # 3 SE wider than DECIDE_BIT is not evidence of agreement
    decided = not ok or bool(np.all(3 * se <= DECIDE_BIT))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim=_CLAIM_AGREE,
        preface=(f"{_size_text(ctx)}; below the MuJoCo MI peak (c <= {gains[i]:g}), robot "
                 "against the map, the numpy arena on the same gains, robots and noise "
                 "beside it"),
        tolerance=f"{tolerance_text(records)}; agreement counts only if 3 SE <= {DECIDE_BIT} "
                  "bit",
        message=("" if decided else
                 f"Undecided: 3 SE up to {3 * se.max():.3f} > {DECIDE_BIT} bit; "
                 f"{_UNDECIDED}. ")
        + "Below the peak the wheels follow the servo targets, so the sensor series is "
          "the map's unless the 3-D body's servo lag or wheel slip changes it.",
        values={"dev_below_peak": dev.tolist(), "se_below_peak": se.tolist(),
                "decided": decided})


@check("sec4.3.mujoco.faster_decay", paper_ref="Sec. 4.3, Fig. 3 (beyond the paper: MuJoCo)",
       kind="extension", cost="quick", requires=("mujoco",),
       title="Sec. 4.3 faster decay above the MI peak on the MuJoCo robot")
def mujoco_faster_decay(ctx):
    # the numpy arena's criterion (sec4.3.faster_decay): where the MI falls below half its
    # peak, per robot and per model chain run as long, bootstrap over both
    d = sweep(ctx)
    gains = d["gains"]
    c_rob, c_mod, delta, u, _, decided = drop_comparison(
        gains, d["mi"], d["model_mi"], ctx.rng("sec4.3.mujoco.faster_decay"))
    np_rob, _, np_delta, np_u, _, np_decided = drop_comparison(
        gains, d["np_mi"], d["model_mi"], ctx.rng("sec4.3.mujoco.faster_decay.numpy"))
    decided = decided and d["mi"].shape[1] >= MIN_ROBOTS

    def halves(v):
        return ", ".join("never" if math.isnan(c) else f"{c:.3f}" for c in v)

    R = functools.partial(Record, fmt=".3f", group="MuJoCo")
    N = functools.partial(Record, fmt=".3f", group="numpy arena")
    return measured(
        [R("model - robot delta", delta, ">", 0, fmt="+.3f", key="delta",
           basis="as sec4.3.faster_decay: the robot's MI halves earlier, delta = mean "
                 "c_half(model) - mean c_half(robot)"),
         R("u", u, key="u"),
         N("model - robot delta", np_delta, fmt="+.3f", key="numpy_delta"),
         N("u", np_u, key="numpy_u")],
        met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim="the empirical MI decays faster above its maximum than the MI of the model "
              "dynamics (the robot in MuJoCo)",
        preface=(f"{_size_text(ctx)}; gain where the MI falls below half its peak, per "
                 f"MuJoCo robot: {halves(c_rob)}; per model chain (as long): "
                 f"{halves(c_mod)}; numpy arena (same gains, robots, noise and steps), per "
                 f"robot: {halves(np_rob)} ({'decided' if np_decided else 'undecided'})"),
        tolerance="as sec4.3.faster_decay: decided when |delta| > 2u (bootstrap over robots "
                  "and chains, floored at a quarter of the gain spacing at the drop) and >= "
                  f"{MIN_ROBOTS} robots; reproduced when then delta > 0 (so delta > 2u)",
        message=("Inconclusive: |delta| <= 2u, or a curve never halves on the gain grid; "
                 "what would decide it: longer MuJoCo runs (the MI above the peak keeps "
                 "falling as the run grows past the mixing time), more robots, gains "
                 "beyond the drop. " if not decided else "")
        + "The model is the tanh map run as long as the robots, so the finite-run bias of "
          "the 30-bin MI is the same on both sides.",
        values={"c_half_robot": c_rob.tolist(), "c_half_model": c_mod.tolist(),
                "delta": delta, "u": u, "decided": decided,
                "numpy_c_half_robot": np_rob.tolist(), "numpy_delta": np_delta})
