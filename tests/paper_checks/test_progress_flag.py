"""``predinfo check --no-progress`` writes no progress bar, not even from inside a check.

The bars of the long calls appear only after a few seconds (:data:`_progress.DELAY`), so
a check whose calls happen to be quick would pass by luck: the child interpreter sets the
delay to 0 before running ``python -m paper_checks``, so any bar that is not turned off
is written.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RUN = (
    "import runpy, sys; import predinfo_theory._progress as p; "
    "p.progress_bar.__kwdefaults__['delay'] = 0.0; "
    "sys.argv = ['paper_checks', *sys.argv[1:]]; "
    "runpy.run_module('paper_checks', run_name='__main__')"
)


@pytest.mark.slow
def test_fig3_model_writes_no_bar_under_no_progress(tmp_path):
    # regression: fig3.model's sweep tasks (binned_run_task) ran map_statistics with its
    # default progress=True, so its bars were written under --no-progress
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}
    out = subprocess.run([sys.executable, "-c", RUN, "check", "--quick", "--only", "fig3.model",
                          "--no-progress", "--no-cache", "--out", str(tmp_path)],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    assert "fig3.model" in out.stdout
    for mark in ("map_statistics", "step/s", "it/s", "task/s", "%|"):
        assert mark not in out.stderr, out.stderr[-2000:]
