"""Link the paper's equation numbers in docstrings to the equations page.

"Eq. (10)", "eq. 26" or "eqs. 11-14" in a docstring become references to the target
``eqN`` of ``docs/paper.md`` (the equation with its number and the paper's citation).
Text inside backticks (literals, roles such as ``:math:``), ``.. math::`` blocks, doctest
blocks (shown literally: a role there would show as raw text) and the one-paragraph summary
are left alone, and only equations 1-35 of the paper are linked.
"""

from __future__ import annotations

import re

N_EQUATIONS = 35
_EQ = re.compile(r"\b([Ee]qs?\.?)\s?\((\d{1,2})\)|\b([Ee]qs?\.)\s?(\d{1,2})\b")
_TICKS = re.compile(r"(``.*?``|`[^`]*`)")


def _link(m: re.Match) -> str:
    word, num = (m.group(1), m.group(2)) if m.group(2) else (m.group(3), m.group(4))
    if not 1 <= int(num) <= N_EQUATIONS:
        return m.group(0)
    shown = m.group(0).replace("<", r"\<")
    return f":ref:`{shown} <eq{int(num)}>`"


def link_equations(line: str) -> str:
    """One docstring line with its equation references turned into ``:ref:`` roles."""
    parts = _TICKS.split(line)
    return "".join(p if i % 2 else _EQ.sub(_link, p) for i, p in enumerate(parts))


def _process(app, what, name, obj, options, lines):
    # the summary (up to the first blank line) is left alone: autosummary cuts it at its
    # first sentence, which could split a role in two
    first = next((i for i, line in enumerate(lines) if line.strip()), len(lines))
    start = next((i for i in range(first, len(lines)) if not lines[i].strip()), len(lines))
    math_indent = None  # inside a ``.. math::`` block: the directive's indentation
    doctest = False     # inside a doctest block (``>>>`` up to the next blank line): literal
    for i, line in enumerate(lines[start:], start):
        indent = len(line) - len(line.lstrip())
        doctest = bool(line.strip()) and (doctest or line.lstrip().startswith(">>>"))
        if doctest:
            continue
        if math_indent is not None:
            if not line.strip() or indent > math_indent:
                continue
            math_indent = None
        if line.lstrip().startswith(".. math::"):
            math_indent = indent
            continue
        lines[i] = link_equations(line)


def setup(app):
    app.connect("autodoc-process-docstring", _process)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
