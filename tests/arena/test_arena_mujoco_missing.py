"""The MuJoCo embodiment where mujoco is not installed (simulated): the package imports,
the MJCF text is built, running names the extra, and the paper_checks rows are skipped with
the reason and left out of the baseline comparison.  Runs with or without mujoco."""

import importlib
import sys

import pytest

_MODS = ("predinfo_theory.arena.mujoco", "predinfo_theory.arena.mujoco.model",
         "predinfo_theory.arena.mujoco.engine", "predinfo_theory.arena.mujoco.run")


@pytest.fixture
def no_mujoco(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco -> ImportError
    for name in _MODS:
        monkeypatch.delitem(sys.modules, name, raising=False)
    yield
    for name in _MODS:  # the next import sees the real state again
        sys.modules.pop(name, None)


def test_package_imports_and_running_names_the_extra(no_mujoco):
    mj = importlib.import_module("predinfo_theory.arena.mujoco")
    assert "<mujoco" in mj.mjcf(n_chains=2)  # the model text needs no mujoco
    with pytest.raises(ImportError, match=r'pip install "predinfo_theory\[mujoco\]"'):
        mj.import_mujoco()
    with pytest.raises(ImportError, match=r'pip install "predinfo_theory\[mujoco\]"'):
        mj.run_mujoco(1.0, 0.06, 10, progress=False)


def test_paper_checks_rows_are_skipped_with_the_reason(no_mujoco, tmp_path):
    from paper_checks import baseline
    from paper_checks.registry import unavailable
    from paper_checks.runner import load_checks, run_checks

    load_checks()
    why = unavailable()
    rows = {"fig3.mujoco.argmax", "fig3.mujoco.coincidence", "fig3.mujoco.agreement",
            "sec4.3.mujoco.mass_residence", "sec4.3.mujoco.mass_decay",
            "sec4.3.mujoco.faster_decay", "fig4.mujoco.trajectories"}
    assert rows <= set(why)
    assert all("mujoco not installed" in why[r] and "[mujoco]" in why[r] for r in rows)
    got = run_checks(mode="quick", only="fig3.mujoco,sec4.3.mujoco,fig4.mujoco", out_dir=tmp_path,
                     progress=False, use_cache=False)
    assert not {r.id for r in got} & rows
    import json

    doc = json.loads((tmp_path / "results.json").read_text())
    assert set(doc["skipped_unavailable"]) == rows
    assert "optional dependency is missing" in (tmp_path / "report.md").read_text()
    # a complete run without the extra does not miss the recorded mujoco rows
    tsv = tmp_path / "b.tsv"
    tsv.write_text("# id\tquick\tpaper\nfig3.mujoco.argmax\treproduced\treproduced\n")
    assert baseline.compare([], "quick", complete=True, path=tsv) == []
    baseline.update([], "quick", complete=True, path=tsv)
    assert baseline.load(tsv)["fig3.mujoco.argmax"]["quick"] == "reproduced"
