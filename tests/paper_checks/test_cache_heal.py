"""Fault injection: damaged caches heal, ``--out`` and ``--seed`` problems exit 2 (issue 11)."""

from __future__ import annotations

import json
import types
import warnings

import numpy as np
import pytest

from paper_checks import runner
from paper_checks.cache import CacheWarning, cached
from paper_checks.cli import main


def _stable(text):
    """A row without its run time (the only field that differs between two runs)."""
    doc = json.loads(text)
    doc.pop("seconds", None)
    return doc


def _rows(out):
    return sorted((out / "cache" / "rows").glob("eq1-*.json"))


@pytest.mark.parametrize("damage", [b"", b"{\"id\": \"eq1\", \"status\"", b"[1, 2]",
                                    b"{\"status\": \"no-such-status\"}", b"\xff\xfe\x00"])
def test_damaged_row_file_is_moved_aside_and_recomputed(tmp_path, damage):
    runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)
    (row,) = _rows(tmp_path)
    good = _stable(row.read_text())
    row.write_bytes(damage)
    with pytest.warns(CacheWarning, match=row.name) as record:
        rows = runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)
    assert len([w for w in record if w.category is CacheWarning]) == 1
    assert {r.id for r in rows if r.id == "eq1"} == {"eq1"}
    assert row.with_name(row.name + ".corrupt").read_bytes() == damage
    assert _stable(row.read_text()) == good  # recomputed and stored again
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)   # healed: no second warning
        runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)


def _ctx(tmp_path):
    return types.SimpleNamespace(cache_dir=tmp_path, use_cache=True)


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty"])
def test_damaged_npz_is_moved_aside_and_recomputed(tmp_path, damage):
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(5.0)}

    cached(_ctx(tmp_path), "demo", compute, a=1)
    (path,) = tmp_path.glob("demo-*.npz")
    data = path.read_bytes()
    path.write_bytes({"truncate": data[: len(data) // 2], "garbage": b"PK\x03\x04junk",
                      "empty": b""}[damage])
    with pytest.warns(CacheWarning, match=path.name):
        out = cached(_ctx(tmp_path), "demo", compute, a=1)
    assert len(calls) == 2 and np.array_equal(out["x"], np.arange(5.0))
    assert path.with_name(path.name + ".corrupt").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        again = cached(_ctx(tmp_path), "demo", compute, a=1)
    assert len(calls) == 2 and np.array_equal(again["x"], out["x"])  # healed entry is read


def _one_line_error(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_out_pointing_at_a_file_exits_2_before_any_work(tmp_path, capsys, monkeypatch):
    target = tmp_path / "report.txt"
    target.write_text("not a directory")
    monkeypatch.setattr(runner, "run_checks", lambda **kw: pytest.fail("work started"))
    assert main(["check", "--quick", "--only", "eq1", "--out", str(target), "--no-progress"]) == 2
    assert "not a directory" in _one_line_error(capsys)


def test_out_below_a_file_exits_2(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path / "f" / "sub"),
                 "--no-progress"]) == 2
    assert "--out" in _one_line_error(capsys)


def test_file_system_error_during_the_run_exits_2(tmp_path, capsys, monkeypatch):
    def full_disk(path, data):
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(runner, "atomic_write_bytes", full_disk)
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path), "--no-progress"]) == 2
    line = _one_line_error(capsys)
    assert "No space left on device" in line and str(tmp_path) in line


@pytest.mark.parametrize("seed", ["-1", "1.5", "x", str(2**64)])
def test_bad_seed_is_refused(tmp_path, capsys, seed):
    with pytest.raises(SystemExit) as exc:
        main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path), "--seed", seed])
    assert exc.value.code == 2
    assert "--seed" in capsys.readouterr().err


def test_sweep_out_directory_exits_2_before_any_task(tmp_path, capsys, monkeypatch):
    import predinfo_theory.sweeps as sweeps

    monkeypatch.setattr(sweeps, "sweep", lambda *a, **k: pytest.fail("work started"))
    code = main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--out", str(tmp_path)])
    assert code == 2
    assert "is a directory" in _one_line_error(capsys)


def test_sweep_store_on_a_file_exits_2_before_any_task(tmp_path, capsys, monkeypatch):
    import predinfo_theory.sweeps as sweeps

    (tmp_path / "f").write_text("x")
    monkeypatch.setattr(sweeps, "sweep", lambda *a, **k: pytest.fail("work started"))
    code = main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--store", str(tmp_path / "f")])
    assert code == 2
    assert "--store" in _one_line_error(capsys)


def test_sweep_bad_root_seed_is_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["sweep", "--task", "demo", "--grid", "c=0.5", "--root-seed", "-1"])
    assert exc.value.code == 2 and "--root-seed" in capsys.readouterr().err
