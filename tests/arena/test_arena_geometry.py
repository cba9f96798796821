"""Arena layout, signed distances and validation (NOTES.md "original simulation" table)."""

import numpy as np
import pytest

from predinfo_theory.arena import Arena, RobotParams, World
from predinfo_theory.arena.geometry import box_signed_distance


def test_paper_layout():
    a = Arena.paper()
    assert (a.half_width, a.half_height, a.wall_thickness) == (9.0, 9.0, 0.2)
    assert a.boxes.shape == (16, 4) and np.all(a.boxes[:, 2:] == 0.75)
    assert sorted(set(a.boxes[:, 0])) == [-6, -2, 2, 6]
    assert sorted(set(a.boxes[:, 1])) == [-5, -1, 3, 7]
    # start (-5, 5): nearest box corners (-5.25, 3.75) and (-5.25, 6.25), distance
    # sqrt(0.25^2 + 1.25^2) = 1.2748; the robot's largest extent from its body centre is
    # 1.065 (capsule end), so every heading fits
    assert a.clearance(-5, 5) == pytest.approx(np.hypot(0.25, 1.25), abs=1e-12)
    assert RobotParams().bounding_radius + RobotParams().com_offset < a.clearance(-5, 5)
    for th in np.linspace(-np.pi, np.pi, 37):
        World(a, start=(-5, 5, th))  # no ValueError at any heading


def test_box_signed_distance_analytic():
    boxes = np.array([[0.0, 0.0, 1.0, 0.5]])
    d, nx, ny = box_signed_distance(np.array([[3.0], [0.2], [2.0]]),
                                    np.array([[0.0], [0.1], [1.5]]), boxes)
    assert d[:, 0] == pytest.approx([2.0, -0.4, np.sqrt(2.0)])  # outside / inside / corner
    assert (nx[0, 0], ny[0, 0]) == (1.0, 0.0)
    assert (nx[1, 0], ny[1, 0]) == (0.0, 1.0)  # nearest face of the inside point: top
    assert (nx[2, 0], ny[2, 0]) == pytest.approx((2 ** -0.5, 2 ** -0.5))


def test_mirrored_and_cells():
    a = Arena.paper()
    m = a.mirrored()
    assert m.start == (5.0, 5.0)
    assert np.array_equal(m.boxes[:, 0], -a.boxes[:, 0])
    # the 10 x 10 grid of Fig. 3: cells of side 1.8, edge-clamped
    assert a.cell_index(-9.0, -9.0, 10) == 0
    assert a.cell_index(9.0, 9.0, 10) == 99
    assert a.cell_index(-9 + 1.8 * 2.5, -9 + 1.8 * 7.5, 10) == 27


def test_free_fraction():
    a = Arena.paper()
    # floor 18^2 = 324 minus 16 * 1.5^2 = 36: free fraction 288/324 = 0.8889 (grid of 181^2)
    assert a.free_fraction() == pytest.approx(288 / 324, abs=0.01)


@pytest.mark.parametrize("kwargs, match", [
    (dict(start=(-6.0, 3.0)), "inside obstacle box 2 at \\(-6, 3\\)"),
    (dict(start=(12.0, 0.0)), "outside the arena floor"),
    (dict(boxes=[[0, 0, 20, 20]], start=(0.0, 0.0)), "no free space"),
    (dict(half_width=-1.0), "half_width must be > 0, got -1.0"),
    (dict(boxes=[[0, 0, 0, 1]]), "half sides > 0"),
    (dict(discs=[[0, 0, -1]]), "radius > 0"),
    (dict(start=(np.nan, 0)), "start must be finite"),
])
def test_arena_bad_input(kwargs, match):
    base = dict(half_width=9.0, half_height=9.0, boxes=Arena.paper().boxes, start=(-5.0, 5.0))
    base.update(kwargs)
    with pytest.raises(ValueError, match=match):
        Arena(**base)


def test_robot_start_overlaps_obstacle():
    a = Arena.paper()
    # body centre 0.9 from the box (-6, 3)'s right face, heading into it: the capsule end
    # (1.065 ahead) is inside
    with pytest.raises(ValueError, match="overlaps box 2 at \\(-6, 3\\)"):
        World(a, start=(-5.25 + 0.9, 3.0, np.pi))
    with pytest.raises(ValueError, match="overlaps a wall"):
        World(a, start=(-8.5, 0.0, 0.0))
    with pytest.raises(ValueError, match="outside the arena floor"):
        World(a, start=(-9.5, 0.0, 0.0))
