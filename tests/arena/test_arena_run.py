"""``run``: the closed loop, its streamed measures and its bad inputs."""

import numpy as np
import pytest

from predinfo_theory._rng import as_rng
from predinfo_theory.arena import Arena, run
from predinfo_theory.information import StreamingBinnedMI


def _noise(rng, n_chains, n_steps):
    """The noise robot i sees: its child stream after the heading draw (run's rule)."""
    out = []
    for g in as_rng(rng).spawn(n_chains):
        g.uniform(-np.pi, np.pi)
        out.append(g.standard_normal((n_steps, 2)))
    return np.stack(out, axis=1)


def test_free_loop_is_the_papers_map():
    # Away from obstacles the servo reaches its target within a step whenever the change is
    # small, so the noisy sensor the controller sees obeys eq. (8) exactly:
    # x~_{t+1} = tanh(c x~_t) + sigma xi_{t+1}.  At c = 0.5 the rare exceptions are steps
    # where the change needs more than the traction cap (measured 0.03-0.08 %).
    c, n = 0.5, 2000
    r = run(c, 0.06, n, n_chains=2, rng=4, arena=Arena.empty(20.0), start=(0.0, 0.0))
    xi = _noise(4, 2, n)
    res = r.sensors[1:] - np.tanh(c * r.sensors[:-1]) - 0.06 * xi[1:]
    assert np.mean(np.abs(res) < 1e-9) > 0.995
    assert r.contact_fraction().max() == 0.0


def test_free_loop_with_a_general_matrix():
    # y = tanh(C x~) with cross couplings (eq. 2): x~_{t+1} = tanh(C x~_t) + sigma xi_{t+1}
    C = np.array([[0.5, 0.2], [-0.2, 0.5]])
    n = 1500
    r = run(None, 0.06, n, C=C, rng=6, arena=Arena.empty(20.0), start=(0.0, 0.0))
    xi = _noise(6, 1, n)
    xs = r.sensors[:, 0]
    res = xs[1:] - np.tanh(xs[:-1] @ C.T) - 0.06 * xi[1:, 0]
    assert np.mean(np.abs(res) < 1e-9) > 0.995


def test_measures_agree_with_the_recorded_series():
    r = run(np.array([0.8, 1.1]), 0.06, 1200, n_chains=2, rng=9, start="fixed")
    acc = StreamingBinnedMI(bins=30, value_range=(-1, 1)).update(r.sensors)
    assert np.array_equal(r.mutual_information(), acc.estimate())
    assert np.allclose(r.entropy(), acc.entropy())
    assert np.allclose(r.conditional_entropy(), acc.conditional_entropy())
    assert np.allclose(r.entropy(base=np.e), acc.entropy() * np.log(2))
    assert r.mutual_information().shape == (2, 2, 2)
    # spatial measures from the recorded poses
    pos = r.poses[..., :2]
    d = np.hypot(*np.moveaxis(np.diff(pos, axis=0), -1, 0)).sum(axis=0)
    assert r.distance() == pytest.approx(d + np.hypot(*np.moveaxis(pos[0] - np.array(
        [-5.0, 5.0]), -1, 0)), rel=1e-9)
    counts = r.visit_counts(cells=10)
    assert counts.sum(axis=(-2, -1)).tolist() == [[1200, 1200]] * 2
    cell = r.arena.cell_index(pos[..., 0], pos[..., 1], 10)
    manual = np.stack([[np.bincount(cell[:, g, i], minlength=100) for i in range(2)]
                       for g in range(2)])
    assert np.array_equal(counts.reshape(2, 2, 100), manual)
    p = manual / 1200
    h = -np.sum(np.where(p > 0, p * np.log2(np.where(p > 0, p, 1)), 0), axis=-1)
    assert r.spatial_entropy() == pytest.approx(h, abs=1e-12)
    assert np.array_equal(r.cells_visited(), (manual > 0).sum(-1))
    assert np.array_equal(r.contact_fraction(), r.contact.mean(axis=0))


def test_small_gain_stays_on_the_spot():
    # c = 0.3: x ~ N(0, sigma^2 c^2 / (1 - c^2)), speed ~ 0.08 m/s in random directions
    r = run(0.3, 0.06, 2000, n_chains=2, rng=1)
    assert np.all(r.cells_visited() == 1) and np.all(r.spatial_entropy() == 0.0)
    assert np.all(r.distance() < 5.0)


def test_decimate_and_general_C():
    r = run(None, 0.06, 1001, C=[[1.2, 0.3], [-0.3, 1.2]], rng=2, decimate=10, record_sensors=False)
    assert r.sensors is None and r.poses.shape == (101, 1, 3)
    assert np.isnan(r.c) and r.C.shape == (2, 2)
    r = run(1.0, 0.06, 50, rng=2, record_poses=False, progress=True)
    assert r.poses is None and r.sensors.shape == (50, 1, 2)
    grid = run(np.array([[0.5, 1.0], [1.1, 1.2]]), 0.06, 20, n_chains=3, rng=2)
    assert grid.spatial_entropy().shape == (2, 2, 3)
    assert grid.sensors.shape == (20, 2, 2, 3, 2)


