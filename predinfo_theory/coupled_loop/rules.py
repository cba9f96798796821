"""Judging the online multichannel rules against the exact MI of the loop; ground truth.

:func:`loop_rule_endpoints` runs :func:`predinfo_theory.learn_loop` with each rule
(``"local"``, ``"diagonal"``, ``"lyapunov"``; App. A.4 and the multichannel rule of
:mod:`predinfo_theory.learning.loop`) from several starts and evaluates the exact 2-D MI
where each run ends (mean C over the last half of the run): the gap in C to an exact
maximiser (modulo the symmetries of the MI, :func:`~.maximum.controller_distance`) and the
MI lost.  :func:`loop_ground_truth` lists exact per-wheel MI and transfer-entropy values of
coupled loops: reference values for estimators of nonlinear, non-Gaussian processes.

May import: numpy, :mod:`.operator`, :mod:`.information`, :mod:`.maximum`,
:mod:`predinfo_theory.learning` (``learn_loop``), :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._units`, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory.exceptions`, :mod:`predinfo_theory._progress`.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._rng import chain_seeds
from .._units import check_base
from .._validation import as_finite_array, check_finite, check_int, check_positive
from ..exceptions import WorkTooLargeError
from .information import (
    loop_mutual_information,
    loop_transfer_entropy,
    loop_wheel_mutual_information,
)
from .maximum import controller_distance
from .operator import as_controller, check_sigma, loop_grid_size

__all__ = ["loop_rule_endpoints", "loop_ground_truth", "GROUND_TRUTH_CONTROLLERS"]

RULES = ("local", "diagonal", "lyapunov")
#: most learning steps of one loop_rule_endpoints call (all rules and starts)
MAX_RULE_STEPS = 10**7


def loop_rule_endpoints(sigma: float, starts: ArrayLike, *, C_star: ArrayLike,
                        mi_star: float, rules=RULES, n_steps: int = 20000, eps: float = 3e-3,
                        rng=None, progress: bool = True) -> list[dict]:
    """Where each online rule ends from each start, against the exact maximum.

    Parameters
    ----------
    sigma : float, > 0
    starts : array_like, shape (n_starts, 2, 2)
        Initial controllers.
    C_star : array_like (2, 2)
        An exact maximiser of the 2-D MI (e.g. from :func:`~.maximum.loop_gradient_ascent`).
    mi_star : float
        The maximum (bits).
    rules : sequence of {"local", "diagonal", "lyapunov"}
    n_steps : int
        Steps per run; the end point is the mean C over the last half.
    eps : float
        Learning rate.
    rng : seed or Generator
        One child stream per (rule, start), so a run does not depend on the others.
    progress : bool
        Show a progress bar over the runs once the call has run for 3 s.

    Returns
    -------
    list of dict
        One per (rule, start): ``rule``, ``start`` (index), ``C0``, ``C_end`` (2, 2; NaN if
        the run failed), ``mi_end`` and ``wheel_mi_end`` (bits, default grid without
        refinement), ``gap_C`` (Frobenius, modulo symmetries), ``mi_lost`` (bits) and
        ``failure`` (``""`` or why the run or its evaluation stopped: a diverged or NaN C,
        or a grid too large for C).

    Raises
    ------
    ValueError
        Any bad argument (named in the message), before any run starts: a bad argument
        is never turned into a failure row.
    """
    sigma = check_sigma(sigma)
    starts = as_finite_array("starts", starts, ndim=(2, 3))
    if starts.shape[-2:] != (2, 2) or starts.size == 0:
        raise ValueError(f"starts must have shape (n_starts, 2, 2) or (2, 2), got shape "
                         f"{starts.shape}")
    starts = starts.reshape(-1, 2, 2)
    C_star = as_controller(C_star, "C_star")
    mi_star = check_finite("mi_star", mi_star)
    n_steps = check_int("n_steps", n_steps, minimum=2)
    eps = check_positive("eps", eps, maximum=1.0)
    rules = _check_rules(rules)
    total = n_steps * len(rules) * len(starts)
    if total > MAX_RULE_STEPS:
        raise WorkTooLargeError(f"n_steps={n_steps} for {len(rules)} rule(s) x {len(starts)} "
                                f"start(s) is {total} learning steps, more than "
                                f"MAX_RULE_STEPS = {MAX_RULE_STEPS}")
    streams = chain_seeds(rng, len(rules) * len(starts))
    bar = progress_bar(progress, len(rules) * len(starts), "loop_rule_endpoints", unit="run")
    try:
        return _endpoint_rows(sigma, starts, C_star, mi_star, rules, n_steps, eps, streams,
                              bar)
    finally:
        bar.close()


def _endpoint_rows(sigma, starts, C_star, mi_star, rules, n_steps, eps, streams, bar):
    from ..learning import LearningDiverged, learn_loop

    rows = []
    for ir, rule in enumerate(rules):
        for k, C0 in enumerate(starts):
            bar.update()
            row = {"rule": rule, "start": k, "C0": C0.copy(), "C_end": np.full((2, 2), np.nan),
                   "mi_end": math.nan, "wheel_mi_end": math.nan, "gap_C": math.nan,
                   "mi_lost": math.nan, "failure": ""}
            try:   # bad arguments were refused above: only a diverged run is a row
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    res = learn_loop(C0, sigma, n_steps, eps=eps, rule=rule,
                                     rng=streams[ir * len(starts) + k])
            except LearningDiverged as exc:
                row["failure"] = f"{type(exc).__name__}: {str(exc).splitlines()[0][:120]}"
                rows.append(row)
                continue
            C_end = res.C_mean[0]
            row["C_end"] = C_end
            if not np.all(np.isfinite(C_end)):
                row["failure"] = "the learned C is not finite"
                rows.append(row)
                continue
            try:
                loop_grid_size(C_end, sigma, refine=False)
            except ValueError as exc:   # the learned gain needs a grid beyond MAX_BYTES
                row["failure"] = f"{type(exc).__name__}: {str(exc).splitlines()[0][:120]}"
                rows.append(row)
                continue
            mi = loop_mutual_information(C_end, sigma, refine=False).value
            row["mi_end"] = mi
            row["wheel_mi_end"] = loop_wheel_mutual_information(C_end, sigma,
                                                                refine=False).value
            row["gap_C"] = controller_distance(C_end, C_star)
            row["mi_lost"] = mi_star - mi
            rows.append(row)
    return rows


def _check_rules(rules) -> tuple[str, ...]:
    """A rule name or a non-empty sequence of names from RULES (errors name ``rules``)."""
    if isinstance(rules, str):
        rules = (rules,)
    if isinstance(rules, np.ndarray) or not isinstance(rules, (list, tuple)) or not rules:
        raise ValueError(f"rules must be a non-empty list of names from {RULES}, "
                         f"got {rules!r}")
    for r in rules:
        if not isinstance(r, str) or r not in RULES:
            raise ValueError(f"rules must be a subset of {RULES}, got {r!r}")
    return tuple(rules)


#: coupled controllers of the ground-truth cases: one-way drive, mutual excitation,
#: rotation (all with a stationary density the default grids resolve for sigma >= 0.1)
GROUND_TRUTH_CONTROLLERS = {
    "one_way": ((0.6, 0.5), (0.0, 0.6)),
    "mutual": ((0.9, 0.3), (0.3, 0.9)),
    "rotation": ((1.0, 0.4), (-0.4, 1.0)),
}


def loop_ground_truth(sigma: float = 0.2, *, names=None, base: float = 2) -> list[dict]:
    """Exact per-wheel MI and transfer entropies of coupled loops, for estimator tests.

    Parameters
    ----------
    sigma : float, > 0
    names : sequence of str, optional
        Keys of :data:`GROUND_TRUTH_CONTROLLERS` (default all).
    base : float

    Returns
    -------
    list of dict
        One per (controller, quantity): ``name``, ``C``, ``sigma``, ``quantity``
        (``"wheel_mi_1"``, ``"wheel_mi_2"``, ``"te_2->1"``, ``"te_1->2"``), ``value``,
        ``error`` (grid refinement) and the estimator's inputs, described in ``pairs``:
        for ``x = simulate_loop(C, sigma, n)[:, 0, :]``, wheel MI i is
        ``I(x[1:, i-1]; x[:-1, i-1])`` and ``te_j->i`` is
        ``I(x[1:, i-1]; x[:-1, :]) - I(x[1:, i-1]; x[:-1, i-1])`` (chain rule).

    Examples
    --------
    >>> cases = loop_ground_truth(0.2, names=["one_way"])
    >>> [c["quantity"] for c in cases]
    ['wheel_mi_1', 'wheel_mi_2', 'te_2->1', 'te_1->2']
    >>> bool(abs(cases[3]["value"]) < 1e-10)     # nothing flows from wheel 1 to wheel 2
    True
    """
    sigma = check_sigma(sigma)
    check_base(base)
    if names is None:
        names = list(GROUND_TRUTH_CONTROLLERS)
    elif isinstance(names, str):
        names = [names]
    elif isinstance(names, (list, tuple)) and names:
        names = list(names)
    else:
        raise ValueError(f"names must be a non-empty list of keys of "
                         f"GROUND_TRUTH_CONTROLLERS, got {names!r}")
    out = []
    for name in names:
        if not isinstance(name, str) or name not in GROUND_TRUTH_CONTROLLERS:
            raise ValueError(f"names must be among {sorted(GROUND_TRUTH_CONTROLLERS)}, "
                             f"got {name!r}")
        C = np.array(GROUND_TRUTH_CONTROLLERS[name], dtype=float)
        vals = {
            "wheel_mi_1": loop_wheel_mutual_information(C, sigma, 1, base=base),
            "wheel_mi_2": loop_wheel_mutual_information(C, sigma, 2, base=base),
            "te_2->1": loop_transfer_entropy(C, sigma, 2, 1, base=base),
            "te_1->2": loop_transfer_entropy(C, sigma, 1, 2, base=base),
        }
        for q, v in vals.items():
            out.append({"name": name, "C": C, "sigma": sigma, "quantity": q,
                        "value": v.value, "error": v.error, "unit": v.unit,
                        "pairs": "see docstring"})
    return out
