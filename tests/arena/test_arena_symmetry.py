"""Determinism (robot i is robot i) and the mirror symmetry of the scene."""

import numpy as np
import pytest

from predinfo_theory.arena import Arena, World, run


def test_robot_i_is_the_same_whatever_n_robots_gains_and_chunks():
    a = run(np.array([0.9, 1.1]), 0.06, 1500, n_chains=1, rng=5)
    b = run(np.array([1.1, 0.9, 1.2]), 0.06, 1500, n_chains=3, rng=5, chunk_steps=333)
    # gain 1.1 is a[1] and b[0]; gain 0.9 is a[0] and b[1]; robot 0 in each
    assert np.array_equal(a.poses[:, 1, 0], b.poses[:, 0, 0])
    assert np.array_equal(a.poses[:, 0, 0], b.poses[:, 1, 0])
    assert np.array_equal(a.sensors[:, 1, 0], b.sensors[:, 0, 0])
    assert np.array_equal(a.mutual_information()[1, 0], b.mutual_information()[0, 0])
    assert a.distance()[1, 0] == b.distance()[0, 0]  # summed per robot, step by step
    # World: robot i's random heading comes from child stream i
    assert np.array_equal(World(n_chains=2, rng=7).pose[:, 2], World(n_chains=5, rng=7).pose[:2, 2])


def test_run_start_heading_matches_world():
    r = run(0.5, 0.06, 2, n_chains=3, rng=11, params={"mu": 1e-12})  # no traction: heading kept
    w = World(n_chains=3, rng=11)
    assert r.poses[0, :, 2] == pytest.approx(w.pose[:, 2], abs=1e-12)


def test_different_seeds_differ():
    a = run(1.0, 0.06, 300, rng=1)
    b = run(1.0, 0.06, 300, rng=2)
    assert not np.array_equal(a.poses, b.poses)


@pytest.mark.parametrize("c", [0.9, 1.1])
def test_mirrored_scene_gives_the_mirrored_trajectory(c):
    # x -> -x: heading th -> pi - th, left and right wheel (and their noise) swap
    a = Arena.paper()
    T = 800
    nz = 0.06 * np.random.default_rng(3).standard_normal((T, 1, 2))
    w = World(a, 1, start=[-5, 5, 0.3])
    wm = World(a.mirrored(), 1, start=[5, 5, np.pi - 0.3])
    err, contacts = 0.0, 0
    for t in range(T):
        w.step(np.tanh(c * (w.sense() + nz[t])))
        wm.step(np.tanh(c * (wm.sense() + nz[t][:, ::-1])))
        p, q = w.pose[0], wm.pose[0]
        dth = np.angle(np.exp(1j * (p[2] - (np.pi - q[2]))))
        err = max(err, abs(p[0] + q[0]), abs(p[1] - q[1]), abs(dth),
                  np.abs(w.sense()[0] - wm.sense()[0, ::-1]).max())
        contacts += int(w.in_contact[0])
        assert w.in_contact[0] == wm.in_contact[0]
    # only rounding differs (the computations are the same up to the order of terms);
    # chaotic amplification over 800 steps stays far below 1e-6 (measured ~1e-12)
    assert err < 1e-6
    if c > 1:
        assert contacts > 50  # the comparison includes collisions


@pytest.mark.parametrize("c", [0.8, 1.15])
def test_single_robot_path_matches_the_vectorised_path(c):
    # a lone robot takes the scalar fast path of physics (n == 1); the same robot in a
    # two-robot run takes the vectorised path: both must give the same numbers (contacts
    # included: c = 1.15 spends much of its time pressed against obstacles)
    one = run(c, 0.06, 4000, n_chains=1, rng=21)
    two = run(c, 0.06, 4000, n_chains=2, rng=21)
    assert one.contact_fraction()[0] > 0 or c < 1
    assert np.array_equal(one.poses[:, 0], two.poses[:, 0])
    assert np.array_equal(one.sensors[:, 0], two.sensors[:, 0])
