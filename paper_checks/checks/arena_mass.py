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

import numpy as np

from paper_checks import Outcome, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._common import judged as _judged

MASSES = (0.25, 1.0, 4.0)  # factors on the body mass 6.4 (wheels unchanged)
GAINS = (1.0, 1.05, 1.1, 1.15, 1.2, 1.3)
QUICK = dict(n_steps=10_000, n_robots=2)  # --quick
PAPER = dict(n_steps=S.PAPER["n_steps"], n_robots=2)  # the paper's run length (the default)
DECIMATE = 5  # sensor samples every 0.05 s for the mode analysis
SMOOTH = 5  # moving average over 5 samples (0.25 s): the noise sigma/sqrt(25) = 0.012
ROT_LEVEL = 0.2  # |smoothed wheel rate| above this on both wheels, with opposite signs
C_ROT = 1.1  # residence judged at gains >= this (collisions start rotations there)
RATIO = 1.5  # "stays longer": residence ratio x4 / x0.25 at least this, and monotone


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


def mass_task(mass_factor, gains, n_steps, n_robots, noise_seed, rng=None) -> dict:
    """One body mass: robots at every gain (noise and starts from ``noise_seed``, the same
    for every mass; the sweep's own ``rng`` is unused), MI and rotational-mode statistics."""
    from predinfo_theory.arena import RobotParams, run

    params = RobotParams(body_mass=RobotParams().body_mass * mass_factor)
    r = run(np.asarray(gains, float), S.SIGMA, n_steps, n_chains=n_robots, rng=noise_seed,
            params=params, decimate=DECIMATE, record_poses=False, progress=False)
    frac, mean_s, cens = rotation_spells(r.sensors, r.dt * r.decimate)
    return dict(mi=r.mutual_information().mean(axis=-1), rot_frac=frac, rot_s=mean_s,
                censored=cens, deadlock=r.deadlock_fraction())


def _mass_runs(ctx) -> dict:
    sz = PAPER if ctx.paper_size else QUICK
    seed = int(ctx.rng("sec4.3.mass").integers(2 ** 63))

    def compute():
        from predinfo_theory.sweeps import sweep

        # one task per mass on the run's executor (--executor; default in-process with
        # --quick, local processes at paper size): the same numbers on every executor
        res = sweep(mass_task, {"mass_factor": list(MASSES), "gains": [GAINS],
                                "n_steps": [sz["n_steps"]], "n_robots": [sz["n_robots"]],
                                "noise_seed": [seed]},
                    executor=ctx.sweep_executor(), rng=seed,
                    store=ctx.sweep_store(__name__), progress=ctx.progress)
        if res.errors:
            raise RuntimeError(next(iter(res.errors.values())))
        parts = list(res.values.reshape(-1))
        return {k: np.stack([p[k] for p in parts]) for k in parts[0]}

    m, g, r = len(MASSES), len(GAINS), sz["n_robots"]
    expect = {"mi": (m, g, r), "rot_frac": (m, g, r), "rot_s": (m, g, r),
              "censored": (m, g, r)}
    d = ctx.cached("sec4.3.mass", compute, expect=expect, masses=list(MASSES),
                   gains=list(GAINS), seed=seed, **sz)
    return d, sz


def _size(sz):
    return (f"{len(MASSES)} masses x {len(GAINS)} gains x {sz['n_robots']} robots x "
            f"{sz['n_steps']} steps (common random numbers)")


@check("sec4.3.faster_decay", paper_ref="Sec. 4.3, Fig. 3", kind="claim")
def sec43_faster_decay(ctx):
    d = S.sweep(ctx)
    gains = d["gains"]
    exp, mod = d["mi"].mean(axis=-1), d["model_mi"]
    i = int(np.argmax(exp.mean(1)))
    above = (np.arange(len(gains)) > i) & (gains <= 1.3 + 1e-9)
    diff = (mod.mean(1) - exp.mean(1))[above]  # > 0: the robot's MI lies below the model's
    se = np.sqrt(S.se(exp) ** 2 + S.se(mod) ** 2)[above]
    mean_diff = float(diff.mean())
    mean_se = float(np.sqrt((se ** 2).sum()) / diff.size)
    ok = mean_diff > 3 * mean_se
    rows = ", ".join(f"c={c:g}: {x:+.3f}" for c, x in zip(gains[above], diff, strict=True))
    return Outcome(
        _judged(ok),
        claim="the empirical MI decays faster above its maximum than the MI of the model "
              "dynamics (Fig. 3)",
        observed=(f"{S.size_text(ctx, d)}: model MI - robot MI above the robot's peak "
                  f"(c = {gains[i]:g}): {rows}; mean {mean_diff:+.3f} +- {mean_se:.3f} bit "
                  f"({'the robot decays faster' if ok else 'the robot does NOT decay faster'})"),
        tolerance="mean over the gains above the robot's MI maximum (up to c = 1.3) of "
                  "(model - robot) > 3 SE; model = the tanh map run as long",
        values={"gains_above": gains[above].tolist(), "model_minus_robot": diff.tolist(),
                "mean": mean_diff, "se": mean_se})


