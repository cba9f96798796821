"""Sec. 4.3's explanation of the faster decay of the empirical MI, tested in the arena.

"The faster decay of the empirical MI probably is due to the fact that the robot has a
rather large mass which stabilizes any rotational mode against being switched by the
noise.  Thus, once the robot has entered a rotational mode (by a collision with an
obstacle) it will stay in it for the rest of the sampling time."  Three rows: is the
robot's MI above its peak below the model's (the faster decay itself, from the Fig. 3
sweep of :mod:`paper_checks.checks._arena_sweep`), and, with the body mass scaled by
0.25, 1 and 4 (common random numbers: the same starts and noise for every mass), does the
heavier robot stay longer in rotational modes, and does its MI decay faster above the peak?
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.records import Record, measured, tolerance_text

MASSES = (0.25, 1.0, 4.0)  # factors on the body mass 6.4 (wheels unchanged)
GAINS = (1.0, 1.05, 1.1, 1.15, 1.2, 1.3, 1.4, 1.5)  # up to 1.5: the x4 MI still rises at 1.3
OFFSET = 0.1  # matched regimes: compare masses at this gain offset above each mass's own peak
QUICK = dict(n_steps=10_000, n_chains=2)  # --quick
PAPER = dict(n_steps=S.PAPER["n_steps"], n_chains=2)  # the paper's run length (the default)
DECIMATE = 5  # sensor samples every 0.05 s for the mode analysis
SMOOTH = 5  # moving average over 5 samples (0.25 s): the noise sigma/sqrt(25) = 0.012
ROT_LEVEL = 0.2  # |smoothed wheel rate| above this on both wheels, with opposite signs
C_ROT = 1.1  # residence judged at gains >= this (collisions start rotations there)
RATIO = 1.5  # "stays longer": residence ratio x4 / x0.25 at least this, and monotone
DECAY_BIT = 0.1  # "a faster decay": decay x4 - x0.25 above this (bit), and monotone


def rotation_spells(sensors, dt_rec):
    """Rotational-mode statistics of recorded sensor series ``(n, G, R, 2)``.

    Returns the fraction of time in a rotational mode (both smoothed wheel rates beyond
    ``ROT_LEVEL`` with opposite signs: turning on the spot), the mean spell length in
    seconds, and the fraction of that time in spells that last to the end of the run
    (censored), each of shape ``(G, R)``.
    """
    k = np.ones(SMOOTH) / SMOOTH
    n, G, R, _ = sensors.shape
    frac, mean_s, cens = (np.zeros((G, R)) for _ in range(3))
    for g in range(G):
        for r in range(R):
            m = [np.convolve(sensors[:, g, r, w], k, mode="valid") for w in (0, 1)]
            rot = (m[0] * m[1] < 0) & (np.minimum(np.abs(m[0]), np.abs(m[1])) > ROT_LEVEL)
            edges = np.diff(np.r_[0, rot.astype(np.int8), 0])
            start, stop = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
            length = stop - start
            frac[g, r] = rot.mean()
            mean_s[g, r] = length.mean() * dt_rec if length.size else 0.0
            cens[g, r] = (length[stop == rot.size].sum() / rot.sum()) if rot.any() else 0.0
    return frac, mean_s, cens


def mass_task(mass_factor, gains, n_steps, n_chains, noise_seed, rng=None) -> dict:
    """One body mass: robots at every gain (noise and starts from ``noise_seed``, the same
    for every mass; the sweep's own ``rng`` is unused), MI and rotational-mode statistics."""
    from predinfo_theory.arena import RobotParams, run

    params = RobotParams(body_mass=RobotParams().body_mass * mass_factor)
    r = run(np.asarray(gains, float), S.SIGMA, n_steps, n_chains=n_chains, rng=noise_seed,
            params=params, decimate=DECIMATE, record_poses=False, progress=False)
    frac, mean_s, cens = rotation_spells(r.sensors, r.dt * r.decimate)
    return dict(mi=r.mutual_information().mean(axis=-1), rot_frac=frac, rot_s=mean_s,
                censored=cens, deadlock=r.deadlock_fraction(),
                body_mass=np.array(params.body_mass))


def _mass_runs(ctx) -> dict:
    sz = PAPER if ctx.paper_size else QUICK
    seed = ctx.stream_seed("sec4.3.mass")

    def compute():
        from predinfo_theory.sweeps import sweep

        # one task per mass on the run's executor (--executor; default in-process with
        # --quick, local processes at paper size): the same numbers on every executor
        res = sweep(mass_task, {"mass_factor": list(MASSES), "gains": [GAINS],
                                "n_steps": [sz["n_steps"]], "n_chains": [sz["n_chains"]],
                                "noise_seed": [seed]},
                    executor=ctx.sweep_executor(), rng=seed,
                    store=ctx.sweep_store(__name__), progress=ctx.progress)
        if res.errors:
            raise RuntimeError(next(iter(res.errors.values())))
        parts = list(res.values.reshape(-1))
        return {k: np.stack([p[k] for p in parts]) for k in parts[0]}

    m, g, r = len(MASSES), len(GAINS), sz["n_chains"]
    expect = {"mi": (m, g, r), "rot_frac": (m, g, r), "rot_s": (m, g, r),
              "censored": (m, g, r), "body_mass": (m,)}
    d = ctx.cached("sec4.3.mass", compute, expect=expect, masses=list(MASSES),
                   gains=list(GAINS), seed=seed, **sz)
    return d, sz


def _size(sz):
    return (f"{len(MASSES)} masses x {len(GAINS)} gains x {sz['n_chains']} robots x "
            f"{sz['n_steps']} steps (common random numbers)")


def half_drop(gains, curve):
    """The gain above the peak of ``curve`` where it first falls below half its peak
    (linear interpolation between grid points); ``nan`` if it never does on the grid."""
    i = int(np.argmax(curve))
    half = curve[i] / 2
    for j in range(i + 1, len(gains)):
        if curve[j] < half:
            f = (curve[j - 1] - half) / (curve[j - 1] - curve[j])
            return float(gains[j - 1] + f * (gains[j] - gains[j - 1]))
    return float("nan")


def drop_comparison(gains, robot, model, rng, n_boot: int = 4000):
    """Where the robot's and the model's MI drop: ``c_half`` per robot and per model chain
    (:func:`half_drop` of each column of ``robot`` (gain, robot) and ``model`` (gain,
    chain)), ``delta`` = mean c_half(model) - mean c_half(robot) (> 0: the robot's MI drops
    earlier), its bootstrap sd ``u`` over robots and chains (floored at a quarter of the
    gain spacing at the drop: the grid limits the resolution too, the convention of
    ``S.argmax_with_spread``), that ``spacing``, and whether ``|delta| > 2u`` decides it
    (never where a curve does not halve on the grid: censored).

    Returns ``(c_rob, c_mod, delta, u, spacing, decided)``.
    """
    gains = np.asarray(gains, float)
    c_rob = np.array([half_drop(gains, robot[:, j]) for j in range(robot.shape[1])])
    c_mod = np.array([half_drop(gains, model[:, j]) for j in range(model.shape[1])])
    if np.isnan(c_rob).any() or np.isnan(c_mod).any():
        nan = float("nan")
        return c_rob, c_mod, nan, nan, nan, False
    bm = c_mod[rng.integers(0, c_mod.size, (n_boot, c_mod.size))].mean(1)
    br = c_rob[rng.integers(0, c_rob.size, (n_boot, c_rob.size))].mean(1)
    delta = float(c_mod.mean() - c_rob.mean())
    k = int(np.clip(np.searchsorted(gains, np.r_[c_rob, c_mod].mean()), 1, len(gains) - 1))
    spacing = float(gains[k] - gains[k - 1])
    u = max(float((bm - br).std()), spacing / 4)
    return c_rob, c_mod, delta, u, spacing, abs(delta) > 2 * u


@check("sec4.3.faster_decay", paper_ref="Sec. 4.3, Fig. 3", kind="claim")
def sec43_faster_decay(ctx):
    # Issue 19: judged where the drop happens (the gain at which the MI falls below half its
    # peak, per robot and per model chain, bootstrap over both), not by the mean difference
    # over gains, which the gains where both curves sit at the floor dilute.
    d = S.sweep(ctx)
    gains = d["gains"]
    robot, model = d["mi"].mean(axis=-1), d["model_mi"]  # (gain, robot), (gain, chain)
    c_rob, c_mod, delta, u, spacing, decided = drop_comparison(
        gains, robot, model, ctx.rng("sec4.3.faster_decay"))
    # the earlier criterion, kept as information: mean of (model - robot) above the peak
    i = int(np.argmax(robot.mean(1)))
    above = (np.arange(len(gains)) > i) & (gains <= 1.3 + 1e-9)
    diff = (model.mean(1) - robot.mean(1))[above]
    records = [
        Record("delta = model - robot", delta, ">", 0, fmt="+.3f", key="delta"),
        Record("u", u, fmt=".3f", key="u"),
        # drop_comparison's decision, |delta| > 2u (never where a curve does not halve)
        Record("|delta|", abs(delta), ">", 2 * u, fmt=".3f", key="abs_delta"),
        Record("gain spacing at the drop", spacing, fmt=".3f", key="spacing")]
    records += [Record(f"c={c:g}", float(x), fmt="+.3f", key=f"model_minus_robot_c{c:g}",
                       group=f"model MI - robot MI above the robot's peak (c = {gains[i]:g}, "
                             "not judged)")
                for c, x in zip(gains[above], diff, strict=True)]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim="the empirical MI decays faster above its maximum than the MI of the model "
              "dynamics (Fig. 3)",
        preface=(f"{S.size_text(ctx, d)}: gain where the MI falls below half its peak, per "
                 f"robot: {', '.join(f'{c:.3f}' for c in c_rob)}; per model chain: "
                 f"{', '.join(f'{c:.3f}' for c in c_mod)}"),
        tolerance="delta = mean c_half(model) - mean c_half(robot): decided when |delta| > "
                  "2u (u: bootstrap sd over robots and chains, floored at a quarter of the "
                  "gain spacing at the drop), reproduced when delta > 2u; c_half = the gain "
                  "above the peak where the MI first falls below half its peak "
                  "(interpolated); model = the tanh map run as long",
        message=("Inconclusive: |delta| <= 2u (or a curve never halves on the grid); "
                 "what would decide it: more robots and chains, a finer gain grid "
                 "around the drop. " if not decided else "")
        + "The earlier criterion (mean of model - robot > 3 SE over the gains above the "
          "peak) is diluted by the gains where both curves sit at the floor and, in the "
          "quick mode, by one robot in runs 50 x shorter than the paper's.",
        values={"c_half_robot": c_rob.tolist(), "c_half_model": c_mod.tolist(),
                "gains_above": gains[above].tolist(), "model_minus_robot": diff.tolist()})


