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

import numpy as np

from paper_checks import Outcome, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._common import judged as _judged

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
    map_ok = bool(np.all(np.abs(model) <= MAP_TOL))
    # non-Markovian at a gain: every robot's CMI significant and above the map's by MAP_TOL
    sig = np.all(p <= ALPHA, axis=1) & (robot.mean(axis=1) - model.mean(axis=1) > MAP_TOL)
    decided = bool(sig.any())
    rows = "; ".join(
        f"c={c:g}: robot {robot[i].mean():+.4f} bit (p = "
        + ", ".join(f"{q:.2f}" for q in p[i]) + f"), map {model[i].mean():+.4f} bit"
        for i, c in enumerate(GAINS))
    return Outcome(
        _judged(decided, consistent=map_ok, decided=decided),
        claim="the physical system is non-Markovian (so a larger time horizon than one step "
              "is needed): I(X_{t+1}; X_{t-1} | X_t) > 0 for the robot's sensors, = 0 for "
              "the map",
        observed=(f"{len(GAINS)} gains x {sz['n_chains']} robots x {sz['n_steps']} steps, "
                  f"left wheel sensor, KSG (k = 4) with {N_PERM} permutations: {rows}; map "
                  f"{'~ 0' if map_ok else 'NOT ~ 0'} (|CMI| <= {MAP_TOL} bit)"),
        tolerance=(f"non-Markovian at a gain: p <= {ALPHA} for every robot and the robot mean "
                   f"above the map's by > {MAP_TOL} bit; reproduced if so at some gain (an "
                   "existence claim: a non-detection cannot contradict it, it is "
                   f"inconclusive); the map's |CMI| <= {MAP_TOL} bit at every gain (else "
                   "failed: the estimator is biased)"),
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