@check("sec4.3.mass_residence", paper_ref="Sec. 4.3", kind="claim")
def sec43_mass_residence(ctx):
    d, sz = _mass_runs(ctx)
    g = np.asarray(GAINS)
    sel = g >= C_ROT - 1e-9
    res = d["rot_s"][:, sel].mean(axis=(1, 2))  # (mass,) mean spell in s at c >= C_ROT
    frac = d["rot_frac"][:, sel].mean(axis=(1, 2))
    cens = d["censored"][:, sel].mean(axis=(1, 2))
    monotone = bool(np.all(np.diff(res) > 0))
    ratio = float(res[-1] / res[0]) if res[0] > 0 else float("inf")
    ok = monotone and ratio >= RATIO
    rows = "; ".join(f"mass x{m:g}: mean rotational spell {r:.2f} s, {100 * f:.0f} % of the "
                     f"time rotating, {100 * c:.0f} % of it in spells cut by the run's end"
                     for m, r, f, c in zip(MASSES, res, frac, cens, strict=True))
    return Outcome(
        _judged(ok),
        claim="the robot's rather large mass stabilizes any rotational mode against being "
              "switched by the noise: a heavier robot stays longer in a rotational mode",
        observed=(f"{_size(sz)}, gains c >= {C_ROT}: {rows}; residence x{MASSES[-1]:g} / "
                  f"x{MASSES[0]:g} = {ratio:.2f}, "
                  f"{'increasing' if monotone else 'NOT increasing'} with the mass"),
        tolerance=f"mean spell length increasing with the mass and x{MASSES[-1]:g}/"
                  f"x{MASSES[0]:g} >= {RATIO}; rotational mode: both wheel rates (smoothed "
                  f"over {SMOOTH * DECIMATE} steps) beyond {ROT_LEVEL} with opposite signs",
        message="Body mass scaled with the wheels unchanged; the wheel load (hence the "
                "traction limit) scales with the weight, the servo torque cap does not.",
        values={"masses": list(MASSES), "residence_s": res.tolist(),
                "rotating_fraction": frac.tolist(), "censored_fraction": cens.tolist(),
                "ratio": ratio})


@check("sec4.3.mass_decay", paper_ref="Sec. 4.3", kind="claim")
def sec43_mass_decay(ctx):
    d, sz = _mass_runs(ctx)
    g = np.asarray(GAINS)
    mi = d["mi"].mean(axis=2)  # (mass, gain)
    peak = mi.argmax(axis=1)
    decay = mi.max(axis=1) - mi[:, -1]  # from the peak down to the largest gain
    monotone = bool(np.all(np.diff(decay) > 0))
    ok = monotone and decay[-1] - decay[0] > 0.1
    rows = "; ".join(f"mass x{m:g}: MI peak {mi[k].max():.2f} bit at c = {g[peak[k]]:g}, "
                     f"{mi[k, -1]:.2f} bit at c = {g[-1]:g} (decay {decay[k]:.2f} bit)"
                     for k, m in enumerate(MASSES))
    return Outcome(
        _judged(ok),
        claim="because of its mass the robot's MI decays faster above the peak (a heavier "
              "robot: a faster decay)",
        observed=(f"{_size(sz)}: {rows}; decay "
                  f"{'increasing' if monotone else 'NOT increasing'} with the mass"),
        tolerance=f"decay (MI peak - MI at c = {g[-1]:g}) increasing with the mass and "
                  f"x{MASSES[-1]:g} - x{MASSES[0]:g} > 0.1 bit",
        values={"masses": list(MASSES), "gains": list(GAINS), "mi": mi.tolist(),
                "decay": decay.tolist()})
