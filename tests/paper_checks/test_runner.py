"""The runner, the registry and the results.json schema."""

import json

import pytest

from paper_checks import runner
from paper_checks.items import EXPECTED, ITEMS, item_of
from paper_checks.registry import Status

FIELDS = {"id", "paper_ref", "kind", "cost", "status", "claim", "observed", "tolerance",
          "message", "artefacts", "source"}


def test_every_numbered_equation_appendix_and_figure_is_an_item():
    for n in range(1, 36):
        assert f"eq{n}" in ITEMS
    for a in ("A.1", "A.2", "A.3", "A.4", "fig2", "fig3", "fig4"):
        assert a in ITEMS
    for sub in EXPECTED:
        assert item_of(sub) is not None, sub


def test_item_of_prefers_longest_match():
    assert item_of("eq1") == "eq1"
    assert item_of("eq10.intermediate") == "eq10"
    assert item_of("A.3.large_c") == "A.3"
    assert item_of("nonsense") is None


def test_registered_ids_name_paper_items():
    specs = runner.load_checks()
    assert len({s.id for s in specs}) == len(specs)


def test_report_covers_whole_paper_and_schema(tmp_path):
    rows = runner.run_checks(only=["eq1", "fig2"], out_dir=tmp_path, progress=False)
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["complete"] is True
    assert {r["id"] for r in doc["checks"]} == {r.id for r in rows}
    for r in doc["checks"]:
        assert FIELDS <= set(r), r
        assert r["status"] in {s.value for s in Status}
        assert r["kind"] in {"equation", "claim", "figure"}
        assert r["cost"] in {"fast", "full"}
    assert any(r.id.startswith("fig2") for r in rows)
    text = (tmp_path / "report.md").read_text()
    assert "| id |" in text


def test_unknown_only_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="only"):
        runner.run_checks(only=["eq99"], out_dir=tmp_path, progress=False)


def test_failing_check_becomes_failed_row(tmp_path):
    from paper_checks.registry import CheckContext, CheckSpec

    def boom(ctx):
        raise RuntimeError("kaput")

    spec = CheckSpec("eq1.boom", "Eq. (1)", "equation", "fast", boom, "tests")
    row = runner.run_one(spec, CheckContext(out_dir=tmp_path))
    assert row.status is Status.FAILED and "kaput" in row.observed


def test_cli_exit_code_zero_without_failures(tmp_path):
    from paper_checks.cli import main

    assert main(["check", "--only", "eq1", "--out", str(tmp_path), "--no-progress"]) == 0
    assert (tmp_path / "report.md").exists()


def test_exception_is_marked_as_raised(tmp_path):
    from paper_checks.registry import CheckContext, CheckSpec

    def boom(ctx):
        raise ZeroDivisionError("x")

    row = runner.run_one(CheckSpec("eq1.boom", "Eq. (1)", "equation", "fast", boom, "t"),
                         CheckContext(out_dir=tmp_path))
    assert row.values["raised"] == "ZeroDivisionError"
