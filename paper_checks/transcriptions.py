"""The line audit: every quote of the paper's table is at its line of the paper's text.

The table itself (printed forms and printed numbers) is library data,
:mod:`predinfo_theory.paper`; this module holds what needs the paper's extracted text,
which is not part of the repository.  The text is found through one setting
(:func:`find_paper_text`), in this order:

1. an explicit path (the argument; a future ``predinfo check --paper PATH``);
2. the environment variable ``PREDINFO_PAPER_TEXT``;
3. ``../shared/paper/ay2008_predictive_information.txt`` relative to the repository root,
   if that file is present.

A path that the first setting given names but that does not exist is an error
(:class:`PaperTextNotFound`), never a fall-back to the next one; the test of the audit
skips with that reason where no text is found.

May import: the standard library, :mod:`predinfo_theory.paper`, :mod:`paper_checks.paths`.
"""

from __future__ import annotations

import os
from pathlib import Path

from paper_checks.paths import ROOT
from predinfo_theory import paper

__all__ = ["ENV", "SIBLING", "PaperTextNotFound", "find_paper_text", "check_lines"]

#: the environment variable that names the paper's text
ENV = "PREDINFO_PAPER_TEXT"
#: where the text is looked for beside a repository, relative to its root
SIBLING = Path("..", "shared", "paper", "ay2008_predictive_information.txt")


class PaperTextNotFound(FileNotFoundError):
    """The paper's text is not where the setting says (the message says what was tried)."""


def find_paper_text(path: Path | str | None = None, *, root: Path | str | None = None) -> Path:
    """The path of the paper's extracted text, from the one setting (see the module notes).

    Parameters
    ----------
    path : path-like, optional
        An explicit path; wins over the environment and the sibling.
    root : path-like, optional
        The repository root the sibling is relative to (default: the root of this
        checkout, :data:`paper_checks.paths.ROOT`).

    Returns
    -------
    pathlib.Path
        An existing file.

    Raises
    ------
    PaperTextNotFound
        The explicit path or ``$PREDINFO_PAPER_TEXT`` names no file, or neither is given
        and there is no sibling text; the message says which setting was tried.
    """
    if path is not None:
        where, how = Path(path), "the path given"
    elif os.environ.get(ENV):
        where, how = Path(os.environ[ENV]), f"${ENV}"
    else:
        base = Path(ROOT if root is None else root)
        where, how = (base / SIBLING).resolve(), f"the sibling {SIBLING} of the repository"
        if not where.is_file():
            raise PaperTextNotFound(
                f"the paper's text was not found: no path given, ${ENV} is not set and "
                f"there is no {where} ({how} {base}); set {ENV} to the text of Ay et al. "
                f"(2008) to run the line audit")
    if not where.is_file():
        raise PaperTextNotFound(f"the paper's text was not found: {how} names {where}, "
                                f"which is not a file")
    return where


def _span(lines: list[str], first: int, n_lines: int) -> str:
    return "\n".join(lines[first - 1:first - 1 + n_lines])


def check_lines(path: Path | str | None = None) -> list[str]:
    """Quotes not found at their line of the paper's text (empty: all found).

    A printed form's raw text must be exactly the lines it names; a printed number's
    quote must occur in the lines it starts on.

    Parameters
    ----------
    path : path-like, optional
        The text; by default :func:`find_paper_text` (which raises if there is none).
    """
    text = find_paper_text(path).read_text(encoding="utf-8")
    lines = text.split("\n")
    bad = []
    for t in paper.printed_table().values():
        if _span(lines, t.line, t.raw.count("\n") + 1) != t.raw:
            bad.append(f"{t.key}: line {t.line} does not hold {t.raw!r}")
    for n in paper.numbers().values():
        if n.line is None:
            continue
        if n.quote not in _span(lines, n.line, n.quote.count("\n") + 1):
            bad.append(f"number {n.key}: line {n.line} does not hold {n.quote!r}")
    return bad
