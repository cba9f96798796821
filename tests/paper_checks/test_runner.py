"""The runner, the registry and the results.json schema."""

import json
import warnings

import pytest

from paper_checks import runner
from paper_checks.items import ITEMS, item_of
from paper_checks.registry import KINDS, Status

FIELDS = {"id", "paper_ref", "kind", "cost", "status", "claim", "observed", "tolerance",
          "message", "artefacts", "source"}


def test_every_numbered_equation_appendix_and_figure_is_an_item():
    for n in range(1, 36):
        assert f"eq{n}" in ITEMS
    for a in ("A.1", "A.2", "A.3", "A.4", "sec4.2", "sec4.3", "sec5", "fig2", "fig3", "fig4"):
        assert a in ITEMS


def test_item_of_prefers_longest_match():
    assert item_of("eq1") == "eq1"
    assert item_of("eq10.intermediate") == "eq10"
    assert item_of("A.3.large_c") == "A.3"
    assert item_of("nonsense") is None


def test_registered_ids_name_paper_items():
    specs = runner.load_checks()
    assert len({s.id for s in specs}) == len(specs)


def test_table_rows_are_checks_of_their_module(tmp_path):
    from paper_checks.checks._derived import DerivationCheck
    from paper_checks.registry import REGISTRY, CheckContext

    specs = {s.id: s for s in runner.load_checks()}
    table = {i: s for i, s in specs.items() if isinstance(s.fn, DerivationCheck)}
    assert {"eq11", "eq23", "A.4", "eq35.multichannel.gradient"} <= set(table)
    assert specs["eq11"].source == "paper_checks/checks/symbolic_gaussian.py"
    assert specs["eq23"].source == "paper_checks/checks/symbolic_bimodal.py"
    assert specs["eq35.multichannel.gradient"].kind == "extension"
    assert all(s.fn.id == i and s.paper_ref == s.fn.paper_ref for i, s in table.items())
    ctx = CheckContext(out_dir=tmp_path, progress=False, use_cache=False)
    out = REGISTRY.specs["A.4"].fn(ctx)  # the module's tolerance where a row names none
    assert out.status is Status.VERIFIED
    assert out.tolerance == "exact (sympy: rational cancel / simplify)"
    assert REGISTRY.specs["A.2"].fn(ctx).message.startswith("H(X) of eq. (13) by integration")


def test_report_covers_whole_paper_and_schema(tmp_path):
    rows = runner.run_checks(only=["eq1", "fig2"], out_dir=tmp_path, progress=False)
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["complete"] is True
    assert {r["id"] for r in doc["checks"]} == {r.id for r in rows}
    for r in doc["checks"]:
        assert FIELDS <= set(r), r
        assert r["status"] in {s.value for s in Status}
        assert r["kind"] in KINDS
        assert r["cost"] in {"quick", "paper"}
    assert any(r.id.startswith("fig2") for r in rows)
    text = (tmp_path / "report.md").read_text()
    assert "| id |" in text
    # the legend names every status, at the top (before the table of rows)
    for st in Status:
        assert f"| `{st.value}` |" in text
    assert text.index("| status | meaning |") < text.index("| id |")


def test_unknown_only_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="only"):
        runner.run_checks(only=["eq99"], out_dir=tmp_path, progress=False)


def test_failing_check_becomes_failed_row(tmp_path):
    from paper_checks.registry import CheckContext, CheckSpec

    def boom(ctx):
        raise RuntimeError("kaput")

    spec = CheckSpec("eq1.boom", "Eq. (1)", "equation", "quick", boom, "tests")
    row = runner.run_one(spec, CheckContext(out_dir=tmp_path))
    assert row.status is Status.FAILED and "kaput" in row.observed


def _baseline(tmp_path, text):
    p = tmp_path / "baseline.tsv"
    p.write_text(text)
    return str(p)


def test_cli_exit_code_follows_the_baseline(tmp_path, capsys):
    from paper_checks.cli import main

    out = str(tmp_path / "out")
    base = _baseline(tmp_path, "eq2\tverified\t-\n")
    args = ["check", "--quick", "--only", "eq1", "--out", out, "--no-progress", "--baseline",
            base]
    assert main(args) == 1  # eq1 is not in the baseline: a new row is a difference
    assert "eq1: new row" in capsys.readouterr().out
    assert main([*args, "--update-baseline"]) == 0
    got = (tmp_path / "baseline.tsv").read_text().splitlines()
    row = [ln for ln in got if ln.startswith("eq1\t")]
    assert len(row) == 1 and row[0].endswith("\t-"), got  # quick column set, paper untouched
    status = row[0].split("\t")[1]
    assert main(args) == 0  # now as committed
    assert (tmp_path / "out" / "report.md").exists()
    other = "erratum" if status != "erratum" else "verified"
    _baseline(tmp_path, f"eq1\t{other}\t-\n")
    capsys.readouterr()
    assert main(args) == 1  # a changed finding fails the run and is printed
    assert f"eq1: expected {other}, got {status}" in capsys.readouterr().out


