"""The large-c asymptotics of App. A.3 (rows ``A.3.large_c_gain`` and ``A.3.large_c_mi`` of
:mod:`paper_checks.checks.symbolic_bimodal`): their relative errors on one grid of c, and
the row of one asymptotic line as records; split from that module to keep it under 400
lines.

May import: numpy, :mod:`predinfo_theory`, :mod:`paper_checks`.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Outcome, Status
from paper_checks.checks._common import smallest_above
from paper_checks.checks._derived import measured_row
from paper_checks.records import Record

__all__ = ["large_c_errors", "large_c_row"]


@functools.cache
def large_c_errors():
    """``(c, L, rel. error of 4c e^{-2c} vs L, rel. error of the large-c excess I - 1 vs
    eq. 26's)`` on 341 values of c in [1.5, 10]."""
    from predinfo_theory.closed_form import numeric
    from predinfo_theory.dynamics import linear_gain

    cs = np.linspace(1.5, 10.0, 341)
    ls = np.asarray(linear_gain(cs))
    rel_l = numeric("large_c_gain")(cs) / ls - 1
    excess = numeric("eq25_log1p")(ls)                 # I - 1 of eq. 26, full precision
    rel_i = numeric("large_c_mi_excess")(cs) / excess - 1
    return cs, ls, rel_l, rel_i


def large_c_row(d, rel, pred, *, claim, head, what, pred_text, of="", note="") -> Outcome:
    """The row of a large-c asymptotic whose relative error ``rel`` (on the grid of
    :func:`large_c_errors`) should follow its leading correction ``pred``: approximation if
    the derivation agrees, ``rel`` follows ``pred`` within 5 % for c >= 6 and is below
    1 % at c = 10 (so from some c on; the smallest such c, and that for 10 %, are reported)."""
    cs = large_c_errors()[0]
    tail = cs >= 6
    c1, c10 = smallest_above(cs, rel, 0.01), smallest_above(cs, rel, 0.1)
    records = [
        Record("err(1.5)", float(rel[0]), key="rel_err_at_1.5", fmt="+.3f"),
        Record("err(3)", float(np.interp(3.0, cs, rel)), key="rel_err_at_3", fmt="+.2e"),
        Record("err(10)", float(rel[-1]), "abs<", 0.01, basis="1% at large c",
               key="rel_err_at_10", fmt="+.2g"),
        Record(f"max |err / ({pred_text}) - 1| for c >= 6",
               float(np.max(np.abs(rel[tail] / pred[tail] - 1))), "<", 0.05,
               basis=f"follows {pred_text} within 5%", key="pred_rel_dev", fmt=".2g"),
        Record(f"|rel. error{of}| < 1% from c", math.nan if c1 is None else c1,
               key="c_rel_below_0.01", fmt=".3g"),
        Record("< 10% from c", math.nan if c10 is None else c10, key="c_rel_below_0.1",
               fmt=".3g")]
    return measured_row(d, records, Status.APPROXIMATION, claim=claim,
                               preface=f"{head} Relative error err(c) of {what}",
                               message=d.note + note)
