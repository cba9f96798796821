"""The permutation (shuffle) null of an information query: the kernel of every significance test.

Every definition's ``significance`` method and :func:`~.significance.permutation_test`
(MI) run :func:`permutation_null`: the rows of one block are permuted (the source history
for transfer entropy, the past for AIS and the entropy rate, y for MI), which destroys the
dependence the measure is about and keeps the marginals.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._progress import progress_bar
from .._rng import as_rng
from .._units import check_base, from_nats
from .._validation import check_int, check_memory
from ..exceptions import WorkTooLargeError
from ._core import unit_name

__all__ = ["PermutationResult", "permutation_null", "MAX_PERMUTATIONS"]

#: most permutations of one test (a p-value resolution of 1e-5; more is refused up front:
#: each permutation is a full re-estimate, ~1 ms at n = 1000)
MAX_PERMUTATIONS = 10**5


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
        "bit" unless another base was asked for (:func:`predinfo_theory._units.unit_name`).
    """

    estimate: float
    p_value: float
    null_distribution: np.ndarray
    unit: str

    def __repr__(self) -> str:
        return (f"PermutationResult(estimate={self.estimate:.6g} {self.unit}, "
                f"p_value={self.p_value:.4g}, {self.null_distribution.size} permutations)")

    @property
    def n_permutations(self) -> int:
        return int(self.null_distribution.size)


def permutation_null(est, kind, blocks, index, n_permutations, rng, base, tail, what,
                     progress=True):
    """Permutation test of a query: re-estimate with the rows of ``blocks[index]`` permuted.

    ``tail="upper"``: H0 is "no dependence", large values are significant (MI, CMI,
    transfer entropy, AIS, PI); ``tail="lower"``: small values are (conditional entropy,
    entropy rate: memory lowers them).
    """
    n_permutations = check_int("n_permutations", n_permutations, minimum=1)
    if n_permutations > MAX_PERMUTATIONS:
        raise WorkTooLargeError(f"n_permutations must be <= MAX_PERMUTATIONS = "
                                f"{MAX_PERMUTATIONS} (a p-value resolution of 1e-5), got "
                                f"{n_permutations!r}")
    check_base(base)
    gen = as_rng(rng)
    n = blocks[0].shape[0]
    est._check_n(n)
    check_memory(f"n_permutations={n_permutations} permutations of {n} rows",
                 8.0 * n * n_permutations, alternative="fewer permutations")
    value = est.query(kind, blocks, base=base, what=what)  # warns once if short
    bar = progress_bar(progress, n_permutations, "permutation test", unit="perm")
    perms = [gen.permutation(n) for _ in range(n_permutations)]
    try:
        if kind == "mi" and index == 1 and hasattr(est, "_null_nats"):
            null_nats = est._null_nats(blocks[0], blocks[1], perms)
        else:
            null_nats = []
            for p in perms:
                shuffled = list(blocks)
                shuffled[index] = blocks[index][p]
                null_nats.append(est._value_query(kind, shuffled))
                bar.update()
    finally:
        bar.close()
    null = np.asarray(from_nats(np.asarray(null_nats, dtype=float), base))
    extreme = null >= value if tail == "upper" else null <= value
    p_value = (1 + int(np.count_nonzero(extreme))) / (1 + n_permutations)
    return PermutationResult(value, p_value, null, unit_name(base))
