"""Write the API reference pages from the packages' ``__all__``.

Every public name gets an autosummary entry (and so its own page generated from its
numpydoc docstring): the top-level names of :mod:`predinfo_theory`, grouped by the module
that defines them (the stub ``__init__.pyi``); the ``__all__`` of each public subpackage
and module (``arena``, ``information``, ``dynamics``, ...), where a function or class
already documented (the same object) is linked rather than documented twice; and the
public names of :mod:`paper_checks`.  ``tests/test_docs.py`` compares the built inventory with
``__all__``, so a name that fails to document fails the suite.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
from pathlib import Path

DATA = ("__version__", "__bibtex__")


def stub_groups() -> dict[str, list[str]]:
    """``{defining module: [top-level names]}`` read from ``predinfo_theory/__init__.pyi``.

    The stub is the one list of the top-level API (lazy_loader reads it too); submodules
    imported there (``from . import arena``) are left out: they have their own pages.
    """
    import predinfo_theory as pt

    stub = ast.parse((Path(pt.__file__).parent / "__init__.pyi").read_text())
    groups: dict[str, list[str]] = {}
    for node in stub.body:
        if isinstance(node, ast.ImportFrom) and node.module:
            for a in node.names:
                groups.setdefault(node.module, []).append(a.asname or a.name)
    return groups


def _title(module) -> str:
    doc = (module.__doc__ or module.__name__).strip().splitlines()[0]
    return doc.rstrip(".")


def _underline(text: str, char: str) -> str:
    return f"{text}\n{char * len(text)}\n"


def public_subpackages() -> list[str]:
    """Public subpackages and modules of predinfo_theory that declare an ``__all__``.

    Subpackages first, then modules, each alphabetically (the order of the pages).
    """
    import predinfo_theory

    pkgs, mods = [], []
    for mod in pkgutil.iter_modules(predinfo_theory.__path__):
        if not mod.name.startswith("_"):
            m = importlib.import_module(f"predinfo_theory.{mod.name}")
            if hasattr(m, "__all__"):
                (pkgs if mod.ispkg else mods).append(mod.name)
    return sorted(pkgs) + sorted(mods)


def _autosummary(names: list[str]) -> str:
    lines = [".. autosummary::", "   :toctree: generated", "   :nosignatures:", ""]
    lines += [f"   {n}" for n in names]
    return "\n".join(lines) + "\n"


def plan() -> dict[str, dict[str, str]]:
    """``{module: {public name: the full name it is documented under}}``.

    A function or class is documented once, where it is first met (the top level, then
    the subpackages and modules in page order); later modules exporting the same object
    link to it.  Data (constants) are documented in every module that exports them.
    """
    import predinfo_theory as pt

    seen: dict[int, str] = {}
    out: dict[str, dict[str, str]] = {"predinfo_theory": {}}
    for names in stub_groups().values():
        for n in names:
            out["predinfo_theory"][n] = f"predinfo_theory.{n}"
            seen[id(getattr(pt, n))] = f"predinfo_theory.{n}"
    for sub in public_subpackages():
        mod = importlib.import_module(f"predinfo_theory.{sub}")
        out[sub] = {}
        for n in mod.__all__:
            obj = getattr(mod, n)
            shareable = callable(obj) or isinstance(obj, type)
            if shareable and id(obj) in seen:
                out[sub][n] = seen[id(obj)]
            else:
                out[sub][n] = f"predinfo_theory.{sub}.{n}"
                if shareable:
                    seen[id(obj)] = out[sub][n]
    return out


def toplevel_page() -> str:
    import predinfo_theory as pt

    groups = stub_groups()
    out = [_underline("predinfo_theory", "="),
           ".. currentmodule:: predinfo_theory\n",
           ".. automodule:: predinfo_theory\n   :no-members:\n",
           "The public names below are importable from the top level "
           "(``import predinfo_theory as pt; pt.fixed_points(1.5)``); the subpackages "
           "and modules have their own pages.\n"]
    for module, names in groups.items():
        mod = importlib.import_module(f"predinfo_theory.{module}")
        out.append(_underline(_title(mod), "-"))
        out.append(f"From ``predinfo_theory.{module}``.\n")
        out.append(_autosummary(names))
    subs = [n for n in pt.__all__ if n not in DATA and
            not any(n in names for names in groups.values())]
    out.append(_underline("Subpackages and package data", "-"))
    out.append("Importable as attributes too (``pt.arena.run``): "
               + ", ".join(f":mod:`predinfo_theory.{n}`" for n in subs) + ".\n")
    for name in DATA:
        value = getattr(pt, name)
        out.append(f".. data:: {name}\n   :type: str\n")
        if name == "__version__":
            out.append(f"   The package version, ``{value!r}`` (the one place it is set).\n")
        else:
            out.append("   The paper's BibTeX entry::\n")
            out.append("\n".join(f"      {line}" for line in value.splitlines()) + "\n")
    return "\n".join(out)


def subpackage_page(name: str, where: dict[str, str]) -> str:
    own = [n for n, full in where.items() if full == f"predinfo_theory.{name}.{n}"]
    shared = [full for n, full in where.items() if n not in own]
    out = [_underline(f"predinfo_theory.{name}", "="),
           f".. automodule:: predinfo_theory.{name}\n   :no-members:\n",
           f".. currentmodule:: predinfo_theory.{name}\n"]
    if own:
        out.append(_autosummary(own))
    if shared:
        refs = ", ".join(f":obj:`~{full}`" for full in shared)
        out.append(f"Also exported here, documented elsewhere: {refs}.\n")
    return "\n".join(out)


def paper_checks_page() -> str:
    import paper_checks

    out = [_underline("paper_checks", "="),
           ".. automodule:: paper_checks\n   :no-members:\n",
           ".. currentmodule:: paper_checks\n",
           _autosummary(list(paper_checks.__all__))]
    return "\n".join(out)


def write(api_dir: Path) -> list[Path]:
    """Write ``index.rst`` and one page per package into ``api_dir``; return the pages."""
    api_dir.mkdir(parents=True, exist_ok=True)
    pages = {"predinfo_theory": toplevel_page()}
    for sub, where in plan().items():
        if sub != "predinfo_theory":
            pages[f"predinfo_theory.{sub}"] = subpackage_page(sub, where)
    pages["paper_checks"] = paper_checks_page()
    index = [_underline("API reference", "="),
             "Generated from the docstrings (numpydoc).  Equation numbers refer to "
             "Ay et al. (2008), see :doc:`../paper`.\n",
             ".. toctree::\n   :maxdepth: 1\n", *[f"   {p}" for p in pages], ""]
    pages["index"] = "\n".join(index)
    written = []
    for stem, text in pages.items():
        path = api_dir / f"{stem}.rst"
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
        written.append(path)
    for old in api_dir.glob("*.rst"):
        if old not in written:
            old.unlink()
    # autosummary writes one stub per entry into generated/ but never removes one: drop
    # the stubs of names that are no longer documented (renamed or moved modules)
    import paper_checks

    current = {full for where in plan().values() for full in where.values()}
    current |= {f"paper_checks.{n}" for n in paper_checks.__all__}
    for stub in (api_dir / "generated").glob("*.rst"):
        if stub.stem not in current:
            stub.unlink()
    return written
