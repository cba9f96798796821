"""Symbolic derivations of eqs (11)-(22), (31)-(32), App. A.1, A.2: exact equality."""

import pytest
import sympy as sp

from predinfo_theory.derivations import Derivation, derive, gaussian
from predinfo_theory.derivations.gaussian import w
from predinfo_theory.symbols import c, sigma, x, x1

ERRATA = {"A.2.joint_entropy"}
AGREEING = [k for k in gaussian.STATEMENTS if k not in ERRATA]
LOG2 = sp.log(2)


@pytest.mark.parametrize("pid", AGREEING)
def test_statement_derived_and_agrees(pid):
    d = derive(pid)
    assert isinstance(d, Derivation) and d.id == pid
    assert d.agrees, d.note


def test_all_items_have_a_statement():
    for n in [*range(11, 23), 31, 32]:
        assert f"eq{n}" in gaussian.STATEMENTS
    assert {"A.1", "A.1.symbolic", "A.2"} <= set(gaussian.STATEMENTS)
    assert "A.1.simulation" not in gaussian.STATEMENTS


def test_mi_expr_is_eq17():
    expr = gaussian.mi_expr()
    assert expr.free_symbols == {c}
    assert sp.simplify(expr.rewrite(sp.log) - (-sp.log(1 - c**2) / (2 * LOG2))) == 0


def test_stationary_variance():
    assert sp.simplify(gaussian.stationary_variance() - sigma**2 / (1 - c**2)) == 0


def test_joint_moments():
    # E x^2 = E x1^2 = sigma^2/w, E x1 x = c sigma^2/w (with c = sqrt(1 - w))
    assert gaussian.joint_moment(0, 0) == 1
    assert sp.simplify(gaussian.joint_moment(2, 0) - sigma**2 / w) == 0
    assert sp.simplify(gaussian.joint_moment(0, 2) - sigma**2 / w) == 0
    assert sp.simplify(gaussian.joint_moment(1, 1) - sp.sqrt(1 - w) * sigma**2 / w) == 0
    assert gaussian.joint_moment(1, 0) == 0


def test_eq15_printed_equals_product():
    from predinfo_theory.paper import parse

    ratio = sp.simplify(gaussian._to_w(parse("eq15") / gaussian.p15()))
    assert ratio == 1
    # the wrong reading (root over the whole fraction) is not the product
    d = derive("eq15")
    assert d.steps["other reading sqrt((1-c^2)/(2 sigma^2 pi)) / product"] != 1


def test_entropies_exact():
    e = gaussian.entropies()
    two_pi_e = 2 * sp.pi * sp.E
    assert gaussian._same(e["H(X)"], sp.log(two_pi_e * sigma**2 / w) / (2 * LOG2))
    assert gaussian._same(e["H(X1|X)"], sp.log(two_pi_e * sigma**2) / (2 * LOG2))
    assert gaussian._same(e["H(X1,X)"], sp.log(two_pi_e * sigma**2 / sp.sqrt(w)) / LOG2)
    assert e["p(x1) = p13(x1)"]


def test_same_detects_wrong_formulas():
    # the comparison helper is not vacuous: an offset of 1 bit, or a wrong variance, differ
    e = gaussian.entropies()
    assert not gaussian._same(e["H(X)"], e["H(X)"] + 1)
    assert not gaussian._same(e["H(X)"], sp.log(2 * sp.pi * sp.E * sigma**2) / (2 * LOG2))


def test_a2_joint_entropy_erratum():
    d = derive("A.2.joint_entropy")
    assert not d.agrees
    assert d.steps["corrected verified"]
    assert d.steps["printed form right in nats (ln, +1)"]
    # printed - derived = 1 - log2(e)
    assert sp.simplify(d.steps["printed - derived (bits)"] - (1 - 1 / LOG2)) == 0


def test_a2_mi_offset_with_printed_line():
    d = derive("A.2.mi")
    assert sp.simplify(d.steps["offset from the printed H(X,S)"] - (1 / LOG2 - 1)) == 0


def test_a1_block_ratios():
    for k in (1, 2, 3):
        for l in (1, 2, 3):
            r = gaussian.block_mi_ratio(k, l)
            assert sp.simplify(r - 1 / (1 - c**2)) == 0
    gam, _ = gaussian.autocovariance(3)
    assert sp.simplify(gam[2] - c**2 * sigma**2 / (1 - c**2)) == 0


def test_markov_identity_negative_control():
    # a gap of two steps is not the one-step MI: the symbolic check can fail
    one = gaussian._markov_mi(2, (0,), (1,))
    gap = gaussian._markov_mi(3, (0,), (2,))
    assert sp.expand(gap - one) != 0
    assert sp.expand(gaussian._markov_mi(4, (0, 1), (2, 3)) - one) == 0


def test_densities_use_documented_symbols():
    assert gaussian.p14().free_symbols == {x1, x, c, sigma}
    assert gaussian.p13().free_symbols == {x, sigma, w}


def test_check_rows_statuses(tmp_path):
    from paper_checks.checks import symbolic_gaussian as rows
    from paper_checks.registry import CheckContext, Status

    ctx = CheckContext(out_dir=tmp_path, progress=False, use_cache=False)
    out = rows.a2_joint(ctx)
    assert out.status is Status.ERRATUM
    assert abs(out.values["numeric_bits"] - out.values["corrected_bits"]) < 1e-8
    assert rows.a2_mi(ctx).status is Status.VERIFIED
    assert rows.eq15(ctx).status is Status.VERIFIED
