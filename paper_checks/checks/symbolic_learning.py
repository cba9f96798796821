"""Checks of the learning rule, eqs (29)-(30), (34)-(35) and App. A.4 (sympy + numerics).

Every row runs a derivation of :mod:`predinfo_theory.derivations.learning_rule` and, where
a number or a sign is claimed, measures it by an independent numeric route: the
stationary point by sympy ``nsolve`` (40 digits), mpmath ``findroot`` and scipy
``fsolve``; the total derivative against finite differences of
:func:`predinfo_theory.dynamics.linear_gain`; the multichannel gradient against finite
differences of the numpy Lyapunov route and a run of :func:`predinfo_theory.learn_loop`.
"""

from __future__ import annotations

import math

import numpy as np

from paper_checks import Outcome, Status, check
from paper_checks.checks._derived import derivation_row

EXACT = "exact (sympy: rational cancel / simplify)"
C_PRINTED = 1.191


def _derive(pid):
    from predinfo_theory.derivations import learning_rule

    return learning_rule.STATEMENTS[pid]()


def _row(pid, claim, tolerance=EXACT, **kw):
    return derivation_row(_derive(pid), claim, tolerance=tolerance, **kw)


@check("A.4", paper_ref="App. A.4", kind="equation")
def a4(ctx):
    return _row("A.4", "dI/dc via the chain rule dI/dL * dL/dc, x at the fixed point held "
                "fixed; I = theta - 1/2 log2(1 - L^2)",
                observed="direct d/dc of theta - 1/2 log2(1 - c^2 g'(cx)^2) equals the "
                "chain-rule product")


@check("A.4.dI_dL", paper_ref="App. A.4", kind="equation")
def a4_di_dl(ctx):
    return _row("A.4.dI_dL", "dI/dL = dI~/dL = L/((1 - L^2) ln 2) = (1/ln 2) e^{(2 ln 2) I~} L",
                observed="dI/dL = L/((1 - L^2) ln 2); e^{(2 ln 2) I~} = 1/(1 - L^2)")


@check("A.4.dL_dc", paper_ref="App. A.4", kind="equation")
def a4_dl_dc(ctx):
    return _row("A.4.dL_dc", "dL/dc = g'(z) + c x g''(z); g' = 1 - g^2, g'' = -2 g g'; "
                "dL/dc = (1 - 2 z g(z)) g'(z)",
                observed="both printed lines equal d/dc [c g'(cx)] at fixed x; g' = 1 - g^2 "
                "and g'' = -2 g g' derived for g = tanh")


@check("A.4.dI_dc", paper_ref="App. A.4", kind="equation")
def a4_di_dc(ctx):
    return _row("A.4.dI_dc", "dI/dc = L g'(z)/ln2 e^{(2 ln 2) I~} (1 - 2 z g(z))",
                observed="equal to the product of the derived dI/dL and dL/dc")


