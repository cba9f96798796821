"""The documentation site builds with warnings as errors and documents every public name.

The slow test runs ``sphinx-build -W -b html docs <tmp>`` in a subprocess.  The notebooks
it renders come from ``docs/_ext/nbcache.py``, shared with ``tests/test_notebooks.py``:
each notebook is executed once per source state, by whichever of the two gets to it
first.  Its report page is built from a small real run (``--only`` a few items, a few
seconds) through ``$PREDINFO_DOCS_REPORT``, so the test stays within its budget; a local
build shows ``build/paper_checks/`` (or runs the fast checks into it).
"""

import importlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import reportpage  # noqa: E402

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")
pytest.importorskip("numpydoc")
pytest.importorskip("pydata_sphinx_theme")


def public_names() -> set[str]:
    """Every public name: predinfo_theory.__all__, its subpackages' and paper_checks'."""
    import paper_checks
    import predinfo_theory as pt

    names = {f"predinfo_theory.{n}" for n in pt.__all__}
    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    import apigen

    for sub in apigen.public_subpackages():
        mod = importlib.import_module(f"predinfo_theory.{sub}")
        for n in mod.__all__:
            same_as_top = n in pt._API and getattr(pt, n) is getattr(mod, n)
            names.add(f"predinfo_theory.{n}" if same_as_top else f"predinfo_theory.{sub}.{n}")
    names |= {f"paper_checks.{n}" for n in paper_checks.__all__}
    return names


def test_public_subpackages_are_found():
    import apigen

    assert {"arena", "information", "derivations"} <= set(apigen.public_subpackages())


def test_status_legend_defines_every_status():
    from paper_checks.registry import KINDS, Status

    legend = reportpage.status_legend()
    assert set(legend) == {s.value for s in Status}
    assert all(len(text) > 20 for text in legend.values()), legend
    assert set(reportpage.KIND_LEGEND) == set(KINDS)


def test_report_cells_are_inert_markdown():
    # every ASCII punctuation is escaped, so a claim cannot break the table (|), start
    # maths ($), emphasis (*, _), a role ({...}`) or a link ([..](..)).
    text = "I = -1/2 log2(1 - c^2) | $x$ *a* _b_ {ref}`x` [l](u) <b>"
    cell = reportpage.md(text)
    assert "|" not in cell.replace("\\|", "")
    for ch in "|$*_{}`[]()<>^":
        assert cell.count(ch) == cell.count("\\" + ch), ch


@pytest.mark.slow
def test_docs_build_with_warnings_as_errors(tmp_path):
    from sphinx.util.inventory import InventoryFile

    from paper_checks.runner import run_checks

    report = tmp_path / "report"
    run_checks(only=["eq9", "eq10", "A.2", "fig2"], out_dir=report, progress=False)
    out = tmp_path / "html"
    env = {**os.environ, "PREDINFO_DOCS_REPORT": str(report), "PYTHONPATH": str(ROOT)
           + os.pathsep + os.environ.get("PYTHONPATH", "")}
    r = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-E", "-q",
                        "-b", "html", "-d", str(tmp_path / "doctrees"), str(ROOT / "docs"),
                        str(out)], capture_output=True, text=True, env=env, cwd=ROOT,
                       timeout=900)
    warnings = [line for line in r.stderr.splitlines() if "WARNING" in line or "ERROR" in line]
    assert r.returncode == 0 and not warnings, r.stdout[-3000:] + r.stderr[-6000:]

    # every public name has an entry in the built inventory
    with open(out / "objects.inv", "rb") as f:
        inv = InventoryFile.load(f, "", lambda base, uri: uri)
    inv = getattr(inv, "data", inv)  # a dict {role: {name: ...}} (an object in Sphinx >= 9.1)
    documented = {name for role, names in inv.items() if role.startswith("py:")
                  for name in names}
    missing = public_names() - documented
    assert not missing, sorted(missing)

    # the notebooks are rendered executed, with their figures
    import nbcache

    for src in nbcache.sources():
        page = (out / "notebooks" / f"{src.stem}.html").read_text()
        assert "<img" in page, f"{src.stem}: no figure rendered"
    # the report page shows the run's rows, its figure and the whole legend
    page = (out / "report" / "index.html").read_text()
    rows = json.loads((report / "results.json").read_text())["checks"]
    assert all(f"<code class=\"docutils literal notranslate\"><span class=\"pre\">{r['id']}"
               in page for r in rows)
    assert "fig2_arena.png" in page and (out / "_images" / "fig2_arena.png").exists()
    for status in reportpage.status_legend():
        assert status in page
