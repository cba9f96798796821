"""The MuJoCo embodiment (issue 23): model, servo, determinism, independence, bad input.

(Without mujoco this module is skipped; test_arena_mujoco_missing.py runs there.)
"""

import numpy as np
import pytest

from predinfo_theory.arena import Arena, RobotParams, World
from predinfo_theory.arena import run as numpy_run

mujoco = pytest.importorskip(
    "mujoco", reason='the MuJoCo embodiment needs pip install "predinfo_theory[mujoco]"')

from predinfo_theory.arena.mujoco import build_model, mjcf, run_mujoco  # noqa: E402
from predinfo_theory.arena.mujoco.engine import Scene  # noqa: E402
from predinfo_theory.arena.mujoco.model import SERVO_GAIN  # noqa: E402


def _scene(n=1, heading=0.0, layout="separate", arena=None):
    arena = Arena.empty(20.0) if arena is None else arena
    return Scene(arena, RobotParams(), np.zeros((n, 2)), np.full(n, heading), 0.01, 5, layout)


def test_model_builds_from_the_numpy_parameters():
    p = RobotParams()
    m = build_model(Arena.paper(), p, n_chains=3)
    # 4 walls + 16 boxes + floor, and 4 geoms (box, skid, 2 wheels) per robot
    assert m.ngeom == 21 + 3 * 4
    assert m.nu == 6 and m.nsensor == 6
    assert m.opt.timestep == pytest.approx(0.002)
    np.testing.assert_allclose(m.actuator_forcerange[:, 1], p.max_torque)
    # total mass of robot 0's subtree = body + two wheels (the skid is massless)
    root = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "r0")
    assert m.body_subtreemass[root] == pytest.approx(p.mass)
    # sphere wheels: spin inertia 2/5 m r^2, as RobotParams.wheel_inertia
    w = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "r0_wheel0")
    assert m.body_inertia[w][1] == pytest.approx(p.wheel_inertia)


def test_robots_do_not_collide_with_each_other():
    # two robots on the same spot: no robot-robot contact, only the floor and skids
    s = _scene(2, layout="shared")
    d = s.groups[0][1]
    for _ in range(20):
        s.step(np.full((2, 2), 3.0))
    m = s.groups[0][0]
    names = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, int(g))
             for g in d.contact.geom[:d.ncon].ravel()}
    assert "floor" in names and all(n == "floor" or "wheel" in n or "skid" in n for n in names)


@pytest.mark.parametrize("rate", [2.0, 5.0, -4.0])
def test_constant_command_reaches_the_commanded_wheel_rate(rate):
    # free motion, both wheels at the same target: after 3 s the servo holds the target
    # (its error is at most max_torque / kv = 0.13 rad/s and ~0 once no torque is needed)
    # and the robot rolls at r * rate along its heading
    s = _scene(heading=0.7)
    for _ in range(300):
        s.step(np.array([[rate, rate]]))
    np.testing.assert_allclose(s.spin(), rate, atol=0.02)
    pose, vel, con, _ = s.state()
    assert np.hypot(*vel[0, :2]) == pytest.approx(abs(rate) * 0.4, rel=0.01)
    assert np.arctan2(vel[0, 1], vel[0, 0]) == pytest.approx(0.7 if rate > 0 else 0.7 - np.pi,
                                                               abs=0.01)
    assert not con.any()


def test_free_motion_wheel_rates_match_the_numpy_arena():
    # one free-motion run on both engines with the same command sequence (straight, gentle
    # and opposite-wheel turns, reverse), each command held 3 s: at the end of every hold
    # MuJoCo's wheel rates equal the numpy arena's to the servo's tolerance
    # max_torque / kv = 0.128 rad/s.  (Within a hold's first second they differ: the 3-D
    # body pitches on its soft contacts when the wheels accelerate, and the hinge rate is
    # relative to the pitching body; the 2-D arena has no pitch.)
    p = RobotParams()
    arena = Arena.empty(100.0)
    s = Scene(arena, p, np.zeros((1, 2)), np.zeros(1), 0.01, 5, "separate")
    w = World(arena, 1, start=(0.0, 0.0), heading=[0.0], rng=0)
    tol = p.max_torque / SERVO_GAIN
    for cmd in ([0.3, 0.3], [0.6, 0.55], [-0.5, 0.2], [0.5, -0.5], [1.0, 1.0], [-0.8, -0.6]):
        y = np.array([cmd])
        for _ in range(300):
            s.step(y * p.max_rate)
            w.step(y)
        np.testing.assert_allclose(s.spin(), w.sense() * p.max_rate, atol=tol, err_msg=cmd)
        np.testing.assert_allclose(s.spin(), y * p.max_rate, atol=tol, err_msg=cmd)
        assert not s.state()[2].any() and not w.in_contact.any()


