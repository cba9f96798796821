"""The paper's table and its line audit: every quote is where it says in the paper's text (when
that text is found: skipped with the reason otherwise), every reading parses, no derivation
builds its printed side itself, and the check modules take the printed numbers from the table."""

import inspect
import re
import tokenize
from pathlib import Path

import pytest
import sympy as sp

from paper_checks import transcriptions as T
from predinfo_theory import paper
from predinfo_theory.derivations import statements

ROOT = Path(__file__).resolve().parents[2]


def _paper_text_or_skip(path=None):
    """The paper's text from the one setting, or skip the test with the reason."""
    try:
        return T.find_paper_text(path)
    except T.PaperTextNotFound as exc:
        pytest.skip(str(exc))


@pytest.fixture
def paper_text():
    return _paper_text_or_skip()


def _text_from_table():
    """A text that holds every quote of the table at its line (built from the table alone)."""
    lines: dict[int, str] = {}
    for t in paper.printed_table().values():
        for i, part in enumerate(t.raw.split("\n")):
            assert lines.setdefault(t.line + i, part) == part, (t.key, t.line + i)
    for n in paper.numbers().values():
        if n.line is not None:
            for i, part in enumerate(n.quote.split("\n")):
                have = lines.setdefault(n.line + i, part)
                if part not in have:  # two numbers on one line
                    lines[n.line + i] = f"{have} {part}"
    return "\n".join(lines.get(i, "") for i in range(1, max(lines) + 1))


# -- the line audit ----------------------------------------------------------------------
def test_every_quote_is_at_its_line(paper_text):
    assert T.check_lines(paper_text) == []


def test_a_wrong_line_is_reported(paper_text, tmp_path):
    lines = paper_text.read_text(encoding="utf-8").split("\n")
    lines[paper.printed("eq10").line - 1] = "x* = +- (tampered)"
    lines[paper.number("sigma").line - 1] = "noise with sigma = 0.6)"
    bad = tmp_path / "paper.txt"
    bad.write_text("\n".join(lines), encoding="utf-8")
    found = T.check_lines(bad)
    assert [b for b in found if b.startswith("eq10:")]
    assert [b for b in found if b.startswith("number sigma:")]


def test_audit_of_a_text_built_from_the_table(tmp_path):
    # runs everywhere: the audit logic, without the paper's text
    text = tmp_path / "built.txt"
    text.write_text(_text_from_table(), encoding="utf-8")
    assert T.check_lines(text) == []
    lines = text.read_text(encoding="utf-8").split("\n")
    lines[paper.number("n_steps").line - 1] = "are over 60 000 time steps."
    text.write_text("\n".join(lines), encoding="utf-8")
    assert T.check_lines(text) == [
        f"number n_steps: line 542 does not hold {paper.number('n_steps').quote!r}"]


# -- the one setting that finds the text ---------------------------------------------------
def _repo_with_sibling(tmp_path, text="the paper\n"):
    root = tmp_path / "work" / "repo"
    root.mkdir(parents=True)
    sib = root / T.SIBLING
    sib.parent.mkdir(parents=True)
    sib.write_text(text, encoding="utf-8")
    return root, sib.resolve()


def test_the_sibling_of_the_repository_is_found(tmp_path, monkeypatch):
    monkeypatch.delenv(T.ENV, raising=False)
    root, sib = _repo_with_sibling(tmp_path)
    assert T.find_paper_text(root=root) == sib


def test_the_environment_wins_over_the_sibling(tmp_path, monkeypatch):
    root, _ = _repo_with_sibling(tmp_path)
    mine = tmp_path / "mine.txt"
    mine.write_text("x", encoding="utf-8")
    monkeypatch.setenv(T.ENV, str(mine))
    assert T.find_paper_text(root=root) == mine
    other = tmp_path / "other.txt"
    other.write_text("y", encoding="utf-8")
    assert T.find_paper_text(other, root=root) == other  # an explicit path wins over both


def test_a_setting_that_names_nothing_is_not_a_fall_back(tmp_path, monkeypatch):
    root, _ = _repo_with_sibling(tmp_path)
    monkeypatch.setenv(T.ENV, str(tmp_path / "nowhere.txt"))
    with pytest.raises(T.PaperTextNotFound, match=r"\$PREDINFO_PAPER_TEXT names .*nowhere"):
        T.find_paper_text(root=root)
    with pytest.raises(T.PaperTextNotFound, match="the path given names"):
        T.find_paper_text(tmp_path / "absent.txt", root=root)


def test_no_setting_and_no_sibling_is_reported(tmp_path, monkeypatch):
    monkeypatch.delenv(T.ENV, raising=False)
    with pytest.raises(T.PaperTextNotFound, match="is not set and there is no"):
        T.find_paper_text(root=tmp_path)
    with pytest.raises(T.PaperTextNotFound):  # check_lines uses the same setting
        monkeypatch.setattr(T, "ROOT", tmp_path)
        T.check_lines()


def test_the_audit_skips_without_the_text(tmp_path, monkeypatch):
    # a fresh clone on a machine without the paper: the audit test is skipped, with why
    monkeypatch.setenv(T.ENV, str(tmp_path / "nowhere.txt"))
    with pytest.raises(pytest.skip.Exception, match="PREDINFO_PAPER_TEXT names"):
        _paper_text_or_skip()
    monkeypatch.delenv(T.ENV)
    monkeypatch.setattr(T, "ROOT", tmp_path / "clone")
    with pytest.raises(pytest.skip.Exception, match="is not set and there is no"):
        _paper_text_or_skip()


