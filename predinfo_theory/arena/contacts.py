"""Vectorised collision detection of many robots against the arena's walls and obstacles.

The robot's collision shape (see :meth:`RobotParams.points`) is a capsule for the body box
plus a disc per wheel.  For two disjoint convex shapes in the plane the closest pair of
points has a vertex of one of them, so the candidate contacts are

* every robot point (the capsule's two segment ends with the capsule radius, the two wheel
  centres with the wheel radius) against every wall half-plane, box and disc;
* every box corner and every disc centre against the capsule's segment (interior points of
  the segment only: at its ends the first kind covers it).

A candidate becomes a contact when its gap (distance minus radii; negative when
penetrating) is below the speculative margin.  Boxes and discs are first culled by an
axis-aligned overlap test against the robot's bounding disc, so the narrow phase runs only
on nearby (robot, obstacle) pairs.

This numpy form is the reference of the compiled :mod:`._kcontacts` (one step, in the
tests) and serves the start-pose checks of :class:`.world.World` and :func:`min_gap`.

May import: numpy.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["Contacts", "Grid", "detect", "min_gap"]

_CORNERS = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])
_CORNERS_X, _CORNERS_Y = _CORNERS[:, 0].copy(), _CORNERS[:, 1].copy()
_WALL_N = np.array([[-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]])


class Grid:
    """Broad phase: for each cell of a uniform grid over the floor, which boxes and discs
    may be within ``reach`` of a centre of mass in that cell (a superset)."""

    def __init__(self, arena, reach, cell=0.5):
        self.arena, self.reach, self.cell = arena, float(reach), float(cell)
        self.nx = max(1, int(np.ceil(2 * arena.half_width / cell)))
        self.ny = max(1, int(np.ceil(2 * arena.half_height / cell)))
        x0 = -arena.half_width + cell * np.arange(self.nx)
        y0 = -arena.half_height + cell * np.arange(self.ny)
        r = self.reach

        def table(cx, cy, ex, ey):
            ox = (x0[:, None] - r < cx + ex) & (x0[:, None] + cell + r > cx - ex)  # (nx, m)
            oy = (y0[:, None] - r < cy + ey) & (y0[:, None] + cell + r > cy - ey)  # (ny, m)
            return (ox[:, None, :] & oy[None, :, :]).reshape(self.nx * self.ny, -1)

        b, d = arena.boxes, arena.discs
        self.boxes = self._lists(table(b[:, 0], b[:, 1], b[:, 2], b[:, 3]))
        self.discs = self._lists(table(d[:, 0], d[:, 1], d[:, 2], d[:, 2]))

    @staticmethod
    def _lists(mask):
        """Per cell the candidate obstacle indices, padded with -1: (n_cells, k_max)."""
        k = max(1, int(mask.sum(axis=1).max(initial=0)))
        out = np.full((mask.shape[0], k), -1, dtype=np.int64)
        for i, row in enumerate(mask):
            idx = np.flatnonzero(row)
            out[i, :len(idx)] = idx
        return out

    def pairs(self, table, cells):
        """(robot, obstacle) candidate pairs of robots in ``cells`` from a cell table."""
        cand = table[cells]
        ri, col = (cand >= 0).nonzero()
        return ri, cand[ri, col]

    def cells(self, x, y):
        a = self.arena
        ix = ((x + a.half_width) * (1.0 / self.cell)).astype(np.int64)
        iy = ((y + a.half_height) * (1.0 / self.cell)).astype(np.int64)
        np.maximum(ix, 0, out=ix)
        np.minimum(ix, self.nx - 1, out=ix)
        np.maximum(iy, 0, out=iy)
        np.minimum(iy, self.ny - 1, out=iy)
        return ix * self.ny + iy


class Contacts(NamedTuple):
    """Contacts of one step (all 1-D arrays of length n_contacts).

    ``robot`` index, world normal ``(nx, ny)`` pointing from the obstacle to the robot,
    offset ``(rx, ry)`` from the robot's centre of mass to the contact point on the robot,
    and ``gap`` (negative: penetration depth).
    """

    robot: np.ndarray
    nx: np.ndarray
    ny: np.ndarray
    rx: np.ndarray
    ry: np.ndarray
    gap: np.ndarray

    @property
    def size(self) -> int:
        return len(self.robot)


def _empty() -> Contacts:
    z = np.zeros(0)
    return Contacts(np.zeros(0, dtype=np.int64), z, z, z, z, z)


def _segment_contacts(ax, ay, bx, by, cx, cy, extra_r, rad, margin):
    """Points (cx, cy) against segments A-B (all broadcast together): the closest point q
    of the segment, the offset d = q - c, its length, the gap, and whether the point lies
    within the margin of the segment's interior."""
    ex, ey = bx - ax, by - ay
    t = ((cx - ax) * ex + (cy - ay) * ey) / (ex * ex + ey * ey)
    qx = ax + t * ex
    qy = ay + t * ey
    dx, dy = qx - cx, qy - cy
    dist = np.hypot(dx, dy)
    gap = dist - rad - extra_r
    keep = (gap < margin) & (t > 0.0) & (t < 1.0) & (dist > 1e-12)
    return keep, qx, qy, dx, dy, dist, gap


