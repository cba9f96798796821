"""Follow-ups of eq. (10), Sec. 2.3: the printed intermediate line and the error of eq. (10).

``eq10.intermediate`` (the line "x = cx− (cx/3)3" before eq. 10, an erratum since issue 19)
and ``eq10.error`` (the relative error of the small-u fixed point against the exact root
of x = tanh(cx)); split from :mod:`paper_checks.checks.symbolic_loop` to keep modules under
400 lines.  May import: numpy, scipy, sympy, :mod:`predinfo_theory`, :mod:`paper_checks`,
:mod:`paper_checks.checks._derived`.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from paper_checks import Status, check
from paper_checks.checks._derived import EXACT, agrees, measured_row, observed_of
from paper_checks.records import Record, measured
from predinfo_theory.derivations import derive


@check("eq10.intermediate", paper_ref="Eq. (10), Sec. 2.3 (text before it)")
def eq10_intermediate(ctx):
    # Issue 19: the text is readable.  Under its own flattening rule (a superscript becomes
    # a trailing digit, as in "z3/3" one line earlier) "x = cx- (cx/3)3" is x = cx - (cx/3)^3;
    # flattening does not move "/3" into the parenthesis.  So the printed intermediate
    # equation is wrong (an erratum), and (cx)^3/3, the truncated series, is the correction.
    d = derive("eq10.intermediate")
    root = d.steps["positive root of the literal reading"]
    ratio = sp.simplify(root / d.printed["eq10"]) if root is not None else sp.nan
    number = bool(ratio.is_number)
    records = [
        agrees(d),
        Record("the literal reading is the cubic truncation of tanh(cx)",
               bool(d.steps["literal reading is the series"]), "==", False,
               key="literal_is_series"),
        Record("its root is eq. (10)", bool(d.steps["literal reading gives eq. 10"]), "==",
               False, key="literal_gives_eq10"),
        Record("its root / eq. (10) is a number", number, "true", key="ratio_is_number"),
        Record("its root / eq. (10)", float(ratio) if number else None,
               key="literal_root_over_eq10"),
        Record("the corrected (cx)^3/3 gives eq. (10)",
               bool(d.steps["reading (cx)^3/3 gives eq. 10"]), key="alt_gives_eq10")]
    size = f"{float(ratio) - 1:+.0%}" if number else "?"
    return measured(
        records, met=Status.ERRATUM, unmet=Status.FAILED,
        claim="x = cx - (cx/3)^3 (printed 'x = cx− (cx/3)3', the superscript "
              "flattened as in 'z3/3' one line earlier)",
        preface=(f"printed form shown wrong: x = cx - (cx/3)^3 has the positive root {root} "
                 f"= {ratio} x eq. (10) ({size} at every c); corrected: x = cx - (cx)^3/3, "
                 f"whose root is the printed eq. (10); {observed_of(d)}"),
        tolerance=EXACT,
        message="Erratum in the intermediate line only: eq. (10) itself is right "
                "and nothing downstream uses the printed intermediate form. " + d.note)


@check("eq10.error")
def eq10_error_row(ctx):
    from scipy.optimize import brentq

    from predinfo_theory.dynamics import eq10_error

    d = derive("eq10.error")
    cs = 1 + np.concatenate([np.geomspace(1e-8, 1e-2, 60), np.linspace(1e-2, 0.5, 200)[1:]])
    e = eq10_error(cs)
    rel, ab = np.asarray(e.rel_error), np.asarray(e.abs_error)
    # increasing in c (checked where float64 rounding of 3c - 3, ~1e-16/delta, is negligible)
    monotone = bool(np.all(np.diff(rel[cs - 1 >= 1e-5]) > 0))

    def c_at(level):
        return float(brentq(lambda cv: float(eq10_error(cv).rel_error) - level, 1 + 1e-9, 1.5))

    c1, c5 = c_at(0.01), c_at(0.05)
    dl = cs - 1
    # the derived series: |rel| = 3 delta/5 - 3 delta^2/7 + O(delta^3); compare where the
    # O(delta^3) term and the float64 rounding of 3c - 3 (~1e-16/delta) are both < 1e-3 delta
    band = (dl >= 1e-5) & (dl <= 1e-2)
    series = 0.6 * dl - 3 * dl**2 / 7
    slope = float(np.max(np.abs(rel[band] - series[band]) / dl[band]))
    series_basis = "valid for c - 1 << 1: rel. error 3(c-1)/5 to leading order"
    records = [
        Record("max abs error", float(ab.max()), key="max_abs_error", fmt=".4f"),
        Record("max rel. error", float(rel.max()), key="max_rel_error", fmt=".3f"),
        Record("rel. error < 1% up to c", c1, key="c_rel_1pct", fmt=".4f"),
        Record("< 5% up to c", c5, key="c_rel_5pct", fmt=".4f"),
        Record("rel. error increasing in c (c - 1 >= 1e-5)", monotone, "true",
               key="rel_error_increasing"),
        Record("max |rel. error - series| / delta for delta in [1e-5, 1e-2]", slope, "<", 1e-3,
               basis=series_basis, key="slope_dev", fmt=".2g")]
    return measured_row(
        d, records, Status.APPROXIMATION,
        claim="x* ~ +-sqrt(3(c-1)/c^3) 'for small u'",
        preface="relative error -3 delta/5 + 3 delta^2/7 + O(delta^3) (c = 1 + delta), "
                "measured on (1, 1.5]",
        message="Eq. (10) underestimates the exact root of x = tanh(cx); the measured relative "
                f"error matches the derived series to {slope:.1e} delta for delta in "
                "[1e-5, 1e-2].")
