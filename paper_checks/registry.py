"""The registry of paper checks and the value objects they return.

A check is a function ``fn(ctx) -> Outcome`` registered with :func:`check` under a paper
id (``"eq10"``, ``"eq10.intermediate"``, ``"A.3.large_c"``, ``"fig3.model"``).  The
registry adds what the function does not know about itself (its id, paper reference,
kind, cost and source file) and turns the outcome into a :class:`CheckResult`.

The statuses (:data:`LEGEND` holds the same text for report.md and the README) separate
what a row finds about the paper from the health of the library: every status but
``failed`` is a finding; ``failed`` means the library contradicts itself.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import inspect
from collections.abc import Callable
from pathlib import Path

from .paths import ROOT

__all__ = ["Status", "Outcome", "CheckResult", "CheckSpec", "CheckContext", "check", "REGISTRY",
           "LEGEND", "KINDS", "COSTS", "MODES", "mode_of", "unmet", "unavailable"]


class Status(str, enum.Enum):
    VERIFIED = "verified"
    ERRATUM = "erratum"
    EXTRACTION = "extraction"
    DEFINITION = "definition"
    APPROXIMATION = "approximation"
    REPRODUCED = "reproduced"
    NOT_REPRODUCED = "not-reproduced"
    INCONCLUSIVE = "inconclusive"
    FAILED = "failed"

    def __str__(self) -> str:  # pragma: no cover - trivial
        return self.value


#: what each status means (the legend of report.md and of the README)
LEGEND: dict[Status, str] = {
    Status.VERIFIED: "derived or computed by a route independent of the printed "
                     "transcription, and equal to it",
    Status.ERRATUM: "printed form shown wrong, corrected form verified, size of the error "
                    "given",
    Status.EXTRACTION: "the text available to us is garbled or lost there: the row shows "
                       "the reconstruction and why it is the likely reading, and claims "
                       "nothing about the paper",
    Status.DEFINITION: "a modelling choice: the row checks that the code implements it",
    Status.APPROXIMATION: "measured error and range of validity of an approximation; where "
                          "the paper states a range, a separate row judges it",
    Status.REPRODUCED: "a claim of the paper (a figure, a sentence) met the stated "
                       "criterion on our measurements",
    Status.NOT_REPRODUCED: "a claim of the paper judged against measurements and "
                           "contradicted by them (a finding, not a failure)",
    Status.INCONCLUSIVE: "a claim of the paper judged with a stated criterion whose data do "
                         "not decide it (too short a run, a confound the model cannot "
                         "remove, regimes not comparable): the row gives the reason and "
                         "what would decide it",
    Status.FAILED: "the library itself is inconsistent (two routes disagree, a check "
                   "raised, an item has no check)",
}

#: "extension": beyond the paper (not counted among its items)
KINDS = ("equation", "claim", "figure", "extension")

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


@dataclasses.dataclass(frozen=True)
class Outcome:
    """What a check function returns.

    Parameters
    ----------
    status : Status
    claim : str
        The statement as printed in the paper (flattened text is fine).
    observed : str
        What was derived or measured (the corrected form, for an erratum).
    tolerance : str
        The tolerance applied, or the range of validity of an approximation.
    message : str
        One or two sentences a reader needs to judge the row.
    artefacts : tuple of str
        Paths (relative to the output directory) of figures or data files written.
    values : dict
        Key numbers (floats, lists) for results.json; optional.
    """

    status: Status
    claim: str
    observed: str
    tolerance: str = ""
    message: str = ""
    artefacts: tuple[str, ...] = ()
    values: dict = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "status", Status(self.status))
        object.__setattr__(self, "artefacts", tuple(str(a) for a in self.artefacts))


@dataclasses.dataclass(frozen=True)
class CheckSpec:
    id: str
    paper_ref: str
    kind: str
    cost: str
    fn: Callable | None
    source: str
    title: str = ""
    #: optional modules the check needs (each installed by the extra of the same name)
    requires: tuple[str, ...] = ()


def unmet(spec: CheckSpec) -> str:
    """Why ``spec`` cannot run here (``""`` if it can): the optional modules of its
    ``requires`` that do not import, and the extra that installs them."""
    import importlib

    missing = []
    for name in spec.requires:
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append(name)
    if not missing:
        return ""
    extras = ",".join(missing)
    return (f"skipped: optional dependency {', '.join(missing)} not installed "
            f'(pip install "predinfo_theory[{extras}]")')


def unavailable(specs=None) -> dict[str, str]:
    """``{id: reason}`` of the registered checks (or ``specs``) that cannot run here."""
    out = {}
    for s in (REGISTRY if specs is None else specs):
        why = unmet(s)
        if why:
            out[s.id] = why
    return out


@dataclasses.dataclass(frozen=True)
class CheckResult:
    """One row of the report: a check's spec joined with its outcome."""

    id: str
    paper_ref: str
    kind: str
    cost: str
    status: Status
    claim: str
    observed: str
    tolerance: str
    message: str
    artefacts: tuple[str, ...]
    source: str
    values: dict = dataclasses.field(default_factory=dict)
    seconds: float = 0.0

    def to_json(self) -> dict:
        d = dataclasses.asdict(self)
        d["status"] = self.status.value
        d["artefacts"] = list(self.artefacts)
        return d

    @classmethod
    def from_json(cls, d: dict) -> CheckResult:
        d = dict(d)
        d["status"] = Status(d["status"])
        d["artefacts"] = tuple(d.get("artefacts", ()))
        fields = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in d.items() if k in fields})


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

    def rng(self, check_id: str):
        """A Generator seeded from the root seed and the check id (stable across runs)."""
        import zlib

        import numpy as np

        return np.random.default_rng([self.seed, zlib.crc32(check_id.encode())])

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


