"""paper_checks.load_results: results.json as one pandas DataFrame (and read_rows)."""

import json

import pytest

from paper_checks import Status, load_results, read_rows
from paper_checks.runner import run_checks


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    rows = run_checks(mode="quick", only=["eq1", "eq10"], out_dir=out, progress=False,
                      use_cache=False)
    return out, rows


def test_load_results_one_row_per_check(report):
    pd = pytest.importorskip("pandas")
    out, rows = report
    df = load_results(out)                      # the directory ...
    pd.testing.assert_frame_equal(df, load_results(out / "results.json"))  # ... or the file
    assert list(df.index) == [r.id for r in rows]
    assert df.loc["eq10.intermediate", "status"] == "erratum"   # issue 19
    assert list(df.status.cat.categories) == [s.value for s in Status]
    assert {"paper_ref", "kind", "claim", "observed", "tolerance", "source",
            "values"} <= set(df.columns)
    assert df.attrs["mode"] == "quick" and df.attrs["complete"] is True
    assert df.status.value_counts()["verified"] == sum(r.status is Status.VERIFIED
                                                       for r in rows)


def test_read_rows_round_trips(report):
    out, rows = report
    assert read_rows(out) == rows


def test_not_a_results_file_is_a_value_error(tmp_path):
    bad = tmp_path / "results.json"
    bad.write_text(json.dumps({"rows": []}))
    with pytest.raises(ValueError, match="path must be a results.json"):
        read_rows(bad)