def test_cli_exit_code_nonzero_on_a_failed_row(tmp_path, monkeypatch):
    from paper_checks import registry
    from paper_checks.cli import main
    from paper_checks.registry import CheckSpec

    def boom(ctx):
        raise RuntimeError("kaput")

    runner.load_checks()
    monkeypatch.setitem(registry.REGISTRY.specs, "eq1.boom",
                        CheckSpec("eq1.boom", "Eq. (1)", "equation", "quick", boom, "tests"))
    base = _baseline(tmp_path, "eq1.boom\tfailed\t-\n")  # even when the baseline says so
    assert main(["check", "--quick", "--only", "eq1.boom", "--out", str(tmp_path),
                 "--no-progress", "--baseline", base, "--no-cache"]) == 1


def test_baseline_compare_and_update(tmp_path):
    from paper_checks import baseline
    from paper_checks.registry import CheckResult

    def row(i, st):
        return CheckResult(id=i, paper_ref="", kind="claim", cost="quick", status=Status(st),
                           claim="", observed="", tolerance="", message="", artefacts=(),
                           source="t")

    path = tmp_path / "b.tsv"
    path.write_text("# comment\neq1\tverified\tverified\neq2\tdefinition\t-\n"
                    "fig3.x\t-\treproduced\n")
    rows = [row("eq1", "verified"), row("eq3", "erratum")]
    diffs = {d.id: d for d in baseline.compare(rows, "quick", complete=True, path=path)}
    assert set(diffs) == {"eq2", "eq3"}  # eq2 expected but missing, eq3 new; fig3.x paper-only
    assert diffs["eq2"].got is None and diffs["eq3"].expected is None
    assert baseline.compare(rows, "quick", complete=False, path=path)[0].id == "eq3"
    assert baseline.update(rows, "quick", complete=True, path=path) == 2
    assert baseline.load(path) == {"eq1": {"quick": "verified", "paper": "verified"},
                                   "eq3": {"quick": "erratum", "paper": "-"},
                                   "fig3.x": {"quick": "-", "paper": "reproduced"}}
    assert baseline.compare(rows, "quick", complete=True, path=path) == []
    path.write_text("eq1 verified\n")
    with pytest.raises(ValueError, match="id<TAB>quick<TAB>paper"):
        baseline.load(path)


def test_uncovered_item_is_a_failed_row(monkeypatch):
    from paper_checks import items
    from paper_checks.items import Item

    fake = dict(items.ITEMS)
    fake["eq99"] = Item("eq99", "Eq. (99)", "equation", "nothing covers this")
    monkeypatch.setattr(runner, "ITEMS", fake)
    rows = runner._uncovered_rows(None)
    assert [(r.id, r.status) for r in rows] == [("eq99", Status.FAILED)]


def test_summary_counts_definition_extraction_and_extensions_apart():
    from paper_checks.registry import CheckResult
    from paper_checks.report import split_summary, summary_line

    def row(i, st, kind="equation"):
        return CheckResult(id=i, paper_ref="", kind=kind, cost="quick", status=Status(st),
                           claim="", observed="", tolerance="", message="", artefacts=(),
                           source="t")

    rows = [row("eq1", "verified"), row("eq4", "definition"), row("eq11", "extraction"),
            row("eq2", "verified", "extension")]
    paper, ext = split_summary(rows)
    assert paper == {"verified": 1, "extraction": 1, "definition": 1}
    assert ext == {"verified": 1}
    line = summary_line(rows)
    assert "paper's items (3 rows)" in line and "extensions beyond the paper (1 rows)" in line


def test_exception_is_marked_as_raised(tmp_path):
    from paper_checks.registry import CheckContext, CheckSpec

    def boom(ctx):
        raise ZeroDivisionError("x")

    row = runner.run_one(CheckSpec("eq1.boom", "Eq. (1)", "equation", "quick", boom, "t"),
                         CheckContext(out_dir=tmp_path))
    assert row.values["raised"] == "ZeroDivisionError"


def test_findings_block_is_written_between_the_markers(tmp_path):
    from paper_checks.cli import main

    out = tmp_path / "out"
    runner.run_checks(only=["eq1", "fig2"], out_dir=out, progress=False)
    readme = tmp_path / "README.md"
    readme.write_text("# x\n<!-- findings:start -->\nold\n<!-- findings:end -->\ntail\n")
    assert main(["findings", "--results", str(out / "results.json"),
                 "--write", str(readme)]) == 0
    text = readme.read_text()
    assert "old" not in text and text.endswith("<!-- findings:end -->\ntail\n")
    # a definition is listed by id (the block is a summary), the legend keeps its row
    assert "**definition** (2): `eq1`, `fig2.arena`." in text and "| `definition` |" in text
    assert "Every row in full" in text
    readme.write_text("no markers")
    assert main(["findings", "--results", str(out / "results.json"),
                 "--write", str(readme)]) == 2


