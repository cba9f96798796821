"""What a check may use while it runs (:class:`CheckContext`) and the run sizes
(:data:`MODES`): the report directory, the mode, the root seed and the one seeding path
of the checks (named streams), the sweeps' executor and store, the cache.

Split from :mod:`paper_checks.registry` (which re-exports every name here) along the seam
between the registry of checks and the context they run in.
May import: the standard library, numpy, :mod:`predinfo_theory` (the kernels' warm-up),
:mod:`paper_checks.cache`.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from pathlib import Path

__all__ = ["CheckContext", "COSTS", "MODES", "mode_of"]


#: the run sizes of ``predinfo check``: ``paper`` (the default: the paper's 600 000-step
#: runs, every gain and robot) and ``quick`` (``--quick``: reduced sizes, for tests and the
#: planted faults)
MODES = ("paper", "quick")

#: a check's cost: ``quick`` checks run in both modes, ``paper`` checks only at paper size
COSTS = ("quick", "paper")

#: the names before issue 18 (``fast`` / ``full``), still accepted
_OLD_NAMES = {"fast": "quick", "full": "paper"}


def mode_of(name: str, *, what: str = "mode") -> str:
    """``name`` as one of :data:`MODES` (the old spellings ``fast``/``full`` accepted).

    Raises
    ------
    ValueError
        If ``name`` is neither a mode nor an old spelling of one, naming ``what``.
    """
    if isinstance(name, str) and name in _OLD_NAMES:
        return _OLD_NAMES[name]
    if isinstance(name, str) and name in MODES:
        return name
    raise ValueError(f"{what} must be one of {MODES} (or the old names fast, full), "
                     f"got {name!r}")


@functools.cache
def _warm_kernels() -> None:
    """Run the arena and the map kernels once on a tiny problem (compiles them into
    numba's on-disk cache, once per process)."""
    from predinfo_theory import arena, learn_map, map_statistics

    arena.run(1.0, 0.06, 4, n_chains=1, rng=0, progress=False)
    map_statistics([1.0], 0.06, 8, n_chains=1, rng=0, progress=False)
    learn_map(1.0, 0.06, 8, eps=1e-3, rng=0)



@dataclasses.dataclass
class CheckContext:
    """What a check may use while it runs.

    Attributes
    ----------
    out_dir : Path
        The report directory; figures go to ``out_dir / "figures"``.
    mode : {"paper", "quick"}
        ``"paper"`` (the default of ``predinfo check``): the paper's sizes;
        ``"quick"`` (``--quick``): reduced sizes.  :attr:`paper_size` says which;
        :attr:`full` is its old, read-only name.
    seed : int
        The root seed; checks derive their own ``rng`` from it and their id.
    progress : bool
        Whether long checks may show a progress bar.
    use_cache : bool
        Whether rows, arrays and sweep tasks may be reused from ``cache_dir``.
    executor : None or object
        Where the checks' sweeps run (:func:`predinfo_theory.sweeps.sweep`'s ``executor``:
        ``"serial"``, ``"local"``, a number of processes, an Executor); ``None``: the
        mode's default (see :meth:`sweep_executor`).
    """

    out_dir: Path
    mode: str = "paper"
    seed: int = 20080329
    progress: bool = True
    use_cache: bool = True
    executor: object = None
    #: the arrays :meth:`cached` computed in this run, by cache path: rows sharing a
    #: measurement (the Fig. 3 sweep feeds eleven) compute it once per run even with
    #: ``use_cache=False`` (``--no-cache`` ignores earlier runs, not this one)
    run_arrays: dict = dataclasses.field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        self.mode = mode_of(self.mode)

    @property
    def paper_size(self) -> bool:
        """True at paper size (``mode == "paper"``)."""
        return self.mode == "paper"

    @property
    def full(self) -> bool:
        """Old name of :attr:`paper_size` (read-only): True at paper size."""
        return self.paper_size

    def sweep_executor(self):
        """The ``executor`` for a check's :func:`~predinfo_theory.sweeps.sweep`: the one
        given (``--executor``), else a local process pool at paper size and in-process
        with ``--quick``.  Task ``k`` draws the same stream on every executor, so the
        numbers do not depend on it.  Before a pool is used, the compiled kernels are
        compiled once in this process (:func:`_warm_kernels`), so the workers load them from
        numba's disk cache instead of each compiling them again."""
        chosen = self.executor if self.executor is not None else (
            None if self.paper_size else "serial")
        if chosen != "serial":
            _warm_kernels()
        return chosen

    def sweep_store(self, module: str):
        """The resumable sweep store of the sweeps run by ``module`` (its ``__name__``):
        ``cache/sweeps/<hash of the modules it imports>/``, or None without the cache."""
        if not self.use_cache:
            return None
        from .cache import module_hash

        return self.cache_dir / "sweeps" / module_hash(module)

    @property
    def figures_dir(self) -> Path:
        p = self.out_dir / "figures"
        p.mkdir(parents=True, exist_ok=True)
        return p

    @property
    def cache_dir(self) -> Path:
        p = self.out_dir / "cache"
        p.mkdir(parents=True, exist_ok=True)
        return p

    # The one seeding path of the checks: every random number a check uses comes from a
    # named stream, the Generator ``rng(name)`` on ``[seed, crc32(name)]``; ``stream_seed``
    # and ``seeds`` are that stream's first draws, for the places that need an int (a
    # sweep's ``rng`` and a cache key) or several independent children.  A second stream of
    # one computation is a second name (``"fig3.experiment.model"``), never ``seed + 1``.

    def rng(self, name: str):
        """The Generator of the named stream ``name``: seeded from the root seed and
        ``crc32(name)`` (stable across runs and machines)."""
        import zlib

        import numpy as np

        return np.random.default_rng([self.seed, zlib.crc32(name.encode())])

    def stream_seed(self, name: str) -> int:
        """The int seed of the named stream ``name`` (its first 63-bit draw): what a sweep's
        ``rng``, a library call and a cache key take where the stream must be named by a
        number."""
        return int(self.rng(name).integers(2**63))

    def seeds(self, name: str, n: int) -> list:
        """``n`` independent child SeedSequences of the named stream ``name`` (one per
        route, run or permutation test)."""
        import numpy as np

        return np.random.SeedSequence(self.rng(name).integers(2**63, size=4)).spawn(n)

    def figure_path(self, name: str) -> tuple[Path, str]:
        """Absolute path for a figure file and the relative path to put in ``artefacts``."""
        return self.figures_dir / name, f"figures/{name}"

    def cached(self, key: str, compute: Callable[[], dict], *, expect=None, **params):
        """Compute a dict of numpy arrays once per (key, params, seed, code) and cache it.

        The cache file lives in ``cache_dir`` and is written atomically, so an interrupted
        run never leaves a half-written entry.  A change to the calling module or to any
        module it imports (transitively, within predinfo_theory and paper_checks)
        invalidates it.  ``expect`` (``{name: shape}``, ``None`` for a free axis) is
        checked on every hit: an entry that does not match is healed (recomputed).
        """
        from . import cache

        return cache.cached(self, key, compute, expect=expect, **params)
