"""Checks of the sensorimotor loop, eqs (1)-(10): sympy derivations, code and numeric routes.

Every row runs a derivation of :mod:`predinfo_theory.derivations.loop` against the
transcriptions.  Eqs 1-8 are modelling choices (``definition``): their rows check that
*the code implements them* -- one step of ``simulate_map`` / ``simulate_loop`` is the printed
K or G(Cx) plus sigma xi for the same xi, the arena's controller is the printed K (and off the
walls realises eq. 5).  Rows about fixed points also measure with the dynamics module.
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp

from paper_checks import Status, check
from paper_checks.checks._common import evalf_at, printed_with_g
from paper_checks.checks._derived import derivation_row
from paper_checks.checks._derived import row as _row
from paper_checks.records import Record, measured
from predinfo_theory import paper, simulate_loop, simulate_map
from predinfo_theory import symbols as S
from predinfo_theory.derivations import derive

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
C_MI = paper.value("c_mi_max")  # c_MI ~ 1.07, Sec. 4.3 and Fig. 3
ROUND = "float64 rounding"


def _at(expr, C, xv):
    """A sympy expression in C_ij and x_i at the numbers ``C``, ``xv``, by sympy evalf."""
    return np.asarray(evalf_at(expr, digits=20, C11=C[0, 0], C12=C[0, 1], C21=C[1, 0],
                               C22=C[1, 1], x_1=xv[0], x_2=xv[1]))


def _printed_K_numeric(C, xv):
    """The printed controller (eq. 2 with g of line 156) at numbers, by sympy evalf."""
    return _at(printed_with_g("eq2"), C, xv).ravel()


def _cases(ctx, pid, n=5):
    rng = ctx.rng(pid)
    return [(rng.normal(size=(2, 2)) * 2, rng.uniform(-1.5, 1.5, 2)) for _ in range(n)]


def _worst_case(ctx, pid, diff):
    """The largest ``|diff(C, x)|`` over the random cases ``_cases(ctx, pid)``."""
    worst = 0.0
    for C, xv in _cases(ctx, pid):
        worst = max(worst, float(np.max(np.abs(diff(C, xv)))))
    return worst


def _loop_step(C, x0, sigma, seed):
    return simulate_loop(C, sigma, 2, x0=x0, rng=seed)[1, 0]


def _map_step(c, x0, sigma, seed):
    return float(simulate_map(c, sigma, 2, x0=x0, rng=seed)[1, 0])


def _same_xi(cases, step, reference, sigma=SIGMA):
    """One ``step(*case, noise, seed)`` per case k (seed k) at noise 0, sigma and 2 sigma:
    over the cases, the largest deviation of the noiseless part from ``reference(*case)``
    and the largest departure of the noise from sigma * (the same xi)."""
    worst_part = worst_xi = 0.0
    for k, case in enumerate(cases):
        x0_, x1_, x2_ = (step(*case, sg, k) for sg in (0.0, sigma, 2 * sigma))
        xi = (x1_ - x0_) / sigma
        worst_xi = max(worst_xi, float(np.max(np.abs((x2_ - x0_) - 2 * sigma * xi))))
        worst_part = max(worst_part, float(np.max(np.abs(x0_ - reference(*case)))))
    return worst_part, worst_xi


@check("eq1")
def eq1(ctx):
    errs, odd = [], []
    for C, xv in _cases(ctx, "eq1"):
        k_code = _loop_step(C, xv, 0.0, 0)
        errs.append(float(np.max(np.abs(k_code - _printed_K_numeric(C, xv)))))
        odd.append(float(np.max(np.abs(_loop_step(C, -xv, 0.0, 0) + k_code))))
    big = np.abs(_loop_step(np.eye(2) * 50, np.array([40.0, -40.0]), 0.0, 0))
    grid = np.linspace(-2, 2, 401)
    ymap = simulate_map(1.3, 0.0, 2, n_chains=len(grid), x0=grid)[1]
    mono = bool(np.all(np.diff(ymap) > 0))
    R = functools.partial(Record, basis=ROUND, fmt=".2g")
    return _row("eq1", "y = K(x), K: R^n -> R^m; outputs limited, invariant under inverting "
                "input and output", definition=True, records=[
                    R("code: one noiseless step of simulate_loop vs the printed K at 5 random "
                      "(C, x): max |diff|", max(errs), "<", 1e-12, key="code_vs_printed"),
                    R("max |K(-x) + K(x)|", max(odd), "<", 1e-15, key="odd_residual"),
                    Record("max |K| at |Cx| = 2000", float(big.max()), "<=", 1.0,
                           key="max_abs_K", fmt=".6g"),
                    Record("simulate_map's y increasing in x on [-2, 2]", mono, "true",
                           key="monotone")])


def _SEED(ctx):
    return ctx.stream_seed("arena-trace")


@functools.cache
def _arena_trace(seed: int, c: float = C_MI, n_steps: int = 600, n_chains: int = 2):
    """One arena run and, beside it, the same closed loop stepped by hand with the
    controller as printed.

    :func:`predinfo_theory.arena.run` steps the loop in compiled code, so its motor
    commands are not visible; instead a :class:`~predinfo_theory.arena.world.World` on the
    same seed (the same per-robot streams: heading, then sensor noise; the same random
    start) is stepped with
    ``y_t = K(x_t)``, K the printed controller (eq. 2 with g = tanh, by sympy evalf) at the
    noisy sensor values ``x_t``.  If the run's controller is the printed one, the two sensor
    series agree to rounding.

    Returns ``(y, x, contact, gap)``: the printed commands / max rate and the run's noisy
    sensor values, each ``(n_steps, n_chains, 2)``, its contact flags ``(n_steps,
    n_chains)``, and ``gap`` = max |hand-stepped sensors - run's sensors|.
    """
    from predinfo_theory import arena
    from predinfo_theory.arena.world import World

    r = arena.run(c, SIGMA, n_steps, n_chains=n_chains, rng=seed, decimate=1, progress=False)
    x = r.sensors.reshape(n_steps, n_chains, 2)
    contact = r.contact.reshape(n_steps, n_chains)
    # the same per-robot streams: heading first, the random start from its own child
    world = World(None, n_chains, rng=seed, start="random")
    C = np.diag([c, c])
    y, xh = np.empty_like(x), np.empty_like(x)
    for t in range(n_steps):
        noise = np.stack([g.standard_normal(2) for g in world.robot_rngs])
        xh[t] = world.sense() + SIGMA * noise
        y[t] = [_printed_K_numeric(C, xv) for xv in xh[t]]
        world.step(y[t])
    return y, x, contact, float(np.max(np.abs(xh - x)))


@check("eq2")
def eq2(ctx):
    cv = C_MI
    _, x, _, worst = _arena_trace(_SEED(ctx), cv)
    return _row("eq2", "y_i = g(C_i1 x_1 + C_i2 x_2); g monotonic, antisymmetric; g = tanh",
                definition=True, records=[Record(
                    f"code: the arena run (compiled loop) vs the same loop stepped by hand with "
                    f"the printed K at the noisy sensor values (same seed; c = {cv}, 2 robots, "
                    f"{len(x)} steps): max |sensor diff|", worst, "<", 1e-12,
                    basis="arena run vs printed-K loop", key="arena_vs_printed", fmt=".2g")])


@check("eq5.arena")
def eq5_arena(ctx):
    sigma, (y, x, contact, _) = SIGMA, _arena_trace(_SEED(ctx))  # the run's sensor noise
    res = x[1:] - y[:-1]                        # xi = x_{t+1} - a y_t with a = 1
    free = ~(contact[:-1] | contact[1:])
    free_frac = float(free.mean())
    m, sd = float(res[free].mean() / sigma), float(res[free].std() / sigma)
    return measured(
        [Record("contact-free steps", free_frac, ">", 0.2, key="free_fraction", fmt=".0%"),
         Record("mean/sigma", m, "abs<", 0.1, basis="the sensor noise alone",
                key="mean_over_sigma", fmt="+.2g"),
         Record("sd/sigma - 1", sd - 1, "abs<", 0.1, basis="the sensor noise alone",
                key="sd_over_sigma_minus_1", fmt="+.2g")],
        met=Status.DEFINITION,
        claim="when in unperturbed motion the observed wheel velocities are those prescribed "
              "by the controller, x_{t+1} = A y_t, A = a 1, a = 1 (xi the rest)",
        preface=f"arena, c = {C_MI}, 2 robots, {len(x)} steps: xi = x_{{t+1}} - y_t on the "
                f"steps without contact (sigma = {sigma}: the sensor noise alone)",
        message="A modelling choice of the robot (eq. 5): the servo realises the command in "
                "one step, so off the walls the model error is the sensor noise.",
        values={"sd_over_sigma": sd})


@check("eq3")
def eq3(ctx):
    from predinfo_theory import arena

    rng = ctx.rng("eq3")
    worst = 0.0
    for cv in (0.8, C_MI, 1.5):
        x0 = rng.uniform(-1, 1, 2)
        loop = simulate_loop(np.diag([cv, cv]), 0.0, 50, x0=x0)[:, 0]
        one = simulate_map(cv, 0.0, 50, n_chains=2, x0=x0)
        worst = max(worst, float(np.max(np.abs(loop - one))))
    Cp = np.array(paper.parse("eq3").subs(S.c, C_MI), dtype=float)
    C_arena = np.asarray(arena.run(C_MI, SIGMA, 2, rng=0, progress=False).C,
                         dtype=float).reshape(2, 2)
    return _row("eq3", "C = diag(c, c): no cross couplings, one parameter c", definition=True,
                records=[
                    Record(f"code: simulate_loop with C = diag(c, c) vs two simulate_map "
                           f"channels (50 steps, c = 0.8, {C_MI}, 1.5): max |diff|", worst,
                           "<", 1e-15, basis=ROUND, key="loop_vs_map", fmt=".2g"),
                    Record(f"the arena run with scalar c uses C = {C_arena.tolist()}, equal to "
                           f"the printed", bool(np.array_equal(C_arena, Cp)), "true",
                           basis="the printed C", key="arena_C_ok")])


def _map_error(ctx, pid, c=C_MI, sigma=SIGMA, n=40_000):
    """The model's error xi_t = x_{t+1} - y_t of simulate_map: mean, sd/sigma, lag-1 corr,
    corr with x_t (the noise is white, zero mean, sd sigma and independent of the state)."""
    xs = simulate_map(c, sigma, n, rng=ctx.rng(pid))[:, 0]
    e = xs[1:] - np.tanh(c * xs[:-1])
    return (float(e.mean() / sigma), float(e.std() / sigma),
            float(np.corrcoef(e[1:], e[:-1])[0, 1]), float(np.corrcoef(e, xs[:-1])[0, 1]),
            len(e))


@check("eq4")
def eq4(ctx):
    m, sd, r1, rx, n = _map_error(ctx, "eq4")
    tol = float(5 / np.sqrt(n))  # 5 standard errors of a mean / correlation of n white values
    R = functools.partial(Record, criterion="abs<", limit=tol, fmt="+.4f",
                          basis=f"5 standard errors of n = {n}",
                          group=f"code: the model's error x_{{t+1}} - F(x_t, y_t) (F = y) of "
                                f"simulate_map (c = {C_MI}, sigma = {SIGMA}, {n} steps)")
    return _row("eq4", "x_{t+1} = F(x_t, y_t) + xi_{t+1}", definition=True, tolerance="",
                records=[R("mean/sigma", m, key="mean_over_sigma"),
                         R("sd/sigma - 1", sd - 1, key="sd_over_sigma_minus_1"),
                         R("lag-1 corr", r1, key="lag1"), R("corr with x_t", rx, key="corr_x")],
                values={"sd_over_sigma": sd})


@check("eq5")
def eq5(ctx):
    xs = simulate_map(1.3, 0.0, 200, x0=0.3)[:, 0]
    worst = float(np.max(np.abs(xs[1:] - np.tanh(1.3 * xs[:-1]))))
    # the kernel's tanh (the C library's) and numpy's differ by up to a few ulp
    return _row("eq5", "x_{t+1} = y_t + xi_{t+1} (A = a 1, a = 1)", definition=True,
                records=[Record("code: noiseless simulate_map over 200 steps (a = 1): max "
                                "|x_{t+1} - tanh(c x_t)|", worst, "<=", 1e-15,
                                basis="code vs numpy's tanh (a few ulp: two tanh "
                                      "implementations)", key="max_abs", fmt=".2g")])


#: the set-up of eqs 6 and 8's one-step records (route, cases)
_ONE_STEP = "code: one step of simulate_{} at sigma = 0, " + f"{SIGMA}" + ", 0.12 with one seed{}"


@check("eq6")
def eq6(ctx):
    worst_psi, worst_xi = _same_xi(((0.9, 0.4), (C_MI, -0.8), (2.0, 0.05)), _map_step,
                                   lambda cv, x0: float(np.tanh(cv * x0)))
    R = functools.partial(Record, basis=ROUND, fmt=".2g")
    return _row("eq6", "x_{t+1} = psi(x_t) + xi_{t+1}, psi(x) = F(x, K(x))", definition=True,
                records=[R("max |noiseless part - tanh(c x_t)|", worst_psi, "<", 1e-15,
                           key="psi_err", group=_ONE_STEP.format("map", "")),
                         R("max departure of the noise from sigma times the same xi",
                           worst_xi, "<", 1e-12, key="xi_linearity",
                           group=_ONE_STEP.format("map", ""))])


@check("eq7")
def eq7(ctx):
    Gp = paper.parse("eq7")
    worst = _worst_case(ctx, "eq7", lambda C, xv: _loop_step(C, xv, 0.0, 0)
                        - _at(Gp, C, xv).ravel())
    return _row("eq7", "psi(x) = G(Cx), G_i(z) = tanh(z_i)", definition=True,
                records=[Record("code: noiseless simulate_loop step vs the printed G(Cx) at 5 "
                                "random (C, x): max |diff|", worst, "<", 1e-12, basis=ROUND,
                                key="max_abs", fmt=".2g")])


@check("eq8")
def eq8(ctx):
    worst_g, worst_xi = _same_xi(_cases(ctx, "eq8"), _loop_step, _printed_K_numeric)
    R = functools.partial(Record, basis=ROUND, fmt=".2g",
                          group=_ONE_STEP.format("loop", " at 5 random (C, x)"))
    return _row("eq8", "x_{t+1} = G(C x_t) + xi_{t+1}", definition=True,
                records=[R("max |noiseless part - printed G(Cx)|", worst_g, "<", 1e-12,
                           key="G_err"),
                         R("max departure of the noise from sigma times the same xi",
                           worst_xi, "<", 1e-12, key="xi_linearity")])


@check("eq8.jacobian", paper_ref="Eqs. (7)-(8), Sec. 2.2")
def eq8_jacobian(ctx):
    from predinfo_theory.dynamics import jacobian

    d = derive("eq8.jacobian")
    Js = sp.Matrix(d.derived)
    worst = _worst_case(ctx, "eq8.jacobian", lambda C, xv: _at(Js, C, xv) - jacobian(C, xv))
    return derivation_row(d, "D psi(x) = diag(g'(Cx)) C", records=[Record(
        "dynamics.jacobian vs the derived form at 5 random (C, x): max |diff|", worst, "<",
        1e-12, basis="numeric twin", key="max_abs_diff", fmt=".2g")])


@check("eq8.symmetry", paper_ref="Eq. (8), Sec. 2.1-2.2")
def eq8_symmetry(ctx):
    worst = _worst_case(ctx, "eq8.symmetry", lambda C, xv: _loop_step(C, -xv, 0.0, 0)
                        + _loop_step(C, xv, 0.0, 0))
    return _row("eq8.symmetry", "controller invariant under inverting inputs and outputs",
                records=[Record("code: simulate_loop's noiseless step at 5 random (C, x): max "
                                "|K(-x) + K(x)|", worst, "<", 1e-15, basis=ROUND,
                                key="odd_residual", fmt=".2g")])


def _grid():
    return np.concatenate([np.linspace(-3, 1, 41), 1 + np.geomspace(1e-9, 4, 60)])


@check("eq9")
def eq9(ctx):
    from predinfo_theory.dynamics import fixed_points

    cs = _grid()
    counts_ok, worst = True, 0.0
    for cv in cs:
        fp = fixed_points(cv)
        counts_ok &= len(fp) == (3 if cv > 1 else 1)
        worst = max(worst, float(np.max(np.abs(np.tanh(cv * fp) - fp))))
    R = functools.partial(Record, group=f"dynamics.fixed_points on {len(cs)} values of c in "
                                        f"[-3, 5]")
    return _row("eq9", "x = tanh(cx)", values={"n_c": len(cs)}, records=[
        R("1 root for c <= 1, 3 for c > 1", bool(counts_ok), "true", key="counts_ok"),
        R("max residual", worst, "<=", 1e-12, basis="residual", key="max_residual", fmt=".2g")])


@check("eq9.stability")
def eq9_stability(ctx):
    from predinfo_theory.dynamics import fixed_points, is_stable, linear_gain

    below = np.linspace(0.01, 0.99, 50)
    above = 1 + np.geomspace(1e-6, 9, 50)
    u_ok = all(bool(np.all(is_stable(cv, fixed_points(cv)[[0, 2]]))) for cv in above)
    L = np.asarray(linear_gain(above))
    R = functools.partial(Record, group="numerically")
    cls = "classification on 100 values of c"
    return _row("eq9.stability", "x*=0 stable for 0<c<1; for c>1 unstable, +-u stable",
                records=[R("0 stable on (0,1)", bool(np.all(is_stable(below, 0.0))), "true",
                           basis=cls, key="zero_stable_below"),
                         R("0 unstable above 1", not bool(np.any(is_stable(above, 0.0))), "true",
                           basis=cls, key="zero_unstable_above"),
                         R("+-u stable for c in (1, 10]", u_ok, "true", basis=cls, key="u_ok"),
                         R("min L(u)", float(L.min()), ">", 0, key="L_min", fmt=".3g"),
                         R("max L(u)", float(L.max()), "<", 1, key="L_max", fmt=".7g")])


@check("eq10")
def eq10(ctx):
    from predinfo_theory.dynamics import eq10_error

    e = np.asarray(eq10_error(np.array([1 + 1e-8, 1 + 1e-6, 1 + 1e-4])).rel_error)
    return _row("eq10", "x* = +-sqrt(3 (c-1)/c^3) (leading order)",
                message="Its accuracy away from c = 1 is row eq10.error.",
                values={"rel_error_1e-4": float(e[-1])}, records=[Record(
                    "relative error vs the exact root at c = 1 + 1e-8, 1 + 1e-6, 1 + 1e-4: max",
                    float(e.max()), "<", 1e-3, basis="leading order near c = 1",
                    key="max_rel_error", fmt=".2g")])
