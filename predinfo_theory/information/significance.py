"""Significance of an information estimate by a permutation (shuffle) test.

Every definition's ``significance`` method and :func:`permutation_test` (MI) run
:func:`permutation_null`: the rows of one block are permuted (the source history for
transfer entropy, the past for AIS and the entropy rate, y for MI), which destroys the
dependence the measure is about and keeps the marginals.
"""

from __future__ import annotations

from .._units import check_base
from ._permutation import PermutationResult, permutation_null
from ._resolve import resolve_estimator

__all__ = ["PermutationResult", "permutation_test", "permutation_null"]


def permutation_test(x, y, estimator="binned", n_permutations=200, *, rng=None, base=2,
                     progress=True):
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
    progress : bool, default True
        Show a progress bar over the permutations once the test has run for 3 s.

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
    (0.01, (99,), 'bit')
    """
    est = resolve_estimator(estimator)
    est.require("mi")
    check_base(base)
    xa, ya = est.pair(x, y)
    return permutation_null(est, "mi", (xa, ya), 1, n_permutations, rng, base, "upper",
                            progress=progress, what="mutual information")
