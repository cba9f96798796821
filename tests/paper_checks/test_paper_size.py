"""The paper-size check, once, against the committed baseline's ``paper`` column (issue 18).

``predinfo check`` judges every claim at the paper's size (600 000-step runs, every gain and
robot); this test runs that whole check (all items, no cache) and asserts that every status
equals the committed ``paper`` column of ``paper_checks/baseline.tsv``, so that every
paper-size verdict is re-checked on every run of the suite (about 5 min on 2 cores, cold
numba cache included; tests/conftest.py starts it first).  ``PREDINFO_SKIP_PAPER_SIZE=1``
skips it for a quick local iteration.
"""

from __future__ import annotations

import os

import pytest

from paper_checks import baseline, runner

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(os.environ.get("PREDINFO_SKIP_PAPER_SIZE") == "1",
                       reason="PREDINFO_SKIP_PAPER_SIZE=1 is set"),
    pytest.mark.timeout(40 * 60),
]


def test_every_paper_size_status_is_the_committed_one(tmp_path):
    rows = runner.run_checks(mode="paper", out_dir=tmp_path, progress=False,
                             use_cache=False)
    failed = [r.id for r in rows if r.status.value == "failed"]
    assert failed == [], failed
    diffs = baseline.compare(rows, "paper", complete=True)
    assert diffs == [], baseline.render_differences(diffs, "paper")
    assert (tmp_path / "report.md").read_text().count("Mode: **paper size") == 1