@check("A.4.total_derivative", paper_ref="App. A.4", kind="claim")
def a4_total(ctx):
    from predinfo_theory.closed_form import numeric
    from predinfo_theory.dynamics import linear_gain

    d = _derive("A.4.total_derivative")
    f = numeric("A.4.total_dL_dc")
    zz = np.linspace(1e-3, 12.0, 4000)
    vals = f(zz)
    all_neg = bool(np.all(vals < 0))
    # independent route: central differences of L(c) = c g'(c x*(c)) from dynamics
    cs = np.array([1.02, 1.1, 1.191, 1.5, 2.0, 3.0])
    h = 1e-6
    fd = (np.asarray(linear_gain(cs + h)) - np.asarray(linear_gain(cs - h))) / (2 * h)
    from predinfo_theory.dynamics import stable_fixed_point

    z_of_c = cs * np.asarray(stable_fixed_point(cs))
    sym = f(z_of_c)
    fd_err = float(np.max(np.abs(fd - sym)))
    below = (linear_gain(0.9 + h) - linear_gain(0.9 - h)) / (2 * h)
    # ascent on I = theta - 1/2 log2(1 - L(c)^2) with the total derivative, in steps of
    # 0.002 along sign(dI/dc) (dI/dc diverges at c = 1), from c = 1.6 and c = 0.6
    ends = []
    for c in (1.6, 0.6):
        for _ in range(400):
            L = float(linear_gain(c))
            dLdc = 1.0 if c < 1 else float(f(c * float(stable_fixed_point(c))))
            c += 0.002 * math.copysign(1.0, L / ((1 - L * L) * math.log(2)) * dLdc)
        ends.append(c)
    ok = d.agrees and all_neg and fd_err < 1e-6 and abs(below - 1.0) < 1e-8 \
        and abs(ends[0] - 1) < 0.005 and abs(ends[1] - 1) < 0.005
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="including the dependence of x on c the gradient ... drives c to the BP at c = 1"
              " (paper: 'gradient descent'; ascent of I is meant)",
        observed=f"dL/dc (total) = g'(z)(t - z(1+t^2))/(t(1-L)), t = tanh z: max over "
                 f"z in (0, 12] = {vals.max():.3e} < 0 (c > 1); dL/dc = 1 below the BP; "
                 f"vs finite differences of linear_gain: max err {fd_err:.1e}; "
                 f"ascent from c = 1.6 / 0.6 ends at {ends[0]:.4f} / {ends[1]:.4f}",
        tolerance="sign exact (sympy); finite differences 1e-6; ascent ends within 0.005 of 1",
        message=d.note,
        values={"max_total_dLdc": float(vals.max()), "fd_err": fd_err, "ascent_ends": ends})


@check("eq29", paper_ref="Eq. (29), Sec. 5", kind="equation")
def eq29(ctx):
    return _row("eq29", "Delta c = eps0 dI(X_{t+1}; X_t)/dc (gradient ascent)",
                observed="I(c + eps0 dI/dc) - I(c) = eps0 (dI/dc)^2 + O(eps0^2) (derived)")


@check("eq34", paper_ref="Eq. (34), App. A.4", kind="equation")
def eq34(ctx):
    from predinfo_theory.closed_form import numeric

    d = _derive("eq34")
    # numeric: eps0 dI/dc / (eps_printed (1 - 2 c x g)) on random points = 1/ln 2
    rng = ctx.rng("eq34")
    c = rng.uniform(0.2, 3.0, 200)
    x = rng.uniform(-1.0, 1.0, 200)
    L = c * (1 - np.tanh(c * x) ** 2)
    keep = np.abs(L) < 0.99
    c, x = c[keep], x[keep]
    ratio = numeric("A.4.dI_dc")(c, x) / (numeric("eq34")(1.0, c, x)
                                          * (1 - 2 * c * x * np.tanh(c * x)))
    err = float(np.max(np.abs(ratio * math.log(2) - 1)))
    return _row("eq34", "eps = eps0 e^{(2 ln 2) I~} (1 - g^2(z))^2 c (absorbing constants "
                "into eps0)", extra_ok=err < 1e-9,
                observed=f"eps0 dI/dc = (1/ln 2) eps (1 - 2 c x g(cx)) exactly (derived ratio "
                         f"{d.derived}); absorbed constant 1/ln 2; numeric max |ratio ln2 - 1| "
                         f"= {err:.1e} on {keep.sum()} points",
                values={"absorbed_constant": 1 / math.log(2), "numeric_err": err})


@check("eq35", paper_ref="Eq. (35), App. A.4", kind="equation")
def eq35(ctx):
    return _row("eq35", "Delta c = eps - 2 eps c x g(cx)",
                observed="eq (29) with the derived dI/dc and eps of eq (34) (1/ln 2 absorbed)")


@check("eq30", paper_ref="Eq. (30), Sec. 5", kind="equation")
def eq30(ctx):
    return _row("eq30", "Delta c = eps - 2 eps c x_t y_t",
                observed="eq (35) with x -> x_t and g(cx) -> y_t = g(c x_t)")


