"""Command-line errors are one line with exit 2, found before any work (issue 22, item 11),
and the modes of ``predinfo check`` (issue 18, item 4)."""

from __future__ import annotations

import json
import os

import pytest

from paper_checks import runner
from paper_checks.cli import main


def _one_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


@pytest.fixture
def no_work(monkeypatch):
    monkeypatch.setattr(runner, "run_checks", lambda **kw: pytest.fail("work started"))


@pytest.mark.parametrize("only", [",", "", " , ,"])
def test_only_with_no_id_exits_2(tmp_path, capsys, no_work, only):
    assert main(["check", "--quick", "--only", only, "--out", str(tmp_path),
                 "--no-progress"]) == 2
    assert "--only" in _one_line(capsys)


def test_run_checks_refuses_an_only_of_blanks(tmp_path):
    with pytest.raises(ValueError, match="only must name"):
        runner.run_checks(mode="quick", only=",", out_dir=tmp_path, progress=False)


def test_empty_out_exits_2(capsys, no_work, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["check", "--quick", "--only", "eq1", "--out", "", "--no-progress"]) == 2
    assert "--out" in _one_line(capsys)
    assert main(["figure", "fig2", "--out", ""]) == 2
    assert "--out" in _one_line(capsys)
    assert main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--out", ""]) == 2
    assert "--out" in _one_line(capsys)
    assert list(tmp_path.iterdir()) == []  # nothing written into the current directory


@pytest.mark.parametrize("make", ["missing", "directory", "below_a_file", "malformed",
                                  "binary"])
def test_bad_baseline_exits_2_before_any_work(tmp_path, capsys, no_work, make):
    path = tmp_path / "b.tsv"
    if make == "missing":
        path = tmp_path / "no" / "such.tsv"
    elif make == "directory":
        path.mkdir()
    elif make == "below_a_file":
        (tmp_path / "f").write_text("x")
        path = tmp_path / "f" / "b.tsv"
    elif make == "malformed":
        path.write_text("eq1\tverified\n")
    else:
        path.write_bytes(b"\xff\xfe\x00")
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path / "out"),
                 "--no-progress", "--baseline", str(path)]) == 2
    assert "baseline" in _one_line(capsys)


def test_missing_baseline_is_created_by_update(tmp_path, capsys):
    path = tmp_path / "new.tsv"
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path / "out"),
                 "--no-progress", "--baseline", str(path), "--update-baseline"]) == 0
    assert path.read_text().startswith("# id\tquick\tpaper")


@pytest.mark.parametrize("content", [None, "not json", "[1, 2]", '{"checks": 3}',
                                     '{"checks": [{"id": "eq1"}]}'])
def test_findings_bad_results_exit_2(tmp_path, capsys, content):
    path = tmp_path / "results.json"
    if content is None:
        path = "/dev/null"
    else:
        path.write_text(content)
    assert main(["findings", "--results", str(path)]) == 2
    assert "--results" in _one_line(capsys)


def test_findings_missing_results_exits_2(tmp_path, capsys):
    assert main(["findings", "--results", str(tmp_path / "absent.json")]) == 2
    assert "does not exist" in _one_line(capsys)


def test_figure_out_on_a_file_exits_2(tmp_path, capsys, no_work):
    (tmp_path / "f").write_text("x")
    assert main(["figure", "fig2", "--quick", "--out", str(tmp_path / "f")]) == 2
    assert "not a directory" in _one_line(capsys)


def test_figure_file_system_error_during_the_run_exits_2(tmp_path, capsys, monkeypatch):
    def full_disk(path, data):
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(runner, "atomic_write_bytes", full_disk)
    assert main(["figure", "fig2", "--quick", "--out", str(tmp_path), "--no-progress"]) == 2
    assert "No space left on device" in _one_line(capsys)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes anywhere")
def test_figure_unwritable_out_exits_2(tmp_path, capsys):  # pragma: no cover - not root
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o500)
    assert main(["figure", "fig2", "--quick", "--out", str(ro / "x")]) == 2
    assert "--out" in _one_line(capsys)


@pytest.mark.parametrize("spec", ["bogus", "threads:0", "dask:/x", "0"])
def test_bad_executor_exits_2(tmp_path, capsys, no_work, spec):
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path),
                 "--no-progress", "--executor", spec]) == 2
    assert "executor" in _one_line(capsys)


def test_unreachable_scheduler_exits_2(tmp_path, capsys, no_work):
    pytest.importorskip("dask.distributed")
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path),
                 "--no-progress", "--executor", "dask://127.0.0.1:9"]) == 2
    assert "cannot reach the Dask scheduler" in _one_line(capsys)


def test_quick_and_full_cannot_be_combined(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["check", "--quick", "--full"])
    assert exc.value.code == 2


def test_full_is_a_deprecated_alias_of_the_paper_size(tmp_path, capsys, monkeypatch):
    seen = {}

    def fake(**kw):
        seen.update(kw)
        return []

    monkeypatch.setattr(runner, "run_checks", fake)
    main(["check", "--full", "--only", "eq1", "--out", str(tmp_path), "--no-progress"])
    assert seen["mode"] == "paper"
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--full is deprecated" in err[0]
    main(["check", "--only", "eq1", "--out", str(tmp_path), "--no-progress"])
    assert seen["mode"] == "paper"  # the default
    main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path), "--no-progress"])
    assert seen["mode"] == "quick"


def test_report_header_gives_the_mode_and_the_wall_time(tmp_path):
    runner.run_checks(mode="quick", only=["eq1"], out_dir=tmp_path, progress=False)
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["mode"] == "quick" and doc["wall_seconds"] >= 0
    md = (tmp_path / "report.md").read_text()
    assert "Mode: **quick" in md and "Wall time of this run: **" in md


def test_context_full_is_a_read_only_alias(tmp_path):
    from paper_checks.registry import CheckContext

    assert CheckContext(out_dir=tmp_path).full is True  # paper size by default
    ctx = CheckContext(out_dir=tmp_path, mode="quick")
    assert ctx.full is False and ctx.paper_size is False
    assert CheckContext(out_dir=tmp_path, mode="full").mode == "paper"  # old spelling
    with pytest.raises(AttributeError):
        ctx.full = True
    with pytest.raises(ValueError, match="mode must be one of"):
        CheckContext(out_dir=tmp_path, mode="huge")


def test_run_checks_full_keyword_is_deprecated(tmp_path):
    with pytest.warns(DeprecationWarning, match="mode="):
        rows = runner.run_checks(full=False, only=["eq1"], out_dir=tmp_path,
                                 progress=False)
    assert json.loads((tmp_path / "results.json").read_text())["mode"] == "quick"
    assert rows
