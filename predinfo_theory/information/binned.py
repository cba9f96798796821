"""Binned (plug-in) MI estimator: equal bins per dimension, joint index, histogram counts.

The paper's estimate (Sec. 3, Fig. 3): 30 bins on [−1, 1], out-of-range values clamped to
the edge bins, plug-in entropies; :meth:`Binned.paper` (``Binned(30, value_range=(-1, 1))``,
the numbers read from :mod:`predinfo_theory.paper`) reproduces it.  ``Binned()`` (what
``estimator="binned"`` means) bins over the data range instead: finer bins for a narrow
series, so a different (larger) value than the paper's at the same data.
"""

from __future__ import annotations

import math

import numpy as np

from .._rng import as_rng
from .._units import from_nats
from .._validation import check_int, check_pair
from ..exceptions import WorkTooLargeError
from ._core import Estimator, _as_bool, as_samples
from ._permutation import MAX_PERMUTATIONS
from .counts import _mi_bits
from .plugin import plugin_local, plugin_value
from .streaming import bin_index

__all__ = ["Binned"]

_DENSE_MIN = 1 << 16  # a dense joint histogram of up to this many cells is always fine


def _compact(labels: np.ndarray) -> tuple[np.ndarray, int]:
    """Relabel to 0..m-1 (m distinct values)."""
    uniq, inv = np.unique(labels, return_inverse=True)
    return inv.reshape(-1).astype(np.int64), int(uniq.size)


