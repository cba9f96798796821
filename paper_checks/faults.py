"""The curated planted faults of :mod:`paper_checks.mutations` (``predinfo check --mutations``).

:class:`Fault` and :data:`FAULTS`, one fault per entry: a file of the tree, an exact
snippet of it (it must occur once), its replacement and the check ids whose verdict it
must change.  At least one fault in each route (every derivation module, the closed forms,
the fixed points, the transfer operator, the mean field, the simulator, each estimator,
the arena's physics and sensors, the learning rule and the sweep's seeding); the rows of
issue 19 each have one that flips them.  Imports nothing from the packages it mutates.
"""

from __future__ import annotations

import dataclasses

__all__ = ["Fault", "FAULTS"]


@dataclasses.dataclass(frozen=True)
class Fault:
    """One planted fault.

    Attributes
    ----------
    name : str
        Short unique name.
    route : str
        The route it targets (``"derivation: loop"``, ``"estimator: KSG"``, ...).
    path : str
        File relative to the repository root.
    original, replacement : str
        The exact snippet (must occur once) and what replaces it.
    items : tuple of str
        Check ids or items (as ``--only`` takes them) whose verdicts must change.
    requires : tuple of str
        Optional modules the fault's checks need (as :func:`paper_checks.check`'s
        ``requires``); where one does not import, :func:`~paper_checks.mutations.run_suite`
        leaves the fault out and says so.
    """

    name: str
    route: str
    path: str
    original: str
    replacement: str
    items: tuple[str, ...]
    requires: tuple[str, ...] = ()


def _f(name, route, path, original, replacement, *items, requires=()):
    return Fault(name, route, path, original, replacement, tuple(items), tuple(requires))


D = "predinfo_theory/derivations/"

