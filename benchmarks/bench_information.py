"""Speed of the information estimators against peers and limits, measured in one run.

    python benchmarks/bench_information.py [--quick]

Rows (ratios are measured in this run, on this machine):

* binned MI (30 bins over the data range, 1-D x and y): ``Binned().estimate`` against
  ``np.histogram2d`` + plug-in and against a *bincount floor* (the fewest numpy passes that
  compute the same histogram: min/max, scale, truncate, one bincount; no validation).
  Goal: within 1.5x of the floor.
* streaming: ``StreamingBinnedMI.update`` on 8 series at once against one
  ``np.histogram2d`` per series.
* KSG (k = 4): ``KSG().estimate`` against ``sklearn.feature_selection.mutual_info_regression``
  (n_neighbors=4, same data; sklearn rescales and jitters, so its value differs slightly,
  both are printed in bits).  Goal: >= 1.5x faster than sklearn at 1e5 and 1e6.

Timings are the best of a few repeats (one for the slowest rows); no timing is asserted.
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np

from predinfo_theory.information import KSG, Binned, StreamingBinnedMI, mi_from_counts


def best_time(fn, repeats):
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def correlated(n, seed=0, rho=0.6):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    return x, rho * x + math.sqrt(1 - rho * rho) * rng.standard_normal(n)


def floor_binned(x, y, b=30):
    lx, ly = x.min(), y.min()
    ix = np.minimum(((x - lx) * (b / (x.max() - lx))).astype(np.intp), b - 1)
    iy = np.minimum(((y - ly) * (b / (y.max() - ly))).astype(np.intp), b - 1)
    return mi_from_counts(np.bincount(ix * b + iy, minlength=b * b).reshape(b, b))


def histogram2d_binned(x, y, b=30):
    return mi_from_counts(np.histogram2d(x, y, bins=b)[0])


def race(sizes, data, contenders, repeats):
    """Time the contenders on the same inputs, size by size.

    For each ``n`` in ``sizes``: the inputs ``data(n)`` (a tuple of arguments), then for
    each function of ``contenders``, in order, ``best_time`` of ``fn(*data(n))`` over
    ``repeats(n)`` runs.  Yields ``n, [(seconds, value), ...]``.
    """
    for n in sizes:
        args = data(n)
        yield n, [best_time(lambda fn=fn, args=args: fn(*args), repeats(n))
                  for fn in contenders]


def bench_binned(sizes):
    print("\n## binned MI, 30 bins over the data range (seconds, best of repeats)")
    print(f"{'N':>9} {'ours':>9} {'floor':>9} {'hist2d':>9} {'ours/floor':>11} "
          f"{'hist2d/ours':>12} {'MI bits':>9} {'max |diff|':>11}")
    contenders = (Binned(bins=30).estimate, floor_binned, histogram2d_binned)
    for n, [(t_ours, v_ours), (t_floor, v_floor), (t_hist, v_hist)] in race(
            sizes, correlated, contenders, lambda n: 7 if n <= 100_000 else 3):
        diff = max(abs(v_ours - v_floor), abs(v_ours - v_hist))
        print(f"{n:>9.0e} {t_ours:>9.2e} {t_floor:>9.2e} {t_hist:>9.2e} "
              f"{t_ours / t_floor:>11.2f} {t_hist / t_ours:>12.1f} {v_ours:>9.4f} {diff:>11.1e}")


def bench_streaming(sizes, n_series=8):
    print(f"\n## streaming one-step MI, {n_series} series, 30 bins on [-1, 1] (seconds)")
    print(f"{'N':>9} {'stream':>9} {'hist2d loop':>12} {'loop/stream':>12} {'max |diff|':>11}")

    def walks(n):
        rng = np.random.default_rng(1)
        return (np.tanh(rng.standard_normal((n, n_series)).cumsum(axis=0) * 0.01),)

    def stream(x):
        return StreamingBinnedMI(bins=30, value_range=(-1, 1)).update(x).estimate()

    def loop(x):
        xc = np.clip(x, -1, 1)
        return np.array([mi_from_counts(np.histogram2d(
            xc[:-1, i], xc[1:, i], bins=30, range=[[-1, 1], [-1, 1]])[0])
            for i in range(n_series)])

    for n, [(t_s, v_s), (t_l, v_l)] in race(sizes, walks, (stream, loop),
                                            lambda n: 5 if n <= 100_000 else 2):
        print(f"{n:>9.0e} {t_s:>9.2e} {t_l:>12.2e} {t_l / t_s:>12.1f} "
              f"{np.max(np.abs(v_s - v_l)):>11.1e}")


def bench_ksg(sizes):
    from sklearn.feature_selection import mutual_info_regression

    def sklearn_ksg(x, y):
        return mutual_info_regression(x[:, None], y, n_neighbors=4, random_state=0)[0]

    print("\n## KSG, k = 4 (seconds; values in bits)")
    print(f"{'N':>9} {'ours':>9} {'sklearn':>9} {'sk/ours':>9} {'ours bits':>10} "
          f"{'sk bits':>9}")
    for n, [(t_ours, v_ours), (t_sk, v_sk)] in race(
            sizes, lambda n: correlated(n, seed=2), (KSG(k=4).estimate, sklearn_ksg),
            lambda n: 3 if n <= 10_000 else 1):
        v_sk_bits = v_sk / math.log(2)
        print(f"{n:>9.0e} {t_ours:>9.2e} {t_sk:>9.2e} {t_sk / t_ours:>9.2f} {v_ours:>10.5f} "
              f"{v_sk_bits:>9.5f}")
    print(f"(exact MI of the data-generating law: {-0.5 * math.log2(1 - 0.36):.5f} bits)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes (no N = 1e6 KSG)")
    args = ap.parse_args(argv)
    print(f"# bench_information  python {platform.python_version()}  numpy {np.__version__}"
          f"  ({'quick' if args.quick else 'full'})")
    if args.quick:
        bench_binned([10_000, 100_000, 1_000_000])
        bench_streaming([100_000])
        bench_ksg([10_000, 100_000])
    else:
        bench_binned([10_000, 100_000, 1_000_000, 10_000_000])
        bench_streaming([100_000, 1_000_000])
        bench_ksg([10_000, 100_000, 1_000_000])


if __name__ == "__main__":
    main()
