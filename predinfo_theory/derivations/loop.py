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

from ..symbols import c, delta, u, x, xi, z
from . import Derivation

__all__ = ["STATEMENTS", "eq10_expr", "eq10_series"]

xa, xb = sp.symbols("x_1 x_2", real=True)  # components of the sensor vector
XV = sp.Matrix([xa, xb])
C11, C12, C21, C22 = sp.symbols("C11 C12 C21 C22", real=True)
CGEN = sp.Matrix([[C11, C12], [C21, C22]])
CDIAG = sp.diag(c, c)  # eq. 3
w = sp.Symbol("w", positive=True)  # a positive argument (w = 2 c u in eq9.stability)


def _zero(expr) -> bool:
    return sp.simplify(expr) == 0


def _G(vec):
    return vec.applyfunc(sp.tanh)


def _psi(C, vec=XV):
    """psi(x) = G(Cx), eq. (7)."""
    return _G(C * vec)


def _mat_zero(M) -> bool:
    return all(_zero(e) for e in M)


def eq1() -> Derivation:
    K = _psi(CGEN)
    odd = _mat_zero(_psi(CGEN, -XV) + K)
    bounded = (sp.limit(sp.tanh(z), z, sp.oo) == 1 and sp.limit(sp.tanh(z), z, -sp.oo) == -1
               and _zero(1 - sp.tanh(z) ** 2 - sp.sech(z) ** 2)
               and bool((sp.sech(z) ** 2).is_positive))
    gprime = sp.diff(sp.tanh(z), z)
    monotone = _zero(gprime - sp.sech(z) ** 2) and bool((sp.sech(z) ** 2).is_positive)
    shape = K.shape == (2, 1)
    return Derivation(
        "eq1", printed="y = K(x), K: R^n -> R^m", derived=sp.Eq(sp.Symbol("y"), K.T),
        agrees=odd and bounded and monotone and shape,
        steps={"K(x) = tanh(Cx)": K, "K(-x) + K(x)": sp.simplify(_psi(CGEN, -XV) + K),
               "g'(z)": gprime, "odd": odd, "bounded (|tanh|<1, limits +-1)": bounded,
               "monotone (g' = sech^2 > 0)": monotone, "n = m = 2": shape},
        note="K = G(C.) maps R^2 -> R^2, is odd for every real C (the required symmetry: "
             "inverting input and output together), bounded by 1 and monotone.")


def eq2() -> Derivation:
    K = _psi(CGEN)
    comp = [sp.tanh(CGEN[i, 0] * xa + CGEN[i, 1] * xb) for i in range(2)]
    same = all(_zero(K[i] - comp[i]) for i in range(2))
    antisym = _zero(sp.tanh(-z) + sp.tanh(z))
    mono = bool(sp.simplify(sp.diff(sp.tanh(z), z) - sp.sech(z) ** 2) == 0
                and (sp.sech(z) ** 2).is_positive)
    # negative control: a non-odd sigmoid (logistic) breaks the controller symmetry
    logistic = 1 / (1 + sp.exp(-z))
    breaks = not _zero(logistic.subs(z, -z) + logistic)
    return Derivation(
        "eq2", printed="y_i = g(C_i1 x_1 + C_i2 x_2), g antisymmetric and monotonic, g = tanh",
        derived=sp.Matrix(comp), agrees=same and antisym and mono and breaks,
        steps={"components of G(Cx)": K, "g(-z) + g(z)": sp.tanh(-z) + sp.tanh(z),
               "g'(z) = sech(z)^2 > 0": mono, "logistic is not odd": breaks},
        note="Componentwise form of G(Cx); tanh is odd and strictly increasing; a non-odd "
             "sigmoid (logistic) would violate K(-x) = -K(x).")


