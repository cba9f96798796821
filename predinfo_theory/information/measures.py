"""What is measured, static part: entropy, conditional entropy, conditional MI (value objects).

Each definition says *what* quantity is meant and its unit; the estimator argument says
how (:class:`Discrete`, :class:`Binned`, :class:`Gaussian`, :class:`KSG`,
:class:`KozachenkoLeonenko`; see the table in :mod:`predinfo_theory.information`).
Paper: H(X) (eq. 18) and H(X_{t+1} | X_t) (eq. 19) are the two terms of
I(X_{t+1}; X_t) = H(X) − H(X_{t+1} | X_t) (eq. 21, Appendix A.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._resolve import Measure

__all__ = ["Entropy", "ConditionalEntropy", "ConditionalMutualInformation", "entropy",
           "conditional_entropy", "conditional_mutual_information"]


def _same_n(blocks, names):
    n0 = blocks[0].shape[0]
    for b, nm in zip(blocks[1:], names[1:], strict=True):
        if b.shape[0] != n0:
            raise ValueError(f"{names[0]} and {nm} must have the same number of samples, got "
                             f"{n0} and {b.shape[0]}")
    return list(blocks)


@dataclass(frozen=True)
class Entropy(Measure):
    """Shannon entropy H(X) (discrete estimators) or differential entropy (continuous ones).

    Parameters
    ----------
    base : float, default 2

    Notes
    -----
    Discrete / Binned give the plug-in entropy of the (binned) states; Gaussian
    ½ log((2πe)^d det Σ); KozachenkoLeonenko the nearest-neighbour differential entropy.
    No permutation test: permuting samples leaves every entropy estimate unchanged.

    Examples
    --------
    >>> Entropy().estimate([0, 1, 2, 3] * 25, "discrete")
    2.0
    """

    base: float = 2
    kind = "entropy"
    what = "entropy"

    def _blocks(self, est, x, trials=False):
        return [est.prepare("x", x)]

    def estimate(self, x, estimator="discrete") -> float:
        """Estimate H(X) from samples x (n,) or (n, d)."""
        return self._estimate(estimator, x)

    def local(self, x, estimator="discrete") -> np.ndarray:
        """Local values h(x_t) = −log p(x_t), shape (n,); their mean is the estimate."""
        return self._local(estimator, x)


@dataclass(frozen=True)
class ConditionalEntropy(Measure):
    """Conditional entropy H(X | Y) = H(X, Y) − H(Y).

    The permutation test permutes y: under H0 (X, Y independent) H(X | Y) = H(X), and
    small values are significant (``tail="lower"``).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0, 1, 0, 1] * 25); y = np.array([0, 0, 1, 1] * 25)
    >>> ConditionalEntropy().estimate(x, y, "discrete"), ConditionalEntropy().estimate(x, x)
    (1.0, 0.0)
    """

    base: float = 2
    kind = "cond_entropy"
    what = "conditional entropy"
    tail = "lower"

    def _blocks(self, est, x, y, trials=False):
        return _same_n([est.prepare("x", x), est.prepare("y", y)], ("x", "y"))

    def estimate(self, x, y, estimator="discrete") -> float:
        """Estimate H(X | Y) from paired samples."""
        return self._estimate(estimator, x, y)

    def local(self, x, y, estimator="discrete") -> np.ndarray:
        """Local values −log p(x_t | y_t), shape (n,)."""
        return self._local(estimator, x, y)

    def significance(self, x, y, estimator="discrete", n_permutations=200, *, rng=None,
                     progress=True):
        """Permutation test (rows of y permuted; small H(X | Y) is significant)."""
        return self._significance(estimator, x, y, n_permutations=n_permutations, rng=rng,
                                  progress=progress)


@dataclass(frozen=True)
class ConditionalMutualInformation(Measure):
    """Conditional mutual information I(X; Y | Z) = H(X|Z) + H(Y|Z) − H(X,Y|Z).

    The permutation test permutes x (as JIDT and infomeasure do for the source).

    Examples
    --------
    >>> import numpy as np
    >>> z = np.array([0, 1] * 50); x = np.array([0, 0, 1, 1] * 25)
    >>> ConditionalMutualInformation().estimate(x, (x + z) % 2, z, "discrete")
    1.0
    """

    base: float = 2
    kind = "cmi"
    what = "conditional mutual information"
    permuted = 0

    def _blocks(self, est, x, y, z, trials=False):
        return _same_n([est.prepare("x", x), est.prepare("y", y), est.prepare("z", z)],
                       ("x", "y", "z"))

    def estimate(self, x, y, z, estimator="ksg") -> float:
        """Estimate I(X; Y | Z) from samples x, y, z (n,) or (n, d)."""
        return self._estimate(estimator, x, y, z)

    def local(self, x, y, z, estimator="ksg") -> np.ndarray:
        """Local values i(x_t; y_t | z_t), shape (n,)."""
        return self._local(estimator, x, y, z)

    def significance(self, x, y, z, estimator="ksg", n_permutations=200, *, rng=None,
                     progress=True):
        """Permutation test of I(X; Y | Z) = 0 (rows of x permuted)."""
        return self._significance(estimator, x, y, z, n_permutations=n_permutations, rng=rng,
                                  progress=progress)


def entropy(x, estimator="discrete", *, base=2) -> float:
    """Estimate the entropy H(X) of samples x (n,) or (n, d); see :class:`Entropy`.

    Examples
    --------
    >>> entropy(["a", "b", "a", "b"] * 5)
    1.0
    """
    return Entropy(base).estimate(x, estimator)


def conditional_entropy(x, y, estimator="discrete", *, base=2) -> float:
    """Estimate H(X | Y) from paired samples; see :class:`ConditionalEntropy`."""
    return ConditionalEntropy(base).estimate(x, y, estimator)


def conditional_mutual_information(x, y, z, estimator="ksg", *, base=2) -> float:
    """Estimate I(X; Y | Z); see :class:`ConditionalMutualInformation`.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> z = rng.standard_normal(4000); x = z + rng.standard_normal(4000)
    >>> y = z + rng.standard_normal(4000)             # x, y depend only through z
    >>> bool(abs(conditional_mutual_information(x, y, z, "gaussian")) < 0.01)
    True
    """
    return ConditionalMutualInformation(base).estimate(x, y, z, estimator)
