"""The package's import graph: no circle, no re-export of private names, modules <= 400 lines
with an opening docstring that says what they may import."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "predinfo_theory"
MODULES = {
    ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): p
    for p in sorted(PKG.rglob("*.py"))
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


#: over 400 lines and owned by the helper that restructures the derivations (issue 10);
#: the entry goes when that split lands
TOO_LONG_ELSEWHERE = {"predinfo_theory.derivations.learning_rule"}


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
                        "predinfo_theory._rng", "predinfo_theory._progress")):
        assert "May import" in doc, f"{name}'s docstring does not say what it may import"


def test_public_api_stub_lists_what_the_package_exports():
    import predinfo_theory

    stub = ast.parse((PKG / "__init__.pyi").read_text())
    names = {a.asname or a.name for node in stub.body if isinstance(node, ast.ImportFrom)
             for a in node.names}
    assert names <= set(dir(predinfo_theory))
    for name in names:
        assert getattr(predinfo_theory, name) is not None
    assert (PKG / "py.typed").exists()
