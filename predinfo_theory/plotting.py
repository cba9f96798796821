"""Matplotlib drawings of the paper's objects: the arena and robot trajectories, information
curves against the gain with the exact curve, stationary densities, the coupled-loop maps.

Every function draws on the :class:`matplotlib.axes.Axes` ``ax`` it is given (a new figure
when ``ax`` is None, for the curve functions) and returns that Axes (its figure is
``ax.figure``); none of them chooses a backend, saves or shows a figure.  matplotlib is
imported inside the functions only: ``import predinfo_theory.plotting`` (and
``import predinfo_theory``) never imports it, so the package works without a display or
without matplotlib until something is drawn.  The numbers come from the package's exact
routes (:func:`~predinfo_theory.exact_mutual_information`,
:func:`~predinfo_theory.stationary_density`, :func:`~predinfo_theory.loop_stationary_density`)
or from the arrays passed in; nothing here estimates.

>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from predinfo_theory import arena, plotting
>>> ax = plotting.draw_arena(None, arena.Arena.paper())
>>> len(ax.patches)  # walls, floor and the 16 boxes
18

May import: numpy, :mod:`predinfo_theory._validation`; matplotlib,
:mod:`predinfo_theory.transfer` and :mod:`predinfo_theory.coupled_loop` inside the functions.
"""

from __future__ import annotations

import numpy as np

from ._validation import check_int, renamed_argument

__all__ = ["draw_arena", "draw_grid", "draw_robot", "draw_trajectory", "plot_information",
           "plot_stationary_density", "plot_loop_density", "plot_loop_map"]

_QUANTITIES = {
    "mi": ("exact_mutual_information", "$I(X_{t+1}; X_t)$"),
    "entropy": ("exact_entropy", "$H(X)$"),
    "conditional_entropy": ("exact_conditional_entropy", "$H(X_{t+1} \\mid X_t)$"),
}


def _axes(ax, **subplot_kw):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.subplots(**subplot_kw)[1]


def draw_arena(ax, arena, *, walls: bool = True, margin: float = 0.5):
    """Draw the walls, floor and obstacles of an arena; equal aspect, limits set.

    Parameters
    ----------
    ax : matplotlib Axes or None
        Where to draw (None: a new figure).
    arena : predinfo_theory.arena.Arena
        Floor ``[-half_width, half_width] x [-half_height, half_height]``, boxes and discs.
    walls : bool
        Walls of ``arena.wall_thickness`` in dark grey on a light floor; ``False``: the
        inner outline of the floor only (as under a trajectory).
    margin : float
        Space around the floor, in metres, in the data limits.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``, with one patch per wall rectangle / floor, box and disc.
    """
    from matplotlib.patches import Circle, Rectangle

    ax = _axes(ax)
    hw, hh, t = arena.half_width, arena.half_height, arena.wall_thickness
    if walls:
        ax.add_patch(Rectangle((-hw - t, -hh - t), 2 * (hw + t), 2 * (hh + t), fc="0.35",
                               zorder=0))
        ax.add_patch(Rectangle((-hw, -hh), 2 * hw, 2 * hh, fc="0.97", zorder=0.1))
    else:
        ax.add_patch(Rectangle((-hw, -hh), 2 * hw, 2 * hh, fill=False, lw=2))
    for cx, cy, bx, by in arena.boxes:
        ax.add_patch(Rectangle((cx - bx, cy - by), 2 * bx, 2 * by, fc="0.55", zorder=1))
    for cx, cy, r in arena.discs:
        ax.add_patch(Circle((cx, cy), r, fc="0.55", zorder=1))
    ax.set(xlim=(-hw - margin, hw + margin), ylim=(-hh - margin, hh + margin), aspect="equal")
    return ax


def draw_grid(ax, arena, cells: int = 10, *, bins=None):
    """Draw the ``cells x cells`` floor cells of the spatial entropy as thin lines.

    Parameters
    ----------
    ax : matplotlib Axes
    arena : predinfo_theory.arena.Arena
    cells : int
        Cells per side (:func:`predinfo_theory.arena.measures.spatial_entropy`'s ``cells``;
        ``bins`` up to 0.3, accepted with a ``DeprecationWarning``).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``, with ``2 (cells - 1)`` new lines (the inner cell borders).
    """
    cells = check_int("cells", renamed_argument("cells", cells, "bins", bins, 10), minimum=1)
    hw, hh = arena.half_width, arena.half_height
    for k in range(1, cells):
        v = -hw + k * 2 * hw / cells
        ax.plot([v, v], [-hh, hh], color="0.8", lw=0.5, zorder=0.5)
        w = -hh + k * 2 * hh / cells
        ax.plot([-hw, hw], [w, w], color="0.8", lw=0.5, zorder=0.5)
    return ax


