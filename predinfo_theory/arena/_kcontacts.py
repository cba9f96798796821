"""Compiled collision detection of one robot (issue 18), the kernel of :func:`.contacts.detect`.

The same candidates as :func:`.contacts.detect` (see its module docstring), with the same
floating-point operations in the same order, and, for one robot, in the same order
(walls: point-major, wall-minor; then the box points; then the box corners against the
capsule's segment; then the disc points; then the discs against the segment), so that the
stable depth order of the Gauss-Seidel levels (:func:`.levels.level_plan`) is the same.
The broad phase uses the cell tables of :class:`.contacts.Grid` (built once in numpy).

A contact is a row ``(nx, ny, rx, ry, gap)`` of the buffer ``out``; the functions return
the number of rows written.

May import: numpy, :mod:`predinfo_theory._numba`.
"""

from __future__ import annotations

import math

import numpy as np

from .._numba import njit

__all__ = ["detect_one", "max_contacts"]

_CX = np.array([1.0, 1.0, -1.0, -1.0])
_CY = np.array([1.0, -1.0, 1.0, -1.0])


def max_contacts(box_table, disc_table) -> int:
    """Rows a robot's contact buffer needs: 16 wall candidates (4 points x 4 walls), 8 per
    candidate box (4 points, 4 corners) and 5 per candidate disc (4 points, the segment)."""
    return 16 + 8 * box_table.shape[1] + 5 * disc_table.shape[1]


@njit(error_model="numpy")
def _push(out, n, nx, ny, rx, ry, gap):
    out[n, 0] = nx
    out[n, 1] = ny
    out[n, 2] = rx
    out[n, 3] = ry
    out[n, 4] = gap
    return n + 1


@njit(error_model="numpy")
def _walls(x, y, qx, qy, radii, hw, hh, margin, out, n):
    """Points against the four inner wall faces (normals -x, +x, -y, +y)."""
    for p in range(4):
        r = radii[p]
        g = (hw - qx[p]) - r
        if g < margin:
            n = _push(out, n, -1.0, 0.0, (qx[p] + r) - x, (qy[p] - 0.0 * r) - y, g)
        g = (qx[p] - r) + hw
        if g < margin:
            n = _push(out, n, 1.0, 0.0, (qx[p] - r) - x, (qy[p] - 0.0 * r) - y, g)
        g = (hh - qy[p]) - r
        if g < margin:
            n = _push(out, n, 0.0, -1.0, (qx[p] - 0.0 * r) - x, (qy[p] + r) - y, g)
        g = (qy[p] - r) + hh
        if g < margin:
            n = _push(out, n, 0.0, 1.0, (qx[p] - 0.0 * r) - x, (qy[p] - r) - y, g)
    return n


@njit(error_model="numpy")
def _hypot(a, b):
    """hypot of two non-negative numbers; exact (and cheap) when one of them is 0."""
    if a == 0.0:
        return b
    if b == 0.0:
        return a
    return math.hypot(a, b)


@njit(error_model="numpy")
def _box_sdf(dx, dy, hx, hy):
    qx = abs(dx) - hx
    qy = abs(dy) - hy
    return _hypot(max(qx, 0.0), max(qy, 0.0)) + min(max(qx, qy), 0.0)


@njit(error_model="numpy")
def _box_points(x, y, qx, qy, radii, bx, by, hx, hy, margin, out, n):
    """The robot's points against one box (signed distance and outward normal)."""
    for p in range(4):
        dx = qx[p] - bx
        dy = qy[p] - by
        ax = abs(dx) - hx
        ay = abs(dy) - hy
        ox = max(ax, 0.0)
        oy = max(ay, 0.0)
        dist = _hypot(ox, oy)
        gap = (dist + min(max(ax, ay), 0.0)) - radii[p]
        if gap < margin:
            if dist == 0.0:  # inside: the normal of the nearest face
                if ax >= ay:
                    nx, ny = (1.0 if dx >= 0 else -1.0), 0.0
                else:
                    nx, ny = 0.0, (1.0 if dy >= 0 else -1.0)
            else:
                nx = (ox if dx >= 0 else -ox) / dist
                ny = (oy if dy >= 0 else -oy) / dist
            rp = radii[p]
            n = _push(out, n, nx, ny, (qx[p] - nx * rp) - x, (qy[p] - ny * rp) - y, gap)
    return n


