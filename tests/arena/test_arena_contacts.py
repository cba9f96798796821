"""Contacts: impulses with restitution and moment arms, blocking, slipping, no penetration."""

import numpy as np
import pytest

from predinfo_theory.arena import Arena, RobotParams, World

P = RobotParams()


def _glide(heading, e, v=3.0, steps=120):
    """A robot without traction (mu -> 0) sliding at v towards the wall x = 9, stepped
    until one step after its first contact; returns the world and that step (or None)."""
    p = RobotParams(mu=1e-12, restitution=e)
    w = World(Arena.empty(), 1, params=p, start=(6.0, 0.3, heading))
    w.state.vx[:] = v
    for t in range(steps):
        w.step(np.zeros((1, 2)))
        if w.in_contact[0]:
            w.step(np.zeros((1, 2)))
            return w, t
    return w, None


def _first_point(heading):
    """Offset (from the centre of mass) of the shape's support point in +x: it hits first."""
    pts, radii = P.points()
    c, s = np.cos(heading), np.sin(heading)
    wx = c * pts[:, 0] - s * pts[:, 1] + radii
    i = int(np.argmax(wx))
    return np.array([c * pts[i, 0] - s * pts[i, 1] + radii[i],
                     s * pts[i, 0] + c * pts[i, 1]])


@pytest.mark.parametrize("e", [0.0, 0.2, 0.8])
@pytest.mark.parametrize("heading", [0.0, 1.2])
def test_single_impact_matches_the_impulse_formula(heading, e):
    # frictionless impact at offset r with normal n = (-1, 0):
    # j = -(1 + e) v.n / (1/M + (r x n)^2 / I), v' = v + j n / M, Omega' = j (r x n) / I
    w, hit = _glide(heading, e)
    assert hit is not None
    r = _first_point(heading)
    n = np.array([-1.0, 0.0])
    rxn = r[0] * n[1] - r[1] * n[0]
    j = (1 + e) * 3.0 / (1 / P.mass + rxn ** 2 / P.inertia)
    vx, vy, om = w.velocity[0]
    assert vx == pytest.approx(3.0 - j / P.mass, abs=1e-9)
    assert vy == pytest.approx(0.0, abs=1e-9)
    assert om == pytest.approx(j * rxn / P.inertia, abs=1e-9)


def test_pressed_against_a_wall_the_wheels_slip():
    # default: mu N = 57.7 N per wheel < 64 N that the servo can push, so a blocked robot
    # keeps its wheels turning at the commanded rate (NOTES.md)
    w = World(Arena.empty(), 1, start=(5.0, 0.0, 0.0))
    for _ in range(200):
        w.step(np.ones((1, 2)))
    assert w.in_contact[0]
    assert w.pose[0, 0] == pytest.approx(9.0 - P.body_length / 2, abs=P.slop + 1e-6)
    assert np.abs(w.velocity[0]).max() < 1e-9
    assert w.sense()[0] == pytest.approx([1.0, 1.0], abs=1e-9)


def test_with_full_load_the_blocked_wheels_are_held():
    # wheel_load = 1: mu N = 67.3 N > 64 N, static friction holds the blocked wheels
    w = World(Arena.empty(), 1, start=(5.0, 0.0, 0.0), params=RobotParams(wheel_load=1.0))
    for _ in range(200):
        w.step(np.ones((1, 2)))
    assert w.in_contact[0]
    assert np.abs(w.sense()[0]).max() < 1e-3


def test_soft_traction_lets_a_blocked_wheel_creep():
    # wheel_slip s (ODE's force-dependent slip): the held wheel's rim slides at s F with
    # F = tau / r = 64 N the servo pushes with, so the wheel turns at 64 s / r rad/s
    p = RobotParams(wheel_load=1.0, wheel_slip=0.005)
    w = World(Arena.empty(), 1, start=(5.0, 0.0, 0.0), params=p)
    for _ in range(300):
        w.step(np.ones((1, 2)))
    rate = p.max_torque / p.wheel_radius * 0.005 / p.wheel_radius
    assert w.sense()[0] == pytest.approx([rate / 10] * 2, rel=1e-3)


def test_driving_into_a_corner_does_not_penetrate():
    w = World(Arena.empty(), 1, start=(5.0, 5.0, np.pi / 4 + 0.1))
    worst = 0.0
    for _ in range(400):
        w.step(np.array([[1.0, 0.9]]))
        worst = max(worst, float(w.penetration[0]))
    assert worst < 0.01
    assert w.in_contact[0]


# Bang-bang motor commands (large c and sigma) are the hardest case: the measured largest
# penetration over many such runs is 0.013 (speculative contacts stop the approach, the
# split-impulse projection removes what rotation adds); 0.03 leaves a margin.


def test_solver_converges_with_iterations():
    # residual of the 4-sweep traction solve on random states is <= 1e-3 m/s per step
    n = 400
    g = np.random.default_rng(1)
    vel = (g.normal(0, 2, n), g.normal(0, 0.3, n), g.normal(0, 3, n), g.normal(0, 6, (n, 2)))
    target = g.uniform(-10, 10, (n, 2))

    def one(it):
        w = World(Arena.empty(), n, params=RobotParams(iterations=it), start=(0, 0, 0.0))
        w.state.vx[:], w.state.vy[:], w.state.omega[:], w.state.spin[:] = (v.copy() for v in vel)
        w._advance(target)
        return w.velocity, w.state.spin

    ref_v, ref_s = one(40)
    v4, s4 = one(4)
    assert np.abs(v4 - ref_v).max() < 1e-3
    assert np.abs(s4 - ref_s).max() < 3e-3
    v1, _ = one(1)
    assert np.abs(v1 - ref_v).max() > 10 * np.abs(v4 - ref_v).max()  # it does converge