def draw_robot(ax, world, i: int = 0, *, arrow: bool = True):
    """Draw the body and wheels of robot ``i`` of a world, with an arrow along its heading.

    Parameters
    ----------
    ax : matplotlib Axes
    world : predinfo_theory.arena.World
        Its :meth:`~predinfo_theory.arena.World.outline` gives body corners and wheels.
    i : int
        Robot index.
    arrow : bool
        Draw the heading arrow (length 1.6).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``, with a body polygon and two wheel circles.
    """
    from matplotlib.patches import Circle, Polygon

    body, wheels, r = world.outline(i)
    ax.add_patch(Polygon(body, fc="C1", ec="k", zorder=3))
    for w in wheels:
        ax.add_patch(Circle(w, r, fc="C0", alpha=0.8, zorder=4))
    if arrow:
        x, y, th = world.pose[i]
        ax.annotate("", xy=(x + 1.6 * np.cos(th), y + 1.6 * np.sin(th)), xytext=(x, y),
                    arrowprops=dict(arrowstyle="->", color="k"), zorder=5)
    return ax


def draw_trajectory(ax, arena, track, *, title: str = "", lw: float = 0.4):
    """Draw the arena's floor outline and a body-centre track on it, the start marked.

    Parameters
    ----------
    ax : matplotlib Axes or None
        Where to draw (None: a new figure).
    arena : predinfo_theory.arena.Arena
    track : array_like, shape (n_steps, 2)
        Body-centre positions ``(x, y)``, time first (e.g. ``run(...).poses[:, k, 0, :2]``).
    title : str
        Axes title (small font), if any.
    lw : float
        Line width of the track.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``: the track is its first line (``ax.lines[0]``), the start ``arena.start``
        (a red star) the second; no ticks.

    Raises
    ------
    ValueError
        If ``track`` is not of shape ``(n_steps, 2)``.
    """
    track = np.asarray(track, dtype=float)
    if track.ndim != 2 or track.shape[1] != 2:
        raise ValueError(f"track must have shape (n_steps, 2), got shape {track.shape}")
    ax = draw_arena(ax, arena, walls=False, margin=0.3)
    ax.plot(track[:, 0], track[:, 1], lw=lw, color="C0")
    ax.plot(*arena.start, "r*", ms=8)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)
    return ax


def plot_information(c, sigma: float, estimates=None, *, quantity: str = "mi",
                     exact=True, base: float = 2, label: str | None = None, ax=None):
    """Plot an information quantity of the noisy tanh map against the gain ``c``.

    Parameters
    ----------
    c : array_like, 1-D
        Gains, > 0 (the x values).
    sigma : float
        Noise standard deviation, > 0.
    estimates : array_like, optional
        Estimated values at ``c`` (same shape, in units of ``base``), drawn as markers.
    quantity : {"mi", "entropy", "conditional_entropy"}
        ``I(X_{t+1}; X_t)`` (eqs. 16, 21), ``H(X)`` or ``H(X_{t+1} | X_t)``.
    exact : bool or array_like, 1-D
        Also draw the exact curve (a line, from
        :func:`~predinfo_theory.exact_mutual_information`,
        :func:`~predinfo_theory.exact_entropy` or
        :func:`~predinfo_theory.exact_conditional_entropy`): ``True`` at ``c``, an array at
        those gains (a finer grid than the estimates'), ``False`` not at all.
    base : float
        Logarithm base of the values (2: bits).
    label : str, optional
        Legend label of the estimates (default ``"estimate"``).
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib.axes.Axes
        The exact curve is the line labelled ``"exact"`` (its data are the gains and the
        exact values), the estimates the line labelled ``label``; a legend, axis labels with the
        unit.

    Raises
    ------
    ValueError
        Unknown ``quantity``, ``estimates`` of another shape than ``c``, or nothing to draw.
    """
    from . import transfer

    if quantity not in _QUANTITIES:
        raise ValueError(f"quantity must be one of {sorted(_QUANTITIES)}, got {quantity!r}")
    c = np.atleast_1d(np.asarray(c, dtype=float))
    if c.ndim != 1:
        raise ValueError(f"c must be 1-D, got shape {c.shape}")
    grid = c if exact is True else (None if exact is False or exact is None
                                    else np.atleast_1d(np.asarray(exact, dtype=float)))
    if estimates is None and grid is None:
        raise ValueError("nothing to draw: give estimates or exact=True")
    fn_name, symbol = _QUANTITIES[quantity]
    ax = _axes(ax)
    if grid is not None:
        fn = getattr(transfer, fn_name)
        values = np.array([fn(float(ci), sigma, base=base) for ci in grid])
        ax.plot(grid, values, "k-", lw=1.2, label="exact")
    if estimates is not None:
        est = np.asarray(estimates, dtype=float)
        if est.shape != c.shape:
            raise ValueError(f"estimates must have the shape of c {c.shape}, got {est.shape}")
        ax.plot(c, est, "o", ms=4, color="C0", label=label or "estimate")
    unit = {2: "bit", np.e: "nat"}.get(base, f"log base {base}")
    ax.set(xlabel="gain $c$", ylabel=f"{symbol} [{unit}]", title=f"$\\sigma = {sigma:g}$")
    ax.legend(fontsize=8)
    return ax


