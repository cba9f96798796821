"""What is measured: mutual information and predictive information (value objects).

A definition says *what* quantity is meant (and its unit); an estimator (:class:`Binned`,
:class:`Gaussian`, :class:`KSG`) says *how* it is estimated from samples.

The paper's central quantity is the predictive information of the sensor process,
I(X_past; X_future) (Sec. 2); for a stationary Markov chain it equals the one-step MI
I(X_{t+1}; X_t) (Appendix A.1, lost in the text; see NOTES.md), which the paper computes
(eqs 16–17, 25–26) and measures (Fig. 3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._core import as_samples, delay_embed
from ._resolve import Measure, SeriesMeasure, resolve_estimator
from .binned import Binned  # noqa: F401  (the doctests' namespace)
from .embedding import as_trials, embed_trials

__all__ = [
    "MutualInformation",
    "PredictiveInformation",
    "mutual_information",
    "predictive_information",
    "resolve_estimator",
]

@dataclass(frozen=True)
class MutualInformation(Measure):
    """Mutual information I(X; Y) between paired samples, in units of ``base`` (bits).

    Parameters
    ----------
    base : float, default 2
        Logarithm base of the value (2: bits, e: nats).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.repeat([0.0, 1.0], 50)
    >>> mi = MutualInformation()
    >>> mi.unit, mi.estimate(x, x, Binned(bins=2))
    ('bit', 1.0)
    """

    base: float = 2

    def _blocks(self, est, x, y, trials=False):
        return list(est.pair(x, y))

    def estimate(self, x, y, estimator="binned") -> float:
        """Estimate I(X; Y) from x (n,) or (n, dx) and y (n,) or (n, dy)."""
        return resolve_estimator(estimator).estimate(x, y, base=self.base)

    def local(self, x, y, estimator="binned") -> np.ndarray:
        """Local (pointwise) values i(x_t; y_t), shape (n,); their mean is the estimate."""
        return resolve_estimator(estimator).local(x, y, base=self.base)

    def significance(self, x, y, estimator="binned", n_permutations=200, *, rng=None,
                     progress=True):
        """Permutation test of I(X; Y) = 0 (rows of y permuted): a PermutationResult."""
        return self._significance(estimator, x, y, n_permutations=n_permutations, rng=rng,
                                  progress=progress)


@dataclass(frozen=True)
class PredictiveInformation(SeriesMeasure):
    """Predictive information I(X_{t-k+1..t}; X_{t+1..t+l}) of a stationary series.

    Parameters
    ----------
    past : int, default 1
        k, the length of the past block (>= 1).
    future : int, default 1
        l, the length of the future block (>= 1).
    base : float, default 2
        Logarithm base of the value.

    Notes
    -----
    The blocks are built by delay embedding (time-first series of shape (n,) or (n, d),
    e.g. the two wheel channels): n − k − l + 1 pairs (past block, future block), each
    block flattened to k·d and l·d dimensions.  past = future = 1 gives the one-step MI
    I(X_{t+1}; X_t) of the paper's eq. (16); for a Markov chain every (k, l) gives the same
    value (data-processing / Markov property), e.g. −½ log₂(1 − c²) for the linear
    channel x_{t+1} = c x_t + ξ (eq. 17).  ``local`` gives one value per pair (per trial,
    in order); the permutation test permutes the future blocks against the past blocks
    (upper tail).

    Examples
    --------
    >>> import numpy as np
    >>> PredictiveInformation(past=2, future=1).embed(np.arange(5.0))[0].tolist()
    [[0.0, 1.0], [1.0, 2.0], [2.0, 3.0]]
    """

    past: int = 1
    future: int = 1
    base: float = 2

    def _series(self, series) -> np.ndarray:
        s = as_samples("series", series)
        m = s.shape[0] - self.past - self.future + 1
        if m < 2:
            raise ValueError(f"series must have at least past + future + 1 = "
                             f"{self.past + self.future + 1} samples, got {s.shape[0]}")
        return s

    def embed(self, series) -> tuple[np.ndarray, np.ndarray]:
        """(past block (m, k*d), future block (m, l*d)) with m = n - k - l + 1."""
        return delay_embed(self._series(series), self.past, self.future)

    def embedding_spec(self) -> tuple[str, list[tuple[str, list[int]]]]:
        """(query kind, [(variable, time offsets)] per block), see :mod:`.embedding`."""
        return "mi", [("series", list(range(-self.past + 1, 1))),
                      ("series", list(range(1, self.future + 1)))]

    def _blocks(self, est, series, trials=False):
        parts = as_trials("series", series, trials, est)
        if not trials and parts[0].shape[0] - self.past - self.future + 1 < 2:
            self._series(parts[0])  # raises the historical message
        return embed_trials({"series": parts}, self.embedding_spec()[1])



def mutual_information(x, y, estimator="binned", *, base=2) -> float:
    """Estimate the mutual information I(X; Y) of paired samples.

    Parameters
    ----------
    x, y : array_like of shape (n,) or (n, d)
        Paired samples (row t of x goes with row t of y); finite, n >= 2.
    estimator : Estimator or {"binned", "gaussian", "ksg", "discrete"}, default "binned"
        How to estimate: "binned" is ``Binned()`` (30 bins over each dimension's data
        range [min, max], not the paper's [-1, 1]: pass ``Binned.paper()`` for that),
        "gaussian" is ``Gaussian()``, "ksg" is ``KSG(k=4)`` (nearest neighbours, no
        bins), "discrete" is ``Discrete()`` (integer / categorical data, no bins).
    base : float, default 2
        Logarithm base (2: bits).

    Returns
    -------
    float
        The estimate in units of ``base``.

    Raises
    ------
    ValueError
        Non-finite values, mismatched lengths, n < 2, k >= n for KSG, unknown estimator,
        ties for KSG (k-th neighbour distance 0), non-integer data for Discrete.

    Warns
    -----
    ShortSeriesWarning
        Too few samples to trust the estimate (e.g. n < 5 × joint bins for Binned); the
        warning's ``.estimate`` is the returned value.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal(20000)
    >>> y = 0.6 * x + 0.8 * rng.standard_normal(20000)     # correlation 0.6
    >>> exact = -0.5 * np.log2(1 - 0.6**2)                 # 0.3219 bits
    >>> bool(abs(mutual_information(x, y, "gaussian") - exact) < 0.01)
    True
    """
    return MutualInformation(base).estimate(x, y, estimator)


def predictive_information(series, past=1, future=1, estimator="binned", *, base=2,
                           trials=False) -> float:
    """Estimate the predictive information I(X_{t-k+1..t}; X_{t+1..t+l}) of a series.

    Parameters
    ----------
    series : array_like of shape (n,) or (n, d)
        Time-first samples of a stationary process.
    past, future : int, default 1
        Block lengths k and l (>= 1); n >= k + l + 1.
    estimator : Estimator or {"binned", "gaussian", "ksg"}, default "binned"
        As in :func:`mutual_information`; Binned bins the whole series once (its range
        when ``value_range`` is None) and then embeds the bin numbers.
    base : float, default 2
    trials : bool, default False
        ``series`` holds several trials (time first: (n_steps, n_trials[, d]) or a list of
        (n_i[, d]) arrays), embedded separately and pooled.

    Returns
    -------
    float
        The estimate in units of ``base``.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(1)
    >>> c, n = 0.8, 20000                     # AR(1): x_{t+1} = c x_t + xi
    >>> x = np.zeros(n)
    >>> for t in range(1, n):
    ...     x[t] = c * x[t - 1] + rng.standard_normal()
    >>> exact = -0.5 * np.log2(1 - c**2)      # paper eq. (17): 0.737 bits
    >>> bool(abs(predictive_information(x, 2, 2, "gaussian") - exact) < 0.03)
    True
    """
    return PredictiveInformation(past, future, base).estimate(series, estimator, trials=trials)

