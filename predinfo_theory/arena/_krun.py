"""Compiled closed loops of the arena (issue 18): :func:`.run.run`'s chunk and
:func:`predinfo_theory.learn_arena`'s online rule, looping over robots and time.

Each robot is run over the whole chunk before the next (robots are independent), with its
noise taken from the block that numpy drew from its own Generator, so nothing depends on
the number of robots per call or the chunk size.  The streamed measures are accumulated
per robot, step by step, in a fixed order (the path length too: issue 22 item 12), so they
do not depend on the chunking either.

May import: numpy, :mod:`predinfo_theory._numba`, :mod:`._kstep`.
"""

from __future__ import annotations

import math

import numpy as np

from .._numba import njit
from ._kstep import step_one

__all__ = ["learn_chunk", "run_chunk"]


@njit(error_model="numpy")
def _bin(v, lo, scale, bins):
    """:func:`predinfo_theory.information.streaming.bin_index` of one value (NaN-safe)."""
    t = (v - lo) * scale
    if not t > 0.0:
        return 0
    if t > bins - 1:
        return bins - 1
    return int(t)


@njit(error_model="numpy")
def _finite_row(S, i):
    for j in range(8):
        if not math.isfinite(S[i, j]):
            return False
    return True


@njit(error_model="numpy")
def _pose(S, i, off, c, s):
    """Body-box centre of robot i (``c, s`` the cos and sin of its heading)."""
    return S[i, 0] - off * c, S[i, 1] - off * s


@njit(error_model="numpy")
def run_chunk(S, inc, C, diag, noise, robot_of, sigma, t0, k, f, ia, acc, visits, mi,
              prev_bin, rec_s, rec_p, rec_c, bad, phys):
    """``k`` closed-loop steps y = tanh(C (x + sigma xi)) of every robot (Sec. 4, eq. 3).

    ``C`` (n, 2, 2) (``diag``: only its diagonal is used), ``noise`` (n_streams, >= k, 2)
    the standard normal block of each stream (stream-major: a robot reads its block in
    order), ``robot_of`` (n,) robot -> stream, ``t0`` the step of the chunk's first row.
    ``f`` = (max_rate, com_offset, v_block, w_block, wheel_block, half_width, half_height,
    fine bins, bin low, bin scale, bins, decimate, deadlock steps).  Accumulated per robot:
    ``ia`` (n, 5) int64 (contact, blocked and deadlock steps, current and longest blocked
    spell), ``acc`` (n, 4) (path length, largest penetration, previous body x and y),
    ``visits`` (n, fine**2), ``mi`` (2, n, 2, bins**2) joint counts of (X_t, X_{t+1})
    (noisy, clean) and ``prev_bin`` (2, n, 2) their last bins (-1 before the first step).
    Recorded every ``decimate`` steps (empty arrays: not recorded): ``rec_s`` noisy sensors,
    ``rec_p`` poses, ``rec_c`` contact flags.  ``bad[i]``: robot i's state stopped being
    finite (it stops). ``phys`` the arguments of :func:`._kstep.step_one` after ``target``.
    """
    rate, off, v_block, w_block, wheel_block = f[0], f[1], f[2], f[3], f[4]
    hw, hh, fine = f[5], f[6], int(f[7])
    lo, scale, bins, dec, spell = f[8], f[9], int(f[10]), int(f[11]), int(f[12])
    kp, minv, ki, pts, radii, geo = phys[0], phys[1], phys[2], phys[3], phys[4], phys[5]
    boxes, discs, btab, dtab, cb, cs = phys[6], phys[7], phys[8], phys[9], phys[10], phys[11]
    lam, wk, near = phys[12], phys[13], phys[14]
    target = np.empty(2)
    xn = np.empty(2)
    x = np.empty(2)
    fx, fy = fine / (2 * hw), fine / (2 * hh)
    for i in range(S.shape[0]):
        g = robot_of[i]
        c, s = math.cos(S[i, 2]), math.sin(S[i, 2])
        for t in range(k):
            if not _finite_row(S, i):
                bad[i] = True
                break
            for ch in range(2):
                x[ch] = S[i, 6 + ch] / rate
                xn[ch] = x[ch] + sigma * noise[g, t, ch]
            if diag:
                target[0] = math.tanh(C[i, 0, 0] * xn[0]) * rate
                target[1] = math.tanh(C[i, 1, 1] * xn[1]) * rate
            else:
                for ch in range(2):
                    target[ch] = math.tanh(C[i, ch, 0] * xn[0] + C[i, ch, 1] * xn[1]) * rate
            for ch in range(2):  # the pairs (X_t, X_{t+1}) of the MI, noisy and clean
                for src in range(2):
                    b = _bin(xn[ch] if src == 0 else x[ch], lo, scale, bins)
                    p = prev_bin[src, i, ch]
                    if p >= 0:
                        mi[src, i, ch, p * bins + b] += 1
                    prev_bin[src, i, ch] = b
            step_one(S, inc, i, target, c, s, kp, minv, ki, pts, radii, geo, boxes, discs,
                     btab, dtab, cb, cs, lam, wk, near)
            c, s = math.cos(S[i, 2]), math.sin(S[i, 2])
            px, py = _pose(S, i, off, c, s)
            _measure(S, inc, i, px, py, acc, ia, visits, v_block, w_block, wheel_block,
                     spell, hw, hh, fx, fy, fine)
            tt = t0 + t
            if tt % dec == 0:
                r = tt // dec
                if rec_s.shape[0]:
                    rec_s[r, i, 0], rec_s[r, i, 1] = xn[0], xn[1]
                if rec_p.shape[0]:
                    rec_p[r, i, 0], rec_p[r, i, 1] = px, py
                    rec_p[r, i, 2] = math.atan2(s, c)  # np.angle(np.exp(1j theta))
                    rec_c[r, i] = inc[i]