def _box_sdf(dx, dy, hx, hy):
    """Signed distance to an axis-aligned box of half sides (hx, hy) at offset (dx, dy)."""
    qx = np.abs(dx) - hx
    qy = np.abs(dy) - hy
    return np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0)) + np.minimum(
        np.maximum(qx, qy), 0.0)


def _box_normal(dx, dy, qx, qy, ox, oy, dist):
    """The outward normal of :func:`~.geometry.box_signed_distance` from its intermediate
    values (offset d, q = |d| - h, o = max(q, 0), dist = hypot(o)), bit for bit."""
    nx = np.where(dx >= 0, ox, -ox)  # = sign(dx) * ox
    ny = np.where(dy >= 0, oy, -oy)
    inside = dist == 0.0  # = (qx <= 0) & (qy <= 0)
    if inside.any():
        x_face = qx >= qy
        sx = np.where(dx >= 0, 1.0, -1.0)
        sy = np.where(dy >= 0, 1.0, -1.0)
        dist = np.where(inside, 1.0, dist)
        nx /= dist
        ny /= dist
        nx[inside] = np.where(x_face, sx, 0.0)[inside]
        ny[inside] = np.where(x_face, 0.0, sy)[inside]
    else:
        nx /= dist
        ny /= dist
    return nx, ny


def _points(x, y, cos, sin, pts, rows):
    """World positions (len(rows), npt) of the collision points of robots ``rows``."""
    xr, yr = x.take(rows)[:, None], y.take(rows)[:, None]
    cr, sr = cos.take(rows)[:, None], sin.take(rows)[:, None]
    return xr + cr * pts[:, 0] - sr * pts[:, 1], yr + sr * pts[:, 0] + cr * pts[:, 1]


_SEG_HALF: dict = {}


def _seg_half(pts) -> float:
    """Largest distance of the capsule's segment ends (rows 0-1 of pts) from the centre of
    mass (cached per shape)."""
    key = pts[:2].tobytes()
    v = _SEG_HALF.get(key)
    if v is None:
        v = _SEG_HALF[key] = float(np.max(np.hypot(pts[:2, 0], pts[:2, 1])))
    return v


def detect(x, y, cos, sin, pts, radii, arena, margin, bounding_radius, grid=None) -> Contacts:
    """All contacts with gap < ``margin`` of robots with centres of mass (x, y) (n,).

    ``pts`` (4, 2) and ``radii`` (4,) are the body-frame collision points (rows 0-1: the
    capsule's segment ends, 2-3: the wheels); ``arena`` an :class:`Arena`; ``grid`` an
    optional :class:`Grid` of the same arena with reach >= bounding_radius + margin.
    Contacts come in this order: walls, box points, box corners, disc points, discs
    against the segment (the compiled :mod:`._kcontacts` keeps it, robot by robot).
    """
    reach = bounding_radius + margin
    out = []
    _wall_contacts(out, x, y, cos, sin, pts, radii, arena, margin, reach)
    cells = grid.cells(x, y) if grid is not None else None
    # the segment's points lie within seg_half of the centre of mass
    seg_reach = _seg_half(pts) + radii[0] + margin
    if len(arena.boxes):
        _box_contacts(out, x, y, cos, sin, pts, radii, arena.boxes, margin, reach, seg_reach,
                      grid, cells)
    if len(arena.discs):
        _disc_contacts(out, x, y, cos, sin, pts, radii, arena.discs, margin, reach, grid,
                       cells)
    if not out:
        return _empty()
    if len(out) == 1:
        return Contacts(*out[0])
    return Contacts(*(np.concatenate(parts) for parts in zip(*out, strict=True)))


