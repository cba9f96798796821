"""Kraskov–Stögbauer–Grassberger (2004) nearest-neighbour MI estimators, and Frenzel–Pompe CMI.

A binning-free cross-check of the paper's 30-bin estimates: it needs far fewer samples
than a histogram of the same resolution and has no bin-size parameter beyond k.  The
conditional MI of Frenzel & Pompe (2007) gives the transfer entropy (Schreiber 2000) and
the other conditional measures of information dynamics.
"""

from __future__ import annotations

import numpy as np
from scipy.special import digamma

from .._validation import check_int
from ._core import Estimator
from ._neighbours import (
    Space,
    count_in_boxes,
    count_strictly_closer_1d,
    count_within,
    kth_neighbours,
    marginal_radii,
)

__all__ = ["KSG", "count_strictly_closer_1d", "check_metric"]

_METRICS = ("max", "euclidean")


def check_metric(metric) -> str:
    """'max' (alias 'chebyshev', 'inf') or 'euclidean' (alias 'l2')."""
    aliases = {"max": "max", "chebyshev": "max", "inf": "max", "euclidean": "euclidean",
               "l2": "euclidean"}
    if not isinstance(metric, str) or metric.lower() not in aliases:
        raise ValueError(f"metric must be one of {list(_METRICS)}, got {metric!r}")
    return aliases[metric.lower()]


def _constant(a: np.ndarray) -> bool:
    return bool(np.all(a == a[0]))


def _tie_error(eps: np.ndarray, k: int, what: str) -> None:
    n_zero = int(np.count_nonzero(eps == 0))
    if n_zero:
        raise ValueError(
            f"{what}: {n_zero} of {eps.size} samples have at least k = {k} exact duplicates "
            "(k-th neighbour distance 0): nearest-neighbour estimators need continuous data "
            "(ties make them return arbitrarily large values); use Discrete or Binned for "
            "discrete data, or add noise yourself")


