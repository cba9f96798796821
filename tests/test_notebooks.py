"""The teaching notebooks execute from top to bottom (their last cells assert).

Each notebook is kept as a jupytext percent script ``notebooks/NN_name.py`` (the source
that is reviewed and linted) paired with ``notebooks/NN_name.ipynb`` (what Jupyter opens).
The tests check that each pair is in sync and execute the ``.ipynb`` with nbclient,
through ``docs/_ext/nbcache.py``: the executed copy is kept in ``build/executed_notebooks/``
(keyed by the notebook, the package sources and the library versions) and the docs build
(``tests/test_docs.py``) renders the same copy, so a notebook runs once per source state.
``PREDINFO_NB_FRESH=1`` forces a fresh execution.
"""

import sys
from pathlib import Path

import jupytext
import pytest

ROOT = Path(__file__).resolve().parent.parent
NB_DIR = ROOT / "notebooks"
SCRIPTS = sorted(NB_DIR.glob("[0-9][0-9]_*.py"))


def test_there_are_notebooks():
    assert len(SCRIPTS) >= 5, [p.name for p in SCRIPTS]


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_pair_in_sync(script):
    ipynb = script.with_suffix(".ipynb")
    assert ipynb.exists(), f"{ipynb.name} missing: run `jupytext --to ipynb {script.name}`"
    from_script = [c.source.strip() for c in jupytext.read(script).cells]
    from_nb = [c.source.strip() for c in jupytext.read(ipynb).cells]
    assert from_script == from_nb, f"{ipynb.name} out of sync with {script.name}"


@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_executes(script):
    import nbformat

    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    import nbcache

    nb = nbformat.read(nbcache.executed(script.with_suffix(".ipynb"), timeout=300),
                       as_version=4)
    assert all("execution_count" in c and c.execution_count for c in nb.cells
               if c.cell_type == "code" and c.source.strip())
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors


# --- teaching material: front matter, exercises, report badges, changed grids ----------
#
# Every notebook opens with prerequisites, learning objectives, a class time and the
# glossary (docs/glossary.md); has at least three exercises ("### Exercise N") and a
# "## Teacher's key" whose code cells assert the answers (they run with the notebook
# above); and every claim of the paper it states cites its report row as
# [report `row.id`: status], where the status must be the report's (the committed
# findings, paper_checks/baseline.tsv, which `predinfo check` compares every run with).

import re  # noqa: E402

BADGE = re.compile(r"\[report `([^`]+)`: ([a-z-]+)\]")
FRONT_MATTER = ("**Prerequisites.**", "**Learning objectives.**", "**Class time.**",
                "docs/glossary.md")


def _cells(script):
    return jupytext.read(script).cells


def _baseline():
    """The statuses of the default report (``predinfo check``: the paper's size)."""
    rows = {}
    for line in (ROOT / "paper_checks" / "baseline.tsv").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            row_id, _quick, paper = line.split("\t")
            rows[row_id] = paper
    return rows


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_front_matter(script):
    head = "\n".join(c.source for c in _cells(script)[:3] if c.cell_type == "markdown")
    missing = [m for m in FRONT_MATTER if m not in head]
    assert not missing, f"{script.name}: front matter lacks {missing}"
    minutes = re.search(r"\*\*Class time\.\*\*[^0-9]*(\d+)", head)
    assert minutes and 30 <= int(minutes.group(1)) <= 120, script.name


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_exercises_have_a_tested_key(script):
    cells = _cells(script)
    md = "\n".join(c.source for c in cells if c.cell_type == "markdown")
    exercises = re.findall(r"^### Exercise (\d+)", md, flags=re.M)
    assert len(exercises) >= 3, f"{script.name}: {len(exercises)} exercises"
    key = [i for i, c in enumerate(cells) if c.cell_type == "markdown"
           and re.search(r"^## Teacher's key", c.source, flags=re.M)]
    assert key, f"{script.name}: no '## Teacher's key' section"
    key_code = [c.source for c in cells[key[0]:] if c.cell_type == "code"]
    for n in exercises:  # every exercise has an asserted answer in the key
        assert any(f"# Exercise {n}" in s and "assert" in s for s in key_code), (script.name, n)


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_report_badges_match_the_report(script):
    rows = _baseline()
    badges = [b for c in _cells(script) if c.cell_type == "markdown"
              for b in BADGE.findall(c.source)]
    assert badges, f"{script.name} cites no report row"
    wrong = [(i, s, rows.get(i, "<no such row>")) for i, s in badges if rows.get(i) != s]
    assert not wrong, f"{script.name}: cited status differs from the report: {wrong}"


# One size or grid cell per notebook changed (values a student might try): the later
# cells must still run, since they look values up by nearest grid value, not by equality.
CHANGED = {
    "01_sensorimotor_loop": ("N_GAINS = 301", "N_GAINS = 157"),
    "02_gaussian_channel": ("C_GRID = np.array([0.1, 0.3, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95])",
                            "C_GRID = np.array([0.2, 0.45, 0.62, 0.79, 0.86, 0.93])"),
    "03_beyond_the_bifurcation": ("C_SIM = np.linspace(0.5, 2.0, 31) + 0.0125",
                                  "C_SIM = np.linspace(0.5, 2.0, 21) + 0.0125"),
    "04_robot_in_the_arena": ("GAINS = np.array([0.8, 0.9, 1.0, 1.05, 1.075, 1.1, 1.15, 1.3])",
                              "GAINS = np.array([0.81, 0.95, 1.02, 1.07, 1.14, 1.29])"),
    "05_learning_rule": ("SIGMAS = np.array([0.01, 0.03, 0.06, 0.1, 0.2])",
                         "SIGMAS = np.array([0.01, 0.05, 0.08, 0.15])"),
    "06_information_dynamics": ("GAINS = np.array([0.8, 1.0, 1.075, 1.2])",
                                "GAINS = np.array([0.79, 1.01, 1.08, 1.21])"),
    "07_coupled_loop": ("LENGTHS = (1000, 4000, 16000, 64000)", "LENGTHS = (2000, 8000, 32000)"),
}


@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_notebook_runs_with_a_changed_grid(script, tmp_path):
    import nbclient  # noqa: F401  (fails clearly if the notebook extras are missing)

    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    import nbcache

    old, new = CHANGED[script.stem]
    nb = jupytext.read(script)
    hits = [c for c in nb.cells if c.cell_type == "code" and old in c.source]
    assert len(hits) == 1, f"{script.name}: the size line {old!r} occurs {len(hits)} times"
    hits[0].source = hits[0].source.replace(old, new)
    path = tmp_path / f"{script.stem}.ipynb"
    jupytext.write(nb, path)
    nbcache.execute(path, timeout=300)  # raises CellExecutionError if a cell fails
