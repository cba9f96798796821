"""Shared by the symbolic check modules: the status of a Derivation and its report row."""

from __future__ import annotations

from paper_checks import Outcome, Status

EXACT = "exact (sympy simplify)"


def status_of(d, extra_ok: bool = True) -> Status:
    """``verified`` if the derivation agrees with the printed form (and ``extra_ok``);
    ``erratum`` if it does not but a corrected form is verified; else ``failed``."""
    if d.agrees and extra_ok:
        return Status.VERIFIED
    if (not d.agrees and d.corrected is not None and d.steps.get("corrected verified")
            and extra_ok):
        return Status.ERRATUM
    return Status.FAILED


def derivation_row(d, claim, *, extra_ok=True, observed=None, tolerance=EXACT, message="",
                   values=None) -> Outcome:
    """The report row of one Derivation ``d``: its status, the printed claim, what was
    derived (``observed`` overrides the sympy form), and the derivation's note."""
    return Outcome(status_of(d, extra_ok), claim=claim,
                   observed=observed if observed is not None else str(d.derived),
                   tolerance=tolerance, message=(f"{message or ''} {d.note}").strip(),
                   values=values or {})
