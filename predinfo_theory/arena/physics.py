"""One physics step of many robots at once: servo, traction, friction, contacts.

Model (per robot, planar rigid body with centre-of-mass velocity, yaw rate and two wheel
spin rates; see :class:`~predinfo_theory.arena.robot.RobotParams`):

* **Servo.**  Each wheel's motor drives its spin rate towards the target ``y * max_rate``
  with a torque capped at ``max_torque`` (ODE's velocity motor with ``fMax``): a
  velocity-level constraint whose impulse is clipped at ``max_torque * dt``.
* **Traction.**  The ground pushes each wheel along the heading with a force that makes the
  contact point roll (ground speed of the wheel centre = r * spin) but is Coulomb-limited at
  ``mu * N`` (N the wheel's share of the weight), so a wheel can slip: spin and ground speed
  then differ.  Sideways, the wheels' friction (bounded by ``2 mu N`` for the pair) keeps the
  axle from drifting.  With ``wheel_slip`` > 0 the traction is soft (slip velocity
  proportional to the force, ODE's ``dContactSlip``).
* **Contacts.**  Frictionless normal impulses with restitution at the body and the wheels
  against walls and obstacles, with moment arms, as speculative contacts (no gap is closed
  faster than gap / dt), followed by a position projection of the remaining penetration.

All constraints are velocity-level and solved implicitly (projected Gauss-Seidel with
accumulated, clipped impulses; the servo + traction of a wheel is solved *exactly* as one
monotone piecewise-linear equation), so the stiff servo and traction are stable at the
paper's dt = 0.01 without substeps.  Positions follow by semi-implicit Euler, then a
split-impulse projection (translation and rotation) removes penetration beyond ``slop``.

Everything is vectorised over robots.  Contacts are processed in Gauss-Seidel levels:
level k holds the k-th deepest contact of every robot that has one, so a level updates
distinct robots in parallel.  Speculative contacts that cannot close within the step are
dropped first.  Sweep counts are fixed, so robot i's result never depends on the others.
This numpy form is the test reference of one step of the compiled :mod:`._kstep` (which
:class:`.world.World` and :func:`.run.run` use); its velocity solver is :mod:`.solver`.

May import: numpy, :mod:`.contacts`, :mod:`.levels`, :mod:`.solver`.
"""

from __future__ import annotations

from functools import partial

import numpy as np

from .contacts import Grid, detect
from .levels import dot3, level_plan, level_views
from .solver import ARRAY_OPS, WheelRoot, solve, spin_after, sweep_rows

__all__ = ["State", "step"]


#: columns of :attr:`State.S` (the row of robot i is what the compiled step works on)
_COLUMNS = {"x": 0, "y": 1, "theta": 2, "vx": 3, "vy": 4, "omega": 5, "penetration": 8}


def _column(name, j):
    def get(self):
        return self.S[:, j]

    def put(self, value):
        self.S[:, j] = value

    return property(get, put, doc=f"{name} of every robot (a view of column {j} of S)")


class State:
    """Mutable state of ``n`` robots (centre-of-mass frame); all arrays float64.

    ``x, y`` centre of mass, ``theta`` heading, ``vx, vy`` velocity, ``omega`` yaw rate
    (n,), ``spin`` wheel rates (n, 2) in rad/s (left, right), ``penetration`` (n,): views of
    the columns of one array ``S`` (n, 9) = (x, y, theta, vx, vy, omega, spin_left,
    spin_right, penetration), the rows the compiled step (:mod:`._kstep`) works on;
    ``in_contact`` (n,) bool.
    """

    __slots__ = ("S", "in_contact", "n_contacts")

    def __init__(self, x, y, theta):
        n = len(x)
        self.S = np.zeros((n, 9))
        self.S[:, 0] = np.asarray(x, dtype=float)
        self.S[:, 1] = np.asarray(y, dtype=float)
        self.S[:, 2] = np.asarray(theta, dtype=float)
        self.in_contact = np.zeros(n, dtype=bool)
        self.n_contacts = 0

    for _name, _j in _COLUMNS.items():
        locals()[_name] = _column(_name, _j)
    del _name, _j

    @property
    def spin(self):
        """Wheel rates (n, 2) (a view of columns 6-7 of S)."""
        return self.S[:, 6:8]

    @spin.setter
    def spin(self, value):
        self.S[:, 6:8] = value

    def copy(self) -> State:
        s = State(self.x, self.y, self.theta)
        s.S[:] = self.S
        s.in_contact[:] = self.in_contact
        return s


