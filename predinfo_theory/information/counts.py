"""Plug-in entropy and mutual information of histograms (counts).

These are the innermost kernels of every binned estimate in the package: the
streaming accumulator (:class:`~predinfo_theory.information.StreamingBinnedMI`),
the :class:`~predinfo_theory.information.Binned` estimator and the paper checks all
reduce to histograms and then call :func:`entropy_from_counts` / :func:`mi_from_counts`.
Both are vectorised over leading (batch) axes.

References
----------
N. Ay et al., Eur. Phys. J. B 63 (2008), eq. (16) and Appendix A.2 (I = 2H(X) − H(X, S));
the paper measured I(X_{t+1}; X_t) by a 30-bin plug-in estimate on [−1, 1].
G. Miller, "Note on the bias of information estimates" (1955): the first-order bias of the
plug-in entropy is −(m − 1)/(2N) nats, m the number of occupied bins.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .._units import check_base, from_bits
from .._validation import as_finite_array, check_flag

__all__ = ["entropy_from_counts", "mi_from_counts"]


def _as_counts(name: str, counts) -> np.ndarray:
    c = as_finite_array(name, counts)
    if c.ndim == 0:
        raise ValueError(f"{name} must be an array of histogram counts, got scalar {counts!r}")
    if c.size and np.any(c < 0):
        bad = c[c < 0].ravel()[0]
        raise ValueError(f"{name} must be >= 0, got an array containing {bad}")
    return c


def _check_mm_counts(name: str, c: np.ndarray) -> None:
    """Miller-Madow needs a sample size N: refuse non-integer counts (weights, probabilities)."""
    if c.size and np.any(c != np.round(c)):
        bad = c[c != np.round(c)].ravel()[0]
        raise ValueError(f"{name} must be integer counts for miller_madow=True (the correction "
                         f"(m - 1)/(2N) needs a sample size N), got {bad!r}")


def _normalised(c: np.ndarray, axes) -> tuple[np.ndarray, np.ndarray]:
    """Counts scaled per histogram by the power of two at their largest entry (so huge or
    denormal counts sum without overflow or underflow; a power of two scales exactly, so
    ordinary counts give bit-identical results) and the true totals N (inf on overflow)."""
    top = np.max(c, axis=axes, keepdims=True) if c.size else np.ones(c.shape)
    _, exponent = np.frexp(np.where(top > 0, top, 1.0))
    scale = np.ldexp(1.0, exponent - 1)  # cs in [1, 2): no overflow at 1e308
    cs = c / scale
    with np.errstate(over="ignore"):
        n = np.sum(cs, axis=axes) * np.squeeze(scale, axis=axes)
    return cs, n


def _plogq_sum(p: np.ndarray, q: np.ndarray, axes) -> np.ndarray:
    """sum over ``axes`` of p log2 q, with terms where p == 0 taken as 0."""
    pos = p > 0
    logq = np.log2(q, out=np.zeros(np.broadcast(p, q).shape), where=pos)
    return np.sum(p * logq, axis=axes)


def _finish(h_bits: np.ndarray, base):
    h = from_bits(h_bits, base)
    if np.ndim(h) == 0:
        return float(h)
    return np.asarray(h)


def entropy_from_counts(counts, *, axis=-1, base=2, miller_madow=False):
    """Plug-in (maximum-likelihood) Shannon entropy of histogram(s).

    Parameters
    ----------
    counts : array_like of shape (..., m, ...)
        Non-negative bin counts (integers or floats); the histogram runs along ``axis``.
    axis : int, default -1
        Axis holding the bins.  Every other axis is a batch axis.
    base : float, default 2
        Logarithm base of the result (2: bits, ``math.e``: nats).
    miller_madow : bool, default False
        Add the Miller-Madow correction (m_occ − 1)/(2N) nats, m_occ the number of
        occupied bins and N the total count of each histogram; the counts must then be
        integers (ValueError otherwise: N is a sample size).

    Returns
    -------
    float or ndarray of shape ``counts.shape`` without ``axis``
        H = −Σ_i p_i log p_i with p_i = n_i / N, in units of ``base``.

    Raises
    ------
    ValueError
        Non-finite or negative counts, an empty histogram (no bins or total 0), a bad axis
        or base.

    Examples
    --------
    >>> entropy_from_counts([1, 1, 1, 1])
    2.0
    >>> entropy_from_counts([[5, 5], [10, 0]]).tolist()
    [1.0, 0.0]
    """
    c = _as_counts("counts", counts)
    check_base(base)
    miller_madow = check_flag("miller_madow", miller_madow)
    if isinstance(axis, bool) or not isinstance(axis, numbers.Integral):
        raise ValueError(f"axis must be an integer, got {axis!r}")
    if not -c.ndim <= axis < c.ndim:
        raise ValueError(f"axis must be in [{-c.ndim}, {c.ndim - 1}], got {axis!r}")
    if miller_madow:
        _check_mm_counts("counts", c)
    c = np.moveaxis(c, axis, -1)
    cs, n = _normalised(c, -1) if c.shape[-1] else (c, np.zeros(c.shape[:-1]))
    if c.shape[-1] == 0 or np.any(n <= 0):
        raise ValueError("counts must hold a non-empty histogram (total > 0) along axis "
                         f"{axis}, got totals {np.asarray(n).ravel()[:6].tolist()}")
    p = cs / np.sum(cs, axis=-1)[..., None]  # scaled first: [1e308, 1e308] is 1 bit
    h_bits = np.maximum(-_plogq_sum(p, p, -1), 0.0)  # -0.0 and round-off: H >= 0
    if miller_madow:
        occupied = np.count_nonzero(c, axis=-1)
        h_bits = h_bits + (occupied - 1) / (2.0 * n * math.log(2))
    return _finish(h_bits, base)


def mi_from_counts(joint, *, base=2, miller_madow=False):
    """Plug-in mutual information of joint histogram(s).

    Parameters
    ----------
    joint : array_like of shape (..., nx, ny)
        Non-negative joint counts n_ij of (X in bin i, Y in bin j); leading axes are
        batch axes (e.g. one histogram per gain and chain).
    base : float, default 2
        Logarithm base of the result.
    miller_madow : bool, default False
        Apply the Miller-Madow correction to each of H(X), H(Y), H(X, Y), i.e. add
        (m_x + m_y − m_xy − 1)/(2N) nats (m: occupied bins); the result may then be < 0.

    Returns
    -------
    float or ndarray of shape (...)
        I(X; Y) = Σ_ij p_ij log(p_ij / (p_i p_j)) = H(X) + H(Y) − H(X, Y)
        (paper Appendix A.2, I = 2H(X) − H(X, S) for a stationary pair), in units of base.

    Raises
    ------
    ValueError
        Fewer than 2 dimensions, non-finite or negative counts, an empty histogram.

    Examples
    --------
    >>> mi_from_counts([[5, 0], [0, 5]])      # Y = X, one fair bit
    1.0
    >>> mi_from_counts([[1, 1], [1, 1]])
    0.0
    """
    c = _as_counts("joint", joint)
    check_base(base)
    miller_madow = check_flag("miller_madow", miller_madow)
    if c.ndim < 2:
        raise ValueError(f"joint must have shape (..., nx, ny), got shape {c.shape}")
    if miller_madow:
        _check_mm_counts("joint", c)
    if c.shape[-1] == 0 or c.shape[-2] == 0:
        raise ValueError(f"joint must hold non-empty histograms, got shape {c.shape}")
    cs, n = _normalised(c, (-2, -1))  # scaled first: huge or denormal counts sum exactly
    if np.any(n <= 0):
        raise ValueError("joint must hold non-empty histograms (total > 0), got totals "
                         f"{np.asarray(n).ravel()[:6].tolist()}")
    mi = _mi_bits(cs, np.sum(cs, axis=(-2, -1)), False)
    if miller_madow:  # the correction needs the true counts and total
        mx = np.count_nonzero(c.sum(axis=-1), axis=-1)
        my = np.count_nonzero(c.sum(axis=-2), axis=-1)
        mxy = np.count_nonzero(c, axis=(-2, -1))
        mi = mi + ((mx - 1) + (my - 1) - (mxy - 1)) / (2.0 * n * math.log(2))
    return _finish(mi, base)


def _mi_bits(c: np.ndarray, n, miller_madow: bool):
    """Plug-in MI in bits of validated joint counts c (..., nx, ny) with totals n (...) > 0."""
    cx = c.sum(axis=-1)
    cy = c.sum(axis=-2)
    nn = np.asarray(n, dtype=float)[..., None, None]
    # I = sum_ij p_ij log(n_ij N / (n_i n_j)); the ratio is exact for small integer counts
    ratio = c * nn / (cx[..., :, None] * cy[..., None, :] + (c == 0))
    mi_bits = np.maximum(_plogq_sum(c / nn, ratio, (-2, -1)), 0.0)  # KL >= 0: round-off
    if miller_madow:
        mx = np.count_nonzero(cx, axis=-1)
        my = np.count_nonzero(cy, axis=-1)
        mxy = np.count_nonzero(c, axis=(-2, -1))
        mi_bits = mi_bits + ((mx - 1) + (my - 1) - (mxy - 1)) / (2.0 * n * math.log(2))
    return mi_bits
