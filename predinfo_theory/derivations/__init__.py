"""Sympy derivations of the paper's statements, keyed by paper id.

Each submodule holds the derivations of one part of the paper and exposes a dict
``STATEMENTS`` mapping paper ids (``"eq10"``, ``"eq10.intermediate"``, ``"A.3"``, ...)
to functions ``fn(printed) -> Derivation``.  A derivation *derives* its result with sympy
(``integrate``, ``series``, ``diff``, ``solve``) and compares it with ``printed``, the
statement as printed: a dict ``{key: sympy object or raw text}`` of transcriptions of the
paper's text, which a derivation never builds from its own expressions.  The one table of
transcriptions is :mod:`predinfo_theory.paper` (the paper as data, shipped with this
package); :func:`derive` takes the printed forms from it unless they are given.

Submodules: :mod:`.loop` (eqs 1-10), :mod:`.gaussian` (eqs 11-22, 31-32, A.1, A.2; its
sympy model in :mod:`.gaussian_model`, eqs 31-32 and A.1 derived in :mod:`.markov`, whose
``STATEMENTS`` are merged into gaussian's: so markov is not listed in ``SUBMODULES``),
:mod:`.bimodal` (eqs 23-28, A.3; building blocks in :mod:`.bimodal_model`),
:mod:`.asymptotics` (eq 33, large c), :mod:`.learning_rule` (eqs 29-30, 34-35, A.4),
:mod:`.multichannel` (the 2-D generalisation of rule 35, beyond the paper).  The exact-zero
test of every module is :func:`._exact.zero`.

May import: sympy, the standard library, :mod:`predinfo_theory.paper`, its own submodules
(loaded by name in :func:`statements`), IPython (inside :meth:`Derivation.show`, if present).
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable, Mapping

import sympy as sp

from ..paper import printed_for

__all__ = ["Derivation", "statements", "derive", "SUBMODULES"]

SUBMODULES = ("loop", "gaussian", "bimodal", "asymptotics", "learning_rule", "multichannel")


@dataclasses.dataclass(frozen=True)
class Derivation:
    """The outcome of deriving one paper statement.

    Attributes
    ----------
    id : str
        Paper id, e.g. ``"eq10.intermediate"``.
    printed : sympy expression, relation or str
        The statement as printed in the paper (transcribed, not corrected).
    derived : sympy expression or relation
        What the derivation produced.
    agrees : bool
        Whether ``printed`` and ``derived`` are equal (exactly, or to the stated order
        for an expansion).
    steps : dict
        Named intermediate results, in order, so a reader (or a notebook) can follow.
    corrected : sympy expression, optional
        For a printed form shown wrong: the correct form.
    erratum : bool
        The printed form is shown wrong *and* ``corrected`` is verified (derived).
    note : str
        How the comparison was made and what it means.
    """

    id: str
    printed: object
    derived: object
    agrees: bool
    steps: dict = dataclasses.field(default_factory=dict)
    corrected: object = None
    note: str = ""
    erratum: bool = False

    def __post_init__(self):
        if self.erratum and (self.agrees or self.corrected is None):
            raise ValueError(f"{self.id}: an erratum needs agrees=False and a corrected form")

    def latex(self) -> str:
        return sp.latex(self.derived)

    @property
    def reconstruction(self) -> bool:
        """True where the printed side is the library's reconstruction of a form lost from
        the paper's text (kind ``reconstruction`` in :mod:`predinfo_theory.paper`), not a
        transcription: the row's status is then ``extraction``, not ``verified``."""
        from ..paper import printed, uses

        try:
            keys = uses(self.id)
            # every form it compares with is restored (eq10.intermediate mixes readable and
            # restored readings of a garbled line: it is not a lost equation)
            return bool(keys) and all(printed(k).kind == "reconstruction" for k in keys)
        except (KeyError, ValueError):  # an id without an entry in the paper's table
            return False

    def show(self) -> None:
        """Display the printed form, the derived form, the verdict and the named steps
        (rendered by IPython in a notebook, printed as text elsewhere)."""
        try:
            from IPython.display import display
        except ImportError:  # plain Python: sympy's pretty printer
            def display(obj):
                print(sp.pretty(obj) if isinstance(obj, sp.Basic) else obj)

        if self.reconstruction:  # the printed form is lost from the text: say so
            print(f"[{self.id}]  agrees with the reconstruction of the lost printed form: "
                  f"{self.agrees}")
            print("reconstruction (the library's reading; the text is lost):")
        else:
            print(f"[{self.id}]  agrees with the printed form: {self.agrees}")
            print("printed:")
        display(self.printed)
        print("derived:")
        display(self.derived)
        for name, value in self.steps.items():
            print(f"  step: {name}")
            display(value)
        if self.corrected is not None:
            print("corrected form:")
            display(self.corrected)
        print("note:", self.note)


def statements() -> dict[str, Callable[[], Derivation]]:
    """All derivations of all submodules present, keyed by paper id."""
    out: dict[str, Callable[[], Derivation]] = {}
    for name in SUBMODULES:
        mod = importlib.import_module(f"{__name__}.{name}")
        for key, fn in mod.STATEMENTS.items():
            if key in out:
                raise ValueError(f"derivation id {key!r} defined twice")
            out[key] = fn
    return out


def derive(paper_id: str, printed: dict | None = None) -> Derivation:
    """Run the derivation of ``paper_id`` (e.g. ``derive("eq17")``).

    ``printed`` maps transcription keys to the printed forms to compare with; by default
    the entries of :func:`predinfo_theory.paper.printed_for` for ``paper_id`` (the
    paper's table, which depends on :mod:`predinfo_theory.symbols` only).
    """
    table = statements()
    if not isinstance(paper_id, str) or paper_id not in table:
        raise ValueError(f"paper_id must be one of {sorted(table)}, got {paper_id!r}")
    if printed is None:
        printed = printed_for(paper_id)
    elif not isinstance(printed, Mapping):
        raise TypeError(f"printed must be a mapping of transcription keys to printed forms "
                        f"(or None for the paper's), got {printed!r}")
    else:
        missing = sorted(set(printed_for(paper_id)) - set(printed))
        if missing:
            raise ValueError(f"printed must give every printed form of {paper_id!r}; "
                             f"missing {missing}, got keys {sorted(map(str, printed))}")
    return table[paper_id](printed)
