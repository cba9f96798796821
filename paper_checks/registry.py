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
import inspect
from collections.abc import Callable
from pathlib import Path

from .paths import ROOT

__all__ = ["Status", "Outcome", "CheckResult", "CheckSpec", "CheckContext", "check", "REGISTRY",
           "LEGEND", "KINDS", "COSTS"]


class Status(str, enum.Enum):
    VERIFIED = "verified"
    ERRATUM = "erratum"
    EXTRACTION = "extraction"
    DEFINITION = "definition"
    APPROXIMATION = "approximation"
    REPRODUCED = "reproduced"
    NOT_REPRODUCED = "not-reproduced"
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
    Status.FAILED: "the library itself is inconsistent (two routes disagree, a check "
                   "raised, an item has no check)",
}

#: "extension": beyond the paper (not counted among its items)
KINDS = ("equation", "claim", "figure", "extension")
COSTS = ("fast", "full")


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
    full : bool
        True for ``--full`` (paper-sized runs); checks with ``cost="fast"`` may still
        use it to pick larger sizes.
    seed : int
        The root seed; checks derive their own ``rng`` from it and their id.
    progress : bool
        Whether long checks may show a progress bar.
    """

    out_dir: Path
    full: bool = False
    seed: int = 20080329
    progress: bool = True
    use_cache: bool = True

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

    def cached(self, key: str, compute: Callable[[], dict], **params):
        """Compute a dict of numpy arrays once per (key, params, seed, source hash) and cache it.

        The cache file lives in ``cache_dir`` and is written atomically, so an interrupted
        run never leaves a half-written entry.  Any change to the package's or the checks'
        source invalidates it.
        """
        from . import cache

        return cache.cached(self, key, compute, **params)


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


def check(check_id: str, *, paper_ref: str, kind: str = "equation", cost: str = "fast",
          title: str = "", source: str | Path | None = None):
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
    cost : {"fast", "full"}
        ``fast`` checks run by default; ``full`` only with ``--full``.
    source : str or Path, optional
        The file the report names for the check (default: the file defining ``fn``); a
        module that registers rows of a table through a shared builder passes its own
        ``__file__``.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    if cost not in COSTS:
        raise ValueError(f"cost must be one of {COSTS}, got {cost!r}")

    def decorate(fn):
        where = Path(source or inspect.getsourcefile(fn)).resolve()
        try:
            rel = str(where.relative_to(ROOT))
        except ValueError:  # pragma: no cover - checks outside the tree (tests)
            rel = str(where)
        REGISTRY.add(CheckSpec(check_id, paper_ref, kind, cost, fn, rel, title))
        return fn

    return decorate
