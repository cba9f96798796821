"""Speed-up of ``predinfo_theory.sweep`` on 2 local processes against the serial run.

CPU-bound tasks (:func:`predinfo_theory.sweeps.demo_task`: a pure-Python AR(1) loop) are
swept serially and on 2 processes; the ratio serial / parallel is reported for the
default local pool "cold" (``executor=2`` as the first sweep of the process: loky starts
its workers inside the timing) and "warm" (the next sweep, which reuses them), and for a
standard-library spawn ``ProcessPoolExecutor`` created per sweep (the previous default).
The start-up cost alone is the time of a sweep of two tiny tasks.  The ideal ratio is 2;
results are checked bit for bit against the serial run.  The machine is shared: expect
noise.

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

    tiny = {"c": [0.1, 0.2], "sigma": [1.0], "n_steps": [10]}
    t_start_cold, _ = _time(lambda: sweep(demo_task, tiny, executor=2, **kw))
    t_start_warm, _ = _time(lambda: sweep(demo_task, tiny, executor=2, **kw))
    ctx = multiprocessing.get_context("spawn")

    def spawn_pool(g):
        with cf.ProcessPoolExecutor(2, mp_context=ctx) as pool:
            return sweep(demo_task, g, executor=pool, **kw)

    t_start_std, _ = _time(lambda: spawn_pool(tiny))
    t_serial, ref = _time(lambda: sweep(demo_task, grid, executor="serial", **kw))
    t_warm, warm = _time(lambda: sweep(demo_task, grid, executor=2, **kw))
    t_std, std = _time(lambda: spawn_pool(grid))
    for other in (warm, std):
        np.testing.assert_array_equal(other.to_array(), ref.to_array())

    per_task = t_serial / n_tasks
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"machine: {os.cpu_count()} cores, load average {load} (other jobs skew this)")
    print(f"sweep of {n_tasks} CPU-bound tasks ({per_task * 1e3:.0f} ms each, "
          f"{n_steps} AR(1) steps), results bit-identical:")
    print(f"  serial                 {t_serial:6.2f} s")
    print(f"  2 processes, loky warm {t_warm:6.2f} s   speed-up {t_serial / t_warm:4.2f}x "
          "(ideal 2.00x)")
    print(f"  2 processes, std spawn {t_std:6.2f} s   speed-up {t_serial / t_std:4.2f}x "
          "(pool started per sweep)")
    print(f"pool start (a sweep of 2 tiny tasks): loky cold {t_start_cold:.3f} s, loky warm "
          f"{t_start_warm:.3f} s, std spawn pool {t_start_std:.3f} s")
    return {"serial_s": t_serial, "warm_s": t_warm, "std_s": t_std,
            "start_cold_s": t_start_cold, "start_warm_s": t_start_warm,
            "start_std_s": t_start_std, "speedup_warm": t_serial / t_warm,
            "speedup_std": t_serial / t_std}

if __name__ == "__main__":
    main()
