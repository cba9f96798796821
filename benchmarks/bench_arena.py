"""Speed of the compiled arena against the same robots in pymunk, measured in one run.

    python benchmarks/bench_arena.py [--quick] [--sweep] [--no-compile]

* ours: :func:`predinfo_theory.arena.run`, the paper's closed loop
  y = tanh(1.07 (x + 0.06 xi)) in the arena of Fig. 2 (robots started at (-5, 5) with
  random headings, ``start="fixed"``, as in the pymunk scene), compiled (issue 18): one
  call per size, 1, 5, 25, 100 and 1024 robots per call, the streamed measures on, the
  recorded series off;
* pymunk: :class:`predinfo_theory.arena.twin.PymunkTwin`, the same shapes, masses and
  wheel model, one pymunk space per robot, the same closed loop driven from Python
  (:meth:`World.step`-style sense / step), after a warm-up so that contacts occur as in a
  long run;
* mujoco: :func:`predinfo_theory.arena.mujoco.run_mujoco` (the ``[mujoco]`` extra, issue
  23), the robot as a 3-D MuJoCo model, all robots in one model (up to 25 robots;
  ``benchmarks/bench_mujoco.py`` compares its two layouts).

Reported: robot-steps per CPU second (best of repeats) and the ratio; goals (issue 18):
>= 1 M robot-steps/s per core from 5 robots up and >= 10x pymunk at 5 robots.  Also:
``learn_arena``'s steps/s for one robot, the compile times of the kernels (cold: a fresh
process with an empty ``NUMBA_CACHE_DIR``; warm: a second fresh process loading that
cache; ``--no-compile`` skips this) and, with ``--sweep``, the wall and CPU time of one
paper-size Fig. 3 sweep (``paper_checks/checks/_arena_sweep.py`` FULL: 20 gains x 5 robots x
600 000 steps, its 4 gain blocks run one after the other by ``gain_block_task`` in this
process, i.e. on one core).  Nothing is asserted.  The header shows the load average
(the machine may be shared; both engines run in the same process and conditions, so the
ratio is steadier than the rates).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np

from predinfo_theory import learn_arena
from predinfo_theory.arena import Arena, run

SIZES = (1, 5, 25, 100, 1024)


def ours(n, steps, repeats):
    """Best robot-steps per CPU second of ``arena.run`` with ``n`` robots per call."""
    run(1.07, 0.06, 10, n_chains=n, rng=0, progress=False)  # compiled (or loaded) first
    best, contact = math.inf, math.nan
    for k in range(repeats):
        t0 = time.process_time()
        r = run(1.07, 0.06, steps, n_chains=n, rng=k, record_sensors=False,
                record_poses=False, progress=False, start="fixed")  # as the pymunk scene
        best = min(best, time.process_time() - t0)
        contact = float(np.mean(r.contact_fraction()))
    return n * steps / best, contact


def pymunk_rate(n, warm, steps, repeats):
    """Best robot-steps per CPU second of the pymunk twin (NaN without pymunk)."""
    try:
        from predinfo_theory.arena.twin import PymunkTwin
    except ImportError:  # pragma: no cover - pymunk is a test-only dependency
        return math.nan
    rng = np.random.default_rng(1)
    head = np.random.default_rng(0).uniform(-np.pi, np.pi, n)
    twin = PymunkTwin(Arena.paper(), n, start=np.column_stack([np.full(n, -5.0),
                                                               np.full(n, 5.0), head]))

    def loop(k):
        noise = rng.standard_normal((k, n, 2))
        for t in range(k):
            twin.step(np.tanh(1.07 * (twin.sense() + 0.06 * noise[t])))

    loop(warm)
    best = math.inf
    for _ in range(repeats):
        t0 = time.process_time()
        loop(steps)
        best = min(best, time.process_time() - t0)
    return n * steps / best


def learn_rate(steps):
    learn_arena(1.0, 0.06, 10, eps=1e-4, rng=0, entropy_steps=0, progress=False)
    t0 = time.process_time()
    learn_arena(1.0, 0.06, steps, eps=1e-4, rng=1, entropy_steps=0, progress=False)
    return steps / (time.process_time() - t0)


_FIRST_CALL = ("import time; t0 = time.perf_counter(); "
               "from predinfo_theory.arena import run; from predinfo_theory import learn_arena; "
               "run(1.07, 0.06, 10, progress=False); "
               "learn_arena(1.0, 0.06, 10, eps=1e-3, entropy_steps=0, progress=False); "
               "print(time.perf_counter() - t0)")


def compile_times():
    """(wall of the first calls, CPU of the whole process) in seconds of the first run +
    learn_arena call in a fresh process: with an empty cache directory (cold: compile and
    write the cache), then again (warm: load it)."""
    import resource

    out = []
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for _ in range(2):
            r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            res = subprocess.run([sys.executable, "-c", _FIRST_CALL], env=env, check=True,
                                 capture_output=True, text=True)
            r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)
            out.append((float(res.stdout.split()[-1]), cpu))
    return out


def fig3_sweep():
    """Wall and CPU seconds of the paper-size Fig. 3 sweep, its blocks in series."""
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), os.pardir))
    from paper_checks.checks._arena_sweep import (
        FULL,
        N_BLOCKS_FULL,
        SIGMA,
        TRACK_POINTS,
        gain_block_task,
    )

    gains = np.asarray(FULL["gains"], float)
    n_steps, n_chains = FULL["n_steps"], FULL["n_chains"]
    decimate = max(1, n_steps // TRACK_POINTS)
    seeds = np.random.SeedSequence(0).spawn(N_BLOCKS_FULL)
    w0, c0 = time.perf_counter(), time.process_time()
    for b in range(N_BLOCKS_FULL):
        gain_block_task(tuple(gains[b::N_BLOCKS_FULL].tolist()), n_steps, n_chains, SIGMA,
                        decimate, rng=seeds[b])
    return (time.perf_counter() - w0, time.process_time() - c0,
            len(gains) * n_chains * n_steps)


def mujoco_rate(n, steps, repeats):
    """Best robot-steps per CPU second of the MuJoCo robot (issue 23: one model holding
    all robots, 5 substeps per controller step; NaN without the ``[mujoco]`` extra or
    above 25 robots, where a benchmark run would take minutes)."""
    try:
        from predinfo_theory.arena.mujoco import run_mujoco
    except ImportError:  # pragma: no cover - the extra is optional
        return math.nan
    if n > 25:
        return math.nan
    best = math.inf
    for k in range(repeats):
        t0 = time.process_time()
        run_mujoco(1.07, 0.06, steps, n_chains=n, rng=k, layout="shared",
                   record_sensors=False, record_poses=False, progress=False)
        best = min(best, time.process_time() - t0)
    return n * steps / best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps (CI smoke run)")
    ap.add_argument("--sweep", action="store_true", help="time the paper-size Fig. 3 sweep")
    ap.add_argument("--no-compile", action="store_true", help="skip the compile timings")
    args = ap.parse_args(argv)
    load = ", load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg()) \
        if hasattr(os, "getloadavg") else ""
    print(f"# arena benchmark ({platform.processor() or platform.machine()}, "
          f"numpy {np.__version__}, {os.cpu_count()} cores{load})")
    if not args.no_compile:
        (cold, cold_cpu), (warm, warm_cpu) = compile_times()
        print(f"first run + learn_arena call in a fresh process: cold cache {cold:.1f} s "
              f"wall ({cold_cpu:.1f} s CPU for the whole process, imports included: "
              f"compiles), warm cache {warm:.1f} s wall ({warm_cpu:.1f} s CPU)")
    q = 4 if args.quick else 1
    print(f"{'robots':>7} {'ours [r-steps/s]':>17} {'pymunk [r-steps/s]':>19} "
          f"{'ratio':>7} {'contact':>8} {'mujoco [r-steps/s]':>19} {'ratio':>7}")
    for n in SIZES:
        steps = max(200, 400_000 // n // q)
        psteps = max(4, {1: 4000, 5: 1000, 25: 200, 100: 50, 1024: 8}[n] // q)
        r_ours, contact = ours(n, steps, 2 if args.quick else 3)
        r_pm = pymunk_rate(n, 50 if args.quick else 300, psteps, 1 if args.quick else 2)
        r_mj = mujoco_rate(n, max(20, 300 // q), 1 if args.quick else 2)
        print(f"{n:>7} {r_ours:>17,.0f} {r_pm:>19,.0f} {r_ours / r_pm:>7.1f} {contact:>8.2f} "
              f"{r_mj:>19,.0f} {r_ours / r_mj:>7.0f}")
    print(f"learn_arena, 1 robot: {learn_rate(200_000 // q):,.0f} steps/s")
    print("\ngoals: >= 1,000,000 robot-steps/s from 5 robots up, ratio >= 10 at 5 robots; "
          "'contact' is our robots' contact fraction")
    if args.sweep:
        wall, cpu, rs = fig3_sweep()
        print(f"paper-size Fig. 3 sweep (20 gains x 5 robots x 600 000 steps, 4 blocks in "
              f"series on one core): {wall:.0f} s wall, {cpu:.0f} s CPU, "
              f"{rs / cpu:,.0f} robot-steps/s")


if __name__ == "__main__":
    main()