@check("eq30.stationary", paper_ref="Eq. (30), Sec. 5", kind="equation")
def eq30_stationary(ctx):
    import mpmath as mp
    from scipy.optimize import fsolve

    from predinfo_theory.learning import learning_rule_fixed_point

    d = _derive("eq30.stationary")
    c_sym = float(d.steps["c"])
    with mp.workdps(40):
        xm = mp.findroot(lambda v: v - mp.tanh(1 / (2 * v)), mp.mpf("0.65"))
        c_mp = 1 / (2 * xm * xm)
        diff_mp = float(abs(c_mp - d.steps["c"]))
    sol = fsolve(lambda v: [1 - 2 * v[0] * v[1] ** 2, v[1] - np.tanh(v[0] * v[1])],
                 [1.2, 0.65], xtol=1e-15)
    c_pkg, _ = learning_rule_fixed_point()
    d_sc, d_pkg = abs(sol[0] - c_sym), abs(c_pkg - c_sym)
    rounding_ok = abs(c_sym - C_PRINTED) <= 5e-4
    ok = d.agrees and rounding_ok and diff_mp < 1e-30 and d_sc < 1e-12 and d_pkg < 1e-14
    return Outcome(
        Status.VERIFIED if ok else Status.FAILED,
        claim="1 = 2cxy = 2cx^2 and x = tanh(cx): numerical solution c = 1.191",
        observed=f"c = {mp.nstr(d.steps['c'], 20)}, x = {mp.nstr(d.steps['x'], 20)} "
                 f"(sympy nsolve, 40 digits; mpmath findroot differs by {diff_mp:.0e}, scipy "
                 f"fsolve by {d_sc:.1e}, learning_rule_fixed_point by {d_pkg:.1e}); 1.191 is "
                 f"the correct rounding",
        tolerance="printed value = correct 4-digit rounding; routes agree to 1e-12",
        message=d.note, values={"c": c_sym, "x": float(d.steps["x"]),
                                "scipy_diff": float(d_sc), "package_diff": float(d_pkg)})


@check("eq30.anti_hebbian", paper_ref="Eq. (30), Sec. 5", kind="claim")
def eq30_anti_hebbian(ctx):
    from predinfo_theory import learn_map, simulate_map
    from predinfo_theory.closed_form import numeric

    d = _derive("eq30.anti_hebbian")
    rule = numeric("eq30")
    eps = 1e-3
    rows, ok_num = [], True
    for c in (0.5, 1.0, 1.5, 3.0):
        xs = simulate_map(c, 0.1, 20001, x0=0.0, burn_in=500, rng=ctx.rng(f"ah{c}"))[:, 0]
        x, y = xs[:-1], np.tanh(c * xs[:-1])
        dc = rule(eps, c, x, y)
        corr = float(np.corrcoef(x, y)[0, 1])
        term = float(np.mean(dc - eps))  # the correlation term -2 eps c <x y>
        slope = float(np.polyfit(x * y, dc, 1)[0])
        ok_num &= corr > 0 and term < 0 and abs(slope + 2 * eps * c) < 1e-12 \
            and bool(np.all(dc <= eps + 1e-18))
        rows.append((c, corr, term / eps, slope / eps))
    # learning from a strongly correlated start lowers c
    r = learn_map(3.0, 0.1, 2000, eps=0.01, x0=0.5, rng=ctx.rng("ah-learn"), progress=False)
    ok_num &= bool(r.c_final[0] < 3.0)
    obs = "; ".join(f"c={c}: corr(x,y)={k:.3f}, <-2cxy>={t:.3f}, slope/eps={s:.3f}"
                    for c, k, t, s in rows)
    return _row("eq30.anti_hebbian", "besides the constant driving term it has an "
                "anti-Hebbian structure", extra_ok=ok_num,
                observed=f"d(Delta c)/d(x_t y_t) = {d.derived}; c x_t y_t = z tanh z >= 0, so "
                         f"Delta c <= eps at every step; noisy map (sigma = 0.1, 20000 steps): "
                         f"{obs}; learning from c0 = 3 lowers c to {r.c_final[0]:.3f} in 2000 "
                         f"steps", tolerance=EXACT + "; slope to 1e-12",
                values={"rows": [list(v) for v in rows]})