def _wall_contacts(out, x, y, cos, sin, pts, radii, arena, margin, reach):
    """Points against the inner faces of the rectangle, normals into the floor (robots
    near them), appended to ``out``."""
    hw, hh = arena.half_width, arena.half_height
    wr = ((np.abs(x) > hw - reach) | (np.abs(y) > hh - reach)).nonzero()[0]
    if not len(wr):
        return
    qx, qy = _points(x, y, cos, sin, pts, wr)
    gaps = np.empty((len(wr), 4, 4))  # (n_near, 4 points, 4 walls of _WALL_N)
    for k, (q, h) in enumerate(((qx, hw), (qy, hh))):
        g = gaps[..., 2 * k]  # the wall at +h
        np.subtract(h, q, out=g)
        g -= radii
        g = gaps[..., 2 * k + 1]  # the wall at -h
        np.subtract(q, radii, out=g)
        g += h
    k, pi, wi = (gaps < margin).nonzero()
    if len(k):
        ri = wr[k]
        nx, ny = _WALL_N[wi, 0], _WALL_N[wi, 1]
        r = radii[pi]
        out.append((ri, nx, ny, qx[k, pi] - nx * r - x[ri], qy[k, pi] - ny * r - y[ri],
                    gaps[k, pi, wi]))


def _box_contacts(out, x, y, cos, sin, pts, radii, boxes, margin, reach, seg_reach, grid,
                  cells):
    """Points against boxes, then box corners against the capsule's segment."""
    if grid is None:
        ri, bj = np.ones((len(x), len(boxes)), dtype=bool).nonzero()
    else:
        ri, bj = grid.pairs(grid.boxes, cells)
    # exact pair test: the centre of mass within reach of the box
    b = boxes.take(bj, axis=0)
    keep = (_box_sdf(x.take(ri) - b[:, 0], y.take(ri) - b[:, 1], b[:, 2], b[:, 3])
            < reach).nonzero()[0]
    if not len(keep):
        return
    ri, b = ri.take(keep), b.take(keep, axis=0)
    bx, by, hx, hy = (b[:, i, None] for i in range(4))
    px, py = _points(x, y, cos, sin, pts, ri)  # (P, npt)
    _box_point_contacts(out, x, y, px, py, radii, bx, by, hx, hy, ri, margin)
    _corner_contacts(out, x, y, px, py, radii[0], bx, by, hx, hy, ri, margin, seg_reach,
                     len(pts))


def _box_point_contacts(out, x, y, px, py, radii, bx, by, hx, hy, ri, margin):
    """Narrow phase of the points: the signed distance of box_signed_distance."""
    dx = px - bx
    dy = py - by
    qx = np.abs(dx)
    qx -= hx
    qy = np.abs(dy)
    qy -= hy
    ox = np.maximum(qx, 0.0)
    oy = np.maximum(qy, 0.0)
    dist = np.hypot(ox, oy)
    gap = np.maximum(qx, qy)
    np.minimum(gap, 0.0, out=gap)
    np.add(dist, gap, out=gap)
    gap -= radii
    f = (gap < margin).ravel().nonzero()[0]  # flat (pair, point) indices
    if len(f):
        k, p = np.divmod(f, px.shape[1])
        rr = ri.take(k)
        cnx, cny = _box_normal(dx.take(f), dy.take(f), qx.take(f), qy.take(f),
                               ox.take(f), oy.take(f), dist.take(f))
        rp = radii.take(p)
        out.append((rr, cnx, cny, px.take(f) - cnx * rp - x.take(rr),
                    py.take(f) - cny * rp - y.take(rr), gap.take(f)))


