"""Speed of simulate_map and learn_map against numpy's normal-draw rate and a compiled loop.

Every update x_{t+1} = tanh(c x_t) + sigma xi needs one normal number, so two references
are measured in the same run, alternately with each row (the machine may be shared):

- ``draw``: numpy's ``Generator.standard_normal`` filling 2^20 blocks (PCG64), values/s;
- ``loop``: a compiled draw-step-store loop written here (numba, drawing from the same
  PCG64 Generator inside the loop, one chain), updates/s.

Rows: ``simulate_map`` and ``learn_map`` (rule 30) at 1, 16 and 1024 chains, updates
(chain-steps) per second, whole calls (stream set-up included: ~50 us per chain) and the
steady state of the simulator (its engine filling a reused buffer).  The last lines give
what bounds a kernel that steps with an exact tanh: the C library's scalar ``tanh`` and
numpy's vectorised one on the map's own arguments ``c x_t``, in ns per value beside the
draw, and the ceiling ``draw / (draw + tanh)`` as a fraction of the draw rate.

Run: ``.venv/bin/python benchmarks/bench_simulate.py [--quick]``.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from predinfo_theory import learn_map, simulate_map
from predinfo_theory._numba import njit


@njit
def _draw_step_store(gen, c, s, x, out):
    for t in range(out.size):
        x = math.tanh(c * x) + s * gen.standard_normal()
        out[t] = x
    return x


@njit
def _scalar_tanh(z, out):
    for i in range(z.size):
        out[i] = math.tanh(z[i])


def _best(fn, repeat):
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def references(n_values):
    """(draw, loop) callables doing ``n_values`` normals / updates each."""
    g = np.random.Generator(np.random.PCG64(0))
    buf = np.empty(min(n_values, 1 << 20))
    out = np.empty(n_values)
    gl = np.random.Generator(np.random.PCG64(1))
    _draw_step_store(gl, 1.07, 0.06, 0.1, out[:10])  # compile

    def draw():
        left = n_values
        while left > 0:
            m = min(left, buf.size)
            g.standard_normal(out=buf[:m])
            left -= m

    return draw, lambda: _draw_step_store(gl, 1.07, 0.06, 0.1, out)


def rows(quick):
    """(label, callable, updates) of the measured rows."""
    total = 1 << (19 if quick else 22)  # updates per row
    out = []
    for chains in (1, 16, 1024):
        steps = total // chains
        out.append((f"simulate_map  {chains:5d} chains", lambda n=chains, k=steps:
                    simulate_map(1.07, 0.06, k, n_chains=n, rng=2), steps * chains))
    for chains in (1, 16, 1024):
        steps = total // chains
        out.append((f"learn_map     {chains:5d} chains", lambda n=chains, k=steps:
                    learn_map(1.2, 0.06, k, eps=1e-3, n_chains=n, rng=3, progress=False),
                    steps * chains))
    from predinfo_theory.simulate.engine import _map_engine

    for chains in (1, 16, 1024):
        eng = _map_engine(1.07, 0.06, 1, chains, None, 0, None, None, 3)[0]
        buf = np.empty((max(256, total // (4 * chains)), chains))
        eng.fill(buf)
        out.append((f"steady fill   {chains:5d} chains", lambda e=eng, b=buf: e.fill(b),
                    buf.size))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes (a few seconds)")
    args = ap.parse_args(argv)
    repeat = 2 if args.quick else 4
    simulate_map(1.0, 0.06, 10, n_chains=8, rng=0)  # compile (or load the cache)
    learn_map(1.0, 0.06, 10, eps=1e-3, rng=0, progress=False)
    print(f"{'row':30s} {'updates/s':>11s} {'/ draw':>8s} {'/ loop':>8s}")
    for label, fn, n in rows(args.quick):
        draw, loop = references(n)
        t_draw = t_loop = t_row = math.inf
        for _ in range(repeat):  # interleaved: robust to a changing load
            t_draw = min(t_draw, _best(draw, 1))
            t_loop = min(t_loop, _best(loop, 1))
            t_row = min(t_row, _best(fn, 1))
        print(f"{label:30s} {n / t_row:11.3e} {t_draw / t_row:8.3f} {t_loop / t_row:8.3f}")
    z = 1.07 * simulate_map(1.07, 0.06, 1 << 18, rng=5)[:, 0]  # the map's own arguments
    o = np.empty_like(z)
    _scalar_tanh(z, o)
    draw, _ = references(z.size)
    t_draw, t_c, t_np = (_best(f, 3 * repeat) / z.size * 1e9 for f in
                         (draw, lambda: _scalar_tanh(z, o), lambda: np.tanh(z, out=o)))
    print(f"ns per value: draw {t_draw:.2f}, C tanh {t_c:.2f}, numpy tanh {t_np:.2f}; "
          f"ceiling draw/(draw + tanh): C {t_draw / (t_draw + t_c):.3f}, "
          f"numpy {t_draw / (t_draw + t_np):.3f}")
    print("draw = numpy standard_normal (PCG64, 2^20 blocks); loop = compiled draw-step-"
          "store loop, one chain, numba drawing from a PCG64 Generator; best of", repeat,
          "interleaved; simulate_map/learn_map rows are whole calls (stream set-up, output "
          "allocation), steady fill the simulator's engine on a reused buffer")


if __name__ == "__main__":
    main()
