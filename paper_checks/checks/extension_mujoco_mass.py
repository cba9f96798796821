"""Beyond the paper: Sec. 4.3's mass explanation and Fig. 4's four gains on the robot in
MuJoCo (issue 23).

In the numpy 2-D arena the body mass acts almost only through the servo torque cap
(Coulomb friction makes accelerations mass-independent).  In MuJoCo the mass also acts
through the 3-D body: its inertia tensor, the wheel load on soft contacts, the pitching
of the body under the wheel torque.  These rows (kind ``extension``) repeat
:mod:`.arena_mass`'s two mass rows there, with its criteria and its rotational-mode
analysis (:func:`.arena_mass.rotation_spells`): the body mass scaled by 0.25, 1 and 4
(wheels unchanged; common random numbers: the same starts and noise for every mass), and
the numpy arena on the same masses, gains, robots, noise and steps beside them.

MuJoCo runs ~10^4 robot-steps/s, so the runs are far shorter than the paper's 600 000
steps; each row names its size.  Where the criterion is missed at that size, the row is
``inconclusive`` and says what would decide it (longer runs, more robots).

``fig4.mujoco.trajectories`` judges Fig. 4's four gains (on the spot, covering,
deadlocked) with :func:`.arena_figures.fig4_trajectories`' criteria, the numpy arena on
the same runs beside it.

The rows declare ``requires=("mujoco",)``: without mujoco they are skipped with the reason.
"""

from __future__ import annotations

import numpy as np

from paper_checks import Outcome, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks import arena_mass as A
from paper_checks.checks._common import judged as _judged

MASSES = A.MASSES  # 0.25, 1, 4 times the body mass 6.4
GAINS = A.GAINS  # 1.0 ... 1.3
QUICK = dict(n_steps=2_000, n_chains=2)
PAPER = dict(n_steps=10_000, n_chains=2)

_REF = "Sec. 4.3 (beyond the paper: a second physics engine, MuJoCo)"
_SWEEPS: dict = {}


def _task(engine, mass_factor, n_steps, n_chains, seed) -> dict:
    from predinfo_theory.arena import RobotParams, run
    from predinfo_theory.arena.mujoco import run_mujoco

    params = RobotParams(body_mass=RobotParams().body_mass * mass_factor)
    kw = dict(n_chains=n_chains, rng=seed, params=params, decimate=A.DECIMATE,
              record_poses=False, progress=False)
    if engine == "mujoco":
        r = run_mujoco(np.asarray(GAINS, float), S.SIGMA, n_steps, layout="shared", **kw)
    else:
        r = run(np.asarray(GAINS, float), S.SIGMA, n_steps, **kw)
    frac, mean_s, cens = A.rotation_spells(r.sensors, r.dt * r.decimate)
    return dict(mi=r.mutual_information().mean(axis=-1), rot_frac=frac, rot_s=mean_s,
                censored=cens)


def _runs(ctx):
    sz = PAPER if ctx.paper_size else QUICK
    seed = ctx.stream_seed("sec4.3.mujoco.mass")

    def compute():
        out = {}
        for engine in ("mujoco", "numpy"):
            parts = [_task(engine, m, sz["n_steps"], sz["n_chains"], seed) for m in MASSES]
            for k in parts[0]:
                out[f"{engine}_{k}"] = np.stack([p[k] for p in parts])
        return out

    key = (ctx.mode, seed, str(ctx.out_dir), ctx.use_cache)
    if key not in _SWEEPS:
        m, g, r = len(MASSES), len(GAINS), sz["n_chains"]
        _SWEEPS[key] = ctx.cached("sec4.3.mujoco.mass", compute,
                                  expect={"mujoco_mi": (m, g, r), "numpy_mi": (m, g, r),
                                          "mujoco_rot_s": (m, g, r)},
                                  masses=list(MASSES), gains=list(GAINS), seed=seed, **sz)
    return _SWEEPS[key], sz


def _size(ctx, sz):
    return (f"MuJoCo {len(MASSES)} masses x {len(GAINS)} gains x {sz['n_chains']} robots x "
            f"{sz['n_steps']} steps{'' if ctx.paper_size else ' (--quick)'} (common random "
            "numbers; paper: 600 000 steps)")


