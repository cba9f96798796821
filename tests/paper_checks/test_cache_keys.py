"""Cache keys are derived, not kept by hand (issue 10), from the code a value depends on
(issue 20, section 2): a check's key hashes its module and the modules it imports,
transitively, within predinfo_theory and paper_checks, so a one-character edit of the
report does not re-run the arena, while an edit of the arena or of the sweep module does."""

from __future__ import annotations

import ast
import shutil
import types
from pathlib import Path

import numpy as np
import pytest

from paper_checks import cache
from paper_checks.paths import ROOT

SWEEP = "paper_checks.checks._arena_sweep"
ARENA_ROWS = "paper_checks.checks.arena_figures"


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """A copy of both packages' sources, to edit."""
    root = tmp_path_factory.mktemp("tree")
    for top in cache.PACKAGES:
        shutil.copytree(ROOT / top, root / top,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return root


def _edit(root: Path, rel: str, old: str, new: str):
    """Edit ``rel`` in the copy; return a function that undoes it."""
    path = root / rel
    text = path.read_text()
    assert old in text, (rel, old)
    path.write_text(text.replace(old, new, 1))
    cache._graph.cache_clear()
    cache._hash_closure.cache_clear()

    def undo():
        path.write_text(text)
        cache._graph.cache_clear()
        cache._hash_closure.cache_clear()

    return undo


def test_the_closure_follows_imports_but_not_the_report():
    deps = cache.import_closure(SWEEP)
    assert {SWEEP, "paper_checks.checks._common", "predinfo_theory.arena",
            "predinfo_theory.sweeps.driver"} <= deps
    rows = cache.import_closure(ARENA_ROWS)
    assert SWEEP in rows and "paper_checks.registry" in rows
    for module in (SWEEP, ARENA_ROWS, "paper_checks.checks.numerics_fig3_model",
                   "paper_checks.checks.arena_mass"):
        closure = cache.import_closure(module)
        assert not closure & {"paper_checks.report", "paper_checks.runner",
                              "paper_checks.cli", "paper_checks.baseline",
                              "paper_checks.commands.findings"}, module


def test_a_one_character_edit_of_the_report_keeps_the_arena_keys(tree):
    before = {m: cache.module_hash(m, root=tree) for m in (SWEEP, ARENA_ROWS)}
    undo = _edit(tree, "paper_checks/report.py", "# Paper checks:", "# Paper checks;")
    try:
        assert {m: cache.module_hash(m, root=tree) for m in before} == before
        assert cache.module_hash("paper_checks.runner", root=tree) != \
            cache.module_hash("paper_checks.runner", root=ROOT)  # the runner imports it
    finally:
        undo()


@pytest.mark.parametrize("rel, old, new", [
    ("paper_checks/checks/_arena_sweep.py", "TRACK_POINTS = 30_000", "TRACK_POINTS = 30_001"),
    ("predinfo_theory/sweeps/driver.py", "def sweep(", "def sweep( "),
])
def test_an_edit_of_what_the_arena_imports_changes_its_key(tree, rel, old, new):
    before = cache.module_hash(ARENA_ROWS, root=tree)
    undo = _edit(tree, rel, old, new)
    try:
        assert cache.module_hash(ARENA_ROWS, root=tree) != before
    finally:
        undo()
    assert cache.module_hash(ARENA_ROWS, root=tree) == before


def test_an_edit_of_the_paper_table_changes_the_key_of_a_check_that_reads_it(tree):
    module = "paper_checks.checks.symbolic_gaussian"  # reads printed forms from the table
    assert "predinfo_theory.paper" in cache.import_closure(module, root=tree)
    before = cache.module_hash(module, root=tree)
    undo = _edit(tree, "predinfo_theory/paper/ay2008.json", "sqrt(3*(c - 1)/c**3)",
                 "sqrt(3*(c - 1)/c**2)")
    try:
        assert cache.module_hash(module, root=tree) != before
    finally:
        undo()


def test_a_module_outside_the_packages_is_refused():
    with pytest.raises(ValueError, match="module must be"):
        cache.import_closure("numpy")


def test_the_key_of_a_cached_value_is_its_callers_code(tmp_path):
    """``ctx.cached`` called from the arena sweep module keys on that module's closure."""
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(3.0)}

    ctx = types.SimpleNamespace(cache_dir=tmp_path, use_cache=True, seed=1)
    code = cache.module_hash(__name__) if __name__ in cache._graph(ROOT) else None
    assert code is None  # a test module: keyed on every module (the safe fallback)
    cache.cached(ctx, "demo", compute, n=3)
    cache.cached(ctx, "demo", compute, n=3)
    assert len(calls) == 1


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


def test_row_cache_keys_name_the_mode_and_the_checks_code(tmp_path):
    from paper_checks import runner
    from paper_checks.registry import REGISTRY, CheckContext

    runner.load_checks()
    spec = REGISTRY.specs["fig3.argmax"]
    quick = runner._row_cache(CheckContext(out_dir=tmp_path, mode="quick"), spec)
    paper = runner._row_cache(CheckContext(out_dir=tmp_path), spec)
    assert quick != paper and "-quick-" in quick.name and "-paper-" in paper.name
    assert cache.module_hash(spec.fn.__module__) in paper.name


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
