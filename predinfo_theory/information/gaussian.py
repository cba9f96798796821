"""Gaussian (covariance) MI estimator: exact for jointly Gaussian variables.

For the linear channel x_{t+1} = c x_t + ξ of the paper (eqs 11–17, lost in the text and
restored in NOTES.md) the pair (X_t, X_{t+1}) is jointly Gaussian and
I = −½ log₂(1 − c²); this estimator recovers it from the sample covariance.
"""

from __future__ import annotations

import math

import numpy as np

from ._core import Estimator

__all__ = ["Gaussian"]


_RCOND = 1e-12  # eigenvalue ratio below which a correlation matrix counts as singular


def _logdet(s: np.ndarray) -> float:
    """log det of a correlation matrix; -inf when (numerically) singular."""
    ev = np.linalg.eigvalsh(s)
    if ev[0] <= _RCOND * ev[-1]:
        return -math.inf
    return float(np.sum(np.log(ev)))


class Gaussian(Estimator):
    """MI of the Gaussian with the samples' mean and covariance.

    Notes
    -----
    I(X; Y) = ½ log(det Σ_x det Σ_y / det Σ_xy) with the maximum-likelihood covariance
    (divisor N).  The local value of sample t is
    log N(z_t; Σ_xy) / (N(x_t; Σ_x) N(y_t; Σ_y))
    = I − ½ (z_tᵀ Σ_xy⁻¹ z_t − x_tᵀ Σ_x⁻¹ x_t − y_tᵀ Σ_y⁻¹ y_t) (centred samples); with the
    ML covariance the quadratic forms average to d_xy − d_x − d_y = 0, so the mean of the
    locals is the estimate.  A singular joint covariance with regular marginals (an exact
    linear relation, smallest eigenvalue of the correlation matrix <= 1e-12 times the largest)
    raises ValueError (the MI is infinite); a constant dimension or linearly dependent
    dimensions within x or y raise ValueError.

    Examples
    --------
    >>> import numpy as np
    >>> rho = 0.6
    >>> z = np.tile([[1, 1], [1, -1], [-1, 1], [-1, -1]], (10, 1))   # uncorrelated, unit
    >>> x = z[:, 0]; y = rho * z[:, 0] + np.sqrt(1 - rho**2) * z[:, 1]  # corr exactly rho
    >>> bool(np.isclose(Gaussian().estimate(x, y), -0.5 * np.log2(1 - rho**2), atol=1e-12))
    True
    """

    name = "gaussian"

    def __init__(self):
        pass

    def _parts(self, x, y):
        z = np.hstack([x, y])
        top = np.max(np.abs(z), axis=0)
        z = z / np.where(top > 0, top, 1.0)  # MI is scale-free; no overflow near 1e308
        z = z - z.mean(axis=0)
        dx = x.shape[1]
        sd = np.sqrt(np.mean(z * z, axis=0))
        if np.any(sd == 0):
            j = int(np.flatnonzero(sd == 0)[0])
            name, col = ("x", j) if j < dx else ("y", j - dx)
            raise ValueError(f"{name} must not be constant: dimension {col} has zero variance")
        z = z / sd  # correlation scale: same MI, better conditioned determinants
        s = (z.T @ z) / z.shape[0]
        return z, s, dx

    def _mi_from_cov(self, s, dx) -> float:
        lx = _logdet(s[:dx, :dx])
        ly = _logdet(s[dx:, dx:])
        if not (math.isfinite(lx) and math.isfinite(ly)):
            bad = "x" if not math.isfinite(lx) else "y"
            raise ValueError(f"{bad} must have a non-singular covariance (its dimensions are "
                             "linearly dependent)")
        lxy = _logdet(s)
        if not math.isfinite(lxy):
            raise ValueError("x and y are linearly dependent (singular joint covariance): "
                             "their Gaussian MI is infinite")
        return max(0.5 * (lx + ly - lxy), 0.0)

    def _mi_nats(self, x, y) -> float:
        _, s, dx = self._parts(x, y)
        return self._mi_from_cov(s, dx)

    def _local_nats(self, x, y) -> np.ndarray:
        z, s, dx = self._parts(x, y)
        mi = self._mi_from_cov(s, dx)
        if not math.isfinite(mi):
            raise ValueError("x and y are linearly dependent: local Gaussian MI is infinite")

        def quad(zz, ss):
            return np.einsum("ij,ij->i", zz @ np.linalg.inv(ss), zz)

        q = quad(z, s) - quad(z[:, :dx], s[:dx, :dx]) - quad(z[:, dx:], s[dx:, dx:])
        return mi - 0.5 * q

    def _min_samples(self, dx, dy) -> int:
        return 10 * (dx + dy)
