"""Cache keys are derived, not kept by hand: a change of the code a cached value depends on,
or of the run's seed, gives a new key; no check passes a hand-kept version (issue 10)."""

from __future__ import annotations

import ast
import types
from pathlib import Path

import numpy as np
import pytest

from paper_checks import cache
from paper_checks.paths import ROOT

#: what the arena sweep (``arena.fig3_sweep``) passes as its parameters in fast mode
SWEEP = dict(gains=[0.7, 1.0, 1.3], n_steps=12_000, n_robots=3, sigma=0.06, seed=1,
             n_blocks=1)


@pytest.fixture
def tree(tmp_path, monkeypatch):
    """A stand-in source tree (package and paper_checks) that ``source_hash`` reads."""
    for rel in ("predinfo_theory/arena/robot.py", "paper_checks/checks/_arena_sweep.py"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(f"# {rel}\nBODY_MASS = 6.4\n")
    monkeypatch.setattr(cache, "ROOT", tmp_path)
    cache.source_hash.cache_clear()
    yield tmp_path
    cache.source_hash.cache_clear()  # the real tree's hash again for later tests


def _sweep_key(seed=None):
    cache.source_hash.cache_clear()
    return cache._key("arena.fig3_sweep", SWEEP, seed)


@pytest.mark.parametrize("dependency", ["predinfo_theory/arena/robot.py",
                                        "paper_checks/checks/_arena_sweep.py"])
def test_a_change_of_the_code_changes_the_key(tree, dependency):
    before = _sweep_key()
    assert _sweep_key() == before  # unchanged code: the same entry
    path = tree / dependency
    path.write_text(path.read_text().replace("6.4", "64.0"))
    assert _sweep_key() != before


def test_a_new_module_changes_the_key(tree):
    before = _sweep_key()
    (tree / "predinfo_theory" / "arena" / "contact.py").write_text("K = 1\n")
    assert _sweep_key() != before


def test_the_seed_is_part_of_the_key(tmp_path):
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(3.0)}

    for seed in (1, 2, 1):
        ctx = types.SimpleNamespace(cache_dir=tmp_path, use_cache=True, seed=seed)
        cache.cached(ctx, "demo", compute, n=3)
    assert len(calls) == 2  # seed 1 again is a hit
    assert len(list(tmp_path.glob("demo-*.npz"))) == 2


def _cached_calls():
    """Every ``<ctx>.cached(...)`` call in the check modules, with its file."""
    for path in sorted((ROOT / "paper_checks" / "checks").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr == "cached"):
                yield Path(path).name, node


def test_no_check_keeps_a_cache_version_by_hand():
    calls = list(_cached_calls())
    assert len(calls) >= 8  # the scan sees the cached checks
    versions = [(name, node.lineno) for name, node in calls
                if any(k.arg in ("v", "version") for k in node.keywords)]
    assert versions == []
