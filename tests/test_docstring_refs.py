"""Every Sphinx cross-reference in the sources of both packages points at something that
exists: each ``:mod:``, ``:func:``, ``:class:``, ``:meth:``, ``:attr:``, ``:data:``,
``:exc:``, ``:obj:`` target resolves, by the python domain's rules, against the imported
packages (the docs build is not nitpicky, so a stale target would only render as plain
text).  Issue 20 §4."""

import builtins
import importlib
import inspect
import re
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("predinfo_theory", "paper_checks")
MODULES = {
    ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): p
    for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))
}
ROLE = re.compile(r":(mod|func|class|meth|attr|data|exc|obj|const):`([^`]+)`")


@cache
def _module(name):
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


def _instance_attribute(cls, name) -> bool:
    """``name`` is set on instances (``self.name = ...`` in the class's source)."""
    for k in cls.__mro__:
        try:
            src = inspect.getsource(k)
        except (OSError, TypeError):
            continue
        if re.search(rf"self\.{re.escape(name)}\s*(:[^=]+)?=", src):
            return True
    return False


@cache
def _exists(name: str) -> bool:
    """Whether the dotted ``name`` is a module or an attribute path from one."""
    parts = name.split(".")
    for i in range(len(parts), 0, -1):
        obj = _module(".".join(parts[:i]))
        if obj is not None:
            rest = parts[i:]
            break
    else:
        if not hasattr(builtins, parts[0]):
            return False
        obj, rest = getattr(builtins, parts[0]), parts[1:]
    for part in rest:
        if hasattr(obj, part):
            obj = getattr(obj, part)
            continue
        if not inspect.isclass(obj):
            return False
        declared = set(getattr(obj, "__dataclass_fields__", {}))
        for k in obj.__mro__:
            declared |= set(getattr(k, "__annotations__", {}))
        if part not in declared and not _instance_attribute(obj, part):
            return False
        obj = None  # a field: nothing below it is looked up
    return True


def _resolves(target: str, module: str) -> bool:
    """Sphinx's python-domain lookup of a role target written in ``module``: the name as
    given, then inside the module, its classes and its parent packages; a target with a
    leading dot also as a suffix of any name in the packages."""
    t = target.strip().lstrip("!~")
    if t.endswith(">") and "<" in t:  # "title <target>"
        t = t[t.index("<") + 1:-1].lstrip("~")
    t = t.removesuffix("()")
    relative, name = t.startswith("."), t.lstrip(".")
    candidates = [] if relative else [name]
    parts = module.split(".")
    candidates += [".".join(parts[:i]) + "." + name for i in range(len(parts), 0, -1)]
    mod = _module(module)
    if mod is not None:
        candidates += [f"{module}.{k}.{name}" for k, v in vars(mod).items()
                       if inspect.isclass(v)]
    if any(_exists(c) for c in candidates):
        return True
    return relative and any(_exists(f"{m}.{name}") for m in MODULES)


def test_role_targets_resolve():
    missing = []
    for module, path in MODULES.items():
        if _module(module) is None:  # an optional dependency is not installed
            continue
        for lineno, line in enumerate(path.read_text().splitlines(), 1):
            for role, target in ROLE.findall(line):
                if not _resolves(target, module):
                    missing.append(f"{path.relative_to(ROOT)}:{lineno}: :{role}:`{target}`")
    assert not missing, "\n".join(missing)


def test_the_lookup_finds_stale_targets():
    # the two stale targets issue 20 §4 found, and a typo, are reported
    assert not _resolves("predinfo_theory.learning_arena", "predinfo_theory.coupled_loop.rules")
    assert not _resolves("~.sweep.sweep", "predinfo_theory.simulate.statistics")
    assert not _resolves("map_statistic", "predinfo_theory.simulate.statistics")
    # relative, suffix, class-member, instance-attribute and builtin targets resolve
    assert _resolves(".operator", "predinfo_theory.coupled_loop.rules")
    assert _resolves("~predinfo_theory.sweeps.sweep", "predinfo_theory.simulate.statistics")
    assert _resolves("~.maximum.controller_distance", "predinfo_theory.coupled_loop.rules")
    assert _resolves("World.robot_rngs", "predinfo_theory.arena.world")
    assert _resolves("World.step", "predinfo_theory.arena.world")
    assert _resolves("ValueError", "predinfo_theory._validation")
