"""Exact transfer-entropy cases of the coupled loop for the estimator conformance kit.

:class:`CoupledLoop` is a process in the sense of :mod:`predinfo_theory.testing`
(``simulate(n_steps, *, rng) -> {"source", "target"}`` and ``exact(definition, *, base)``):
the two wheels of ``x' = tanh(C x) + sigma xi`` with the exact transfer entropy
``T_{source -> target}`` (one-step histories) of :func:`~.information.loop_transfer_entropy`
as ground truth: nonlinear and non-Gaussian, unlike the linear VAR cases.
:func:`builtin_cases` lists the cases :mod:`predinfo_theory.testing.exact` registers.

May import: numpy, :mod:`.information`, :mod:`.operator`, :mod:`.rules`,
:mod:`predinfo_theory.simulate`, :mod:`predinfo_theory.information`,
:mod:`predinfo_theory._validation` (not :mod:`predinfo_theory.testing`: it imports this).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .._validation import check_int
from .information import loop_transfer_entropy
from .operator import as_controller, check_sigma, check_wheel
from .rules import GROUND_TRUTH_CONTROLLERS

__all__ = ["CoupledLoop", "builtin_cases"]

#: steps discarded before a sample (the built-in controllers relax within ~10 steps)
BURN_IN = 1000


class CoupledLoop:
    """The loop ``x' = tanh(C x) + sigma xi`` observed as a (source, target) pair of wheels.

    Parameters
    ----------
    C : array_like (2, 2)
    sigma : float, > 0
    source, target : {1, 2}, different
        The wheels observed as ``"source"`` and ``"target"``.

    Examples
    --------
    >>> from predinfo_theory.information import TransferEntropy
    >>> p = CoupledLoop([[0.6, 0.5], [0.0, 0.6]], 0.2)
    >>> round(p.exact(TransferEntropy(1, 1)), 4)
    0.1911
    >>> p.simulate(5, rng=0)["target"].shape
    (5,)
    """

    def __init__(self, C: ArrayLike, sigma: float, *, source: int = 2, target: int = 1):
        self.C = as_controller(C)
        self.sigma = check_sigma(sigma)
        source, target = check_wheel(source, "source"), check_wheel(target, "target")
        if {source, target} != {1, 2}:
            raise ValueError(f"source and target must be 1 and 2 in some order, got "
                             f"{source!r} and {target!r}")
        self.source, self.target = source, target

    @property
    def variables(self) -> tuple[str, ...]:
        return ("source", "target")

    def __repr__(self) -> str:
        return (f"CoupledLoop(C={self.C.tolist()}, sigma={self.sigma!r}, "
                f"source={self.source}, target={self.target})")

    def simulate(self, n_steps: int, *, rng=None) -> dict[str, np.ndarray]:
        """{"source": (n_steps,), "target": (n_steps,)} after :data:`BURN_IN` steps."""
        from ..simulate import simulate_loop

        n_steps = check_int("n_steps", n_steps, minimum=1)
        x = simulate_loop(self.C, self.sigma, n_steps, burn_in=BURN_IN, rng=rng)[:, 0, :]
        return {"source": x[:, self.source - 1], "target": x[:, self.target - 1]}

    def exact(self, definition, *, base=2) -> float:
        """Exact ``T_{source -> target}`` for ``TransferEntropy(k=1, l=1, tau=1, lag=1)``."""
        from ..information import TransferEntropy

        if not (isinstance(definition, TransferEntropy)
                and (definition.k, definition.l, definition.tau, definition.lag)
                == (1, 1, 1, 1)):
            raise ValueError(f"definition must be TransferEntropy(k=1, l=1) (one-step "
                             f"histories, the Markov order of the loop), got {definition!r}")
        return loop_transfer_entropy(self.C, self.sigma, self.source, self.target,
                                     base=base).value


def builtin_cases(sigma: float = 0.2) -> list[tuple]:
    """``(name, process, definition, tags)`` of the coupled-loop TE cases: each controller
    of :data:`~.rules.GROUND_TRUTH_CONTROLLERS`, both directions.

    Examples
    --------
    >>> [c[0] for c in builtin_cases()][:2]
    ['coupled-loop/one_way/te(2->1)', 'coupled-loop/one_way/te(1->2)']
    """
    from ..information import TransferEntropy

    sigma = check_sigma(sigma)
    out = []
    for name, C in GROUND_TRUTH_CONTROLLERS.items():
        for s, t in ((2, 1), (1, 2)):
            out.append((f"coupled-loop/{name}/te({s}->{t})",
                        CoupledLoop(C, sigma, source=s, target=t), TransferEntropy(1, 1),
                        ("coupled-loop", "nonlinear", "cmi")))
    return out
