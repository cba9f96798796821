"""The one exact-zero test of the derivation modules, and the substitution of the printed g.

:func:`zero` decides ``expr == 0`` exactly, trying cheap sound strategies first: every
``tanh(.)`` atom replaced by an independent symbol and the result cancelled as a rational
function (zero there implies zero for the tanh values too); ``simplify``; logarithms
expanded (``force=True``: the callers' arguments are positive, as each module documents)
with ``log1p(t)`` written ``log(1 + t)``; and the result rewritten in exponentials.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["zero", "as_log", "with_g"]


def as_log(expr):
    """Rewrite ``log1p(t)`` (numerically stable forms) as ``log(1 + t)``."""
    from sympy.codegen.cfunctions import log1p

    return expr.replace(lambda e: isinstance(e, log1p), lambda e: sp.log(1 + e.args[0]))


def zero(expr) -> bool:
    """Whether ``expr`` is exactly zero (see the module notes for the strategies)."""
    expr = as_log(sp.sympify(expr))
    if expr == 0:
        return True
    atoms = sorted(expr.atoms(sp.tanh), key=sp.default_sort_key)
    if atoms:
        repl = {a: sp.Symbol(f"_t{i}") for i, a in enumerate(atoms)}
        if sp.cancel(sp.together(expr.xreplace(repl))) == 0:
            return True
    if expr.has(sp.log) and sp.simplify(sp.expand_log(sp.expand(expr), force=True)) == 0:
        return True
    e = sp.simplify(expr)
    if e == 0:
        return True
    return sp.simplify(sp.expand(e.rewrite(sp.exp))) == 0


def with_g(expr, g_printed, g_function, arg):
    """Replace the undefined function ``g_function`` in ``expr`` by ``arg -> g_printed``
    and evaluate the derivatives (the printed text writes g, g', g'')."""
    return expr.replace(g_function, sp.Lambda(arg, g_printed)).doit()