#: attributes of :class:`Constants` copied from :class:`.robot.RobotParams` as they are
_COPIED = {"M": "mass", "I": "inertia", "Iw": "wheel_inertia", "R": "wheel_radius",
           "s": "half_track", "a": "axle_x", "bounding": "bounding_radius",
           "e": "restitution", "v_bounce": "bounce_threshold", "margin": "contact_margin",
           "slop": "slop", "beta": "correction", "iterations": "iterations",
           "contact_sweeps": "contact_sweeps", "position_sweeps": "position_sweeps"}


class Constants:
    """Per-parameter constants of the step (computed once per World): the fields of
    :data:`_COPIED` under their short names, and the derived quantities below."""

    def __init__(self, params, dt):
        p = params
        self.dt = dt
        for name, field in _COPIED.items():
            setattr(self, name, getattr(p, field))
        self.k_wheel = 1.0 / self.M + self.s ** 2 / self.I  # own forward inverse mass
        self.k_lat = 1.0 / self.M + self.a ** 2 / self.I
        self.ik_lat = 1.0 / self.k_lat
        self.gamma = p.wheel_slip / dt
        self.Tm = p.max_torque * dt  # servo impulse cap
        self.Pm = p.mu * p.wheel_normal_force * dt  # traction impulse cap per wheel
        self.Qm = 2 * self.Pm  # lateral impulse cap (both wheels)
        self.minv = np.array([1.0 / self.M, 1.0 / self.M, 1.0 / self.I])
        self.iM, self.iI = 1.0 / self.M, 1.0 / self.I
        self.pts, self.radii = p.points()
        self.grid = None
        self.work = None
        # bound of the change of a contact point's normal speed by traction in one step
        self.dv_traction = (2 * self.Pm + self.Qm) / self.M + (
            2 * self.s * self.Pm + abs(self.a) * self.Qm) / self.I * self.bounding
        self.dv_factor = 2.0 * (1.0 + self.e)


class _Work:
    """Preallocated work array of the body-frame velocities for ``n`` robots."""

    def __init__(self, n):
        self.n = n
        self.x = np.empty(n)


def step(st: State, target, K: Constants, arena) -> None:
    """Advance every robot of ``st`` by ``K.dt`` in place; ``target`` (n, 2) wheel rates.

    Internally the velocities are stored by rows, V (3, n) = [u (forward), w (left),
    omega], with the robots in contact first (:func:`level_plan`); every operation is
    the same floating-point operation on the same operands as in the row-per-robot form.
    The numpy reference of the compiled :func:`._kstep.step_one` (tested step by step).
    """
    c, s = np.cos(st.theta), np.sin(st.theta)
    if K.grid is None or K.grid.arena is not arena:
        K.grid = Grid(arena, K.bounding + K.margin)
    con = detect(st.x, st.y, c, s, K.pts, K.radii, arena, K.margin, K.bounding, K.grid)
    n = len(c)
    W = K.work
    if W is None or W.n != n:
        W = K.work = _Work(n)
    V = _body_velocities(st, c, s, W)
    spin0, target = st.spin.T, target.T
    cp = _contact_plan(con, V, c, s, K, n) if con.size else None
    if cp is not None:  # solve with the robots reordered: those in contact first
        V = V.take(cp.perm, axis=1)
        spin0 = st.spin.take(cp.perm, axis=0).T
        target = target.T.take(cp.perm, axis=0).T
    P = _solve_velocities(V, spin0, target, K, cp)
    spin = spin_after(P, spin0, target, K.Tm, K.Iw, K.R)
    Vp = V
    if cp is not None:  # back to the robots' order
        V = V.take(cp.iperm, axis=1)
        st.spin = spin.T.take(cp.iperm, axis=0)
    else:
        st.spin = np.ascontiguousarray(spin.T)
    _integrate(st, V, c, s, K.dt)
    st.in_contact[:] = False
    st.penetration[:] = 0.0
    st.n_contacts = 0 if cp is None else len(cp.rob)
    if cp is not None:
        _project(st, cp, Vp, c, s, K)


def _body_velocities(st, c, s, W):
    """Body-frame velocities V (3, n) = [u (forward), w (left), omega]."""
    V = np.empty((3, len(c)))
    np.multiply(st.vx, c, out=V[0])
    V[0] += np.multiply(st.vy, s, out=W.x)
    np.multiply(st.vy, c, out=V[1])
    V[1] -= np.multiply(st.vx, s, out=W.x)
    V[2] = st.omega
    return V


class _Plan:
    """The kept contacts of a step in level order and the robots' solve order."""

    __slots__ = ("rob", "gap", "J", "Jm", "ikl", "tgt", "lam", "levels", "sizes", "loc",
                 "ur", "perm", "iperm")


