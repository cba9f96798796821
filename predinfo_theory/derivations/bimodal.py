"""Derivations of eqs (23)-(28) and App. A.3: linearisation, unimodal and bimodal MI.

Every function of :data:`STATEMENTS` derives its result with sympy (``series``,
``integrate``, ``limit``, ``solve``) and compares it with the statement as printed
(transcribed, not corrected; eqs 23-24 are lost in the text and are compared with their
reconstruction from the surrounding text).  The near-bifurcation and large-``c``
asymptotics and the monotonicity claim live in :mod:`.asymptotics` (its own
``STATEMENTS``).

The building blocks and the expression functions (numeric twins in
:mod:`predinfo_theory.closed_form`: :func:`mi_unimodal_expr` (``eq25``),
:func:`mi_bimodal_expr` (``eq26``), :func:`mi_unimodal_log1p_expr` (``eq25_log1p``, the
same for tiny ``L``)) are in :mod:`.bimodal_model` and re-exported here.

Conventions: ``u = |x*|``; integrals that need ``1 - L^2 > 0`` are done in the positive
symbol ``omega = 1 - L^2`` and mapped back (all densities depend on ``L`` only via
``L^2``); entropies in bits.
"""

from __future__ import annotations

import sympy as sp

from ..symbols import J, L, c, c_eff, dx, dx1, g_f, s, sigma, u, var, x, xi, xstar, z
from . import Derivation, bimodal_model
from ._exact import with_g
from ._exact import zero as _zero
from .bimodal_model import (
    LN2,
    _as_log,
    _bimodal_parts,
    _expect,
    _joint_mode_entropy,
    _ln,
    _mode_var_omega,
    _normal,
    _q_plus,
    _to_L,
    _y,
    a,
    gaussian_entropy_expr,
    joint_separation_expr,
    mi_bimodal_expr,
    mi_unimodal_expr,
    mi_unimodal_log1p_expr,  # noqa: F401  (re-exported: __all__ below)
    mixture_gap_bound,
    mixture_gap_integral,
    mode_variance_expr,
    omega,
)

# the statements, and every public name of the model (imported above)
__all__ = ["STATEMENTS"]
__all__ += bimodal_model.__all__

_t = sp.Symbol("t", nonnegative=True)


def _printed_p(printed, sign):
    """p+- of App. A.3 as printed (sign=+1: p+, with (x + |x*|)), from the transcription."""
    return printed["A.3.density"].subs(u, sign * u)


# ------------------------------------------------------------------ eqs 23-25
def eq23(printed):
    rhs = sp.tanh(c * (xstar + dx)) + xi
    ser = sp.series(rhs, dx, 0, 3).removeO()
    const = ser.coeff(dx, 0).subs(sp.tanh(c * xstar), xstar)   # fixed point tanh(cx*) = x*
    lin = sp.expand(const - xstar + ser.coeff(dx, 1) * dx)       # delta x_{t+1}
    gain = c * sp.diff(sp.tanh(z), z).subs(z, c * xstar)
    derived = sp.Eq(dx1, lin)
    reading = printed["eq23"].subs(L, gain)
    return Derivation(
        "eq23", printed, derived, _zero(lin - reading),
        steps={"series": ser, "fixed_point": sp.Eq(sp.tanh(c * xstar), xstar),
               "neglected_second_order": sp.simplify(ser.coeff(dx, 2)) * dx**2},
        note="Lost in the text; reconstruction dx' = L dx + xi (L as in eq. 24) compared with "
             "the first-order series of tanh(c(x*+dx)) + xi about the fixed point.")


def eq24(printed):
    rhs = sp.tanh(c * (xstar + dx)) + xi
    gain = sp.series(rhs, dx, 0, 2).removeO().coeff(dx, 1)
    reading = with_g(printed["eq24"], sp.tanh(z), g_f, z)
    at_fp = sp.simplify(gain.subs(sp.tanh(c * xstar), xstar))
    ok = (_zero(gain - reading) and gain.subs(xstar, 0) == c
          and _zero(gain.subs(xstar, -xstar) - gain))
    return Derivation(
        "eq24", printed, sp.Eq(L, gain), ok,
        steps={"at_fixed_point": sp.Eq(L, at_fp), "x_star_0": sp.Eq(L, gain.subs(xstar, 0)),
               "even_in_x_star": True},
        note="Lost; L = c g'(c x*) is the dx coefficient of eq. 23; with tanh(cx*) = x* it is "
             "L = c(1 - x*^2), equal at +-x*, and L = c at x* = 0.")


