"""Simulation of the noisy tanh map (eqs. 6-9), the two-channel loop and the linear channel.

- :mod:`.engine`: the block stepping engine with per-chain noise and state streams;
- :mod:`.simulators`: :func:`simulate_map`, :func:`stream_map`, :func:`simulate_loop`,
  :func:`simulate_linear` (the determinism rule is in its docstring);
- :mod:`.statistics`: :func:`map_statistics` (binned MI and moments of long runs, streamed)
  and the sweep task :func:`binned_run_task`;
- :mod:`._kernel`, :mod:`._rule_kernel`: the compiled (numba) steps of the simulators and
  of the learning rules on the map and the loop, imported only by the functions that run
  them, so importing this package does not load numba.

Re-exports the public names only.  May import: numpy, tqdm,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory.information`, :mod:`predinfo_theory._numba` (in the kernels).
"""

from .simulators import simulate_linear, simulate_loop, simulate_map, stream_map
from .statistics import MapStatistics, binned_run_task, map_statistics

__all__ = [
    "MapStatistics",
    "binned_run_task",
    "map_statistics",
    "simulate_linear",
    "simulate_loop",
    "simulate_map",
    "stream_map",
]
