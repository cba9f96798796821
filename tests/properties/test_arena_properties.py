"""Hypothesis properties of arena (random runs).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from predinfo_theory.arena import Arena, RobotParams, run

P = RobotParams()


def _inside_floor(poses, arena, tol):
    """Largest excursion of any collision point beyond the walls (poses (..., 3))."""
    pts, radii = P.points()
    off = P.com_offset
    th = poses[..., 2, None]
    cx = poses[..., 0, None] + off * np.cos(th)
    cy = poses[..., 1, None] + off * np.sin(th)
    px = cx + np.cos(th) * pts[:, 0] - np.sin(th) * pts[:, 1]
    py = cy + np.sin(th) * pts[:, 0] + np.cos(th) * pts[:, 1]
    ex = np.maximum(np.abs(px) + radii - arena.half_width, np.abs(py) + radii - arena.half_height)
    return float(ex.max())


@settings(max_examples=12, deadline=None)
@given(c=st.floats(0.3, 4.0), sigma=st.floats(0.01, 1.0), heading=st.floats(-np.pi, np.pi),
       seed=st.integers(0, 2 ** 16))
def test_random_runs_stay_in_the_arena(c, sigma, heading, seed):
    arena = Arena.paper()
    r = run(c, sigma, 150, n_chains=3, heading=heading, rng=seed, arena=arena)
    assert r.max_penetration().max() < 0.03
    assert _inside_floor(r.poses, arena, 0.03) < 0.03


@settings(max_examples=25, deadline=None)
@given(x=st.floats(-8.5, 8.5), y=st.floats(-8.5, 8.5), heading=st.floats(-np.pi, np.pi),
       vel=st.tuples(st.floats(-5, 5), st.floats(-5, 5), st.floats(-8, 8)),
       spin=st.tuples(st.floats(-12, 12), st.floats(-12, 12)),
       y_cmd=st.tuples(st.floats(-1, 1), st.floats(-1, 1)))
def test_kernel_step_equals_the_reference_step_on_any_state(x, y, heading, vel, spin, y_cmd):
    # issue 18: one compiled step equals the numpy reference step (to 1e-12, the tolerance
    # the contract allows; the arithmetic is the same, so it is bit for bit in practice)
    # from any state in free space, near walls and boxes, with any velocities
    from hypothesis import assume

    from predinfo_theory.arena import World

    try:
        w = World(Arena.paper(), 1, start=(x, y, heading))
    except ValueError:  # the start overlaps a box or a wall
        assume(False)
    w.state.vx[:], w.state.vy[:], w.state.omega[:] = vel
    w.state.spin[:] = spin
    ref = World(Arena.paper(), 1, start=(x, y, heading))
    ref.state = w.state.copy()
    for _ in range(3):
        w.step(np.array([y_cmd]))
        ref.reference_step(np.array([y_cmd]))
        assert np.abs(w.state.S - ref.state.S).max() <= 1e-12
        assert np.array_equal(w.state.in_contact, ref.state.in_contact)
