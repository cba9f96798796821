"""Streaming binned estimate of the one-step mutual information I(X_{t+lag}; X_t).

The paper (Sec. 3, Fig. 3) measured the MI of a sensor channel by a 30-bin histogram on
[−1, 1], values outside clamped to the edge bins, and followed the estimate while the run
went on (10⁵–10⁶ steps were needed to converge).  :class:`StreamingBinnedMI` does this for
one or many series at once, fed in chunks of any size, so that long runs never have to be
held in memory.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import numpy as np

from .._units import check_base
from .._validation import as_finite_array, check_int, check_memory, check_pair
from ._core import _as_bool, unit_name
from .counts import entropy_from_counts, mi_from_counts

__all__ = ["StreamingBinnedMI", "ConvergenceTrace", "bin_index"]


class ConvergenceTrace(NamedTuple):
    """Estimates recorded while accumulating: ``estimate[i]`` after ``n_pairs[i]`` pairs."""

    n_pairs: np.ndarray  # shape (m,), int
    estimate: np.ndarray  # shape (m, *series_shape), units of the accumulator's base


def bin_index(x: np.ndarray, bins: int, lo: float, hi: float, *, clamp: bool = True,
              name: str = "x") -> np.ndarray:
    """Bin numbers 0..bins-1 of ``x`` on ``bins`` equal bins over [lo, hi] (int64).

    The last bin is closed on the right (as ``np.histogram``).  With ``clamp`` values outside
    [lo, hi] go to the edge bins (the paper's convention); without it they raise ValueError.
    """
    if not clamp:
        out = (x < lo) | (x > hi)
        if np.any(out):
            bad = x[out].ravel()[0]
            raise ValueError(f"{name} must lie in range [{lo}, {hi}] when clamp=False, "
                             f"got a value {bad}")
    t = x - lo
    t *= bins / (hi - lo)
    np.clip(t, 0, bins - 1, out=t)  # in float: huge values cannot overflow the int cast
    return t.astype(np.int64)  # truncation == floor for t >= 0


class StreamingBinnedMI:
    """Accumulate the joint histogram of (X_t, X_{t+lag}) from chunks of one or many series.

    Parameters
    ----------
    bins : int, default 30
        Number of equal bins over ``value_range`` (>= 2).  The paper used 30.
    value_range : (float, float), default (-1.0, 1.0)
        Binning interval (finite, low < high).  The default is the paper's [-1, 1] (the
        range of tanh), as in :meth:`Binned.paper`; unlike ``Binned()``, the data range is
        never used (a stream's range is not known in advance).
    lag : int, default 1
        Time lag (>= 1) between the two members of each pair.
    base : float, default 2
        Logarithm base of the estimates (2: bits).
    clamp : bool, default True
        Put values outside ``value_range`` into the edge bins (paper's convention); when
        False an out-of-range value raises ValueError.
    track_every : int or None, default None
        If given, record the estimate of every series each time the number of pairs per
        series reaches a multiple of ``track_every`` (see :attr:`history`).  The records do
        not depend on how the series was chunked.

    Notes
    -----
    ``update(chunk)`` takes a time-first chunk of shape (n, ...): the trailing axes are
    independent series (e.g. (n, n_gains, n_chains) or (n, n_chains, 2)).  The last ``lag``
    values are kept, so pairs that span chunk boundaries are counted and any chunking of a
    series gives the same counts as one chunk.  ``joint_counts[..., i, j]`` counts pairs
    with X_t in bin i and X_{t+lag} in bin j.  The estimate is the plug-in
    I(X_{t+lag}; X_t) = H(X_t) + H(X_{t+lag}) − H(X_t, X_{t+lag}) of the paper's eq. (16),
    Appendix A.2.

    Examples
    --------
    >>> import numpy as np
    >>> acc = StreamingBinnedMI(bins=2, value_range=(-1, 1))
    >>> x = np.array([-0.5, 0.5] * 50 + [-0.5])  # alternating: X_{t+1} determined by X_t
    >>> _ = acc.update(x[:33]).update(x[33:])
    >>> acc.n_pairs, acc.estimate()
    (100, 1.0)
    """

    def __init__(self, bins=30, value_range=(-1.0, 1.0), lag=1, base=2, clamp=True,
                 track_every=None):
        self.bins = check_int("bins", bins, minimum=2)
        self.value_range = check_pair("value_range", value_range)
        self.lag = check_int("lag", lag, minimum=1)
        self.base = check_base(base)
        self.clamp = _as_bool("clamp", clamp)
        self.track_every = (None if track_every is None
                            else check_int("track_every", track_every, minimum=1))
        self._series_shape: tuple[int, ...] | None = None
        self._counts: np.ndarray | None = None  # (n_series * bins * bins,) int64
        self._tail: np.ndarray | None = None  # (<= lag, n_series) bin indices
        self._n_pairs = 0
        self._hist_n: list[int] = []
        self._hist_v: list[np.ndarray] = []

    # ------------------------------------------------------------------ accumulate
    def _init_shape(self, shape: tuple[int, ...]) -> None:
        self._series_shape = shape
        n_series = int(np.prod(shape, dtype=np.int64))
        # the counts, the bincount of a chunk and the pooled copy of value(): 3 arrays
        check_memory("bins**2 * number of series", 3 * 8.0 * n_series * self.bins ** 2,
                     alternative="fewer bins, or several accumulators over parts of the "
                                 "series (merge them)")
        self._counts = np.zeros(n_series * self.bins * self.bins, dtype=np.int64)
        self._tail = np.empty((0, n_series), dtype=np.int64)

    def update(self, chunk):
        """Add the pairs of a time-first chunk of shape ``(n, *series_shape)``; returns self."""
        x = as_finite_array("chunk", chunk)
        if x.ndim == 0:
            raise ValueError(f"chunk must be time-first of shape (n, ...), got scalar {chunk!r}")
        if self._series_shape is None:
            self._init_shape(x.shape[1:])
        elif x.shape[1:] != self._series_shape:
            raise ValueError(f"chunk must have series shape {self._series_shape} after the time "
                             f"axis, got chunk shape {x.shape}")
        if x.shape[0] == 0:
            return self
        n_series = self._tail.shape[1]
        idx = bin_index(x.reshape(x.shape[0], n_series), self.bins, *self.value_range,
                        clamp=self.clamp, name="chunk")
        full = np.concatenate([self._tail, idx], axis=0) if self._tail.size else idx
        n_new = full.shape[0] - self.lag
        if n_new > 0:
            self._add_pairs(full[:-self.lag], full[self.lag:])
        self._tail = full[-self.lag:].copy()
        return self

    def _add_pairs(self, past: np.ndarray, future: np.ndarray) -> None:
        b = self.bins
        n_series = past.shape[1]
        size = n_series * b * b
        series_off = (np.arange(n_series, dtype=np.int64) * (b * b))[None, :]
        flat = past * b + future + series_off  # (n, n_series) joint index incl. the series
        n = past.shape[0]
        start = 0
        while start < n:
            stop = n
            if self.track_every is not None:
                to_next = self.track_every - self._n_pairs % self.track_every
                stop = min(n, start + to_next)
            seg = flat[start:stop]
            self._counts += np.bincount(seg.ravel(), minlength=size)
            self._n_pairs += stop - start
            if self.track_every is not None and self._n_pairs % self.track_every == 0:
                self._hist_n.append(self._n_pairs)
                self._hist_v.append(np.asarray(self.estimate()))
            start = stop

    def merge(self, other: StreamingBinnedMI):
        """Add the counts of ``other`` (same bins, value_range, lag, series shape): self.

        For pooling independent chains of the same process.  The tail of ``self`` is kept
        (so ``self`` can go on with its own series); ``history`` is not merged.
        """
        if not isinstance(other, StreamingBinnedMI):
            raise ValueError(f"other must be a StreamingBinnedMI, got {type(other).__name__}")
        mine = (self.bins, self.value_range, self.lag)
        theirs = (other.bins, other.value_range, other.lag)
        if mine != theirs:
            raise ValueError(f"other must have the same (bins, value_range, lag) {mine}, "
                             f"got {theirs}")
        if other._series_shape is None:
            return self
        if self._series_shape is None:
            self._init_shape(other._series_shape)
        elif other._series_shape != self._series_shape:
            raise ValueError(f"other must have series shape {self._series_shape}, "
                             f"got {other._series_shape}")
        self._counts += other._counts
        self._n_pairs += other._n_pairs
        return self

    # ------------------------------------------------------------------ results
    @property
    def n_pairs(self) -> int:
        """Number of pairs counted per series."""
        return self._n_pairs

    @property
    def unit(self) -> str:
        """Unit of the estimates ("bit" for base 2)."""
        return unit_name(self.base)

    @property
    def series_shape(self) -> tuple[int, ...] | None:
        """Trailing shape of the chunks (None before the first update)."""
        return self._series_shape

    @property
    def joint_counts(self) -> np.ndarray:
        """Joint counts ``(*series_shape, bins, bins)``; [..., i, j]: X_t in i, X_{t+lag} in j."""
        if self._counts is None:
            raise ValueError("StreamingBinnedMI has no data: call update(chunk) first")
        return self._counts.reshape(*self._series_shape, self.bins, self.bins).copy()

    def _pooled(self, axis) -> np.ndarray:
        if self._n_pairs == 0:
            raise ValueError("StreamingBinnedMI has no pairs yet: n_pairs = 0")
        c = self._counts.reshape(*self._series_shape, self.bins, self.bins)
        if axis is None:
            return c
        axes = (axis,) if np.ndim(axis) == 0 else tuple(np.ravel(axis))
        nd = len(self._series_shape)
        if not axes:
            raise ValueError(f"axis must be None, an int or a non-empty tuple, got {axis!r}")
        for a in axes:
            if isinstance(a, bool) or not isinstance(a, (int, np.integer)) or not -nd <= a < nd:
                raise ValueError(f"axis must name series axes in [{-nd}, {nd - 1}], got {axis!r}")
        return c.sum(axis=tuple(a % nd for a in axes))

    def estimate(self, *, axis=None, miller_madow=False):
        """Plug-in I(X_{t+lag}; X_t) per series (float or array of series_shape), in base.

        ``axis`` (int or tuple): series axes to pool (counts summed) before estimating.
        The verb of every estimator (``value`` up to 0.3).
        """
        return mi_from_counts(self._pooled(axis), base=self.base, miller_madow=miller_madow)

    def value(self, *, axis=None, miller_madow=False):
        """Old name of :meth:`estimate` (up to 0.3); warns ``DeprecationWarning``."""
        warnings.warn("StreamingBinnedMI.value is renamed estimate (since 0.4)",
                      DeprecationWarning, stacklevel=2)
        return self.estimate(axis=axis, miller_madow=miller_madow)

    def entropy(self, *, axis=None, miller_madow=False):
        """Plug-in H(X_t) from the marginal of the pairs (per series), in base."""
        return entropy_from_counts(self._pooled(axis).sum(axis=-1), base=self.base,
                                   miller_madow=miller_madow)

    def joint_entropy(self, *, axis=None, miller_madow=False):
        """Plug-in H(X_t, X_{t+lag}) (per series), in base."""
        c = self._pooled(axis)
        return entropy_from_counts(c.reshape(*c.shape[:-2], -1), base=self.base,
                                   miller_madow=miller_madow)

    def conditional_entropy(self, *, axis=None, miller_madow=False):
        """H(X_{t+lag} | X_t) = H(X_t, X_{t+lag}) − H(X_t) (per series), in base."""
        return (self.joint_entropy(axis=axis, miller_madow=miller_madow)
                - self.entropy(axis=axis, miller_madow=miller_madow))

    @property
    def history(self) -> ConvergenceTrace:
        """Convergence trace (n_pairs ``(m,)``, estimate ``(m, *series_shape)``) per track_every."""
        shape = self._series_shape or ()
        if not self._hist_n:
            return ConvergenceTrace(np.zeros(0, dtype=np.int64), np.zeros((0, *shape)))
        return ConvergenceTrace(np.asarray(self._hist_n, dtype=np.int64),
                                np.stack(self._hist_v))

    def __repr__(self) -> str:
        return (f"StreamingBinnedMI(bins={self.bins}, value_range={self.value_range}, "
                f"lag={self.lag}, base={self.base:g}, clamp={self.clamp}, "
                f"track_every={self.track_every}, "
                f"n_pairs={self._n_pairs}, series_shape={self._series_shape})")
