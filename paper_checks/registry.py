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

from .context import COSTS, MODES, CheckContext, mode_of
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


def check(check_id: str, *, paper_ref: str | None = None, kind: str = "equation",
          cost: str = "quick",
          title: str = "", source: str | Path | None = None, requires: tuple[str, ...] = ()):
    """Register ``fn(ctx) -> Outcome`` as the check ``check_id``.

    Parameters
    ----------
    check_id : str
        Paper id, e.g. ``"eq10"`` or a sub-check ``"eq10.intermediate"``.  The part before
        the first dot that names an item of :data:`paper_checks.items.ITEMS` decides which
        paper item the check covers.
    paper_ref : str, optional
        Where in the paper, e.g. ``"Eq. (10), Sec. 2.3"``; by default the reference of the
        paper item the check covers (:data:`paper_checks.items.ITEMS`), so a row names its
        place only where it is narrower or wider than its item's.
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
    if paper_ref is None:
        from .items import ITEMS, item_of

        item = item_of(check_id)
        if item is None:
            raise ValueError(f"check {check_id!r} covers no paper item: give paper_ref")
        paper_ref = ITEMS[item].paper_ref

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
