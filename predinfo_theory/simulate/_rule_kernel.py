"""Compiled kernels of the online learning rules on the map and the loop (issue 18).

:func:`learn_map_block` runs rule (30) on the noisy tanh map (eq. 6),
:func:`learn_loop_block` the ``"local"`` and ``"diagonal"`` two-channel rules (eq. 35 per
channel, module docstring of :mod:`predinfo_theory.learning.loop`) on the loop (eq. 2), a
block of steps per call, chain by chain.  Each records its gains every ``decimate``-th
step, stops a chain at its first gain outside ``[lo, hi]`` (``bad_step``, ``bad_value``),
and adds the gains of the steps ``> avg_from`` to per-chain Neumaier-compensated sums in
time order, so ``c_mean``, ``c_std`` and ``C_mean`` are the same bits whatever the block
size and the number of chains.  The noise is the chains' standard normals drawn by numpy.

It lives beside the simulators' kernels (:mod:`._kernel`, the same ``tanh``) and is
imported only inside :func:`predinfo_theory.learn_map` and
:func:`predinfo_theory.learn_loop`.  May import: numpy, math, :mod:`predinfo_theory._numba`.
"""

from __future__ import annotations

import math

from .._numba import njit

__all__ = ["learn_loop_block", "learn_map_block"]


@njit
def learn_map_block(c, x, eps, two_eps, sig, noise, done, nb, decimate, avg_from, lo, hi,
                    rec, sums, comp, bad_step, bad_value):
    """Steps ``done + 1 .. done + nb`` of rule (30) on eq. (6), per chain j:

    ``z = c x``, ``y = tanh(z)``, ``c <- (c + eps) - (z y) 2 eps``, ``x <- y + sigma xi``.

    ``c``, ``x`` (N,) are advanced in place; ``noise`` (N, >= nb) the standard normals (or
    None-like zeros); ``rec[step // decimate, j]`` gets the gain at recorded steps; sums
    (2, N) of c and c^2 over steps > avg_from.  A chain stops at its first gain outside
    [lo, hi] (or nan): ``bad_step[j]``, ``bad_value[j]``.
    """
    for j in range(c.size):
        if bad_step[j] >= 0:
            continue
        cj, xj, e, te, s = c[j], x[j], eps[j], two_eps[j], sig[j]
        for t in range(nb):
            z = cj * xj
            y = math.tanh(z)
            w = z * y
            w = w * te
            cj = cj + e
            cj = cj - w
            xj = y + noise[j, t] * s
            step = done + 1 + t
            if step % decimate == 0:
                rec[step // decimate, j] = cj
            if not (lo <= cj <= hi):
                bad_step[j], bad_value[j] = step, cj
                break
            if step > avg_from:  # Neumaier-compensated sums of c and c^2
                for k in range(2):
                    v = cj if k == 0 else cj * cj
                    a = sums[k, j]
                    b = a + v
                    comp[k, j] += ((a - b) + v) if abs(a) >= abs(v) else ((v - b) + a)
                    sums[k, j] = b
        c[j], x[j] = cj, xj


@njit
def learn_loop_block(C, x, eps, sigma, diagonal, noise, done, nb, decimate, avg_from, lo, hi,
                     rec, sums, comp, bad_step, bad_value):
    """Steps ``done + 1 .. done + nb`` of the local / diagonal rule on eq. (2), per chain:

    ``z = C x``, ``y = tanh(z)``, ``dC_kl = delta_kl - 2 C_kk y_k x_l`` (off-diagonal 0 if
    ``diagonal``), ``C <- C + eps dC``, ``x <- y + sigma xi``.

    ``C`` (N, 2, 2), ``x`` (N, 2) advanced in place; ``noise[j, 2 t + k]`` xi_k of step t;
    ``rec[step // decimate, j]`` (2, 2) at recorded steps; sums (4, N) of the entries of C
    (row-major) over steps > avg_from; a chain stops at its first C with an entry outside
    [lo, hi] (or nan): ``bad_step[j]`` and ``bad_value[j] = max |C_kl|``.
    """
    for j in range(C.shape[0]):
        if bad_step[j] >= 0:
            continue
        c00, c01, c10, c11 = C[j, 0, 0], C[j, 0, 1], C[j, 1, 0], C[j, 1, 1]
        x0, x1 = x[j, 0], x[j, 1]
        for t in range(nb):
            y0 = math.tanh(c00 * x0 + c01 * x1)
            y1 = math.tanh(c10 * x0 + c11 * x1)
            a0 = -2.0 * (c00 * y0)
            a1 = -2.0 * (c11 * y1)
            c00 = c00 + eps * (a0 * x0 + 1.0)
            c11 = c11 + eps * (a1 * x1 + 1.0)
            if not diagonal:
                c01 = c01 + eps * (a0 * x1)
                c10 = c10 + eps * (a1 * x0)
            x0 = y0 + sigma * noise[j, 2 * t]
            x1 = y1 + sigma * noise[j, 2 * t + 1]
            step = done + 1 + t
            if step % decimate == 0:
                k = step // decimate
                rec[k, j, 0, 0], rec[k, j, 0, 1] = c00, c01
                rec[k, j, 1, 0], rec[k, j, 1, 1] = c10, c11
            if not (lo <= c00 <= hi and lo <= c01 <= hi and lo <= c10 <= hi
                    and lo <= c11 <= hi):
                big = max(abs(c00), abs(c01), abs(c10), abs(c11))
                if c00 != c00 or c01 != c01 or c10 != c10 or c11 != c11:
                    big = math.nan  # as numpy's max: nan wins
                bad_step[j], bad_value[j] = step, big
                break
            if step > avg_from:  # Neumaier-compensated sums of the entries
                for k in range(4):
                    v = c00 if k == 0 else (c01 if k == 1 else (c10 if k == 2 else c11))
                    a = sums[k, j]
                    b = a + v
                    comp[k, j] += ((a - b) + v) if abs(a) >= abs(v) else ((v - b) + a)
                    sums[k, j] = b
        C[j, 0, 0], C[j, 0, 1], C[j, 1, 0], C[j, 1, 1] = c00, c01, c10, c11
        x[j, 0], x[j, 1] = x0, x1
