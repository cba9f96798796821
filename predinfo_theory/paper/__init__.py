"""The paper as data: its printed forms and its printed numbers, read from one file.

Ay et al. (2008), *Predictive information and explorative behavior of autonomous robots*,
is transcribed once, in ``ay2008.json`` beside this module (shipped as package data).
Every formula a derivation or a check compares with "the paper", and every number a check
takes from it (the noise strength, the run length, the bins, the gain of the MI maximum,
...), comes from this table, never from the code that uses it.

Printed forms (:func:`printed`, :func:`printed_table`) hold the line of the paper's
extracted text where the quote starts, the raw text exactly as extracted (consecutive
lines joined by ``\\n``), our reading of it as a sympy string (parsed by :func:`parse`
with the symbols of :mod:`predinfo_theory.symbols`) and its kind:

``printed``
    the formula is printed there; the reading restores the flattened layout (``c2`` is
    c^2, ``xt+1`` is x_{t+1}, fraction bars are lost) and nothing else.
``reconstruction``
    the equation is lost or garbled in the extracted text (eqs 11-14, 17-24, 31-32, the
    start of App. A.2 and the intermediate step of eq. 10): the raw text is the
    *evidence* for the reading, and ``note`` says why the reading is the likely one.
``prose``
    a printed sentence (a claim in words); the reading, if any, is its formula.

Printed numbers (:func:`number`, :func:`value`) hold the value, its unit, the line and
the exact quote there, and the section.  A number of kind ``source`` is not printed but
read from the public source of the simulation the paper used; its note says where.
The line audit (each quote at its line) lives in :mod:`paper_checks.transcriptions`,
which needs the paper's text; this module does not.

Why JSON: the package supports Python 3.10, whose standard library reads JSON but not
TOML (:mod:`tomllib` is 3.11+), and a data file must not add a dependency.

May import: sympy, the standard library (json, importlib.resources, dataclasses),
:mod:`predinfo_theory.symbols`.
"""

from __future__ import annotations

import dataclasses
import json
from functools import cache
from importlib import resources
from types import MappingProxyType

__all__ = ["Printed", "Number", "KINDS", "NUMBER_KINDS", "printed", "printed_table",
           "parse", "uses", "uses_table", "printed_for", "is_reconstruction", "number", "value",
           "numbers", "DATA_FILE"]

#: the file of the table, inside this package
DATA_FILE = "ay2008.json"
#: the kinds of a printed form (see the module notes)
KINDS = ("printed", "reconstruction", "prose")
#: the kinds of a number: printed in the text, or read from the simulation's source
NUMBER_KINDS = ("printed", "source")


@dataclasses.dataclass(frozen=True)
class Printed:
    """One quoted passage of the paper and our reading of it (see the module notes).

    Attributes
    ----------
    key : str
        Paper id of the passage, e.g. ``"eq10"`` or ``"A.3.line3"``.
    line : int
        Line of the paper's extracted text where ``raw`` starts (1-based).
    raw : str
        The quoted text exactly as extracted, lines joined by ``"\\n"``.
    reading : str or None
        Our reading of it as a sympy string (``None``: a passage without a formula).
    kind : {"printed", "reconstruction", "prose"}
    note : str
        What the reading restores, or why a reconstruction is the likely reading.
    """

    key: str
    line: int
    raw: str
    reading: str | None
    kind: str = "printed"
    note: str = ""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")

    @property
    def lines(self) -> tuple[int, int]:
        """First and last line of the quoted text in the paper's text."""
        return self.line, self.line + self.raw.count("\n")

    def expr(self):
        """The parsed reading (a sympy object), or the raw text if there is no reading."""
        return parse(self.key) if self.reading is not None else self.raw


@dataclasses.dataclass(frozen=True)
class Number:
    """One number of the paper, with where it is printed.

    Attributes
    ----------
    key : str
        Name of the number, e.g. ``"sigma"``, ``"n_steps"``, ``"fig4_gains"``.
    value : float, int or tuple
        The value as printed (a tuple for a printed list or interval).
    unit : str
        ``"steps"``, ``"bins"``, ``"cells"``, or ``""`` for a pure number.
    line : int or None
        Line of the paper's text where ``quote`` starts (``None`` for kind ``source``).
    quote : str or None
        The exact text there that prints the value (lines joined by ``"\\n"``).
    section : str
        Section or caption, e.g. ``"Sec. 4.3"`` or ``"Fig. 3 caption"``.
    what : str
        What the number is.
    kind : {"printed", "source"}
    note : str
    """

    key: str
    value: float | int | tuple
    line: int | None
    quote: str | None
    section: str
    what: str
    unit: str = ""
    kind: str = "printed"
    note: str = ""

    def __post_init__(self):
        if self.kind not in NUMBER_KINDS:
            raise ValueError(f"kind must be one of {NUMBER_KINDS}, got {self.kind!r}")
        if (self.kind == "printed") != (self.line is not None and self.quote is not None):
            raise ValueError(f"number {self.key!r}: a printed number needs a line and a "
                             f"quote, a source number has neither")

    @property
    def ref(self) -> str:
        """Where the number is printed, e.g. ``"Sec. 4.3, line 548"``."""
        return self.section if self.line is None else f"{self.section}, line {self.line}"


