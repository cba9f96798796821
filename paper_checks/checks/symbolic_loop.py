"""Checks of the sensorimotor loop, eqs (1)-(10): sympy derivations plus numeric routes.

Every row runs a derivation of :mod:`predinfo_theory.derivations.loop`; rows about fixed
points also measure with :mod:`predinfo_theory.dynamics` (bracketing root finding).
"""

from __future__ import annotations

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._derived import EXACT, derivation_row, status_of


def _derive(pid):
    """Run this module's derivation directly (independent of the other derivation modules)."""
    from predinfo_theory.derivations import loop

    return loop.STATEMENTS[pid]()


def _row(pid, claim, **kw):
    return derivation_row(_derive(pid), claim, **kw)


@check("eq1", paper_ref="Eq. (1), Sec. 2.1")
def eq1(ctx):
    return _row("eq1", "y = K(x), K: R^n -> R^m, bounded and symmetric under x -> -x",
                observed="K(x) = tanh(Cx): R^2 -> R^2, K(-x) = -K(x) for every real C, "
                         "|K_i| < 1, strictly increasing in its argument")


@check("eq2", paper_ref="Eq. (2), Sec. 2.1")
def eq2(ctx):
    return _row("eq2", "y_i = g(C_i1 x_1 + C_i2 x_2); g monotonic, antisymmetric; g = tanh",
                observed="(G(Cx))_i = tanh(C_i1 x_1 + C_i2 x_2); tanh(-z) = -tanh(z); "
                         "g' = sech^2 > 0; a logistic g would break K(-x) = -K(x)")


@check("eq3", paper_ref="Eq. (3), Sec. 2.1")
def eq3(ctx):
    return _row("eq3", "C = diag(c, c): no cross couplings, one parameter c",
                observed="Jacobian of tanh(Cx) = diag(c(1 - tanh(c x_1)^2), c(1 - tanh(c x_2)^2)), "
                         "psi_i = tanh(c x_i): two copies of eq. (9); generic off-diagonals "
                         "C12 g'(z_1), C21 g'(z_2)")


@check("eq4", paper_ref="Eq. (4), Sec. 2.2")
def eq4(ctx):
    return _row("eq4", "x_{t+1} = F(x_t, y_t) + xi_{t+1}",
                observed="xi = x_{t+1} - F(x_t, y_t); with F = A y, A = a I: x_{t+1} = a y_t + xi")


@check("eq5", paper_ref="Eq. (5), Sec. 2.2")
def eq5(ctx):
    return _row("eq5", "x_{t+1} = y_t + xi_{t+1}", observed="eq. (4) with F = a y, a = 1")


@check("eq6", paper_ref="Eq. (6), Sec. 2.2")
def eq6(ctx):
    return _row("eq6", "x_{t+1} = psi(x_t) + xi_{t+1}, psi(x) = F(x, K(x))",
                observed="eq. (4) with y_t = K(x_t): x_{t+1} = F(x_t, K(x_t)) + xi")


@check("eq7", paper_ref="Eq. (7), Sec. 2.2")
def eq7(ctx):
    return _row("eq7", "psi(x) = G(Cx), G_i(z) = tanh(z_i)",
                observed="F(x, K(x)) with F = y, K = G(C.) is (tanh(C11 x_1 + C12 x_2), "
                         "tanh(C21 x_1 + C22 x_2))")


@check("eq8", paper_ref="Eq. (8), Sec. 2.2")
def eq8(ctx):
    return _row("eq8", "x_{t+1} = G(C x_t) + xi_{t+1}",
                observed="eq. (6) with psi of eq. (7), exact")


@check("eq8.jacobian", paper_ref="Eqs. (7)-(8), Sec. 2.2")
def eq8_jacobian(ctx):
    import sympy as sp

    from predinfo_theory.derivations import loop
    from predinfo_theory.dynamics import jacobian

    d = _derive("eq8.jacobian")
    rng = ctx.rng("eq8.jacobian")
    worst = 0.0
    for _ in range(5):
        C = rng.normal(size=(2, 2)) * 2
        xv = rng.normal(size=2)
        subs = {loop.C11: C[0, 0], loop.C12: C[0, 1], loop.C21: C[1, 0], loop.C22: C[1, 1],
                loop.xa: xv[0], loop.xb: xv[1]}
        Js = np.array(sp.Matrix(d.derived).subs(subs).evalf(20), dtype=float)
        worst = max(worst, float(np.max(np.abs(Js - jacobian(C, xv)))))
    ok = worst < 1e-12
    return Outcome(status_of(d, ok), claim="D psi(x) = diag(g'(Cx)) C",
                   observed=f"sympy Jacobian {d.derived}; dynamics.jacobian agrees to {worst:.1e}",
                   tolerance="exact (sympy); numeric twin 1e-12 at 5 random (C, x)",
                   message=d.note, values={"max_abs_diff": worst})


@check("eq8.symmetry", paper_ref="Eq. (8), Sec. 2.1-2.2")
def eq8_symmetry(ctx):
    return _row("eq8.symmetry", "controller invariant under inverting inputs and outputs",
                observed="psi(-x) = -psi(x) for every C; Gaussian kernel p(-x'|-x) = p(x'|x)")


def _grid():
    return np.concatenate([np.linspace(-3, 1, 41), 1 + np.geomspace(1e-9, 4, 60)])


