"""The same robot and arena in pymunk (Chipmunk2D): an independent engine for cross-checks.

Optional: imports ``pymunk`` (a test-only dependency) when used.  The twin builds the
arena's walls and obstacles as static pymunk shapes and each robot as one pymunk body
with the same collision shape as :mod:`~predinfo_theory.arena.contacts` (a
``pymunk.Segment`` with radius for the capsule body, two ``pymunk.Circle`` wheels),
the same mass, inertia and restitution, frictionless against the scene.  Robots do not
collide with each other (each robot has its own pymunk space).

The wheels are not a pymunk feature: each step, per robot in Python, the twin computes the
servo + traction + lateral-friction impulses with the same per-wheel model as
:mod:`~predinfo_theory.arena.physics` (without contacts) and applies them to the pymunk body
as impulses at the wheel contact points; Chipmunk then integrates and resolves the
contacts with its own solver.  So the two engines share the wheel model but not the
rigid-body integration nor the contact handling.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import renamed_argument
from .geometry import Arena
from .robot import RobotParams

__all__ = ["PymunkTwin"]


def _wheel(g0, spin0, target, K, Tm, Iw, R, Pm):
    """Scalar twin of :func:`.solver._wheel_solve`."""
    base = Iw * (spin0 - target)
    P_lo = (base - Tm) / R
    P_hi = (base + Tm) / R
    free = g0 - R * target
    kk = K + R * R / Iw
    if free + K * P_lo > 0:
        P = (R * spin0 - R * Tm / Iw - g0) / kk
    elif free + K * P_hi < 0:
        P = (R * spin0 + R * Tm / Iw - g0) / kk
    else:
        P = -free / K
    P = min(max(P, -Pm), Pm)
    mid = spin0 - R / Iw * P
    return P, min(max(target, mid - Tm / Iw), mid + Tm / Iw)


class PymunkTwin:
    """``n_chains`` robots in a pymunk space (same contract as :class:`World`, no rng).

    Parameters
    ----------
    arena : Arena, optional
    n_chains : int
    params : RobotParams, optional
    start : array_like (n_chains, 3)
        Body-centre poses.
    dt : float
    wheels : bool, default True
        False: no servo and no traction (a gliding body, for collision checks).
    solver_iterations : int
        Chipmunk's iteration count.
    """

    def __init__(self, arena=None, n_chains=1, *, params=None, start=None, dt=0.01,
                 wheels=True, solver_iterations=20, n_robots=None):
        n_chains = renamed_argument("n_chains", n_chains, "n_robots", n_robots, 1)
        import pymunk

        self.pymunk = pymunk
        self.arena = Arena.paper() if arena is None else arena
        self.params = p = RobotParams() if params is None else params
        self.dt = float(dt)
        self.wheels = wheels
        a = self.arena
        start = np.broadcast_to(np.asarray(start if start is not None else
                                           [*a.start, 0.0], float), (n_chains, 3))
        pts, radii = p.points()
        self.spaces, self.bodies, self.spins = [], [], np.zeros((n_chains, 2))
        for x, y, th in start:
            space = pymunk.Space()  # one space per robot: robots never interact
            space.iterations = solver_iterations
            space.collision_slop = 1e-4
            space.add(*self._static_shapes(space.static_body))
            body = pymunk.Body(p.mass, p.inertia)
            off = p.com_offset
            body.position = (x + off * math.cos(th), y + off * math.sin(th))
            body.angle = th
            seg = pymunk.Segment(body, tuple(pts[0]), tuple(pts[1]), radii[0])
            wl = pymunk.Circle(body, radii[2], tuple(pts[2]))
            wr = pymunk.Circle(body, radii[3], tuple(pts[3]))
            for shape in (seg, wl, wr):
                shape.elasticity, shape.friction = p.restitution, 0.0
            space.add(body, seg, wl, wr)
            self.spaces.append(space)
            self.bodies.append(body)
        K = {}
        K["M"], K["I"], K["Iw"], K["R"] = p.mass, p.inertia, p.wheel_inertia, p.wheel_radius
        K["s"], K["a"] = p.half_track, p.axle_x
        K["kw"] = 1 / p.mass + p.half_track ** 2 / p.inertia
        K["kl"] = 1 / p.mass + p.axle_x ** 2 / p.inertia
        K["Tm"] = p.max_torque * self.dt
        K["Pm"] = p.mu * p.wheel_normal_force * self.dt
        self.K = K

    def _static_shapes(self, static):
        pymunk, a = self.pymunk, self.arena
        hw, hh, t = a.half_width, a.half_height, 1.0
        shapes = []
        for cx, cy, w, h in ((hw + t, 0, t, hh + 2 * t), (-hw - t, 0, t, hh + 2 * t),
                             (0, hh + t, hw + 2 * t, t), (0, -hh - t, hw + 2 * t, t)):
            shapes.append(pymunk.Poly(static, [(cx - w, cy - h), (cx + w, cy - h),
                                               (cx + w, cy + h), (cx - w, cy + h)]))
        for cx, cy, bx, by in a.boxes:
            shapes.append(pymunk.Poly(static, [(cx - bx, cy - by), (cx + bx, cy - by),
                                               (cx + bx, cy + by), (cx - bx, cy + by)]))
        for cx, cy, r in a.discs:
            shapes.append(pymunk.Circle(static, r, (cx, cy)))
        for shape in shapes:
            shape.elasticity, shape.friction = 1.0, 0.0  # restitution = the robot's
        return shapes

    def sense(self) -> np.ndarray:
        return self.spins / self.params.max_rate

    def step(self, y) -> None:
        """Motor values y (n_chains, 2): wheel impulses per robot (Python), then space.step."""
        y = np.asarray(y, float)
        if self.wheels:
            K = self.K
            M, Inert, Iw, R, s, a = K["M"], K["I"], K["Iw"], K["R"], K["s"], K["a"]
            kw, kl, Tm, Pm = K["kw"], K["kl"], K["Tm"], K["Pm"]
            rate = self.params.max_rate
            for i, body in enumerate(self.bodies):
                th = body.angle
                c, sn = math.cos(th), math.sin(th)
                vx, vy = body.velocity
                u, w, om = vx * c + vy * sn, vy * c - vx * sn, body.angular_velocity
                u0, w0, om0 = u, w, om
                t0, t1 = y[i, 0] * rate, y[i, 1] * rate
                s0, s1 = self.spins[i]
                P0 = P1 = Q = 0.0
                n0 = n1 = 0.0
                for _ in range(self.params.iterations):
                    g0, g1 = u - s * om, u + s * om
                    q0, n0 = _wheel(g0 - kw * P0, s0, t0, kw, Tm, Iw, R, Pm)
                    q1, n1 = _wheel(g1 - kw * P1, s1, t1, kw, Tm, Iw, R, Pm)
                    lat = w + a * om
                    qn = min(max(Q - lat / kl, -2 * Pm), 2 * Pm)
                    d0, d1, dq = q0 - P0, q1 - P1, qn - Q
                    P0, P1, Q = q0, q1, qn
                    u += (d0 + d1) / M
                    w += dq / M
                    om += (-s * d0 + s * d1 + a * dq) / Inert
                self.spins[i] = (n0, n1)
                du, dw = u - u0, w - w0
                body.velocity = (vx + du * c - dw * sn, vy + du * sn + dw * c)
                body.angular_velocity = om0 + (om - om0)
        for space in self.spaces:
            space.step(self.dt)

    @property
    def pose(self) -> np.ndarray:
        off = self.params.com_offset
        out = np.empty((len(self.bodies), 3))
        for i, b in enumerate(self.bodies):
            th = b.angle
            out[i] = (b.position.x - off * math.cos(th), b.position.y - off * math.sin(th),
                      math.atan2(math.sin(th), math.cos(th)))
        return out

    @property
    def velocity(self) -> np.ndarray:
        return np.array([[b.velocity.x, b.velocity.y, b.angular_velocity]
                         for b in self.bodies])

    def set_velocity(self, i: int, vx: float, vy: float, omega: float = 0.0) -> None:
        self.bodies[i].velocity = (vx, vy)
        self.bodies[i].angular_velocity = omega
