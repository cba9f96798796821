"""Derivations of the sensorimotor loop, eqs (1)-(10) (Sec. 2 of the paper).

The controller ``y = K(x) = G(Cx)`` with ``G_i(z) = tanh(z_i)`` (eqs 1-3), the loop
``x_{t+1} = F(x_t, y_t) + xi`` and its reduction ``x_{t+1} = G(C x_t) + xi`` (eqs 4-8),
the fixed points of one channel ``x = tanh(cx)`` with their stability (eq. 9) and the
small-u expansion (eq. 10).  The 2-D sensor components are the local symbols ``x_1, x_2``
(not :data:`predinfo_theory.symbols.x1`, which is ``x_{t+1}``); a generic controller
matrix has real entries ``C11 .. C22``.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..symbols import C11, C12, C21, C22, F_f, K_f, c, delta, g_f, u, x, x_1, x_2, xi, z
from . import Derivation
from ._exact import with_g, zero

__all__ = ["STATEMENTS", "eq10_expr", "eq10_series", "controller", "sigmoid"]

xa, xb = x_1, x_2  # components of the sensor vector
XV = sp.Matrix([xa, xb])
CGEN = sp.Matrix([[C11, C12], [C21, C22]])
CDIAG = sp.diag(c, c)  # eq. 3
w = sp.Symbol("w", positive=True)  # a positive argument (w = 2 c u in eq9.stability)
_zero = zero


def _G(vec):
    """G_i(z) = g(z_i) with the model's sigmoid g = tanh (eq. 7)."""
    return vec.applyfunc(sp.tanh)


def sigmoid():
    """The model's g(z), read off :func:`_G` (so a change of G shows in every statement)."""
    return _G(sp.Matrix([z]))[0]


def _psi(C, vec=XV):
    """psi(x) = G(Cx), eq. (7)."""
    return _G(C * vec)


def controller(C=CGEN):
    """The model's controller K(x) = G(Cx) (eqs 1-3) as a 2x1 sympy matrix."""
    return _psi(C)


def _mat_zero(M) -> bool:
    return all(_zero(e) for e in M)


def _printed_K(printed):
    """Eq. (2) as printed, with g replaced by the printed g = tanh (line 156)."""
    return sp.Matrix(with_g(printed["eq2"], printed["eq2.g"], g_f, z))


def _sigmoid_properties(g):
    """Odd, bounded by +-1 (limits), strictly increasing (g' = 1 - g^2 > 0 with |g| < 1)."""
    odd = _zero(g.subs(z, -z) + g)
    lims = (sp.limit(g, z, sp.oo), sp.limit(g, z, -sp.oo))
    gp = sp.diff(g, z)
    logistic_ode = _zero(gp - (1 - g**2))  # with |g| < 1 this makes g' > 0
    bounded = lims == (1, -1) and logistic_ode  # g' > 0 and limits +-1 give |g| < 1
    return {"odd": odd, "limits": lims, "g'": gp, "g' = 1 - g^2": logistic_ode,
            "bounded": bounded, "monotone": logistic_ode and bounded}


def eq1(printed) -> Derivation:
    K = controller()
    Kp = _printed_K(printed)
    same = _mat_zero(K - Kp)
    odd = _mat_zero(_psi(CGEN, -XV) + K)
    props = _sigmoid_properties(sigmoid())
    shape = K.shape == (2, 1)
    ok = same and odd and props["bounded"] and props["monotone"] and shape
    return Derivation(
        "eq1", printed=printed, derived=K, agrees=ok,
        steps={"K(x) = G(Cx)": K, "K(x) as printed (eqs 2, line 156)": Kp,
               "K equals the printed K": same, "K(-x) + K(x)": sp.simplify(
                   _psi(CGEN, -XV) + K), "odd": odd, **props, "n = m = 2": shape},
        note="The model's K = G(C.) equals the printed y_i = g(C_i1 x_1 + C_i2 x_2) with "
             "g = tanh, maps R^2 -> R^2, is odd for every real C (inverting input and output "
             "together), bounded by 1 and strictly increasing in its argument.")


