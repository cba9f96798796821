"""The whole quick paper-check run, as ``predinfo check --quick`` does it.

This is the integration test of the report: every registered quick check runs without
raising (a raised exception is a defect of the check, whereas an honest ``failed`` status
is a finding about the paper), every paper item has a row, and the report files are
complete and consistent.
"""

import json

import pytest

from paper_checks import runner
from paper_checks.items import ITEMS, item_of
from paper_checks.registry import Status


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper_checks")
    rows = runner.run_checks(mode="quick", out_dir=out, progress=False, use_cache=False)
    return out, rows


@pytest.mark.slow
def test_no_check_raises(quick_run):
    _, rows = quick_run
    raised = {r.id: r.observed for r in rows if r.values.get("raised")}
    assert not raised, raised


@pytest.mark.slow
def test_every_item_is_covered_by_a_check(quick_run):
    _, rows = quick_run
    covered = {item_of(r.id) for r in rows if r.source != "paper_checks/items.py"}
    assert set(ITEMS) <= covered, sorted(set(ITEMS) - covered)


@pytest.mark.slow
def test_statuses_are_the_committed_findings(quick_run):
    """Every quick row has the status of paper_checks/baseline.tsv (a changed finding is a
    reviewed edit of that table: ``predinfo check --update-baseline``)."""
    from paper_checks import baseline

    _, rows = quick_run
    diffs = baseline.compare(rows, "quick", complete=True)
    assert not diffs, "\n".join(map(str, diffs))
    assert not [r.id for r in rows if r.status is Status.FAILED]


@pytest.mark.slow
def test_judged_rows_state_their_criterion_and_numbers(quick_run):
    """A row judging the paper (reproduced / not-reproduced / inconclusive /
    approximation) states a tolerance and carries numbers in its observed text; an
    inconclusive row also says what would decide it."""
    import re

    _, rows = quick_run
    for r in rows:
        if r.status in (Status.REPRODUCED, Status.NOT_REPRODUCED, Status.INCONCLUSIVE,
                        Status.APPROXIMATION):
            assert r.tolerance, r.id
            assert re.search(r"\d\.\d", r.observed), r.id
        if r.status is Status.INCONCLUSIVE:
            assert "would decide" in (r.message + r.observed), r.id


@pytest.mark.slow
def test_report_files_agree(quick_run):
    out, rows = quick_run
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] and doc["mode"] == "quick"
    assert [r["id"] for r in doc["checks"]] == [r.id for r in rows]
    md = (out / "report.md").read_text()
    for r in rows:
        assert f"`{r.id}`" in md
        for a in r.artefacts:
            assert (out / a).is_file(), a


@pytest.mark.slow
def test_errata_show_printed_and_corrected_forms(quick_run):
    _, rows = quick_run
    for r in rows:
        if r.status is Status.ERRATUM:
            assert r.claim and r.observed and r.claim != r.observed, r.id
        if r.status is Status.APPROXIMATION:
            assert r.tolerance or r.values, f"{r.id}: approximation without measured error"