@dataclasses.dataclass
class Registry:
    specs: dict[str, CheckSpec] = dataclasses.field(default_factory=dict)

    def add(self, spec: CheckSpec) -> None:
        if spec.id in self.specs:
            raise ValueError(f"check id {spec.id!r} registered twice ({spec.source})")
        self.specs[spec.id] = spec

    def __iter__(self):
        return iter(self.specs.values())

    def __len__(self):
        return len(self.specs)


REGISTRY = Registry()


def check(check_id: str, *, paper_ref: str, kind: str = "equation", cost: str = "quick",
          title: str = "", source: str | Path | None = None, requires: tuple[str, ...] = ()):
    """Register ``fn(ctx) -> Outcome`` as the check ``check_id``.

    Parameters
    ----------
    check_id : str
        Paper id, e.g. ``"eq10"`` or a sub-check ``"eq10.intermediate"``.  The part before
        the first dot that names an item of :data:`paper_checks.items.ITEMS` decides which
        paper item the check covers.
    paper_ref : str
        Where in the paper, e.g. ``"Eq. (10), Sec. 2.3"``.
    kind : {"equation", "claim", "figure", "extension"}
        ``extension``: a row beyond the paper (counted apart from the paper's items).
    cost : {"quick", "paper"}
        ``quick`` checks run in both modes; ``paper`` ones only at paper size (not with
        ``--quick``).  The old names ``fast`` and ``full`` are accepted.
    source : str or Path, optional
        The file the report names for the check (default: the file defining ``fn``); a
        module that registers rows of a table through a shared builder passes its own
        ``__file__``.
    requires : tuple of str
        Optional modules the check needs (``("mujoco",)``), each installed by the extra of
        the same name.  Where one does not import, the runner does not run the check and
        lists it as skipped with the reason; the baseline comparison leaves it out.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    cost = mode_of(cost, what="cost")

    def decorate(fn):
        where = Path(source or inspect.getsourcefile(fn)).resolve()
        try:
            rel = str(where.relative_to(ROOT))
        except ValueError:  # pragma: no cover - checks outside the tree (tests)
            rel = str(where)
        REGISTRY.add(CheckSpec(check_id, paper_ref, kind, cost, fn, rel, title,
                               tuple(requires)))
        return fn

    return decorate