@pytest.mark.parametrize("kwargs, match", [
    (dict(sigma=0.0), "sigma must be > 0, got 0.0"),
    (dict(sigma=-0.1), "sigma must be > 0, got -0.1"),
    (dict(n_steps=1), "n_steps must be >= 2"),
    (dict(n_chains=0), "n_chains must be >= 1"),
    (dict(C=np.eye(2)), "either c"),
    (dict(c=None, C=np.eye(3)), "C must have shape"),
    (dict(c=np.nan), "c must be finite"),
    (dict(c=None), "c must be given"),
    (dict(decimate=0), "decimate must be >= 1"),
    (dict(dt=0.0), "dt must be > 0"),
    (dict(params={"body_mass": -1.0}), "body_mass must be > 0"),
    (dict(start=(-6.0, 3.0)), "overlaps box 2"),
    (dict(start=(20.0, 0.0)), "outside the arena floor"),
    (dict(heading=[0.0, 1.0]), "heading must be a scalar or of shape \\(1,\\)"),
    (dict(start=np.zeros((2, 2))), "start must have shape"),
])
def test_run_bad_input(kwargs, match):
    args = dict(c=1.0, sigma=0.06, n_steps=10)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        run(args.pop("c"), args.pop("sigma"), args.pop("n_steps"), **args)


def test_radius_of_gyration_of_visits():
    from predinfo_theory.arena import measures

    fine = np.zeros(measures.FINE_BINS ** 2)
    # two equally visited fine cells 0.3 * 10 = 3.0 apart in x: rms distance 1.5
    fine[20 * measures.FINE_BINS + 30] = 5
    fine[30 * measures.FINE_BINS + 30] = 5
    assert measures.radius_of_gyration(fine, 9.0, 9.0) == pytest.approx(1.5, abs=1e-12)
    r = run(0.3, 0.06, 500, rng=1)
    assert r.radius_of_gyration()[0] < 0.3  # a robot on the spot


def test_random_starts_are_free_per_robot_and_the_same_at_every_gain():
    # issue 19 sec. 5 (paper Sec. 4.2: each robot starts "at a random position")
    from predinfo_theory._rng import robot_streams
    from predinfo_theory.arena import Arena, RobotParams, World
    from predinfo_theory.arena.world import random_starts

    arena, params = Arena.paper(), RobotParams()
    xy = random_starts(arena, params, robot_streams(4, 6))
    assert xy.shape == (6, 2) and len({tuple(v) for v in xy}) == 6
    assert np.all(arena.obstacle_distance(xy[:, 0], xy[:, 1]) >= params.bounding_radius)
    # robot i's start does not depend on how many robots there are
    assert np.array_equal(random_starts(arena, params, robot_streams(4, 2)), xy[:2])
    # drawing it leaves the robot's own stream (heading, noise) untouched
    g = robot_streams(4, 1)
    before = g[0].bit_generator.state
    random_starts(arena, params, g)
    assert g[0].bit_generator.state == before
    # World: the same headings with a random or a fixed start
    w_fixed, w_rand = World(n_chains=6, rng=4), World(n_chains=6, rng=4, start="random")
    np.testing.assert_array_equal(w_fixed.pose[:, 2], w_rand.pose[:, 2])
    np.testing.assert_allclose(w_fixed.pose[:, :2], np.tile(arena.start, (6, 1)), atol=1e-12)
    # a run: robot i starts at the same place at every gain (common random numbers)
    r = run(np.array([0.8, 1.2]), 0.06, 50, n_chains=3, rng=4, progress=False)
    first = r.poses[0, ..., :2]                     # (gains, robots, 2) after one step
    assert np.allclose(first[0], first[1], atol=0.05)
    assert np.allclose(first[0], xy[:3], atol=0.05)
    with pytest.raises(ValueError, match="start must be 'random', 'fixed'"):
        run(0.8, 0.06, 50, start="corner")


def test_no_room_for_a_random_start_is_a_clear_error():
    from predinfo_theory._rng import robot_streams
    from predinfo_theory.arena import Arena, RobotParams
    from predinfo_theory.arena.world import random_starts

    full = Arena(2.0, 2.0, np.array([[0.0, 0.0, 1.9, 1.9]]), np.zeros((0, 3)), (1.95, 1.95))
    with pytest.raises(ValueError, match="no free start position for robot 0"):
        random_starts(full, RobotParams(), robot_streams(1, 1), max_tries=1000)


def test_learn_arena_robot_i_starts_where_arena_run_robot_i_does():
    from predinfo_theory import learn_arena

    learned = learn_arena(1.07, 0.06, 50, eps=1e-4, n_chains=2, rng=5, entropy_steps=0,
                          decimate=1, progress=False)
    fixed = run(1.07, 0.06, 50, n_chains=2, rng=5, decimate=1, progress=False)
    # learn_arena records the start pose, run the pose after one step (< 0.01 m apart)
    np.testing.assert_allclose(learned.poses[0, :, :2], fixed.poses[0, :, :2], atol=0.01)
    assert np.ptp(learned.poses[0, :, :2], axis=0).max() > 1.0   # two different starts
