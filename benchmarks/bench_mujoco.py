"""Speed of the MuJoCo robot (issue 23) against the compiled numpy arena, measured in one run.

    python benchmarks/bench_mujoco.py [--quick] [--steps N]

* mujoco: :func:`predinfo_theory.arena.mujoco.run_mujoco`, the paper's closed loop
  y = tanh(1.07 (x + 0.06 xi)) in the arena of Fig. 2 (robots started at (-5, 5) with
  random headings), 5 substeps of 2 ms per controller step, in both layouts: ``separate``
  (one one-robot model per robot, stepped in one Python loop) and ``shared`` (one model
  holding all robots, which do not collide, one ``mj_step`` call);
* numba: :func:`predinfo_theory.arena.run`, compiled, the same robots per call.

Reported: robot-steps per CPU second (best of repeats) and the ratio numba / MuJoCo at the
same robots per call, all in the same process and conditions.  Nothing is asserted.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time

import numpy as np

from predinfo_theory.arena import run
from predinfo_theory.arena.mujoco import run_mujoco

SIZES = (1, 5, 25)


def rate(fn, n, steps, repeats, **kw):
    """Best robot-steps per CPU second and the mean contact fraction."""
    best, contact = math.inf, math.nan
    for k in range(repeats):
        t0 = time.process_time()
        r = fn(1.07, 0.06, steps, n_chains=n, rng=k, record_sensors=False,
               record_poses=False, progress=False, **kw)
        best = min(best, time.process_time() - t0)
        contact = float(np.mean(r.contact_fraction()))
    return n * steps / best, contact


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps and sizes")
    ap.add_argument("--steps", type=int, default=None, help="controller steps per call")
    a = ap.parse_args(argv)
    sizes = SIZES[:2] if a.quick else SIZES
    steps = a.steps or (300 if a.quick else 2000)
    repeats = 1 if a.quick else 2
    import mujoco

    print(f"# mujoco {mujoco.__version__}, python {platform.python_version()}, "
          f"load average {os.getloadavg()[0]:.2f}, {steps} steps per call")
    run(1.07, 0.06, 10, n_chains=max(sizes), rng=0, progress=False)  # compile / load first
    print(f"{'robots':>6} {'numba r-st/s':>13} {'mj separate':>12} {'mj shared':>10} "
          f"{'ratio sep':>10} {'ratio shr':>10} {'contact np/mj':>14}")
    for n in sizes:
        fast, c_np = rate(run, n, max(steps, 20_000), repeats)
        sep, c_mj = rate(run_mujoco, n, steps, repeats, layout="separate")
        shr, _ = rate(run_mujoco, n, steps, repeats, layout="shared")
        print(f"{n:>6} {fast:>13.3g} {sep:>12.3g} {shr:>10.3g} {fast / sep:>10.0f} "
              f"{fast / shr:>10.0f} {c_np:>6.3f}/{c_mj:.3f}")


if __name__ == "__main__":
    main()
