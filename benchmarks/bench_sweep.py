"""Speed-up of ``predinfo_theory.sweep`` on 2 local processes against the serial run.

CPU-bound tasks (:func:`predinfo_theory.sweeps.demo_task`: a pure-Python AR(1) loop) are
swept serially and on 2 processes; the ratio serial / parallel is reported for the
default local pool "cold" (``executor=2`` as the first sweep of the process: loky starts
its workers inside the timing) and "warm" (the next sweep, which reuses them), and for a
standard-library spawn ``ProcessPoolExecutor`` created per sweep (the previous default).
The start-up cost alone is the time of a sweep of two tiny tasks.  The ideal ratio is 2;
results are checked bit for bit against the serial run.  The machine is shared: expect
noise.

:func:`paper_sweep` times the Fig. 3 arena sweep of ``predinfo check`` at ``scale`` times
the paper's size (``scale`` x 5 robots per gain, the paper's 20 gains and 600 000 steps:
``scale=10`` is the 10 x paper-size sweep of issue 18) on any executor that
:func:`predinfo_theory.sweeps.spec.executor_from_spec` names, e.g. a Dask cluster.

Usage::

    python benchmarks/bench_sweep.py [--quick]
    python benchmarks/bench_sweep.py --paper-sweep 10 --executor dask://HOST:PORT
    python benchmarks/bench_sweep.py --paper-sweep 1 --steps 2000 --executor dask  # smoke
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


def paper_sweep(scale: int = 10, *, executor: str = "local", n_steps: int | None = None,
                progress: bool = True) -> dict:
    """Run the Fig. 3 arena sweep at ``scale`` x the paper's robots on ``executor``.

    Parameters
    ----------
    scale : int, default 10
        Robots per gain = ``scale`` x 5 (the paper's 5), as ``scale`` replicate tasks per
        block of gains (4 blocks, as ``predinfo check``): ``4 * scale`` tasks.
    executor : str, default "local"
        An executor spec (:data:`predinfo_theory.sweeps.spec.EXECUTOR_SPECS`), e.g.
        ``"dask://HOST:PORT"``.
    n_steps : int, optional
        Steps per run (default the paper's 600 000; smaller for a smoke run).
    progress : bool, default True
        Show the sweep's progress bar.

    Returns
    -------
    dict
        ``seconds`` (wall), ``robot_steps`` and ``robot_steps_per_s``, ``tasks``.
    """
    from paper_checks.checks import _arena_sweep as S
    from predinfo_theory.sweeps.spec import executor_from_spec

    if isinstance(scale, bool) or not isinstance(scale, int) or scale < 1:
        raise ValueError(f"scale must be a positive integer, got {scale!r}")
    sz = S.PAPER
    n_steps = sz["n_steps"] if n_steps is None else int(n_steps)
    gains = np.asarray(sz["gains"], float)
    blocks = [tuple(gains[b::S.N_BLOCKS_PAPER].tolist()) for b in range(S.N_BLOCKS_PAPER)]
    grid = {"gains": blocks, "n_steps": [n_steps], "n_chains": [sz["n_chains"]],
            "sigma": [S.SIGMA], "decimate": [max(1, n_steps // S.TRACK_POINTS)],
            "seed": list(range(scale))}
    with executor_from_spec(executor) as ex:
        seconds, res = _time(lambda: sweep(S.gain_block_task, grid, executor=ex, rng=1,
                                           progress=progress))
    if res.errors:
        raise RuntimeError(next(iter(res.errors.values())))
    robot_steps = len(gains) * sz["n_chains"] * scale * n_steps
    out = {"seconds": seconds, "robot_steps": robot_steps,
           "robot_steps_per_s": robot_steps / seconds, "tasks": res.values.size}
    print(f"Fig. 3 arena sweep x{scale} ({len(gains)} gains x {sz['n_chains'] * scale} robots "
          f"x {n_steps} steps, {out['tasks']} tasks) on {executor}: {seconds:.1f} s, "
          f"{out['robot_steps_per_s']:.3g} robot-steps/s")
    return out


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes (a few seconds)")
    ap.add_argument("--paper-sweep", type=int, default=None, metavar="SCALE",
                    help="instead: the Fig. 3 arena sweep at SCALE x the paper's robots")
    ap.add_argument("--executor", default="local", help="executor spec for --paper-sweep")
    ap.add_argument("--steps", type=int, default=None, help="steps per run (--paper-sweep)")
    args = ap.parse_args(argv)
    if args.paper_sweep is not None:
        return paper_sweep(args.paper_sweep, executor=args.executor, n_steps=args.steps)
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
