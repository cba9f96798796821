"""Shared by the symbolic check modules: a Derivation against the transcriptions, as a row.

The printed side of every comparison comes from the paper's table,
:mod:`predinfo_theory.paper`; the status follows the evidence:

* ``erratum`` -- the derivation shows the printed form wrong and derives the corrected one;
* ``extraction`` -- a transcription used is a *reconstruction* (lost or garbled text): the
  row shows the reading and why it is the likely one, and claims nothing about the paper;
* ``definition`` -- the statement is a modelling choice and the row checked the code;
* ``verified`` -- derived independently of the transcription and equal to it;
* ``failed`` -- anything else (the derivation disagrees, or a numeric route does).

``observed`` is always computed from the derivation and the transcriptions.  A row that is
a derivation and nothing else is a :class:`DerivationCheck` of a module's table, registered
by :func:`register`.  A derivation is run by the one
:func:`predinfo_theory.derivations.derive`.

May import: :mod:`paper_checks` (the registry's names and :mod:`paper_checks.records`),
:mod:`predinfo_theory.paper`, :mod:`predinfo_theory.derivations`.
"""

from __future__ import annotations

import dataclasses

from paper_checks import Outcome, Status, check
from paper_checks.records import (
    Record,
    failing,
    measured,
    observed_text,
    tolerance_text,
    values_of,
)
from predinfo_theory import paper
from predinfo_theory.derivations import derive

EXACT = "exact (sympy)"


def is_reconstruction(pid) -> bool:
    """Whether the printed side of ``pid`` rests on a reconstructed (lost/garbled) text."""
    return paper.is_reconstruction(pid)


def status_of(d, extra_ok: bool = True, *, definition: bool = False) -> Status:
    """The row status of Derivation ``d`` (see the module notes)."""
    if not extra_ok:
        return Status.FAILED
    if d.erratum:
        return Status.ERRATUM
    if not d.agrees:
        return Status.FAILED
    if is_reconstruction(d.id):
        return Status.EXTRACTION
    return Status.DEFINITION if definition else Status.VERIFIED


def _short(obj, n=160) -> str:
    s = " ".join(str(obj).split())
    return s if len(s) <= n else s[: n - 3] + "..."


def printed_text(pid) -> str:
    """The transcriptions of ``pid``: reading (or first raw line) with its line number."""
    parts = []
    for k in paper.uses(pid):
        t = paper.printed(k)
        shown = paper.parse(k) if t.reading is not None else t.raw.split("\n")[0]
        tag = "reconstruction" if t.kind == "reconstruction" else "printed"
        parts.append(f"{k} ({tag}, line {t.line}): {_short(shown, 120)}")
    return "; ".join(parts)


def observed_of(d, extra: str = "") -> str:
    """What the derivation found, against which transcription, and whether they agree."""
    verdict = ("printed form shown wrong, corrected form derived" if d.erratum else
               f"agrees with the transcription: {d.agrees}")
    out = f"derived {_short(d.derived)}; {verdict} [{printed_text(d.id)}]"
    if d.erratum:
        out += f"; corrected: {_short(d.corrected)}"
    if is_reconstruction(d.id):
        notes = [paper.printed(k).note for k in paper.uses(d.id) if paper.printed(k).note
                 and paper.printed(k).kind == "reconstruction"]
        out += "; why this reading: " + " ".join(notes) if notes else ""
    return f"{extra}; {out}" if extra else out  # the measured evidence first


def row(pid, claim, **kw) -> Outcome:
    """:func:`derivation_row` of the derivation ``pid`` run against its transcriptions."""
    return derivation_row(derive(pid), claim, **kw)


def derivation_row(d, claim, *, extra_ok=True, extra="", tolerance=EXACT, message="",
                   values=None, definition=False, records=()) -> Outcome:
    """The report row of one Derivation ``d``: status, the printed claim, the computed
    observation (``extra`` appends measured evidence) and the derivation's note.

    ``records`` (:class:`paper_checks.records.Record`) are the measured evidence as
    records: they must all hold (with ``extra_ok``), they are listed after ``extra``, their
    criteria follow ``tolerance`` and their values go into ``values``."""
    records = list(records)
    if records:
        extra_ok = extra_ok and not failing(records)
        extra = "; ".join(t for t in (extra, observed_text(records)) if t)
        tolerance = "; ".join(t for t in (tolerance, tolerance_text(records)) if t)
        values = {**values_of(records), **(values or {})}
    status = status_of(d, extra_ok, definition=definition)
    vals = dict(values or {})
    vals.setdefault("agrees", bool(d.agrees))
    vals.setdefault("erratum", bool(d.erratum))
    if not extra_ok:
        message = f"{message} A numeric or code route disagrees (see observed).".strip()
    return Outcome(status, claim=claim, observed=observed_of(d, extra),
                   tolerance=tolerance, message=(f"{message or ''} {d.note}").strip(),
                   values=vals)


def agrees(d):
    """Derivation ``d``'s agreement with its transcription, as a record that must hold."""
    return Record("derivation agrees with the transcription", bool(d.agrees), "true",
                  key="agrees")


def measured_row(d, records, status: Status, *, claim: str, message: str | None = None,
                 **kw) -> Outcome:
    """The report row of Derivation ``d`` whose evidence is measured (the error of an
    approximation, a claim checked on grids), built from ``records``
    (:func:`paper_checks.records.measured`): ``status`` if every record holds and the
    derivation agrees with its transcription (:func:`agrees`, listed last), else
    ``failed``; the message is the derivation's note unless ``message`` is given; ``kw``
    (``preface``, ``tolerance``, ``values``) go to ``measured``."""
    return measured([*records, agrees(d)], claim=claim, met=status, unmet=Status.FAILED,
                    message=d.note if message is None else message, **kw)


@dataclasses.dataclass(frozen=True)
class DerivationCheck:
    """A check that is one derivation against its transcriptions and nothing else.

    Called with a context it returns :func:`derivation_row` of ``derive(id)`` and ``claim``
    (``tolerance`` and ``message`` passed on; ``None`` tolerance: the module's default).
    """

    id: str
    paper_ref: str
    claim: str
    kind: str = "equation"
    message: str = ""
    tolerance: str | None = None

    def __call__(self, ctx) -> Outcome:
        return row(self.id, self.claim, tolerance=self.tolerance or EXACT, message=self.message)


def register(rows, *, source, tolerance: str = EXACT) -> None:
    """Register every :class:`DerivationCheck` of ``rows`` as a check of the file ``source``
    (the module holding the table), with ``tolerance`` where a row names none."""
    for row in rows:
        if row.tolerance is None:
            row = dataclasses.replace(row, tolerance=tolerance)
        check(row.id, paper_ref=row.paper_ref, kind=row.kind, source=source)(row)
