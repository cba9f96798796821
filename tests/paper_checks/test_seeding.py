"""The checks' one seeding path (issue 20 sec. 4): every random number of a check comes from
a named stream of :class:`~paper_checks.registry.CheckContext` (``rng``, ``stream_seed``,
``seeds``), never from a seed computed by hand."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from paper_checks.registry import CheckContext

CHECKS = Path(__file__).resolve().parents[2] / "paper_checks" / "checks"

#: the hand-made forms the checks used before: a second stream as ``seed + k``, an int drawn
#: from a check's Generator, a SeedSequence or Generator made in a check module
FORBIDDEN = {
    "seed arithmetic": re.compile(r"\bseed\s*[+*]\s*\d"),
    "an int drawn as a seed": re.compile(r"\.integers\(\s*2\s*\*\*\s*(31|32|63|64)"),
    "a SeedSequence made in a check": re.compile(r"SeedSequence\("),
    "a Generator made in a check": re.compile(r"default_rng\(|np\.random\.(seed|normal|rand)"),
}


@pytest.mark.parametrize("path", sorted(CHECKS.glob("*.py")), ids=lambda p: p.name)
def test_the_checks_draw_from_named_streams_only(path):
    text = path.read_text()
    found = [f"{what}: {m.group(0)!r} at line {text[:m.start()].count(chr(10)) + 1}"
             for what, pattern in FORBIDDEN.items() for m in pattern.finditer(text)]
    assert not found, found


def test_named_streams_are_stable_distinct_and_tied_to_the_root_seed(tmp_path):
    ctx = CheckContext(out_dir=tmp_path, mode="quick")
    again = CheckContext(out_dir=tmp_path / "other", mode="paper")
    other_root = CheckContext(out_dir=tmp_path, mode="quick", seed=ctx.seed + 1)

    s = ctx.stream_seed("fig3.experiment")
    assert isinstance(s, int) and 0 <= s < 2**63
    # the int seed is the named stream's first draw: one path, not a second scheme
    assert s == int(ctx.rng("fig3.experiment").integers(2**63))
    # the same name gives the same numbers whatever the mode or the output directory
    assert again.stream_seed("fig3.experiment") == s
    np.testing.assert_array_equal(ctx.rng("eq3").standard_normal(5),
                                  again.rng("eq3").standard_normal(5))
    # a second stream of one computation is a second name, independent of the first
    assert ctx.stream_seed("fig3.experiment.model") != s
    assert other_root.stream_seed("fig3.experiment") != s

    kids = ctx.seeds("sec4.3.non_markovian.permutations", 6)
    assert len(kids) == 6 and all(isinstance(k, np.random.SeedSequence) for k in kids)
    draws = [np.random.default_rng(k).integers(2**63) for k in kids]
    assert len(set(draws)) == 6
    # a prefix of the children is the same whatever n (a row's routes keep their numbers)
    first = ctx.seeds("sec4.3.non_markovian.permutations", 2)
    assert [np.random.default_rng(k).integers(2**63) for k in first] == draws[:2]