def matched(mi):
    """Per mass the gain of its own MI peak (robot mean), the gain ``OFFSET`` above it, and
    whether that regime is on the grid (the peak interior and peak + OFFSET <= the last
    gain): masses are compared at the same offset from their own peak."""
    g = np.asarray(GAINS)
    curve = mi.mean(axis=2)  # (mass, gain)
    peak = g[curve.argmax(axis=1)]
    target = peak + OFFSET
    on_grid = (peak < g[-1] - 1e-9) & (target <= g[-1] + 1e-9)
    return curve, peak, target, on_grid


def _masses_ok(d) -> bool:
    """The runs are the masses the rows name: body mass of each run = factor x nominal."""
    from predinfo_theory.arena import RobotParams

    want = np.asarray(MASSES) * RobotParams().body_mass
    return bool(np.allclose(np.asarray(d["body_mass"]).reshape(-1), want, rtol=1e-12))


def _at(values, target):
    """``values`` (mass, gain) interpolated at each mass's own ``target`` gain."""
    g = np.asarray(GAINS)
    return np.array([np.interp(t, g, v) for t, v in zip(target, values, strict=True)])


_UNDECIDED = ("Inconclusive: at least one mass has its MI peak on the grid's edge or no gain "
              f"{OFFSET} above it, so the masses cannot be compared in matched regimes. In "
              "this arena the body mass acts almost only through the servo torque cap "
              "(Coulomb friction makes accelerations mass-independent), so a heavier robot "
              "moves into another regime (its MI peak shifts to larger c) instead of "
              "stabilising the existing modes. What would decide it: gains far enough above "
              "the heavy robot's own peak, or a model in which the mass acts through inertia "
              "(rolling friction instead of Coulomb friction). ")