def eq2(printed) -> Derivation:
    K = controller()
    Kp = _printed_K(printed)
    same = _mat_zero(K - Kp)
    props = _sigmoid_properties(printed["eq2.g"])
    logistic = 1 / (1 + sp.exp(-z))  # negative control: a non-odd sigmoid
    breaks = not _zero(logistic.subs(z, -z) + logistic)
    ok = same and props["odd"] and props["monotone"] and breaks
    return Derivation(
        "eq2", printed=printed, derived=sp.Matrix(K), agrees=ok,
        steps={"components of G(Cx)": K, "printed components": Kp, "equal": same,
               "printed g antisymmetric": props["odd"],
               "printed g monotonic": props["monotone"], "logistic is not odd": breaks},
        note="Componentwise form of the model's G(Cx) against the printed eq. (2); the "
             "printed g = tanh is odd and strictly increasing; a non-odd sigmoid (logistic) "
             "would violate K(-x) = -K(x).")


def eq3(printed) -> Derivation:
    Cp = sp.Matrix(printed["eq3"])
    same = _mat_zero(Cp - CDIAG)
    psi = _psi(Cp)
    J = psi.jacobian(XV)
    diagonal = _zero(J[0, 1]) and _zero(J[1, 0])
    g = sigmoid()
    copies = _zero(psi[0] - g.subs(z, c * xa)) and _zero(psi[1] - g.subs(z, c * xb))
    Jgen = _psi(CGEN).jacobian(XV)
    offdiag_gen = [sp.factor(Jgen[0, 1]), sp.factor(Jgen[1, 0])]
    coupling = _zero(Jgen[0, 1].subs(C12, 0)) and _zero(Jgen[1, 0].subs(C21, 0))
    one_param = Cp.free_symbols == {c}
    return Derivation(
        "eq3", printed=printed, derived=J,
        agrees=same and diagonal and copies and coupling and one_param,
        steps={"model C = diag(c, c) equals the printed C": same,
               "psi(x) with the printed C": psi, "Jacobian": J,
               "generic off-diagonal Jacobian entries": offdiag_gen,
               "channels decouple": diagonal and copies, "single parameter c": one_param},
        note="With the printed C the Jacobian is diagonal and psi_i = g(c x_i): the 2-D "
             "map is two copies of eq. (9); the generic off-diagonal entries are "
             "C12 g'(z_1) and C21 g'(z_2), zero for all x iff C12 = C21 = 0.")


a_hw = sp.Symbol("a", positive=True)  # hardware constant of A = a I (eq. 5)
_yv = sp.Symbol("y", real=True)


def _model_F(xv, yv, a=1):
    """The model's F(x, y) = A y, A = a I (line 197; a = 1 gives eq. 5)."""
    return a * yv


def eq4(printed) -> Derivation:
    p = printed["eq4"]
    model = p.replace(F_f, sp.Lambda((x, _yv), _model_F(x, _yv, a_hw)))
    err = sp.expand(model - _model_F(x, _yv, a_hw))  # xi = x_{t+1} - F(x_t, y_t)
    ok = _zero(err - xi)
    return Derivation(
        "eq4", printed=printed, derived=model, agrees=ok,
        steps={"F(x, y) = A y, A = a I": _model_F(x, _yv, a_hw),
               "x_{t+1} - F(x_t, y_t)": err},
        note="Eq. (4) defines the modelling error xi = x_{t+1} - F(x_t, y_t); with the robot's "
             "F(x, y) = A y, A_ij = a delta_ij, x_{t+1} = a y_t + xi (a = 1: eq. 5).")


def eq5(printed) -> Derivation:
    derived = _model_F(x, _yv) + xi
    ok = _zero(derived - printed["eq5"].subs(sp.Symbol("y", real=True), _yv))
    return Derivation("eq5", printed=printed, derived=derived, agrees=ok,
                      steps={"eq. 4 with F = A y, a = 1": derived},
                      note="Eq. (4) with F(x, y) = a y and a = 1.")


