"""The 2-D loop generalisation of the learning rule (not printed in the paper).

For the linearised two-channel loop ``x' = J x + xi`` the MI is ``1/2 log2 det(S)`` with
``S = J S J^T + 1`` (a discrete Lyapunov equation); its gradient in ``J`` has the adjoint
form ``M J S / ln 2``, and with ``J = diag(g'(Cx)) C`` at diagonal ``C`` it reduces to rule
(35) per channel.  :data:`STATEMENTS`: ``eq35.multichannel.lyapunov``, ``.gradient``,
``.reduction`` (kind ``extension``: beyond the paper).

May import: sympy, :mod:`..symbols`, :mod:`.learning_rule`, :mod:`._exact` and
:mod:`predinfo_theory.derivations` (the package-internal ``Derivation``).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..symbols import C11, C12, C21, C22, c, eps0, x, x_1, x_2
from . import Derivation
from ._exact import zero as _zero
from .learning_rule import LN2, _g, _gp, _rsimp, dI_dc_expr, eps_expr

__all__ = ["STATEMENTS", "lyapunov_gradient", "channel_gradient_at_diagonal"]


@lru_cache(maxsize=1)
def _symbolic_lyapunov():
    """2-D AR(1) ``x' = J x + xi``, ``xi ~ N(0, sigma^2 1)``: ``S = Sigma/sigma^2`` solves
    ``S = J S J^T + 1``; ``I = 1/2 log2 det S``.  Returns ``(J, S, I, symbols)``."""
    a, b, d, e = sp.symbols("J11 J12 J21 J22", real=True)
    J = sp.Matrix([[a, b], [d, e]])
    s11, s12, s22 = sp.symbols("s11 s12 s22")
    S = sp.Matrix([[s11, s12], [s12, s22]])
    R = S - J * S * J.T - sp.eye(2)
    sol = sp.solve([R[0, 0], R[0, 1], R[1, 1]], [s11, s12, s22], dict=True)[0]
    S = S.subs(sol)
    mi = sp.log(S.det()) / (2 * LN2)
    return J, S, mi, (a, b, d, e)


def lyapunov_gradient():
    """Derive ``dI/dJ`` of the 2-D Gaussian AR(1) and the adjoint form ``M J S / ln 2``.

    Returns ``(K_direct, K_adjoint, J)``: the entrywise ``diff`` of ``1/2 log2 det S(J)``
    and ``M J S / ln 2`` with ``M`` solving the adjoint Lyapunov equation
    ``M = J^T M J + S^{-1}``.
    """
    J, S, mi, _ = _symbolic_lyapunov()
    K = sp.Matrix(2, 2, lambda i, j: sp.diff(mi, J[i, j]))
    m11, m12, m22 = sp.symbols("m11 m12 m22")
    M = sp.Matrix([[m11, m12], [m12, m22]])
    R = M - J.T * M * J - S.inv()
    sol = sp.solve([R[0, 0], R[0, 1], R[1, 1]], [m11, m12, m22], dict=True)[0]
    return K, M.subs(sol) * J * S / LN2, J


def channel_gradient_at_diagonal():
    """``dI/dC`` for ``J = diag(g'(C x)) C`` (x held fixed), at ``C = diag(c1, c2)``.

    Returns ``(grad, expected, syms)``: the chain-rule gradient through the exact
    Lyapunov solution, and the closed form
    ``g'(z_k) kappa_k (delta_kl - 2 c_k g(z_k) x_l)``,
    ``kappa_k = L_k / ((1 - L_k^2) ln 2)``, ``L_k = c_k g'(z_k)``, ``z_k = c_k x_k``.
    """
    J, S, mi, jsyms = _symbolic_lyapunov()
    c1, c2 = sp.symbols("c1 c2", positive=True)
    # the 2-D sensor components of symbols (not symbols.x1, which is x_{t+1})
    x1, x2 = x_1, x_2
    C = sp.Matrix(2, 2, [C11, C12, C21, C22])
    xv = sp.Matrix([x1, x2])
    zv = C * xv
    Jc = sp.diag(*[_gp(zv[i]) for i in range(2)]) * C
    at = {C[0, 0]: c1, C[0, 1]: 0, C[1, 0]: 0, C[1, 1]: c2}
    # dI/dJ at a diagonal J (rational in J11, J22), then J11 = L1, J22 = L2
    diag_j = {jsyms[1]: 0, jsyms[2]: 0}
    Kdiag = sp.Matrix(2, 2, lambda i, j: sp.cancel(sp.diff(mi, J[i, j]).subs(diag_j)))
    K = Kdiag.subs({jsyms[0]: Jc[0, 0].subs(at), jsyms[3]: Jc[1, 1].subs(at)})
    grad = sp.zeros(2, 2)
    for k in range(2):
        for m in range(2):
            grad[k, m] = sum(K[i, j] * sp.diff(Jc[i, j], C[k, m]).subs(at)
                             for i in range(2) for j in range(2))
    cs, xs = (c1, c2), (x1, x2)
    expected = sp.zeros(2, 2)
    for k in range(2):
        zk = cs[k] * xs[k]
        Lk = cs[k] * _gp(zk)
        kap = Lk / ((1 - Lk**2) * LN2)
        for m in range(2):
            expected[k, m] = _gp(zk) * kap * (int(k == m) - 2 * cs[k] * _g(zk) * xs[m])
    return grad, expected, (c1, c2, x1, x2)


def _mc_lyapunov(printed) -> Derivation:
    K, Kadj, J = lyapunov_gradient()
    diffs = [sp.cancel(sp.together((K[i, j] - Kadj[i, j]) * LN2))
             for i in range(2) for j in range(2)]
    ok = all(dd == 0 for dd in diffs)
    return Derivation(
        "eq35.multichannel.lyapunov",
        printed={"(not in the paper)": "2-D loop: I = 1/2 log2 det(Sigma / sigma^2)"},
        derived=Kadj, agrees=ok,
        steps={"S = J S J^T + 1 solved": True, "dI/dJ = M J S / ln 2": Kadj},
        note="exact for the linearised 2-D loop with isotropic white noise: "
             "M = J^T M J + S^{-1} (adjoint discrete Lyapunov); checked against entrywise "
             "diff of 1/2 log2 det S(J) for a general 2x2 J (rational identity).")


def _mc_gradient(printed) -> Derivation:
    grad, expected, _ = channel_gradient_at_diagonal()
    ok = all(_zero(grad[i, j] - expected[i, j]) for i in range(2) for j in range(2))
    return Derivation(
        "eq35.multichannel.gradient",
        printed={"(not in the paper)": "dI/dC for J = diag(g'(Cx)) C, x held fixed"},
        derived=grad, agrees=ok,
        steps={"at C = diag(c1, c2)": expected},
        note="dI/dC_kl = g'(z_k) kappa_k (delta_kl - 2 c_k y_k x_l) at diagonal C: with the "
             "positive row factors eps0 g'(z_k) kappa_k absorbed into eps the online rule is "
             "Delta C = eps (1 - 2 diag(C) y_t x_t^T).")


def _mc_reduction(printed) -> Derivation:
    grad, _, (c1, c2, x1, x2) = channel_gradient_at_diagonal()
    sub = {c1: c, c2: c, x1: x, x2: x}
    diag_rule = _rsimp(eps0 * grad[0, 0].subs(sub))
    one_d = _rsimp(eps0 * dI_dc_expr())
    off = _rsimp(grad[0, 1].subs(sub) / grad[0, 0].subs(sub))
    ok = _zero(diag_rule - one_d) and _zero(
        eps0 * grad[0, 0].subs(sub) - eps_expr() * (1 - 2 * c * x * _g(c * x)) / LN2)
    return Derivation(
        "eq35.multichannel.reduction",
        printed={"(not in the paper)": "C = diag(c, c): rule (35) per channel"},
        derived=diag_rule, agrees=ok,
        steps={"eps0 dI/dC_11": diag_rule, "eps0 dI/dc (1-D)": one_d,
               "dI/dC_12 / dI/dC_11": off},
        note="for C = diag(c, c) (both channels at the same fixed point) the diagonal "
             "gradient is the 1-D dI/dc of App. A.4, hence rule (35) per channel with the "
             "same eps of eq (34); the off-diagonal entries add -2 eps c y_k x_l.")


STATEMENTS = {
    "eq35.multichannel.lyapunov": _mc_lyapunov,
    "eq35.multichannel.gradient": _mc_gradient,
    "eq35.multichannel.reduction": _mc_reduction,
}