@njit(error_model="numpy")
def _measure(S, inc, i, px, py, acc, ia, visits, v_block, w_block, wheel_block, spell, hw,
             hh, fx, fy, fine):
    """Accumulate robot i's step: visits, path length, contact, blocked, deadlock spells."""
    ix = _bin(px, -hw, fx, fine)
    iy = _bin(py, -hh, fy, fine)
    visits[i, ix * fine + iy] += 1
    acc[i, 0] += math.hypot(px - acc[i, 2], py - acc[i, 3])
    acc[i, 2], acc[i, 3] = px, py
    acc[i, 1] = max(acc[i, 1], S[i, 8])
    c = inc[i]
    blocked = (c and math.hypot(S[i, 3], S[i, 4]) < v_block and abs(S[i, 5]) < w_block
               and max(abs(S[i, 6]), abs(S[i, 7])) > wheel_block)
    ia[i, 0] += c
    ia[i, 1] += blocked
    ia[i, 3] = ia[i, 3] + 1 if blocked else 0
    ia[i, 2] += ia[i, 3] >= spell
    ia[i, 4] = max(ia[i, 4], ia[i, 3])


@njit(error_model="numpy")
def learn_chunk(S, inc, cc, noise, shared, eps, lo, hi, rate, off, done, k, avg_from, dec,
                s12, contacts, stop, rec_c, rec_p, phys):
    """``k`` steps of rule (30) online (Secs. 4-5) for every robot still running.

    ``noise`` (n, >= k, 2) is sigma xi, robot-major.  Per step: xs = x + noise,
    y = tanh(cc xs), cc += eps (1 - sum_i cc xs_i y_i) (shared) or eps (1 - 2 cc xs y) per
    wheel, then the physics step towards y max_rate.  A robot whose
    gain leaves [lo, hi] stops (``stop[i]`` = its step).  ``s12`` (n, 4): sums of cc and cc^2
    after ``avg_from``; ``rec_c`` (n_rec, n, 2), ``rec_p`` (n_rec, n, 3) every ``dec`` steps
    (row step // dec).
    """
    kp, minv, ki, pts, radii, geo = phys[0], phys[1], phys[2], phys[3], phys[4], phys[5]
    boxes, discs, btab, dtab, cb, cs = phys[6], phys[7], phys[8], phys[9], phys[10], phys[11]
    lam, wk, near = phys[12], phys[13], phys[14]
    y = np.empty(2)
    for i in range(S.shape[0]):
        if stop[i]:
            continue
        c, s = math.cos(S[i, 2]), math.sin(S[i, 2])
        for t in range(k):
            xs0 = S[i, 6] / rate + noise[i, t, 0]
            xs1 = S[i, 7] / rate + noise[i, t, 1]
            c0, c1 = cc[i, 0], cc[i, 1]
            y[0], y[1] = math.tanh(c0 * xs0), math.tanh(c1 * xs1)
            p0, p1 = c0 * xs0 * y[0], c1 * xs1 * y[1]
            if shared:
                c0 = c0 + eps * (1.0 - (p0 + p1))
                c1 = c0
            else:
                c0 = c0 + eps * (1.0 - 2.0 * p0)
                c1 = c1 + eps * (1.0 - 2.0 * p1)
            cc[i, 0], cc[i, 1] = c0, c1
            y[0] *= rate
            y[1] *= rate
            step_one(S, inc, i, y, c, s, kp, minv, ki, pts, radii, geo, boxes, discs, btab,
                     dtab, cb, cs, lam, wk, near)
            c, s = math.cos(S[i, 2]), math.sin(S[i, 2])
            contacts[i] += inc[i]
            step = done + t + 1
            if not (lo <= c0 <= hi and lo <= c1 <= hi) or not _finite_row(S, i):
                stop[i] = step
                break
            if step > avg_from:
                s12[i, 0] += c0
                s12[i, 1] += c1
                s12[i, 2] += c0 * c0
                s12[i, 3] += c1 * c1
            if step % dec == 0:
                r = step // dec
                rec_c[r, i, 0], rec_c[r, i, 1] = c0, c1
                px, py = _pose(S, i, off, c, s)
                rec_p[r, i, 0], rec_p[r, i, 1] = px, py
                rec_p[r, i, 2] = math.atan2(s, c)
