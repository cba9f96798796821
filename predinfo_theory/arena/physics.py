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
"""

from __future__ import annotations

import numpy as np

from .contacts import Grid, detect

__all__ = ["State", "step"]


class State:
    """Mutable state of ``n`` robots (centre-of-mass frame); all arrays float64.

    ``x, y`` centre of mass, ``theta`` heading, ``vx, vy`` velocity, ``omega`` yaw rate
    (n,), ``spin`` wheel rates (n, 2) in rad/s (left, right).
    """

    __slots__ = ("x", "y", "theta", "vx", "vy", "omega", "spin", "in_contact",
                 "penetration", "n_contacts")

    def __init__(self, x, y, theta):
        n = len(x)
        self.x = np.array(x, dtype=float)
        self.y = np.array(y, dtype=float)
        self.theta = np.array(theta, dtype=float)
        self.vx = np.zeros(n)
        self.vy = np.zeros(n)
        self.omega = np.zeros(n)
        self.spin = np.zeros((n, 2))
        self.in_contact = np.zeros(n, dtype=bool)
        self.penetration = np.zeros(n)
        self.n_contacts = 0

    def copy(self) -> State:
        s = State(self.x, self.y, self.theta)
        for name in ("vx", "vy", "omega", "spin", "in_contact", "penetration"):
            setattr(s, name, getattr(self, name).copy())
        return s


class Constants:
    """Per-parameter constants of the step (computed once per World)."""

    def __init__(self, params, dt):
        p = params
        self.dt = dt
        self.M = p.mass
        self.I = p.inertia
        self.Iw = p.wheel_inertia
        self.R = p.wheel_radius
        self.s = p.half_track
        self.a = p.axle_x
        self.S = np.array([p.half_track, -p.half_track])  # lateral position of wheels
        self.k_wheel = 1.0 / self.M + self.s ** 2 / self.I  # own forward inverse mass
        self.k_lat = 1.0 / self.M + self.a ** 2 / self.I
        self.ik_lat = 1.0 / self.k_lat
        self.gamma = p.wheel_slip / dt
        self.Tm = p.max_torque * dt  # servo impulse cap
        self.Pm = p.mu * p.wheel_normal_force * dt  # traction impulse cap per wheel
        self.Qm = 2 * self.Pm  # lateral impulse cap (both wheels)
        self.R2_Iw = self.R ** 2 / self.Iw
        self.minv = np.array([1.0 / self.M, 1.0 / self.M, 1.0 / self.I])
        self.iM, self.iI = 1.0 / self.M, 1.0 / self.I
        self.pts, self.radii = p.points()
        self.bounding = p.bounding_radius
        self.e = p.restitution
        self.v_bounce = p.bounce_threshold
        self.margin = p.contact_margin
        self.slop = p.slop
        self.beta = p.correction
        self.iterations = p.iterations
        self.contact_sweeps = p.contact_sweeps
        self.position_sweeps = p.position_sweeps
        self.grid = None
        # bound of the change of a contact point's normal speed by traction in one step
        self.dv_traction = (2 * self.Pm + self.Qm) / self.M + (
            2 * self.s * self.Pm + abs(self.a) * self.Qm) / self.I * self.bounding
        self.dv_factor = 2.0 * (1.0 + self.e)


def _wheel_solve(g0, spin0, target, K, Tm, Iw, R, R2_Iw, Pm):
    """Traction impulse P and new spin of each wheel, exactly, other impulses fixed.

    slip(P) = g0 + K P - R spin'(P) = 0 with spin'(P) = clip(target, spin0 - (Tm + R P)/Iw,
    spin0 + (Tm - R P)/Iw) (the servo reaches the target unless its impulse cap binds);
    slip is increasing in P, so the root is found piece by piece and clipped at +-Pm.
    (Reference form; :func:`step` uses the equivalent closed form of :class:`_WheelRoot`.)
    """
    base = Iw * (spin0 - target)
    P_lo = (base - Tm) / R  # below: servo saturated at -Tm
    P_hi = (base + Tm) / R  # above: servo saturated at +Tm
    free = g0 - R * target  # slip in the unsaturated piece at P = 0
    P_A = -free / K
    kk = K + R2_Iw
    P_B = (R * spin0 + R * Tm / Iw - g0) / kk
    P_C = (R * spin0 - R * Tm / Iw - g0) / kk
    P = np.where(free + K * P_lo > 0, P_C, np.where(free + K * P_hi < 0, P_B, P_A))
    P = np.minimum(np.maximum(P, -Pm), Pm)
    return P, spin_after(P, spin0, target, Tm, Iw, R)


def spin_after(P, spin0, target, Tm, Iw, R):
    """Wheel rate after the step given its traction impulse P (servo capped at Tm)."""
    mid = spin0 - (R / Iw) * P
    return np.minimum(np.maximum(target, mid - Tm / Iw), mid + Tm / Iw)


class _WheelRoot:
    """The root of :func:`_wheel_solve` as one clipped linear form in the current slip.

    With delta = target - spin0, e = g0 - R spin0 and z = e - delta (R + K Iw / R):
    P = (R delta - delta (R + K Iw/R) - clip(z, -t, t)) / K - (z - clip(z, -t, t)) / kk,
    t = K Tm / R, kk = K + R^2/Iw (the three pieces: servo free, saturated up or down),
    then clipped at +-Pm.  The delta terms are fixed within a step.
    """

    def __init__(self, spin0, target, K, Tm, Iw, R):
        delta = target - spin0
        h = delta * (R + K * Iw / R)
        self.Rspin0 = R * spin0
        self.h = h
        self.a = (R * delta - h) / K
        self.t = K * Tm / R
        self.iK = 1.0 / K
        self.ikk = 1.0 / (K + R * R / Iw)

    def __call__(self, g0, Pm):
        z = g0 - self.Rspin0 - self.h
        zc = np.minimum(np.maximum(z, -self.t), self.t)
        P = self.a - zc * self.iK - (z - zc) * self.ikk
        return np.minimum(np.maximum(P, -Pm), Pm)


def _level_order(robot, gap):
    """Order of the contacts in Gauss-Seidel levels: level k holds the k-th deepest contact
    of every robot that has one (so a level has distinct robots); returns the order and
    the [start, stop) bounds of the levels."""
    o1 = np.lexsort((gap, robot))
    r = robot[o1]
    n = len(r)
    starts = np.flatnonzero(np.r_[True, r[1:] != r[:-1]])
    rank = np.arange(n) - np.repeat(starts, np.diff(np.r_[starts, n]))
    o2 = np.argsort(rank, kind="stable")
    ends = np.cumsum(np.bincount(rank))
    return o1[o2], list(zip(np.r_[0, ends[:-1]].tolist(), ends.tolist(), strict=True))


def _levels(bounds, rob, J, Jm, ikl, tgt, lam):
    """Per level: views (robots, J, M^-1 J, 1 / (J M^-1 J), targets, impulses)."""
    return [(rob[a:b], J[a:b], Jm[a:b], ikl[a:b], tgt[a:b], lam[a:b]) for a, b in bounds]


def _sweep(X, levels) -> None:
    """One projected Gauss-Seidel sweep over contact levels (distinct robots per level):
    accumulated impulses lam >= 0 pushing J X up to the targets.  A fixed number of
    sweeps (no global convergence test), so robot i's result does not depend on the
    other robots."""
    for r, Jl, Jml, ikl, tl, lam in levels:
        vn = np.einsum("ij,ij->i", X[r], Jl)
        d = np.maximum(lam - (vn - tl) * ikl, 0.0) - lam
        X[r] += d[:, None] * Jml
        lam += d


def step(st: State, target, K: Constants, arena) -> None:
    """Advance every robot of ``st`` by ``K.dt`` in place; ``target`` (n, 2) wheel rates."""
    dt = K.dt
    c, s = np.cos(st.theta), np.sin(st.theta)
    if K.grid is None or K.grid.arena is not arena:
        K.grid = Grid(arena, K.bounding + K.margin)
    con = detect(st.x, st.y, c, s, K.pts, K.radii, arena, K.margin, K.bounding, K.grid)
    n = len(c)
    # body-frame velocities V = [u (forward), w (left), omega]
    V = np.empty((n, 3))
    V[:, 0] = st.vx * c + st.vy * s
    V[:, 1] = st.vy * c - st.vx * s
    V[:, 2] = st.omega
    spin0 = st.spin
    PQ = np.zeros((n, 3))  # accumulated impulses: traction left, right, lateral
    nc = con.size
    if nc:
        rob, gap = con.robot, con.gap
        cr, sr = c[rob], s[rob]
        J = np.empty((nc, 3))  # body-frame Jacobian of the normal velocity
        J[:, 0] = con.nx * cr + con.ny * sr
        J[:, 1] = con.ny * cr - con.nx * sr
        ru = con.rx * cr + con.ry * sr
        rw = con.ry * cr - con.rx * sr
        J[:, 2] = ru * J[:, 1] - rw * J[:, 0]
        vn0 = (V[rob] * J).sum(axis=1)
        # drop speculative contacts that cannot close within the step: the traction can
        # change a contact point's speed by at most K.dv_traction, the other contacts of the
        # robot by at most 2 (1 + e) times its largest point speed
        speed = np.hypot(V[:, 0], V[:, 1]) + np.abs(V[:, 2]) * K.bounding
        reach = (np.maximum(-vn0, 0.0) + K.dv_traction + K.dv_factor * speed[rob]) * dt
        keep = np.flatnonzero(gap < reach + K.slop)
        nc = len(keep)
    if nc:
        order, bounds = _level_order(rob[keep], gap[keep])
        sel = keep[order]
        rob, gap, J, vn0 = rob[sel], gap[sel], J[sel], vn0[sel]
        Jm = J * K.minv
        ikl = 1.0 / np.einsum("ij,ij->i", J, Jm)
        hits = gap + vn0 * dt < 1e-3  # the gap closes within this step
        bounce = hits & (vn0 < -K.v_bounce)
        tgt = np.where(bounce, -K.e * vn0, -np.maximum(gap, 0.0) / dt)
        lam = np.zeros(nc)
        levels = _levels(bounds, rob, J, Jm, ikl, tgt, lam)
    root = _WheelRoot(spin0, target, K.k_wheel + K.gamma, K.Tm, K.Iw, K.R)
    new = np.empty((n, 3))
    for _ in range(K.iterations):
        # wheels and lateral friction, Jacobi (weakly coupled), each solved exactly
        g0 = V[:, 0:1] - K.S * V[:, 2:3] - K.k_wheel * PQ[:, :2]
        new[:, :2] = root(g0, K.Pm)
        lat = V[:, 1] + K.a * V[:, 2]
        new[:, 2] = np.minimum(np.maximum(PQ[:, 2] - lat * K.ik_lat, -K.Qm), K.Qm)
        d = new - PQ
        V[:, 0] += (d[:, 0] + d[:, 1]) * K.iM
        V[:, 1] += d[:, 2] * K.iM
        V[:, 2] += (K.s * (d[:, 1] - d[:, 0]) + K.a * d[:, 2]) * K.iI
        PQ, new = new, PQ
        if nc:
            _sweep(V, levels)
    if nc:
        for _ in range(K.contact_sweeps):  # contacts have the last word (no penetration)
            _sweep(V, levels)
    st.spin = spin_after(PQ[:, :2], spin0, target, K.Tm, K.Iw, K.R)
    u, w, om = V[:, 0], V[:, 1], V[:, 2]
    st.vx = u * c - w * s
    st.vy = u * s + w * c
    st.omega = om.copy()
    st.x += st.vx * dt
    st.y += st.vy * dt
    st.theta += om * dt
    st.in_contact[:] = False
    st.penetration[:] = 0.0
    st.n_contacts = nc
    if nc:
        gap_after = gap + np.einsum("ij,ij->i", V[rob], J) * dt
        st.in_contact[rob[(lam > 0) | (gap_after < 1e-3)]] = True
        np.maximum.at(st.penetration, rob, -gap)
        # position projection of the excess penetration: pseudo-velocity (split impulse)
        # Gauss-Seidel on the same Jacobians, so wedged robots can also turn out
        need = K.beta * np.maximum(-K.slop - gap_after, 0.0)
        if np.any(need > 0):
            X = np.zeros((n, 3))
            plev = _levels(bounds, rob, J, Jm, ikl, need, np.zeros(nc))
            for _ in range(K.position_sweeps):
                _sweep(X, plev)
            st.x += X[:, 0] * c - X[:, 1] * s
            st.y += X[:, 0] * s + X[:, 1] * c
            st.theta += X[:, 2]
