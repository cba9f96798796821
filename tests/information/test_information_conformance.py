"""Every estimator through every conformance check (see information_conformance.py)."""

import pytest
from information_conformance import CASES, CHECKS


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__.removeprefix("check_"))
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_conformance(case, check):
    check(case)
