"""Compiled physics step of one robot (issue 18): the kernel form of :func:`.physics.step`.

The model and the solver are those of :mod:`.physics` and :mod:`.solver` (servo + traction
root of each wheel, lateral friction, contacts by projected Gauss-Seidel with accumulated
clipped impulses, speculative contacts, split-impulse position projection), with the same
floating-point operations in the same order as the numpy reference
(:func:`.physics.step`, kept as the test reference of one step): a robot's contacts are
swept in its level order (deepest first, stable), which is what the numpy levels do for
each robot.  Robots are independent, so a loop over robots gives each the same numbers
whatever the others.

State of robot i: the row ``S[i] = (x, y, theta, vx, vy, omega, spin_left, spin_right,
penetration)`` (centre of mass frame, see :class:`.physics.State`) and ``inc[i]`` (in
contact in the last step).  Constants: :func:`pack` turns a :class:`.physics.Constants`
and its :class:`.contacts.Grid` into the arrays the kernels take.

May import: numpy, :mod:`predinfo_theory._numba`, :mod:`._kcontacts`.
"""

from __future__ import annotations

import math

import numpy as np

from .._numba import njit
from ._kcontacts import detect_one, max_contacts

__all__ = ["Work", "pack", "step_all", "step_one"]

#: layout of the float constants ``kp`` (names of :class:`.physics.Constants`)
KP = ("dt", "iM", "iI", "k_wheel", "k_root", "Tm", "Pm", "Qm", "ik_lat", "s", "a", "Iw",
      "R", "bounding", "e", "v_bounce", "slop", "beta", "dv_traction", "dv_factor")


class Work:
    """The constants and work buffers of the kernels for one (Constants, arena) pair."""

    def __init__(self, K, grid):
        vals = {name: getattr(K, name) for name in KP if name != "k_root"}
        vals["k_root"] = K.k_wheel + K.gamma
        self.kp = np.array([float(vals[name]) for name in KP])
        self.minv = np.asarray(K.minv, dtype=float).copy()
        self.ki = np.array([K.iterations, K.contact_sweeps, K.position_sweeps], dtype=np.int64)
        a = grid.arena
        seg_half = float(np.max(np.hypot(K.pts[:2, 0], K.pts[:2, 1])))
        reach = K.bounding + K.margin
        self.geo = np.array([a.half_width, a.half_height, K.margin, reach,
                             seg_half + K.radii[0] + K.margin, grid.cell, grid.nx, grid.ny],
                            dtype=float)
        self.pts = np.ascontiguousarray(K.pts, dtype=float)
        self.radii = np.ascontiguousarray(K.radii, dtype=float)
        self.boxes = np.ascontiguousarray(a.boxes, dtype=float).reshape(-1, 4)
        self.discs = np.ascontiguousarray(a.discs, dtype=float).reshape(-1, 3)
        self.btab = np.ascontiguousarray(grid.boxes, dtype=np.int64)
        self.dtab = np.ascontiguousarray(grid.discs, dtype=np.int64)
        m = max_contacts(self.btab, self.dtab)
        self.cb = np.empty((m, 5))  # raw contacts
        self.cs = np.empty((m, 10))  # kept contacts in level order
        self.lam = np.empty(m)
        self.wk = np.empty(16)  # points (8), velocities (3), impulses (2), spins (2)
        self.near = np.empty(max(self.btab.shape[1], self.dtab.shape[1]), dtype=np.int64)

    def args(self):
        """The constant and work arguments of :func:`step_one`, in its order."""
        return (self.kp, self.minv, self.ki, self.pts, self.radii, self.geo, self.boxes,
                self.discs, self.btab, self.dtab, self.cb, self.cs, self.lam, self.wk,
                self.near)


def pack(K, grid) -> Work:
    """The kernel arguments of :class:`.physics.Constants` ``K`` in ``grid.arena``."""
    return Work(K, grid)


@njit(error_model="numpy")
def _traction(g0, rspin0, h, a, t, iK, ikk, Pm):
    """:func:`.solver.traction_impulse` on floats."""
    z = g0 - rspin0 - h
    zc = min(max(z, -t), t)
    return min(max(a - zc * iK - (z - zc) * ikk, -Pm), Pm)


