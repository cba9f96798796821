"""Estimator lookup by name, and the base of the definition value objects."""

from __future__ import annotations

import numpy as np

from .._validation import check_base
from ._core import Estimator, unit_name
from ._permutation import permutation_null
from .binned import Binned
from .discrete import Discrete
from .gaussian import Gaussian
from .kl import KozachenkoLeonenko
from .ksg import KSG

__all__ = ["resolve_estimator", "Measure"]

_NAMES = {"binned": Binned, "gaussian": Gaussian, "ksg": KSG, "discrete": Discrete,
          "kl": KozachenkoLeonenko}


def resolve_estimator(estimator) -> Estimator:
    """An Estimator from an instance or a name.

    Names: "binned" (``Binned()``, 30 bins), "gaussian" (``Gaussian()``), "ksg"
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

    A subclass (a frozen dataclass with a ``base`` field) implements
    ``_blocks(estimator, *data, trials)`` -> prepared blocks, and sets ``kind`` (the
    query), ``permuted`` (the block a permutation test shuffles) and ``tail``.
    """

    kind = "mi"
    permuted = 1
    tail = "upper"
    what = "mutual information"

    def _check_base(self):
        check_base(self.base)

    @property
    def unit(self) -> str:
        """Unit of the values ("bits" for base 2)."""
        return unit_name(self.base)

    def _estimate(self, estimator, *data, trials=False) -> float:
        est = resolve_estimator(estimator)
        est._check_kind(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return est.query(self.kind, blocks, base=self.base, what=self.what)

    def _local(self, estimator, *data, trials=False) -> np.ndarray:
        est = resolve_estimator(estimator)
        est._check_kind(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return est.local_query(self.kind, blocks, base=self.base)

    def _significance(self, estimator, *data, n_permutations=200, rng=None, trials=False):
        est = resolve_estimator(estimator)
        est._check_kind(self.kind)
        blocks = self._blocks(est, *data, trials=trials)
        return permutation_null(est, self.kind, blocks, self.permuted, n_permutations, rng,
                                self.base, self.tail, self.what)
