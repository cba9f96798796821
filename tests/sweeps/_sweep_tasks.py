"""Module-level sweep tasks for tests/test_sweep.py (importable by spawned workers).

Spawned process-pool workers inherit the parent's ``sys.path`` (which holds ``tests/``
under pytest), so they can unpickle these functions by reference.
"""

import os
import time
import uuid
from pathlib import Path


def draw(i, scale=1.0, rng=None):
    """Two draws of the task's stream, as a dict of numbers."""
    return {"i": float(i), "u": scale * float(rng.random()), "z": float(rng.standard_normal())}


def slow_reverse(i, n, rng=None):
    """Sleep inversely to the grid index (the last task finishes first)."""
    time.sleep(0.04 * (n - i))
    return float(rng.random())


def marked(i, marker_dir, delay, rng=None):
    """Leave a marker file ``<i>-<pid>-<uuid>`` (one per call), wait, draw."""
    Path(marker_dir, f"{i}-{os.getpid()}-{uuid.uuid4().hex}").touch()
    time.sleep(delay)
    return float(rng.standard_normal())


def flaky(i, flag, at, rng=None):
    """Raise ValueError at index ``at`` while the file ``flag`` exists."""
    if i == at and Path(flag).exists():
        raise ValueError(f"boom at i={i}")
    return float(rng.random())


def interrupting(i, flag, at, rng=None):
    """Raise KeyboardInterrupt (a simulated Ctrl-C) at index ``at`` while ``flag`` exists."""
    if i == at and Path(flag).exists():
        raise KeyboardInterrupt
    return float(rng.random())
