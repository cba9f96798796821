"""Free rigid-body motion of the robot against its analytic kinematics and dynamics.

Derived numbers (defaults, NOTES.md): wheel radius r = 0.4, half track s = 0.56, max rate
10 rad/s, M = 7.04, wheel load fraction lambda = 1 - 0.182/1.265 = 0.856 (skid balance),
mu = 1.95, servo cap 25.6 N m, wheel spin inertia I_w = 2/5 * 0.32 * 0.4^2 = 0.02048.
"""

import numpy as np
import pytest

from predinfo_theory.arena import Arena, RobotParams, World

P = RobotParams()


def _drive(y, n, **kw):
    w = World(Arena.empty(20.0), 1, start=(0.0, 0.0, kw.pop("heading", 0.3)), **kw)
    y = np.broadcast_to(np.asarray(y, float), (1, 2))
    for _ in range(n):
        w.step(y)
    return w


def test_first_step_from_rest_is_friction_limited():
    # the servo asks for more than mu N can transmit: both wheels slip with P = mu N dt,
    # so u_1 = 2 mu N dt / M = mu g lambda dt, and the wheel spins up by
    # (tau - r mu N) dt / I_w (the servo at its cap against the kinetic friction)
    w = _drive(1.0, 1, heading=0.0)
    lam = P.load_fraction
    assert lam == pytest.approx(1 - 0.2 * (1 - 2 * 0.32 / 7.04) / 1.265, rel=1e-12)
    assert w.velocity[0, 0] == pytest.approx(P.mu * P.gravity * lam * 0.01, rel=1e-12)
    spin = (P.max_torque - P.wheel_radius * P.mu * P.wheel_normal_force) * 0.01 / P.wheel_inertia
    assert w.sense()[0] == pytest.approx([spin / 10] * 2, rel=1e-12)


@pytest.mark.parametrize("y", [1.0, 0.5, -0.7])
def test_equal_commands_drive_straight_at_r_times_rate(y):
    w = _drive(y, 120)  # the transient lasts 4 y / (mu g lambda) / dt < 25 steps
    vx, vy, om = w.velocity[0]
    speed = y * 10 * P.wheel_radius
    assert np.hypot(vx, vy) == pytest.approx(abs(speed), rel=1e-9)
    assert (vx, vy) == pytest.approx((speed * np.cos(0.3), speed * np.sin(0.3)), rel=1e-9)
    assert om == pytest.approx(0.0, abs=1e-12)
    assert w.pose[0, 2] == pytest.approx(0.3, abs=1e-12)
    assert w.sense()[0] == pytest.approx([y, y], rel=1e-12)


# While turning, the body frame rotates every step and the traction has to re-establish
# rolling: with the default 4 Gauss-Seidel sweeps a residual slip of ~1e-4 relative is
# left (the convergence test in test_arena_contacts bounds it); with 20 sweeps it is gone.
SOLVERS = [(RobotParams(), 1e-3), (RobotParams(iterations=20), 1e-8)]


@pytest.mark.parametrize("params, tol", SOLVERS)
@pytest.mark.parametrize("y", [1.0, 0.6])
def test_opposite_commands_turn_on_the_spot(y, params, tol):
    w = _drive([y, -y], 200, params=params)
    # rolling wheels at +-r omega_w about the axle: Omega = -r omega_w / s (left forward
    # turns clockwise)
    omega = -P.wheel_radius * y * 10 / P.half_track
    assert w.velocity[0, 2] == pytest.approx(omega, rel=tol)

    def axle(w):
        x, yy, th = w.pose[0]
        return np.array([x + P.axle_offset * np.cos(th), yy + P.axle_offset * np.sin(th)])

    a0 = axle(w)
    drift = 0.0
    for _ in range(100):
        w.step(np.array([[y, -y]]))
        drift = max(drift, np.linalg.norm(axle(w) - a0))
    # after the spin-up the axle point stays put up to the semi-implicit Euler circle of
    # radius ~ a |Omega| dt / 2 * 2 (a = 0.182): at most 0.014 for |Omega| = 7.14
    assert drift < 2 * P.axle_x * abs(omega) * 0.01


