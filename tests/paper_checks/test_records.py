"""Measurement records and their one formatter (issue 20 sec. 2): a row's status, observed
text, tolerance and values come from the same objects."""

from __future__ import annotations

import math

import pytest

from paper_checks.records import Record, failing, measured, observed_text, tolerance_text
from paper_checks.registry import Status


@pytest.mark.parametrize("criterion, limit, inside, outside", [
    ("abs<", 0.1, -0.05, -0.1),      # strict: the limit itself fails
    ("<", 1.0, 0.5, 1.0),
    ("<=", 1.0, 1.0, 1.01),
    (">", 1e-3, 0.2, 1e-3),
    (">=", 2, 2, 1),
    ("in", (0.2, 0.4), 0.4, 0.41),   # inclusive
])
def test_each_criterion_holds_inside_and_fails_outside(criterion, limit, inside, outside):
    assert Record("x", inside, criterion, limit).holds is True
    assert Record("x", outside, criterion, limit).holds is False


def test_nan_never_holds_and_unjudged_records_are_neither():
    assert Record("x", math.nan, "abs<", 1.0).holds is False
    assert Record("x", math.nan, ">", 0.0).holds is False
    assert Record("x", 3.0).holds is None
    assert Record("ok", True, "true").holds is True
    assert Record("ok", False, "true").holds is False


@pytest.mark.parametrize("kw, match", [
    (dict(criterion="~", limit=1.0), "criterion must be one of"),
    (dict(criterion="<"), "needs a limit"),
    (dict(criterion=None, limit=1.0), "takes no limit"),
    (dict(criterion="true", limit=1.0), "takes no limit"),
    (dict(criterion="in", limit=1.0), r"needs limit=\(lo, hi\)"),
])
def test_a_malformed_record_is_refused(kw, match):
    with pytest.raises(ValueError, match=match):
        Record("x", 0.5, **kw)


def test_render_marks_failures_and_lists_groups_once():
    a = Record("var - 1", 0.012, "abs<", 0.01, fmt="+.3f", group="c=0.3")
    b = Record("lag-1", 0.3, "in", (0.29, 0.31), fmt=".2f", group="c=0.3")
    c = Record("nonlinearity", -0.098, fmt="+.3f", group="c=0.9")
    assert a.render() == "var - 1 = +0.012 (|.| < 0.010) NOT MET"
    assert observed_text([a, b, c]) == ("c=0.3: var - 1 = +0.012 (|.| < 0.010) NOT MET, "
                                        "lag-1 = 0.30 (in [0.29, 0.31]); "
                                        "c=0.9: nonlinearity = -0.098")
    assert failing([a, b, c]) == [a]


def test_tolerance_says_each_basis_once():
    recs = [Record("a", 0.0, "abs<", 0.1, basis="5 sd"), Record("b", 0.0, "abs<", 0.2,
                                                               basis="5 sd"),
            Record("p", 0.5, ">", 1e-3, basis="KS test"), Record("d", 1.0, "<", 2.0)]
    assert tolerance_text(recs) == "5 sd; KS test (> 0.001); d < 2"


def test_measured_row_status_observed_and_values_come_from_the_records():
    good = [Record("err", 0.001, "abs<", 0.01, key="err"), Record("info", 2.0, key="n")]
    row = measured(good, claim="claim", preface="set-up", met=Status.VERIFIED)
    assert row.status is Status.VERIFIED
    assert row.observed == "set-up: err = 0.001 (|.| < 0.01); info = 2"
    assert row.values == {"err": 0.001, "n": 2.0}
    # the same row with one record moved past its limit: the status follows
    bad = [Record("err", 0.02, "abs<", 0.01, key="err"), good[1]]
    assert measured(bad, claim="claim", met=Status.REPRODUCED,
                    unmet=Status.NOT_REPRODUCED).status is Status.NOT_REPRODUCED
    assert measured(bad, claim="claim").status is Status.FAILED


def test_a_row_needs_a_judged_record_and_distinct_keys():
    with pytest.raises(ValueError, match="at least one judged record"):
        measured([Record("info", 1.0)], claim="c")
    with pytest.raises(ValueError, match="two records have the key"):
        measured([Record("a", 1.0, "<", 2.0, key="k"), Record("b", 1.0, key="k")], claim="c")


def test_consistency_records_fail_the_row_and_undecided_rows_are_inconclusive():
    crit = [Record("drop", 0.3, ">", 0.0)]
    routes_ok = [Record("route gap", 1e-9, "abs<", 1e-6)]
    routes_bad = [Record("route gap", 1e-3, "abs<", 1e-6)]
    kw = dict(claim="c", met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED)
    assert measured(crit, consistency=routes_ok, **kw).status is Status.REPRODUCED
    row = measured(crit, consistency=routes_bad, **kw)
    assert row.status is Status.FAILED and row.observed.endswith(
        "library routes: route gap = 0.001 (|.| < 1e-06) NOT MET")
    # a library fault is a failure even where the data would not decide the claim
    assert measured(crit, consistency=routes_bad, decided=False, **kw).status is Status.FAILED
    assert measured(crit, consistency=routes_ok, decided=False,
                    **kw).status is Status.INCONCLUSIVE


def test_a_derivation_row_takes_its_measured_evidence_as_records():
    from paper_checks.checks._derived import derivation_row
    from predinfo_theory.derivations import derive

    d = derive("eq10")
    ok = derivation_row(d, "claim", records=[Record("code vs printed", 1e-15, "abs<", 1e-12,
                                                    key="err")])
    bad = derivation_row(d, "claim", records=[Record("code vs printed", 1e-3, "abs<", 1e-12,
                                                     key="err")])
    assert ok.values["err"] == 1e-15 and "code vs printed = 1e-15 (|.| < 1e-12)" in ok.observed
    assert "code vs printed" in ok.tolerance
    assert ok.status is not Status.FAILED and bad.status is Status.FAILED


@pytest.mark.parametrize("criterion, limit, inside, outside", [
    ("abs<=", 0.1, -0.1, 0.11),
    ("abs>", 0.1, -0.2, 0.1),
    ("==", 16, 16, 15),
])
def test_the_absolute_and_equality_criteria(criterion, limit, inside, outside):
    assert Record("x", inside, criterion, limit).holds is True
    assert Record("x", outside, criterion, limit).holds is False


def test_none_values_numpy_bools_and_units_render_cleanly():
    import numpy as np

    missing = Record("crossing", None, "<", 1.2)
    assert missing.holds is False and missing.render() == "crossing = none (< 1.2) NOT MET"
    flag = Record("converged", np.bool_(True), "true", key="conv")
    assert flag.holds is True and measured([flag], claim="c").values == {"conv": True}
    band = Record("extra - 1", 0.002, "in", (-0.06, 0.06), unit=" bit", fmt="+.3f")
    assert band.render() == "extra - 1 = +0.002 bit (in [-0.060, 0.060 bit])"
    wide = Record("tol", 0.02, "<", 0.05, fmt=".4f", limit_fmt=".2g")
    assert wide.render() == "tol = 0.0200 (< 0.05)"