def _mass_check(d) -> Record:
    """The consistency record of the mass rows: the runs have the masses the rows name."""
    return Record(f"run body masses = {list(MASSES)} x nominal", _masses_ok(d), "true",
                  key="masses_as_named")


def _increasing(values, name, unit, key) -> list[Record]:
    """``values`` (per mass) increasing with the mass: one record per step to the next."""
    return [Record(f"{name} x{m1:g} - x{m0:g}", float(v1 - v0), ">", 0, unit=unit,
                   fmt="+.2f", key=f"{key}_x{m1:g}_minus_x{m0:g}",
                   basis=f"{name} increasing with the mass")
            for m0, m1, v0, v1 in zip(MASSES, MASSES[1:], values, values[1:], strict=False)]


@check("sec4.3.mass_residence", kind="claim")
def sec43_mass_residence(ctx):
    d, sz = _mass_runs(ctx)
    curve, peak, target, on_grid = matched(d["mi"])
    spell = d["rot_s"].mean(axis=2)  # (mass, gain) mean rotational spell in s
    res = _at(spell, target)
    frac = _at(d["rot_frac"].mean(axis=2), target)
    cens = _at(d["censored"].mean(axis=2), target)
    decided = bool(on_grid.all())
    ratio = float(res[-1] / res[0]) if res[0] > 0 else float("inf")
    i115 = GAINS.index(1.15)
    records = []
    for m, p, t, r, f, c, og in zip(MASSES, peak, target, res, frac, cens, on_grid,
                                    strict=True):
        R = functools.partial(Record, group=f"mass x{m:g}{'' if og else ' (off the grid)'}")
        records += [R("MI peak at c", float(p), fmt="g", key=f"peak_x{m:g}"),
                    R(f"at c = peak + {OFFSET}", float(t), fmt="g", key=f"target_x{m:g}"),
                    R("mean rotational spell", float(r), unit=" s", fmt=".2f",
                      key=f"residence_s_x{m:g}"),
                    R("time rotating", float(f), fmt=".0%", key=f"rotating_fraction_x{m:g}"),
                    R("of it cut by the run's end", float(c), fmt=".0%",
                      key=f"censored_fraction_x{m:g}")]
    records += _increasing(res, "mean spell", " s", "residence")
    records.append(Record(f"residence x{MASSES[-1]:g} / x{MASSES[0]:g}", ratio, ">=", RATIO,
                          fmt=".2f", key="ratio",
                          basis="the heavy robot stays markedly longer"))
    records += [Record(f"x{m:g}", float(v), unit=" s", fmt=".1f", key=f"spell_c1.15_x{m:g}",
                       group="spells at the common gain c = 1.15 (not judged)")
                for m, v in zip(MASSES, spell[:, i115], strict=True)]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        consistency=[_mass_check(d)], decided=decided,
        claim="the robot's rather large mass stabilizes any rotational mode against being "
              "switched by the noise: a heavier robot stays longer in a rotational mode",
        preface=f"{_size(sz)}, each mass at its own MI peak + {OFFSET}",
        tolerance=f"matched regimes (each mass at its own MI peak + {OFFSET}; decided only if "
                  f"every mass has its peak inside the grid {GAINS[0]}..{GAINS[-1]} and that "
                  f"gain on it): {tolerance_text(records)}; rotational mode: both wheel rates "
                  f"(smoothed over {SMOOTH * DECIMATE} steps) beyond {ROT_LEVEL} with opposite "
                  "signs; failed if the runs' body masses are not the named factors x 6.4",
        message=(_UNDECIDED if not decided else "")
        + "Body mass scaled with the wheels unchanged (common random numbers); the wheel "
          "load (hence the traction limit) scales with the weight, the servo torque cap "
          "does not.",
        values={"masses": list(MASSES), "peak": peak.tolist(), "target": target.tolist(),
                "residence_s": res.tolist(), "rotating_fraction": frac.tolist(),
                "censored_fraction": cens.tolist(), "decided": decided})


