"""The registry fills in what a check need not retype (issue 20 sec. 2): its paper
reference defaults to its item's."""

from __future__ import annotations

import pytest

from paper_checks import registry
from paper_checks.items import ITEMS


@pytest.fixture
def fresh(monkeypatch):
    reg = registry.Registry()
    monkeypatch.setattr(registry, "REGISTRY", reg)
    return reg


def test_a_check_without_paper_ref_gets_its_items(fresh):
    registry.check("eq10.some_new_row")(lambda ctx: None)
    registry.check("eq10.narrow", paper_ref="Eq. (10), first line")(lambda ctx: None)
    assert fresh.specs["eq10.some_new_row"].paper_ref == ITEMS["eq10"].paper_ref
    assert fresh.specs["eq10.narrow"].paper_ref == "Eq. (10), first line"


def test_a_check_of_no_item_must_say_where_it_is(fresh):
    with pytest.raises(ValueError, match="covers no paper item"):
        registry.check("not_an_item.row")
    registry.check("not_an_item.row", paper_ref="beyond the paper")(lambda ctx: None)
    assert fresh.specs["not_an_item.row"].paper_ref == "beyond the paper"


def test_every_registered_check_has_a_reference():
    from paper_checks.runner import load_checks

    specs = load_checks()
    assert specs and all(s.paper_ref for s in specs)