def eq25(printed):
    derived = mi_unimodal_expr()
    gain0 = (c * sp.diff(sp.tanh(z), z).subs(z, c * xstar)).subs(xstar, 0)
    return Derivation(
        "eq25", printed, derived,
        _zero(derived - printed["eq25"]) and _zero(gain0 - printed["eq25.gain"]),
        steps={"gaussian_mi": derived.subs(L, c), "L_below_bp": sp.Eq(L, gain0)},
        note="MI is invariant under the shift x -> x - x*, so the linearised channel "
             "dx' = L dx + xi has the Gaussian-channel MI (eq. 17) with c -> L; at x* = 0 "
             "L = c g'(0) = c.")


# ------------------------------------------------------------------ App. A.3 and eq 26
def a3_density(printed):
    v = _mode_var_omega()
    out, ok = {}, True
    for name, sign in (("p+", 1), ("p-", -1)):
        p = _printed_p(printed, sign).subs(L, sp.sqrt(1 - omega))
        norm = sp.simplify(sp.integrate(p, (x, -sp.oo, sp.oo)))
        mean = sp.simplify(sp.integrate(x * p, (x, -sp.oo, sp.oo)))
        var_ = sp.simplify(sp.integrate((x - mean) ** 2 * p, (x, -sp.oo, sp.oo)))
        same = _zero(p - _normal(x, -sign * u, v))
        ok = ok and norm == 1 and _zero(mean + sign * u) and _zero(var_ - v) and same
        out[name] = {"norm": norm, "mean": mean, "variance": _to_L(var_)}
    return Derivation(
        "A.3.density", printed, _normal(x, -u, mode_variance_expr()), ok, steps=out,
        note="Printed p+- are normalised Gaussians with variance sigma^2/(1-L^2) (the solved "
             "stationary variance of the linearised channel); p+ is centred at -|x*| (it has "
             "(x + |x*|)), a harmless labelling.")


def mixture_entropy(printed):
    v = _mode_var_omega()
    p_r, p_l = _normal(x, u, v), _normal(x, -u, v)
    p = (p_r + p_l) / 2
    ratio = sp.exp(-2 * u * x / v)
    identity = _zero(p_l / p_r - ratio) and _zero(p.subs(x, -x) - p)
    split = _zero(_ln(p) - (_ln(p_r) - LN2 + sp.log(1 + ratio)))
    a_of = u / sp.sqrt(v)
    # X = u + sqrt(v) Y0 with Y0 ~ N(0, 1): 2uX/v = 2a(a + Y0), i.e. 2aY with Y ~ N(a, 1)
    standard = _zero(2 * u * (u + sp.sqrt(v) * _y) / v - 2 * a_of * (a_of + _y))
    ln_bound = sp.simplify(sp.diff(_t - sp.log(1 + _t), _t))           # t/(1+t) >= 0
    bound = mixture_gap_bound()
    lim = sp.limit(bound, a, sp.oo)
    rate = sp.limit(bound * a * sp.exp(a**2 / 2), a, sp.oo)
    hp = gaussian_entropy_expr().subs(var, v)
    line1 = sp.simplify(-2 * _expect(_ln(p_r / 2) / 2, u, v) / LN2)
    ok = identity and split and standard and lim == 0 and _zero(line1 - (1 + hp))
    hx = sp.Symbol("H_X")
    return Derivation(
        "A.3.mixture_entropy", printed,
        sp.Eq(hx, _to_L(1 + hp) - mixture_gap_integral(a) / LN2), ok,
        steps={"ratio_p-_over_p+": ratio, "symmetric": True,
               "ln_p": "ln p_+ - ln 2 + ln(1 + e^{-2ux/v})", "a": _to_L(a_of),
               "gap_nonnegative": True, "ln(1+t)<=t via derivative": ln_bound,
               "gap_bound": bound, "bound_limit": lim, "bound_rate_times_a_exp": rate,
               "line1_value": _to_L(line1)},
        note="Exact: H(X) = 1 + H(p+) - Delta(a)/ln 2 bits with a = |x*|/sd; 0 <= Delta(a) <= "
             "B(a) -> 0 (B ~ rate * e^{-a^2/2}/a), so the printed equality holds in the "
             "limit of negligible overlap.")