@njit(error_model="numpy")
def _segment(x, y, qx, qy, cx, cy, extra_r, seg_r, margin, out, n, sx, sy):
    """A point (cx, cy) (a box corner, with quadrant signs sx, sy, or a disc centre with
    extra_r its radius and sx = sy = 0) against the capsule's segment interior."""
    ax, ay = qx[0], qy[0]
    ex, ey = qx[1] - ax, qy[1] - ay
    t = ((cx - ax) * ex + (cy - ay) * ey) / (ex * ex + ey * ey)
    px = ax + t * ex
    py = ay + t * ey
    dx, dy = px - cx, py - cy
    dist = math.hypot(dx, dy)
    gap = (dist - seg_r) - extra_r
    if gap < margin and t > 0.0 and t < 1.0 and dist > 1e-12 and dx * sx >= 0 \
            and dy * sy >= 0:
        nx, ny = dx / dist, dy / dist
        n = _push(out, n, nx, ny, (px - nx * seg_r) - x, (py - ny * seg_r) - y, gap)
    return n


@njit(error_model="numpy")
def _disc_points(x, y, qx, qy, radii, cx, cy, rd, margin, out, n):
    for p in range(4):
        dx = qx[p] - cx
        dy = qy[p] - cy
        dist = math.hypot(dx, dy)
        gap = (dist - radii[p]) - rd
        if gap < margin and dist > 1e-12:
            nx, ny = dx / dist, dy / dist
            n = _push(out, n, nx, ny, (qx[p] - nx * radii[p]) - x,
                      (qy[p] - ny * radii[p]) - y, gap)
    return n


@njit(error_model="numpy")
def _cell(x, y, hw, hh, cell, gnx, gny):
    """Broad-phase cell of a centre of mass (edge-clamped, NaN-safe)."""
    fx = (x + hw) * (1.0 / cell)
    fy = (y + hh) * (1.0 / cell)
    ix = (int(fx) if fx < gnx - 1 else gnx - 1) if fx > 0.0 else 0
    iy = (int(fy) if fy < gny - 1 else gny - 1) if fy > 0.0 else 0
    return ix * gny + iy


@njit(error_model="numpy")
def detect_one(x, y, c, s, pts, radii, geo, boxes, discs, box_table, disc_table, out, qx, qy,
               near):
    """Contacts (gap < margin) of one robot with centre of mass (x, y), heading (c, s).

    ``geo`` = (half_width, half_height, margin, reach, seg_reach, grid cell, grid nx,
    grid ny); ``qx, qy`` work arrays (4,) for the points' world positions, ``near`` an
    int64 work array as long as the wider of the two cell tables.
    """
    hw, hh, margin, reach, seg_reach, cell = geo[0], geo[1], geo[2], geo[3], geo[4], geo[5]
    for p in range(4):
        qx[p] = (x + c * pts[p, 0]) - s * pts[p, 1]
        qy[p] = (y + s * pts[p, 0]) + c * pts[p, 1]
    n = 0
    if abs(x) > hw - reach or abs(y) > hh - reach:
        n = _walls(x, y, qx, qy, radii, hw, hh, margin, out, n)
    k = _cell(x, y, hw, hh, cell, int(geo[6]), int(geo[7]))
    seg_r = radii[0]
    nb = 0
    for j in range(box_table.shape[1]):
        b = box_table[k, j]
        if b >= 0 and _box_sdf(x - boxes[b, 0], y - boxes[b, 1], boxes[b, 2],
                               boxes[b, 3]) < reach:
            near[nb] = b
            nb += 1
    for j in range(nb):
        b = near[j]
        n = _box_points(x, y, qx, qy, radii, boxes[b, 0], boxes[b, 1], boxes[b, 2],
                        boxes[b, 3], margin, out, n)
    for j in range(nb):
        b = near[j]
        for q in range(4):
            cx = boxes[b, 0] + _CX[q] * boxes[b, 2]
            cy = boxes[b, 1] + _CY[q] * boxes[b, 3]
            if (cx - x) ** 2 + (cy - y) ** 2 < seg_reach * seg_reach:
                n = _segment(x, y, qx, qy, cx, cy, 0.0, seg_r, margin, out, n, _CX[q], _CY[q])
    nd = 0
    for j in range(disc_table.shape[1]):
        d = disc_table[k, j]
        if d >= 0 and math.hypot(x - discs[d, 0], y - discs[d, 1]) < discs[d, 2] + reach:
            near[nd] = d  # boxes are done: reuse the buffer
            nd += 1
    for j in range(nd):
        d = near[j]
        n = _disc_points(x, y, qx, qy, radii, discs[d, 0], discs[d, 1], discs[d, 2], margin,
                         out, n)
    for j in range(nd):
        d = near[j]
        n = _segment(x, y, qx, qy, discs[d, 0], discs[d, 1], discs[d, 2], seg_r, margin, out,
                     n, 0.0, 0.0)
    return n