def test_unrecorded_mode_is_reported_once(tmp_path):
    from paper_checks import baseline
    from paper_checks.registry import CheckResult

    path = tmp_path / "b.tsv"
    path.write_text("eq1\tverified\t-\n")
    r = CheckResult(id="eq1", paper_ref="", kind="equation", cost="quick",
                    status=Status.VERIFIED, claim="", observed="", tolerance="", message="",
                    artefacts=(), source="t")
    diffs = baseline.compare([r], "paper", complete=True, path=path)
    assert len(diffs) == 1 and not baseline.recorded("paper", path)
    assert "no paper-mode findings recorded" in baseline.render_differences(diffs, "paper",
                                                                             path=path)


def test_report_shows_the_planted_fault_score_and_ignores_a_damaged_score_file(tmp_path):
    from paper_checks.report import render_markdown
    from paper_checks.runner import _mutation_score

    assert _mutation_score(tmp_path) is None  # no suite run yet: no line in the report
    (tmp_path / "mutations.json").write_text('{"caught": 26, "planted": 27, "faults": '
                                             '[{"name": "a", "caught": true}, '
                                             '{"name": "b", "caught": false}]}')
    score = _mutation_score(tmp_path)
    assert score == {"caught": 26, "planted": 27, "missed": ["b"]}
    md = render_markdown([], mode="quick", mutations=score)
    assert "**26/27 caught**; missed: b." in md
    assert "Planted faults" not in render_markdown([], mode="quick")
    (tmp_path / "mutations.json").write_text('{"caught": 2')  # truncated
    assert _mutation_score(tmp_path) is None


def test_exit_code_follows_the_recorded_findings_only(tmp_path, capsys):
    """A mode with no recorded findings says so and exits 0; a recorded status that
    differs exits 1 (the committed baseline is the reviewed table of findings)."""
    from paper_checks.cli import main

    table = tmp_path / "b.tsv"
    args = ["check", "--quick", "--only", "eq9", "--out", str(tmp_path / "out"),
            "--no-progress", "--baseline", str(table)]
    stability = "eq9.stability\tverified\t-\n"     # --only eq9 runs eq9.* too
    table.write_text("eq9\tverified\t-\n" + stability)
    assert main(args) == 0                       # quick column recorded and equal
    table.write_text("eq9\t-\t-\neq9.stability\t-\t-\n")
    assert main(args) == 0                       # nothing recorded for quick: only said
    assert "no quick-mode findings recorded" in capsys.readouterr().out
    table.write_text("eq9\terratum\t-\n" + stability)
    assert main(args) == 1                       # a recorded finding changed
    assert "eq9" in capsys.readouterr().out


@pytest.mark.parametrize("mode", ["paper", "quick"])
def test_alongside_rows_run_in_a_side_process_with_the_same_numbers(tmp_path, monkeypatch,
                                                                     mode):
    """The ALONGSIDE rows (ALONGSIDE_QUICK with --quick) run in one worker process beside
    the others; a row computed there equals the same row computed in-process
    (executor="serial" runs every row here), and it is cached by the worker as it
    finishes."""
    monkeypatch.setattr(runner, "ALONGSIDE", ("eq10.error",))
    monkeypatch.setattr(runner, "ALONGSIDE_QUICK", ("eq10.error",))
    kw = dict(mode=mode, only=["eq10"], progress=False, write=False)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        side = {r.id: r for r in runner.run_checks(out_dir=tmp_path / "side", **kw)}
    assert not [w for w in caught if "side process" in str(w.message)]  # it did run there
    here = {r.id: r for r in runner.run_checks(out_dir=tmp_path / "here", executor="serial",
                                               **kw)}
    assert set(side) == set(here) and "eq10.error" in side
    for k in side:
        assert side[k].status == here[k].status
        assert side[k].values == here[k].values, k
        assert side[k].observed == here[k].observed, k
    cached = list((tmp_path / "side" / "cache" / "rows").glob(f"eq10.error-{mode}-*.json"))
    assert len(cached) == 1
    # resumed: the cached row is read back, no side process is needed for it
    again = {r.id: r for r in runner.run_checks(out_dir=tmp_path / "side", **kw)}
    assert again["eq10.error"].values == side["eq10.error"].values


def test_alongside_names_registered_rows():
    """A renamed row would silently fall back to the main loop: every ALONGSIDE id is a
    registered check."""
    ids = {s.id for s in runner.load_checks()}
    assert set(runner.ALONGSIDE_QUICK) <= ids, sorted(set(runner.ALONGSIDE_QUICK) - ids)
    assert set(runner.ALONGSIDE) <= set(runner.ALONGSIDE_QUICK)
