"""Matplotlib glue shared by the checks and the notebooks: the Agg set-up, the arena, a
robot and a trajectory.  :func:`savefig` writes through
:func:`predinfo_theory.sweeps.files.atomic_write`, so a figure never replaces or truncates a
path that is not a regular file.

Nothing here computes a number of the report; these functions only draw.  Import
:func:`pyplot` instead of ``matplotlib.pyplot`` in a check, so that the Agg backend is
chosen once (no display needed).  May import matplotlib and numpy only (the arena objects
are passed in) and :mod:`predinfo_theory.sweeps.files`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["pyplot", "draw_arena", "draw_grid", "draw_robot", "draw_trajectory", "savefig"]


def pyplot(backend: str | None = "Agg"):
    """``matplotlib.pyplot`` with the non-interactive ``backend`` (``None``: keep the
    current one, as a notebook wants)."""
    import matplotlib

    if backend is not None:
        matplotlib.use(backend)
    import matplotlib.pyplot as plt

    return plt


def savefig(fig, path, dpi: int = 110) -> None:
    """Tight layout, write ``fig`` to ``path`` (atomically, the format from its suffix)
    and close it.

    Raises
    ------
    NotARegularFileError
        If ``path`` exists and is not a regular file (nothing is drawn or written).
    """
    import io
    from pathlib import Path

    from predinfo_theory.sweeps.files import atomic_write, check_target

    plt = pyplot(None)
    try:
        check_target(path)
        fig.tight_layout()
        buf = io.BytesIO()
        fig.savefig(buf, dpi=dpi, format=Path(path).suffix.lstrip(".") or "png")
        atomic_write(path, buf.getvalue())
    finally:
        plt.close(fig)


def draw_arena(ax, arena, *, walls: bool = True, margin: float = 0.5) -> None:
    """Walls (dark grey, ``walls=False``: the inner outline only), floor and obstacles of
    an :class:`predinfo_theory.arena.Arena`; sets equal aspect and the limits."""
    from matplotlib.patches import Rectangle

    hw, hh, t = arena.half_width, arena.half_height, arena.wall_thickness
    if walls:
        ax.add_patch(Rectangle((-hw - t, -hh - t), 2 * (hw + t), 2 * (hh + t), fc="0.35",
                               zorder=0))
        ax.add_patch(Rectangle((-hw, -hh), 2 * hw, 2 * hh, fc="0.97", zorder=0.1))
    else:
        ax.add_patch(Rectangle((-hw, -hh), 2 * hw, 2 * hh, fill=False, lw=2))
    for cx, cy, bx, by in arena.boxes:
        ax.add_patch(Rectangle((cx - bx, cy - by), 2 * bx, 2 * by, fc="0.55", zorder=1))
    ax.set(xlim=(-hw - margin, hw + margin), ylim=(-hh - margin, hh + margin), aspect="equal")


def draw_grid(ax, arena, bins: int = 10) -> None:
    """The ``bins x bins`` floor cells of the spatial entropy, as thin lines."""
    hw, hh = arena.half_width, arena.half_height
    for k in range(1, bins):
        v = -hw + k * 2 * hw / bins
        ax.plot([v, v], [-hh, hh], color="0.8", lw=0.5, zorder=0.5)
        w = -hh + k * 2 * hh / bins
        ax.plot([-hw, hw], [w, w], color="0.8", lw=0.5, zorder=0.5)


def draw_robot(ax, world, i: int = 0, *, arrow: bool = True) -> None:
    """Body and wheels of robot ``i`` of a :class:`predinfo_theory.arena.World`, with an
    arrow along its heading."""
    from matplotlib.patches import Circle, Polygon

    body, wheels, r = world.outline(i)
    ax.add_patch(Polygon(body, fc="C1", ec="k", zorder=3))
    for w in wheels:
        ax.add_patch(Circle(w, r, fc="C0", alpha=0.8, zorder=4))
    if arrow:
        x, y, th = world.pose[i]
        ax.annotate("", xy=(x + 1.6 * np.cos(th), y + 1.6 * np.sin(th)), xytext=(x, y),
                    arrowprops=dict(arrowstyle="->", color="k"), zorder=5)


def draw_trajectory(ax, arena, track, *, title: str = "", lw: float = 0.4) -> None:
    """The arena and a body-centre track ``(n, 2)`` on it, with the start marked."""
    draw_arena(ax, arena, walls=False, margin=0.3)
    track = np.asarray(track)
    ax.plot(track[:, 0], track[:, 1], lw=lw, color="C0")
    ax.plot(*arena.start, "r*", ms=8)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)
