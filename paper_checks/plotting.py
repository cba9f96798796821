"""Matplotlib glue shared by the checks: the Agg set-up and savefig; the drawings (the
arena, a robot, a trajectory) are :mod:`predinfo_theory.plotting`'s, re-exported here.
:func:`savefig` writes through
:func:`predinfo_theory.sweeps.files.atomic_write`, so a figure never replaces or truncates a
path that is not a regular file.

Nothing here computes a number of the report; these functions only draw.  Import
:func:`pyplot` instead of ``matplotlib.pyplot`` in a check, so that the Agg backend is
chosen once (no display needed).  May import matplotlib and numpy only (the arena objects
are passed in), :mod:`predinfo_theory.plotting` and :mod:`predinfo_theory.sweeps.files`.
"""

from __future__ import annotations

from predinfo_theory.plotting import draw_arena, draw_grid, draw_robot, draw_trajectory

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
