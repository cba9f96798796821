"""Nearest-neighbour search and neighbour counts for the KSG and Kozachenko–Leonenko estimators.

Distances follow Kraskov, Stögbauer, Grassberger (2004), Sec. II: within each variable a
norm (``"max"``: the max-norm, ``"euclidean"``: the Euclidean norm), and on a product of
variables the maximum of the variables' norms, ‖(x, y)‖ = max(‖x‖, ‖y‖), so that an
ε-ball of the joint space is the product of the marginal ε-balls (the derivation of KSG
needs this; JIDT uses the same construction).  With the max-norm, or with one-dimensional
variables, this is the max-norm of the stacked coordinates and a ``scipy.spatial.cKDTree``
with ``p=inf`` answers every query; otherwise (Euclidean norms of multi-dimensional
variables) the max-norm ball of the same radius is a superset of the ball (‖z‖∞ is at
most every variable's Euclidean norm), so its points are the candidates and their exact
distances decide, all vectorised.

A Theiler window w excludes pairs |i − j| ≤ w (temporally close samples of a time series)
both from the neighbour search and from the counts.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

__all__ = ["Space", "count_strictly_closer_1d", "kth_neighbours", "count_within",
           "marginal_radii", "count_in_boxes"]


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


class Space:
    """Samples of a product of variables: (n, d) coordinates, block spans, metric."""

    def __init__(self, blocks, metric: str):
        self.z = np.ascontiguousarray(np.hstack(blocks))
        widths = [b.shape[1] for b in blocks]
        edges = np.cumsum([0, *widths])
        self.spans = list(zip(edges[:-1], edges[1:], strict=True))
        self.metric = metric
        self.simple = metric == "max" or max(widths) == 1  # plain max-norm of z

    @property
    def n(self) -> int:
        return self.z.shape[0]

    def dist_pairs(self, i: np.ndarray, j: np.ndarray) -> np.ndarray:
        """Distances between samples i[p] and j[p] (max over the blocks' norms)."""
        d = np.zeros(i.size)
        for lo, hi in self.spans:
            diff = self.z[i, lo:hi] - self.z[j, lo:hi]
            nb = (np.max(np.abs(diff), axis=1) if self.metric == "max"
                  else np.sqrt(np.einsum("ij,ij->i", diff, diff)))
            np.maximum(d, nb, out=d)
        return d

    def lag_dist(self, lag: int) -> np.ndarray:
        """Distances between samples t and t + lag, shape (n - lag,)."""
        d = np.zeros(self.n - lag)
        for lo, hi in self.spans:
            diff = self.z[lag:, lo:hi] - self.z[:-lag, lo:hi]
            nb = (np.max(np.abs(diff), axis=1) if self.metric == "max"
                  else np.sqrt(np.einsum("ij,ij->i", diff, diff)))
            np.maximum(d, nb, out=d)
        return d

    def tree(self) -> cKDTree:
        return cKDTree(self.z, balanced_tree=False, compact_nodes=False)


def kth_neighbours(space: Space, k: int, theiler: int) -> tuple[np.ndarray, np.ndarray]:
    """Distance to the k-th neighbour of every sample and the indices of its k neighbours.

    Returns (eps (n,), idx (n, k)); neighbours exclude the sample and the Theiler window.
    """
    n, w = space.n, theiler
    tree = space.tree()
    eps = np.empty(n)
    nbr = np.empty((n, k), dtype=np.int64)
    if space.simple:
        order = tree.indices  # leaf order: cache-friendly queries
        m = k + 2 * w + 1  # at most 2w + 1 of the m nearest (self included) lie in the window
        d, idx = tree.query(space.z[order], k=m, p=np.inf)
        far = np.abs(idx - order[:, None]) > w
        rank = np.cumsum(far, axis=1)
        pos = np.argmax(rank == k, axis=1)
        eps[order] = d[np.arange(n), pos]
        sel = far & (rank <= k)
        nbr[order] = idx[sel].reshape(n, k)
        return eps, nbr
    # mixed norms: ‖·‖∞ <= dist on the stacked coordinates, so a max-norm ball of radius
    # r contains every sample at dist <= r.  r = the k-th smallest dist among the max-norm
    # k + 2w + 1 nearest (outside the window) bounds the true k-th neighbour distance.
    m = k + 2 * w + 1
    _, idx = tree.query(space.z, k=m, p=np.inf)
    rows = np.repeat(np.arange(n), m)
    d = space.dist_pairs(rows, idx.ravel()).reshape(n, m)
    d[np.abs(idx - np.arange(n)[:, None]) <= w] = np.inf
    r = np.sort(d, axis=1)[:, k - 1]
    ii, jj = _ball_pairs(tree, space.z, r)
    keep = np.abs(ii - jj) > w
    ii, jj = ii[keep], jj[keep]
    dd = space.dist_pairs(ii, jj)
    order = np.lexsort((dd, ii))  # by sample, then by distance
    ii, jj, dd = ii[order], jj[order], dd[order]
    start = np.searchsorted(ii, np.arange(n))
    pick = start[:, None] + np.arange(k)[None, :]
    nbr[:] = jj[pick]
    eps[:] = dd[pick[:, -1]]
    return eps, nbr


def _ball_pairs(tree: cKDTree, z: np.ndarray, r: np.ndarray):
    """All (i, j) with max-norm distance <= r_i, as two flat index arrays."""
    # a relative margin: sqrt(sum of squares) may round 1 ulp below a max component
    lists = tree.query_ball_point(z, r * (1 + 1e-12), p=np.inf)
    lens = np.fromiter(map(len, lists), dtype=np.int64, count=len(lists))
    jj = np.concatenate([np.asarray(v, dtype=np.int64) for v in lists])
    return np.repeat(np.arange(len(lists)), lens), jj


def count_within(space: Space, eps: np.ndarray, theiler: int, *, strict: bool) -> np.ndarray:
    """#{j != i, |i − j| > theiler : dist(i, j) < eps_i} (``strict``) or ``<= eps_i``."""
    n = space.n
    r = eps if not strict else np.nextafter(eps, 0)  # d <= nextafter(e, 0)  <=>  d < e
    if space.simple and space.z.shape[1] == 1:
        e1 = np.nextafter(eps, np.inf) if not strict else eps  # |d| < next(e) <=> |d| <= e
        cnt = count_strictly_closer_1d(space.z[:, 0], e1)
        if strict:
            cnt = np.where(eps > 0, cnt, 0)
    elif space.simple:
        tree = space.tree()
        order = tree.indices
        cnt = np.empty(n, dtype=np.int64)
        cnt[order] = tree.query_ball_point(space.z[order], r[order], p=np.inf,
                                           return_length=True)
        cnt = cnt - 1 if not strict else np.where(eps > 0, cnt - 1, 0)
    else:  # mixed norms: candidates from the max-norm ball (a superset), checked exactly
        tree = space.tree()
        ii, jj = _ball_pairs(tree, space.z, eps)
        d = space.dist_pairs(ii, jj)
        ok = (d < eps[ii] if strict else d <= eps[ii]) & (ii != jj)
        cnt = np.bincount(ii[ok], minlength=n).astype(np.int64)
    for lag in range(1, theiler + 1):  # remove temporally close neighbours
        dist = space.lag_dist(lag)
        close_fw = dist < eps[:n - lag] if strict else dist <= eps[:n - lag]
        close_bw = dist < eps[lag:] if strict else dist <= eps[lag:]
        cnt[:n - lag] -= close_fw
        cnt[lag:] -= close_bw
    return cnt


def marginal_radii(joint: Space, eps: np.ndarray, theiler: int, spaces) -> list[np.ndarray]:
    """Per sample, the largest distance in each of ``spaces`` among its joint neighbours.

    The neighbours of i are all samples j outside the Theiler window at joint distance
    <= eps_i: the k nearest and any sample tied with the k-th (an order-independent
    choice).  KSG algorithm 2's ε_x(i), ε_y(i) (and ε_z(i) for the conditional MI).
    """
    ii, jj = _ball_pairs(joint.tree(), joint.z, eps)
    keep = np.abs(ii - jj) > theiler
    ii, jj = ii[keep], jj[keep]
    keep = joint.dist_pairs(ii, jj) <= eps[ii]
    ii, jj = ii[keep], jj[keep]
    out = []
    for space in spaces:
        e = np.zeros(joint.n)
        np.maximum.at(e, ii, space.dist_pairs(ii, jj))
        out.append(e)
    return out


def count_in_boxes(base: Space, r_base: np.ndarray, others, theiler: int,
                   rows_per_chunk: int = 1024) -> list[np.ndarray]:
    """Counts in a box with one radius per variable (KSG algorithm 2's conditional counts).

    Returns ``[n_base, n_1, ...]`` with n_base(i) = #{j : |i − j| > theiler,
    dist_base(i, j) <= r_base_i} and, for each ``(space, r)`` of ``others``,
    n(i) = #{j counted in n_base(i) : dist_space(i, j) <= r_i}: the samples in the
    product of the base ball and the other variable's ball, each with its own radius.
    The base-ball pairs (candidates from the max-norm k-d tree, then exact distances) are
    enumerated in chunks of query rows to bound memory.
    """
    n = base.n
    tree = base.tree()
    counts = [np.zeros(n, dtype=np.int64) for _ in range(1 + len(others))]
    for lo in range(0, n, rows_per_chunk):
        hi = min(n, lo + rows_per_chunk)
        ii, jj = _ball_pairs(tree, base.z[lo:hi], r_base[lo:hi])
        ii += lo
        keep = np.abs(ii - jj) > theiler
        ii, jj = ii[keep], jj[keep]
        keep = base.dist_pairs(ii, jj) <= r_base[ii]
        ii, jj = ii[keep], jj[keep]
        counts[0][lo:hi] = np.bincount(ii - lo, minlength=hi - lo)
        for cnt, (space, r) in zip(counts[1:], others, strict=True):
            ok = space.dist_pairs(ii, jj) <= r[ii]
            cnt[lo:hi] = np.bincount(ii[ok] - lo, minlength=hi - lo)
    return counts