def a3_line2(printed):
    p = _printed_p(printed, 1).subs(L, sp.sqrt(1 - omega))
    v = _mode_var_omega()
    if not _zero(p - _normal(x, -u, v)):                     # A.3.density
        raise ArithmeticError("printed p+ is not N(-|x*|, sigma^2/(1-L^2))")
    ip = _expect(_ln(p), -u, v) / LN2                           # int p+ log2 p+
    lhs = sp.simplify(-2 * _expect(_ln(p / 2) / 2, -u, v) / LN2)
    line = printed["A.3.line2"].subs(J, ip)           # J = int p+ log2 p+
    corrected = 1 - ip
    agrees, corrected_ok = _zero(lhs - line), _zero(lhs - corrected)
    return Derivation(
        "A.3.line2", printed, _to_L(lhs), agrees,
        steps={"int_p_log2_p": _to_L(sp.simplify(ip)),
               "printed_minus_derived": _to_L(sp.simplify(line - lhs))},
        corrected=_to_L(sp.simplify(corrected)), erratum=not agrees and corrected_ok,
        note="-2 int (p+/2) log2(p+/2) = 1 - int p+ log2 p+: the printed '1 + int p+ log2 p+' "
             "has the sign of the integral wrong (the next line uses the right sign).")


def a3_line3(printed):
    hp = gaussian_entropy_expr().subs(var, _mode_var_omega())
    derived = sp.expand(_to_L(1 + hp))
    line = printed["A.3.line3"]
    corrected = 1 + sp.log(2 * sp.pi * sp.E * sigma**2 / (1 - L**2), 2) / 2
    # A.2 as printed: H(X,S) = log2(2 pi sigma^2) - 1/2 log2(1 - c^2) + 1 (same slip), + 1 bit
    a2_joint = 1 + printed["A.2.joint_entropy"].subs(c, L)
    i_printed_consts = sp.expand(sp.expand_log(2 * line - a2_joint, force=True))
    agrees, corrected_ok = _zero(derived - line), _zero(derived - corrected)
    return Derivation(
        "A.3.line3", printed, derived, agrees, corrected=corrected,
        erratum=not agrees and corrected_ok,
        steps={"printed_minus_derived": sp.simplify(sp.expand_log(line - derived,
                                                                  force=True)),
               "offset_bits": float(sp.expand_log(derived - line, force=True)),
               "I_with_printed_constants": i_printed_consts},
        note="In bits the Gaussian entropy is 1/2 log2(2 pi e v): the printed '1/2' should be "
             "1/(2 ln 2) = log2(e)/2 (0.221 bits more).  The same slip in A.2's H(X,S) "
             "('+1' for log2 e) cancels in 2H(X) - H(X,S), so eq. 26 is unaffected.")