def eq6(printed) -> Derivation:
    rhs = F_f(x, K_f(x)) + xi  # eq. 4 with y_t = K(x_t) (eq. 1)
    ok = _zero(rhs - printed["eq6"])
    model = rhs.replace(F_f, sp.Lambda((x, _yv), _model_F(x, _yv))).replace(
        K_f, sp.Lambda(x, sigmoid().subs(z, c * x)))
    return Derivation("eq6", printed=printed, derived=sp.Eq(sp.Symbol("x_{t+1}"), rhs),
                      agrees=ok, steps={"eq. 4 with y = K(x)": rhs,
                                        "the model's one channel": model},
                      note="Substituting the controller (1) into the model (4).")


def eq7(printed) -> Derivation:
    psi = controller()  # F(x, y) = y (eq. 5) at y = K(x) = G(Cx)
    ok = _mat_zero(psi - sp.Matrix(printed["eq7"]))
    return Derivation("eq7", printed=printed, derived=psi, agrees=ok,
                      steps={"F(x, K(x)) with F = y (eq. 5)": psi},
                      note="psi(x) = F(x, K(x)) with F(x, y) = y and the model's K = G(C.).")


def eq8(printed) -> Derivation:
    xiv = sp.Matrix(sp.symbols("xi_1 xi_2", real=True))
    rhs = sp.Matrix([_model_F(XV[i], controller()[i]) for i in range(2)]) + xiv
    ok = _mat_zero(rhs - xiv - sp.Matrix(printed["eq8"]))
    return Derivation("eq8", printed=printed, derived=rhs, agrees=ok,
                      steps={"eq. 6 with F = y and the model's K": rhs},
                      note="Eq. (6) with F(x, y) = y and the model's K: the noiseless part "
                           "equals the printed G(C x_t).")


def eq8_jacobian(printed) -> Derivation:
    J = controller().jacobian(XV)
    Jp = sp.Matrix(printed["eq7"]).jacobian(XV)
    g = sigmoid()
    gp = sp.diff(g, z)
    zv = CGEN * XV
    expected = sp.diag(gp.subs(z, zv[0]), gp.subs(z, zv[1])) * CGEN
    return Derivation("eq8.jacobian", printed=printed, derived=J,
                      agrees=_mat_zero(J - expected) and _mat_zero(J - Jp),
                      steps={"Jacobian": J, "Jacobian of the printed psi": Jp},
                      note="J_ij = g'(z_i) C_ij with z = Cx (sympy jacobian), equal to the "
                           "Jacobian of the printed psi = G(Cx).")


def eq8_symmetry(printed) -> Derivation:
    odd = _mat_zero(_psi(CGEN, -XV) + controller())
    odd_printed = _mat_zero(sp.Matrix(printed["eq7"]).subs({xa: -xa, xb: -xb},
                                                           simultaneous=True)
                            + sp.Matrix(printed["eq7"]))
    sig = sp.Symbol("sigma", positive=True)
    xn, xo = sp.symbols("xn xo", real=True)
    kern = sp.exp(-(xn - sigmoid().subs(z, c * xo)) ** 2 / (2 * sig**2))
    kern_sym = _zero(kern.subs({xn: -xn, xo: -xo}, simultaneous=True) - kern)
    return Derivation("eq8.symmetry", printed=printed,
                      derived=sp.simplify(_psi(CGEN, -XV) + controller()),
                      agrees=odd and odd_printed and kern_sym,
                      steps={"psi(-x) + psi(x) = 0": odd, "printed psi odd": odd_printed,
                             "Gaussian kernel p(-x'|-x) = p(x'|x)": kern_sym},
                      note="psi is odd for every C; with symmetric noise the transition kernel "
                           "is invariant under x -> -x, so the branches +-u are equivalent.")


