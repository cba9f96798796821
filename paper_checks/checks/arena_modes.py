"""Sec. 4.3's rotational modes at the nominal mass: once in one, the robot stays in it.

"Thus, once the robot has entered a rotational mode (by a collision with an obstacle) it
will stay in it for the rest of the sampling time."  Judged on the mass runs of
:mod:`paper_checks.checks.arena_mass` (the x1 robot, common random numbers, rotational
spells from the smoothed wheel rates): the fraction of the rotating time that lies in a
spell cut by the end of the run (censored).  May import: numpy, :mod:`paper_checks` and
:mod:`paper_checks.checks.arena_mass`.
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import arena_mass as M
from paper_checks.records import Record, measured

STAY = 0.5  # "stays for the rest of the sampling time": most rotating time in the last spell
ROTATES = 0.05  # a gain counts only where the robot rotates at least this fraction of time


@check("sec4.3.stays", kind="claim",
       title="once in a rotational mode the robot stays in it for the rest of the run")
def sec43_stays(ctx):
    d, sz = M._mass_runs(ctx)
    g = np.asarray(M.GAINS)
    k = M.MASSES.index(1.0)
    sel = g >= M.C_ROT - 1e-9
    frac = d["rot_frac"][k][sel]  # (gain, robot)
    cens = d["censored"][k][sel]
    rot = frac.mean(axis=1) >= ROTATES
    decided = bool(rot.any())
    per_gain = cens.mean(axis=1)
    stay = (f"at every gain c >= {M.C_ROT} where the robot rotates >= {ROTATES:.0%} of the "
            "time, the share of the rotating time (mean over robots) in the spell that lasts "
            "to the run's end")
    records = []
    for c, f, q, judged in zip(g[sel], frac.mean(axis=1), per_gain, rot, strict=True):
        R = functools.partial(Record, group=f"c={c:g}", fmt=".0%")
        records += [R("time rotating", float(f), key=f"rotating_fraction_c{c:g}"),
                    R("of it in the spell cut by the run's end", float(q),
                      *((">=", STAY) if judged else (None, None)), basis=stay,
                      key=f"censored_fraction_c{c:g}")]
    records.append(Record(f"gains rotating >= {ROTATES:.0%} of the time", int(rot.sum()), ">=",
                          1, basis="inconclusive if the robot rotates at no such gain",
                          key="n_rotating_gains"))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim="once the robot has entered a rotational mode (by a collision) it will stay in "
              "it for the rest of the sampling time",
        preface=(f"nominal mass, {sz['n_chains']} robots x {sz['n_steps']} steps per gain "
                 "(the runs of sec4.3.mass_*)"),
        message=("Inconclusive: the robot hardly rotates at these gains; what would decide it: "
                 "longer runs or more robots. " if not decided else "")
        + "Rotational mode: both smoothed wheel rates beyond "
          f"{M.ROT_LEVEL} with opposite signs (as sec4.3.mass_residence).",
        values={"gains": g[sel].tolist(), "rotating_fraction": frac.mean(axis=1).tolist(),
                "censored_fraction": per_gain.tolist()})
