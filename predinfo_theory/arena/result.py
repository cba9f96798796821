"""The result of an arena run, :class:`ArenaRun` (Sec. 4, Figs. 3-4): the run's settings,
its records and its streamed accumulators, and the measures a check or a user reads from
them (sensor MI and entropies on the paper's 30 bins, spatial entropy, cells, gyration,
distance, contact / blocked / deadlock fractions).

Split from :mod:`predinfo_theory.arena.run` (which makes it and re-exports it) along the
seam between stepping the closed loop and reading its result.
May import: numpy, :mod:`predinfo_theory._units`, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory.information`,
:mod:`predinfo_theory.arena.measures`, :mod:`predinfo_theory.arena.geometry`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._units import from_bits
from .._validation import renamed_argument
from ..information import StreamingBinnedMI
from . import measures
from .geometry import Arena

__all__ = ["ArenaRun"]


@dataclasses.dataclass(frozen=True)
class ArenaRun:
    """Result of :func:`~predinfo_theory.arena.run.run`.  Array axes: ``(*gain_shape,
    n_chains, ...)``.

    Attributes
    ----------
    c : ndarray ``(*gain_shape)``
        Gains (NaN where a general ``C`` was given).
    C : ndarray ``(*gain_shape, 2, 2)``
    n_steps, n_chains, sigma, dt, decimate : run settings.
    sensors : ndarray ``(n_rec, *gain_shape, n_chains, 2)`` or None
        Noisy sensor values every ``decimate`` steps: row k holds the value the
        controller used at step t = k * decimate (t = 0 is the first step).
    poses : ndarray ``(n_rec, *gain_shape, n_chains, 3)`` or None
        Body-centre x, y, heading after step t = k * decimate.
    contact : ndarray ``(n_rec, *gain_shape, n_chains)`` bool or None
        Contact flags every ``decimate`` steps (recorded with the poses).
    mi_counts, mi_counts_clean : StreamingBinnedMI
        The streamed 30-bin counts of the noisy / noiseless sensor series (every step).
    visits : ndarray ``(*gain_shape, n_chains, FINE_BINS**2)`` int
        Steps spent in each cell of the fine floor grid (:mod:`.measures`).
    path_length, contact_steps, blocked_steps, deadlock_steps : ndarray
        Shape ``(*gain_shape, n_chains)``: path length of the body centre; steps in contact,
        blocked, in a long blocked spell.
    longest_blocked_steps, max_penetration_depth : ndarray ``(*gain_shape, n_chains)``
        Longest blocked spell (steps) and largest penetration into a wall or an obstacle.

    The methods below derive the paper's measures from these fields.
    """

    c: np.ndarray
    C: np.ndarray
    n_steps: int
    n_chains: int
    sigma: float
    dt: float
    decimate: int
    arena: Arena
    sensors: np.ndarray | None
    poses: np.ndarray | None
    contact: np.ndarray | None
    mi_counts: StreamingBinnedMI
    mi_counts_clean: StreamingBinnedMI
    visits: np.ndarray
    path_length: np.ndarray
    contact_steps: np.ndarray
    blocked_steps: np.ndarray
    deadlock_steps: np.ndarray
    longest_blocked_steps: np.ndarray
    max_penetration_depth: np.ndarray

    @property
    def unit(self) -> str:
        """The unit of the information measures (:meth:`mutual_information`,
        :meth:`entropy`, :meth:`conditional_entropy`, :meth:`spatial_entropy`) at their
        default ``base=2``: ``"bit"`` (``base=`` gives another; see
        :func:`predinfo_theory._units.unit_name`)."""
        return "bit"

    def __repr__(self) -> str:
        c = np.asarray(self.c)
        gains = f"c={float(c):g}" if c.ndim == 0 else f"c {c.shape} {c.min():g}..{c.max():g}"
        kept = [k for k in ("sensors", "poses", "contact") if getattr(self, k) is not None]
        return (f"ArenaRun({gains}, sigma={self.sigma:g}, n_steps={self.n_steps}, "
                f"n_chains={self.n_chains}, recorded={'+'.join(kept) or 'none'})")

    def _acc(self, source):
        if source == "noisy":
            return self.mi_counts
        if source == "clean":
            return self.mi_counts_clean
        raise ValueError(f"source must be 'noisy' or 'clean', got {source!r}")

    def mutual_information(self, *, source="noisy", base=2):
        """One-step MI I(X_{t+1}; X_t) per robot and channel ``(*gain_shape, n_chains, 2)``:
        30 bins on [-1, 1], edge-clamped (Sec. 4.2), bits unless ``base``."""
        return self._acc(source).estimate() * _rebase(base)

    def entropy(self, *, source="noisy", base=2):
        """H(X_t) of each sensor channel ``(*gain_shape, n_chains, 2)``, same binning."""
        return self._acc(source).entropy() * _rebase(base)

    def conditional_entropy(self, *, source="noisy", base=2):
        """H(X_{t+1} | X_t) of each sensor channel ``(*gain_shape, n_chains, 2)``."""
        return self._acc(source).conditional_entropy() * _rebase(base)

    def visit_counts(self, cells=10, *, bins=None) -> np.ndarray:
        """Steps in each floor cell ``(*gain_shape, n_chains, cells, cells)`` (old: bins)."""
        cells = renamed_argument("cells", cells, "bins", bins, 10)
        return measures.coarsen_counts(self.visits, cells, name="cells")

    def spatial_entropy(self, cells=10, *, base=2):
        """Entropy of the visited cells on a cells x cells floor grid.

        Shape ``(*gain_shape, n_chains)``.
        """
        return measures.spatial_entropy(self.visits, cells, base=base, name="cells")

    def cells_visited(self, cells=10):
        """Number of floor cells visited at least once ``(*gain_shape, n_chains)``."""
        return measures.cells_visited(self.visits, cells, name="cells")

    def radius_of_gyration(self):
        """RMS distance of the visited positions from their mean ``(*gain_shape, n_chains)``,
        from the visit counts on the fine grid (resolution 0.3 for the paper's arena)."""
        return measures.radius_of_gyration(self.visits, self.arena.half_width,
                                           self.arena.half_height)

    def distance(self):
        """Path length of the body centre ``(*gain_shape, n_chains)``."""
        return self.path_length.copy()

    def contact_fraction(self):
        """Fraction of steps touching a wall or an obstacle ``(*gain_shape, n_chains)``."""
        return self.contact_steps / self.n_steps

    def blocked_fraction(self):
        """Fraction of steps blocked: in contact, body (nearly) still, a wheel turning
        (thresholds :data:`measures.BLOCK_SPEED` etc.) ``(*gain_shape, n_chains)``."""
        return self.blocked_steps / self.n_steps

    def deadlock_fraction(self):
        """Fraction of steps spent in a blocked spell that has lasted at least
        :data:`measures.DEADLOCK_STEPS` steps ``(*gain_shape, n_chains)``."""
        return self.deadlock_steps / self.n_steps

    def longest_blocked(self):
        """Longest blocked spell, in steps ``(*gain_shape, n_chains)``."""
        return self.longest_blocked_steps.copy()

    def max_penetration(self):
        """Largest penetration depth into a wall or obstacle ``(*gain_shape, n_chains)``."""
        return self.max_penetration_depth.copy()


def _rebase(base):
    return from_bits(1.0, base)