def eq3() -> Derivation:
    psi = _psi(CDIAG)
    J = psi.jacobian(XV)
    diagonal = _zero(J[0, 1]) and _zero(J[1, 0])
    copies = _zero(psi[0] - sp.tanh(c * xa)) and _zero(psi[1] - sp.tanh(c * xb))
    Jgen = _psi(CGEN).jacobian(XV)
    offdiag_gen = [sp.factor(Jgen[0, 1]), sp.factor(Jgen[1, 0])]
    coupling = _zero(Jgen[0, 1].subs(C12, 0)) and _zero(Jgen[1, 0].subs(C21, 0))
    one_param = CDIAG.free_symbols == {c}
    return Derivation(
        "eq3", printed=sp.Eq(sp.Symbol("C"), CDIAG), derived=J,
        agrees=diagonal and copies and coupling and one_param,
        steps={"psi(x) with C = diag(c,c)": psi, "Jacobian": J,
               "generic off-diagonal Jacobian entries": offdiag_gen,
               "channels decouple": diagonal and copies, "single parameter c": one_param},
        note="With C = diag(c, c) the Jacobian is diagonal and psi_i = tanh(c x_i): the 2-D "
             "map is two copies of eq. (9); the generic off-diagonal entries are "
             "C12 g'(z_1) and C21 g'(z_2), zero for all x iff C12 = C21 = 0.")


F = sp.Function("F")
Kf = sp.Function("K")
a_hw = sp.Symbol("a", positive=True)  # hardware constant of A = a I (eq. 5)
ya, yb = sp.symbols("y_1 y_2", real=True)
YV = sp.Matrix([ya, yb])
XIV = sp.Matrix(sp.symbols("xi_1 xi_2", real=True))


def eq4() -> Derivation:
    A = a_hw * sp.eye(2)
    x_next = A * YV + XIV  # eq. 4 with F(x, y) = A y
    err = x_next - A * YV  # the modelling error xi = x_{t+1} - F(x_t, y_t)
    ok = _mat_zero(err - XIV) and _mat_zero(x_next.subs(a_hw, 1) - (YV + XIV))
    return Derivation(
        "eq4", printed="x_{t+1} = F(x_t, y_t) + xi_{t+1}", derived=x_next,
        agrees=ok, steps={"F(x,y) = A y, A = a I": A * YV, "xi = x_{t+1} - F": err},
        note="Eq. (4) defines the modelling error xi = x_{t+1} - F(x_t, y_t); with the robot's "
             "F(x, y) = A y, A_ij = a delta_ij, it becomes x_{t+1} = a y_t + xi (a = 1: eq. 5).")


def eq5() -> Derivation:
    derived = (a_hw * sp.eye(2) * YV + XIV).subs(a_hw, 1)
    ok = _mat_zero(derived - (YV + XIV))
    return Derivation("eq5", printed="x_{t+1} = y_t + xi_{t+1}", derived=derived, agrees=ok,
                      steps={"eq. 4 with F = A y, a = 1": derived},
                      note="Eq. (4) with F(x, y) = a y and a = 1.")


def eq6() -> Derivation:
    xs = sp.Symbol("x_t", real=True)
    rhs = F(xs, Kf(xs)) + xi  # eq. 4 with y_t = K(x_t) (eq. 1)
    psi = sp.Lambda(xs, F(xs, Kf(xs)))
    ok = _zero(rhs - (psi(xs) + xi))
    return Derivation("eq6", printed="x_{t+1} = psi(x_t) + xi_{t+1}, psi(x) = F(x, K(x))",
                      derived=sp.Eq(sp.Symbol("x_{t+1}"), rhs), agrees=ok,
                      steps={"eq. 4 with y = K(x)": rhs},
                      note="Substituting the controller (1) into the model (4).")


