"""Speed of the vectorised arena against the same robots in pymunk, measured in one run.

    python benchmarks/bench_arena.py [--quick]

Both engines run the paper's closed loop (y = tanh(1.07 (x + 0.06 xi)), the arena of
Fig. 2, robots started at (-5, 5) with random headings, warmed up so that contacts occur
as in a long run) for 1, 64 and 1024 robots:

* ours: :class:`predinfo_theory.arena.World`, every robot in one set of numpy arrays;
* pymunk: :class:`predinfo_theory.arena.twin.PymunkTwin`, the same shapes, masses and
  wheel model, one pymunk space per robot (robots do not interact; a shared space would
  pay Chipmunk's broad phase for overlapping robots), the wheel impulses per robot in
  Python, ``space.step`` per robot.

Reported: robot-steps per second (CPU time, best of repeats) and the ratio; the goal is
>= 20x pymunk per robot-step at 1024 robots.  Nothing is asserted.  The header shows the
load average (the machine may be shared; both engines run in the same process and
conditions, so the ratio is steadier than the rates).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time

import numpy as np

from predinfo_theory.arena import Arena, World


def _loop(engine, n, steps, rng):
    noise = rng.standard_normal((steps, n, 2))
    for t in range(steps):
        engine.step(np.tanh(1.07 * (engine.sense() + 0.06 * noise[t])))


def rate(make, n, warm, steps, repeats):
    """Best robot-steps per CPU second over ``repeats`` timed blocks after a warm-up."""
    rng = np.random.default_rng(1)
    engine = make(n)
    _loop(engine, n, warm, rng)
    best = math.inf
    for _ in range(repeats):
        t0 = time.process_time()
        _loop(engine, n, steps, rng)
        best = min(best, time.process_time() - t0)
    return n * steps / best, engine


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps (CI smoke run)")
    args = ap.parse_args(argv)
    arena = Arena.paper()
    rng = np.random.default_rng(0)
    headings = rng.uniform(-np.pi, np.pi, 1024)

    def ours(n):
        return World(arena, n, heading=headings[:n])

    def theirs(n):
        from predinfo_theory.arena.twin import PymunkTwin

        start = np.column_stack([np.full(n, -5.0), np.full(n, 5.0), headings[:n]])
        return PymunkTwin(arena, n, start=start)

    load = ", load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg()) \
        if hasattr(os, "getloadavg") else ""
    print(f"# arena benchmark ({platform.processor() or platform.machine()}, "
          f"numpy {np.__version__}{load})")
    print(f"{'robots':>7} {'ours [r-steps/s]':>17} {'pymunk [r-steps/s]':>19} "
          f"{'ratio':>7} {'contact':>8}")
    sizes = (1, 64, 1024)
    for n in sizes:
        steps = {1: 2000, 64: 400, 1024: 100}[n] // (4 if args.quick else 1)
        psteps = {1: 2000, 64: 100, 1024: 10}[n] // (4 if args.quick else 1) or 2
        warm = 50 if args.quick else 300
        r_ours, w = rate(ours, n, warm, steps, 2 if args.quick else 3)
        contact = float(np.mean(w.in_contact))
        try:
            r_pm, _ = rate(theirs, n, warm, psteps, 1 if args.quick else 2)
        except ImportError:  # pragma: no cover - pymunk is a test-only dependency
            r_pm = math.nan
        print(f"{n:>7} {r_ours:>17,.0f} {r_pm:>19,.0f} {r_ours / r_pm:>7.1f} {contact:>8.2f}")
    print("\ngoal: ratio >= 20 at 1024 robots (per robot-step); 'contact' is the fraction of "
          "our robots touching an obstacle at the end")


if __name__ == "__main__":
    main()
