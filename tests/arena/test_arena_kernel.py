"""The compiled arena (issue 18): one kernel step against the numpy reference step, the same
numbers whatever the robots per call, the chunking or the executor, and the statistics of
long runs against the numpy code they replaced."""

import copy
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from predinfo_theory import learn_arena
from predinfo_theory._rng import robot_streams
from predinfo_theory.arena import Arena, RobotParams, World, run


def _compare_steps(world, n_steps, c, rng, drive=0.0):
    """Step ``world`` by the kernel and, from the same state each time, a copy by the numpy
    reference; returns the largest state difference and the number of contact steps."""
    worst, touching = 0.0, 0
    for _ in range(n_steps):
        x = world.sense() + 0.06 * rng.standard_normal((world.n_chains, 2))
        y = np.tanh(c * x + drive)
        ref = copy.copy(world)
        ref.state = world.state.copy()
        ref.reference_step(y)
        world.step(y)
        worst = max(worst, float(np.abs(ref.state.S - world.state.S).max()))
        assert np.array_equal(ref.state.in_contact, world.state.in_contact)
        touching += int(world.in_contact.sum())
    return worst, touching


DISCS = Arena(6.0, 6.0, boxes=[[2.0, 0.0, 0.5, 1.5]],
              discs=[[-2.0, 1.0, 0.8], [0.0, -3.0, 1.2]], start=(-4.0, 4.0))


@pytest.mark.parametrize("arena, params, n", [
    (Arena.paper(), None, 48),  # the reference's numpy rows (Gauss-Seidel levels)
    (Arena.paper(), None, 1),  # the reference's Python-float path of a lone robot
    (DISCS, RobotParams(restitution=0.6, wheel_slip=0.01), 48),
])
def test_kernel_step_equals_the_numpy_reference_step(arena, params, n):
    # same operations on the same operands in the same order: equal to 1e-12 (the numbers
    # are O(10): 1e-12 is ~1e3 ulp; measured: bit for bit); the runs hit walls, box faces
    # and corners (and discs in the last arena) in a good part of the steps
    # (the lone robot starts facing the wall at x = -9, 1.5 away, and is driven into it)
    w = World(arena, n, rng=3, params=params, start=None if n > 1 else (-7.5, 5.0, np.pi))
    worst, touching = _compare_steps(w, 600, 1.15, np.random.default_rng(0),
                                     drive=0.0 if n > 1 else 0.5)
    assert worst <= 1e-12
    assert touching > 0.2 * n * 600


def _fields(r):
    return dict(poses=r.poses, sensors=r.sensors, contact=r.contact, visits=r.visits,
                mi=r.mi_counts.joint_counts, mi_clean=r.mi_counts_clean.joint_counts,
                distance=r.distance(), contact_steps=r.contact_steps,
                blocked=r.blocked_steps, deadlock=r.deadlock_steps,
                longest=r.longest_blocked_steps, penetration=r.max_penetration_depth)


def test_robot_i_is_bit_identical_across_robots_per_call_chunks_and_gains():
    # gain 1.15 of a 3-gain, 3-robot call in chunks of 97 steps against the gain alone,
    # 2 robots, chunks of 5000: every measure of robots 0 and 1 bit for bit, the path
    # length too (accumulated per robot, step by step: issue 22 item 12)
    a = run(np.array([0.9, 1.15, 1.3]), 0.06, 3000, n_chains=3, rng=8, chunk_steps=97,
            progress=False)
    b = run(1.15, 0.06, 3000, n_chains=2, rng=8, chunk_steps=5000, progress=False)
    fa, fb = _fields(a), _fields(b)
    for name in fa:
        timed = name in ("poses", "sensors", "contact")  # time-first
        x = fa[name][:, 1, :2] if timed else fa[name][1, :2]
        assert np.array_equal(x, fb[name]), name
    assert a.contact_fraction()[1, :2].min() > 0.5  # the comparison includes collisions


def test_same_numbers_in_a_thread_executor():
    def one(seed):
        return run(1.1, 0.06, 1500, n_chains=2, rng=seed, progress=False)

    with ThreadPoolExecutor(2) as ex:
        par = list(ex.map(one, [4, 5]))
    for seed, r in zip([4, 5], par, strict=True):
        s = one(seed)
        for name, v in _fields(s).items():
            assert np.array_equal(v, _fields(r)[name]), name