def eq9(printed) -> Derivation:
    fp = _psi(CDIAG) - XV  # eq. 8 without noise, C = diag(c, c): x = psi(x)
    rhs = printed["eq9"]
    ok = _zero(fp[0] - (rhs.subs(x, xa) - xa)) and _zero(fp[1] - (rhs.subs(x, xb) - xb))
    zero_fp = _zero(rhs.subs(x, 0))
    return Derivation("eq9", printed=printed, derived=sp.Eq(XV, _psi(CDIAG)),
                      agrees=ok and zero_fp,
                      steps={"x - psi(x) componentwise": fp, "x = 0 is a fixed point": zero_fp},
                      note="Each channel's noiseless fixed-point equation (eq. 8, C = diag(c,c)) "
                           "is the printed x = tanh(cx); the real roots are found numerically "
                           "in predinfo_theory.dynamics.")


def eq9_stability(printed) -> Derivation:
    slope = sp.diff(sigmoid().subs(z, c * x), x)  # derivative of the map
    slope_printed = sp.diff(printed["eq9"], x)
    at0 = slope.subs(x, 0)
    # at x* = u > 0 with z = c u: c = z / tanh(z), so L = c sech^2(z) = 2z / sinh(2z)
    Lu = slope.subs(x, u).subs({c: z / sp.tanh(z), u: sp.tanh(z)}, simultaneous=True)
    L_closed = 2 * z / sp.sinh(2 * z)
    closed_ok = _zero((Lu - L_closed).rewrite(sp.exp))
    # sinh(w) - w > 0 for w > 0: zero at 0 and derivative cosh(w) - 1 = 2 sinh(w/2)^2 >= 0
    dh = sp.diff(sp.sinh(w) - w, w)
    grows = _zero(dh - 2 * sp.sinh(w / 2) ** 2) and (sp.sinh(w) - w).subs(w, 0) == 0
    same_map = _zero(slope - slope_printed)
    return Derivation(
        "eq9.stability", printed=printed,
        derived={"L(0)": at0, "L(u)": L_closed},
        agrees=(at0 == c) and closed_ok and grows and same_map,
        steps={"map slope": slope, "L at 0": at0, "L at u (z = cu)": L_closed,
               "d/dw (sinh w - w)": dh, "sinh(w) > w for w > 0": grows},
        note="L(0) = c: 0 is stable iff c < 1 (for c > 0). At +-u, L = 2z/sinh(2z) with "
             "z = cu > 0, and sinh(w) > w gives 0 < L < 1: +-u are stable whenever they exist.")


@cache
def _fp_cubic():
    """The fixed-point equation with tanh truncated at third order, and its roots."""
    series = sp.series(sigmoid(), z, 0, 5).removeO()  # z - z^3/3
    eq = sp.Eq(x, series.subs(z, c * x))
    sols = sp.solve(sp.cancel((eq.rhs - eq.lhs) / x), x)
    return series, eq, sols


def eq10_expr():
    """Positive small-u fixed point of eq. (10), derived from the cubic truncation."""
    sols = _fp_cubic()[2]
    pos = [s for s in sols if s.subs(c, 2).is_positive]
    if len(pos) != 1:
        raise RuntimeError(f"expected one positive root, got {sols}")
    return pos[0]


@cache
def eq10_series(order: int = 3):
    """Exact fixed point u(c = 1 + delta) = sqrt(3 delta) (1 + a1 delta + ...), by series.

    Returns the coefficients ``(a0, a1, ..., a_{order-1})`` of
    ``u = sqrt(delta) * sum a_n delta^n``, solved order by order from
    ``tanh((1+delta) u) = u`` with tanh expanded to z^(2 order + 1).
    """
    coeffs = sp.symbols(f"a0:{order}")
    X = sp.sqrt(delta) * sum(a * delta**n for n, a in enumerate(coeffs))
    ts = sp.series(sigmoid(), z, 0, 2 * order + 2).removeO()
    resid = sp.expand((ts.subs(z, (1 + delta) * X) - X) / sp.sqrt(delta))
    ser = sp.expand(sp.series(resid, delta, 0, order + 1).removeO())
    sol: dict = {}
    for n in range(order):
        eqn = ser.coeff(delta, n + 1).subs(sol)
        roots = sp.solve(eqn, coeffs[n])
        if n == 0:
            roots = [r for r in roots if r.is_positive]
        sol[coeffs[n]] = roots[0]
    return tuple(sol[a] for a in coeffs)


