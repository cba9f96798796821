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

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks import arena_mass as A
from paper_checks.records import Record, failing, measured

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
    ratio = float(res[-1] / res[0]) if res[0] > 0 else float("inf")
    return res, frac, ratio


def _increasing(name, y, *, unit, basis, key, group, judged=True):
    """Records of ``y`` (per mass) rising with the mass: one per step, ``y[k+1] - y[k] > 0``
    (all of them: ``np.all(np.diff(y) > 0)``); unjudged for the numpy arena beside it."""
    crit = dict(criterion=">", limit=0, basis=basis) if judged else {}
    return [Record(f"{name} x{b:g} - x{a:g}", float(y[k + 1] - y[k]), unit=unit, fmt="+.2f",
                   key=f"{key}_x{b:g}_minus_x{a:g}", group=group, **crit)
            for k, (a, b) in enumerate(zip(MASSES[:-1], MASSES[1:], strict=True))]


_ENGINES = (("mujoco", "MuJoCo", ""), ("numpy", "numpy arena", "numpy_"))


@check("sec4.3.mujoco.mass_residence", paper_ref=_REF, kind="extension", cost="quick",
       requires=("mujoco",),
       title="Sec. 4.3: a heavier MuJoCo robot stays longer in rotational modes")
def mujoco_mass_residence(ctx):
    d, sz = _runs(ctx)
    res, _, ratio = _residence(d, "mujoco")
    nres, _, nratio = _residence(d, "numpy")
    basis = "as sec4.3.mass_residence: mean spell increasing with the mass"
    records = []
    for engine, label, pre in _ENGINES:
        judged = engine == "mujoco"
        r_, f_, q = _residence(d, engine)
        for m, r, f in zip(MASSES, r_, f_, strict=True):
            R = functools.partial(Record, group=f"{label} x{m:g}")
            records += [R("spell", float(r), unit=" s", fmt=".2f", key=f"{pre}spell_x{m:g}"),
                        R("rotating", float(100 * f), unit=" %", fmt=".0f",
                          key=f"{pre}rotating_x{m:g}")]
        records += _increasing("mean spell", r_, unit=" s", basis=basis, key=f"{pre}spell",
                               group=label, judged=judged)
        records.append(Record("ratio x4/x0.25", q, *((">=", A.RATIO) if judged else ()),
                              fmt=".2f", basis="and the x4/x0.25 ratio", group=label,
                              key=f"{pre}ratio"))
    ok = not failing(records)
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        decided=ok,  # a miss is undecided at these lengths (message)
        claim="the robot's rather large mass stabilizes any rotational mode against being "
              "switched by the noise: a heavier robot stays longer in a rotational mode "
              "(the robot in MuJoCo)",
        preface=f"{_size(ctx, sz)}, gains c >= {A.C_ROT}; the numpy arena on the same runs "
                "beside it",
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
    basis = (f"as sec4.3.mass_decay: decay (MI peak - MI at c = {g[-1]:g}) increasing "
             "with the mass")
    records, out = [], {}
    for engine, label, pre in _ENGINES:
        judged = engine == "mujoco"
        mi = d[f"{engine}_mi"].mean(axis=2)
        decay = mi.max(axis=1) - mi[:, -1]
        out[engine] = mi, decay
        for k, m in enumerate(MASSES):
            R = functools.partial(Record, unit=" bit", fmt=".2f", group=f"{label} x{m:g}")
            if judged:  # the numpy arena: its decay only
                records += [R("peak", float(mi[k].max()), key=f"peak_x{m:g}"),
                            R("at c", float(g[mi[k].argmax()]), unit="", fmt="g",
                              key=f"peak_c_x{m:g}")]
            records.append(R("decay", float(decay[k]), key=f"{pre}decay_x{m:g}"))
        records += _increasing("decay", decay, unit=" bit", basis=basis, key=f"{pre}decay",
                               group=label, judged=judged)
        records.append(Record("decay x4 - x0.25", float(decay[-1] - decay[0]),
                              *((">", 0.1) if judged else ()), unit=" bit", fmt="+.2f",
                              basis="and x4 - x0.25", group=label,
                              key=f"{pre}decay_x4_minus_x0.25"))
    mi, decay = out["mujoco"]
    ndecay = out["numpy"][1]
    ok = not failing(records)
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        decided=ok,  # a miss is undecided at these lengths (message)
        claim="because of its mass the robot's MI decays faster above the peak (a heavier "
              "robot: a faster decay; the robot in MuJoCo)",
        preface=f"{_size(ctx, sz)}; the numpy arena on the same runs beside it",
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


