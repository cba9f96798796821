"""The teaching notebooks execute from top to bottom (their last cells assert).

Each notebook is kept as a jupytext percent script ``notebooks/NN_name.py`` (the source
that is reviewed and linted) paired with ``notebooks/NN_name.ipynb`` (what Jupyter opens).
The tests check that each pair is in sync and execute the ``.ipynb`` with nbclient.
"""

from pathlib import Path

import jupytext
import nbclient
import pytest

NB_DIR = Path(__file__).resolve().parent.parent / "notebooks"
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
def test_notebook_executes(script, tmp_path):
    import nbformat

    nb = nbformat.read(script.with_suffix(".ipynb"), as_version=4)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
