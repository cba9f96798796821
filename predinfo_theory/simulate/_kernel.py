"""Compiled kernels of :mod:`predinfo_theory.simulate`: the map, loop and linear steps and
the streamed moments (issue 18).

The dynamics are written here once, as scalar loops compiled by numba (disk-cached):

- :func:`map_rows`: eq. (6), ``x_{t+1} = tanh(c x_t) + sigma xi_{t+1}`` for every gain and
  chain of a block;
- :func:`linear_rows`: eq. (11), ``x_{t+1} = c x_t + sigma xi_{t+1}``;
- :func:`loop_rows`: eq. (2), ``x_{t+1} = tanh(C x_t) + sigma xi_{t+1}`` on two channels
  (``CT = C^T``, so ``z_k = x_0 CT[0, k] + x_1 CT[1, k]``, the row-vector product);
- :func:`moments_update`: per-series running sums of ``x - k``, ``(x - k)^2`` and lag-1
  products, accumulated in time order with Neumaier compensation, so the sums are the same
  bits whatever the chunking, the number of chains or the other gains of the call.

The noise comes in as standard normals drawn by numpy from each chain's own Generator
(:func:`predinfo_theory._rng.chain_streams`), ``noise[i, j]`` the j-th normal of chain i
in the current block; the kernels only step.  ``tanh`` is the C library's (numba's
``math.tanh``), the one tanh of every simulator and learning loop.

This module is imported only inside the functions that run it (numba loads then).
May import: numpy, math, :mod:`predinfo_theory._numba`.
"""

from __future__ import annotations

import math

from .._numba import njit

__all__ = ["linear_rows", "loop_rows", "map_rows", "moments_result", "moments_update"]


@njit
def map_rows(out, noise, off, sigma, gain, x):
    """Rows of eq. (6): ``out[t, g, i] = sigma noise[i, off + t] + tanh(gain[g] x[g, i])``.

    ``out`` (m, G, N) is written; ``x`` (G, N) holds the previous row and is left holding
    the last one.  Every gain g of chain i reads the same noise (common random numbers).
    """
    m, n_gains, n_chains = out.shape
    for t in range(m):
        for g in range(n_gains):
            c = gain[g]
            for i in range(n_chains):
                v = sigma * noise[i, off + t] + math.tanh(c * x[g, i])
                out[t, g, i] = v
                x[g, i] = v


@njit
def linear_rows(out, noise, off, sigma, gain, x):
    """Rows of eq. (11): ``out[t, g, i] = sigma noise[i, off + t] + gain[g] x[g, i]``."""
    m, n_gains, n_chains = out.shape
    for t in range(m):
        for g in range(n_gains):
            c = gain[g]
            for i in range(n_chains):
                v = sigma * noise[i, off + t] + c * x[g, i]
                out[t, g, i] = v
                x[g, i] = v


@njit
def loop_rows(out, noise, off, sigma, CT, x):
    """Rows of eq. (2) on two channels: ``out[t, i] = sigma xi + tanh(x[i] @ CT)``.

    ``out`` (m, N, 2); ``noise[i, 2 (off + t) + k]`` is xi_k of chain i at row t; ``x``
    (N, 2) the previous state, left holding the last row.
    """
    m, n_chains, _ = out.shape
    a, b, c, d = CT[0, 0], CT[0, 1], CT[1, 0], CT[1, 1]
    for t in range(m):
        j = 2 * (off + t)
        for i in range(n_chains):
            p0, p1 = x[i, 0], x[i, 1]
            z0 = p0 * a + p1 * c
            z1 = p0 * b + p1 * d
            v0 = sigma * noise[i, j] + math.tanh(z0)
            v1 = sigma * noise[i, j + 1] + math.tanh(z1)
            out[t, i, 0] = v0
            out[t, i, 1] = v1
            x[i, 0] = v0
            x[i, 1] = v1


@njit
def moments_update(x, shift, last, sums, comp, n_before):
    """Add the rows of ``x`` (m, S) to the per-series sums (3, S) of a - k, (a - k)^2 and
    the lag-1 products (a = x - shift), in time order, each with its Neumaier compensation
    in ``comp``; ``last`` (S,) is the previous shifted value (ignored when
    ``n_before == 0``) and is left holding the last one."""
    m, n_series = x.shape
    for t in range(m):
        for k in range(n_series):
            a = x[t, k] - shift[k]
            for j in range(3):
                if j == 0:
                    v = a
                elif j == 1:
                    v = a * a
                elif t > 0 or n_before > 0:
                    v = last[k] * a
                else:
                    break
                s0 = sums[j, k]
                s1 = s0 + v
                if abs(s0) >= abs(v):
                    comp[j, k] += (s0 - s1) + v
                else:
                    comp[j, k] += (v - s1) + s0
                sums[j, k] = s1
            last[k] = a


@njit
def moments_result(sums, comp, last, shift, n, mean, var, r1):
    """Mean, variance and lag-1 autocorrelation per series from the compensated sums."""
    for k in range(sums.shape[1]):
        s1 = sums[0, k] + comp[0, k]
        s2 = sums[1, k] + comp[1, k]
        s12 = sums[2, k] + comp[2, k]
        m = s1 / n
        v = max(s2 / n - m * m, 0.0)
        # sum over the n - 1 pairs of (a_t - m)(a_{t+1} - m); a_first = 0 by the shift
        pairs = s12 - m * ((s1 - last[k]) + s1) + (n - 1) * m * m
        mean[k] = shift[k] + m
        var[k] = v
        r1[k] = pairs / (n * v) if v > 0 else 0.0
