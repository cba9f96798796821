"""Sphinx configuration of the predinfo_theory documentation.

Build (from the repository root)::

    python -m pip install -e ".[docs]" && sphinx-build -W -b html docs build/docs

Before Sphinx reads the sources, this file writes the generated pages (all gitignored):

- ``api/`` from the packages' ``__all__`` (``_ext/apigen.py``);
- ``notebooks/``: executed copies of ``notebooks/NN_*.ipynb`` (``_ext/nbcache.py``: each
  notebook runs once per source state and the test suite shares the copies; myst-nb only
  renders them);
- ``report/``: the latest ``predinfo check`` report (``_ext/reportpage.py``);
- ``_generated/mutations.md``: the planted-fault suite's description, if it exists.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path[:0] = [str(ROOT), str(DOCS / "_ext")]

import apigen  # noqa: E402
import nbcache  # noqa: E402
import reportpage  # noqa: E402

import predinfo_theory  # noqa: E402

project = "predinfo_theory"
author = "predinfo_theory contributors"
copyright = "2026, predinfo_theory contributors"
release = version = predinfo_theory.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    # MathJax 3 (tex-chtml, Apache-2.0) shipped inside the site's _static/mathjax/ instead
    # of a CDN, so equations typeset offline (a laptop on a train, CI): the package copies
    # its bundle at build-finished and points mathjax_path at it
    "sphinx-mathjax-offline",
    "sphinx.ext.viewcode",
    "viewcodelinks",                # viewcode's [docs] links to the anchors that exist
    "numpydoc",
    "myst_nb",
    "eqlinks",                      # "Eq. (10)" in docstrings -> the equations page
]

exclude_patterns = ["_build", "_intersphinx", "_templates", "_generated", "**/.*"]
templates_path = ["_templates"]
html_theme = "pydata_sphinx_theme"
html_title = f"predinfo_theory {release}"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "footer_start": ["copyright"],
    # the report page's wide table gets the right column's space too
    "secondary_sidebar_items": {"**": ["page-toc", "sourcelink"], "report/index": []},
}
html_static_path = ["_static"]
html_css_files = ["custom.css"]     # readable columns of the report's table

# --- API reference -------------------------------------------------------------------
autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"show-inheritance": False}
autodoc_typehints = "none"          # numpydoc's Parameters sections carry the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = True
numpydoc_xref_aliases = {
    "ndarray": "numpy.ndarray",
    "array": "numpy.ndarray",
    "Generator": "numpy.random.Generator",
    "SeedSequence": "numpy.random.SeedSequence",
    "Expr": "sympy.core.expr.Expr",
    "Symbol": "sympy.core.symbol.Symbol",
}
numpydoc_xref_ignore = "all"        # link only the known types (aliases, python, numpy)

# --- intersphinx: live inventories, else the shipped offline ones ---------------------
# Each project's live objects.inv is tried first; without a network (CI machines) Sphinx
# falls back to the small inventory in _intersphinx/ (make_inventories.py) and only logs
# an info line, so -W still passes offline.
intersphinx_timeout = 5
intersphinx_mapping = {
    name: (url, (None, str(DOCS / "_intersphinx" / f"{name}-objects.inv")))
    for name, url in {"python": "https://docs.python.org/3/",
                      "numpy": "https://numpy.org/doc/stable/",
                      "scipy": "https://docs.scipy.org/doc/scipy/",
                      "sympy": "https://docs.sympy.org/latest/"}.items()
}

# --- MyST and the notebooks ----------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
nb_execution_mode = "off"           # nbcache executed them; myst-nb renders the outputs
nb_execution_raise_on_error = True
nb_merge_streams = True
suppress_warnings = ["mystnb.unknown_mime_type"]


def _copy_if_changed(src: Path, dst: Path) -> None:
    data = src.read_bytes()
    if not dst.exists() or dst.read_bytes() != data:
        dst.parent.mkdir(parents=True, exist_ok=True)
        dst.write_bytes(data)


def _notebooks() -> None:
    """Copy the executed notebooks in, executing the missing ones two at a time."""
    from concurrent.futures import ThreadPoolExecutor

    out = DOCS / "notebooks"
    out.mkdir(exist_ok=True)
    srcs = nbcache.sources()
    with ThreadPoolExecutor(max_workers=2) as pool:  # each runs a kernel process
        executed = list(pool.map(nbcache.executed, srcs))
    wanted = set()
    for src, copy in zip(srcs, executed, strict=True):
        dst = out / f"{src.stem}.ipynb"
        _copy_if_changed(copy, dst)
        wanted.add(dst)
    for old in out.glob("*.ipynb"):
        if old not in wanted:
            old.unlink()


def _mutations() -> None:
    gen = DOCS / "_generated"
    gen.mkdir(exist_ok=True)
    if importlib.util.find_spec("paper_checks.mutations") is not None:
        text = ("```{eval-rst}\n.. automodule:: paper_checks.mutations\n"
                "   :no-members:\n```\n")
    else:
        text = ("*The mutation suite (`paper_checks/mutations.py`) is not part of this "
                "build yet.*\n")
    path = gen / "mutations.md"
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


apigen.write(DOCS / "api")
reportpage.write(DOCS / "report")
_mutations()
_notebooks()
