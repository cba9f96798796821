"""Kozachenko–Leonenko nearest-neighbour estimator of differential entropy.

Differential entropies of continuous series (H(X), and H(X_{t+1} | past) for the entropy
rate) without binning: the paper's H(X) of the stationary density (eq. 18) and
H(X_{t+1} | X_t) = ½ log₂(2πeσ²) (eq. 19) are estimated from samples with it.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import digamma, gammaln

from .._validation import check_int
from ._core import Estimator
from ._neighbours import Space, kth_neighbours
from .ksg import _tie_error, check_metric

__all__ = ["KozachenkoLeonenko", "log_unit_ball_volume"]


def log_unit_ball_volume(d: int, metric: str = "max") -> float:
    """log of the volume of the unit ball in d dimensions: 2^d (max-norm), π^{d/2}/Γ(d/2+1)."""
    metric = check_metric(metric)
    if metric == "max":
        return d * math.log(2.0)
    return 0.5 * d * math.log(math.pi) - float(gammaln(0.5 * d + 1.0))


class KozachenkoLeonenko(Estimator):
    """Kozachenko–Leonenko estimate of H(X), and of H(X | Y) = H(X, Y) − H(Y).

    No bins and no range: nearest-neighbour distances in the data themselves.

    Parameters
    ----------
    k : int, default 4
        Neighbour order (>= 1, < number of samples).
    metric : {"max", "euclidean"}, default "max"
        Norm of the sample space (the max over the variables' norms for a joint space,
        as in :class:`KSG`).
    theiler : int, default 0
        Theiler window: samples closer than this in time are never neighbours.

    Notes
    -----
    H = ψ(N) − ψ(k) + log V_d + (d/N) Σ_i log ε_i (Kozachenko & Leonenko 1987; Kraskov et
    al. 2004, eq. 20), ε_i the distance of sample i to its k-th neighbour and V_d the
    volume of the unit ball of the norm (2^d for the max-norm: KSG write the same with
    c_d = 1 and the diameter 2ε).  The local value of sample i is the term of the mean.
    Same convention as infomeasure's ``"kl"`` entropy (with its noise set to 0) and as
    scipy's ``differential_entropy`` is not (that is a spacing estimator).  The
    conditional entropy is the difference of two KL estimates on the joint and the
    conditioning space (biases do not cancel as in KSG).  Samples whose k-th neighbour
    distance is 0 (ties) raise ValueError: log 0 = −∞.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(0).standard_normal(20000)
    >>> exact = 0.5 * np.log2(2 * np.pi * np.e)           # N(0, 1): 2.047 bits
    >>> from predinfo_theory.information import entropy
    >>> bool(abs(entropy(x, KozachenkoLeonenko()) - exact) < 0.02)
    True
    """

    name = "kozachenko_leonenko"
    kinds = ("entropy", "cond_entropy")

    def __init__(self, k=4, metric="max", theiler=0):
        self.k = check_int("k", k, minimum=1)
        self.metric = check_metric(metric)
        self.theiler = check_int("theiler", theiler, minimum=0)

    def _check_n(self, n: int) -> None:
        if self.k > n - 1 - 2 * self.theiler:
            raise ValueError(f"k must be <= n - 1 - 2*theiler = {n - 1 - 2 * self.theiler} "
                             f"(n = {n} samples, theiler = {self.theiler}), got {self.k}")

    def _min_samples_blocks(self, kind, blocks) -> int:
        return max(50, 10 * self.k)

    def _h_local(self, blocks) -> np.ndarray:
        space = Space(list(blocks), self.metric)
        eps, _ = kth_neighbours(space, self.k, self.theiler)
        _tie_error(eps, self.k, "Kozachenko-Leonenko entropy")
        d = space.z.shape[1]
        if self.metric == "max" or len(blocks) == 1:
            logv = log_unit_ball_volume(d, self.metric)
        else:  # product of the variables' Euclidean balls
            logv = sum(log_unit_ball_volume(hi - lo, "euclidean") for lo, hi in space.spans)
        n = space.n
        return digamma(n) - digamma(self.k) + logv + d * np.log(eps)

    def _local_query(self, kind, blocks) -> np.ndarray:
        if kind == "entropy":
            return self._h_local(blocks)
        return self._h_local(blocks) - self._h_local(blocks[1:])
