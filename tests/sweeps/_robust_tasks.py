"""Sweep tasks for the robustness tests: they record their worker's pid, then block."""

import os
import time


def sleepy(i, rng=None):
    """Write this worker's pid to ``$ROBUST_PID_DIR/<pid>`` and sleep for a minute."""
    d = os.environ["ROBUST_PID_DIR"]
    with open(os.path.join(d, str(os.getpid())), "w") as fh:
        fh.write(str(i))
    time.sleep(60)
    return i
