"""The public exception and warning types of predinfo_theory.

Every error the library raises for a bad argument is a ``ValueError`` (or ``TypeError``)
whose message names the argument and the value; the types here are the ones a caller may
want to catch by name:

* :class:`WorkTooLargeError` — a call refused *up front* because the work it asks for
  (arrays of ``n_steps * n_chains``, ``n_permutations`` shuffles, a history length ``k``,
  a grid) would not fit in the available memory or time budget.  It is both a
  ``ValueError`` (a bad argument: the message names it and its value) and a
  ``MemoryError`` (code that catches out-of-memory keeps working), and it is raised before
  anything large is allocated;
* :class:`ShortSeriesWarning` — an information estimate from too few samples (still
  returned, with the estimate attached);
* :class:`DegenerateCovarianceWarning` — a Gaussian estimate is infinite because the
  covariance is singular: an exact linear dependence (the Gaussian MI of ``x`` with
  ``a x + b`` is ``+inf``);
* :class:`LearningDiverged` — an online learning run (``learn_map``, ``learn_loop``,
  ``learn_arena``) whose gain left its bounds: not a bad argument but what the dynamics
  did, so a ``RuntimeError`` carrying the record up to the divergence.

``predinfo_theory._validation.WorkTooLargeError``,
``predinfo_theory.information.ShortSeriesWarning`` and
``predinfo_theory.learning.LearningDiverged`` are the same classes (old import paths
kept).

May import: nothing (a leaf: every module may import it).
"""

from __future__ import annotations

__all__ = ["WorkTooLargeError", "ShortSeriesWarning", "DegenerateCovarianceWarning",
           "LearningDiverged"]


class WorkTooLargeError(ValueError, MemoryError):
    """A call was refused up front: the work it asks for would not fit.

    Raised before anything large is allocated, with a message that names the argument(s)
    that set the size, their values, the estimated memory and, where there is one, the
    streaming alternative.  A ``ValueError`` (a bad argument) and a ``MemoryError``.

    Examples
    --------
    >>> import predinfo_theory as P
    >>> try:
    ...     P.simulate_map(0.9, 0.06, 10**12, rng=1)
    ... except P.WorkTooLargeError as exc:
    ...     print("n_steps" in str(exc))
    True
    """


class ShortSeriesWarning(UserWarning):
    """Too few samples to trust an information estimate; the estimate is still returned.

    Attributes
    ----------
    estimate : float
        The estimate that was returned (in the requested base).
    n_samples, min_samples : int
        Number of samples used and the number the estimator asks for.
    """

    def __init__(self, message: str, estimate: float, n_samples: int, min_samples: int):
        super().__init__(message)
        self.estimate = estimate
        self.n_samples = n_samples
        self.min_samples = min_samples


class DegenerateCovarianceWarning(UserWarning):
    """A Gaussian information value is ``+inf`` (or an entropy ``-inf``): the covariance
    is singular, an exact linear dependence between the variables.  The infinite value is
    the exact answer for Gaussian variables and is returned; near-singular (but not exactly
    singular) covariances raise a ``ValueError`` instead of returning rounding noise."""


class LearningDiverged(RuntimeError):
    """A learned gain left ``c_bounds`` (the learning rate is likely too large).

    A ``RuntimeError``, not a ``ValueError``: the arguments were valid, the run diverged.

    Attributes
    ----------
    t : ndarray, shape (n_recorded,)
        Recorded steps up to the divergence.
    trace : ndarray, shape (n_recorded, ...)
        The recorded gains up to the divergence (time first).
    step : int
        The first step out of bounds.
    chain : int
        Its chain.
    value : float
        Its gain (may be inf or nan).
    """

    def __init__(self, message, *, t, trace, step, chain, value):
        super().__init__(message)
        self.t, self.trace = t, trace
        self.step, self.chain, self.value = step, chain, value
