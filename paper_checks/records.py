"""Measurement records: the numbers a report row is judged by, and the one formatter that
turns them into the row's ``observed``, ``tolerance`` and ``values`` (issue 20 sec. 2).

A :class:`Record` is one measured number with the criterion it is judged by (name, value,
unit, criterion, limit, and the reason for the limit).  A check computes records where it
computes the numbers, so the limit in the code and the limit in the report are one object
(no ``5 * sd`` in the code beside "5 sampling sd" in a string).  :func:`measured` renders a
list of records into an :class:`~paper_checks.registry.Outcome`: every judged record must
hold for the row's status to be ``met``; the observed text lists each record, one per
criterion, and marks the ones that fail, so an ANDed criterion is a listed table rather
than one boolean.

    >>> from paper_checks.records import Record
    >>> r = Record("var/theory - 1", 0.0012, "abs<", 0.004, basis="5 sampling sd")
    >>> r.holds, r.render()
    (True, 'var/theory - 1 = 0.0012 (|.| < 0.004)')

May import: the standard library, numpy, :mod:`paper_checks.registry`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable

import numpy as np

from .registry import Outcome, Status

__all__ = ["CRITERIA", "Record", "failing", "measured", "observed_text", "tolerance_text",
           "values_of"]

#: the criteria a record can be judged by: text in the report, and the test
CRITERIA = {
    "abs<": ("|.| <", lambda v, lim: abs(v) < lim),
    "abs<=": ("|.| <=", lambda v, lim: abs(v) <= lim),
    "abs>": ("|.| >", lambda v, lim: abs(v) > lim),
    "==": ("==", lambda v, lim: v == lim),
    "<": ("<", lambda v, lim: v < lim),
    "<=": ("<=", lambda v, lim: v <= lim),
    ">": (">", lambda v, lim: v > lim),
    ">=": (">=", lambda v, lim: v >= lim),
    "in": ("in", lambda v, lim: lim[0] <= v <= lim[1]),
    "true": ("true", lambda v, lim: bool(v)),
}


@dataclasses.dataclass(frozen=True)
class Record:
    """One measured number and the criterion it is judged by.

    Parameters
    ----------
    name : str
        What was measured, as the report shows it (``"var/theory - 1"``).
    value : float, int, bool or None
        The measured value (``None``: not found, e.g. no crossing on a grid; a judged
        ``None`` or NaN never holds).
    criterion : {"abs<", "abs<=", "abs>", "<", "<=", ">", ">=", "==", "in", "true"} or None
        How it is judged against ``limit`` (``"in"``: ``limit = (lo, hi)``, inclusive;
        ``"true"``: the value itself, no limit); ``None``: reported, not judged.
    limit : float or (float, float), optional
        The bound (not for ``"true"`` or ``None``).
    unit : str
        Appended to the value and the limit (``" bit"``, ``" sigma"``).
    basis : str
        Why this limit (``"5 sampling sd (Bartlett)"``): goes into the row's tolerance.
    key : str, optional
        The key in the row's ``values`` (default: ``name``).
    fmt : str
        Format of the value and the limit (default ``".4g"``; a ``+`` sign flag is
        dropped for the limit).
    limit_fmt : str, optional
        Format of the limit where it differs from the value's.
    group : str
        Records of one group are listed together (``"c=0.3: a = ..., b = ..."``): the
        set-up they share, said once.
    """

    name: str
    value: float | int | bool
    criterion: str | None = None
    limit: float | tuple[float, float] | None = None
    unit: str = ""
    basis: str = ""
    key: str | None = None
    fmt: str = ".4g"
    group: str = ""
    limit_fmt: str | None = None

    def __post_init__(self):
        if self.criterion is not None and self.criterion not in CRITERIA:
            raise ValueError(f"criterion must be one of {sorted(CRITERIA)} or None, "
                             f"got {self.criterion!r}")
        needs_limit = self.criterion not in (None, "true")
        if needs_limit and self.limit is None:
            raise ValueError(f"record {self.name!r}: criterion {self.criterion!r} needs a limit")
        if not needs_limit and self.limit is not None:
            raise ValueError(f"record {self.name!r}: criterion {self.criterion!r} takes no "
                             f"limit, got {self.limit!r}")
        if self.criterion == "in" and (not isinstance(self.limit, tuple)
                                       or len(self.limit) != 2):
            raise ValueError(f"record {self.name!r}: criterion 'in' needs limit=(lo, hi), "
                             f"got {self.limit!r}")

    @property
    def judged(self) -> bool:
        return self.criterion is not None

    @property
    def holds(self) -> bool | None:
        """Whether the criterion holds (``None`` for a record that is only reported; a NaN
        value never holds)."""
        if self.criterion is None:
            return None
        v = self.value
        if v is None or (isinstance(v, float) and math.isnan(v)):
            return False
        return bool(CRITERIA[self.criterion][1](v, self.limit))

    def _num(self, v, *, limit: bool = False, unit: bool = True) -> str:
        if v is None:
            return "none"
        if isinstance(v, np.bool_):
            v = bool(v)
        if isinstance(v, bool | str):
            return str(v)
        fmt = (self.limit_fmt or self.fmt.replace("+", "")) if limit else self.fmt
        return f"{v:{fmt}}{self.unit if unit else ''}"

    def bound_text(self) -> str:
        """The criterion as text, e.g. ``"|.| < 0.004"`` (``""`` if not judged)."""
        if self.criterion is None:
            return ""
        word = CRITERIA[self.criterion][0]
        if self.criterion == "true":
            return "must hold"
        if self.criterion == "in":
            lo, hi = self.limit
            return (f"in [{self._num(lo, limit=True, unit=False)}, "
                    f"{self._num(hi, limit=True)}]")
        return f"{word} {self._num(self.limit, limit=True)}"

    def render(self) -> str:
        """``name = value (criterion limit)``, ``NOT MET`` appended where it does not hold
        (the basis of the limit is said once, in the row's tolerance)."""
        bound = self.bound_text()
        text = f"{self.name} = {self._num(self.value)}"
        if bound:
            text += f" ({bound})"
        if self.holds is False:
            text += " NOT MET"
        return text


def failing(records: Iterable[Record]) -> list[Record]:
    """The judged records whose criterion does not hold."""
    return [r for r in records if r.holds is False]


def observed_text(records: Iterable[Record]) -> str:
    """Every record rendered, in order; consecutive records of one group after the group's
    name once (``"c=0.3: a = 1 (< 2), b = 3; c=0.6: ..."``)."""
    parts: list[tuple[str, list[str]]] = []
    for r in records:
        if parts and r.group and parts[-1][0] == r.group:
            parts[-1][1].append(r.render())
        else:
            parts.append((r.group, [r.render()]))
    return "; ".join(f"{g}: {', '.join(t)}" if g else ", ".join(t) for g, t in parts)


def tolerance_text(records: Iterable[Record]) -> str:
    """The distinct criteria of the judged records: each basis once (with the criterion
    where the records of that basis share it), then the criteria without a basis."""
    seen: dict[str, set] = {}
    for r in records:
        if not r.judged:
            continue
        label = r.basis or f"{r.name} {r.bound_text()}"
        seen.setdefault(label, set()).add(r.bound_text() if r.basis else "")
    parts = []
    for label, bounds in seen.items():
        parts.append(f"{label} ({bounds.pop()})" if len(bounds) == 1 and "" not in bounds
                     else label)
    return "; ".join(parts)


def values_of(records: Iterable[Record]) -> dict:
    """``{key: value}`` of the records (the row's machine-readable values)."""
    out = {}
    for r in records:
        k = r.key or r.name
        if k in out:
            raise ValueError(f"two records have the key {k!r}: give them distinct keys")
        v = r.value
        if isinstance(v, np.bool_):
            v = bool(v)
        out[k] = v if v is None or isinstance(v, bool | int | str) else float(v)
    return out


def measured(records: Iterable[Record], *, claim: str, met: Status = Status.VERIFIED,
             unmet: Status = Status.FAILED, consistency: Iterable[Record] = (),
             decided: bool = True, message: str = "", preface: str = "",
             tolerance: str | None = None, values: dict | None = None,
             artefacts: tuple[str, ...] = ()) -> Outcome:
    """The row built from ``records``.

    Status: ``failed`` if a ``consistency`` record fails (the library's own routes to the
    measured numbers disagree); else ``inconclusive`` if not ``decided`` (the row's
    message says why and what would decide it); else ``met`` if every judged record
    holds, else ``unmet``.  ``observed``: ``preface`` (the measurement's set-up), every
    record, then the consistency records; ``tolerance``: their criteria (or
    ``tolerance``); ``values``: their values (updated by ``values``).
    """
    records, consistency = list(records), list(consistency)
    if not any(r.judged for r in records + consistency):
        raise ValueError("a row needs at least one judged record")
    if failing(consistency):
        status = Status.FAILED
    elif not decided:
        status = Status.INCONCLUSIVE
    else:
        status = met if not failing(records) else unmet
    observed = observed_text(records)
    if consistency:
        observed += f"; library routes: {observed_text(consistency)}"
    if preface:
        observed = f"{preface}: {observed}"
    vals = values_of(records + consistency)
    vals.update(values or {})
    return Outcome(status, claim=claim, observed=observed,
                   tolerance=(tolerance_text(records + consistency) if tolerance is None
                              else tolerance),
                   message=message, artefacts=artefacts, values=vals)
