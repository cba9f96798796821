"""Behavioural measures of arena runs (Sec. 4.3, Figs. 3-4): spatial entropy and the like.

These work on visit counts and per-step flags accumulated while a run streams, so that a
600 000-step run never has to be held in memory.  Information is in bits unless ``base``.
"""

from __future__ import annotations

import numpy as np

from .._units import check_base
from .._validation import check_int, renamed_argument
from ..information import entropy_from_counts

__all__ = ["FINE_BINS", "coarsen_counts", "spatial_entropy", "cells_visited",
           "radius_of_gyration", "BLOCK_SPEED",
           "BLOCK_TURN", "BLOCK_WHEEL", "DEADLOCK_STEPS"]

#: visit counts are accumulated on FINE_BINS x FINE_BINS cells and coarsened on demand
FINE_BINS = 60
#: "blocked": in contact, centre-of-mass speed below BLOCK_SPEED x top speed, yaw rate
#: below BLOCK_TURN x top turn rate, while a wheel turns faster than BLOCK_WHEEL x max rate
BLOCK_SPEED = 0.05
BLOCK_TURN = 0.05
BLOCK_WHEEL = 0.2
#: a blocked spell of at least DEADLOCK_STEPS steps (3 s at dt = 0.01) counts as a deadlock
DEADLOCK_STEPS = 300


def coarsen_counts(fine, cells: int = 10, *, name: str = "cells", bins=None) -> np.ndarray:
    """Visit counts (..., FINE_BINS**2) on the fine grid summed to (..., cells, cells).

    ``cells`` must divide :data:`FINE_BINS` (1, 2, 3, 4, 5, 6, 10, 12, 15, 20, 30, 60).
    """
    cells = renamed_argument("cells", cells, "bins", bins, 10)
    cells = check_int(name, cells, minimum=1)
    if FINE_BINS % cells:
        raise ValueError(f"{name} must divide {FINE_BINS}, got {cells}")
    f = np.asarray(fine).reshape(*np.shape(fine)[:-1], FINE_BINS, FINE_BINS)
    k = FINE_BINS // cells
    return f.reshape(*f.shape[:-2], cells, k, cells, k).sum(axis=(-3, -1))


def spatial_entropy(fine_counts, cells: int = 10, *, base=2, name: str = "cells", bins=None):
    """Shannon entropy of the visited-cell distribution on a ``cells`` x ``cells`` floor grid.

    Parameters
    ----------
    fine_counts : array_like (..., FINE_BINS**2)
        Visit counts (one per step) on the fine grid.
    cells : int
        Cells per side (the paper: 10, so at most log2(100) = 6.64 bits); ``bins`` up to
        0.3 (accepted with a ``DeprecationWarning``).
    base : float

    Returns
    -------
    float or ndarray (...)
    """
    check_base(base)
    cells = renamed_argument("cells", cells, "bins", bins, 10)
    c = coarsen_counts(fine_counts, cells, name=name)
    return entropy_from_counts(c.reshape(*c.shape[:-2], -1), base=base)


def cells_visited(fine_counts, cells: int = 10, *, name: str = "cells", bins=None):
    """Number of ``cells`` x ``cells`` cells with at least one visit (int array (...))."""
    cells = renamed_argument("cells", cells, "bins", bins, 10)
    c = coarsen_counts(fine_counts, cells, name=name)
    return (c > 0).sum(axis=(-2, -1))


def radius_of_gyration(fine_counts, half_width: float, half_height: float):
    """Root-mean-square distance of the visited positions from their mean (the fine-grid
    cell centres weighted by the visits; resolution 2 half_width / FINE_BINS), (...)."""
    f = np.asarray(fine_counts, dtype=float).reshape(*np.shape(fine_counts)[:-1],
                                                     FINE_BINS, FINE_BINS)
    cx = (np.arange(FINE_BINS) + 0.5) * (2 * half_width / FINE_BINS) - half_width
    cy = (np.arange(FINE_BINS) + 0.5) * (2 * half_height / FINE_BINS) - half_height
    w = f / f.sum(axis=(-2, -1), keepdims=True)
    px, py = w.sum(axis=-1), w.sum(axis=-2)  # marginals over x (first axis) and y
    mx, my = (px * cx).sum(-1), (py * cy).sum(-1)
    vx = (px * cx ** 2).sum(-1) - mx ** 2
    vy = (py * cy ** 2).sum(-1) - my ** 2
    return np.sqrt(np.maximum(vx + vy, 0.0))
