"""Collisions in the arena: exploration with contact (Fig. 2 / Sec. 1) and controlled bouncing.

Two claims of the paper about collisions, judged on one run of robots at a few gains with
the sensor series and the contact flags recorded (every ``DECIMATE`` steps):

* Fig. 2's caption and Sec. 1: near c = 1.07 the robot covers the largest distances while
  keeping maximum contact with the walls and obstacles (``fig2.explores``: distance and
  collisions per unit time, a collision = the onset of a contact);
* Sec. 4.3: collisions lead to an immediate switching of the modes, "controlled bouncing"
  (``sec4.3.bouncing``: P(mode switch within ``K`` records | collision) against the same
  probability at every record).

May import: numpy, :mod:`predinfo_theory`, :mod:`paper_checks`,
:mod:`paper_checks.checks._common` and :mod:`paper_checks.checks._arena_sweep`.
"""

from __future__ import annotations

import functools

import numpy as np

from paper_checks import Status, check
from paper_checks.checks import _arena_sweep as S
from paper_checks.checks._common import argmax_refined
from paper_checks.records import Record, measured, tolerance_text

GAINS = (0.9, 1.0, 1.05, 1.075, 1.1, 1.15, 1.2)
QUICK = dict(n_steps=12_000, n_chains=2)
PAPER = dict(n_steps=S.PAPER["n_steps"], n_chains=3)
DECIMATE = 5  # records every 0.05 s
SMOOTH = 5  # moving average over 5 records (0.25 s), as the mode analysis of arena_mass
LEVEL = 0.2  # |smoothed wheel rate| above this: the wheel is on a branch
K = 20  # "immediate": within 20 records (1 s)
NEAR = 0.05  # in c: "near 1.07" (the vicinity bound of sec5.vicinity)
RATIO = 2.0  # bouncing: switching after a collision at least twice as likely as anywhere
MIN_COLLISIONS = 10  # per robot: a gain with fewer collisions cannot judge the bouncing


def _modes(sensors):
    """Mode per record ``(n, G, R)``: +1 straight (both wheels on the same branch), -1
    rotating (opposite branches), 0 undecided (a wheel near 0), after smoothing."""
    k = np.ones(SMOOTH) / SMOOTH
    m = np.apply_along_axis(lambda v: np.convolve(v, k, mode="same"), 0, sensors)
    on = (np.abs(m[..., 0]) > LEVEL) & (np.abs(m[..., 1]) > LEVEL)
    return np.where(on, np.sign(m[..., 0] * m[..., 1]), 0).astype(np.int8)


def _events(ctx) -> tuple[dict, dict]:
    sz = PAPER if ctx.paper_size else QUICK
    seed = ctx.stream_seed("arena.events")

    def compute():
        from predinfo_theory.arena import run

        r = run(np.asarray(GAINS), S.SIGMA, sz["n_steps"], n_chains=sz["n_chains"],
                rng=seed, decimate=DECIMATE, progress=False)
        contact = r.contact  # (n, G, R) bool
        onset = contact[1:] & ~contact[:-1]
        modes = _modes(r.sensors)
        # a switch: the decided mode changes (undecided records carry the last mode)
        n, G, R = modes.shape
        last = modes.copy()
        for t in range(1, n):
            last[t] = np.where(modes[t] == 0, last[t - 1], modes[t])
        switch = np.zeros_like(contact)
        switch[1:] = (last[1:] != last[:-1]) & (last[:-1] != 0) & (last[1:] != 0)
        # switch within K records after t: a running window over the future
        cs = np.concatenate([np.zeros((1, G, R)), np.cumsum(switch, axis=0)])
        ahead = (cs[np.minimum(np.arange(n) + K + 1, n)] - cs[np.arange(n) + 1]) > 0
        after = np.array([[ahead[1:][onset[:, g, j], g, j].mean() if onset[:, g, j].any()
                           else np.nan for j in range(R)] for g in range(G)])
        base = ahead.mean(axis=0)
        seconds = sz["n_steps"] * r.dt
        return dict(collisions=onset.sum(axis=0) / seconds, distance=r.distance() / seconds,
                    contact=r.contact_fraction(), p_after=after, p_any=base,
                    n_onsets=onset.sum(axis=0))

    d = ctx.cached("arena.events", compute, gains=list(GAINS), seed=seed, k=K, **sz)
    return d, sz


def _size(sz):
    return f"{len(GAINS)} gains x {sz['n_chains']} robots x {sz['n_steps']} steps"