def eq7() -> Derivation:
    psi = (YV).subs({ya: _psi(CGEN)[0], yb: _psi(CGEN)[1]})  # F(x, y) = y, y = K(x) = G(Cx)
    zv = CGEN * XV
    ok = _mat_zero(psi - sp.Matrix([sp.tanh(zv[0]), sp.tanh(zv[1])]))
    return Derivation("eq7", printed="psi(x) = G(Cx), G_i(z) = tanh(z_i)", derived=psi,
                      agrees=ok, steps={"F(x, K(x)) with F = y (eq. 5)": psi},
                      note="psi(x) = F(x, K(x)) with F(x, y) = y and K from eq. (2).")


def eq8() -> Derivation:
    rhs = _psi(CGEN) + XIV
    ok = _mat_zero(rhs - (_G(CGEN * XV) + XIV))
    return Derivation("eq8", printed="x_{t+1} = G(C x_t) + xi_{t+1}", derived=rhs, agrees=ok,
                      steps={"eq. 6 with psi of eq. 7": rhs},
                      note="Eq. (6) with psi from eq. (7).")


def eq8_jacobian() -> Derivation:
    J = _psi(CGEN).jacobian(XV)
    zv = CGEN * XV
    expected = sp.diag(1 - sp.tanh(zv[0]) ** 2, 1 - sp.tanh(zv[1]) ** 2) * CGEN
    return Derivation("eq8.jacobian", printed="D psi(x) = diag(g'(Cx)) C", derived=J,
                      agrees=_mat_zero(J - expected), steps={"Jacobian": J},
                      note="J_ij = (1 - tanh(z_i)^2) C_ij with z = Cx (sympy jacobian).")


def eq8_symmetry() -> Derivation:
    odd = _mat_zero(_psi(CGEN, -XV) + _psi(CGEN))
    sig = sp.Symbol("sigma", positive=True)
    xn, xo = sp.symbols("xn xo", real=True)
    kern = sp.exp(-(xn - sp.tanh(c * xo)) ** 2 / (2 * sig**2))
    kern_sym = _zero(kern.subs({xn: -xn, xo: -xo}, simultaneous=True) - kern)
    return Derivation("eq8.symmetry", printed="psi(-x) = -psi(x) (directional symmetry)",
                      derived=sp.simplify(_psi(CGEN, -XV) + _psi(CGEN)),
                      agrees=odd and kern_sym,
                      steps={"psi(-x) + psi(x)": 0 if odd else "nonzero",
                             "Gaussian kernel p(-x'|-x) = p(x'|x)": kern_sym},
                      note="psi is odd for every C; with symmetric noise the transition kernel "
                           "is invariant under x -> -x, so the branches +-u are equivalent.")


def eq9() -> Derivation:
    fp = _psi(CDIAG) - XV  # eq. 8 without noise, C = diag(c, c): x = psi(x)
    ok = _zero(fp[0] - (sp.tanh(c * xa) - xa)) and _zero(fp[1] - (sp.tanh(c * xb) - xb))
    zero_fp = _zero(sp.tanh(c * 0) - 0)
    return Derivation("eq9", printed=sp.Eq(x, sp.tanh(c * x)), derived=sp.Eq(XV, _psi(CDIAG)),
                      agrees=ok and zero_fp,
                      steps={"x - psi(x) componentwise": fp, "x = 0 is a fixed point": zero_fp},
                      note="Each channel's noiseless fixed-point equation is x = tanh(cx); the "
                           "real roots are found numerically in predinfo_theory.dynamics.")


