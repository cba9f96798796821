"""Symbolic derivations of eqs (1)-(10): exact equality with sympy."""

import pytest
import sympy as sp

from predinfo_theory.derivations import Derivation, derive, loop
from predinfo_theory.symbols import c, delta, x

AGREEING = [k for k in loop.STATEMENTS if k != "eq10.intermediate"]


@pytest.mark.parametrize("pid", AGREEING)
def test_statement_derived_and_agrees(pid):
    d = derive(pid)
    assert isinstance(d, Derivation) and d.id == pid
    assert d.agrees, d.note
    assert d.steps


def test_all_items_have_a_statement():
    for n in range(1, 11):
        assert f"eq{n}" in loop.STATEMENTS


def test_eq10_solution_exact():
    expr = loop.eq10_expr()
    assert sp.simplify(expr - sp.sqrt(3 * (c - 1) / c**3)) == 0
    # it solves the cubic truncation x = cx - (cx)^3/3 exactly
    assert sp.simplify(expr - (c * expr - (c * expr) ** 3 / 3)) == 0


def test_eq10_intermediate_is_an_extraction():
    d = derive("eq10.intermediate")
    # the likely reading (cx)^3/3 is the series and gives eq. 10; the literal one does not
    assert d.agrees and not d.erratum
    assert sp.simplify(d.derived.rhs - (c * x - (c * x) ** 3 / 3)) == 0
    assert d.steps["reading (cx)^3/3 gives eq. 10"]
    # the literal (cx/3)^3 would give sqrt(27 (c-1)/c^3), inconsistent with eq. 10
    root = d.steps["positive root of the literal reading"]
    assert sp.simplify(root - sp.sqrt(27 * (c - 1) / c**3)) == 0
    assert not d.steps["literal reading gives eq. 10"]


def test_eq10_intermediate_fails_if_the_literal_reading_gave_eq10():
    from predinfo_theory.paper import printed_for

    printed = printed_for("eq10.intermediate")
    printed["eq10"] = sp.sqrt(27 * (c - 1) / c**3)  # a paper whose eq. 10 matched (cx/3)^3
    assert not loop.STATEMENTS["eq10.intermediate"](printed).agrees


def test_tanh_replaced_by_sin_breaks_the_loop_definitions(monkeypatch):
    monkeypatch.setattr(loop, "_G", lambda vec: vec.applyfunc(sp.sin))
    for pid in ("eq1", "eq2", "eq7", "eq8"):
        assert not derive(pid).agrees, pid


def test_eq10_series_coefficients():
    a = loop.eq10_series(3)
    assert a == (sp.sqrt(3), -9 * sp.sqrt(3) / 10, 1269 * sp.sqrt(3) / 1400)
    # substituting the series back leaves a residual O(delta^(7/2))
    u = sp.sqrt(delta) * (a[0] + a[1] * delta + a[2] * delta**2)
    res = sp.series(sp.tanh((1 + delta) * u) - u, delta, 0, 3).removeO()
    assert sp.simplify(res) == 0


def test_eq10_error_leading_term():
    d = derive("eq10.error")
    assert sp.expand(d.derived - (-sp.Rational(3, 5) * delta + sp.Rational(3, 7) * delta**2)) == 0


def test_stability_closed_form():
    d = derive("eq9.stability")
    assert d.derived["L(0)"] == c
    zz = sp.Symbol("zz", positive=True)
    L = d.derived["L(u)"].subs(sp.Symbol("z", real=True), zz)
    assert L.subs(zz, 1).evalf() < 1 and sp.limit(L, zz, 0) == 1


def test_check_rows_statuses(tmp_path):
    from paper_checks.checks import symbolic_loop as rows
    from paper_checks.checks import symbolic_loop_eq10 as rows10
    from paper_checks.registry import CheckContext, Status

    ctx = CheckContext(out_dir=tmp_path, progress=False, use_cache=False)
    # issue 19: the text "(cx/3)3" is readable (a superscript flattened to a trailing
    # digit); read literally its root is 3 x eq. (10): an erratum, corrected by (cx)^3/3
    assert rows10.eq10_intermediate(ctx).status is Status.ERRATUM
    assert rows.eq9(ctx).status is Status.VERIFIED
    for fn in (rows.eq1, rows.eq3, rows.eq5, rows.eq6, rows.eq8):
        assert fn(ctx).status is Status.DEFINITION, fn.__name__
    out = rows10.eq10_error_row(ctx)
    assert out.status is Status.APPROXIMATION
    # rel. error 3 delta/5 reaches 1% near delta = 0.0167 (measured 1.0169)
    assert 1.015 < out.values["c_rel_1pct"] < 1.019