@check("eq35.multichannel.lyapunov", paper_ref="Eq. (35), App. A.4 (generalised)",
       kind="equation")
def mc_lyapunov(ctx):
    from predinfo_theory.learning import loop_mi_gradient

    rng = ctx.rng("mc")
    errs = []
    for _ in range(20):
        C = rng.uniform(-0.7, 0.7, (2, 2))
        x = rng.uniform(-0.6, 0.6, 2)
        _, g, _ = loop_mi_gradient(C, x)
        h, fd = 1e-6, np.zeros((2, 2))
        for i in range(2):
            for j in range(2):
                e = np.zeros((2, 2))
                e[i, j] = h
                fd[i, j] = (loop_mi_gradient(C + e, x)[0] - loop_mi_gradient(C - e, x)[0]) / (2 * h)
        errs.append(float(np.max(np.abs(fd - g))))
    err = max(errs)
    return _row("eq35.multichannel.lyapunov", "(generalisation, not printed) 2-D loop: "
                "I = 1/2 log2 det(Sigma/sigma^2), Sigma = J Sigma J^T + sigma^2 1",
                extra_ok=err < 1e-6,
                observed=f"dI/dJ = M J S / ln 2 with M = J^T M J + S^-1 (identity for a "
                         f"general 2x2 J); numpy loop_mi_gradient vs finite differences on "
                         f"20 random (C, x): max err {err:.1e}",
                tolerance=EXACT + "; finite differences 1e-6", values={"fd_err": err})


@check("eq35.multichannel.gradient", paper_ref="Eq. (35), App. A.4 (generalised)",
       kind="equation")
def mc_gradient(ctx):
    return _row("eq35.multichannel.gradient", "(generalisation) dI/dC for J = diag(g'(Cx)) C "
                "at diagonal C, x held fixed",
                observed="dI/dC_kl = g'(z_k) kappa_k (delta_kl - 2 c_k y_k x_l), "
                         "kappa_k = L_k/((1 - L_k^2) ln 2); online rule "
                         "Delta C = eps (1 - 2 diag(C) y_t x_t^T)")


@check("eq35.multichannel.reduction", paper_ref="Eq. (35), App. A.4 (generalised)",
       kind="equation")
def mc_reduction(ctx):
    from predinfo_theory.learning import learn_loop, learning_rule_fixed_point

    c_star, _ = learning_rule_fixed_point()
    r = learn_loop(np.diag([1.5, 0.9]), 0.0, 20000, eps=0.01, rule="diagonal", x0=(0.5, 0.5))
    err_diag = float(np.max(np.abs(np.diag(r.C_final[0]) - c_star)))
    n = 40000 if not ctx.full else 400000
    rn = learn_loop(1.2 * np.eye(2), 0.06, n, eps=1e-3, rule="local", n_chains=2,
                    x0=(0.5, 0.5), rng=ctx.rng("mc-red"))
    off = float(np.max(np.abs(rn.C_mean[:, [0, 1], [1, 0]])))
    return _row("eq35.multichannel.reduction", "C = diag(c, c): rule (35) per channel",
                extra_ok=err_diag < 1e-8 and off < 0.05,
                observed=f"symbolic: eps0 dI/dC_kk = eps0 dI/dc of App. A.4 (same eps as eq 34);"
                         f" learn_loop(rule='diagonal', sigma=0) reaches c* per channel to "
                         f"{err_diag:.1e}; rule 'local' at sigma = 0.06 keeps the mean "
                         f"off-diagonals at max {off:.3f} (decorrelation), diagonal "
                         f"{np.diagonal(rn.C_mean, axis1=1, axis2=2).mean():.3f}",
                tolerance=EXACT + "; running rule 1e-8; off-diagonals < 0.05",
                values={"diag_err": err_diag, "max_offdiag_mean": off})
