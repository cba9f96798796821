"""Exact 2-D transfer-operator MI of the coupled loop against simulating and binning it.

    python benchmarks/bench_coupled_loop.py [--quick]

One exact ``loop_mutual_information(C, 0.06)`` for a coupled controller (product-structure
operator, Krylov solver, refinement grid included) against a 10^6-step ``simulate_loop``
run with binned estimates of the same quantities: the 2-D ``I(X_{t+1}; X_t)`` (16 bins per
coordinate, 16^4 joint cells) and the per-wheel MI (30 bins, the paper's estimator).
Printed in one run: the times, their ratios and the accuracy of each (exact: its
refinement error; simulation: its distance to the exact value).  No timing is asserted.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from predinfo_theory import Binned, mutual_information, simulate_loop
from predinfo_theory.coupled_loop import (
    loop_mutual_information,
    loop_wheel_mutual_information,
)
from predinfo_theory.coupled_loop import solver as _solver

C = np.array([[1.0, 0.3], [-0.3, 1.0]])
SIGMA = 0.06


def timed(fn):
    """(wall seconds, CPU seconds of this process, result): on a shared machine the CPU
    time is the fairer measure of the work."""
    w0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - w0, time.process_time() - c0, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10^5 simulated steps")
    args = ap.parse_args(argv)
    steps = 100_000 if args.quick else 1_000_000

    _solver._solve.cache_clear()
    t_exact, c_exact, exact = timed(lambda: loop_mutual_information(C, SIGMA))
    # same grids (cached density)
    t_wheel, c_wheel, wheel = timed(lambda: loop_wheel_mutual_information(C, SIGMA, 1))
    t_sim, c_sim, x = timed(
        lambda: simulate_loop(C, SIGMA, steps + 1, burn_in=1000, rng=20080329)[:, 0, :])
    t_bin2, c_bin2, est2 = timed(lambda: mutual_information(x[1:], x[:-1], Binned(bins=16)))
    t_bin1, c_bin1, est1 = timed(
        lambda: mutual_information(x[1:, 0], x[:-1, 0], Binned(bins=30)))

    rows = [
        (f"exact 2-D MI, C={C.tolist()}, sigma={SIGMA} (n={exact.nodes}^2 refined)",
         t_exact, c_exact, f"{exact.value:.8f} bit, refinement error {exact.error:.1e}"),
        ("exact per-wheel MI (same grids)", t_wheel, c_wheel,
         f"{wheel.value:.8f} bit, refinement error {wheel.error:.1e}"),
        (f"simulate_loop {steps} steps", t_sim, c_sim, ""),
        ("binned 2-D MI (16 bins/coordinate)", t_bin2, c_bin2,
         f"{est2:.4f} bit, off by {est2 - exact.value:+.4f}"),
        ("binned per-wheel MI (30 bins)", t_bin1, c_bin1,
         f"{est1:.4f} bit, off by {est1 - wheel.value:+.4f}"),
    ]
    width = max(len(r[0]) for r in rows)
    print(f"{'':<{width}}  {'wall':>10}     {'CPU':>10}")
    for name, t, c, val in rows:
        print(f"{name:<{width}}  {t * 1e3:10.1f} ms  {c * 1e3:10.1f} ms  {val}")
    route, route_cpu = t_sim + t_bin2, c_sim + c_bin2
    print(f"ratio (simulation + binned 2-D estimate) / exact = {route / t_exact:.2f} wall, "
          f"{route_cpu / c_exact:.2f} CPU; "
          f"accuracy: exact {exact.error:.1e} bit vs simulation "
          f"{abs(est2 - exact.value):.2e} bit (2-D), {abs(est1 - wheel.value):.2e} (wheel)")


if __name__ == "__main__":
    main()
