"""The table of transcriptions: every quote is where it says in the paper, every reading
parses, and no derivation builds its printed side itself."""

import inspect
import re

import pytest
import sympy as sp

from paper_checks import transcriptions as T
from predinfo_theory.derivations import statements


def test_every_quote_is_at_its_line():
    assert T.PAPER.exists()
    assert T.check_lines() == []


def test_a_wrong_line_is_reported(tmp_path):
    lines = T.PAPER.read_text(encoding="utf-8").split("\n")
    t = T.TABLE["eq10"]
    lines[t.line - 1] = "x* = +- (tampered)"
    bad = tmp_path / "paper.txt"
    bad.write_text("\n".join(lines), encoding="utf-8")
    assert [b for b in T.check_lines(bad) if b.startswith("eq10:")]


@pytest.mark.parametrize("key", sorted(k for k, t in T.TABLE.items() if t.reading))
def test_reading_parses_with_the_package_symbols(key):
    from predinfo_theory import symbols as S

    expr = T.parse(key)
    assert isinstance(expr, sp.Basic)
    known = {v for v in vars(S).values() if isinstance(v, sp.Symbol)}
    assert expr.free_symbols <= known, expr.free_symbols - known


def test_known_readings():
    from predinfo_theory.symbols import L, c, x

    assert sp.simplify(T.parse("eq10") - sp.sqrt(3 * (c - 1) / c**3)) == 0
    assert sp.simplify(T.parse("eq25") + sp.log(1 - L**2) / (2 * sp.log(2))) == 0
    # the literal reading of the garbled intermediate line has (cx/3)^3
    assert sp.expand(T.parse("eq10.intermediate") - (c * x - c**3 * x**3 / 27)) == 0
    assert float(T.parse("eq30.value")) == 1.191


def test_lost_equations_are_reconstructions():
    for n in (11, 12, 13, 14, 17, 18, 19, 20, 21, 22, 23, 24, 31, 32):
        t = T.TABLE[f"eq{n}"]
        assert t.kind == "reconstruction" and t.note, n
    for n in (10, 15, 25, 26, 28, 30, 33, 34, 35):
        assert T.TABLE[f"eq{n}"].kind == "printed", n


def test_uses_name_table_entries_and_statements():
    table = statements()
    for pid, keys in T.USES.items():
        assert pid in table, pid
        assert all(k in T.TABLE for k in keys), pid


def test_bad_key_and_kind_raise():
    with pytest.raises(ValueError, match="key must be"):
        T.parse("eq99")
    with pytest.raises(ValueError, match="no formula reading"):
        T.parse("eq16")
    with pytest.raises(ValueError, match="kind must be"):
        T.Transcription("x", 1, "y", None, "guess")


def test_derivations_do_not_type_printed_forms():
    # a statement function receives the printed forms; it never assigns its own
    from predinfo_theory.derivations import (
        asymptotics,
        bimodal,
        gaussian,
        learning_rule,
        loop,
        markov,
    )

    for mod in (asymptotics, bimodal, gaussian, learning_rule, loop, markov):
        for pid, fn in mod.STATEMENTS.items():
            src = inspect.getsource(fn)
            assert list(inspect.signature(fn).parameters)[0] == "printed", pid
            assert not re.search(r"^\s*printed = ", src, re.M), pid  # an assignment
