"""Checks of the learning rule, eqs (29)-(30), (34)-(35) and App. A.4 (sympy + numerics).

Every row runs a derivation of :mod:`predinfo_theory.derivations.learning_rule` and, where
a number or a sign is claimed, measures it by an independent numeric route: the
stationary point by sympy ``nsolve`` (40 digits), mpmath ``findroot`` and scipy
``fsolve``; the total derivative against finite differences of
:func:`predinfo_theory.dynamics.linear_gain`; the multichannel gradient against finite
differences of the numpy Lyapunov route and a run of :func:`predinfo_theory.learn_loop`.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import evalf_at, printed_with_g
from paper_checks.checks._derived import DerivationCheck, measured_row, register, row
from paper_checks.records import Record
from predinfo_theory import paper
from predinfo_theory.derivations import derive as _derive

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3

EXACT = "exact (sympy: rational cancel / simplify)"
C_PRINTED = float(paper.parse("eq30.value"))


def _row(pid, claim, tolerance=EXACT, **kw):
    return row(pid, claim, tolerance=tolerance, **kw)


def _printed_numeric(key, **vals):
    """A transcription at numbers (g = tanh, I~ given), by sympy evalf (not a twin)."""
    return evalf_at(printed_with_g(key), **vals)


_GEN = "Eq. (35), App. A.4 (generalised)"

#: the rows that are a derivation against the transcriptions and nothing else
register((
    DerivationCheck("A.4", "App. A.4", "dI/dc via the chain rule dI/dL * dL/dc, x at the fixed "
                    "point held fixed; I = theta - 1/2 log2(1 - L^2)"),
    DerivationCheck("A.4.dI_dL", "App. A.4",
                    "dI/dL = dI~/dL = L/((1 - L^2) ln 2) = (1/ln 2) e^{(2 ln 2) I~} L"),
    DerivationCheck("A.4.dL_dc", "App. A.4", "dL/dc = g'(z) + c x g''(z); g' = 1 - g^2, "
                    "g'' = -2 g g'; dL/dc = (1 - 2 z g(z)) g'(z)"),
    DerivationCheck("A.4.dI_dc", "App. A.4",
                    "dI/dc = L g'(z)/ln2 e^{(2 ln 2) I~} (1 - 2 z g(z))"),
    DerivationCheck("eq35", "Eq. (35), App. A.4", "Delta c = eps - 2 eps c x g(cx)"),
    DerivationCheck("eq35.multichannel.gradient", _GEN, "(generalisation) dI/dC for "
                    "J = diag(g'(Cx)) C at diagonal C, x held fixed", kind="extension"),
), source=__file__, tolerance=EXACT)


@check("A.4.total_derivative", kind="claim")
def a4_total(ctx):
    from predinfo_theory.closed_form import numeric
    from predinfo_theory.dynamics import linear_gain

    d = _derive("A.4.total_derivative")
    f = numeric("A.4.total_dL_dc")
    zz = np.linspace(1e-3, 12.0, 4000)
    vals = f(zz)
    # independent route: central differences of L(c) = c g'(c x*(c)) from dynamics
    cs = np.array([1.02, 1.1, C_PRINTED, 1.5, 2.0, 3.0])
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
    records = [
        Record("max over z in (0, 12] (c > 1)", float(vals.max()), "<", 0,
               basis="sign exact (sympy)", key="max_total_dLdc"),
        Record("vs finite differences of linear_gain: max err", fd_err, "<", 1e-6,
               basis="finite differences, h = 1e-6", key="fd_err", fmt=".2g"),
        Record("finite-difference dL/dc - 1 at c = 0.9 (below the BP)", float(below - 1.0),
               "abs<", 1e-8, basis="dL/dc = 1 below the BP", key="fd_below_minus_1", fmt=".2g"),
        *(Record(f"ascent from c = {c0}: end - 1", e - 1, "abs<", 0.005,
                 basis="ascent ends within 0.005 of 1", key=f"ascent_end_minus_1_from_{c0}",
                 fmt="+.2g") for c0, e in zip((1.6, 0.6), ends, strict=True))]
    return measured_row(
        d, records, Status.VERIFIED,
        claim="including the dependence of x on c the gradient ... drives c to the BP at c = 1"
              " (paper: 'gradient descent'; ascent of I is meant)",
        preface="dL/dc (total) = g'(z)(t - z(1+t^2))/(t(1-L)), t = tanh z",
        message="A slip of the paper: App. A.4 writes 'gradient descent', but the rule (29) is "
                "Delta c = +eps0 dI/dc, an ascent of I (eq29); the row runs the ascent, and a "
                "descent would drive c away from the BP. " + d.note,
        values={"ascent_ends": ends})


@check("eq29", kind="equation")
def eq29(ctx):
    from predinfo_theory import exact_mutual_information
    from predinfo_theory.learning import exact_gradient_ascent

    rows, worst = [], 0.0
    for c0, sigma, eps0 in ((1.3, 0.1, 0.01), (0.8, 0.1, 0.005)):
        r = exact_gradient_ascent(c0, sigma, step=eps0, max_iter=1)
        n, h = r.settings["nodes"], 1e-3
        grad = (exact_mutual_information(c0 + h, sigma, nodes=n)
                - exact_mutual_information(c0 - h, sigma, nodes=n)) / (2 * h)
        step = float(r.path[1] - r.path[0])
        worst = max(worst, abs(step - eps0 * grad) / abs(eps0 * grad))
        rows.append(f"c0 = {c0}: step {step:+.6f} vs eps0 dI/dc {eps0 * grad:+.6f}")
    return _row("eq29", "Delta c = eps0 dI(X_{t+1}; X_t)/dc (gradient ascent)",
                definition=True,
                extra="code: one step of exact_gradient_ascent(step=eps0) vs eps0 times a "
                      "central difference of exact_mutual_information (sigma = 0.1): "
                      + "; ".join(rows),
                tolerance="first-order increase exact (sympy)",
                records=[Record("max rel. diff", worst, "<", 1e-6, basis="code step",
                                key="code_rel_diff", fmt=".2g")])


@check("eq34", kind="equation")
def eq34(ctx):
    from predinfo_theory.quadrature import block_mi

    d = _derive("eq34")
    # independent numeric route: I(c) = MI of the AR(1) with gain L(c, x) = c(1 - tanh^2(cx))
    # from block-covariance log-determinants, dI/dc by central differences, against the
    # printed eps (sympy evalf of the transcription) times (1 - 2cx tanh(cx)) / ln 2
    rng = ctx.rng("eq34")
    pts = []
    while len(pts) < 25:
        c, x = rng.uniform(0.2, 3.0), rng.uniform(-1.0, 1.0)
        if abs(c * (1 - math.tanh(c * x) ** 2)) < 0.95:
            pts.append((c, x))
    h, worst = 1e-5, 0.0
    for c, x in pts:
        def mi(cc, x=x):
            return block_mi(cc * (1 - math.tanh(cc * x) ** 2), 1, 1)
        grad = (mi(c + h) - mi(c - h)) / (2 * h)
        eps = _printed_numeric("eq34", c=c, x=x, z=c * x, Itilde=mi(c), eps0=1.0)
        pred = eps * (1 - 2 * c * x * math.tanh(c * x)) / math.log(2)
        worst = max(worst, abs(grad - pred) / max(abs(grad), 1e-3))
    return _row("eq34", "eps = eps0 e^{(2 ln 2) I~} (1 - g^2(z))^2 c (absorbing constants "
                "into eps0)",
                extra=f"absorbed constant 1/ln 2 (derived ratio {d.derived})",
                records=[Record(f"numeric: finite differences of the block-covariance MI vs "
                                f"printed eps (1 - 2cx tanh cx)/ln 2 on {len(pts)} random "
                                f"(c, x): max rel. diff", worst, "<", 1e-6,
                                basis="central differences, h = 1e-5", key="numeric_err",
                                fmt=".2g")],
                values={"absorbed_constant": 1 / math.log(2)})


@check("eq30", kind="equation")
def eq30(ctx):
    from predinfo_theory import learn_map

    worst = 0.0
    for c0, x0, eps in ((1.2, 0.5, 0.01), (0.7, -0.9, 0.003), (2.5, 0.1, 0.02)):
        r = learn_map(c0, 0.0, 1, eps=eps, x0=x0, progress=False)
        want = c0 + _printed_numeric("eq30", eps=eps, c=c0, x=x0, y=math.tanh(c0 * x0))
        worst = max(worst, abs(float(r.c_final[0]) - want))
    return _row("eq30", "Delta c = eps - 2 eps c x_t y_t", records=[Record(
        "code: one step of learn_map vs c + the printed rule at (c, x_t, y_t = tanh(c x_t)): "
        "max |diff|", worst, "<", 1e-14, basis="float64 rounding", key="code_diff",
        fmt=".2g")])


@check("eq30.stationary", kind="equation")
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
    R = functools.partial(Record, basis="the routes agree", fmt=".2g")
    records = [
        R("mpmath findroot", diff_mp, "<", 1e-30, key="mpmath_diff"),
        R("scipy fsolve", float(d_sc), "<", 1e-12, key="scipy_diff"),
        R("learning_rule_fixed_point", float(d_pkg), "<", 1e-14, key="package_diff"),
        Record(f"|c - printed {C_PRINTED}| (line {paper.printed('eq30.value').line})",
               abs(c_sym - C_PRINTED), "<=", 5e-4,
               basis="printed value = correct 4-digit rounding", key="printed_diff", fmt=".2g")]
    return measured_row(
        d, records, Status.VERIFIED,
        claim=f"1 = 2cxy = 2cx^2 and x = tanh(cx): numerical solution c = {C_PRINTED}",
        preface=f"c = {mp.nstr(d.steps['c'], 20)}, x = {mp.nstr(d.steps['x'], 20)} "
                f"(sympy nsolve, 40 digits); |difference| of the other routes",
        values={"c": c_sym, "x": float(d.steps["x"])})


@check("eq30.anti_hebbian", kind="claim")
def eq30_anti_hebbian(ctx):
    from predinfo_theory import learn_map, simulate_map
    from predinfo_theory.closed_form import numeric

    d = _derive("eq30.anti_hebbian")
    rule = numeric("eq30")
    eps = 1e-3
    rows, records = [], []
    for c in (0.5, 1.0, 1.5, 3.0):
        xs = simulate_map(c, 0.1, 20001, x0=0.0, burn_in=500, rng=ctx.rng(f"ah{c}"))[:, 0]
        x, y = xs[:-1], np.tanh(c * xs[:-1])
        dc = rule(eps, c, x, y)
        corr = float(np.corrcoef(x, y)[0, 1])
        term = float(np.mean(dc - eps))  # the correlation term -2 eps c <x y>
        slope = float(np.polyfit(x * y, dc, 1)[0])
        rows.append((c, corr, term / eps, slope / eps))
        R = functools.partial(Record, group=f"c={c}", fmt=".3g")
        records += [
            R("corr(x,y)", corr, ">", 0, key=f"corr_c{c}"),
            R("<-2cxy>/eps", term / eps, "<", 0, key=f"term_over_eps_c{c}"),
            R("slope/eps", slope / eps, key=f"slope_over_eps_c{c}"),
            R("slope + 2 eps c", slope + 2 * eps * c, "abs<", 1e-12, basis="slope to 1e-12",
              key=f"slope_residual_c{c}", fmt=".2g"),
            R("max(Delta c) - eps", float(dc.max() - eps), "<=", 1e-18,
              key=f"max_dc_minus_eps_c{c}", fmt=".2g")]
    # learning from a strongly correlated start lowers c
    r = learn_map(3.0, 0.1, 2000, eps=0.01, x0=0.5, rng=ctx.rng("ah-learn"), progress=False)
    records.append(Record("learning from c0 = 3 for 2000 steps: c", float(r.c_final[0]), "<",
                          3.0, key="c_learned", fmt=".3g"))
    return _row("eq30.anti_hebbian", "besides the constant driving term it has an "
                "anti-Hebbian structure",
                extra=f"c x_t y_t = z tanh z even and >= 0: "
                      f"{d.steps['even in z'] and d.steps['positive for z > 0']}; noisy map "
                      f"(sigma = 0.1, 20000 steps)", records=records,
                values={"rows": [list(v) for v in rows]})


@check("eq35.multichannel.lyapunov", paper_ref=_GEN, kind="extension")
def mc_lyapunov(ctx):
    from predinfo_theory.learning import loop_mi_gradient

    rng = ctx.rng("mc")
    errs = []
    n_unstable = 0
    while len(errs) < 20:
        C = rng.uniform(-0.7, 0.7, (2, 2))
        x = rng.uniform(-0.6, 0.6, 2)
        J = np.diag(1 - np.tanh(C @ x) ** 2) @ C
        if max(abs(np.linalg.eigvals(J))) >= 0.99:  # no stationary state (or too close for
            n_unstable += 1                          # the +-h differences): redrawn
            continue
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
                records=[Record(f"numpy loop_mi_gradient vs finite differences on 20 random "
                                f"stable (C, x) (spectral radius of J < 0.99; {n_unstable} "
                                f"draws outside redrawn): max err", err, "<", 1e-6,
                                basis="finite differences", key="fd_err", fmt=".2g")])


@check("eq35.multichannel.reduction", paper_ref=_GEN, kind="extension")
def mc_reduction(ctx):
    from predinfo_theory.learning import learn_loop, learning_rule_fixed_point

    c_star, _ = learning_rule_fixed_point()
    r = learn_loop(np.diag([1.5, 0.9]), 0.0, 20000, eps=0.01, rule="diagonal", x0=(0.5, 0.5))
    err_diag = float(np.max(np.abs(np.diag(r.C_final[0]) - c_star)))
    n = 40000 if not ctx.full else 400000
    rn = learn_loop(1.2 * np.eye(2), SIGMA, n, eps=1e-3, rule="local", n_chains=2,
                    x0=(0.5, 0.5), rng=ctx.rng("mc-red"))
    off = float(np.max(np.abs(rn.C_mean[:, [0, 1], [1, 0]])))
    diag = float(np.diagonal(rn.C_mean, axis1=1, axis2=2).mean())
    return _row("eq35.multichannel.reduction", "C = diag(c, c): rule (35) per channel",
                records=[
                    Record("learn_loop(rule='diagonal', sigma=0): max |diagonal - c*|", err_diag,
                           "<", 1e-8, basis="running rule", key="diag_err", fmt=".2g"),
                    Record(f"rule 'local' at sigma = {SIGMA}: max |mean off-diagonal| "
                           f"(decorrelation)", off, "<", 0.05, basis="off-diagonals",
                           key="max_offdiag_mean", fmt=".2g"),
                    Record("mean diagonal", diag, key="mean_diagonal", fmt=".3f")])