def _fig4_records(d, engine, label, pre):
    """The per-gain means over robots, and Fig. 4's three verdicts as records with
    :func:`.arena_figures.fig4_trajectories`' criteria (``x == y.min()`` as ``x <= min of
    the others``, ``argmax == k`` as ``> the earlier, >= the later gains``)."""
    cells, rg, dead = (d[f"{engine}_{k}"].mean(axis=1) for k in ("cells", "gyration",
                                                                  "deadlock"))
    info = []
    for k, c in enumerate(S.FIG4_GAINS):
        R = functools.partial(Record, group=f"{label} c={c}")
        info += [R("cells", float(cells[k]), fmt=".1f", key=f"{pre}cells_c{c}"),
                 R("gyration", float(rg[k]), unit=" m", fmt=".2f", key=f"{pre}gyration_c{c}"),
                 R("deadlocked", float(dead[k]), fmt=".3f", key=f"{pre}deadlocked_c{c}")]
    spot = "on the spot (c=0.8): the smallest radius of gyration and the fewest cells"
    cover = ("covering (c=1.075): the most cells, and the largest radius of gyration at "
             "c=1.0 or 1.075")
    block = "deadlocked (c=1.15): the largest fraction of time in blocked spells >= 3 s"
    gm = float(max(rg[1], rg[2]))
    G = functools.partial(Record, group=f"{label}, c=0.8 on the spot")
    verdicts = {"on_spot": [
        G("gyration vs the others' smallest", float(rg[0]), "<=", float(rg[1:].min()),
          unit=" m", fmt=".2f", basis=spot, key=f"{pre}on_spot_gyration_vs_min"),
        G("gyration", float(rg[0]), "<", S.CELL, unit=" m", fmt=".2f",
          basis="on the spot: radius of gyration", key=f"{pre}on_spot_gyration"),
        G("cells vs the others' fewest", float(cells[0]), "<=", float(cells[1:].min()),
          fmt=".1f", basis=spot, key=f"{pre}on_spot_cells_vs_min")]}
    G = functools.partial(Record, group=f"{label}, c=1.075 covers")
    verdicts["covers"] = [
        G("cells vs c=0.8, 1.0", float(cells[2]), ">", float(cells[:2].max()), fmt=".1f",
          basis=cover, key=f"{pre}covers_cells_vs_lower"),
        G("cells vs c=1.15", float(cells[2]), ">=", float(cells[3]), fmt=".1f", basis=cover,
          key=f"{pre}covers_cells_vs_higher"),
        G("largest gyration of c=1.0, 1.075 vs c=0.8", gm, ">", float(rg[0]), unit=" m",
          fmt=".2f", basis=cover, key=f"{pre}covers_gyration_vs_lower"),
        G("vs c=1.15", gm, ">=", float(rg[3]), unit=" m", fmt=".2f", basis=cover,
          key=f"{pre}covers_gyration_vs_higher")]
    G = functools.partial(Record, group=f"{label}, c=1.15 deadlocked", fmt=".3f")
    verdicts["deadlocked"] = [
        G("deadlocked vs the others' largest", float(dead[3]), ">=", float(dead[:3].max()),
          basis=block, key=f"{pre}deadlocked_vs_max"),
        G("deadlocked", float(dead[3]), ">", 0.2, basis="deadlocked: fraction of time",
          key=f"{pre}deadlocked")]
    return info, verdicts


@check("fig4.mujoco.trajectories", paper_ref="Fig. 4, Sec. 4.3 (beyond the paper: MuJoCo)",
       kind="extension", cost="quick", requires=("mujoco",),
       title="Fig. 4's four gains on the MuJoCo robot, beside the numpy arena")
def mujoco_fig4(ctx):
    d, sz = _fig4_runs(ctx)
    info, verdicts = _fig4_records(d, "mujoco", "MuJoCo", "")
    judged = [r for v in verdicts.values() for r in v]
    ninfo, nverdicts = _fig4_records(d, "numpy", "numpy arena", "numpy_")
    # the numpy arena beside it: its verdicts reported, not judged
    nsaid = [Record(what, not failing(nverdicts[name]), key=f"numpy_{name}",
                    group="numpy arena, judged the same way")
             for name, what in (("on_spot", "c=0.8 on the spot"), ("covers", "c=1.075 covers"),
                                ("deadlocked", "c=1.15 deadlocked"))]
    return measured(
        info + judged + ninfo + nsaid, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="c = 0.8 fluctuates on the spot; c = 1.075 (near the MI maximum) covers the "
              "arena; c = 1.15 is caught in deadlocks (Fig. 4; the robot in MuJoCo)",
        preface=(f"MuJoCo {len(S.FIG4_GAINS)} gains x {sz['n_chains']} robots x "
                 f"{sz['n_steps']} steps{'' if ctx.paper_size else ' (--quick)'} (paper: "
                 "600 000), means over robots, the numpy arena on the same runs beside it"),
        tolerance="as fig4.trajectories: on the spot (c=0.8) the fewest cells and smallest "
                  f"radius of gyration, below {S.CELL} m; covering (c=1.075) the most cells "
                  "and the largest radius of gyration at c=1.0 or 1.075; deadlocks (c=1.15) "
                  "the largest fraction of time in blocked spells >= 3 s, above 0.2 (ties: "
                  "'smallest', 'fewest', 'largest' allow them; 'the most' and the gyration "
                  "maximum are first argmaxes: > the earlier gains, >= the later)",
        message="Runs far shorter than the paper's: a miss here is decided only by longer "
                "runs (cells and deadlock spells accumulate with time).",
        values={k: v.mean(axis=1).tolist() for k, v in d.items()})
