"""The arena of the embodied experiment (Sec. 4, Fig. 2): walls and static obstacles.

The floor is the inner rectangle ``[-half_width, half_width] x [-half_height, half_height]``
bounded by walls (of thickness ``wall_thickness``, outside the floor); static obstacles
are axis-aligned boxes ``(cx, cy, hx, hy)`` (centre, half sides) and discs ``(cx, cy, r)``.
:meth:`Arena.paper` is the layout of the lpzrobots simulation the paper ran (Sec. 4 and
Fig. 2; lpzrobots is its ref. [18], the example ``entropy/main.cpp``): inner side
18, walls 0.2 thick, 16 boxes of side 1.5 on the 4 x 4 grid x in {-6, -2, 2, 6},
y in {-5, -1, 3, 7}, start (-5, 5).

The grid is not centred in y (y from -5.75 to 7.75 in a floor from -9 to 9): that is how
the source reads, and the start (-5, 5) lies in the free corridor between the boxes
centred at (-6, 3), (-6, 7), (-2, 3), (-2, 7) (at least 1.27 from every box), so the
layout is used as read.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._validation import (
    as_finite_array,
    check_finite,
    check_int,
    check_memory,
    check_positive,
    renamed_argument,
)

__all__ = ["Arena", "box_signed_distance"]

#: largest floor half side and wall thickness accepted (lengths in metres; beyond this the
#: grid arithmetic of free_fraction and cell_index loses all precision)
MAX_SIZE = 1e6


def box_signed_distance(px, py, boxes):
    """Signed distance of points to axis-aligned boxes, with the outward normal.

    Parameters
    ----------
    px, py : ndarray, broadcastable with ``boxes[..., 0]``
        Point coordinates.
    boxes : ndarray (..., 4)
        ``(cx, cy, hx, hy)`` per box.

    Returns
    -------
    dist, nx, ny : ndarray
        Distance from the point to the box surface (negative inside) and the unit normal
        pointing from the box towards the point (for a point inside: towards the nearest
        face).
    """
    dx = px - boxes[..., 0]
    dy = py - boxes[..., 1]
    hx, hy = boxes[..., 2], boxes[..., 3]
    qx = np.abs(dx) - hx
    qy = np.abs(dy) - hy
    sx = np.where(dx >= 0, 1.0, -1.0)
    sy = np.where(dy >= 0, 1.0, -1.0)
    ox = np.maximum(qx, 0.0)
    oy = np.maximum(qy, 0.0)
    out = np.hypot(ox, oy)
    inside = (qx <= 0) & (qy <= 0)
    # outside: normal along the offset; inside: along the axis of the nearest face
    safe = np.where(out > 0, out, 1.0)
    x_face = qx >= qy
    nx = np.where(inside, np.where(x_face, sx, 0.0), sx * ox / safe)
    ny = np.where(inside, np.where(x_face, 0.0, sy), sy * oy / safe)
    dist = np.where(inside, np.maximum(qx, qy), out)
    return dist, nx, ny


def _rows(name, value, k):
    arr = as_finite_array(name, value)
    if arr.size == 0 and arr.ndim <= 1:  # [] or None-like: no obstacles of this kind
        return np.zeros((0, k))
    if arr.ndim != 2 or arr.shape[1] != k:
        raise ValueError(f"{name} must have shape (m, {k}), got shape {arr.shape}")
    return arr.copy()


@dataclasses.dataclass(frozen=True, eq=False)
class Arena:
    """A rectangular walled floor with static box and disc obstacles.

    Parameters
    ----------
    half_width, half_height : float > 0
        Half sides of the inner (free) rectangle, centred at the origin.
    boxes : array_like (m, 4), optional
        Axis-aligned boxes ``(cx, cy, hx, hy)``, half sides > 0.
    discs : array_like (k, 3), optional
        Discs ``(cx, cy, r)``, r > 0.
    start : (float, float)
        Default start of the robot's reference point (body centre); must lie on the floor
        outside every obstacle.
    wall_thickness : float > 0
        Thickness of the walls (for drawing; contacts use the inner faces).

    Raises
    ------
    ValueError
        Non-finite or non-positive sizes, a start outside the floor or inside an obstacle,
        or a floor entirely covered by obstacles (no free space).

    Examples
    --------
    >>> a = Arena.paper()
    >>> a.half_width, a.boxes.shape, a.start
    (9.0, (16, 4), (-5.0, 5.0))
    >>> round(a.clearance(-5.0, 5.0), 3)   # distance of the start to the nearest obstacle
    1.275
    """

    half_width: float = 9.0
    half_height: float = 9.0
    boxes: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 4)))
    discs: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 3)))
    start: tuple[float, float] = (0.0, 0.0)
    wall_thickness: float = 0.2

    def __post_init__(self):
        hw = _size("half_width", self.half_width)
        hh = _size("half_height", self.half_height)
        wt = _size("wall_thickness", self.wall_thickness)
        boxes = _rows("boxes", self.boxes, 4)
        discs = _rows("discs", self.discs, 3)
        bad = boxes[:, 2:].min(axis=1) <= 0
        if np.any(bad):
            raise ValueError(f"boxes must have half sides > 0, got box {boxes[bad][0]}")
        bad = discs[:, 2] <= 0
        if np.any(bad):
            raise ValueError(f"discs must have radius > 0, got disc {discs[bad][0]}")
        start = as_finite_array("start", self.start) if np.ndim(self.start) else None
        if start is None or start.shape != (2,):
            raise ValueError(f"start must be a point (x, y), got {self.start!r}")
        for name, v in (("half_width", hw), ("half_height", hh), ("wall_thickness", wt)):
            object.__setattr__(self, name, v)
        boxes.setflags(write=False)
        discs.setflags(write=False)
        object.__setattr__(self, "boxes", boxes)
        object.__setattr__(self, "discs", discs)
        object.__setattr__(self, "start", (float(start[0]), float(start[1])))
        if self.free_fraction() == 0.0:
            raise ValueError("arena has no free space: the obstacles cover the whole floor")
        sx, sy = self.start
        if not (abs(sx) < hw and abs(sy) < hh):
            raise ValueError(f"start {self.start} is outside the arena floor "
                             f"[-{hw}, {hw}] x [-{hh}, {hh}]")
        hit = self.obstacle_at(sx, sy)
        if hit is not None:
            raise ValueError(f"start {self.start} is inside obstacle {hit}")

    # ------------------------------------------------------------------ layouts
    @classmethod
    def paper(cls) -> Arena:
        """The paper's layout (Sec. 4, Fig. 2; lpzrobots ``entropy/main.cpp``, ref. [18])."""
        xs = np.array([-6.0, -2.0, 2.0, 6.0])
        ys = np.array([-5.0, -1.0, 3.0, 7.0])
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        boxes = np.stack([gx.ravel(), gy.ravel(), np.full(16, 0.75), np.full(16, 0.75)], 1)
        return cls(9.0, 9.0, boxes, np.zeros((0, 3)), (-5.0, 5.0), 0.2)

    @classmethod
    def empty(cls, half_side: float = 9.0, start=(0.0, 0.0)) -> Arena:
        """A walled square floor without obstacles."""
        half_side = _size("half_side", half_side)
        return cls(half_side, half_side, np.zeros((0, 4)), np.zeros((0, 3)), start)

    def mirrored(self) -> Arena:
        """The arena mirrored at the y axis (x -> -x), obstacles in the same order."""
        b = self.boxes.copy()
        b[:, 0] *= -1
        d = self.discs.copy()
        d[:, 0] *= -1
        return Arena(self.half_width, self.half_height, b, d,
                     (-self.start[0], self.start[1]), self.wall_thickness)

    # ------------------------------------------------------------------ queries
    @property
    def n_obstacles(self) -> int:
        return len(self.boxes) + len(self.discs)

    def obstacle_distance(self, x, y):
        """Signed distance of points to the nearest obstacle or wall face (negative inside).

        ``x``, ``y`` broadcast together; returns an array of their shape (inf-free: the walls
        bound it).
        """
        x = as_finite_array("x", x)
        y = as_finite_array("y", y)
        d = np.minimum(np.minimum(self.half_width - x, self.half_width + x),
                       np.minimum(self.half_height - y, self.half_height + y))
        if len(self.boxes):
            db, _, _ = box_signed_distance(x[..., None], y[..., None], self.boxes)
            d = np.minimum(d, db.min(axis=-1))
        if len(self.discs):
            dd = np.hypot(x[..., None] - self.discs[:, 0],
                          y[..., None] - self.discs[:, 1]) - self.discs[:, 2]
            d = np.minimum(d, dd.min(axis=-1))
        return d

    def clearance(self, x: float, y: float) -> float:
        """Distance of the point (x, y) to the nearest obstacle or wall (negative inside)."""
        return float(self.obstacle_distance(check_finite("x", x), check_finite("y", y)))

    def obstacle_at(self, x: float, y: float) -> str | None:
        """Name of the obstacle containing the point (``"box 3 at (-6, 3)"``) or None."""
        x, y = check_finite("x", x), check_finite("y", y)
        if len(self.boxes):
            db, _, _ = box_signed_distance(float(x), float(y), self.boxes)
            i = int(np.argmin(db))
            if db[i] < 0:
                b = self.boxes[i]
                return f"box {i} at ({b[0]:g}, {b[1]:g}) with half sides ({b[2]:g}, {b[3]:g})"
        if len(self.discs):
            dd = np.hypot(x - self.discs[:, 0], y - self.discs[:, 1]) - self.discs[:, 2]
            i = int(np.argmin(dd))
            if dd[i] < 0:
                d = self.discs[i]
                return f"disc {i} at ({d[0]:g}, {d[1]:g}) with radius {d[2]:g}"
        return None

    def free_fraction(self, clearance: float = 0.0, resolution: int = 181) -> float:
        """Fraction of the floor (on a ``resolution`` x ``resolution`` grid of cell centres)
        farther than ``clearance`` from every obstacle and wall."""
        clearance = check_finite("clearance", clearance)
        resolution = check_int("resolution", resolution, minimum=1)
        # obstacle_distance holds a few (resolution**2, obstacles) float temporaries
        check_memory("resolution**2", 8.0 * 6 * resolution**2 * (self.n_obstacles + 1),
                     alternative="a smaller resolution")
        gx = (np.arange(resolution) + 0.5) / resolution * 2 * self.half_width - self.half_width
        gy = (np.arange(resolution) + 0.5) / resolution * 2 * self.half_height - self.half_height
        X, Y = np.meshgrid(gx, gy, indexing="ij")
        return float(np.mean(self.obstacle_distance(X, Y) > clearance))

    def cell_index(self, x, y, cells: int = 10, *, bins=None):
        """Flat index ``ix * cells + iy`` of the ``cells`` x ``cells`` floor cell of each
        point (edge-clamped), as used by the spatial entropy of Fig. 3 (``bins`` is the old
        name of ``cells``, up to 0.3)."""
        x, y = as_finite_array("x", x), as_finite_array("y", y)
        cells = renamed_argument("cells", cells, "bins", bins, 10)
        cells = check_int("cells", cells, minimum=1, maximum=2**31)  # cells**2 fits in int64
        ix = np.floor((np.asarray(x) + self.half_width) * (cells / (2 * self.half_width)))
        iy = np.floor((np.asarray(y) + self.half_height) * (cells / (2 * self.half_height)))
        ix = np.clip(ix, 0, cells - 1).astype(np.int64)
        iy = np.clip(iy, 0, cells - 1).astype(np.int64)
        return ix * cells + iy

    def __repr__(self) -> str:
        return (f"Arena(half_width={self.half_width:g}, half_height={self.half_height:g}, "
                f"{len(self.boxes)} boxes, {len(self.discs)} discs, start={self.start})")


def _size(name: str, value) -> float:
    """A floor size or wall thickness: finite, > 0 and at most :data:`MAX_SIZE`."""
    return check_positive(name, value, maximum=MAX_SIZE)