#: the curated faults (paths of the package layout after issue 10)
FAULTS: tuple[Fault, ...] = (
    # -- every derivation module ---------------------------------------------------------
    _f("loop: sin for tanh", "derivation: loop", D + "loop.py",
       "return vec.applyfunc(sp.tanh)", "return vec.applyfunc(sp.sin)", "eq1", "eq8"),
    _f("loop: tanh series to first order", "derivation: loop", D + "loop.py",
       "series = sp.series(sigmoid(), z, 0, 5).removeO()  # z - z^3/3",
       "series = sp.series(sigmoid(), z, 0, 3).removeO()  # z - z^3/3",
       "eq10.intermediate"),
    _f("gaussian_model: variance recursion c v", "derivation: gaussian_model",
       D + "gaussian_model.py", "sp.Eq(var, c**2 * var + sigma**2)",
       "sp.Eq(var, c * var + sigma**2)", "eq13"),
    _f("gaussian: Jacobian 2", "derivation: gaussian", D + "gaussian.py",
       "jac = sp.diff(x1 - c * x, x1)", "jac = 2 * sp.diff(x1 - c * x, x1)", "eq14"),
    _f("markov: entropy halved", "derivation: markov", D + "markov.py",
       "h = _poly_expect(-_log2(p), (x,),", "h = _poly_expect(-_log2(p) / 2, (x,),",
       "eq32"),
    _f("bimodal_model: mode variance L", "derivation: bimodal_model", D + "bimodal_model.py",
       "sp.Eq(var, L**2 * var + sigma**2)", "sp.Eq(var, L * var + sigma**2)",
       "A.3.density"),
    _f("bimodal: fixed point shifted", "derivation: bimodal", D + "bimodal.py",
       "const = ser.coeff(dx, 0).subs(sp.tanh(c * xstar), xstar)",
       "const = ser.coeff(dx, 0).subs(sp.tanh(c * xstar), 2 * xstar)", "eq23"),
    _f("asymptotics: g' = 1 - 2 x*^2", "derivation: asymptotics", D + "asymptotics.py",
       "gp = 1 - w  ", "gp = 1 - 2 * w  ", "eq33.gain"),
    _f("learning_rule: half the gradient", "derivation: learning_rule",
       D + "learning_rule.py", "    return eps0 * sp.diff(full, c)\n",
       "    return eps0 * sp.diff(full, c) / 2\n", "eq34"),
    _f("multichannel: adjoint without S^-1", "derivation: multichannel",
       D + "multichannel.py", "R = M - J.T * M * J - S.inv()", "R = M - J.T * M * J - S",
       "eq35.multichannel.lyapunov"),
    _f("exact zero: everything is zero", "derivation: exact-zero test", D + "_exact.py",
       "    return sp.simplify(sp.expand(e.rewrite(sp.exp))) == 0",
       "    return True", "A.2.joint_entropy"),
    _f("transcription: eq. 10 read as c^2", "transcriptions", "predinfo_theory/paper/ay2008.json",
       '"sqrt(3*(c - 1)/c**3)"', '"sqrt(3*(c - 1)/c**2)"', "eq10.intermediate"),
    _f("quadrature: mixture gap off-centre", "quadrature", "predinfo_theory/quadrature.py",
       "y = np.linspace(a - 20.0, a + 20.0, 8001)", "y = np.linspace(a - 2.0, a + 20.0, 8001)",
       "A.3.mixture_entropy"),
    # -- closed forms, fixed points, transfer operator, mean field -------------------------
    _f("closed form: eq. 17 at 0.99 c", "closed form", "predinfo_theory/closed_form.py",
       'return _mi("eq17", "c", c, base)', 'return _mi("eq17", "c", 0.99 * c, base)', "eq17"),
    _f("fixed points: artanh(x)/x - 1.001", "fixed points", "predinfo_theory/dynamics.py",
       "return math.atanh(x) / x - 1.0", "return math.atanh(x) / x - 1.001", "eq9", "eq24"),
    _f("transfer: kernel 20% too wide", "transfer operator",
       "predinfo_theory/transfer/operator.py",
       "return (_gauss((x[:, None] - m[None, :]) / sigma, sigma)",
       "return (_gauss((x[:, None] - m[None, :]) / (1.2 * sigma), sigma)", "eq16.binned"),
    _f("mean field: variance / (1 - k^2)^2", "mean field", "predinfo_theory/meanfield.py",
       "return c * gamma_mean(c * c * sigma * sigma / (1.0 - k * k)) - k",
       "return c * gamma_mean(c * c * sigma * sigma / (1.0 - k * k) ** 2) - k",
       "eq27.meanfield", "eq28.meanfield_error"),
    # -- the simulator ----------------------------------------------------------------------
    _f("simulator: sin map", "simulator", "predinfo_theory/simulate/_kernel.py",
       "math.tanh(c * x[g, i])", "math.sin(c * x[g, i])", "eq6"),
    _f("simulator: loop uses C^T", "simulator", "predinfo_theory/simulate/simulators.py",
       "CT = np.ascontiguousarray(C.T)", "CT = np.ascontiguousarray(C)", "eq7"),
    # -- the estimators ---------------------------------------------------------------------
    _f("estimator: binned bits-to-nats inverted", "estimator: binned",
       "predinfo_theory/information/binned.py",
       "return float(_mi_bits(joint, n, miller_madow)) * math.log(2)",
       "return float(_mi_bits(joint, n, miller_madow)) / math.log(2)", "eq16.binned"),
    _f("estimator: Gaussian logdet scaled", "estimator: Gaussian",
       "predinfo_theory/information/gaussian.py", "return float(np.sum(np.log(ev)))",
       "return float(np.sum(np.log(ev))) * 0.9", "eq17.simulation"),
    _f("estimator: KSG psi(k + 1)", "estimator: KSG", "predinfo_theory/information/ksg.py",
       "            return (digamma(k) + digamma(n)) - table[nx] - table[ny]",
       "            return (digamma(k + 1) + digamma(n)) - table[nx] - table[ny]",
       "eq17.simulation"),
    # -- the arena: physics and sensors ------------------------------------------------------
    _f("arena: torque cap / 10", "arena: physics", "predinfo_theory/arena/robot.py",
       "max_torque: float = 25.6", "max_torque: float = 2.56", "eq5.arena"),
    _f("arena: body 10x heavier", "arena: physics", "predinfo_theory/arena/robot.py",
       "body_mass: float = 6.4", "body_mass: float = 64.0", "eq5.arena"),
    _f("arena: sensor noise tripled", "arena: sensors", "predinfo_theory/arena/_krun.py",
       "xn[ch] = x[ch] + sigma * noise[g, t, ch]",
       "xn[ch] = x[ch] + 3 * sigma * noise[g, t, ch]", "eq5.arena"),
    # the mass rows are inconclusive with --quick (the x4 robot, torque-capped, has its MI
    # peak on the grid's edge: no matched regime); inverted or ignored, the factor no longer
    # gives the runs the masses the rows name, and the rows turn failed (they check each
    # run's body mass), out of inconclusive
    _f("arena: mass factor divides the body mass", "arena: mass scaling",
       "paper_checks/checks/arena_mass.py",
       "RobotParams(body_mass=RobotParams().body_mass * mass_factor)",
       "RobotParams(body_mass=RobotParams().body_mass / mass_factor)", "sec4.3.mass_decay",
       "sec4.3.mass_residence"),
    _f("arena: mass factor ignored", "arena: mass scaling, ignored",
       "paper_checks/checks/arena_mass.py",
       "RobotParams(body_mass=RobotParams().body_mass * mass_factor)",
       "RobotParams(body_mass=RobotParams().body_mass * 1.0)", "sec4.3.mass_decay",
       "sec4.3.mass_residence"),
    # sec4.3.faster_decay is inconclusive with --quick (|delta| < 2u); with the model's noise
    # doubled the model's MI halves far later than the robot's: the row is decided
    # (inconclusive -> reproduced, measured)
    _f("simulator: map noise doubled", "simulator: noise",
       "predinfo_theory/simulate/_kernel.py",
       "v = sigma * noise[i, off + t] + math.tanh(c * x[g, i])",
       "v = 2 * sigma * noise[i, off + t] + math.tanh(c * x[g, i])", "sec4.3.faster_decay"),
    # sec4.3.stays (rotational spells at the nominal mass, not-reproduced with --quick):
    # without sensor noise nothing but a collision switches a mode, and a rotation on the
    # spot lasts to the run's end (5x the noise did not change the verdict: not caught)
    _f("arena: no sensor noise (rotational spells)", "arena: sensors, spells",
       "predinfo_theory/arena/_krun.py",
       "xn[ch] = x[ch] + sigma * noise[g, t, ch]",
       "xn[ch] = x[ch] + 0.0 * sigma * noise[g, t, ch]", "sec4.3.stays"),
    # sec4.3.bouncing: with the recorded contact flags lost there are no collisions to
    # judge the switching by (not-reproduced -> inconclusive); fig2.explores: with c_MI
    # misread as 1.0 both measured peaks (distance 1.036, collisions 0.982 with --quick)
    # fall within 0.05 of it (a tenth of the torque had changed neither row: not caught)
    _f("arena: contact flags not recorded", "arena: sensors, contacts",
       "predinfo_theory/arena/_krun.py", "rec_c[r, i] = inc[i]", "rec_c[r, i] = False",
       "sec4.3.bouncing"),
    _f("transcription: c_MI read as 1.0", "transcriptions: c_MI",
       "predinfo_theory/paper/ay2008.json", '"key": "c_mi_max",\n   "value": 1.07,',
       '"key": "c_mi_max",\n   "value": 1.0,', "fig2.explores"),
    # -- issue 19: the exact-numerics claims of Sec. 3.3 and App. A.4 ------------------------
    _f("transfer: MI jumps 0.1 nat at the BP", "transfer operator: MI at the BP",
       "predinfo_theory/transfer/information.py",
       "i_nats = h - 0.5 * math.log(2 * math.pi * math.e * sigma * sigma)",
       "i_nats = h - 0.5 * math.log(2 * math.pi * math.e * sigma * sigma) + 0.1 * (c > 1)",
       "eq25.beyond_bp"),
    _f("landmarks: bimodal onset + 0.1", "transfer operator: landmarks",
       "predinfo_theory/transfer/landmarks.py",
       "return float(brentq(_curvature_at_zero, c_prev, c, args=(sigma, n), xtol=xtol))",
       "return float(brentq(_curvature_at_zero, c_prev, c, args=(sigma, n), xtol=xtol)) + 0.1",
       "eq26.onset"),
    # (sin(z)/z would not do: its Gaussian mean, int_0^1 exp(-t^2 v / 2) dt, decreases too)
    _f("closed form: eq. 17 at 0.9 c (near the BP)", "closed form: near the BP",
       "predinfo_theory/closed_form.py", 'return _mi("eq17", "c", c, base)',
       'return _mi("eq17", "c", 0.9 * c, base)', "eq25.near_bp"),
    _f("mean field: gamma rises near 0", "mean field: gamma", "predinfo_theory/meanfield.py",
       "out[nz] = np.tanh(z[nz]) / z[nz]",
       "out[nz] = np.tanh(z[nz]) / z[nz] * (1 + z[nz] ** 2 / 2)", "eq27.gamma_decreasing"),
    _f("transfer: generic drift scaled 0.9", "transfer operator: generic drift",
       "predinfo_theory/transfer/operator.py", 'm = as_finite_array("drift(x)", drift(x))',
       'm = as_finite_array("drift(x)", 0.9 * drift(x))', "eq2.sigmoids"),
    _f("learning rule: mean drift with tanh(x)", "learning rule: mean drift",
       "predinfo_theory/learning/rule.py",
       "return 1.0 - 2.0 * c * float(np.sum(d.weights * d.values * x * np.tanh(c * x)))",
       "return 1.0 - 2.0 * c * float(np.sum(d.weights * d.values * x * np.tanh(x)))",
       "A.4.far_from_bp", "A.4.eps_direction"),
    # the stated ranges of App. A.3: a 20 % too wide kernel widens the exact density, which
    # then never comes close to the two-Gaussian mixture; g' = 1 - 2 x*^2 doubles the error
    # of L = 1 - 2 delta, which no longer holds even at delta = 1e-4
    _f("transfer: kernel 20% too wide (mixture range)", "transfer operator: A.3 mixture",
       "predinfo_theory/transfer/operator.py",
       "return (_gauss((x[:, None] - m[None, :]) / sigma, sigma)",
       "return (_gauss((x[:, None] - m[None, :]) / (1.2 * sigma), sigma)", "A.3.far_from_bp"),
    _f("asymptotics: g' = 1 - 2 x*^2 (small delta)", "derivation: asymptotics, range",
       D + "asymptotics.py", "gp = 1 - w  ", "gp = 1 - 2 * w  ", "A.3.small_delta"),
    # sec4.3.non_markovian is inconclusive with --quick (the velocity servo reaches its
    # target within a step: the sensor is near-Markov); with a tenth of the torque the
    # servo lags, the wheel rate carries the past, and the CMI is significant (decided);
    # a KSG CMI shifted by psi(k + 1) - psi(k) makes the Markov map's CMI non-zero (failed)
    _f("arena: torque cap / 10 (non-Markovian)", "arena: physics, memory",
       "predinfo_theory/arena/robot.py", "max_torque: float = 25.6",
       "max_torque: float = 2.56", "sec4.3.non_markovian"),
    _f("estimator: KSG CMI psi(k + 1)", "estimator: KSG, CMI", "predinfo_theory/information/ksg.py",
       "        return digamma(k) - table[nxz] - table[nyz] + table[nz]",
       "        return digamma(k + 1) - table[nxz] - table[nyz] + table[nz]",
       "sec4.3.non_markovian"),
    # -- the MuJoCo embodiment (issue 23; left out where mujoco is not installed) ----------
    # the servo's torque cap at a tenth: the wheels lag their targets, the MI and the
    # spatial-entropy peaks move (quick, random starts: fig3.mujoco.coincidence
    # not-reproduced -> inconclusive; the argmax row is not-reproduced with and without it
    # at 3 000 steps).  Measured and not caught: the wheel-floor friction at a tenth (no
    # verdict of the quick rows changes)
    _f("mujoco: servo force cap / 10", "mujoco: physics",
       "predinfo_theory/arena/mujoco/model.py",
       'forcerange="{_f(-params.max_torque, params.max_torque)}"',
       'forcerange="{_f(-params.max_torque / 10, params.max_torque / 10)}"',
       "fig3.mujoco.coincidence", requires=("mujoco",)),
    # -- the learning rule and the sweep's seeding ---------------------------------------------
    _f("learning rule: eps c x y", "learning rule", "predinfo_theory/simulate/_rule_kernel.py",
       "w = w * te", "w = w * e", "eq30"),
    _f("sweep: every task the same seed", "sweep: seeding", "predinfo_theory/_rng.py",
       "spawn_key=(*root.spawn_key, flat)", "spawn_key=(*root.spawn_key, 0)", "eq16.binned"),
)