@njit(error_model="numpy")
def _sweep(cs, lam, nc, X):
    """One projected Gauss-Seidel sweep over the robot's contacts (:func:`.solver.sweep_rows`).

    ``cs[j]`` = (J0, J1, J2, Jm0, Jm1, Jm2, 1 / (J M^-1 J), target, ...)."""
    u, w, om = X[0], X[1], X[2]
    for j in range(nc):
        li = lam[j]
        vn = (u * cs[j, 0] + om * cs[j, 2]) + w * cs[j, 1]
        d = max(li - (vn - cs[j, 7]) * cs[j, 6], 0.0) - li
        u += d * cs[j, 3]
        w += d * cs[j, 4]
        om += d * cs[j, 5]
        lam[j] = li + d
    X[0], X[1], X[2] = u, w, om


@njit(error_model="numpy")
def _keep_contacts(cb, n, c, s, u, w, om, kp, minv, cs):
    """Jacobians of the raw contacts, the speculative ones that cannot close dropped, the rest
    in level order (stable by gap) in ``cs``; returns their number.

    ``cs[j]`` = (J0, J1, J2, Jm0, Jm1, Jm2, ikl, target, gap, -)."""
    dt = kp[0]
    speed = math.hypot(u, w) + abs(om) * kp[13]
    nc = 0
    for j in range(n):
        nx, ny, rx, ry, gap = cb[j, 0], cb[j, 1], cb[j, 2], cb[j, 3], cb[j, 4]
        j0 = nx * c + ny * s
        j1 = ny * c - nx * s
        ru = rx * c + ry * s
        rw = ry * c - rx * s
        j2 = ru * j1 - rw * j0
        vn0 = (u * j0 + w * j1) + om * j2
        reach = (max(-vn0, 0.0) + kp[18] + kp[19] * speed) * dt
        if not gap < reach + kp[16]:
            continue
        m0, m1, m2 = j0 * minv[0], j1 * minv[1], j2 * minv[2]
        ikl = 1.0 / ((j0 * m0 + j2 * m2) + j1 * m1)
        if gap + vn0 * dt < 1e-3 and vn0 < -kp[15]:
            tgt = -kp[14] * vn0
        else:
            tgt = -max(gap, 0.0) / dt
        k = nc  # insertion: stable in gap
        while k > 0 and cs[k - 1, 8] > gap:
            cs[k] = cs[k - 1]
            k -= 1
        cs[k, 0], cs[k, 1], cs[k, 2], cs[k, 3], cs[k, 4] = j0, j1, j2, m0, m1
        cs[k, 5], cs[k, 6], cs[k, 7], cs[k, 8] = m2, ikl, tgt, gap
        nc += 1
    return nc


@njit(error_model="numpy")
def _solve(X, spin0, target, nc, cs, lam, kp, ki, P):
    """Wheel iterations interleaved with contact sweeps, then the extra contact sweeps
    (:func:`.solver.solve`); ``X`` = [u, w, omega] updated, ``P`` = (P_left, P_right)."""
    kw, kr, Tm, Pm, Qm, ik_lat = kp[3], kp[4], kp[5], kp[6], kp[7], kp[8]
    hs, la, Iw, R, iM, iI = kp[9], kp[10], kp[11], kp[12], kp[1], kp[2]
    fac = R + kr * Iw / R
    t, iK, ikk = kr * Tm / R, 1.0 / kr, 1.0 / (kr + R * R / Iw)
    d0, d1 = target[0] - spin0[0], target[1] - spin0[1]
    h0, h1 = d0 * fac, d1 * fac
    a0, a1 = (R * d0 - h0) / kr, (R * d1 - h1) / kr
    r0, r1 = R * spin0[0], R * spin0[1]
    for j in range(nc):
        lam[j] = 0.0
    P0 = P1 = Q = 0.0
    for _ in range(ki[0]):
        u, w, om = X[0], X[1], X[2]
        n0 = _traction((u - hs * om) - kw * P0, r0, h0, a0, t, iK, ikk, Pm)
        n1 = _traction((u - (-hs) * om) - kw * P1, r1, h1, a1, t, iK, ikk, Pm)
        q = min(max(Q - (w + la * om) * ik_lat, -Qm), Qm)
        e0, e1, dq = n0 - P0, n1 - P1, q - Q
        X[0] = u + (e0 + e1) * iM
        X[1] = w + dq * iM
        X[2] = om + ((e1 - e0) * hs + la * dq) * iI
        P0, P1, Q = n0, n1, q
        if nc:
            _sweep(cs, lam, nc, X)
    if nc:
        for _ in range(ki[1]):
            _sweep(cs, lam, nc, X)
    P[0], P[1] = P0, P1