#: 16 robots at c = 1.1, sigma = 0.06, 20 000 steps, rng = 2024 (robot streams 0..15),
#: computed by the numpy implementation this kernel replaced (commit b96ff4d): per robot,
#: MI (mean of the two channels, bits), contact fraction, spatial entropy (10 x 10, bits)
OLD_MI = [1.680104, 1.818994, 1.81949, 1.879658, 1.840931, 1.912948, 1.869681, 1.859125,
          1.855914, 1.879896, 1.922744, 1.915371, 1.94735, 1.83898, 1.837071, 1.911348]
OLD_CF = [0.42675, 0.50165, 0.41205, 0.6171, 0.73725, 0.50885, 0.64965, 0.6033, 0.37725,
          0.7125, 0.7465, 0.6551, 0.59385, 0.73865, 0.4842, 0.5609]
OLD_SE = [2.232239, 3.235911, 2.227421, 2.311418, 2.459037, 3.046096, 2.243957, 3.827817,
          3.607504, 1.802679, 2.236659, 2.287034, 3.573893, 3.404411, 3.171558, 2.794682]


def test_long_runs_have_the_statistics_of_the_numpy_implementation():
    # the kernel's tanh (libm) and numpy's differ in the last bit for a third of the
    # arguments, and the closed loop is chaotic at c = 1.1, so the trajectories separate
    # after a few hundred steps: same seeds, compared as samples.  The robot means of the
    # new and old runs must agree within 4 standard errors of their difference (two
    # independent-looking samples of 16; a false alarm has probability ~1e-4 per measure)
    r = run(1.1, 0.06, 20000, n_chains=16, rng=2024, record_sensors=False,
            record_poses=False, progress=False)
    new = {"mi": r.mutual_information().mean(-1), "cf": r.contact_fraction(),
           "se": r.spatial_entropy()}
    for name, old in (("mi", OLD_MI), ("cf", OLD_CF), ("se", OLD_SE)):
        old, x = np.array(old), new[name]
        se = math.sqrt(x.var(ddof=1) / len(x) + old.var(ddof=1) / len(old))
        assert abs(x.mean() - old.mean()) < 4 * se, name


def _python_learn_loop(c0, sigma, n_steps, eps, rng):
    """learn_arena's shared rule, written out over World.step (the reference of the loop;
    math.tanh as in the kernel)."""
    gens = robot_streams(rng, 1)
    heading = [g.uniform(-np.pi, np.pi) for g in gens]
    w = World(None, 1, rng=0, heading=heading)
    noise = sigma * gens[0].standard_normal((n_steps, 2))
    c, trace, poses = c0, [c0], [w.pose[0]]
    for t in range(n_steps):
        xs = w.sense()[0] + noise[t]
        y = np.array([math.tanh(c * xs[0]), math.tanh(c * xs[1])])
        c = c + eps * (1.0 - (c * xs[0] * y[0] + c * xs[1] * y[1]))
        w.step(y[None])
        trace.append(c)
        poses.append(w.pose[0])
    return np.array(trace), np.array(poses)


def test_learn_arena_kernel_equals_the_loop_over_world_step():
    r = learn_arena(1.1, 0.06, 600, eps=1e-3, rng=6, entropy_steps=0, decimate=1,
                    progress=False, start="fixed")
    trace, poses = _python_learn_loop(1.1, 0.06, 600, 1e-3, 6)
    assert np.array_equal(r.c_trace[:, 0], trace)
    assert np.array_equal(r.poses[:, 0], poses)


def test_learn_arena_one_step_gives_a_defined_spatial_entropy():
    # issue 22 item 9: this was [nan]; the evaluation run is now max(n_steps, 2) = 2 steps
    # long, which visits one or two cells: entropy 0 or 1 bit at most
    r = learn_arena(0.8, 0.06, 1, eps=1e-3, rng=1, progress=False)
    assert np.all(np.isfinite(r.spatial_entropy)) and 0.0 <= r.spatial_entropy[0] <= 1.0
    with pytest.raises(ValueError, match=r"entropy_steps must be 0 \(no evaluation run\) or >= 2"):
        learn_arena(0.8, 0.06, 5, eps=1e-3, entropy_steps=1)
