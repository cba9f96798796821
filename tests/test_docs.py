"""The documentation site builds with warnings as errors and documents every public name.

The slow test runs ``sphinx-build -W --keep-going -E -b html docs`` in a subprocess
through ``docs/_ext/sitebuild.py``, which builds once per source state into
``build/docs_site/`` and shares the build with ``tests/test_docs_browser.py`` (the pages in
headless Chromium).  The notebooks it renders come from ``docs/_ext/nbcache.py``, shared
with ``tests/test_notebooks.py``: each notebook is executed once per source state, by
whichever of the two gets to it first.  Its report page is built from a small real run
(``--only`` a few items, a few seconds) through ``$PREDINFO_DOCS_REPORT``, so the test
stays within its budget; a local build shows ``build/paper_checks/`` (or runs the fast
checks into it).  ``PREDINFO_DOCS_FRESH=1`` rebuilds even when the sources are unchanged.
"""

import importlib
import json
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import myst_nb  # noqa: E402,F401  (the docs dependencies are test dependencies)
import numpydoc  # noqa: E402,F401
import pydata_sphinx_theme  # noqa: E402,F401
import reportpage  # noqa: E402
import sitebuild  # noqa: E402
import sphinx  # noqa: E402,F401


def _public_modules() -> list[str]:
    """Public subpackages and modules of predinfo_theory that declare ``__all__``."""
    import pkgutil

    import predinfo_theory as pt

    return [m.name for m in pkgutil.iter_modules(pt.__path__) if not m.name.startswith("_")
            and hasattr(importlib.import_module(f"predinfo_theory.{m.name}"), "__all__")]


def _resolve(full: str):
    parts = full.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        for attr in parts[i:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(full)


def undocumented(documented: set[str]) -> list[str]:
    """Public names (top level, public subpackages and modules, paper_checks) with no
    documented entry: neither under their own full name nor as the same function or
    class documented under another name."""
    import paper_checks
    import predinfo_theory as pt

    objects = {}
    for full in documented:
        if full.startswith(("predinfo_theory.", "paper_checks.")):
            try:
                obj = _resolve(full)
            except (ImportError, AttributeError):
                continue
            if callable(obj) or isinstance(obj, type):
                objects[id(obj)] = full
    wanted = [(f"predinfo_theory.{n}", getattr(pt, n)) for n in pt.__all__]
    wanted += [(f"paper_checks.{n}", getattr(paper_checks, n)) for n in paper_checks.__all__]
    for sub in _public_modules():
        mod = importlib.import_module(f"predinfo_theory.{sub}")
        wanted += [(f"predinfo_theory.{sub}.{n}", getattr(mod, n)) for n in mod.__all__]
    return sorted(full for full, obj in wanted if full not in documented
                  and not ((callable(obj) or isinstance(obj, type)) and id(obj) in objects))


def test_api_pages_cover_the_public_modules():
    import apigen

    assert set(apigen.public_subpackages()) == set(_public_modules())
    assert {"arena", "information", "derivations", "dynamics"} <= set(_public_modules())
    # a documented set with one public name removed is caught
    plan = apigen.plan()
    documented = {full for where in plan.values() for full in where.values()}
    documented |= {f"predinfo_theory.{n}" for n in apigen.DATA}
    documented |= {f"predinfo_theory.{m}" for m in _public_modules()}  # their automodule
    import paper_checks

    documented |= {f"paper_checks.{n}" for n in paper_checks.__all__}
    assert undocumented(documented) == []
    assert undocumented(documented - {"predinfo_theory.arena.Arena"}) == [
        "predinfo_theory.arena.Arena"]


def test_status_legend_defines_every_status():
    from paper_checks.registry import KINDS, Status

    legend = reportpage.status_legend()
    assert set(legend) == {s.value for s in Status}
    assert all(len(text) > 20 for text in legend.values()), legend
    assert set(reportpage.KIND_LEGEND) == set(KINDS)


def test_equation_numbers_in_docstrings_link_to_the_paper_page():
    import eqlinks

    assert eqlinks.link_equations("as in Eq. (10), see eq. 26") == (
        "as in :ref:`Eq. (10) <eq10>`, see :ref:`eq. 26 <eq26>`")
    assert eqlinks.link_equations("eqs. 11-14 hold") == ":ref:`eqs. 11 <eq11>`-14 hold"
    # literals, roles, check ids and numbers beyond the paper's 35 stay as they are
    for text in ["``eq. (10)``", ":math:`eq. (9)`", 'derive("eq10")', "eq. (36)"]:
        assert eqlinks.link_equations(text) == text
    lines = ["", "Summary, eq. (9).", "", ".. math::", "", "   eq. (9)", "", "after eq. (9)"]
    eqlinks._process(None, "function", "f", None, {}, lines)
    assert lines[1] == "Summary, eq. (9)." and lines[5] == "   eq. (9)"
    assert lines[7] == "after :ref:`eq. (9) <eq9>`"
    # doctest blocks are literal: a comment there stays as written
    lines = ["", "Summary.", "", ">>> f(0.5)  # eq. 25", "0.2", "", "see eq. 25"]
    eqlinks._process(None, "function", "f", None, {}, lines)
    assert lines[3:5] == [">>> f(0.5)  # eq. 25", "0.2"]
    assert lines[6] == "see :ref:`eq. 25 <eq25>`"


def test_report_cells_are_inert_markdown():
    # every ASCII punctuation is escaped, so a claim cannot break the table (|), start
    # maths ($), emphasis (*, _), a role ({...}`) or a link ([..](..)).
    text = "I = -1/2 log2(1 - c^2) | $x$ *a* _b_ {ref}`x` [l](u) <b>"
    cell = reportpage.md(text)
    assert "|" not in cell.replace("\\|", "")
    for ch in "|$*_{}`[]()<>^":
        assert cell.count(ch) == cell.count("\\" + ch), ch


@pytest.mark.slow
@pytest.mark.timeout(1500)  # sitebuild's own limit is 900 s; it may wait for another worker
def test_docs_build_with_warnings_as_errors(record_property):
    from sphinx.util.inventory import InventoryFile

    build = sitebuild.build()  # shared with tests/test_docs_browser.py
    record_property("docs_build_seconds", round(build.seconds, 1))
    record_property("docs_build_reused", build.reused)
    out, report = build.html, build.report
    # Sphinx's own messages ("WARNING:", "ERROR:"); kernels log "[IPKernelApp] WARNING |"
    warnings = [line for line in build.stderr.splitlines()
                if re.search(r"(WARNING|ERROR):", line)]
    assert build.returncode == 0 and not warnings, build.stdout[-3000:] + build.stderr[-6000:]

    # every public name has an entry in the built inventory
    with open(out / "objects.inv", "rb") as f:
        inv = InventoryFile.load(f, "", lambda base, uri: uri)
    inv = getattr(inv, "data", inv)  # a dict {role: {name: ...}} (an object in Sphinx >= 9.1)
    documented = {name for role, names in inv.items() if role.startswith("py:")
                  for name in names}
    missing = undocumented(documented)
    assert not missing, missing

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