def eq9_stability() -> Derivation:
    slope = sp.diff(sp.tanh(c * x), x)  # derivative of the map
    at0 = slope.subs(x, 0)
    # at x* = u > 0 with z = c u: c = z / tanh(z), so L = c sech^2(z) = 2z / sinh(2z)
    Lu = slope.subs(x, u).subs({c: z / sp.tanh(z), u: sp.tanh(z)}, simultaneous=True)
    L_closed = 2 * z / sp.sinh(2 * z)
    closed_ok = _zero((Lu - L_closed).rewrite(sp.exp))
    # sinh(w) - w > 0 for w > 0: zero at 0 and derivative cosh(w) - 1 = 2 sinh(w/2)^2 >= 0
    dh = sp.diff(sp.sinh(w) - w, w)
    grows = _zero(dh - 2 * sp.sinh(w / 2) ** 2) and (sp.sinh(w) - w).subs(w, 0) == 0
    return Derivation(
        "eq9.stability", printed="x*=0 stable for 0<c<1; +-u stable for c>1",
        derived={"L(0)": at0, "L(u)": L_closed}, agrees=(at0 == c) and closed_ok and grows,
        steps={"map slope": slope, "L at 0": at0, "L at u (z = cu)": L_closed,
               "d/dw (sinh w - w)": dh, "sinh(w) > w for w > 0": grows},
        note="L(0) = c: 0 is stable iff c < 1 (for c > 0). At +-u, L = 2z/sinh(2z) with "
             "z = cu > 0, and sinh(w) > w gives 0 < L < 1: +-u are stable whenever they exist.")


@cache
def _fp_cubic():
    """The fixed-point equation with tanh truncated at third order, and its roots."""
    series = sp.series(sp.tanh(z), z, 0, 5).removeO()  # z - z^3/3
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
    ts = sp.series(sp.tanh(z), z, 0, 2 * order + 2).removeO()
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


def eq10() -> Derivation:
    series, eq, sols = _fp_cubic()
    printed = sp.sqrt(3 * (c - 1) / c**3)
    derived = eq10_expr()
    ok = _zero(derived - printed)
    a = eq10_series(2)
    lead = sp.sqrt(delta) * a[0]
    lead_ok = _zero(sp.series(printed.subs(c, 1 + delta), delta, 0, 1).removeO() - lead)
    return Derivation(
        "eq10", printed=sp.Eq(sp.Symbol("x*"), printed), derived=derived, agrees=ok and lead_ok,
        steps={"tanh series": series, "cubic FP equation": eq, "nonzero roots": sols,
               "exact u leading term (c = 1 + delta)": lead},
        note="Dividing x = cx - (cx)^3/3 by x gives x^2 = 3(c-1)/c^3: the printed solution, "
             "whose leading term sqrt(3 delta) equals that of the exact root.")


def eq10_intermediate() -> Derivation:
    series, eq, _ = _fp_cubic()
    printed = sp.Eq(x, c * x - (c * x / 3) ** 3)
    agrees = _zero(printed.rhs - eq.rhs)
    psols = sp.solve(sp.cancel((printed.rhs - x) / x), x)
    ppos = [s for s in psols if s.subs(c, 2).is_positive][0]
    consistent = _zero(ppos - sp.sqrt(3 * (c - 1) / c**3))
    corrected_ok = _zero(eq10_expr() - sp.sqrt(3 * (c - 1) / c**3))
    return Derivation(
        "eq10.intermediate", printed=printed, derived=eq, agrees=agrees, corrected=eq,
        steps={"tanh series": series, "derived FP equation": eq,
               "positive root of the printed form": ppos,
               "printed form consistent with printed solution": consistent,
               "corrected verified": corrected_ok},
        note="The printed x = cx - (cx/3)^3 would give x* = sqrt(27(c-1)/c^3); the series gives "
             "x = cx - (cx)^3/3, whose root is the printed eq. (10).")


def eq10_error() -> Derivation:
    a = eq10_series(3)
    exact = sp.sqrt(delta) * sum(an * delta**n for n, an in enumerate(a))
    approx = sp.sqrt(3 * (c - 1) / c**3).subs(c, 1 + delta)
    rel = sp.series((approx - exact) / exact, delta, 0, 3).removeO()
    lead = sp.Rational(-3, 5) * delta
    ok = _zero(sp.expand(rel).coeff(delta, 1) * delta - lead)
    return Derivation(
        "eq10.error", printed="x* ~ +-sqrt(3(c-1)/c^3) for small u (leading order)",
        derived=rel, agrees=ok,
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
