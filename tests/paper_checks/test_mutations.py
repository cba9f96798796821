"""The planted-fault suite: every fault applies to the tree, and every one is caught."""

import pytest

from paper_checks import mutations as M

#: the routes issue 9 requires a fault in (prefix of Fault.route)
REQUIRED_ROUTES = (
    "derivation: loop", "derivation: gaussian", "derivation: gaussian_model",
    "derivation: markov", "derivation: bimodal", "derivation: bimodal_model",
    "derivation: asymptotics", "derivation: learning_rule", "derivation: multichannel",
    "closed form", "fixed points", "transfer operator", "mean field", "simulator",
    "estimator: binned", "estimator: Gaussian", "estimator: KSG", "arena: physics",
    "arena: sensors", "arena: mass scaling", "learning rule", "sweep: seeding",
    "mujoco: physics",  # issue 23
)


def test_at_least_25_faults_cover_every_route():
    assert len(M.FAULTS) >= 25
    names = [f.name for f in M.FAULTS]
    assert len(set(names)) == len(names)
    routes = {f.route for f in M.FAULTS}
    missing = [r for r in REQUIRED_ROUTES if r not in routes]
    assert not missing, missing
    assert all(f.items for f in M.FAULTS)


@pytest.mark.parametrize("fault", M.FAULTS, ids=lambda f: f.name)
def test_fault_snippet_occurs_once(fault, tmp_path):
    path = M.ROOT / fault.path
    assert path.read_text().count(fault.original) == 1, fault.path
    assert fault.original != fault.replacement
    root = tmp_path
    (root / fault.path).parent.mkdir(parents=True)
    (root / fault.path).write_text(path.read_text())
    M.apply_fault(fault, root)
    assert fault.replacement in (root / fault.path).read_text()


def test_apply_fault_is_strict(tmp_path):
    f = M.Fault("x", "test", "a.py", "y = 1", "y = 2", ("eq1",))
    (tmp_path / "a.py").write_text("y = 1\ny = 1\n")
    with pytest.raises(M.FaultError, match="2 times"):
        M.apply_fault(f, tmp_path)
    (tmp_path / "a.py").write_text("z = 1\n")
    with pytest.raises(M.FaultError, match="0 times"):
        M.apply_fault(f, tmp_path)


def test_a_fault_whose_dependency_is_missing_is_left_out(monkeypatch):
    monkeypatch.setitem(__import__("sys").modules, "mujoco", None)
    f = M.Fault("needs mujoco", "test", "a.py", "y = 1", "y = 2", ("fig3.mujoco",),
                ("mujoco",))
    suite = M.run_suite([M.FAULTS[0], f], workers=1)
    assert [r.fault.name for r in suite.results] == [M.FAULTS[0].name]
    assert "mujoco not installed" in suite.left_out["needs mujoco"]
    assert "[left out] needs mujoco" in suite.summary()


def test_judging():
    f = M.FAULTS[0]
    base = {"eq1": "definition", "eq8": "definition"}
    assert M._judge(f, base, dict(base), "", False, 0.0).caught is False
    assert M._judge(f, base, {**base, "eq8": "failed"}, "", False, 0.0).changed == {
        "eq8": ("definition", "failed")}
    assert M._judge(f, base, {}, "run raised: boom", True, 0.0).caught
    assert not M._judge(f, base, {}, "FaultError: stale", False, 0.0).caught


@pytest.mark.slow
@pytest.mark.timeout(1800)  # ~45 faults, each a cold subprocess (numba compiles per copy)
def test_every_planted_fault_is_caught(tmp_path):
    # the suite runs each fault's checks in a subprocess on a copy of the tree, two at a
    # time; about 4 minutes of wall time on 2 free cores
    suite = M.run_suite(workers=2)
    M.write_score(suite, tmp_path)
    missed = [f"{r.fault.name}: {r.error or 'no verdict changed'}" for r in suite.results
              if not r.caught]
    assert not missed, suite.summary()
    assert suite.caught == suite.planted == len(M.FAULTS) - len(suite.left_out)
