"""What is measured, dynamic part: transfer entropy, active information storage, entropy rate.

Information dynamics (Schreiber 2000; Lizier, Prokopenko, Zomaya 2012) of time-first
series, with ensembles of trials (see :mod:`.embedding`).  Notation at sample time t, with
embedding delay τ:

* target past  Y_t^{(k)} = (Y_{t−(k−1)τ}, ..., Y_t), next value Y_{t+1};
* source past  X_{t+1−u}^{(l)} = (X_{t+1−u−(l−1)τ}, ..., X_{t+1−u}), u the source–target
  lag (u = 1: the source value at the same time as the target's last past value).

A series of n values gives n − (k−1)τ − 1 rows (past, next value) per trial for
:class:`ActiveInformationStorage` and :class:`EntropyRate`.

These are JIDT's conventions (k, k_tau, l, l_tau, delay) with one τ for both histories;
pyinform's ``transfer_entropy(source, target, k)`` is k, l = 1, τ = 1, u = 1, and
infomeasure's ``te(..., src_hist_len=l, dest_hist_len=k, prop_time=u − 1)`` is the same
with τ = 1 (its ``step_size`` also subsamples the time axis, so it is not τ).

For the paper's one-channel map x_{t+1} = tanh(c x_t) + ξ (Markov of order 1) every k gives
AIS(k) = I(X_{t+1}; X_t) (eq. 16) and entropy rate H(X_{t+1} | X_t) = ½ log₂(2πeσ²)
(eq. 19); :mod:`predinfo_theory.testing` holds these exact values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._resolve import Measure, SeriesMeasure
from .embedding import as_trials, embed_trials, history_offsets

__all__ = ["TransferEntropy", "ActiveInformationStorage", "EntropyRate", "transfer_entropy",
           "active_information_storage", "entropy_rate"]


@dataclass(frozen=True)
class _Series(SeriesMeasure):
    """One-series measures: (past of length k, delay tau) against the next value."""

    k: int = 1
    tau: int = 1
    base: float = 2

    def embedding_spec(self) -> tuple[str, list[tuple[str, list[int]]]]:
        """(query kind, [(variable, time offsets)] per block), see :mod:`.embedding`."""
        past = ("series", history_offsets(self.k, self.tau))
        nxt = ("series", [1])
        return self.kind, ([past, nxt] if self.kind == "mi" else [nxt, past])

    def _blocks(self, est, series, trials=False):
        parts = as_trials("series", series, trials, est)
        return embed_trials({"series": parts}, self.embedding_spec()[1])


@dataclass(frozen=True)
class ActiveInformationStorage(_Series):
    """Active information storage A(k) = I(X_t^{(k)}; X_{t+1}) (Lizier et al. 2012).

    Parameters
    ----------
    k : int, default 1
        History length (>= 1).
    tau : int, default 1
        Embedding delay (>= 1).
    base : float, default 2

    Notes
    -----
    A(k) = I(past; next): the predictive information with future length 1.  The
    permutation test permutes the past rows (upper tail).

    Examples
    --------
    >>> import numpy as np
    >>> ActiveInformationStorage(k=1).estimate(np.array([0, 1] * 50 + [0]), "discrete")
    1.0
    """

    kind = "mi"
    permuted = 0
    what = "active information storage"


@dataclass(frozen=True)
class EntropyRate(_Series):
    """Entropy rate estimate h(k) = H(X_{t+1} | X_t^{(k)}) (→ the entropy rate as k → ∞).

    Parameters
    ----------
    k : int, default 1
        History length (>= 1).
    tau : int, default 1
        Embedding delay.
    base : float, default 2

    Notes
    -----
    pyinform's ``entropy_rate(series, k)`` is the same quantity.  With continuous data it
    is a differential conditional entropy (Gaussian, KozachenkoLeonenko).  The
    permutation test permutes the past rows: memory makes h(k) smaller than H(X)
    (lower tail).

    Examples
    --------
    >>> import numpy as np
    >>> EntropyRate(k=1).estimate(np.array([0, 1] * 50), "discrete")   # deterministic
    0.0
    """

    kind = "cond_entropy"
    permuted = 1
    tail = "lower"
    what = "entropy rate"


@dataclass(frozen=True)
class TransferEntropy(Measure):
    """Transfer entropy T_{X→Y}(k, l, τ, u) = I(X_{t+1−u}^{(l)}; Y_{t+1} | Y_t^{(k)}).

    Parameters
    ----------
    k : int, default 1
        Target history length.
    l : int, default 1
        Source history length.
    tau : int, default 1
        Embedding delay of both histories.
    lag : int, default 1
        Source–target lag u >= 1 (u = 1: the source value at time t predicts Y_{t+1}).
    base : float, default 2

    Notes
    -----
    Schreiber (2000), with the embedding of the module docstring; a conditional MI, so
    KSG gives the Frenzel–Pompe estimate (as JIDT's Kraskov TE, algorithm 1;
    ``KSG(algorithm=2)``: its algorithm-2 form of Wibral et al. 2014, as JIDT's).  The
    permutation test permutes the source-history rows against (target next, target past),
    as JIDT and infomeasure do.  Source and target may be multivariate, (n, d).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(0).integers(0, 2, 2001)
    >>> y = np.roll(x, 1)                         # y copies x with a delay of one step
    >>> te = TransferEntropy(k=1, l=1)
    >>> bool(abs(te.estimate(x, y, "discrete") - 1.0) < 0.01)
    True
    >>> bool(abs(te.estimate(y, x, "discrete")) < 0.01)
    True
    """

    k: int = 1
    l: int = 1
    tau: int = 1
    lag: int = 1
    base: float = 2
    kind = "cmi"
    permuted = 0
    what = "transfer entropy"

    def embedding_spec(self) -> tuple[str, list[tuple[str, list[int]]]]:
        """(query kind, [(variable, time offsets)] per block), see :mod:`.embedding`."""
        return self.kind, [("source", history_offsets(self.l, self.tau, end=1 - self.lag)),
                           ("target", [1]), ("target", history_offsets(self.k, self.tau))]

    def _blocks(self, est, source, target, trials=False):
        src = as_trials("source", source, trials, est)
        tgt = as_trials("target", target, trials, est)
        return embed_trials({"target": tgt, "source": src}, self.embedding_spec()[1])

    def estimate(self, source, target, estimator="ksg", *, trials=False) -> float:
        """Estimate T_{source→target}; ``trials=True`` for ensembles (same shapes)."""
        return self._estimate(estimator, source, target, trials=trials)

    def local(self, source, target, estimator="ksg", *, trials=False) -> np.ndarray:
        """Local transfer entropy, one value per embedded row (trials in order)."""
        return self._local(estimator, source, target, trials=trials)

    def significance(self, source, target, estimator="ksg", n_permutations=200, *, rng=None,
                     trials=False, progress=True):
        """Permutation test of T = 0 (source-history rows permuted); ``progress`` shows a
        bar over the permutations once the test has run for 3 s."""
        return self._significance(estimator, source, target, n_permutations=n_permutations,
                                  rng=rng, trials=trials, progress=progress)


def transfer_entropy(source, target, k=1, l=1, estimator="ksg", *, tau=1, lag=1, base=2,
                     trials=False) -> float:
    """Estimate the transfer entropy from source to target; see :class:`TransferEntropy`.

    Parameters
    ----------
    source, target : array_like (n,) or (n, d), or ensembles with ``trials=True``
    k, l : int
        Target and source history lengths.
    estimator : Estimator or name, default "ksg"
    tau, lag : int
        Embedding delay and source–target lag u.
    base : float, default 2
    trials : bool, default False

    Returns
    -------
    float
        In units of ``base``.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(1)
    >>> x = rng.standard_normal(5001)
    >>> y = np.zeros(5001)
    >>> y[1:] = 0.8 * x[:-1] + 0.6 * rng.standard_normal(5000)   # x drives y
    >>> exact = -0.5 * np.log2(0.36)                            # 0.737 bits
    >>> bool(abs(transfer_entropy(x, y, estimator="gaussian") - exact) < 0.03)
    True
    """
    return TransferEntropy(k, l, tau, lag, base).estimate(source, target, estimator,
                                                          trials=trials)


def active_information_storage(series, k=1, estimator="binned", *, tau=1, base=2,
                               trials=False) -> float:
    """Estimate the active information storage A(k); see :class:`ActiveInformationStorage`."""
    return ActiveInformationStorage(k, tau, base).estimate(series, estimator, trials=trials)


def entropy_rate(series, k=1, estimator="binned", *, tau=1, base=2, trials=False) -> float:
    """Estimate h(k) = H(X_{t+1} | X_t^{(k)}); see :class:`EntropyRate`.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(2)
    >>> x = np.zeros(20000)
    >>> for t in range(1, 20000):
    ...     x[t] = 0.8 * x[t - 1] + 0.5 * rng.standard_normal()
    >>> exact = 0.5 * np.log2(2 * np.pi * np.e * 0.25)           # paper eq. (19)
    >>> bool(abs(entropy_rate(x, 2, "gaussian") - exact) < 0.02)
    True
    """
    return EntropyRate(k, tau, base).estimate(series, estimator, trials=trials)
