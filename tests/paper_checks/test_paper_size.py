"""The paper-size check, once, against the committed baseline's ``paper`` column (issue 18).

``predinfo check`` judges every claim at the paper's size (600 000-step runs, every gain and
robot); this test runs that whole check (all items, no cache) and asserts that every status
equals the committed ``paper`` column of ``paper_checks/baseline.tsv``, so that every
paper-size verdict is re-checked.  It is skipped unless ``PREDINFO_PAPER_SIZE_TEST=1``: the
lead turns it on once the compiled kernels make the run fit the suite's budget.
"""

from __future__ import annotations

import os

import pytest

from paper_checks import baseline, runner

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(os.environ.get("PREDINFO_PAPER_SIZE_TEST") != "1",
                       reason="the paper-size check runs only with "
                       "PREDINFO_PAPER_SIZE_TEST=1 (about 80 min before the kernels)"),
    pytest.mark.timeout(3 * 3600),
]


def test_every_paper_size_status_is_the_committed_one(tmp_path):
    rows = runner.run_checks(mode="paper", out_dir=tmp_path, progress=False,
                             use_cache=False)
    failed = [r.id for r in rows if r.status.value == "failed"]
    assert failed == [], failed
    diffs = baseline.compare(rows, "paper", complete=True)
    assert diffs == [], baseline.render_differences(diffs, "paper")
    assert (tmp_path / "report.md").read_text().count("Mode: **paper size") == 1
