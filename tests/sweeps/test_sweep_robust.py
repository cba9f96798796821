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