def test_turn_rate_matches_the_numpy_arena_at_moderate_commands():
    # wheels at +-4 rad/s: yaw rate = r (wl - wr) / (2 half_track) = -2.86 rad/s in both
    s = _scene()
    w = World(Arena.empty(20.0), 1, start=(0.0, 0.0), heading=[0.0], rng=0)
    for _ in range(300):
        s.step(np.array([[4.0, -4.0]]))
        w.step(np.array([[0.4, -0.4]]))
    assert s.state()[1][0, 2] == pytest.approx(w.velocity[0, 2], rel=0.02)


def test_same_seed_same_numbers():
    a = run_mujoco(1.0, 0.06, 300, n_chains=2, rng=5, progress=False)
    b = run_mujoco(1.0, 0.06, 300, n_chains=2, rng=5, progress=False)
    np.testing.assert_array_equal(a.sensors, b.sensors)
    np.testing.assert_array_equal(a.mi_counts._counts, b.mi_counts._counts)
    c = run_mujoco(1.0, 0.06, 300, n_chains=2, rng=6, progress=False)
    assert not np.array_equal(a.sensors, c.sensors)


def test_robot_i_does_not_depend_on_robots_per_call():
    one = run_mujoco(1.1, 0.06, 300, n_chains=1, rng=9, progress=False)
    three = run_mujoco(1.1, 0.06, 300, n_chains=3, rng=9, progress=False)
    # robot_streams: robot 0 has the same heading and noise; separate models: same physics
    np.testing.assert_array_equal(one.sensors[:, 0], three.sensors[:, 0])
    np.testing.assert_array_equal(one.poses[:, 0], three.poses[:, 0])


def test_same_noise_as_the_numpy_arena():
    # the first sensor row is the start at rest plus robot 0's first noise draw, in both
    # (MuJoCo's robot has settled for 0.5 s on its soft contacts: wheel rates ~1e-4)
    a = run_mujoco(0.5, 0.06, 50, n_chains=2, rng=2, progress=False)
    b = numpy_run(0.5, 0.06, 50, n_chains=2, rng=2, progress=False)
    np.testing.assert_allclose(a.sensors[0], b.sensors[0], atol=2e-3)
    assert a.mutual_information().shape == b.mutual_information().shape == (2, 2)
    assert a.spatial_entropy().shape == (2,)


def test_free_loop_is_close_to_the_papers_map():
    # away from obstacles x~_{t+1} = tanh(c x~_t) + sigma xi_{t+1} up to the servo's lag:
    # the 3-D robot's wheel follows its target within a few hundredths most steps
    r = run_mujoco(0.5, 0.06, 600, rng=4, arena=Arena.empty(20.0), start=(0.0, 0.0),
                   progress=False)
    from predinfo_theory._rng import as_rng

    g = as_rng(4).spawn(1)[0]
    g.uniform(-np.pi, np.pi)
    xi = g.standard_normal((600, 2))
    xs = r.sensors[:, 0]
    res = xs[1:] - np.tanh(0.5 * xs[:-1]) - 0.06 * xi[1:]
    assert np.median(np.abs(res)) < 0.02
    assert r.contact_fraction().max() == 0.0


@pytest.mark.parametrize("kwargs, name", [
    ({"sigma": -0.1}, "sigma"), ({"n_steps": 1}, "n_steps"), ({"substeps": 0}, "substeps"),
    ({"layout": "pooled"}, "layout"), ({"c": []}, "c"), ({"n_chains": 0}, "n_chains"),
    ({"start": (8.9, 0.0)}, "start"), ({"heading": [0.0, 1.0]}, "heading"),
    ({"params": "nimm2"}, "params"), ({"decimate": 0}, "decimate"),
])
def test_bad_input_names_the_argument(kwargs, name):
    args = {"c": 1.0, "sigma": 0.06, "n_steps": 10}
    args.update(kwargs)
    c, sigma, n = args.pop("c"), args.pop("sigma"), args.pop("n_steps")
    with pytest.raises(ValueError, match=name):
        run_mujoco(c, sigma, n, progress=False, **args)


@pytest.mark.parametrize("kwargs, name", [({"n_chains": 0}, "n_chains"), ({"dt": 0.0}, "dt"),
                                          ({"heading": [1.0, 2.0]}, "heading")])
def test_mjcf_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        mjcf(**kwargs)
