"""A long run is acceptable only when it shows progress and stops on Ctrl-C (issue 22).

The fuzz counts a probe that runs into its soft limit as OK only for a call with a
``progress`` bar; this test checks the premise with a real SIGINT: a long
``map_statistics`` run shows its bar on stderr and, interrupted, exits within seconds.
"""

import os
import signal
import subprocess
import sys
import time

import pytest

SCRIPT = """
import predinfo_theory as P
print("started", flush=True)
P.map_statistics(0.9, 0.06, 10**9, rng=1, progress=True)
"""


@pytest.mark.slow
@pytest.mark.skipif(os.name != "posix", reason="SIGINT to a child process")
def test_long_run_shows_progress_and_stops_on_sigint(tmp_path):
    err = tmp_path / "stderr.txt"
    with open(err, "w") as fh:
        proc = subprocess.Popen([sys.executable, "-c", SCRIPT], stdout=subprocess.PIPE,
                                stderr=fh, text=True)
        try:
            assert proc.stdout.readline().strip() == "started"
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and "it/s" not in err.read_text() \
                    and "step" not in err.read_text():
                time.sleep(0.2)
            shown = err.read_text()
            assert "step" in shown, f"no progress bar on stderr: {shown[-300:]!r}"
            sent = time.monotonic()
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=10)
            stopped = time.monotonic() - sent
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    assert proc.returncode != 0
    assert "KeyboardInterrupt" in err.read_text()
    assert stopped < 3.0, f"took {stopped:.2f} s to stop after SIGINT"