def a3_joint(printed):
    hq = _joint_mode_entropy()
    v = _mode_var_omega()
    qp = _q_plus(1)
    # x-marginal of the persisting mode: mean u, variance L^2 v + sigma^2 = v (stationarity)
    marg_var = sp.simplify((L**2 * v + sigma**2 - v).subs(omega, 1 - L**2))
    sym = _zero(_q_plus(-1) - qp.subs({x: -x, s: -s}))
    d2 = joint_separation_expr()
    a2 = _to_L(u**2 / v)
    ok = marg_var == 0 and sym and _zero(d2 - 2 * u**2 * (1 - L) / sigma**2)
    hxs = sp.Symbol("H_XS")
    return Derivation(
        "A.3.joint", printed,
        sp.Eq(hxs, 1 + _to_L(hq) - mixture_gap_integral(sp.sqrt(d2)) / LN2), ok,
        steps={"q+": qp, "H(q+)": _to_L(hq), "marginal_variance_residual": marg_var,
               "q-(x,s)=q+(-x,-s)": sym, "d2": d2, "a2": sp.simplify(a2),
               "d2_over_a2": sp.simplify(d2 / a2)},
        note="Joint of one mode: x_t ~ N(+-u, v), x_{t+1} | x_t ~ N(+-u + L(x_t -+ u), sigma^2) "
             "(no switching in one step).  The same lemma as for H(X) gives H = 1 + H(q+) - "
             "Delta(d)/ln 2 with d^2 = 2u^2(1-L)/sigma^2 >= a^2; Delta(d) -> 0.")


def eq26(printed):
    hp, hq, h_x, h_xs = _bimodal_parts()
    derived = mi_bimodal_expr()
    extra = sp.simplify(sp.expand_log(derived - _as_log(mi_unimodal_expr()), force=True))
    return Derivation(
        "eq26", printed, derived, _zero(derived - printed["eq26"]) and extra == 1,
        steps={"H(X)": _to_L(h_x), "H(X_{t+1},X_t)": _to_L(h_xs), "minus_eq25": extra,
               "finite_overlap": "I_model = eq26 - (2 Delta(a) - Delta(d)) / ln 2"},
        note="I = 2H(X) - H(X_{t+1},X_t) with both entropies in the negligible-overlap limit; "
             "the extra bit over eq. 25 is the branch (mode) identity.")


# ------------------------------------------------------------------ eqs 27-28
def eq27(printed):
    gam = printed["eq27"]
    zp = sp.Symbol("z_pos", positive=True)
    identity = _zero(gam.subs(z, c * x) * c * x - sp.tanh(c * x))
    even = _zero(gam.subs(z, -z) - gam)
    lim0 = sp.limit(gam, z, 0)
    ser = sp.series(gam, z, 0, 6)
    deriv = sp.simplify(sp.diff(z - sp.tanh(z), z) - sp.tanh(z) ** 2)
    zeros = sp.solveset(sp.tanh(z) ** 2, z, sp.S.Reals)
    positive = sp.tanh(zp).is_positive and (z - sp.tanh(z)).subs(z, 0) == 0
    ok = (identity and even and lim0 == 1 and deriv == 0 and zeros == sp.FiniteSet(0)
          and bool(positive))
    return Derivation(
        "eq27", printed,
        sp.And(sp.Lt(gam.subs(z, zp), 1), sp.Gt(gam.subs(z, zp), 0)), ok,
        steps={"tanh(cx) = gamma(cx) c x": identity, "even": even, "gamma(0)": lim0,
               "series": ser, "d/dz(z - tanh z) - tanh^2 z": deriv, "zeros_of_tanh^2": zeros},
        note="f(z) = z - tanh z has f(0) = 0 and f' = tanh^2 z > 0 for z != 0, so tanh z < z "
             "for z > 0; with tanh z > 0 and evenness, 0 < gamma(z) < 1 for z != 0.  Hence "
             "c_eff = c <gamma(cx)> < c for any density not concentrated at 0 (printed "
             "'c_eff = gamma(x) c': the average brackets and the argument cx are lost).")


def eq28(printed):
    from .gaussian import mi_expr

    derived = sp.simplify(mi_expr().subs(c, c_eff))
    return Derivation(
        "eq28", printed, derived, _zero(derived - printed["eq28"]),
        steps={"eq17": mi_expr()},
        note="Eq. 17 with c -> c_eff (real only for c_eff < 1); its error against the exact "
             "MI is measured elsewhere (eq28.meanfield_error).")


STATEMENTS = {
    "eq23": eq23, "eq24": eq24, "eq25": eq25, "eq26": eq26, "eq27": eq27, "eq28": eq28,
    "A.3.density": a3_density, "A.3.mixture_entropy": mixture_entropy,
    "A.3.line2": a3_line2, "A.3.line3": a3_line3, "A.3.joint": a3_joint,
}
