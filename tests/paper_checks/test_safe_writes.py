"""No writer replaces or truncates a path that is not a regular file (issue 22, item 1).

``predinfo sweep --out /dev/null`` run as root used to replace the device node by a JSON
file (an atomic rename goes over anything).  Every writer goes through
:func:`predinfo_theory.sweeps.files.atomic_write`; here each one meets a character device
made with ``mknod`` (the null device's numbers, 1:3) in a temporary directory, must refuse
with exit 2 and a one-line error, and leave the node a character device.
"""

from __future__ import annotations

import json
import os
import stat

import numpy as np
import pytest

from paper_checks import runner
from paper_checks.cli import main
from predinfo_theory.sweeps import sweep
from predinfo_theory.sweeps.files import (
    NotARegularFileError,
    atomic_write,
    check_target,
    file_kind,
)


def _device(path):
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    except (PermissionError, OSError) as exc:
        pytest.skip(f"mknod is not permitted here: {exc}")
    return path


def _intact(path):
    assert stat.S_ISCHR(os.stat(path).st_mode), f"{path} was replaced"
    assert not [p for p in path.parent.iterdir() if p.name.startswith(f".{path.name}.")]


def _one_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_atomic_write_refuses_devices_fifos_and_directories(tmp_path):
    dev = _device(tmp_path / "dev")
    with pytest.raises(NotARegularFileError, match="character device"):
        atomic_write(dev, b"x")
    _intact(dev)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(NotARegularFileError, match="FIFO"):
        atomic_write(fifo, b"x")  # never opened: opening a FIFO for writing would block
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    (tmp_path / "d").mkdir()
    with pytest.raises(NotARegularFileError, match="directory"):
        atomic_write(tmp_path / "d", b"x")
    link = tmp_path / "link"
    link.symlink_to(dev)
    with pytest.raises(NotARegularFileError):
        check_target(link)  # a link to a device is refused too
    with pytest.raises(NotARegularFileError, match="empty path"):
        check_target("")
    assert atomic_write(tmp_path / "new" / "f.txt", b"ok").read_bytes() == b"ok"
    assert atomic_write(tmp_path / "new" / "f.txt", b"again").read_bytes() == b"again"
    assert file_kind(tmp_path / "new" / "f.txt") == "a regular file"
    assert file_kind(tmp_path / "absent") is None


def test_sweep_out_on_a_device_exits_2(tmp_path, capsys):
    dev = _device(tmp_path / "null")
    code = main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--out", str(dev)])
    assert code == 2
    assert "character device" in _one_line(capsys)
    _intact(dev)


def test_sweep_store_task_file_on_a_device_is_refused(tmp_path):
    from predinfo_theory.sweeps import demo_task

    grid = {"c": [0.1, 0.2], "sigma": [1.0], "n_steps": [10]}
    res = sweep(demo_task, grid, executor="serial", rng=1, store=tmp_path, progress=False)
    (task,) = [p for p in res.store.glob("task-0000001-*.pkl")]
    task.unlink()
    _device(task)
    with pytest.raises(NotARegularFileError):
        sweep(demo_task, grid, executor="serial", rng=1, store=tmp_path, progress=False)
    _intact(task)


@pytest.mark.parametrize("name", ["results.json", "report.md", "mutations.json"])
def test_check_report_files_on_a_device_exit_2_before_any_work(tmp_path, capsys, name,
                                                                monkeypatch):
    dev = _device(tmp_path / name)
    monkeypatch.setattr(runner, "run_checks", lambda **kw: pytest.fail("work started"))
    code = main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path),
                 "--no-progress"])
    assert code == 2
    line = _one_line(capsys)
    assert "character device" in line and name in line
    _intact(dev)


def test_figure_on_a_device_exits_2(tmp_path, capsys):
    dev = _device(tmp_path / "figures" / "fig2_arena.png")
    code = main(["figure", "fig2", "--quick", "--out", str(tmp_path), "--no-progress"])
    assert code == 2
    assert "fig2_arena.png" in _one_line(capsys)
    _intact(dev)


def test_cached_row_on_a_device_exits_2(tmp_path, capsys):
    from paper_checks.registry import REGISTRY, CheckContext

    runner.load_checks()
    row = runner._row_cache(CheckContext(out_dir=tmp_path, mode="quick"),
                            REGISTRY.specs["eq1"])
    dev = _device(row)
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path),
                 "--no-progress"]) == 2
    assert "character device" in _one_line(capsys)
    _intact(dev)


def test_cached_arrays_on_a_device_are_refused(tmp_path):
    import types

    from paper_checks import cache

    ctx = types.SimpleNamespace(cache_dir=tmp_path, use_cache=True, seed=1)
    cache.cached(ctx, "demo", lambda: {"x": np.arange(2.0)})
    (entry,) = tmp_path.glob("demo-*.npz")
    entry.unlink()
    _device(entry)
    with pytest.raises(NotARegularFileError):
        cache.cached(ctx, "demo", lambda: {"x": np.arange(2.0)})
    _intact(entry)


def test_findings_write_and_results_on_a_device_exit_2(tmp_path, capsys):
    out = tmp_path / "out"
    runner.run_checks(mode="quick", only=["eq1"], out_dir=out, progress=False)
    dev = _device(tmp_path / "README.md")
    assert main(["findings", "--results", str(out), "--write", str(dev)]) == 2
    assert "character device" in _one_line(capsys)
    _intact(dev)
    assert main(["findings", "--results", str(dev)]) == 2
    assert "--results" in _one_line(capsys)
    _intact(dev)


def test_baseline_update_on_a_device_exits_2(tmp_path, capsys):
    dev = _device(tmp_path / "baseline.tsv")
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path / "out"),
                 "--no-progress", "--baseline", str(dev), "--update-baseline"]) == 2
    assert "--baseline" in _one_line(capsys)
    _intact(dev)


def test_mutation_score_on_a_device_is_refused(tmp_path):
    from paper_checks.mutations import SuiteResult, write_score

    dev = _device(tmp_path / "mutations.json")
    with pytest.raises(NotARegularFileError):
        write_score(SuiteResult((), {}, 0.0), tmp_path)
    _intact(dev)
    assert runner._mutation_score(tmp_path) is None  # not read either


def test_a_regular_out_file_is_still_written(tmp_path, capsys):
    target = tmp_path / "res.json"
    target.write_text("old")
    assert main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--out", str(target)]) == 0
    assert json.loads(target.read_text())["task"] == "demo"


def test_report_written_later_on_a_device_is_still_refused(tmp_path):
    """The runner's own writes refuse too (a device made after the command's checks)."""
    dev = _device(tmp_path / "report.md")
    with pytest.raises(NotARegularFileError):
        runner.run_checks(mode="quick", only=["eq1"], out_dir=tmp_path, progress=False)
    _intact(dev)
