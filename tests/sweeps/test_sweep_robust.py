"""Sweeps that end badly (issue 11): the parent killed, Ctrl-C, a damaged or changed store.

The first two start a real sweep on a 2-process pool in a child interpreter, wait until
both workers are inside a (minute-long) task, then SIGKILL / SIGINT the parent and check
that the workers are gone within seconds.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
SCRIPT = (
    "import sys; sys.path.insert(0, sys.argv[1]); import _robust_tasks as T; "
    "from predinfo_theory import sweep; "
    "sweep(T.sleepy, {'i': list(range(6))}, executor=2, rng=1, progress=False)"
)


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/status") as fh:
            state = next(line for line in fh if line.startswith("State:"))
    except (FileNotFoundError, StopIteration):
        return False
    return " Z " not in state and "zombie" not in state  # a zombie has exited


def _start(tmp_path):
    env = {**os.environ, "ROBUST_PID_DIR": str(tmp_path)}
    proc = subprocess.Popen([sys.executable, "-c", SCRIPT, str(HERE)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 90  # spawn start-up of 2 workers on a loaded machine
    while len(list(tmp_path.iterdir())) < 2:
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            out, err = proc.communicate()
            pytest.fail(f"sweep did not start its workers: {err.decode()[-2000:]}")
        time.sleep(0.1)
    return proc, [int(p.name) for p in tmp_path.iterdir()]


def _wait_gone(pids, seconds) -> list[int]:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        left = [p for p in pids if _alive(p)]
        if not left:
            return []
        time.sleep(0.1)
    return [p for p in pids if _alive(p)]


@pytest.mark.slow
def test_workers_exit_within_seconds_after_the_parent_is_killed(tmp_path):
    proc, workers = _start(tmp_path)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=10)
    left = _wait_gone(workers, 10)
    for pid in left:  # do not leave them behind, whatever the verdict
        os.kill(pid, signal.SIGKILL)
    assert not left, f"workers {left} still alive 10 s after the parent was killed"


@pytest.mark.slow
def test_ctrl_c_stops_the_sweep_promptly_and_cleanly(tmp_path):
    proc, workers = _start(tmp_path)
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("sweep did not stop within 20 s of Ctrl-C")
    stopped = time.monotonic() - t0
    left = _wait_gone(workers, 10)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert b"KeyboardInterrupt" in err, err.decode()[-2000:]
    assert not left, f"workers {left} still alive after Ctrl-C"
    assert stopped < 20


# ----------------------------------------------------------------- store fault injection
GRID = {"c": [0.1, 0.2, 0.3], "sigma": [1.0], "n_steps": [20]}


def _sweep(tmp_path):
    from predinfo_theory import sweep
    from predinfo_theory.sweeps import demo_task

    return sweep(demo_task, GRID, executor="serial", rng=1, store=tmp_path, progress=False)


def test_a_changed_task_file_is_detected_by_its_checksum(tmp_path):
    import numpy as np

    from predinfo_theory.sweeps import SweepTaskWarning

    first = _sweep(tmp_path)
    victim = sorted(first.store.glob("task-*.pkl"))[1]
    data = bytearray(victim.read_bytes())
    data[-3] ^= 0x01  # one bit inside the pickle: still loads, but the result changed
    victim.write_bytes(bytes(data))
    with pytest.warns(SweepTaskWarning, match=f"{victim.name}.*checksum mismatch"):
        again = _sweep(tmp_path)
    assert (again.n_loaded, again.n_computed) == (2, 1)
    assert victim.with_name(victim.name + ".corrupt").read_bytes() == bytes(data)
    np.testing.assert_array_equal(first.to_array(), again.to_array())


@pytest.mark.parametrize("damage", [b"", b'{"identity": {"fn": "x"', b"\xff\xfe"])
def test_a_damaged_manifest_is_moved_aside_and_rewritten(tmp_path, damage):
    import json

    from predinfo_theory.sweeps import SweepTaskWarning

    first = _sweep(tmp_path)
    manifest = first.store / "manifest.json"
    good = json.loads(manifest.read_text())
    manifest.write_bytes(damage)
    with pytest.warns(SweepTaskWarning, match="manifest.json"):
        again = _sweep(tmp_path)
    assert again.n_loaded == 3          # the finished tasks are kept
    assert json.loads(manifest.read_text()) == good
    assert (first.store / "manifest.json.corrupt").read_bytes() == damage


def test_store_on_a_file_is_refused_before_any_work(tmp_path):
    from predinfo_theory import sweep

    target = tmp_path / "a_file"
    target.write_text("x")
    calls = []

    def task(c, rng=None):
        calls.append(c)
        return c

    with pytest.raises(ValueError, match="store .* is not a directory"):
        sweep(task, {"c": [1, 2]}, executor="serial", rng=1, store=target, progress=False)
    assert calls == []


def test_a_long_axis_is_normalised_and_its_duplicate_named():
    from predinfo_theory.sweeps.driver import _normalise_grid

    vals = [i / 7 for i in range(40_000)]
    axes, coords = _normalise_grid({"c": vals})
    assert axes == ("c",) and coords["c"] == vals
    with pytest.raises(ValueError, match=r"duplicate value 0\.0"):
        _normalise_grid({"c": [*vals, 0.0]})