@pytest.mark.parametrize("e", [0.0, 0.5])
def test_head_on_into_a_disc(e):
    # the capsule's front end meets a disc centred on the driving axis: normal (-1, 0)
    # through the centre of mass, so the rebound is pure translation, v' = -e v
    arena = Arena(9.0, 9.0, discs=[[4.0, 0.0, 1.0]], start=(0.0, 0.0))
    p = RobotParams(mu=1e-12, restitution=e)
    w = World(arena, 1, params=p, start=(0.0, 0.0, 0.0))
    w.state.vx[:] = 2.0
    for _ in range(150):
        w.step(np.zeros((1, 2)))
    assert w.velocity[0] == pytest.approx([-e * 2.0, 0.0, 0.0], abs=1e-9)
    assert arena.obstacle_at(4.0, 0.5) == "disc 0 at (4, 0) with radius 1"
    with pytest.raises(ValueError, match="overlaps disc 0 at \\(4, 0\\)"):
        World(arena, 1, start=(2.5, 0.0, 0.0))


CORNER = np.array([-0.6, -0.1])


def _corner_clearance(w):
    """Distance of CORNER to the capsule's surface (negative: inside the body)."""
    p = w.params
    pts, radii = p.points()
    th = w.state.theta[0]
    com = np.array([w.state.x[0], w.state.y[0]])
    u = np.array([np.cos(th), np.sin(th)])
    a, b = com + pts[0, 0] * u, com + pts[1, 0] * u
    t = np.clip(np.dot(CORNER - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return float(np.linalg.norm(a + t * (b - a) - CORNER) - radii[0])


def _corner_glide(stop_at_contact, reference=False):
    """A tractionless robot (heading -0.3) sliding at 2 m/s towards -y onto the top-right
    corner (-0.6, -0.1) of a box: the corner meets the capsule's side between its tail
    end and the wheels (the ends and the wheels are >= 0.1 away when it touches).
    Returns the world, the centre of mass before the first contact step, and the smallest
    clearance of the corner to the capsule.  ``reference``: step with the numpy reference
    (:meth:`World.reference_step`), whose contact functions a test can patch."""
    box = np.array([[-0.9, -0.4, 0.3, 0.3]])
    arena = Arena(9.0, 9.0, boxes=box, start=(5.0, 5.0))
    w = World(arena, 1, params=RobotParams(mu=1e-12, restitution=0.5),
              start=(0.0, 0.0, -0.3))
    w.state.vy[:] = -2.0
    closest, before = np.inf, None
    for _ in range(40):
        com = np.array([w.state.x[0], w.state.y[0]])
        (w.reference_step if reference else w.step)(np.zeros((1, 2)))
        closest = min(closest, _corner_clearance(w))
        if w.in_contact[0] and before is None:
            before = com
            if stop_at_contact:
                break
    return w, before, closest


def test_box_corner_against_the_capsule_side():
    w, com, closest = _corner_glide(stop_at_contact=True)
    assert com is not None and closest > -1e-3
    th = -0.3
    u = np.array([np.cos(th), np.sin(th)])
    n = np.array([-np.sin(th), np.cos(th)])  # from the corner to the segment
    dv = w.velocity[0, :2] - np.array([0.0, -2.0])
    # frictionless: the momentum change is along the contact normal ...
    assert abs(dv[0] * n[1] - dv[1] * n[0]) < 1e-9 * np.linalg.norm(dv)
    # ... and the spin change puts the contact point (along the body axis, from the centre
    # of mass) at the corner: dOmega I = (r x n) M |dv| with r x n = r . u
    p = w.params
    lever = w.velocity[0, 2] * p.inertia / (p.mass * np.linalg.norm(dv))
    # 0.03: the speculative contact acts up to margin / dt early, when the foot point is
    # up to 0.06 sin 0.3 = 0.018 away along the axis
    assert lever == pytest.approx(np.dot(CORNER - com, u), abs=0.03)
    _, _, closest = _corner_glide(stop_at_contact=False)
    assert closest > -1e-3  # and later contacts keep it out too


def test_without_corner_contacts_the_corner_would_sink_in(monkeypatch):
    from predinfo_theory.arena import contacts

    real = contacts._segment_contacts

    def no_segment(*args):
        keep, *rest = real(*args)
        return (keep & False, *rest)

    w_kernel, _, c_kernel = _corner_glide(stop_at_contact=False)
    w_ref, _, c_ref = _corner_glide(stop_at_contact=False, reference=True)
    # the compiled step and the numpy reference step are the same arithmetic (bit for bit)
    assert c_kernel == c_ref and np.array_equal(w_kernel.state.S, w_ref.state.S)
    monkeypatch.setattr(contacts, "_segment_contacts", no_segment)
    _, _, closest = _corner_glide(stop_at_contact=False, reference=True)
    assert closest < -0.05  # so the test above does rely on the corner contacts
