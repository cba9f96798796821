"""Cost of the exact transfer-operator numerics against a simulation of the same quantity.

    python benchmarks/bench_transfer.py [--quick]

Rows (measured in this run, on this machine; no timing is asserted):

* ``exact_mutual_information(c, sigma)`` (Nystrom, error < 1e-10 bit) at the paper's noise
  and at smaller noise, against simulating the map for 600 000 steps (the paper's run
  length), whose 30-bin estimate is still off by ~1e-3 bit (plug-in bias alone).
* ``mixing_time`` in the spectral regime and in the log-space flux regime.
* ``binned_quantities`` (the infinite-run 30-bin limit) and ``mi_maximum``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from predinfo_theory import transfer as T
from predinfo_theory.transfer.operator import _solve_tanh
from predinfo_theory.transfer.spectral import _log_gap


def best_time(fn, repeats):
    best, out = math.inf, None
    for _ in range(repeats):
        _solve_tanh.cache_clear()
        _log_gap.cache_clear()
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def simulate(c, sigma, steps, seed=0):
    rng = np.random.default_rng(seed)
    noise = sigma * rng.standard_normal(steps)
    x = np.empty(steps)
    v = 0.0
    for t in range(steps):
        v = math.tanh(c * v) + noise[t]
        x[t] = v
    return x


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    rep = 1 if args.quick else 3
    rows = []
    for c, s in [(1.07, 0.06), (1.07, 0.02), (1.5, 0.005)]:
        t, v = best_time(lambda c=c, s=s: T.exact_mutual_information(c, s), rep)
        rows.append((f"exact MI c={c} sigma={s} (n={T.auto_nodes(c, s)})", t, f"{v:.10f} bit"))
    steps = 60_000 if args.quick else 600_000
    t0 = time.perf_counter()
    simulate(1.07, 0.06, steps)
    t_sim = time.perf_counter() - t0
    rows.append((f"simulate {steps} steps (python loop), c=1.07", t_sim, ""))
    for c, s in [(1.2, 0.06), (3.0, 0.02)]:
        t, v = best_time(lambda c=c, s=s: T.log_mixing_time(c, s), rep)
        rows.append((f"log mixing time c={c} sigma={s}", t, f"{v:.6f}"))
    t, v = best_time(lambda: T.binned_quantities(1.07, 0.06).mi, rep)
    rows.append(("binned_quantities c=1.07 sigma=0.06", t, f"{v:.6f} bit"))
    t, v = best_time(lambda: T.mi_maximum(0.06), 1)
    rows.append(("mi_maximum sigma=0.06", t, f"c*={v.c:.6f}"))
    width = max(len(r[0]) for r in rows)
    for name, t, val in rows:
        print(f"{name:<{width}}  {t * 1e3:9.1f} ms  {val}")
    print(f"exact MI at the paper's sigma is {t_sim / rows[0][1]:.0f}x faster than "
          f"simulating {steps} steps")


if __name__ == "__main__":
    main()
