"""Significance of an MI estimate by a permutation (shuffle) test."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._rng import as_rng
from .._validation import check_base, check_int, to_base
from ._core import as_pair, unit_name
from .definitions import resolve_estimator

__all__ = ["PermutationResult", "permutation_test"]


@dataclass(frozen=True)
class PermutationResult:
    """Result of :func:`permutation_test`.

    Attributes
    ----------
    estimate : float
        The estimate on the original pairing, in ``unit``.
    p_value : float
        (1 + #{null >= estimate}) / (1 + n_permutations), in (0, 1].
    null_distribution : ndarray of shape (n_permutations,)
        Estimates with y permuted, in ``unit``.
    unit : str
        "bits" unless another base was asked for.
    """

    estimate: float
    p_value: float
    null_distribution: np.ndarray
    unit: str

    @property
    def n_permutations(self) -> int:
        return int(self.null_distribution.size)


def permutation_test(x, y, estimator="binned", n_permutations=200, *, rng=None, base=2):
    """Test H0: X and Y independent, by re-estimating with the rows of y permuted.

    Parameters
    ----------
    x, y : array_like of shape (n,) or (n, d)
        Paired samples.
    estimator : Estimator or {"binned", "gaussian", "ksg"}, default "binned"
    n_permutations : int, default 200
        Number of random permutations (>= 1).
    rng : None, int, SeedSequence or Generator
        Source of the permutations; a seed gives identical results on every run.
    base : float, default 2

    Returns
    -------
    PermutationResult
        estimate, p_value, null_distribution, unit.

    Notes
    -----
    Permuting the samples destroys any dependence (also the serial one: for a time
    series the null is that of i.i.d. pairs with the same marginals).  The null
    distribution also estimates the estimator's bias at zero MI.  The p-value counts
    the original estimate as one member of the null (Phipson & Smyth 2010), so it is never 0.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal(500)
    >>> res = permutation_test(x, x + rng.standard_normal(500), "gaussian", 99, rng=1)
    >>> res.p_value, res.null_distribution.shape, res.unit
    (0.01, (99,), 'bits')
    """
    est = resolve_estimator(estimator)
    n_permutations = check_int("n_permutations", n_permutations, minimum=1)
    check_base(base)
    gen = as_rng(rng)
    xa, ya = as_pair(x, y)
    est._check_n(xa.shape[0])
    value = est.estimate(xa, ya, base=base)  # warns once if the series is short
    perms = [gen.permutation(xa.shape[0]) for _ in range(n_permutations)]
    if hasattr(est, "_null_nats"):
        null_nats = est._null_nats(xa, ya, perms)
    else:
        null_nats = np.array([est._mi_nats(xa, ya[p]) for p in perms])
    null = np.asarray(to_base(np.asarray(null_nats, dtype=float) / math.log(2), base))
    p = (1 + int(np.count_nonzero(null >= value))) / (1 + n_permutations)
    return PermutationResult(value, p, null, unit_name(base))
