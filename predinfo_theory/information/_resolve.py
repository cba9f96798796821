"""Estimator lookup by name, and the bases of the definition value objects.

:class:`Measure` runs the queries of every definition; :class:`SeriesMeasure` adds the
``estimate`` / ``local`` / ``significance`` methods of the measures of one time series
(:class:`~.definitions.PredictiveInformation`, :class:`~.infodynamics.EntropyRate`,
:class:`~.infodynamics.ActiveInformationStorage`).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._units import check_base
from .._validation import check_int
from ..exceptions import WorkTooLargeError
from ._core import Estimator, unit_name
from ._permutation import permutation_null
from .binned import Binned
from .discrete import Discrete
from .gaussian import Gaussian
from .kl import KozachenkoLeonenko
from .ksg import KSG

__all__ = ["resolve_estimator", "Measure", "SeriesMeasure", "MAX_HISTORY"]

#: longest history / block length of a definition (past, future, k, l): an embedding of
#: more values per row is refused up front (WorkTooLargeError naming the field)
MAX_HISTORY = 10**5
HISTORY_FIELDS = ("past", "future", "k", "l")

_NAMES = {"binned": Binned, "gaussian": Gaussian, "ksg": KSG, "discrete": Discrete,
          "kl": KozachenkoLeonenko}


def resolve_estimator(estimator) -> Estimator:
    """An Estimator from an instance or a name.

    Names: "binned" (``Binned()``, 30 bins over the data range; the paper's 30 bins on
    [-1, 1] are ``Binned.paper()``), "gaussian" (``Gaussian()``), "ksg"
    (``KSG(k=4)``), "discrete" (``Discrete()``), "kl" (``KozachenkoLeonenko(k=4)``).
    """
    if isinstance(estimator, Estimator):
        return estimator
    if isinstance(estimator, str) and estimator.lower() in _NAMES:
        return _NAMES[estimator.lower()]()
    raise ValueError(f"estimator must be an Estimator or one of {sorted(_NAMES)}, "
                     f"got {estimator!r}")


class Measure:
    """Shared parts of the definitions: the base, the unit and the query runner.

    A subclass (a frozen dataclass with a ``base`` field and int fields >= 1) implements
    ``_blocks(estimator, *data, trials)`` -> prepared blocks, and sets ``kind`` (the
    query), ``permuted`` (the block a permutation test shuffles) and ``tail``.
    """

    kind = "mi"
    permuted = 1
    tail = "upper"
    what = "mutual information"

    def __post_init__(self):
        """Validate the fields in order: ``base`` a logarithm base, every other one (the
        block lengths, histories, delays and lags) an int >= 1."""
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "base":
                check_base(value)
            else:
                value = check_int(field.name, value, minimum=1)   # 100.0 -> 100
                object.__setattr__(self, field.name, value)
                if field.name in HISTORY_FIELDS and value > MAX_HISTORY:
                    raise WorkTooLargeError(
                        f"{field.name} must be <= MAX_HISTORY = {MAX_HISTORY} (an embedding "
                        f"of {value} values per row is refused before it is built), got "
                        f"{value!r}")

    @property
    def unit(self) -> str:
        """Unit of the values ("bit" for base 2)."""
        return unit_name(self.base)

    def _estimate(self, estimator, *data, trials=False) -> float:
        est = resolve_estimator(estimator)
        est.require(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return est.query(self.kind, blocks, base=self.base, what=self.what)

    def _local(self, estimator, *data, trials=False) -> np.ndarray:
        est = resolve_estimator(estimator)
        est.require(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return est.local_query(self.kind, blocks, base=self.base)

    def _significance(self, estimator, *data, n_permutations=200, rng=None, trials=False,
                      progress=True):
        est = resolve_estimator(estimator)
        est.require(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return permutation_null(est, self.kind, blocks, self.permuted, n_permutations, rng,
                                self.base, self.tail, self.what,
                                progress=progress)


class SeriesMeasure(Measure):
    """A measure of one time-first series (n,) or (n, d), or of an ensemble of trials.

    A subclass implements ``_blocks(estimator, series, trials)`` (the delay embedding) and
    says in its docstring how many rows a series gives and which block its permutation
    test shuffles.
    """

    def estimate(self, series, estimator="binned", *, trials=False) -> float:
        """Estimate from a time-first series (n,) or (n, d).

        ``trials=True``: several trials (see :mod:`.embedding`), pooled.
        """
        return self._estimate(estimator, series, trials=trials)

    def local(self, series, estimator="binned", *, trials=False) -> np.ndarray:
        """Local values, one per embedded row (trials in order); their mean is the estimate."""
        return self._local(estimator, series, trials=trials)

    def significance(self, series, estimator="binned", n_permutations=200, *, rng=None,
                     trials=False, progress=True):
        """Permutation test of the value against independence: a PermutationResult.

        The rows of one block are permuted against the others (the class docstring says
        which block, and which tail is significant).  ``progress`` shows a bar over the
        permutations once the test has run for 3 s.
        """
        return self._significance(estimator, series, n_permutations=n_permutations, rng=rng,
                                  trials=trials, progress=progress)