@pytest.mark.parametrize("params, tol", SOLVERS)
def test_curve_radius(params, tol):
    w = _drive([1.0, 0.5], 200, params=params)
    u = P.wheel_radius * (10 + 5) / 2  # 3 m/s
    omega = P.wheel_radius * (5 - 10) / (2 * P.half_track)  # -1.786 rad/s
    vx, vy, om = w.velocity[0]
    # the centre of mass moves on a circle, so its speed includes a Omega sideways
    assert om == pytest.approx(omega, rel=tol)
    assert np.hypot(vx, vy) == pytest.approx(np.hypot(u, P.axle_x * omega), rel=tol)


def test_lifted_wheel_reaches_target_within_servo_cap():
    # no traction (mu -> 0): the wheel spins up by tau dt / I_w = 12.5 rad/s per step
    w = _drive(0.5, 1, params=RobotParams(mu=1e-12))
    assert w.sense()[0] == pytest.approx([0.5, 0.5], rel=1e-9)
    w = _drive(1.0, 1, params=RobotParams(mu=1e-12, max_torque=5.12))
    assert w.sense()[0] == pytest.approx([0.25, 0.25], rel=1e-9)  # 5.12*0.01/0.02048/10


def test_robot_params_bad_input():
    for kw, match in [(dict(body_mass=0.0), "body_mass must be > 0, got 0.0"),
                      (dict(max_torque=-1.0), "max_torque must be > 0"),
                      (dict(mu=0.0), "mu must be > 0"),
                      (dict(restitution=1.5), "restitution must be in"),
                      (dict(iterations=0), "iterations must be >= 1"),
                      (dict(wheel_load=0.0), "wheel_load must be in"),
                      (dict(body_width=3.0), "body_width must be <= body_length")]:
        with pytest.raises(ValueError, match=match):
            RobotParams(**kw)


def test_world_bad_input():
    with pytest.raises(ValueError, match="dt must be > 0, got 0"):
        World(dt=0)
    with pytest.raises(ValueError, match="dt must be > 0"):
        World(dt=-0.01)
    with pytest.raises(ValueError, match="n_chains must be >= 1"):
        World(n_chains=0)
    with pytest.raises(ValueError, match="params must be"):
        World(params=3)
    with pytest.raises(TypeError):
        World(params={"no_such": 1})
    with pytest.raises(ValueError, match="start must have shape"):
        World(n_chains=2, start=np.zeros((3, 2)))
    w = World(n_chains=2, rng=0)
    with pytest.raises(ValueError, match="y must have shape \\(2, 2\\)"):
        w.step(np.zeros(2))
    with pytest.raises(ValueError, match="y must hold motor values in \\[-1, 1\\], got 1.5"):
        w.step(np.full((2, 2), 1.5))
    with pytest.raises(ValueError, match="got nan"):
        w.step(np.full((2, 2), np.nan))


def test_closed_form_wheel_root_equals_the_piecewise_solve():
    from predinfo_theory.arena.solver import WheelRoot, _wheel_solve

    g = np.random.default_rng(0)
    g0, spin0 = g.normal(0, 3, 20_000), g.normal(0, 8, 20_000)
    target = g.uniform(-10, 10, 20_000)
    dt, R, Iw = 0.01, P.wheel_radius, P.wheel_inertia
    K = 1 / P.mass + P.half_track ** 2 / P.inertia
    Tm, Pm = P.max_torque * dt, P.mu * P.wheel_normal_force * dt
    P_ref, _ = _wheel_solve(g0, spin0, target, K, Tm, Iw, R, R * R / Iw, Pm)
    P_new = WheelRoot(spin0, target, K, Tm, Iw, R)(g0, Pm)
    assert np.abs(P_new - P_ref).max() < 1e-12
    # and the root is a root: zero slip unless the friction bound is reached
    from predinfo_theory.arena.solver import spin_after

    slip = g0 + K * P_ref - R * spin_after(P_ref, spin0, target, Tm, Iw, R)
    free = np.abs(P_ref) < Pm * (1 - 1e-12)
    assert np.abs(slip[free]).max() < 1e-9
    assert np.all(np.sign(slip[~free]) == -np.sign(P_ref[~free]))  # slipping against P