@check("eq9", paper_ref="Eq. (9), Sec. 2.3")
def eq9(ctx):
    from predinfo_theory.dynamics import fixed_points

    d = _derive("eq9")
    cs = _grid()
    counts_ok, worst = True, 0.0
    for cv in cs:
        fp = fixed_points(cv)
        counts_ok &= len(fp) == (3 if cv > 1 else 1)
        worst = max(worst, float(np.max(np.abs(np.tanh(cv * fp) - fp))))
    ok = counts_ok and worst <= 1e-12
    return Outcome(status_of(d, ok), claim="x = tanh(cx)",
                   observed=f"x_i = tanh(c x_i) for each channel; roots: 1 for c <= 1, "
                            f"3 for c > 1 on {len(cs)} values of c in [-3, 5]; "
                            f"max residual {worst:.1e}",
                   tolerance="exact (sympy); residual <= 1e-12",
                   message=d.note, values={"max_residual": worst, "n_c": len(cs)})


@check("eq9.stability", paper_ref="Eq. (9), Sec. 2.3")
def eq9_stability(ctx):
    from predinfo_theory.dynamics import fixed_points, is_stable, linear_gain

    d = _derive("eq9.stability")
    below = np.linspace(0.01, 0.99, 50)
    above = 1 + np.geomspace(1e-6, 9, 50)
    zero_ok = bool(np.all(is_stable(below, 0.0))) and not bool(np.any(is_stable(above, 0.0)))
    u_ok = all(bool(np.all(is_stable(cv, fixed_points(cv)[[0, 2]]))) for cv in above)
    L = np.asarray(linear_gain(above))
    gain_ok = bool(np.all((L > 0) & (L < 1)))
    ok = zero_ok and u_ok and gain_ok
    return Outcome(status_of(d, ok), claim="x*=0 stable for 0<c<1; for c>1 unstable, +-u stable",
                   observed=f"L(0) = c; L(+-u) = 2z/sinh(2z) in (0,1), z = cu; numerically "
                            f"0 stable on (0,1) and unstable above 1, +-u stable for "
                            f"c in (1, 10]; L(u) in [{L.min():.2e}, {L.max():.6f}]",
                   tolerance="exact (sympy) + classification on 100 values of c",
                   message=d.note, values={"L_min": float(L.min()), "L_max": float(L.max())})


@check("eq10", paper_ref="Eq. (10), Sec. 2.3")
def eq10(ctx):
    from predinfo_theory.dynamics import eq10_error

    d = _derive("eq10")
    e = eq10_error(np.array([1 + 1e-8, 1 + 1e-6, 1 + 1e-4]))
    ok = bool(np.all(np.asarray(e.rel_error) < 1e-3))
    return Outcome(status_of(d, ok), claim="x* = +-sqrt(3 (c-1)/c^3) (leading order)",
                   observed=f"x* = +-{d.derived} from x = cx - (cx)^3/3; relative error vs the "
                            f"exact root {np.asarray(e.rel_error).max():.1e} at c = 1 + 1e-4",
                   tolerance="exact (sympy) for the leading-order solution",
                   message=d.note + " Its accuracy away from c = 1 is row eq10.error.",
                   values={"rel_error_1e-4": float(np.asarray(e.rel_error)[-1])})


@check("eq10.intermediate", paper_ref="Eq. (10), Sec. 2.3 (text before it)")
def eq10_intermediate(ctx):
    d = _derive("eq10.intermediate")
    return Outcome(status_of(d), claim="x = cx - (cx/3)^3 (as extracted: 'x = cx− (cx/3)3')",
                   observed=f"derived {d.derived}, i.e. x = cx - (cx)^3/3; the printed form's "
                            f"root would be {d.steps['positive root of the printed form']}",
                   tolerance=EXACT,
                   message="The printed/extracted intermediate is wrong as read; the corrected "
                           "form x = cx - (cx)^3/3 is the series truncation and gives the "
                           "printed solution (10), so this is probably a PDF-extraction artefact "
                           "of (cx)^3/3.")


@check("eq10.error", paper_ref="Eq. (10), Sec. 2.3")
def eq10_error_row(ctx):
    from scipy.optimize import brentq

    from predinfo_theory.dynamics import eq10_error

    d = _derive("eq10.error")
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
    ok = d.agrees and monotone and slope < 1e-3
    return Outcome(
        Status.APPROXIMATION if ok else Status.FAILED,
        claim="x* ~ +-sqrt(3(c-1)/c^3) 'for small u'",
        observed=f"relative error -3 delta/5 + 3 delta^2/7 + O(delta^3) (c = 1 + delta), "
                 f"measured: max abs {ab.max():.4f}, max rel {rel.max():.3f} on (1, 1.5]; "
                 f"rel < 1% for c < {c1:.4f}, < 5% for c < {c5:.4f}",
        tolerance="valid for c - 1 << 1: rel. error 3(c-1)/5 to leading order",
        message="Eq. (10) underestimates the exact root of x = tanh(cx); the measured relative "
                f"error matches the derived series to {slope:.1e} delta for delta in "
                "[1e-5, 1e-2].",
        values={"max_abs_error": float(ab.max()), "max_rel_error": float(rel.max()),
                "c_rel_1pct": c1, "c_rel_5pct": c5, "slope_dev": slope})
