"""The one unit module (issue 20 sec. 3): base names, unit names, one-step conversions, and
every public result that carries its unit names it as ``_units.unit_name`` does."""

from __future__ import annotations

import ast
import math
import pathlib

import numpy as np
import pytest

import predinfo_theory as P
from predinfo_theory._units import BASE_NAMES, check_base, from_bits, from_nats, unit_name

PACKAGE = pathlib.Path(P.__file__).parent


def test_base_names_and_unit_names():
    assert check_base("bits") == 2.0 and check_base("nats") == math.e
    assert check_base("Bit") == 2.0 and check_base("bans") == 10.0 == check_base("hartley")
    assert unit_name("nats") == "nat" and unit_name(2) == "bit" and unit_name(10) == "ban"
    assert unit_name(3) == "log_3" and unit_name(0.5) == "log_0.5"
    # every accepted name maps to a base whose unit name is that name's singular form
    for name, b in BASE_NAMES.items():
        assert unit_name(name) == unit_name(b)


@pytest.mark.parametrize("bad", ["x", 1, 1.0, 0, -2, math.inf, math.nan, True, None, 2j])
def test_bad_base_is_refused_by_name(bad):
    with pytest.raises(ValueError, match=r"^base must be"):
        check_base(bad)
    with pytest.raises(ValueError, match=r"^q must be"):
        check_base(bad, "q")


def test_conversions_are_one_step_and_consistent():
    # 1 bit = ln 2 nat = log10 2 ban; 1 nat = 1/ln 2 bit
    assert from_bits(1.0, "nat") == pytest.approx(math.log(2), rel=1e-15)
    assert from_bits(1.0, 10) == pytest.approx(math.log10(2), rel=1e-15)
    assert from_nats(1.0, 2) == 1 / math.log(2)            # exactly one division
    assert from_nats(1.0, math.e) == 1.0 and from_bits(1.0, 2) == 1.0
    v = np.array([0.0, 0.5, 3.0])
    for b in (2, math.e, 10, 3.0):
        np.testing.assert_allclose(from_nats(v * math.log(2), b), from_bits(v, b), rtol=1e-15)


def test_no_other_module_defines_unit_logic():
    names = {"check_base", "unit_name", "to_base", "from_bits", "from_nats"}
    found = []
    for path in PACKAGE.rglob("*.py"):
        if path.name == "_units.py":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef) and node.name in names | {"_unit"}:
                found.append(f"{path.relative_to(PACKAGE)}:{node.lineno} {node.name}")
    assert not found, found


@pytest.mark.parametrize("base", [2, math.e, 10])
def test_results_carry_their_unit(base):
    want = unit_name(base)
    kw = dict(base=base)
    x = np.random.default_rng(0).standard_normal(400)
    got = {
        "exact_mutual_information": P.exact_mutual_information(0.9, 0.3, **kw).unit,
        "mi_maximum": P.mi_maximum(0.3, c_range=(0.8, 1.6), **kw).unit,
        "binned_quantities": P.binned_quantities(0.9, 0.3, bins=10, **kw).unit,
        "exact_gradient_ascent": P.exact_gradient_ascent(
            1.0, 0.3, max_iter=3, progress=False, **kw).unit,
        "MutualInformation": P.information.MutualInformation(base=base).unit,
        "permutation_test": P.information.permutation_test(
            x, x + np.roll(x, 1), "gaussian", 9, rng=0, **kw).unit,
    }
    assert got == dict.fromkeys(got, want)


def test_two_channel_results_carry_their_unit():
    C = np.diag([0.5, 0.5])
    nat = P.loop_mutual_information(C, 0.3, refine=False, base="nat")
    assert nat.unit == "nat"
    res = P.loop_gradient_ascent(C, 0.3, max_iter=1, base=10)
    assert res.unit == "ban" and res.mi_final == pytest.approx(
        P.loop_mutual_information(res.C_final, 0.3, refine=False, base=10).value, rel=1e-3)


def test_every_result_with_information_in_it_names_its_unit():
    """Issue 20 sec. 3: the result types that hold an entropy or an MI say in what unit
    (the ones that take ``base=`` say the unit of that base)."""
    import predinfo_theory as P
    from predinfo_theory import arena
    from predinfo_theory.coupled_loop import loop_stationary_density
    from predinfo_theory.transfer import stationary_density

    stats = P.map_statistics([0.9], 0.1, 200, rng=0, progress=False)
    assert stats.unit == "bit"
    assert P.map_statistics([0.9], 0.1, 200, rng=0, progress=False, base=10).unit == "ban"
    assert P.map_statistics([0.9], 0.1, 200, rng=0, progress=False,
                            base=np.e).unit == "nat"
    assert stationary_density(0.9, 0.1).unit == "bit"
    assert loop_stationary_density(np.eye(2) * 0.5, 0.3).unit == "bit"
    run = arena.run(1.0, 0.06, 20, rng=0, progress=False)
    assert run.unit == "bit"
    # the unit named is the one of the default base: bits = nats / ln 2
    assert np.allclose(run.entropy(), run.entropy(base=np.e) / np.log(2))
    learned = P.learn_arena(1.0, 0.06, 20, eps=1e-3, rng=0, progress=False)
    assert learned.unit == "bit"