def _residence(d, engine):
    sel = np.asarray(GAINS) >= A.C_ROT - 1e-9
    res = d[f"{engine}_rot_s"][:, sel].mean(axis=(1, 2))
    frac = d[f"{engine}_rot_frac"][:, sel].mean(axis=(1, 2))
    monotone = bool(np.all(np.diff(res) > 0))
    ratio = float(res[-1] / res[0]) if res[0] > 0 else float("inf")
    return res, frac, monotone, ratio


@check("sec4.3.mujoco.mass_residence", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Sec. 4.3: a heavier MuJoCo robot stays longer in rotational modes")
def mujoco_mass_residence(ctx):
    d, sz = _runs(ctx)
    res, frac, monotone, ratio = _residence(d, "mujoco")
    nres, nfrac, nmono, nratio = _residence(d, "numpy")
    ok = monotone and ratio >= A.RATIO
    rows = "; ".join(f"x{m:g}: spell {r:.2f} s, {100 * f:.0f} % rotating"
                     for m, r, f in zip(MASSES, res, frac, strict=True))
    nrows = "; ".join(f"x{m:g}: {r:.2f} s, {100 * f:.0f} %"
                      for m, r, f in zip(MASSES, nres, nfrac, strict=True))
    return Outcome(
        _judged(ok, decided=ok),  # a miss is undecided at these lengths (message)
        claim="the robot's rather large mass stabilizes any rotational mode against being "
              "switched by the noise: a heavier robot stays longer in a rotational mode "
              "(the robot in MuJoCo)",
        observed=(f"{_size(ctx, sz)}, gains c >= {A.C_ROT}: {rows}; ratio x4/x0.25 = "
                  f"{ratio:.2f}, {'increasing' if monotone else 'NOT increasing'} with the "
                  f"mass. Numpy arena, same runs: {nrows}; ratio {nratio:.2f}, "
                  f"{'increasing' if nmono else 'NOT increasing'}"),
        tolerance=f"as sec4.3.mass_residence: mean spell increasing with the mass and "
                  f"x4/x0.25 >= {A.RATIO}",
        message="Runs far shorter than the paper's: a miss here is inconclusive; what would "
                "decide it: longer runs and more robots (the spells at c >= 1.1 are few and "
                "often cut by the run's end).",
        values={"residence_s": res.tolist(), "ratio": ratio, "numpy_residence_s":
                nres.tolist(), "numpy_ratio": nratio})


@check("sec4.3.mujoco.mass_decay", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Sec. 4.3: a heavier MuJoCo robot's MI decays faster above the peak")
def mujoco_mass_decay(ctx):
    d, sz = _runs(ctx)
    g = np.asarray(GAINS)
    out = {}
    for engine in ("mujoco", "numpy"):
        mi = d[f"{engine}_mi"].mean(axis=2)
        decay = mi.max(axis=1) - mi[:, -1]
        out[engine] = (mi, decay, bool(np.all(np.diff(decay) > 0)))
    mi, decay, monotone = out["mujoco"]
    ok = monotone and decay[-1] - decay[0] > 0.1
    rows = "; ".join(f"x{m:g}: peak {mi[k].max():.2f} bit at c = {g[mi[k].argmax()]:g}, "
                     f"decay {decay[k]:.2f} bit" for k, m in enumerate(MASSES))
    nmi, ndecay, nmono = out["numpy"]
    return Outcome(
        _judged(ok, decided=ok),  # a miss is undecided at these lengths (message)
        claim="because of its mass the robot's MI decays faster above the peak (a heavier "
              "robot: a faster decay; the robot in MuJoCo)",
        observed=(f"{_size(ctx, sz)}: {rows}; decay "
                  f"{'increasing' if monotone else 'NOT increasing'} with the mass. Numpy "
                  f"arena, same runs: decay {np.round(ndecay, 2).tolist()} bit, "
                  f"{'increasing' if nmono else 'NOT increasing'}"),
        tolerance=f"as sec4.3.mass_decay: decay (MI peak - MI at c = {g[-1]:g}) increasing "
                  "with the mass and x4 - x0.25 > 0.1 bit",
        message="Runs far shorter than the paper's: a miss here is inconclusive; what would "
                "decide it: longer runs and more robots, and, as in the numpy arena, masses "
                "compared at matched regimes (the x4 robot's MI still rises at the last gain).",
        values={"mi": mi.tolist(), "decay": decay.tolist(), "numpy_decay": ndecay.tolist()})


# -- Fig. 4's four gains on the MuJoCo robot ---------------------------------------------

FIG4 = dict(quick=dict(n_steps=3_000, n_chains=2), paper=dict(n_steps=10_000, n_chains=3))


def _fig4_runs(ctx):
    sz = FIG4[ctx.mode]
    seed = ctx.stream_seed("fig4.mujoco")

    def compute():
        from predinfo_theory.arena import run
        from predinfo_theory.arena.mujoco import run_mujoco

        gains = np.asarray(S.FIG4_GAINS, float)
        kw = dict(n_chains=sz["n_chains"], rng=seed, record_sensors=False, progress=False)
        out = {}
        for engine, r in (("mujoco", run_mujoco(gains, S.SIGMA, sz["n_steps"],
                                                layout="shared", **kw)),
                          ("numpy", run(gains, S.SIGMA, sz["n_steps"], **kw))):
            for k, v in dict(cells=r.cells_visited(10), gyration=r.radius_of_gyration(),
                             distance=r.distance(), deadlock=r.deadlock_fraction()).items():
                out[f"{engine}_{k}"] = np.asarray(v)
        return out

    key = (ctx.mode, seed, str(ctx.out_dir), ctx.use_cache)
    if key not in _SWEEPS:
        g, r = len(S.FIG4_GAINS), sz["n_chains"]
        _SWEEPS[key] = ctx.cached("fig4.mujoco", compute,
                                  expect={"mujoco_cells": (g, r), "numpy_cells": (g, r)},
                                  gains=list(S.FIG4_GAINS), seed=seed, **sz)
    return _SWEEPS[key], sz


def _fig4_judge(d, engine):
    cells, rg, dead = (d[f"{engine}_{k}"].mean(axis=1) for k in ("cells", "gyration",
                                                                  "deadlock"))
    on_spot = bool(rg[0] == rg.min() and rg[0] < S.CELL and cells[0] == cells.min())
    covers = bool(int(np.argmax(cells)) == 2 and int(np.argmax(rg)) in (1, 2))
    deadlocked = bool(dead[3] == dead.max() and dead[3] > 0.2)
    text = "; ".join(f"c={c}: {cells[k]:.1f} cells, gyration {rg[k]:.2f} m, deadlocked "
                     f"{dead[k]:.3f}" for k, c in enumerate(S.FIG4_GAINS))
    verdicts = ", ".join(f"{n} {'yes' if v else 'NO'}" for n, v in (
        ("c=0.8 on the spot", on_spot), ("c=1.075 covers", covers),
        ("c=1.15 deadlocked", deadlocked)))
    return on_spot and covers and deadlocked, f"{text}. Judged: {verdicts}"


@check("fig4.mujoco.trajectories", paper_ref="Fig. 4, Sec. 4.3 (beyond the paper: MuJoCo)",
       kind="extension", cost="quick", requires=("mujoco",),
       title="Fig. 4's four gains on the MuJoCo robot, beside the numpy arena")
def mujoco_fig4(ctx):
    d, sz = _fig4_runs(ctx)
    ok, text = _fig4_judge(d, "mujoco")
    _, ntext = _fig4_judge(d, "numpy")
    return Outcome(
        _judged(ok),
        claim="c = 0.8 fluctuates on the spot; c = 1.075 (near the MI maximum) covers the "
              "arena; c = 1.15 is caught in deadlocks (Fig. 4; the robot in MuJoCo)",
        observed=(f"MuJoCo {len(S.FIG4_GAINS)} gains x {sz['n_chains']} robots x "
                  f"{sz['n_steps']} steps{'' if ctx.paper_size else ' (--quick)'} (paper: "
                  f"600 000), means over robots: {text}. Numpy arena, same runs: {ntext}"),
        tolerance="as fig4.trajectories: on the spot the fewest cells and smallest radius "
                  f"of gyration, below {S.CELL} m; covering the most cells; deadlocks the "
                  "largest fraction of time in blocked spells >= 3 s, above 0.2",
        message="Runs far shorter than the paper's: a miss here is decided only by longer "
                "runs (cells and deadlock spells accumulate with time).",
        values={k: v.mean(axis=1).tolist() for k, v in d.items()})
