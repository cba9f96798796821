"""The import graph of both packages (predinfo_theory and paper_checks): no circle, no import
from the library into its checks, no re-export of private names, modules <= 400 lines with
an opening docstring, and every "May import" line true of the module's imports."""

import ast
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "predinfo_theory"
PACKAGES = ("predinfo_theory", "paper_checks")
MODULES = {
    ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): p
    for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))
}


def _is_package(name):
    return MODULES[name].name == "__init__.py"


def _resolve(module, node):
    """Absolute target(s) of an ImportFrom / Import inside the package (others: [])."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names if a.name in MODULES]
    if node.level:
        base = module if _is_package(module) else module.rpartition(".")[0]
        for _ in range(node.level - 1):
            base = base.rpartition(".")[0]
        target = f"{base}.{node.module}" if node.module else base
    else:
        target = node.module or ""
    if target not in MODULES:
        return []
    out = []
    for a in node.names:  # `from pkg import sub` imports the submodule pkg.sub
        sub = f"{target}.{a.name}"
        out.append(sub if sub in MODULES else target)
    return out


def graph():
    edges = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        targets = set()
        for node in ast.walk(tree):  # module-level and deferred (in-function) imports
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                targets.update(_resolve(name, node))
        targets.discard(name)
        # a package's own __init__ is loaded first by its submodules: not an edge back
        edges[name] = {t for t in targets if not (_is_package(t) and name.startswith(t + "."))}
    edges["predinfo_theory"] = set()  # lazy (SPEC 1): imports nothing when loaded
    return edges


def _cycles(edges):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in edges:
        if v not in index:
            visit(v)
    return out


def test_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_circle():
    assert _cycles(graph()) == []


def test_the_library_never_imports_its_checks():
    # paper_checks imports predinfo_theory, never the reverse (deferred imports included)
    wrong = {f"{m} -> {t}" for m, ts in graph().items() if m.startswith("predinfo_theory")
             for t in ts if t.split(".")[0] == "paper_checks"}
    assert not wrong, sorted(wrong)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_reexports_private_names(name):
    tree = ast.parse(MODULES[name].read_text())
    public = set()
    for node in tree.body:
        if (isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__"
                                                  for t in node.targets)):
            public |= {e.value for e in ast.walk(node.value) if isinstance(e, ast.Constant)
                       and isinstance(e.value, str)}
    private = {p for p in public if p.startswith("_") and not p.endswith("__")}
    assert not private, f"{name}.__all__ lists private names {private}"
    if _is_package(name):  # a package's __init__ re-exports: public names only
        private = [a.name for node in tree.body if isinstance(node, ast.ImportFrom)
                   for a in node.names if a.name.startswith("_")]
        assert not private, f"{name} re-exports {private}"
    defined = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    if name != "predinfo_theory":  # only the top level loads lazily (lazy_loader)
        assert "__getattr__" not in defined, f"{name} has a hand-written __getattr__ table"


#: modules allowed over 400 lines (none: the derivations split landed with issue 9)
TOO_LONG_ELSEWHERE: set[str] = set()


@pytest.mark.parametrize("name", sorted(MODULES))
def test_module_size_and_opening_docstring(name):
    text = MODULES[name].read_text()
    if name in TOO_LONG_ELSEWHERE:
        pytest.xfail(reason="derivations are split on another branch")
    assert len(text.splitlines()) <= 400, f"{name} has more than 400 lines"
    doc = ast.get_docstring(ast.parse(text))
    assert doc, f"{name} has no opening docstring"
    if name.startswith(("predinfo_theory.transfer", "predinfo_theory.simulate",
                        "predinfo_theory.learning", "predinfo_theory.sweeps",
                        "predinfo_theory._rng", "predinfo_theory._progress",
                        "predinfo_theory.paper", "predinfo_theory.display",
                        "paper_checks.transcriptions", "paper_checks.items")):
        assert "May import" in doc, f"{name}'s docstring does not say what it may import"


def _imports(name):
    """(modules of both packages, top-level names of the others) that ``name`` imports."""
    tree = ast.parse(MODULES[name].read_text())
    inside, outside = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            outside |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and not node.level:
            outside.add(node.module.split(".")[0])
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            inside.update(_resolve(name, node))
    inside.discard(name)
    return inside, outside - set(PACKAGES) - {"__future__"}


def _may_import(doc):
    """The paragraph of a docstring from "May import" to its end (a blank line)."""
    start = doc.index("May import")
    return doc[start:].split("\n\n")[0]


def _named(name, text):
    """The modules of both packages a "May import" paragraph names (relative ones resolved)."""
    package = name if _is_package(name) else name.rpartition(".")[0]
    out = set()
    for ref in re.findall(r"(?<![\w.])~?(\.+\w[\w.]*|(?:predinfo_theory|paper_checks)[\w.]*)",
                          text):
        ref = ref.lstrip("~").rstrip(".")
        if ref.startswith("."):
            dots = len(ref) - len(ref.lstrip("."))
            base = package
            for _ in range(dots - 1):
                base = base.rpartition(".")[0]
            ref = f"{base}.{ref[dots:]}"
        out.add(ref)
    return out


def _unlisted(name):
    """What ``name`` imports that its "May import" paragraph does not allow."""
    text = _may_import(ast.get_docstring(ast.parse(MODULES[name].read_text())))
    inside, outside = _imports(name)
    package = name if _is_package(name) else name.rpartition(".")[0]
    own = re.search(r"its own (sub)?modules", text) is not None
    named = _named(name, text)
    bad = {m for m in outside
           if m not in sys.stdlib_module_names and not re.search(rf"\b{m}\b", text)}
    for t in inside:  # a package's __init__ may always import its own submodules
        if (own or _is_package(name)) and t.startswith(package + "."):
            continue
        if not any(t == n or t.startswith(n + ".") for n in named):
            bad.add(t)
    return bad


def test_unlisted_finds_an_import_missing_from_the_line(tmp_path, monkeypatch):
    mod = tmp_path / "m.py"
    mod.write_text('"""A module.\n\nMay import: numpy.\n"""\nimport numpy\nimport scipy\n'
                   "import math\nfrom predinfo_theory import _rng\n")
    monkeypatch.setitem(MODULES, "predinfo_theory.m", mod)
    assert _unlisted("predinfo_theory.m") == {"scipy", "predinfo_theory._rng"}


#: modules whose "May import" line is wrong and is being fixed on another branch (issue 20);
#: strict: a fixed line makes its entry fail here until it is removed
MAY_IMPORT_WRONG_ELSEWHERE: set[str] = set()


_WITH_LINE = sorted(n for n, p in MODULES.items()
                    if "May import" in (ast.get_docstring(ast.parse(p.read_text())) or ""))


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason="fixed on another branch"))
    if n in MAY_IMPORT_WRONG_ELSEWHERE else n for n in _WITH_LINE])
def test_may_import_line_is_true(name):
    # the standard library is always allowed; a named package allows its submodules
    assert not _unlisted(name), (f"{name} imports {sorted(_unlisted(name))}, which its "
                                 f"'May import' line does not name")


def test_public_api_stub_lists_what_the_package_exports():
    import predinfo_theory

    stub = ast.parse((PKG / "__init__.pyi").read_text())
    names = {a.asname or a.name for node in stub.body if isinstance(node, ast.ImportFrom)
             for a in node.names}
    assert names <= set(dir(predinfo_theory))
    for name in names:
        assert getattr(predinfo_theory, name) is not None
    assert (PKG / "py.typed").exists()
