"""Exact infinite-sample limit of the paper's binned (plug-in) estimates.

The simulated estimates of Fig. 3 use 30 equal bins on [-1, 1]; :func:`binned_quantities`
integrates the stationary density of :mod:`predinfo_theory.transfer` and the Gaussian
kernel over the bins, giving the values those estimates converge to as the run grows.
Public names are re-exported by :mod:`predinfo_theory.transfer`.

May import: numpy, scipy.special, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`.operator`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._units import from_bits, unit_name
from .._validation import check_finite, check_int, check_memory, check_pair
from .operator import _check_n, _check_sigma, stationary_density

__all__ = ["binned_quantities", "BinnedQuantities"]


@dataclasses.dataclass(frozen=True, eq=False)
class BinnedQuantities:
    """Exact infinite-sample limit of the binned plug-in estimates (units of ``base``).

    Attributes
    ----------
    mi : float
        Binned ``I(A; B) = H(A) + H(B) - H(A, B)`` of the bin indices A = bin(X_t),
        B = bin(X_{t+1}) (the limit of the 30-bin MI estimate of Fig. 3).
    entropy : float
        ``H(A)``, the discrete entropy of the stationary bin probabilities.
    conditional_entropy : float
        ``H(B | A) = H(A, B) - H(A)``.
    joint : ndarray (bins, bins)
        ``joint[i, j] = P(X_t in bin i, X_{t+1} in bin j)``.
    unit : str
        The unit of the information values (``"bit"`` for ``base=2``, see
        :func:`predinfo_theory._units.unit_name`).
    """

    mi: float
    entropy: float
    conditional_entropy: float
    joint: np.ndarray
    unit: str = "bit"

    def __repr__(self) -> str:
        return (f"BinnedQuantities(mi={self.mi:.6g}, entropy={self.entropy:.6g}, "
                f"conditional_entropy={self.conditional_entropy:.6g}, "
                f"joint {self.joint.shape[0]}x{self.joint.shape[1]} bins, {self.unit})")


def _plogp(q: np.ndarray) -> float:
    q = q[q > 0]
    return float(-np.sum(q * np.log2(q)))


def binned_quantities(c: float, sigma: float, *, bins: int = 30,
                      value_range: tuple[float, float] = (-1.0, 1.0), base: float = 2,
                      nodes: int | None = None) -> BinnedQuantities:
    """Exact binned MI, H and H_cond of the stationary process (the paper's estimator limit).

    The simulated 30-bin estimates of Fig. 3 (bins on ``value_range``, values outside clamped to
    the edge bins) converge to these values as the run length grows, *not* to the
    differential-entropy MI of :func:`exact_mutual_information`: binning loses the
    information finer than a bin (binned MI < exact MI, by a lot when sigma is much
    smaller than the bin width), and the binned entropies are discrete (Shannon) entropies
    of the bin probabilities, not differential entropies.

    Returns
    -------
    BinnedQuantities
        ``mi = H(A) + H(B) - H(A, B)``, ``entropy = H(A)``, ``conditional_entropy =
        H(A, B) - H(A)`` of the bin indices A = bin(X_t), B = bin(X_{t+1}), and ``joint``.

    Notes
    -----
    Marginal and transition bin probabilities are integrated exactly against the Gaussian
    kernel (``ndtr``); the joint ``int_{bin i} p(x) P(x' in bin j | x) dx`` by 12-point
    Gauss-Legendre panels no wider than ``sigma / max(1, |c|)``, with p from the Nystrom
    interpolant.

    Examples
    --------
    >>> from predinfo_theory.transfer import exact_mutual_information
    >>> b = binned_quantities(0.5, 0.1)
    >>> round(float(b.joint.sum()), 10), b.mi < exact_mutual_information(0.5, 0.1)
    (1.0, True)
    """
    from scipy.special import ndtr

    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    bins = check_int("bins", bins, minimum=2)
    lo, hi = check_pair("value_range", value_range, low=-1e100, high=1e100)
    from_bits(1.0, base)  # validates base before any work
    # the quadrature holds (points, bins) arrays, points >= 12 per bin
    check_memory("bins**2", 8.0 * 3 * 12 * bins * bins, alternative="fewer bins")
    d = stationary_density(c, sigma, nodes=_check_n(nodes, c, sigma), refine=False)
    edges = np.linspace(lo, hi, bins + 1)
    big = d.nodes[-1]
    lims = np.clip(np.concatenate([[-big], edges[1:-1], [big]]), -big, big)
    gx, gw = np.polynomial.legendre.leggauss(12)
    width = sigma / max(1.0, c)
    ys, ws, idx = [], [], []
    for i in np.arange(bins):
        a, b = lims[i], lims[i + 1]
        if b <= a:
            continue
        k = int(math.ceil((b - a) / width))
        t = np.linspace(a, b, k + 1)
        half = 0.5 * np.diff(t)
        ys.append(((gx[None, :] + 1) * half[:, None] + t[:-1, None]).ravel())
        ws.append((gw[None, :] * half[:, None]).ravel())
        idx.append(np.full(ys[-1].size, i))
    y, wy, iy = np.concatenate(ys), np.concatenate(ws), np.concatenate(idx)
    py = d(y)
    inner = np.concatenate([[-np.inf], edges[1:-1], [np.inf]])
    cdf = ndtr((inner[None, :] - np.tanh(c * y)[:, None]) / sigma)
    trans = np.diff(cdf, axis=1)  # P(x' in bin j | y)
    joint = np.zeros((bins, bins))
    np.add.at(joint, iy, (wy * py)[:, None] * trans)
    joint /= joint.sum()
    h_a = _plogp(joint.sum(axis=1))
    h_b = _plogp(joint.sum(axis=0))
    h_ab = _plogp(joint.ravel())
    return BinnedQuantities(float(from_bits(h_a + h_b - h_ab, base)), float(from_bits(h_a, base)),
                            float(from_bits(h_ab - h_a, base)), joint, unit_name(base))
