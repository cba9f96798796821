"""Independent numeric routes of the check modules (a few lines each, not library API).

Each function recomputes a quantity of :mod:`predinfo_theory` by another route (quadrature,
plain loops), so a check can compare the two.  May import: numpy, scipy and the standard
library.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["c_eff_quadrature"]


def c_eff_quadrature(c: float, sigma: float) -> float:
    """c_eff of eqs. (27)-(28) by a route independent of :mod:`predinfo_theory.meanfield`:
    k = c E[tanh(c x)/(c x)], x ~ N(0, sigma^2/(1 - k^2)) (eq. 13 at k), by 80-point
    Gauss-Hermite quadrature and a bracketing root on the largest root in (0, 1)."""
    from scipy.optimize import brentq

    t, w = np.polynomial.hermite_e.hermegauss(80)
    w = w / w.sum()

    def f(k):
        z = c * math.sqrt(sigma * sigma / (1 - k * k)) * t
        gam = np.where(np.abs(z) < 1e-12, 1.0, np.tanh(z) / np.where(z == 0, 1, z))
        return c * float(np.dot(w, gam)) - k

    ks = np.linspace(0.0, 1 - 1e-9, 400)
    vals = np.array([f(k) for k in ks])
    up = np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))
    return float(brentq(f, ks[up[-1]], ks[up[-1] + 1], xtol=1e-14)) if up.size else 0.0