def _contact_plan(con, V, c, s, K, n):
    """Jacobians of the contacts, the speculative ones that cannot close dropped, the rest
    in Gauss-Seidel levels (:func:`level_plan`) with their targets; None if none is left."""
    dt = K.dt
    rob, gap = con.robot, con.gap
    cr, sr = c.take(rob), s.take(rob)
    J = np.empty((3, con.size))  # body-frame Jacobian of the normal velocity
    J[0] = con.nx * cr + con.ny * sr
    J[1] = con.ny * cr - con.nx * sr
    ru = con.rx * cr + con.ry * sr
    rw = con.ry * cr - con.rx * sr
    J[2] = ru * J[1] - rw * J[0]
    p = V.take(rob, axis=1)
    p *= J
    vn0 = p[0] + p[1]
    vn0 += p[2]
    # drop speculative contacts that cannot close within the step: the traction can
    # change a contact point's speed by at most K.dv_traction, the other contacts of the
    # robot by at most 2 (1 + e) times its largest point speed
    speed = np.hypot(V[0], V[1]) + np.abs(V[2]) * K.bounding
    reach = (np.maximum(-vn0, 0.0) + K.dv_traction + K.dv_factor * speed.take(rob)) * dt
    keep = (gap < reach + K.slop).nonzero()[0]
    if not len(keep):
        return None
    cp = _Plan()
    sel, cp.ur, cp.sizes, cp.loc = level_plan(rob.take(keep), gap.take(keep), n == 1)
    sel = keep.take(sel)
    cp.rob, cp.gap, cp.J, vn0 = rob.take(sel), gap.take(sel), J.take(sel, axis=1), vn0.take(sel)
    cp.Jm = cp.J * K.minv[:, None]
    cp.ikl = 1.0 / dot3(cp.J, cp.Jm)
    hits = cp.gap + vn0 * dt < 1e-3  # the gap closes within this step
    bounce = hits & (vn0 < -K.v_bounce)
    cp.tgt = np.where(bounce, -K.e * vn0, -np.maximum(cp.gap, 0.0) / dt)
    cp.lam = np.zeros(len(sel))
    cp.levels = level_views(cp.sizes, cp.J, cp.Jm, cp.ikl, cp.tgt, cp.lam)
    rest = np.ones(n, dtype=bool)
    rest[cp.ur] = False
    cp.perm = np.concatenate((cp.ur, rest.nonzero()[0]))
    cp.iperm = np.empty(n, dtype=np.int64)
    cp.iperm[cp.perm] = np.arange(n)
    return cp


def _solve_velocities(V, spin0, target, K, cp):
    """The velocity solver (see .solver) on numpy rows; ``V`` updated in place; returns the
    traction impulses P (2, n)."""
    root = WheelRoot(spin0, target, K.k_wheel + K.gamma, K.Tm, K.Iw, K.R)
    P0, P1, _ = solve(V, root, K, ARRAY_OPS,
                      partial(sweep_rows, levels=cp.levels) if cp is not None else None)
    return np.stack((P0, P1))


def _integrate(st, V, c, s, dt):
    """World-frame velocities from V and the semi-implicit Euler position update."""
    u, w, om = V
    st.vx = u * c - w * s
    st.vy = u * s + w * c
    st.omega = om.copy()
    st.x += st.vx * dt
    st.y += st.vy * dt
    st.theta += om * dt


def _project(st, cp, Vp, c, s, K):
    """Contact flags, penetration, and the position projection of the excess penetration:
    pseudo-velocity (split impulse) Gauss-Seidel on the same Jacobians, so wedged robots
    can also turn out (``Vp`` the solved velocities in the solve order)."""
    rob, nc = cp.rob, len(cp.rob)
    gap_after = cp.gap + dot3(Vp.take(cp.loc, axis=1), cp.J) * K.dt
    st.in_contact[rob[(cp.lam > 0) | (gap_after < 1e-3)]] = True
    np.maximum.at(st.penetration, rob, -cp.gap)
    need = K.beta * np.maximum(-K.slop - gap_after, 0.0)
    if not (need > 0).any():
        return
    X = np.zeros((3, len(cp.ur)))
    psweep = partial(sweep_rows, levels=level_views(cp.sizes, cp.J, cp.Jm, cp.ikl, need,
                                                    np.zeros(nc)))
    for _ in range(K.position_sweeps):
        psweep(X)
    ur = cp.ur
    cu, su = c.take(ur), s.take(ur)
    st.x[ur] += X[0] * cu - X[1] * su
    st.y[ur] += X[0] * su + X[1] * cu
    st.theta[ur] += X[2]
