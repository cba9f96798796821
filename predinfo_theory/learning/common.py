"""Pieces shared by the online learning rules: per-chain arguments, bounds, what a run records.

:data:`BLOCK` fixes how many steps of noise a chain draws at a time (so the streams never
depend on the number of chains); :class:`LearningDiverged` (defined in
:mod:`predinfo_theory.exceptions`, re-exported here) is raised when a learned gain leaves
``c_bounds``.

May import: numpy, :mod:`predinfo_theory._validation`, :mod:`predinfo_theory.exceptions`.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import as_finite_array, check_finite, check_int, check_memory, check_range
from ..exceptions import LearningDiverged

__all__ = ["BLOCK", "LearningDiverged", "block_steps"]

#: steps of noise drawn per chain at a time (fixed, so streams never depend on n_chains)
BLOCK = 4096


def _per_chain(name, value, n_chains):
    arr = as_finite_array(name, value)
    if arr.ndim > 1 or (arr.ndim == 1 and arr.size not in (1, n_chains)):
        raise ValueError(f"{name} must be a scalar or have shape ({n_chains},), got shape "
                         f"{arr.shape}")
    return np.broadcast_to(arr.reshape(-1) if arr.ndim else arr, (n_chains,)).copy()


#: largest learning rate and noise accepted (eps * gradient and sigma * xi stay finite)
MAX_RATE = 1e100
#: bytes per chain: two random streams (~1.4 KB each) and the noise/record blocks
_CHAIN_BYTES = 4096 + 8 * 4 * BLOCK


def block_steps(n_chains: int) -> int:
    """Steps per kernel call of the learning loops: about 2^21 noise values per block
    (at least :data:`BLOCK`, at most 65 536 steps).  The streams and the numbers do not
    depend on it (each chain draws its normals consecutively)."""
    return int(np.clip((1 << 21) // max(1, n_chains), BLOCK, 65536))


def _infer_chains(n_chains, *values):
    if n_chains is not None:
        n = check_int("n_chains", n_chains, minimum=1)
    else:
        sizes = {np.size(v) for v in values if np.ndim(v) == 1}
        n = max(sizes | {1})
    check_memory("n_chains", float(n) * _CHAIN_BYTES,
                 alternative="fewer chains per call (chains are independent)")
    return n


def _mean_std(s1, s2, n_avg):
    """Mean and standard deviation from running sums of x and x^2 over ``n_avg`` steps."""
    mean = s1 / n_avg
    return mean, np.sqrt(np.maximum(s2 / n_avg - mean * mean, 0.0))


def _schedule(n_steps: int, decimate, average_last):
    """What a run of ``n_steps`` (validated) steps records and averages.

    Returns ``(decimate, average_last, avg_from)``: a row every ``decimate`` steps (default
    ``max(1, n_steps // 1000)``), the validated fraction ``average_last`` in (0, 1], and the
    last step before the averaging window (the steps ``> avg_from`` are averaged).
    """
    decimate = max(1, n_steps // 1000) if decimate is None else decimate
    decimate = check_int("decimate", decimate, minimum=1)
    average_last = check_range("average_last", average_last, 0.0, 1.0, closed=(False, True))
    return decimate, average_last, n_steps - max(1, int(round(average_last * n_steps)))


def _record_block(buf, done, decimate, bad, rec_t, rec_c):
    """Record a block of ``len(buf)`` steps after step ``done``: append the recorded rows
    (every ``decimate``-th step) of ``buf`` to ``rec_c`` and their steps to ``rec_t``.

    ``bad`` (steps, chains) flags the gains out of ``c_bounds``; the record then stops at
    the first such step.  Returns ``(steps, first)``: the block's step numbers and the
    (row, chain) of the first bad entry, or None.
    """
    steps = np.arange(done + 1, done + len(buf) + 1)
    keep = steps % decimate == 0
    first = None
    if bad.any():
        first = tuple(np.argwhere(bad)[0])
        keep &= steps <= steps[first[0]]
    rec_t.append(steps[keep])
    rec_c.append(buf[keep])
    return steps, first


def _check_bounds(c_bounds, c0, name="c0"):
    if np.ndim(c_bounds) != 1 or np.size(c_bounds) != 2:
        raise ValueError(f"c_bounds must be a pair (low, high), got {c_bounds!r}")
    lo = check_finite("c_bounds[0]", c_bounds[0])
    hi = check_range("c_bounds[1]", c_bounds[1], lo, math.inf, closed=(False, True))
    if np.any((c0 < lo) | (c0 > hi)):
        raise ValueError(f"{name} must lie in c_bounds [{lo}, {hi}], got {c0}")
    return lo, hi
