"""Kraskov-Stögbauer-Grassberger (2004) nearest-neighbour MI estimator, algorithm 1.

A binning-free cross-check of the paper's 30-bin estimates: it needs far fewer samples
than a histogram of the same resolution and has no bin-size parameter beyond k.
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import digamma

from .._validation import check_int
from ._core import Estimator, _user_stacklevel

__all__ = ["KSG"]


#: largest fraction of samples with a zero k-th neighbour distance KSG accepts (with a
#: warning); more raises ValueError, since each adds about psi(N) - psi(k) nats of bias
_MAX_TIED = 0.01


def _fix_prefix(pred, n: int, idx: np.ndarray) -> np.ndarray:
    """Move idx to the length of the true prefix of a monotone predicate pred(j, rows)."""
    rows = np.arange(idx.size)
    while True:  # forward: while pred(idx) holds
        m = idx < n
        m[m] = pred(idx[m], rows[m])
        if not m.any():
            break
        idx[m] += 1
    while True:  # backward: while pred(idx - 1) fails
        m = idx > 0
        m[m] = ~pred(idx[m] - 1, rows[m])
        if not m.any():
            break
        idx[m] -= 1
    return idx


def count_strictly_closer_1d(v: np.ndarray, eps: np.ndarray) -> np.ndarray:
    """#{j != i : |v_j - v_i| < eps_i} for 1-D values by binary search on the sorted values.

    The comparison is done on the floating-point difference |v_j − v_i| itself (as a
    k-d tree does), not on v_i ± eps_i, so boundary points are classified exactly: the
    approximate ``searchsorted`` positions are corrected by a few vectorised steps.
    Queries run in sorted order (cache-friendly), the counts are returned in input order.
    """
    order = np.argsort(v, kind="stable")
    s = v[order]
    e = eps[order]
    n = s.size
    hi = np.searchsorted(s, s + e, side="left")
    hi = _fix_prefix(lambda j, r: s[j] - s[r] < e[r], n, hi)  # #{s_j - v < eps}
    lo = np.searchsorted(s, s - e, side="right")
    lo = _fix_prefix(lambda j, r: s[r] - s[j] >= e[r], n, lo)  # #{v - s_j >= eps}
    out = np.empty(n, dtype=np.int64)
    out[order] = np.where(e > 0, np.maximum(hi - lo, 0) - 1, 0)
    return out


def _tree(a: np.ndarray) -> tuple[cKDTree, np.ndarray]:
    """A k-d tree of a and its leaf order (querying in that order is cache-friendly)."""
    tree = cKDTree(a, balanced_tree=False, compact_nodes=False)
    return tree, tree.indices


class KSG(Estimator):
    """KSG estimator (algorithm 1, max-norm) of I(X; Y), in bits unless ``base``.

    Parameters
    ----------
    k : int, default 4
        Number of nearest neighbours in the joint space (>= 1, < number of samples).
    theiler : int, default 0
        Theiler window w: samples i and j with |i − j| <= w (temporally close, for time
        series) are never neighbours, neither in the joint space nor in the marginal
        counts.

    Notes
    -----
    For each sample i, ε_i is the max-norm distance to its k-th neighbour in the joint
    space (x, y); n_x(i), n_y(i) count the samples strictly closer than ε_i in each
    marginal.  Then (Kraskov, Stögbauer, Grassberger, Phys. Rev. E 69, 066138 (2004),
    eq. 8)

        I = ψ(k) + ψ(N) − ⟨ψ(n_x + 1) + ψ(n_y + 1)⟩,

    and the local value of sample i is the term inside the mean.  The estimate is not
    clipped at 0: a small negative value means zero within the estimator's error.
    Neighbours are found with ``scipy.spatial.cKDTree``; 1-D marginal counts use binary
    search on the sorted values (exact boundary handling, see
    :func:`count_strictly_closer_1d`).

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal(4000)
    >>> y = 0.6 * x + 0.8 * rng.standard_normal(4000)
    >>> bool(abs(KSG().estimate(x, y) - (-0.5 * np.log2(1 - 0.6**2))) < 0.04)
    True
    """

    name = "ksg"

    def __init__(self, k=4, theiler=0):
        self.k = check_int("k", k, minimum=1)
        self.theiler = check_int("theiler", theiler, minimum=0)

    def _check_n(self, n: int) -> None:
        if self.k > n - 1 - 2 * self.theiler:
            if self.theiler:
                raise ValueError(f"k must be <= n - 1 - 2*theiler = {n - 1 - 2 * self.theiler} "
                                 f"(n = {n} samples, theiler = {self.theiler}), got {self.k}")
            raise ValueError(f"k must be < the number of samples n = {n}, got {self.k}")

    def _min_samples(self, dx, dy) -> int:
        return max(50, 10 * self.k)

    # ------------------------------------------------------------------ neighbours
    def _eps(self, z: np.ndarray) -> np.ndarray:
        k, w = self.k, self.theiler
        tree, order = _tree(z)
        eps = np.empty(z.shape[0])
        if w == 0:
            d, _ = tree.query(z[order], k=[k + 1], p=np.inf)  # k+1: the point itself is one
            eps[order] = d[:, 0]
            return eps
        # among the k + 2w + 1 nearest, at most 2w + 1 (the point included) lie in the
        # window, so at least k remain
        d, idx = tree.query(z[order], k=k + 2 * w + 1, p=np.inf)
        far = np.abs(idx - order[:, None]) > w
        pos = np.argmax(np.cumsum(far, axis=1) == k, axis=1)
        eps[order] = d[np.arange(z.shape[0]), pos]
        return eps

    def _marginal_counts(self, a: np.ndarray, eps: np.ndarray) -> np.ndarray:
        if a.shape[1] == 1:
            cnt = count_strictly_closer_1d(np.ascontiguousarray(a[:, 0]), eps)
        else:
            tree, order = _tree(a)
            r = np.nextafter(eps[order], 0)  # dist <= nextafter(eps, 0)  <=>  dist < eps
            cnt = np.empty(a.shape[0], dtype=np.int64)
            cnt[order] = tree.query_ball_point(a[order], r, p=np.inf, return_length=True)
            cnt = np.where(eps > 0, cnt - 1, 0)
        n = a.shape[0]
        for lag in range(1, self.theiler + 1):  # remove temporally close neighbours
            dist = np.max(np.abs(a[lag:] - a[:-lag]), axis=1)
            cnt[:n - lag] -= dist < eps[:n - lag]
            cnt[lag:] -= dist < eps[lag:]
        return cnt

    def _local_nats(self, x, y) -> np.ndarray:
        n = x.shape[0]
        if np.all(x == x[0]) or np.all(y == y[0]):  # a constant variable: I = 0 exactly
            return np.zeros(n)
        eps = self._eps(np.hstack([x, y]))
        n_zero = int(np.count_nonzero(eps == 0))
        if n_zero > _MAX_TIED * n:  # each such sample adds about psi(N) - psi(k): garbage
            raise ValueError(f"x and y are too heavily tied for KSG: {n_zero} of {n} samples "
                             f"have more than k = {self.k} exact duplicates (k-th neighbour "
                             "distance 0); KSG needs continuous data: add tiny noise or use "
                             "Binned")
        if n_zero:
            warnings.warn(f"KSG: {n_zero} of {n} samples have more than k = {self.k} exact "
                          "duplicates (k-th neighbour distance 0); KSG assumes continuous "
                          "data: add tiny noise or use Binned", UserWarning,
                          stacklevel=_user_stacklevel())
        nx = self._marginal_counts(x, eps)
        ny = self._marginal_counts(y, eps)
        table = digamma(np.arange(1, max(nx.max(), ny.max()) + 2, dtype=float))  # psi(m+1)
        return (digamma(self.k) + digamma(n)) - table[nx] - table[ny]

    def _mi_nats(self, x, y) -> float:
        return float(np.mean(self._local_nats(x, y)))