def plot_stationary_density(c, sigma: float, *, samples=None, bins: int = 60, ax=None):
    """Plot the exact stationary density of the noisy tanh map, for one or several gains.

    Parameters
    ----------
    c : float or array_like, 1-D
        Gain(s), > 0: one line each.
    sigma : float
        Noise standard deviation, > 0.
    samples : array_like, optional
        Simulated values (any shape, flattened), drawn as a density histogram (one ``c``).
    bins : int
        Histogram bins of ``samples``.
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib.axes.Axes
        One line per gain, labelled ``"c = ..."``, whose data are the Nystrom nodes and
        density values of :func:`predinfo_theory.stationary_density` (eq. 15); the
        histogram's bars, if any, are ``ax.patches``.

    Raises
    ------
    ValueError
        If ``samples`` is given with more than one gain.
    """
    from .transfer import stationary_density

    gains = np.atleast_1d(np.asarray(c, dtype=float))
    if samples is not None and gains.size != 1:
        raise ValueError(f"samples need exactly one gain c, got {gains.size}")
    ax = _axes(ax)
    if samples is not None:
        ax.hist(np.ravel(samples), bins=bins, density=True, color="0.8", label="samples")
    for k, ci in enumerate(gains):
        d = stationary_density(float(ci), sigma)
        ax.plot(d.nodes, d.values, color=f"C{k}", label=f"c = {ci:g}")
    ax.set(xlabel="$x$", ylabel="stationary density $p(x)$", title=f"$\\sigma = {sigma:g}$")
    ax.legend(fontsize=8)
    return ax


def plot_loop_density(C, sigma: float, *, ax=None, colorbar: bool = True):
    """Plot the exact stationary density of the two-channel loop as an image.

    Parameters
    ----------
    C : array_like, shape (2, 2)
        Controller matrix (eq. 2).
    sigma : float
        Noise standard deviation per channel, > 0.
    ax : matplotlib Axes, optional
    colorbar : bool
        Add a colour bar.

    Returns
    -------
    matplotlib.axes.Axes
        With one :class:`~matplotlib.collections.QuadMesh` whose values are
        ``loop_stationary_density(C, sigma).values.T`` (x_1 across, x_2 up).
    """
    from .coupled_loop import loop_stationary_density

    d = loop_stationary_density(C, sigma)
    ax = _axes(ax)
    mesh = ax.pcolormesh(d.nodes, d.nodes, d.values.T, shading="nearest")
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, label="$p(x_1, x_2)$")
    ax.set(xlabel="$x_1$ (left wheel)", ylabel="$x_2$ (right wheel)", aspect="equal")
    return ax


def plot_loop_map(result: dict, *, quantity: str = "mi", maximum=None, ax=None,
                  colorbar: bool = True, unit: str = "bit"):
    """Plot a coupled-loop MI map over a family of controllers, ``(d, c)`` as an image.

    Parameters
    ----------
    result : dict
        What :func:`predinfo_theory.coupled_loop.loop_mi_family` returns: ``c`` (nc,),
        ``d`` (nd,), ``mi`` and ``wheel_mi`` (nc, nd).
    quantity : {"mi", "wheel_mi"}
        The 2-D ``I(X_{t+1}; X_t)`` or one wheel's MI.
    maximum : object with ``c`` and ``d`` attributes, optional
        E.g. a :class:`~predinfo_theory.coupled_loop.LoopMIMaximum`: marked by a red star.
    ax : matplotlib Axes, optional
    colorbar : bool
        Add a colour bar labelled with ``unit``.
    unit : str
        Unit of the values (the ``base`` they were computed in).

    Returns
    -------
    matplotlib.axes.Axes
        With one QuadMesh of ``result[quantity]`` (coupling ``d`` across, gain ``c`` up)
        and, with ``maximum``, a line of one point at ``(maximum.d, maximum.c)``.

    Raises
    ------
    ValueError
        Unknown ``quantity`` or a map whose shape is not ``(len(c), len(d))``.
    """
    if quantity not in ("mi", "wheel_mi"):
        raise ValueError(f"quantity must be 'mi' or 'wheel_mi', got {quantity!r}")
    c, d = np.asarray(result["c"], dtype=float), np.asarray(result["d"], dtype=float)
    z = np.asarray(result[quantity], dtype=float)
    if z.shape != (c.size, d.size):
        raise ValueError(f"result[{quantity!r}] must have shape {(c.size, d.size)}, "
                         f"got {z.shape}")
    ax = _axes(ax)
    mesh = ax.pcolormesh(d, c, z, shading="nearest")
    if colorbar:
        ax.figure.colorbar(mesh, ax=ax, label=unit)
    if maximum is not None:
        ax.plot([maximum.d], [maximum.c], "r*", ms=12, label="maximum")
    what = "$I(X_{t+1}; X_t)$" if quantity == "mi" else "wheel $I(X_{1,t+1}; X_{1,t})$"
    ax.set(xlabel="$d$ (coupling)", ylabel="gain $c$", title=what)
    return ax