def _corner_contacts(out, x, y, px, py, seg_r, bx, by, hx, hy, ri, margin, seg_reach, npt):
    """Box corners against the body segment, for corners within its reach."""
    cx = bx + _CORNERS[:, 0] * hx  # (P, 4)
    cy = by + _CORNERS[:, 1] * hy
    f = ((cx - x.take(ri)[:, None]) ** 2 + (cy - y.take(ri)[:, None]) ** 2
         < seg_reach * seg_reach).ravel().nonzero()[0]
    if not len(f):
        return
    k, c = np.divmod(f, 4)
    rr = ri.take(k)
    i0 = k * npt
    i1 = i0 + 1
    keep, qx, qy, dx, dy, d, gap = _segment_contacts(
        px.take(i0), py.take(i0), px.take(i1), py.take(i1), cx.take(f),
        cy.take(f), 0.0, seg_r, margin)
    # only corners touched from their outward quadrant (else a face or an end)
    keep &= (dx * _CORNERS_X.take(c) >= 0) & (dy * _CORNERS_Y.take(c) >= 0)
    j = keep.nonzero()[0]
    if len(j):
        rr = rr.take(j)
        dj = d.take(j)
        cnx, cny = dx.take(j) / dj, dy.take(j) / dj
        out.append((rr, cnx, cny, qx.take(j) - cnx * seg_r - x.take(rr),
                    qy.take(j) - cny * seg_r - y.take(rr), gap.take(j)))


def _disc_contacts(out, x, y, cos, sin, pts, radii, discs, margin, reach, grid, cells):
    """Points against discs, then discs against the capsule's segment."""
    if grid is None:
        ri, dj = np.nonzero(np.hypot(x[:, None] - discs[:, 0], y[:, None] - discs[:, 1])
                            < discs[:, 2] + reach)
    else:
        ri, dj = grid.pairs(grid.discs, cells)
        keep = np.hypot(x[ri] - discs[dj, 0], y[ri] - discs[dj, 1]) < discs[dj, 2] + reach
        ri, dj = ri[keep], dj[keep]
    if not len(ri):
        return
    d = discs[dj]
    px, py = _points(x, y, cos, sin, pts, ri)  # (P, npt)
    dx = px - d[:, 0, None]
    dy = py - d[:, 1, None]
    dist = np.hypot(dx, dy)
    gap = dist - radii - d[:, 2, None]
    k, p = np.nonzero((gap < margin) & (dist > 1e-12))
    if len(k):
        rr = ri[k]
        cnx, cny = dx[k, p] / dist[k, p], dy[k, p] / dist[k, p]
        out.append((rr, cnx, cny, px[k, p] - cnx * radii[p] - x[rr],
                    py[k, p] - cny * radii[p] - y[rr], gap[k, p]))
    seg_r = radii[0]
    keep, qx, qy, dx, dy, dd, gap = _segment_contacts(
        px[:, 0, None], py[:, 0, None], px[:, 1, None], py[:, 1, None],
        d[:, 0, None], d[:, 1, None], d[:, 2, None], seg_r, margin)
    k, c = np.nonzero(keep)
    if len(k):
        rr = ri[k]
        cnx, cny = dx[k, c] / dd[k, c], dy[k, c] / dd[k, c]
        out.append((rr, cnx, cny, qx[k, c] - cnx * seg_r - x[rr],
                    qy[k, c] - cny * seg_r - y[rr], gap[k, c]))


def min_gap(x, y, cos, sin, pts, radii, arena, bounding_radius):
    """Smallest gap (n,) of each robot's shape to any wall or obstacle (large if none near)."""
    c = detect(np.atleast_1d(x), np.atleast_1d(y), np.atleast_1d(cos), np.atleast_1d(sin),
               pts, radii, arena, 1.0, bounding_radius)
    g = np.full(len(np.atleast_1d(x)), np.inf)
    np.minimum.at(g, c.robot, c.gap)
    return g
