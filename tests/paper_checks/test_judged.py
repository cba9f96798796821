"""The verdict vocabulary of judged rows (issue 19, section 1).

May import: paper_checks.
"""

from paper_checks.checks._common import judged
from paper_checks.registry import LEGEND, Status


def test_inconclusive_is_a_status_with_a_meaning():
    assert Status("inconclusive") is Status.INCONCLUSIVE
    assert "would decide" in LEGEND[Status.INCONCLUSIVE]
    assert set(LEGEND) == set(Status)


def test_judged_vocabulary():
    assert judged(True) is Status.REPRODUCED
    assert judged(False) is Status.NOT_REPRODUCED
    # undecided data: inconclusive whatever the criterion said
    assert judged(True, decided=False) is Status.INCONCLUSIVE
    assert judged(False, decided=False) is Status.INCONCLUSIVE
    # the library contradicting itself wins over everything
    assert judged(True, consistent=False, decided=False) is Status.FAILED
    assert judged(True, met=Status.APPROXIMATION) is Status.APPROXIMATION
