"""Speed of the noisy tanh map simulator against its practical ceiling and a naive loop.

The ceiling: every update x_{t+1} = tanh(c x_t) + sigma xi needs one normal number, so
the rate at which a numpy Generator (PCG64) fills an array with normals bounds the update
rate of a simulator that draws fresh noise per (gain, chain).  The simulator shares a
chain's noise across gains (common random numbers), so with many gains it can exceed it.

Run: ``.venv/bin/python benchmarks/bench_simulate.py [--quick]``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from predinfo_theory import simulate_map, stream_map


def _time(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def ceiling_run(n_values):
    """Draw n_values normals with one Generator, in blocks of 2^20 into one buffer."""
    g = np.random.default_rng(0)
    buf = np.empty(min(n_values, 1 << 20))

    def run():
        left = n_values
        while left > 0:
            m = min(left, buf.size)
            g.standard_normal(out=buf[:m])
            left -= m
    return run


def naive_run(n_steps):
    def run():
        g = np.random.default_rng(1)
        x, c, s = 0.1, 1.07, 0.06
        out = np.empty(n_steps)
        for t in range(n_steps):
            x = math.tanh(c * x) + s * g.standard_normal()
            out[t] = x
    return run


def sim_run(gains, n_chains, n_steps):
    c = np.asarray(gains)
    chunk_steps = max(64, (1 << 21) // (c.size * n_chains))  # 16 MB chunks, as map_statistics

    def run():
        for _ in stream_map(c, 0.06, n_steps, n_chains=n_chains, rng=2,
                            chunk_steps=chunk_steps):
            pass
    return run


def compare(run, n_updates, repeat):
    """Best times of ``run`` and of the ceiling for as many normals, measured alternately
    (the machine may be shared: interleaving makes the ratio robust to load changes)."""
    ceil = ceiling_run(n_updates)
    t_run = t_ceil = math.inf
    for _ in range(repeat):
        t_ceil = min(t_ceil, _time(ceil))
        t_run = min(t_run, _time(run))
    return n_updates / t_run, t_ceil / t_run


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes (a few seconds)")
    args = ap.parse_args(argv)
    n_steps, repeat = (2_000, 2) if args.quick else (20_000, 4)
    simulate_map(1.0, 0.06, 10, n_chains=8, rng=0)  # warm up
    rate, ratio = compare(naive_run(n_steps), n_steps, repeat)
    print(f"naive per-step Python loop (1 chain)     {rate:11.3e} updates/s  "
          f"({ratio:.3f} of ceiling)")
    naive = rate
    for gains, chains in [((1.07,), 1), ((1.07,), 64), ((1.07,), 1024), ((1.07,), 4096),
                          (tuple(np.linspace(0.5, 1.5, 16)), 64),
                          (tuple(np.linspace(0.5, 1.5, 41)), 1)]:
        steps = n_steps if len(gains) * chains > 1 else n_steps // 4
        rate, ratio = compare(sim_run(gains, chains, steps), len(gains) * chains * steps,
                              repeat)
        print(f"simulator {len(gains):3d} gain(s) x {chains:5d} chains    {rate:11.3e} "
              f"updates/s  ({ratio:.3f} of ceiling, {rate / naive:8.1f} x naive)")
    # steady state: the inner loop alone (private engine, output buffer reused)
    from predinfo_theory.simulate.engine import _map_engine

    for chains in (1024, 4096):
        eng = _map_engine(1.07, 0.06, 1, chains, None, 0, None, None, 3)[0]
        buf = np.empty((4096, chains))
        eng.fill(buf)
        rate, ratio = compare(lambda eng=eng, buf=buf: eng.fill(buf), buf.size, repeat + 2)
        print(f"steady-state fill, 1 gain x {chains:5d} chains  {rate:11.3e} updates/s  "
              f"({ratio:.3f} of ceiling)")
    print("ceiling = numpy Generator.standard_normal filling 2^20 blocks, timed alternately "
          "with each row (best of", repeat, "each); rows include stream set-up (SeedSequence "
          "spawning: ~50 us per chain) and chunk allocation")


if __name__ == "__main__":
    main()
