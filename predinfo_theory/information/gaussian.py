"""Gaussian (covariance) estimator: exact for jointly Gaussian variables.

For the linear channel x_{t+1} = c x_t + ξ of the paper (eqs 11–17, lost in the text and
restored in NOTES.md) the pair (X_t, X_{t+1}) is jointly Gaussian and
I = −½ log₂(1 − c²); this estimator recovers it from the sample covariance.  Every query
(entropy, conditional entropy, MI, conditional MI, hence transfer entropy, active
information storage, entropy rate) is a signed sum of Gaussian joint entropies
H(S) = ½ log((2πe)^{d_S} det Σ_S), from samples or from a given covariance matrix.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .._units import check_base
from .._validation import as_finite_array
from ._core import TERMS, Estimator, _as_bool, _user_stacklevel

__all__ = ["Gaussian"]

_RCOND = 1e-12  # eigenvalue ratio below which a correlation matrix counts as singular
#: eigenvalue ratio below which (and above _RCOND) a correlation matrix is refused as
#: ill-conditioned: its smallest eigenvalue has fewer than ~6 correct digits (absolute
#: error ~1e-16 of the largest), so log det would be rounding, not data
_RILL = 1e-10
_NAMES = {"entropy": ("x",), "cond_entropy": ("x", "y"), "mi": ("x", "y"),
          "cmi": ("x", "y", "z")}
_LOG2PI = math.log(2 * math.pi)


def _logdet(r: np.ndarray, what: str = "the covariance") -> float:
    """log det of a correlation matrix; -inf when (numerically) singular; ValueError
    (naming ``what``) when ill-conditioned, between singular and trustworthy."""
    ev = np.linalg.eigvalsh(r)
    if ev[0] <= _RCOND * ev[-1]:
        return -math.inf
    if ev[0] <= _RILL * ev[-1]:
        raise ValueError(f"{what} is ill-conditioned (eigenvalue ratio {ev[0] / ev[-1]:.3g} "
                         f"< {_RILL:g} of its correlation matrix): the Gaussian value would "
                         "be dominated by rounding; remove the (nearly) linearly dependent "
                         "dimensions")
    return float(np.sum(np.log(ev)))


def _warn_degenerate(kind: str, value: float) -> None:
    from ..exceptions import DegenerateCovarianceWarning

    warnings.warn(f"Gaussian {kind} is {value}: the joint covariance is singular (an exact "
                  "linear relation between the variables)", DegenerateCovarianceWarning,
                  stacklevel=_user_stacklevel())


class Gaussian(Estimator):
    """Estimates of the Gaussian with the samples' mean and covariance.

    No bins and no range: the value depends on the samples' covariance only.

    Parameters
    ----------
    drop_redundant : bool, default False
        What to do with a constant column or with columns of one variable that are
        linear combinations of each other: False raises ValueError; True drops them
        (keeping, in column order, each column that is not a linear combination of the
        ones kept before it) and warns with a UserWarning naming them, as JIDT's Gaussian
        calculators do.  A dropped column carries no information beyond the kept ones, so
        MI and conditional MI are unchanged; an entropy then refers to the kept columns.

    Notes
    -----
    Maximum-likelihood covariance (divisor N, ``ddof=0``; JIDT and scipy's ``np.cov``
    default ``ddof=1`` give the same MI, since MI is scale-free, but entropies differ by
    ½ d log(N/(N−1))).  H(S) = ½ (d_S log 2πe + log det Σ_S) and, e.g.,
    I(X; Y) = ½ log(det Σ_x det Σ_y / det Σ_xy).  The local value of sample t is the same
    signed sum of −log N(z_{S,t}; Σ_S) (centred samples); with the ML covariance the
    quadratic forms average to d_S, so the mean of the locals is the estimate.  A singular
    joint covariance with regular parts (an exact linear relation between x and y, smallest
    eigenvalue of the correlation matrix ≤ 1e-12 times the largest) gives +inf MI (and a
    conditional entropy of x given a variable it is a linear function of, -inf), with a
    :class:`~predinfo_theory.exceptions.DegenerateCovarianceWarning`: the exact Gaussian
    answer.  An ill-conditioned covariance (smallest eigenvalue between 1e-12 and 1e-10
    times the largest, where log det would be rounding noise) raises ValueError.

    Examples
    --------
    >>> import numpy as np
    >>> rho = 0.6
    >>> z = np.tile([[1, 1], [1, -1], [-1, 1], [-1, -1]], (10, 1))   # uncorrelated, unit
    >>> x = z[:, 0]; y = rho * z[:, 0] + np.sqrt(1 - rho**2) * z[:, 1]  # corr exactly rho
    >>> bool(np.isclose(Gaussian().estimate(x, y), -0.5 * np.log2(1 - rho**2), atol=1e-12))
    True
    >>> cov = [[1.0, rho], [rho, 1.0]]                 # the same from a covariance matrix
    >>> bool(np.isclose(Gaussian.mi_from_covariance(cov, [0], [1]),
    ...                 -0.5 * np.log2(1 - rho**2), rtol=1e-14))
    True
    """

    name = "gaussian"
    kinds = ("entropy", "cond_entropy", "mi", "cmi")

    def __init__(self, drop_redundant=False):
        self.drop_redundant = _as_bool("drop_redundant", drop_redundant)

    def _min_samples_blocks(self, kind, blocks) -> int:
        return 10 * sum(b.shape[1] for b in blocks)

    # ------------------------------------------------------------------ columns
    def _keep(self, kind, r, sd, spans) -> list[np.ndarray]:
        """Column indices kept per block (constant / redundant ones dropped or refused)."""
        kept, dropped = [], []
        for name, (lo, hi) in zip(_NAMES[kind], spans, strict=True):
            cols: list[int] = []
            for j in range(lo, hi):
                if sd[j] == 0:
                    if not self.drop_redundant:
                        raise ValueError(f"{name} must not be constant: dimension {j - lo} "
                                         "has zero variance (Gaussian(drop_redundant=True) "
                                         "drops it)")
                    dropped.append(f"{name}[{j - lo}] (constant)")
                    continue
                trial = [*cols, j]
                if len(trial) > 1 and not math.isfinite(
                        _logdet(r[np.ix_(trial, trial)], f"the covariance of {name}")):
                    if not self.drop_redundant:
                        raise ValueError(f"{name} must have a non-singular covariance (its "
                                         "dimensions are linearly dependent; "
                                         "Gaussian(drop_redundant=True) drops the redundant)")
                    dropped.append(f"{name}[{j - lo}] (linear combination of the others)")
                    continue
                cols.append(j)
            if not cols:
                raise ValueError(f"{name} has no non-constant dimension left")
            kept.append(np.asarray(cols))
        if dropped:
            warnings.warn(f"Gaussian: dropped redundant columns {', '.join(dropped)}",
                          UserWarning, stacklevel=_user_stacklevel())
        return kept

    def _terms(self, kind, r, logsd, kept):
        """[(sign, indices, logdet Σ_S)] of the query (raise / inf on singular terms)."""
        out = []
        for sign, subset in TERMS[kind]:
            idx = np.concatenate([kept[i] for i in subset])
            what = " ".join(_NAMES[kind][i] for i in subset)
            ld = _logdet(r[np.ix_(idx, idx)], f"the joint covariance of ({what})")
            if not math.isfinite(ld) and (sign > 0) == (kind in ("mi", "cmi")):
                raise ValueError(f"the {kind} query is ill-defined for these data: the "
                                 "variables are exact linear functions of each other "
                                 f"({' '.join(_NAMES[kind][i] for i in subset)} singular)")
            out.append((sign, idx, ld + 2.0 * float(np.sum(logsd[idx]))))
        return out

    @staticmethod
    def _value(kind, terms) -> float:
        total = 0.0
        for sign, idx, ld in terms:
            if not math.isfinite(ld):
                # a singular joint term: an exact linear relation.  MI / CMI (its term has
                # sign -1) are +inf; a conditional entropy (sign +1) is -inf: x is a
                # function of the condition.  Both exact, both warned.
                value = math.inf if sign < 0 else -math.inf
                _warn_degenerate(kind, value)
                return value
            total += sign * 0.5 * (idx.size * (_LOG2PI + 1.0) + ld)
        return max(total, 0.0) if kind in ("mi", "cmi") else total

    def _standardise(self, kind, blocks):
        z = np.hstack(blocks)
        top = np.max(np.abs(z), axis=0)
        top = np.where(top > 0, top, 1.0)  # moments of z / top: no overflow near 1e308
        z = z - top * np.mean(z / top, axis=0)
        sd = top * np.sqrt(np.mean((z / top) ** 2, axis=0))
        u = z / np.where(sd > 0, sd, 1.0)
        r = (u.T @ u) / z.shape[0]
        edges = np.cumsum([0] + [b.shape[1] for b in blocks])
        kept = self._keep(kind, r, sd, list(zip(edges[:-1], edges[1:], strict=True)))
        logsd = np.log(np.where(sd > 0, sd, 1.0))
        return u, r, logsd, kept

    # ------------------------------------------------------------------ protocol
    def _value_query(self, kind, blocks) -> float:
        _, r, logsd, kept = self._standardise(kind, blocks)
        return self._value(kind, self._terms(kind, r, logsd, kept))

    def _local_query(self, kind, blocks) -> np.ndarray:
        u, r, logsd, kept = self._standardise(kind, blocks)
        terms = self._terms(kind, r, logsd, kept)
        if not math.isfinite(self._value(kind, terms)):
            raise ValueError(f"x and y are linearly dependent: local Gaussian {kind} is "
                             "infinite")
        out = np.zeros(u.shape[0])
        for sign, idx, ld in terms:
            uu = u[:, idx]
            q = np.einsum("ij,ij->i", uu @ np.linalg.inv(r[np.ix_(idx, idx)]), uu)
            out += sign * 0.5 * (idx.size * _LOG2PI + ld + q)
        return out

    # ------------------------------------------------------------------ covariance input
    def _from_covariance(self, kind, cov, index_blocks, base, names=None) -> float:
        check_base(base)
        c = as_finite_array("cov", cov)
        if c.ndim != 2 or c.shape[0] != c.shape[1] or c.shape[0] == 0:
            raise ValueError(f"cov must be a square matrix, got shape {c.shape}")
        if not np.allclose(c, c.T, rtol=1e-10, atol=0):
            raise ValueError("cov must be symmetric")
        names = names or _NAMES[kind]
        blocks = []
        for name, idx in zip(names, index_blocks, strict=True):
            ix = np.asarray(idx) if np.ndim(idx) == 1 else np.empty(0, dtype=float)
            if ix.size == 0 or ix.dtype.kind not in "iu" \
                    or any(isinstance(i, (bool, np.bool_)) for i in idx) \
                    or ix.min() < 0 or ix.max() >= c.shape[0]:
                raise ValueError(f"{name} must be a non-empty list of integer indices into "
                                 f"cov (0..{c.shape[0] - 1}), got {idx!r}")
            blocks.append(ix)
        idx = np.concatenate(blocks)
        if np.unique(idx).size != idx.size:
            raise ValueError(f"{', '.join(names)} must be disjoint lists of distinct indices, got "
                             f"{[b.tolist() for b in blocks]}")
        sub = c[np.ix_(idx, idx)]
        var = np.diag(sub).copy()
        if np.any(var < 0):
            raise ValueError(f"cov must have a non-negative diagonal, got {var.min()!r}")
        sd = np.sqrt(var)
        s = np.where(sd > 0, sd, 1.0)
        r = sub / s[:, None] / s[None, :]
        edges = np.cumsum([0] + [b.size for b in blocks])
        kept = self._keep(kind, r, sd, list(zip(edges[:-1], edges[1:], strict=True)))
        nats = self._value(kind, self._terms(kind, r, np.log(s), kept))
        return float(self._convert(nats, base))

    @classmethod
    def mi_from_covariance(cls, cov, x, y, z=None, *, base=2, drop_redundant=False) -> float:
        """I(X; Y) (or I(X; Y | Z) when ``z`` is given) of a Gaussian with covariance cov.

        ``x``, ``y``, ``z`` are lists of row/column indices of ``cov``; e.g. for a
        stationary Gaussian process with autocovariance γ, the block Toeplitz matrix of
        γ gives the exact transfer entropy or predictive information (see
        :mod:`predinfo_theory.testing`).  In units of ``base``.
        """
        est = cls(drop_redundant)
        if z is None:
            return est._from_covariance("mi", cov, (x, y), base)
        return est._from_covariance("cmi", cov, (x, y, z), base, ("x", "y", "z"))

    @classmethod
    def entropy_from_covariance(cls, cov, x=None, given=None, *, base=2,
                                drop_redundant=False) -> float:
        """Differential entropy H(X) (or H(X | given)) of a Gaussian with covariance cov.

        ``x`` defaults to all indices.  In units of ``base``.

        Examples
        --------
        >>> round(Gaussian.entropy_from_covariance([[1.0]], base=np.e), 12)   # ½ ln 2πe
        1.418938533205
        """
        est = cls(drop_redundant)
        if x is None:  # every index (cov itself is checked by _from_covariance)
            x = list(range(np.shape(cov)[0])) if np.ndim(cov) >= 1 else [0]
        if given is None:
            return est._from_covariance("entropy", cov, (x,), base)
        return est._from_covariance("cond_entropy", cov, (x, given), base, ("x", "given"))
