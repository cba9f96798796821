"""The verdict vocabulary of judged rows (issue 19, section 1).

May import: paper_checks.
"""

from paper_checks.records import Record, measured
from paper_checks.registry import LEGEND, Status


def test_inconclusive_is_a_status_with_a_meaning():
    assert Status("inconclusive") is Status.INCONCLUSIVE
    assert "would decide" in LEGEND[Status.INCONCLUSIVE]
    assert set(LEGEND) == set(Status)


def test_judged_vocabulary():
    """The statuses of a judged row, from its records (paper_checks.records.measured)."""
    def status(ok, *, consistent=True, decided=True, met=Status.REPRODUCED):
        return measured([Record("criterion", ok, "true")],
                        consistency=[Record("routes agree", consistent, "true")],
                        decided=decided, claim="c", met=met,
                        unmet=Status.NOT_REPRODUCED).status

    assert status(True) is Status.REPRODUCED
    assert status(False) is Status.NOT_REPRODUCED
    # undecided data: inconclusive whatever the criterion said
    assert status(True, decided=False) is Status.INCONCLUSIVE
    assert status(False, decided=False) is Status.INCONCLUSIVE
    # the library contradicting itself wins over everything
    assert status(True, consistent=False, decided=False) is Status.FAILED
    assert status(True, met=Status.APPROXIMATION) is Status.APPROXIMATION
