"""The trapezoid grid and the Gaussian noise kernel of the Nystrom transfer operators.

One home for the two pieces the one-channel operator (:mod:`.operator`, :mod:`.spectral`,
:mod:`.landmarks`) and the two-channel loop (:mod:`predinfo_theory.coupled_loop`) share:
nodes with trapezoid weights, and ``N(x'; m, sigma^2)``.  Private to the package.

May import: numpy.
"""

from __future__ import annotations

import math

import numpy as np

__all__: list[str] = []


def _trapezoid(lo: float, hi: float, n: int):
    """Nodes ``x`` (``n`` equally spaced on [lo, hi]) and their trapezoid weights ``w``."""
    x = np.linspace(lo, hi, n)
    w = np.full(n, x[1] - x[0])
    w[0] *= 0.5
    w[-1] *= 0.5
    return x, w


def _gauss(d: np.ndarray, sigma: float) -> np.ndarray:
    """N(d; 0, sigma^2) for ``d`` already divided by sigma."""
    return np.exp(-0.5 * d * d) / (sigma * math.sqrt(2 * math.pi))
