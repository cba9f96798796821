"""Package-wide rules: public API resolves, no global numpy random state, ruff-clean."""

import ast
import importlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import predinfo_theory

ROOT = Path(__file__).resolve().parent.parent
SOURCES = [p for top in ("predinfo_theory", "paper_checks", "benchmarks", "notebooks")
           for p in sorted((ROOT / top).rglob("*.py"))]

# Constructors of explicit generators are fine; everything else on np.random uses
# the hidden global state (np.random.seed, np.random.normal, np.random.rand, ...).
ALLOWED = {"default_rng", "Generator", "SeedSequence", "BitGenerator", "PCG64",
           "PCG64DXSM", "Philox", "SFC64", "MT19937"}


def _global_random_uses(tree: ast.AST) -> list[str]:
    bad = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr not in ALLOWED:
            v = node.value
            if (isinstance(v, ast.Attribute) and v.attr == "random"
                    and isinstance(v.value, ast.Name) and v.value.id in {"np", "numpy"}):
                bad.append(f"line {node.lineno}: np.random.{node.attr}")
        if isinstance(node, ast.ImportFrom) and node.module == "numpy.random":
            bad += [f"line {node.lineno}: from numpy.random import {a.name}"
                    for a in node.names if a.name not in ALLOWED]
        if isinstance(node, ast.Import):
            bad += [f"line {node.lineno}: import random" for a in node.names
                    if a.name == "random"]
    return bad


def test_detector_catches_global_state():
    code = "import numpy as np\nnp.random.seed(1)\nx = np.random.normal()\n"
    assert len(_global_random_uses(ast.parse(code))) == 2
    assert _global_random_uses(ast.parse("rng = np.random.default_rng(1)")) == []


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_global_numpy_random_state(path):
    uses = _global_random_uses(ast.parse(path.read_text(), filename=str(path)))
    assert not uses, f"{path.name} uses numpy's global random state: {uses}"


def test_public_api_resolves():
    modules = {"arena", "derivations", "exceptions", "information", "learning", "paper",
               "plotting",
               "simulate", "sweeps", "testing", "transfer"}
    for name in set(predinfo_theory.__all__) - {"__version__", "__bibtex__"} - modules:
        assert callable(getattr(predinfo_theory, name)), name
    assert importlib.import_module("predinfo_theory.arena").run


def test_unknown_attribute_raises():
    with pytest.raises(AttributeError):
        predinfo_theory.no_such_name  # noqa: B018


def test_import_is_light():
    code = ("import sys, predinfo_theory; "
            "assert 'sympy' not in sys.modules and 'scipy' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_ruff_clean():  # ruff is a test dependency (pyproject [test])
    ruff = shutil.which("ruff") or str(Path(sys.executable).with_name("ruff"))
    r = subprocess.run([ruff, "check", "--no-cache", str(ROOT)], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_sweep_stays_the_function_after_its_module_is_imported():
    import predinfo_theory.sweeps  # binds the submodule on the package

    assert callable(predinfo_theory.sweep)
    assert predinfo_theory.sweep is predinfo_theory.sweeps.sweep
