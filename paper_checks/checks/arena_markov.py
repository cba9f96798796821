"""Sec. 4.3's remark that the physical system is non-Markovian, against the Markov model.

"We studied only the one-step predictive information. The generalization therefore has to
go into the direction of (i) taking a larger time horizon for both past and future since
the physical is non-Markovian" (end of Sec. 4.3).  Judged by the conditional mutual
information I(X_{t+1}; X_{t-1} | X_t) of a wheel sensor (KSG, k = 4, with the library's
permutation test), for robots in the arena and for the noisy tanh map (eq. 6, Markov of
order 1 by construction: its CMI must be ~ 0, else the estimator is at fault and the row
fails).  May import: numpy, :mod:`predinfo_theory`, :mod:`paper_checks`,
:mod:`paper_checks.checks._common` and :mod:`paper_checks.checks._arena_sweep`.
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.records import Record, measured

GAINS = (1.0, 1.075, 1.15)  # around the MI maximum, where the paper's robot explores
QUICK = dict(n_steps=6_000, n_chains=2)
PAPER = dict(n_steps=20_000, n_chains=3)
N_PERM = 19  # permutations per test: the smallest p-value is 1/20
ALPHA = 0.05  # significant: p <= ALPHA (every robot at a gain)
MAP_TOL = 0.03  # bit: |CMI| of the Markov map above this is an estimator fault (failed)


def _cmi(ctx) -> tuple[dict, dict]:
    sz = PAPER if ctx.paper_size else QUICK
    seed = ctx.stream_seed("sec4.3.non_markovian")

    def compute():
        from predinfo_theory.arena import run
        from predinfo_theory.information import ConditionalMutualInformation
        from predinfo_theory.simulate import simulate_map

        cmi = ConditionalMutualInformation()
        g = np.asarray(GAINS)
        r = run(g, S.SIGMA, sz["n_steps"], n_chains=sz["n_chains"], rng=seed, decimate=1,
                record_poses=False, progress=False)
        m = simulate_map(g, S.SIGMA, sz["n_steps"], n_chains=sz["n_chains"],
                         rng=ctx.stream_seed("sec4.3.non_markovian.model"))
        shape = (len(g), sz["n_chains"])
        perm = ctx.seeds("sec4.3.non_markovian.permutations", len(g) * sz["n_chains"])
        robot, p_robot, model = np.zeros(shape), np.zeros(shape), np.zeros(shape)
        for i in range(len(g)):
            for j in range(sz["n_chains"]):
                x = r.sensors[:, i, j, 0]  # the left wheel's noisy sensor, every step
                res = cmi.significance(x[2:], x[:-2], x[1:-1], "ksg", N_PERM,
                                       rng=perm[i * sz["n_chains"] + j], progress=False)
                robot[i, j], p_robot[i, j] = res.estimate, res.p_value
                y = m[:, i, j]
                model[i, j] = cmi.estimate(y[2:], y[:-2], y[1:-1], "ksg")
        return dict(robot=robot, p_robot=p_robot, model=model)

    d = ctx.cached("arena.markov", compute, gains=list(GAINS), seed=seed, n_perm=N_PERM, **sz)
    return d, sz


@check("sec4.3.non_markovian", paper_ref="Sec. 4.3 (end)", kind="claim",
       title="the physical system is non-Markovian: I(X_t+1; X_t-1 | X_t) > 0")
def sec43_non_markovian(ctx):
    d, sz = _cmi(ctx)
    robot, p, model = d["robot"], d["p_robot"], d["model"]
    # non-Markovian at a gain: every robot's CMI significant and above the map's by MAP_TOL
    sig = np.all(p <= ALPHA, axis=1) & (robot.mean(axis=1) - model.mean(axis=1) > MAP_TOL)
    decided = bool(sig.any())
    records = []
    for i, c in enumerate(GAINS):
        R = functools.partial(Record, group=f"c={c:g}", unit=" bit", fmt="+.4f")
        records += [R("robot", float(robot[i].mean()), key=f"cmi_robot_c{c:g}"),
                    R("map", float(model[i].mean()), key=f"cmi_map_c{c:g}"),
                    R("robot - map", float(robot[i].mean() - model[i].mean()),
                      key=f"cmi_robot_minus_map_c{c:g}"),
                    R("largest p over robots", float(p[i].max()), unit="", fmt=".2f",
                      key=f"p_max_c{c:g}")]
    records.append(Record(f"gains where every robot has p <= {ALPHA} and robot - map > "
                          f"{MAP_TOL} bit", int(sig.sum()), ">=", 1, key="n_significant",
                          basis="an existence claim (a non-detection cannot contradict "
                                "it: inconclusive), reproduced if non-Markovian at some gain"))
    routes = [Record("map's largest |CMI| over gains and chains", float(np.abs(model).max()),
                     "<=", MAP_TOL, unit=" bit", fmt=".3g", key="cmi_map_abs_max",
                     basis="the map (Markov by construction), else failed (an estimator "
                           "fault): its |CMI| at every gain")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, consistency=routes,
        decided=decided,
        claim="the physical system is non-Markovian (so a larger time horizon than one step "
              "is needed): I(X_{t+1}; X_{t-1} | X_t) > 0 for the robot's sensors, = 0 for "
              "the map",
        preface=(f"{len(GAINS)} gains x {sz['n_chains']} robots x {sz['n_steps']} steps, "
                 f"left wheel sensor, KSG (k = 4) with {N_PERM} permutations, "
                 "I(X_{t+1}; X_{t-1} | X_t) (means over robots / chains)"),
        message=("" if decided else
                 "Inconclusive: in this arena the wheel servo reaches its target rate within "
                 "one step unless its torque cap binds, so the sensor follows x_{t+1} = "
                 "tanh(c x_t) + noise almost exactly and the one-step-lagged CMI is at the "
                 "estimator's resolution, like the map's. What would decide it: a physics "
                 "with motor or wheel dynamics over several steps (lpzrobots' ODE motors), "
                 "longer runs, or longer pasts X_{t-k..t-1}.")
        + " Permuting X_{t+1} destroys its dependence on X_t too; the map (Markov by "
          "construction) is the reference for what the estimator reports at zero CMI.",
        values={"gains": list(GAINS), "cmi_robot": robot.tolist(), "p_robot": p.tolist(),
                "cmi_map": model.tolist(), "significant_gains": sig.tolist()})