@cache
def _data() -> dict:
    text = resources.files(__name__).joinpath(DATA_FILE).read_text(encoding="utf-8")
    return json.loads(text)


@cache
def printed_table() -> MappingProxyType:
    """Every printed form, ``{key: Printed}``, in the order of the paper."""
    return MappingProxyType({d["key"]: Printed(**d) for d in _data()["printed"]})


@cache
def numbers() -> MappingProxyType:
    """Every printed number, ``{key: Number}``."""
    out = {}
    for d in _data()["numbers"]:
        d = dict(d)
        if isinstance(d["value"], list):
            d["value"] = tuple(d["value"])
        out[d["key"]] = Number(**d)
    return MappingProxyType(out)


def _lookup(table, key, what):
    if not isinstance(key, str) or key not in table:
        raise ValueError(f"key must be one of the paper's {what}, got {key!r}")
    return table[key]


def printed(key: str) -> Printed:
    """The printed form ``key`` (e.g. ``printed("eq10").line == 255``).

    Raises
    ------
    ValueError
        ``key`` is not a key of the table.
    """
    return _lookup(printed_table(), key, "printed forms")


def number(key: str) -> Number:
    """The printed number ``key`` with its line and quote (e.g. ``number("sigma")``).

    Raises
    ------
    ValueError
        ``key`` is not a number of the table.
    """
    return _lookup(numbers(), key, "numbers")


def value(key: str):
    """The value of the printed number ``key``: ``value("sigma") == 0.06``."""
    return number(key).value


@cache
def _locals() -> dict:
    from predinfo_theory import symbols as S

    return {
        "c": S.c, "sigma": S.sigma, "x": S.x, "x1": S.x1, "s": S.s, "y": S.y, "z": S.z,
        "xi": S.xi, "L": S.L, "u": S.u, "delta": S.delta, "epsilon": S.eps,
        "epsilon0": S.eps0, "c_eff": S.c_eff, "v": S.var, "x_1": S.x_1, "x_2": S.x_2,
        "C11": S.C11, "C12": S.C12, "C21": S.C21, "C22": S.C22, "x_star": S.xstar,
        "delta_x": S.dx, "theta": S.theta, "Itilde": S.Itilde, "J": S.J,
        "g": S.g_f, "F": S.F_f, "K": S.K_f,
    }


@cache
def parse(key: str):
    """Parse the reading of the printed form ``key`` with sympy.

    The names a reading may use are the objects of :mod:`predinfo_theory.symbols`
    (``epsilon`` is ``symbols.eps``, ``v`` is ``symbols.var``, ``g``, ``F``, ``K`` the
    undefined functions of the text); a matrix comes back immutable.

    Raises
    ------
    ValueError
        ``key`` is not in the table, or the entry has no reading.
    """
    import sympy as sp
    from sympy.parsing.sympy_parser import parse_expr, standard_transformations

    t = printed(key)
    if t.reading is None:
        raise ValueError(f"printed form {key!r} has no formula reading (kind {t.kind})")
    expr = parse_expr(t.reading, local_dict=dict(_locals()),
                      transformations=standard_transformations)
    if isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr)
    return expr


def uses(paper_id: str) -> tuple[str, ...]:
    """Keys of the printed forms the derivation ``paper_id`` compares with.

    By default the entry of ``paper_id`` itself (none if the table has no such entry).
    """
    table = _data()["uses"]
    if paper_id in table:
        return tuple(table[paper_id])
    return (paper_id,) if paper_id in printed_table() else ()


def uses_table() -> dict[str, tuple[str, ...]]:
    """The explicit part of :func:`uses`: ``{paper id: keys}`` where the default differs."""
    return {k: tuple(v) for k, v in _data()["uses"].items()}


def printed_for(paper_id: str) -> dict:
    """The parsed printed forms a derivation compares with: ``{key: expr or raw text}``."""
    return {k: printed(k).expr() for k in uses(paper_id)}


def is_reconstruction(paper_id: str) -> bool:
    """Whether a printed form that ``paper_id`` compares with is a reconstruction."""
    return any(printed(k).kind == "reconstruction" for k in uses(paper_id))

