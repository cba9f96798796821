"""Speed-up of ``predinfo_theory.sweep`` on 2 local processes against the serial run.

CPU-bound tasks (:func:`predinfo_theory.sweeps.demo_task`: a pure-Python AR(1) loop) are
swept serially and on a 2-process pool; the ratio serial / parallel is reported twice:
"cold" (``executor=2``, the pool and its spawned workers created inside the timing) and
"warm" (a pool started and warmed up beforehand).  The ideal ratio is 2; results are
checked bit for bit against the serial run.  The machine is shared: expect noise.

Usage::

    python benchmarks/bench_sweep.py [--quick]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import multiprocessing
import os
import time

import numpy as np

from predinfo_theory.sweeps import demo_task, sweep


def _time(fn) -> tuple[float, object]:
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes (a few seconds)")
    args = ap.parse_args(argv)
    n_tasks, n_steps = (8, 150_000) if args.quick else (16, 600_000)
    grid = {"c": np.linspace(0.1, 0.9, n_tasks).tolist(), "sigma": [1.0],
            "n_steps": [n_steps]}
    kw = {"rng": 1, "progress": False}

    t_serial, ref = _time(lambda: sweep(demo_task, grid, executor="serial", **kw))
    t_cold, cold = _time(lambda: sweep(demo_task, grid, executor=2, **kw))
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(2, mp_context=ctx) as pool:
        sweep(demo_task, {"c": [0.1, 0.2], "sigma": [1.0], "n_steps": [10]}, executor=pool,
              **kw)  # start and warm both workers
        t_warm, warm = _time(lambda: sweep(demo_task, grid, executor=pool, **kw))
    for other in (cold, warm):
        np.testing.assert_array_equal(other.to_array(), ref.to_array())

    per_task = t_serial / n_tasks
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"machine: {os.cpu_count()} cores, load average {load} (other jobs skew this)")
    print(f"sweep of {n_tasks} CPU-bound tasks ({per_task * 1e3:.0f} ms each, "
          f"{n_steps} AR(1) steps), results bit-identical:")
    print(f"  serial            {t_serial:6.2f} s")
    print(f"  2 processes cold  {t_cold:6.2f} s   speed-up {t_serial / t_cold:4.2f}x "
          "(includes spawning the pool)")
    print(f"  2 processes warm  {t_warm:6.2f} s   speed-up {t_serial / t_warm:4.2f}x "
          "(ideal 2.00x)")
    return {"serial_s": t_serial, "cold_s": t_cold, "warm_s": t_warm,
            "speedup_cold": t_serial / t_cold, "speedup_warm": t_serial / t_warm}


if __name__ == "__main__":
    main()
