"""Significance of an information estimate by a permutation (shuffle) test.

Every definition's ``significance`` method and :func:`permutation_test` (MI) run
:func:`permutation_null`: the rows of one block are permuted (the source history for
transfer entropy, the past for AIS and the entropy rate, y for MI), which destroys the
dependence the measure is about and keeps the marginals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validation import as_rng, check_base, check_int, to_base
from ._core import unit_name
from ._resolve import resolve_estimator

__all__ = ["PermutationResult", "permutation_test", "permutation_null"]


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


def permutation_null(est, kind, blocks, index, n_permutations, rng, base, tail, what):
    """Permutation test of a query: re-estimate with the rows of ``blocks[index]`` permuted.

    ``tail="upper"``: H0 is "no dependence", large values are significant (MI, CMI,
    transfer entropy, AIS, PI); ``tail="lower"``: small values are (conditional entropy,
    entropy rate: memory lowers them).
    """
    n_permutations = check_int("n_permutations", n_permutations, minimum=1)
    check_base(base)
    gen = as_rng(rng)
    n = blocks[0].shape[0]
    est._check_n(n)
    value = est.query(kind, blocks, base=base, what=what)  # warns once if short
    perms = [gen.permutation(n) for _ in range(n_permutations)]
    if kind == "mi" and index == 1 and hasattr(est, "_null_nats"):
        null_nats = est._null_nats(blocks[0], blocks[1], perms)
    else:
        null_nats = []
        for p in perms:
            shuffled = list(blocks)
            shuffled[index] = blocks[index][p]
            null_nats.append(est._value_query(kind, shuffled))
    null = np.asarray(to_base(np.asarray(null_nats, dtype=float) / math.log(2), base))
    extreme = null >= value if tail == "upper" else null <= value
    p_value = (1 + int(np.count_nonzero(extreme))) / (1 + n_permutations)
    return PermutationResult(value, p_value, null, unit_name(base))


def permutation_test(x, y, estimator="binned", n_permutations=200, rng=None, *, base=2):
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
    est._check_kind("mi")
    n_permutations = check_int("n_permutations", n_permutations, minimum=1)
    check_base(base)
    xa, ya = est._pair(x, y)
    return permutation_null(est, "mi", (xa, ya), 1, n_permutations, rng, base, "upper",
                            "mutual information")