@check("fig2.explores", paper_ref="Fig. 2 caption, Sec. 1", kind="claim",
       title="near c = 1.07 the largest distances with maximum contact")
def fig2_explores(ctx):
    d, sz = _events(ctx)
    g = np.asarray(GAINS)
    c0 = S.C_PAPER
    dist, coll = d["distance"].mean(axis=1), d["collisions"].mean(axis=1)
    c_dist = argmax_refined(g, dist)
    c_coll = argmax_refined(g, coll)
    near = f"both argmaxes (parabola-refined) within {NEAR} of {c0}"
    records = [Record("distance per time peaks at c", c_dist, "in", (c0 - NEAR, c0 + NEAR),
                      fmt=".3f", basis=near, key="c_distance"),
               Record("collisions per time peak at c", c_coll, "in", (c0 - NEAR, c0 + NEAR),
                      fmt=".3f", basis=near, key="c_collisions")]
    for c, v, k, f in zip(g, dist, coll, d["contact"].mean(axis=1), strict=True):
        R = functools.partial(Record, group=f"c={c:g}")
        records += [R("distance", float(v), unit=" m/s", fmt=".2f", key=f"distance_per_s_c{c:g}"),
                    R("collisions", float(k), unit="/s", fmt=".3f",
                      key=f"collisions_per_s_c{c:g}"),
                    R("time in contact", float(f), fmt=".0%", key=f"contact_fraction_c{c:g}")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim=f"at c ~ {c0} the robot covers the largest distances while keeping maximum "
              "contact with the walls and obstacles",
        preface=f"{_size(sz)}, means over robots",
        tolerance=tolerance_text(records) + "; contact = collisions (contact onsets) per "
                                            "second, since the contact fraction peaks in "
                                            "deadlock",
        values={"gains": list(GAINS), "distance_per_s": dist.tolist(),
                "collisions_per_s": coll.tolist()})


@check("sec4.3.bouncing", kind="claim",
       title="collisions lead to an immediate switching of the modes")
def sec43_bouncing(ctx):
    d, sz = _events(ctx)
    g = np.asarray(GAINS)
    after, base = d["p_after"], d["p_any"]  # (G, R)
    n_coll = d["n_onsets"].mean(axis=1)
    sel = (g >= 1.0 - 1e-9) & (n_coll >= MIN_COLLISIONS)  # two modes exist above the BP
    a = np.nanmean(after[sel], axis=1)
    b = base[sel].mean(axis=1)
    ratio = a / np.where(b > 0, b, np.nan)
    decided = int(sel.sum()) >= 2
    window = f"{K * DECIMATE * 0.01:g} s"
    bounce = (f"at every gain c >= 1 with >= {MIN_COLLISIONS} collisions per robot, "
              f"P(mode switch within {K} records | contact onset) / P(mode switch within {K} "
              "records) at any record")
    records, judged = [], iter(zip(a, b, ratio, strict=True))
    for c, n, s in zip(g, n_coll, sel, strict=True):
        if c < 1.0 - 1e-9:
            continue
        R = functools.partial(Record, group=f"c={c:g}", fmt=".2f")
        records.append(R("collisions per robot", float(n), fmt=".0f",
                         key=f"collisions_per_robot_c{c:g}"))
        if s:
            x, y, r = next(judged)
            # a NaN ratio (no switch at all) never holds, as 0 would not
            records += [R(f"P(switch within {window} | collision)", float(x),
                          key=f"p_after_c{c:g}"),
                        R(f"P(switch within {window}) at any time", float(y),
                          key=f"p_any_c{c:g}"),
                        R("ratio", float(r), ">=", RATIO, fmt=".1f", basis=bounce,
                          key=f"ratio_c{c:g}")]
    records.append(Record(f"gains c >= 1 with >= {MIN_COLLISIONS} collisions per robot",
                          int(sel.sum()), ">=", 2, key="n_judged_gains",
                          basis="at least two such gains, else inconclusive"))
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED, decided=decided,
        claim="collisions lead to an immediate switching of the modes ('controlled "
              "bouncing')",
        preface=f"{_size(sz)}, gains c >= 1",
        tolerance=tolerance_text(records) + f"; mode from the wheel rates smoothed over "
                                            f"{SMOOTH * DECIMATE} steps, beyond {LEVEL}",
        message=("Inconclusive: fewer than two gains c >= 1 with at least "
                 f"{MIN_COLLISIONS} collisions per robot; what would decide it: longer runs. "
                 if not decided else ""),
        values={"gains": g[sel].tolist(), "p_after": a.tolist(), "p_any": b.tolist(),
                "ratio": ratio.tolist()})
