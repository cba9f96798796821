"""predinfo_theory.plotting draws what it is given: artists, data limits and line data are
checked against the inputs and the exact routes (Agg backend, set by tests/conftest.py)."""

import subprocess
import sys

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.patches import Circle, Polygon, Rectangle

import predinfo_theory as pt
from predinfo_theory import plotting
from predinfo_theory.arena import Arena, World


@pytest.fixture
def ax():
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


def test_importing_the_module_does_not_import_matplotlib():
    code = ("import sys, predinfo_theory, predinfo_theory.plotting as p; "
            "p.__all__; assert 'matplotlib' not in sys.modules, 'matplotlib imported'; "
            "assert 'scipy' not in sys.modules, 'scipy imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_the_module_is_public():
    # imported as predinfo_theory.plotting (like predinfo_theory.display); once imported it is
    # the package's attribute too
    assert pt.plotting is plotting
    assert set(plotting.__all__) >= {"draw_arena", "draw_trajectory", "plot_information",
                                     "plot_stationary_density", "plot_loop_map"}


def test_arena_patches_and_limits(ax):
    a = Arena.paper()
    assert plotting.draw_arena(ax, a, margin=0.6) is ax
    rects = [p for p in ax.patches if isinstance(p, Rectangle)]
    assert len(rects) == 2 + len(a.boxes)  # walls, floor, boxes
    hw, hh, t = a.half_width, a.half_height, a.wall_thickness
    assert rects[0].get_xy() == (-hw - t, -hh - t) and rects[0].get_width() == 2 * (hw + t)
    assert rects[1].get_width() == 2 * hw and rects[1].get_height() == 2 * hh
    for r, (cx, cy, bx, by) in zip(rects[2:], a.boxes, strict=True):
        assert np.allclose(r.get_xy(), (cx - bx, cy - by))
        assert np.isclose(r.get_width(), 2 * bx) and np.isclose(r.get_height(), 2 * by)
    assert ax.get_xlim() == (-hw - 0.6, hw + 0.6) and ax.get_ylim() == (-hh - 0.6, hh + 0.6)
    assert ax.get_aspect() == 1.0


def test_arena_discs_and_outline_only(ax):
    a = Arena(half_width=3, half_height=2, boxes=[], discs=[[1.0, -0.5, 0.4]])
    plotting.draw_arena(ax, a, walls=False)
    (outline, disc) = ax.patches
    assert isinstance(outline, Rectangle) and not outline.get_fill()
    assert isinstance(disc, Circle) and disc.center == (1.0, -0.5) and disc.radius == 0.4


def test_a_new_figure_when_no_axes_is_given():
    ax = plotting.draw_arena(None, Arena.paper())
    assert ax.figure is not None and len(ax.patches) == 18
    plt.close(ax.figure)


def test_trajectory_line_is_the_track(ax):
    a = Arena.paper()
    rng = np.random.default_rng(1)
    track = np.cumsum(rng.normal(0, 0.2, (300, 2)), axis=0) + a.start
    plotting.draw_trajectory(ax, a, track, title="c = 1.1", lw=0.7)
    line, start = ax.lines
    assert np.array_equal(line.get_xdata(), track[:, 0])
    assert np.array_equal(line.get_ydata(), track[:, 1]) and line.get_linewidth() == 0.7
    assert np.array_equal(np.ravel(start.get_xydata()), a.start)
    assert ax.get_title() == "c = 1.1" and len(ax.get_xticks()) == 0
    assert ax.get_xlim() == (-a.half_width - 0.3, a.half_width + 0.3)
    with pytest.raises(ValueError, match=r"track must have shape \(n_steps, 2\)"):
        plotting.draw_trajectory(ax, a, track.T)


def test_grid_and_robot(ax):
    a = Arena.paper()
    plotting.draw_grid(ax, a, cells=5)
    assert len(ax.lines) == 2 * 4
    xs = sorted({float(line.get_xdata()[0]) for line in ax.lines[::2]})
    assert np.allclose(xs, -a.half_width + np.arange(1, 5) * 2 * a.half_width / 5)
    world = World(a, n_chains=2, rng=0)
    plotting.draw_robot(ax, world, 1)
    body, wheels, r = world.outline(1)
    poly = [p for p in ax.patches if isinstance(p, Polygon)]
    circles = [p for p in ax.patches if isinstance(p, Circle)]
    assert len(poly) == 1 and np.allclose(poly[0].get_xy()[:4], body)
    assert np.allclose([c.center for c in circles], wheels)
    assert all(c.radius == r for c in circles)
    assert len(ax.texts) == 1  # the heading arrow


def test_information_curve_is_the_exact_curve_and_the_estimates(ax):
    c = np.array([0.6, 1.0, 1.4])
    est = np.array([0.2, 0.9, 1.0])
    plotting.plot_information(c, 0.3, est, label="binned", ax=ax)
    exact, marks = ax.lines
    assert exact.get_label() == "exact" and marks.get_label() == "binned"
    assert np.array_equal(exact.get_xdata(), c)
    assert np.allclose(exact.get_ydata(), [pt.exact_mutual_information(ci, 0.3) for ci in c])
    assert np.array_equal(marks.get_xdata(), c) and np.array_equal(marks.get_ydata(), est)
    assert "bit" in ax.get_ylabel() and ax.get_legend() is not None


def test_information_curve_on_its_own_grid_and_other_quantities(ax):
    fine = np.linspace(0.8, 1.2, 3)
    plotting.plot_information([1.0], 0.3, [1.2], quantity="entropy", exact=fine, base=np.e,
                              ax=ax)
    exact, marks = ax.lines
    assert np.array_equal(exact.get_xdata(), fine)
    assert np.allclose(exact.get_ydata(), [pt.exact_entropy(x, 0.3, base=np.e) for x in fine])
    assert "nat" in ax.get_ylabel() and "H(X)" in ax.get_ylabel()
    with pytest.raises(ValueError, match="quantity must be one of"):
        plotting.plot_information([1.0], 0.3, quantity="te", ax=ax)
    with pytest.raises(ValueError, match="estimates must have the shape of c"):
        plotting.plot_information([1.0, 1.1], 0.3, [1.0], exact=False, ax=ax)
    with pytest.raises(ValueError, match="nothing to draw"):
        plotting.plot_information([1.0], 0.3, exact=False, ax=ax)


def test_stationary_density_lines_and_histogram(ax):
    samples = pt.simulate_map(1.2, 0.3, 2000, rng=3)
    plotting.plot_stationary_density(1.2, 0.3, samples=samples, bins=20, ax=ax)
    d = pt.stationary_density(1.2, 0.3)
    (line,) = ax.lines
    assert np.array_equal(line.get_xdata(), d.nodes) and np.array_equal(line.get_ydata(),
                                                                         d.values)
    assert line.get_label() == "c = 1.2" and len(ax.patches) == 20
    heights = np.array([p.get_height() for p in ax.patches])
    widths = np.array([p.get_width() for p in ax.patches])
    assert np.isclose(np.sum(heights * widths), 1.0)  # a density histogram
    ax.cla()
    plotting.plot_stationary_density([0.5, 1.5], 0.3, ax=ax)
    assert [line.get_label() for line in ax.lines] == ["c = 0.5", "c = 1.5"]
    with pytest.raises(ValueError, match="exactly one gain"):
        plotting.plot_stationary_density([0.5, 1.5], 0.3, samples=samples, ax=ax)


def test_loop_density_image(ax):
    C = np.array([[0.8, 0.2], [0.2, 0.8]])
    plotting.plot_loop_density(C, 0.3, ax=ax)
    (mesh,) = [a for a in ax.collections if isinstance(a, QuadMesh)]
    d = pt.loop_stationary_density(C, 0.3)
    assert np.allclose(np.asarray(mesh.get_array()).reshape(d.values.shape), d.values.T)
    assert len(ax.figure.axes) == 2  # and its colour bar


def test_loop_map_image_and_maximum(ax):
    r = {"c": np.array([0.8, 1.0]), "d": np.array([0.0, 0.2, 0.4]),
         "mi": np.arange(6.0).reshape(2, 3), "wheel_mi": -np.arange(6.0).reshape(2, 3)}

    class Max:
        c, d = 1.0, 0.2

    plotting.plot_loop_map(r, quantity="wheel_mi", maximum=Max(), ax=ax, colorbar=False)
    (mesh,) = ax.collections
    assert np.array_equal(np.asarray(mesh.get_array()).reshape(2, 3), r["wheel_mi"])
    (star,) = ax.lines
    assert np.array_equal(star.get_xydata(), [[0.2, 1.0]])
    x0, x1 = ax.get_xlim()
    assert x0 <= -0.1 and x1 >= 0.5  # "nearest" cells are centred on the d values
    assert len(ax.figure.axes) == 1
    with pytest.raises(ValueError, match="must have shape"):
        plotting.plot_loop_map({**r, "mi": np.zeros((3, 2))}, ax=ax)
    with pytest.raises(ValueError, match="quantity must be"):
        plotting.plot_loop_map(r, quantity="te", ax=ax)