def eq10(printed) -> Derivation:
    series, eq, sols = _fp_cubic()
    p = printed["eq10"]
    derived = eq10_expr()
    ok = _zero(derived - p)
    taylor_ok = _zero(series - printed["eq10.taylor"])
    a = eq10_series(2)
    lead = sp.sqrt(delta) * a[0]
    lead_ok = _zero(sp.series(p.subs(c, 1 + delta), delta, 0, 1).removeO() - lead)
    return Derivation(
        "eq10", printed=printed, derived=derived, agrees=ok and lead_ok and taylor_ok,
        steps={"tanh series": series, "printed Taylor expansion (line 252)": taylor_ok,
               "cubic FP equation": eq, "nonzero roots": sols,
               "exact u leading term (c = 1 + delta)": lead},
        note="Dividing x = cx - (cx)^3/3 by x gives x^2 = 3(c-1)/c^3: the printed solution, "
             "whose leading term sqrt(3 delta) equals that of the exact root.")


def _positive_root(rhs):
    roots = sp.solve(sp.cancel((rhs - x) / x), x)
    pos = [r for r in roots if r.subs(c, 2).is_positive]
    return pos[0] if len(pos) == 1 else None


def eq10_intermediate(printed) -> Derivation:
    """Extraction: which reading of the garbled 'x = cx - (cx/3)3' is the likely one."""
    series, eq, _ = _fp_cubic()
    literal, alt = printed["eq10.intermediate"], printed["eq10.intermediate.alt"]
    sol = printed["eq10"]
    lit_root, alt_root = _positive_root(literal), _positive_root(alt)
    lit_is_series = _zero(literal - eq.rhs)
    alt_is_series = _zero(alt - eq.rhs)
    lit_gives_10 = lit_root is not None and _zero(lit_root - sol)
    alt_gives_10 = alt_root is not None and _zero(alt_root - sol)
    likely = alt_is_series and alt_gives_10 and not lit_gives_10 and not lit_is_series
    return Derivation(
        "eq10.intermediate", printed=printed, derived=eq, agrees=likely,
        steps={"tanh series": series, "derived FP equation": eq,
               "literal reading is the series": lit_is_series,
               "positive root of the literal reading": lit_root,
               "literal reading gives eq. 10": lit_gives_10,
               "reading (cx)^3/3 is the series": alt_is_series,
               "reading (cx)^3/3 gives eq. 10": alt_gives_10},
        note="Read literally, x = cx - (cx/3)^3 has the root sqrt(27(c-1)/c^3), not the "
             "printed (10); the reading x = cx - (cx)^3/3 is the truncated series of line 252 "
             "and has the printed root: the likely reading (a flattened superscript).")


def eq10_error(printed) -> Derivation:
    a = eq10_series(3)
    exact = sp.sqrt(delta) * sum(an * delta**n for n, an in enumerate(a))
    approx = printed["eq10"].subs(c, 1 + delta)
    rel = sp.series((approx - exact) / exact, delta, 0, 3).removeO()
    lead = sp.Rational(-3, 5) * delta
    ok = _zero(sp.expand(rel).coeff(delta, 1) * delta - lead)
    return Derivation(
        "eq10.error", printed=printed, derived=rel, agrees=ok,
        steps={"exact u(1+delta) / sqrt(delta) coefficients": a, "exact series": exact,
               "relative error of eq. 10": rel},
        note="u = sqrt(3 delta)(1 - 9 delta/10 + 1269 delta^2/1400 + ...); eq. (10) is "
             "sqrt(3 delta)(1 - 3 delta/2 + ...), so its relative error is "
             "-3 delta/5 + O(delta^2).")


STATEMENTS = {
    "eq1": eq1, "eq2": eq2, "eq3": eq3, "eq4": eq4, "eq5": eq5, "eq6": eq6, "eq7": eq7,
    "eq8": eq8, "eq8.jacobian": eq8_jacobian, "eq8.symmetry": eq8_symmetry,
    "eq9": eq9, "eq9.stability": eq9_stability,
    "eq10": eq10, "eq10.intermediate": eq10_intermediate, "eq10.error": eq10_error,
}