class Binned(Estimator):
    """Plug-in estimate of I(X; Y) from a histogram with equal bins per dimension.

    Which range is binned: by default (``Binned()``, what ``estimator="binned"`` means)
    each dimension's own data range [min, max]; with ``value_range`` that fixed interval.
    The paper's estimate, 30 bins on [-1, 1] with outliers clamped, is
    :meth:`Binned.paper` (about 0.07 bit below ``Binned()`` at c = 0.9, sigma = 0.06,
    where the series fills only part of [-1, 1]).

    Parameters
    ----------
    bins : int, default 30
        Bins per dimension (>= 2; an integral float such as ``30.0`` is accepted).  A
        d-dimensional variable gets bins**d joint cells, indexed by its digits (mixed
        radix), so multi-dimensional blocks (delay embeddings for predictive information)
        are supported.
    value_range : (float, float) or None, default None
        Binning interval for every dimension (finite, low < high); None takes each
        dimension's data range [min, max] (for a time series: the range of the whole
        series).  The paper bins on [-1, 1] (the range of tanh): :meth:`paper`.
    clamp : bool, default True
        With a fixed ``value_range``, put values outside it into the edge bins (the paper's
        convention); when False an out-of-range value raises ValueError.
    miller_madow : bool, default False
        Add the Miller-Madow bias correction (m_x + m_y − m_xy − 1)/(2N) nats,
        m the occupied cells.

    Notes
    -----
    I = Σ_ij p_ij log(p_ij / (p_i p_j)) with p the relative counts (paper eq. 16 with
    the integral replaced by a sum over bins).  The local value of sample t is
    log(p_{i(t) j(t)} / (p_{i(t)} p_{j(t)})); their mean is the estimate.  Its bias is
    about (m_x − 1)(m_y − 1)/(2N) nats for independent variables: see
    :meth:`shuffle_bias` and ``miller_madow``.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.repeat([0.0, 1.0], 50)
    >>> Binned(bins=2).estimate(x, x)                 # one fair bit shared
    1.0
    >>> round(Binned(bins=2).estimate(x, x, base=np.e), 12)   # ln 2 nats
    0.69314718056
    """

    name = "binned"

    @classmethod
    def paper(cls, *, miller_madow: bool = False) -> Binned:
        """The paper's binning: 30 bins on [-1, 1], outliers clamped to the edge bins.

        The bin count and range are read from the paper's table
        (``predinfo_theory.paper.value("n_bins")``, ``value("bin_range")``).  Its estimates
        converge to :func:`~predinfo_theory.transfer.binned_quantities` (the exact
        30-bin limit), not to the differential-entropy MI of
        :func:`~predinfo_theory.exact_mutual_information`.

        Parameters
        ----------
        miller_madow : bool, default False
            Add the Miller-Madow bias correction (not in the paper).

        Returns
        -------
        Binned

        Examples
        --------
        >>> b = Binned.paper()
        >>> b.bins, b.value_range, b.clamp
        (30, (-1.0, 1.0), True)
        """
        from .. import paper

        return cls(bins=paper.value("n_bins"), value_range=tuple(paper.value("bin_range")),
                   clamp=True, miller_madow=miller_madow)

    def __init__(self, bins=30, value_range=None, clamp=True, miller_madow=False):
        self.bins = check_int("bins", bins, minimum=2)
        self.value_range = (None if value_range is None
                            else check_pair("value_range", value_range))
        self.clamp = _as_bool("clamp", clamp)
        self.miller_madow = _as_bool("miller_madow", miller_madow)

    # ------------------------------------------------------------------ binning
    def digits(self, a: np.ndarray, name: str = "x") -> np.ndarray:
        """Bin numbers (n, d) in 0..bins-1 of samples (n,) or (n, d) (validated here)."""
        if not isinstance(name, str) or not name:
            raise ValueError(f"name must be a non-empty string, got {name!r}")
        a = as_samples(name, a)
        b = self.bins
        if self.value_range is not None:  # fixed bins: those of the streaming estimator
            return bin_index(a, b, *self.value_range, clamp=self.clamp, name=name)
        if a.shape[1] == 1:  # fast path: scalar range of one column
            col = a[:, 0]
            lo = col.min()
            with np.errstate(over="ignore"):
                width = col.max() - lo
            if not math.isfinite(width):
                raise ValueError(f"{name} must have a finite range max - min, got {width} "
                                 "(values too large to bin)")
            t = col - lo
            if width > 0:  # divide first: b / width overflows for a denormal width
                t /= width
                t *= b
            else:
                t *= 0.0
            np.minimum(t, b - 1, out=t)  # t >= 0 here; the maximum goes to the last bin
            return t.astype(np.int64)[:, None]
        lo = a.min(axis=0)
        with np.errstate(over="ignore"):
            width = a.max(axis=0) - lo
        if not np.all(np.isfinite(width)):
            raise ValueError(f"{name} must have a finite range max - min, got "
                             f"{width.tolist()} (values too large to bin)")
        t = a - lo
        t /= np.where(width > 0, width, 1.0)  # divide first (denormal widths), then scale
        t *= np.where(width > 0, float(b), 0.0)
        np.clip(t, 0, b - 1, out=t)  # the maximum goes to the last bin
        return t.astype(np.int64)

    def codes(self, digits: np.ndarray) -> tuple[np.ndarray, int]:
        """One label per sample from its digits: (labels (n,), number of labels)."""
        digits = np.asarray(digits) if not isinstance(digits, (str, bytes)) else digits
        if (not isinstance(digits, np.ndarray) or digits.dtype.kind not in "iu"
                or digits.ndim != 2 or digits.shape[1] == 0):
            raise ValueError("digits must be an integer array of shape (n, d) (from "
                             f"Binned.digits), got {digits!r:.80}")
        if digits.size and (digits.min() < 0 or digits.max() >= self.bins):
            raise ValueError(f"digits must lie in [0, {self.bins - 1}], got values in "
                             f"[{digits.min()}, {digits.max()}]")
        n, d = digits.shape
        b = self.bins
        if d == 1:
            return digits[:, 0], b
        if b**d <= max(4 * n, _DENSE_MIN):
            lab = digits[:, 0].copy()
            for j in range(1, d):
                lab *= b
                lab += digits[:, j]
            return lab, b**d
        lab, m = _compact(digits[:, 0])
        for j in range(1, d):  # relabel after every digit: no int64 overflow for any d
            lab, m = _compact(lab * b + digits[:, j])
        return lab, m

    # ------------------------------------------------------------------ counting
    @staticmethod
    def _mi_labels(lx, nx, ly, ny, miller_madow) -> float:
        n = lx.shape[0]
        if nx * ny > max(4 * n, _DENSE_MIN):
            lx, nx = _compact(lx)
            ly, ny = _compact(ly)
        if nx * ny <= max(4 * n, _DENSE_MIN):
            joint = np.bincount(lx * ny + ly, minlength=nx * ny).reshape(nx, ny)
            return float(_mi_bits(joint, n, miller_madow)) * math.log(2)
        # sparse: only occupied cells
        _, inv, cnt = np.unique(lx * ny + ly, return_inverse=True, return_counts=True)
        first = np.zeros(cnt.size, dtype=np.int64)
        first[inv.reshape(-1)] = np.arange(n)
        cx = np.bincount(lx, minlength=nx)
        cy = np.bincount(ly, minlength=ny)
        nxy = cnt.astype(float)
        mi = float(np.sum(nxy * np.log(nxy * n / (cx[lx[first]] * cy[ly[first]])))) / n
        mi = max(mi, 0.0)
        if miller_madow:
            mx, my = np.count_nonzero(cx), np.count_nonzero(cy)
            mi += (mx + my - cnt.size - 1) / (2.0 * n)
        return mi

    @staticmethod
    def _local_labels(lx, ly, miller_madow) -> np.ndarray:
        lx, nx = _compact(lx)
        ly, ny = _compact(ly)
        n = lx.shape[0]
        _, inv, cnt = np.unique(lx * ny + ly, return_inverse=True, return_counts=True)
        cx = np.bincount(lx, minlength=nx)
        cy = np.bincount(ly, minlength=ny)
        loc = np.log(cnt[inv.reshape(-1)] * float(n) / (cx[lx] * cy[ly].astype(float)))
        if miller_madow:
            loc += (np.count_nonzero(cx) + np.count_nonzero(cy) - cnt.size - 1) / (2.0 * n)
        return loc

    # ------------------------------------------------------------------ protocol
    kinds = ("entropy", "cond_entropy", "mi", "cmi")
    differential = False  # its entropies are of the discrete (binned) states

    def _prepare(self, name, value) -> np.ndarray:
        """Bin numbers (n, d) of the samples of one variable (a whole series at once)."""
        return self.digits(as_samples(name, value), name)

    def _value_query(self, kind, blocks) -> float:
        if kind == "mi":  # fast dense / sparse joint histogram
            lx, nx = self.codes(blocks[0])
            ly, ny = self.codes(blocks[1])
            return self._mi_labels(lx, nx, ly, ny, self.miller_madow)
        return plugin_value(kind, blocks, self.miller_madow)

    def _local_query(self, kind, blocks) -> np.ndarray:
        if kind == "mi":
            return self._local_labels(self.codes(blocks[0])[0], self.codes(blocks[1])[0],
                                      self.miller_madow)
        return plugin_local(kind, blocks, self.miller_madow)

    def _min_samples_blocks(self, kind, blocks) -> int:
        return 5 * self.bins ** sum(b.shape[1] for b in blocks)

    def _null_nats(self, x, y, perms) -> np.ndarray:
        lx, nx = self.codes(x)
        ly, ny = self.codes(y)
        return np.array([self._mi_labels(lx, nx, ly[p], ny, self.miller_madow) for p in perms])

    def shuffle_bias(self, x, y, n_shuffles=20, *, rng=None, base=2) -> float:
        """Mean estimate over ``n_shuffles`` random permutations of y (surrogate bias).

        Shuffling destroys the dependence but keeps both marginal histograms, so the mean
        surrogate estimate is the bias of the plug-in estimate at zero MI; subtract it
        for a bias-corrected value.  Deterministic for a seed ``rng``.

        Examples
        --------
        >>> import numpy as np
        >>> rng = np.random.default_rng(0)
        >>> x, y = rng.standard_normal((2, 2000))
        >>> bias = Binned(bins=10).shuffle_bias(x, y, 20, rng=1)
        >>> expected = 81 / (2 * 2000 * np.log(2))   # (m_x - 1)(m_y - 1) / (2N) in bits
        >>> bool(0.7 * expected < bias < 1.3 * expected)
        True
        """
        n_shuffles = check_int("n_shuffles", n_shuffles, minimum=1)
        if n_shuffles > MAX_PERMUTATIONS:
            raise WorkTooLargeError(f"n_shuffles must be <= MAX_PERMUTATIONS = "
                                    f"{MAX_PERMUTATIONS}, got {n_shuffles!r}")
        gen = as_rng(rng)
        xa, ya = self._pair(x, y)
        perms = [gen.permutation(xa.shape[0]) for _ in range(n_shuffles)]
        return float(from_nats(np.mean(self._null_nats(xa, ya, perms)), base))
