"""Showing the paper's derivations in the teaching notebooks, in one call per statement.

A notebook cell that presents a derivation derives it and displays it:
:func:`show_derivation` does both and hands the :class:`~predinfo_theory.derivations.Derivation`
back, so the notebook keeps it for the checks of its last cell.  The display is
:meth:`Derivation.show <predinfo_theory.derivations.Derivation.show>` (IPython rendering in a
notebook, sympy's pretty printer elsewhere).

May import: :mod:`predinfo_theory.derivations`.
"""

from __future__ import annotations

from .derivations import Derivation, derive

__all__ = ["show_derivation"]


def show_derivation(paper_id: str) -> Derivation:
    """Derive the statement ``paper_id``, display it and return the derivation.

    Parameters
    ----------
    paper_id : str
        Paper id of the statement, e.g. ``"eq17"`` or ``"A.2.joint_entropy"`` (the keys of
        :func:`predinfo_theory.derivations.statements`).

    Returns
    -------
    Derivation
        ``derive(paper_id)``, after its printed form, derived form, verdict and steps have
        been displayed (:meth:`Derivation.show
        <predinfo_theory.derivations.Derivation.show>`).

    Raises
    ------
    ValueError
        If ``paper_id`` is not the id of a derivation (raised by
        :func:`~predinfo_theory.derivations.derive`, before anything is displayed).
    """
    d = derive(paper_id)
    d.show()
    return d