@njit(error_model="numpy")
def _project(S, i, c, s, nc, cs, lam, kp, ki, X):
    """In-contact flag, penetration and the split-impulse projection of the excess
    penetration after the velocity solve (``X`` the solved body-frame velocities)."""
    dt, slop, beta = kp[0], kp[16], kp[17]
    touch = False
    pen = 0.0
    need_any = False
    u, w, om = X[0], X[1], X[2]
    for j in range(nc):
        gap = cs[j, 8]
        after = gap + ((u * cs[j, 0] + om * cs[j, 2]) + w * cs[j, 1]) * dt
        if lam[j] > 0 or after < 1e-3:
            touch = True
        pen = max(pen, -gap)
        need = beta * max(-slop - after, 0.0)
        cs[j, 7] = need  # the targets of the pseudo-velocity sweeps
        need_any = need_any or need > 0
    S[i, 8] = pen
    if need_any:
        X[0] = X[1] = X[2] = 0.0
        for j in range(nc):
            lam[j] = 0.0
        for _ in range(ki[2]):
            _sweep(cs, lam, nc, X)
        S[i, 0] += X[0] * c - X[1] * s
        S[i, 1] += X[0] * s + X[1] * c
        S[i, 2] += X[2]
    return touch


@njit(error_model="numpy")
def step_one(S, inc, i, target, c, s, kp, minv, ki, pts, radii, geo, boxes, discs, btab, dtab,
             cb, cs, lam, wk, near):
    """Advance robot i (row ``S[i]``) by dt towards the wheel rates ``target`` (2,);
    ``c, s`` = cos, sin of its heading ``S[i, 2]`` (the caller has them)."""
    dt = kp[0]
    n = detect_one(S[i, 0], S[i, 1], c, s, pts, radii, geo, boxes, discs, btab, dtab, cb,
                   wk[0:4], wk[4:8], near)
    vx, vy = S[i, 3], S[i, 4]
    X = wk[8:11]
    X[0], X[1], X[2] = vx * c + vy * s, vy * c - vx * s, S[i, 5]
    nc = _keep_contacts(cb, n, c, s, X[0], X[1], X[2], kp, minv, cs) if n else 0
    spin0 = wk[13:15]
    spin0[0], spin0[1] = S[i, 6], S[i, 7]
    P = wk[11:13]
    _solve(X, spin0, target, nc, cs, lam, kp, ki, P)
    Tm, Iw, R = kp[5], kp[11], kp[12]
    for k in range(2):
        mid = spin0[k] - (R / Iw) * P[k]
        S[i, 6 + k] = min(max(target[k], mid - Tm / Iw), mid + Tm / Iw)
    u, w, om = X[0], X[1], X[2]
    S[i, 3] = u * c - w * s
    S[i, 4] = u * s + w * c
    S[i, 5] = om
    S[i, 0] += S[i, 3] * dt
    S[i, 1] += S[i, 4] * dt
    S[i, 2] += om * dt
    S[i, 8] = 0.0
    inc[i] = _project(S, i, c, s, nc, cs, lam, kp, ki, X) if nc else False


@njit(error_model="numpy")
def step_all(S, inc, target, kp, minv, ki, pts, radii, geo, boxes, discs, btab, dtab, cb, cs,
             lam, wk, near):
    """One step of every robot; ``target`` (n, 2) wheel rates."""
    for i in range(S.shape[0]):
        th = S[i, 2]
        step_one(S, inc, i, target[i], math.cos(th), math.sin(th), kp, minv, ki, pts, radii,
                 geo, boxes, discs, btab, dtab, cb, cs, lam, wk, near)