class KSG(Estimator):
    """KSG estimator of I(X; Y) (algorithm 1 or 2) and Frenzel–Pompe I(X; Y | Z).

    No bins and no range: nearest-neighbour distances in the data themselves (compare
    :class:`Binned`, which bins the data range, and :meth:`Binned.paper`, [-1, 1]).

    Parameters
    ----------
    k : int, default 4
        Number of nearest neighbours in the joint space (>= 1, < number of samples).
    theiler : int, default 0
        Theiler window w: samples i and j with ``|i − j| <= w`` (temporally close, for time
        series) are never neighbours, neither in the joint space nor in the marginal
        counts.
    algorithm : {1, 2}, default 1
        KSG's first or second estimator (eqs 8 and 9 of Kraskov et al. 2004).  JIDT and
        MILCA default to 2; scikit-learn, NPEET and infomeasure to 1.
    metric : {"max", "euclidean"}, default "max"
        Norm within each variable; the joint space uses the maximum of the variables'
        norms (see :mod:`predinfo_theory.information._neighbours`).

    Notes
    -----
    ε_i is the distance of sample i to its k-th neighbour in the joint space.

    *Algorithm 1*: n_x(i), n_y(i) count the samples strictly closer than ε_i in each
    marginal, and I = ψ(k) + ψ(N) − ⟨ψ(n_x + 1) + ψ(n_y + 1)⟩.

    *Algorithm 2*: ε_x(i), ε_y(i) are the largest marginal distances among the k
    neighbours, n_x(i), n_y(i) count the samples (other than i) at marginal distance
    ≤ ε_x(i), ≤ ε_y(i), and I = ψ(k) − 1/k + ψ(N) − ⟨ψ(n_x) + ψ(n_y)⟩.  Should other
    samples tie with the k-th neighbour's joint distance (possible with discretised
    coordinates), all samples at joint distance ≤ ε_i count as neighbours for ε_x, ε_y, so
    the value does not depend on the order of the samples.

    *Conditional MI, algorithm 1* (Frenzel & Pompe 2007): with ε_i from the (x, y, z)
    space, I(X; Y | Z) = ψ(k) − ⟨ψ(n_xz + 1) + ψ(n_yz + 1) − ψ(n_z + 1)⟩ with strict
    counts in the (x, z), (y, z) and z spaces.

    *Conditional MI, algorithm 2* (Frenzel–Pompe adapted to algorithm 2 by Wibral,
    Vicente & Lindner 2014, "Transfer entropy in neuroscience", in *Directed Information
    Measures in Neuroscience*; JIDT's ``ConditionalMutualInfoCalculatorMultiVariateKraskov2``):
    ε_x(i), ε_y(i), ε_z(i) are the largest marginal distances among the joint neighbours
    (ties with the k-th included, as for the MI); n_z(i) counts the samples (other than i)
    with ‖z_j − z_i‖ ≤ ε_z(i), n_xz(i) those that also have ‖x_j − x_i‖ ≤ ε_x(i) (a box
    with one radius per variable), n_yz(i) likewise, and I(X; Y | Z) = ψ(k) − 2/k +
    ⟨ψ(n_z) − ψ(n_xz) + 1/n_xz − ψ(n_yz) + 1/n_yz⟩.  Equal to JIDT's value to round-off
    (max-norm and Euclidean; with its noise and normalisation off).  It has a small
    positive bias on (conditionally) independent data, ~+0.015 nats at k = 4 for
    n = 500..8000 with 1-D variables (measured), which algorithm 1 does not have.

    The local value of sample i is the term inside the mean.  Estimates are not clipped at
    0.  Conventions where peers differ: no noise is added (infomeasure adds N(0, 1e-10²),
    scikit-learn 1e-10 × mean ``|x|``, JIDT 1e-8 after normalising; the data are used as
    given); no normalisation to unit variance (scikit-learn and JIDT do; KSG is invariant
    to it only in the max-norm with 1-D variables); ψ(N) not ψ(N − 1).  infomeasure's
    ``ksg_id=2`` and its Euclidean joint distance are other estimators (a common radius
    ε_i for all marginals; the Euclidean norm of the stacked coordinates).

    A variable that is constant gives the exact answer 0 (for MI, and for conditional MI
    when x or y is constant); a constant z gives the MI of the same algorithm.  Samples
    whose k-th neighbour distance is 0 (ties, discrete data) raise ValueError: the digamma
    terms would be meaningless and the estimate large.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal(4000)
    >>> y = 0.6 * x + 0.8 * rng.standard_normal(4000)
    >>> bool(abs(KSG().estimate(x, y) - (-0.5 * np.log2(1 - 0.6**2))) < 0.04)
    True
    >>> bool(abs(KSG(algorithm=2).estimate(x, y) - (-0.5 * np.log2(1 - 0.6**2))) < 0.04)
    True
    """

    name = "ksg"
    kinds = ("mi", "cmi")

    def __init__(self, k=4, theiler=0, algorithm=1, metric="max"):
        self.k = check_int("k", k, minimum=1)
        self.theiler = check_int("theiler", theiler, minimum=0)
        if (isinstance(algorithm, (bool, np.bool_))
                or not isinstance(algorithm, (int, np.integer)) or algorithm not in (1, 2)):
            raise ValueError(f"algorithm must be 1 or 2, got {algorithm!r}")
        self.algorithm = int(algorithm)
        self.metric = check_metric(metric)

    def _check_n(self, n: int) -> None:
        if self.k > n - 1 - 2 * self.theiler:
            if self.theiler:
                raise ValueError(f"k must be <= n - 1 - 2*theiler = {n - 1 - 2 * self.theiler} "
                                 f"(n = {n} samples, theiler = {self.theiler}), got {self.k}")
            raise ValueError(f"k must be < the number of samples n = {n}, got {self.k}")

    def _min_samples_blocks(self, kind, blocks) -> int:
        return max(50, 10 * self.k)

    # ------------------------------------------------------------------ MI
    def _mi_local(self, x, y) -> np.ndarray:
        n, k, w = x.shape[0], self.k, self.theiler
        if _constant(x) or _constant(y):
            return np.zeros(n)  # exact: I(X; Y) = 0 when one variable is constant
        joint = Space([x, y], self.metric)
        eps, _ = kth_neighbours(joint, k, w)
        _tie_error(eps, k, "KSG mutual information")
        sx, sy = Space([x], self.metric), Space([y], self.metric)
        if self.algorithm == 1:
            nx = count_within(sx, eps, w, strict=True)
            ny = count_within(sy, eps, w, strict=True)
            table = digamma(np.arange(1, max(nx.max(), ny.max()) + 2, dtype=float))
            return (digamma(k) + digamma(n)) - table[nx] - table[ny]
        ex, ey = marginal_radii(joint, eps, w, (sx, sy))
        nx = count_within(sx, ex, w, strict=False)
        ny = count_within(sy, ey, w, strict=False)
        table = digamma(np.arange(0, max(nx.max(), ny.max()) + 1, dtype=float))  # nx >= k >= 1
        return (digamma(k) - 1.0 / k + digamma(n)) - table[nx] - table[ny]

    # ------------------------------------------------------------------ CMI
    def _cmi_local(self, x, y, z) -> np.ndarray:
        n, k, w = x.shape[0], self.k, self.theiler
        if _constant(x) or _constant(y):
            return np.zeros(n)
        if _constant(z):
            return self._mi_local(x, y)  # conditioning on a constant changes nothing
        joint = Space([x, y, z], self.metric)
        eps, _ = kth_neighbours(joint, k, w)
        _tie_error(eps, k, "KSG conditional mutual information")
        if self.algorithm == 2:
            return self._cmi2_local(joint, eps, Space([x], self.metric),
                                    Space([y], self.metric), Space([z], self.metric))
        nxz = count_within(Space([x, z], self.metric), eps, w, strict=True)
        nyz = count_within(Space([y, z], self.metric), eps, w, strict=True)
        nz = count_within(Space([z], self.metric), eps, w, strict=True)
        top = max(nxz.max(), nyz.max(), nz.max())
        table = digamma(np.arange(1, top + 2, dtype=float))  # psi(m + 1)
        return digamma(k) - table[nxz] - table[nyz] + table[nz]

    def _cmi2_local(self, joint, eps, sx, sy, sz) -> np.ndarray:
        # Wibral, Vicente & Lindner (2014) / JIDT's Kraskov2 CMI: marginal radii from the
        # joint neighbours; n_xz counts |x_j - x_i| <= eps_x AND |z_j - z_i| <= eps_z
        k, w = self.k, self.theiler
        ex, ey, ez = marginal_radii(joint, eps, w, (sx, sy, sz))
        nz, nxz, nyz = count_in_boxes(sz, ez, ((sx, ex), (sy, ey)), w)
        # nz >= nxz, nyz >= k >= 1: the joint neighbours lie in every box
        table = digamma(np.arange(0, nz.max() + 1, dtype=float))
        return ((digamma(k) - 2.0 / k) + table[nz] - table[nxz] + 1.0 / nxz
                - table[nyz] + 1.0 / nyz)

    def _local_query(self, kind, blocks) -> np.ndarray:
        if kind == "mi":
            return self._mi_local(*blocks)
        return self._cmi_local(*blocks)