@check("sec4.3.mass_decay", kind="claim")
def sec43_mass_decay(ctx):
    d, sz = _mass_runs(ctx)
    curve, peak, target, on_grid = matched(d["mi"])
    top = curve.max(axis=1)
    decay = top - _at(curve, target)  # from each mass's own peak to OFFSET above it
    decided = bool(on_grid.all())
    i115 = GAINS.index(1.15)
    records = []
    for m, t, p, dc, tg, og in zip(MASSES, top, peak, decay, target, on_grid, strict=True):
        R = functools.partial(Record, group=f"mass x{m:g}{'' if og else ' (off the grid)'}")
        records += [R("MI peak", float(t), unit=" bit", fmt=".2f", key=f"mi_peak_x{m:g}"),
                    R("at c", float(p), fmt="g", key=f"peak_x{m:g}"),
                    R("decay", float(dc), unit=" bit", fmt=".2f", key=f"decay_x{m:g}"),
                    R("by c", float(tg), fmt="g", key=f"target_x{m:g}")]
    records += _increasing(decay, "decay", " bit", "decay")
    records.append(Record(f"decay x{MASSES[-1]:g} - x{MASSES[0]:g}",
                          float(decay[-1] - decay[0]), ">", DECAY_BIT, unit=" bit",
                          fmt="+.2f", key="decay_span", basis="a markedly faster decay"))
    records += [Record(f"x{m:g}", float(v), unit=" bit", fmt=".2f", key=f"mi_c1.15_x{m:g}",
                       group="MI at the common gain c = 1.15 (not judged)")
                for m, v in zip(MASSES, curve[:, i115], strict=True)]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        consistency=[_mass_check(d)], decided=decided,
        claim="because of its mass the robot's MI decays faster above the peak (a heavier "
              "robot: a faster decay)",
        preface=_size(sz),
        tolerance=f"matched regimes (decay = MI peak - MI at each mass's own peak + {OFFSET}; "
                  f"decided only if every mass has its peak inside the grid and that gain "
                  f"on it): {tolerance_text(records)}; failed if the runs' body masses are "
                  "not the named factors x 6.4",
        message=(_UNDECIDED if not decided else "")
        + "Body mass scaled with the wheels unchanged (common random numbers); failed if "
          "the runs' body masses are not the named factors x 6.4.",
        values={"masses": list(MASSES), "gains": list(GAINS), "mi": curve.tolist(),
                "peak": peak.tolist(), "decay": decay.tolist(), "decided": decided})
