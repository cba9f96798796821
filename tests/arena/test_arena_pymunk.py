"""Cross-checks against pymunk (Chipmunk2D), an independent rigid-body engine.

pymunk has no wheels: :class:`PymunkTwin` gives its bodies the same servo + traction
impulses (computed in Python), so free driving compares the two integrators; collisions
compare the two contact solvers (same capsule + disc shapes, frictionless, restitution).
"""

import numpy as np
import pymunk  # noqa: F401  (a test dependency: fail loudly if it is missing)
import pytest

from predinfo_theory.arena import Arena, RobotParams, World
from predinfo_theory.arena.twin import PymunkTwin


def test_free_driving_agrees():
    # same wheel model, both semi-implicit Euler: agreement to rounding
    a = Arena.empty(20.0)
    g = np.random.default_rng(0)
    y = np.tanh(np.cumsum(g.normal(0, 0.3, (400, 1, 2)), axis=0))
    tw = PymunkTwin(a, 1, start=[[0.0, 0.0, 0.3]])
    w = World(a, 1, start=[0.0, 0.0, 0.3])
    for t in range(400):
        tw.step(y[t])
        w.step(y[t])
    assert np.abs(tw.pose - w.pose).max() < 1e-9
    assert np.abs(tw.sense() - w.sense()).max() < 1e-9


def test_rotation_on_the_spot_agrees():
    a = Arena.empty()
    tw = PymunkTwin(a, 1, start=[[0.0, 0.0, 1.0]])
    w = World(a, 1, start=[0.0, 0.0, 1.0])
    for _ in range(300):
        tw.step(np.array([[0.8, -0.8]]))
        w.step(np.array([[0.8, -0.8]]))
    assert tw.velocity[0, 2] == pytest.approx(-0.4 * 8 / 0.56, rel=1e-3)
    assert np.abs(tw.velocity - w.velocity).max() < 1e-9


def test_head_on_wall_collision_agrees():
    # at 4 m/s into the wall x = 9 with e = 0.2: both rebound at -0.8 m/s; then the wheels
    # press the robot against the wall.  Chipmunk resolves the overlap only after it
    # happened and pushes out softly, so its resting position penetrates by ~0.02
    a = Arena.empty()
    tw = PymunkTwin(a, 1, start=[[5.0, 0.0, 0.0]])
    w = World(a, 1, start=[5.0, 0.0, 0.0])
    rebound = []
    for _ in range(200):
        tw.step(np.ones((1, 2)))
        w.step(np.ones((1, 2)))
        rebound.append((tw.velocity[0, 0], w.velocity[0, 0]))
    rebound = np.array(rebound)
    assert rebound[:, 0].min() == pytest.approx(-0.8, abs=1e-6)
    assert rebound[:, 1].min() == pytest.approx(-0.8, abs=1e-6)
    rest = 9.0 - RobotParams().body_length / 2
    assert w.pose[0, 0] == pytest.approx(rest, abs=0.003)
    assert tw.pose[0, 0] == pytest.approx(rest, abs=0.03)


@pytest.mark.parametrize("e", [0.0, 0.2, 0.8])
@pytest.mark.parametrize("heading", [0.0, 1.2])
def test_angled_impact_agrees(heading, e):
    # a gliding robot (no traction) hits the wall with one point: the frictionless impulse
    # with its moment arm sets (vx, omega); Chipmunk and ours agree to 1 % (Chipmunk's
    # iterative solver, its later contact instant)
    p = RobotParams(mu=1e-12, restitution=e)
    a = Arena.empty()
    tw = PymunkTwin(a, 1, params=p, start=[[6.0, 0.3, heading]], wheels=False)
    w = World(a, 1, params=p, start=[6.0, 0.3, heading])
    tw.set_velocity(0, 3.0, 0.0, 0.0)
    w.state.vx[:] = 3.0
    for _ in range(110):
        tw.step(np.zeros((1, 2)))
        w.step(np.zeros((1, 2)))
    mine, theirs = w.velocity[0], tw.velocity[0]
    assert mine[0] < 3.0 - 1e-3  # it did hit
    assert mine == pytest.approx(theirs, rel=0.01, abs=1e-3)