def test_the_audit_runs_with_the_text(tmp_path, monkeypatch):
    text = tmp_path / "paper.txt"
    text.write_text(_text_from_table(), encoding="utf-8")
    monkeypatch.setenv(T.ENV, str(text))
    assert _paper_text_or_skip() == text
    assert T.check_lines() == []


def test_no_machine_path_in_the_code():
    for path in (ROOT / "paper_checks" / "transcriptions.py", Path(paper.__file__)):
        assert "/work/" not in path.read_text(encoding="utf-8"), path


# -- the table -----------------------------------------------------------------------------
@pytest.mark.parametrize("key", sorted(k for k, t in paper.printed_table().items() if t.reading))
def test_reading_parses_with_the_package_symbols(key):
    from predinfo_theory import symbols as S

    expr = paper.parse(key)
    assert isinstance(expr, sp.Basic)
    known = {v for v in vars(S).values() if isinstance(v, sp.Symbol)}
    assert expr.free_symbols <= known, expr.free_symbols - known


def test_known_readings():
    from predinfo_theory.symbols import L, c, x

    assert sp.simplify(paper.parse("eq10") - sp.sqrt(3 * (c - 1) / c**3)) == 0
    assert sp.simplify(paper.parse("eq25") + sp.log(1 - L**2) / (2 * sp.log(2))) == 0
    # the literal reading of the garbled intermediate line has (cx/3)^3
    assert sp.expand(paper.parse("eq10.intermediate") - (c * x - c**3 * x**3 / 27)) == 0
    assert float(paper.parse("eq30.value")) == 1.191 == paper.value("c_learned")


def test_lost_equations_are_reconstructions():
    for n in (11, 12, 13, 14, 17, 18, 19, 20, 21, 22, 23, 24, 31, 32):
        t = paper.printed(f"eq{n}")
        assert t.kind == "reconstruction" and t.note, n
    for n in (10, 15, 25, 26, 28, 30, 33, 34, 35):
        assert paper.printed(f"eq{n}").kind == "printed", n


def test_uses_name_table_entries_and_statements():
    table = statements()
    for pid, keys in paper.uses_table().items():
        assert pid in table, pid
        assert all(k in paper.printed_table() for k in keys), pid


def test_printed_numbers():
    assert paper.value("sigma") == 0.06 and paper.value("c_mi_max") == 1.07
    assert paper.value("n_steps") == 600_000 and paper.value("n_bins") == 30
    assert paper.value("bin_range") == (-1.0, 1.0) and paper.value("grid_cells") == 10
    assert paper.value("fig4_gains") == (0.8, 1.0, 1.075, 1.15)
    assert paper.number("sigma").ref == "Sec. 4.3, line 548"
    for n in paper.numbers().values():
        assert n.section and n.what, n.key
        assert (n.kind == "source") == (n.line is None), n.key
        assert n.kind == "printed" or n.note, n.key  # a number not printed says where from


def test_bad_key_and_kind_raise():
    with pytest.raises(ValueError, match="key must be"):
        paper.parse("eq99")
    with pytest.raises(ValueError, match="key must be"):
        paper.number("tau")
    with pytest.raises(ValueError, match="no formula reading"):
        paper.parse("eq16")
    with pytest.raises(ValueError, match="kind must be"):
        paper.Printed("x", 1, "y", None, "guess")
    with pytest.raises(ValueError, match="needs a line and a quote"):
        paper.Number("x", 1.0, None, None, "Sec. 1", "a number")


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


#: check modules whose printed numbers move to the table on another branch (issue 20)
NUMBERS_ELSEWHERE: set[str] = set()
PRINTED_LITERALS = {"0.06", "1.07", "600_000", "600000", "1.191"}


@pytest.mark.parametrize("name", [
    pytest.param(p.name, marks=pytest.mark.xfail(strict=True, reason="another branch"))
    if p.name in NUMBERS_ELSEWHERE else p.name
    for p in sorted((ROOT / "paper_checks" / "checks").glob("*.py"))])
def test_checks_take_printed_numbers_from_the_table(name):
    path = ROOT / "paper_checks" / "checks" / name
    with path.open(encoding="utf-8") as f:
        found = [(t.string, t.start[0]) for t in tokenize.generate_tokens(f.readline)
                 if t.type == tokenize.NUMBER and t.string in PRINTED_LITERALS]
    assert not found, f"{name} retypes printed numbers (value, line): {found}"


def test_the_table_is_package_data():
    # the wheel must carry the data file (tests/test_wheel.py builds one; this is the cheap
    # guard): pyproject's package-data and the sdist's MANIFEST.in both name it
    tomllib = pytest.importorskip("tomllib")  # 3.11+ (the package itself reads JSON)
    conf = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    data = conf["tool"]["setuptools"]["package-data"]["predinfo_theory"]
    assert paper.DATA_FILE.endswith(".json") and "paper/*.json" in data
    assert "recursive-include predinfo_theory/paper *.json" in (ROOT / "MANIFEST.in").read_text()
