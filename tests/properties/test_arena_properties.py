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
