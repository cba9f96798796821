"""Rule (30) of Sec. 5 on the noisy tanh map, and where it stops (eqs. 29-30, App. A.4).

Rule (30), ``c <- c + eps (1 - 2 c x_t y_t)`` with ``y_t = tanh(c x_t)``, runs on the noisy
tanh map ``x_{t+1} = y_t + sigma xi_{t+1}`` (:func:`learn_map`);
:func:`learning_rule_fixed_point` is the stationary point 1 = 2 c x^2, x = tanh(c x),
:func:`rule_mean_drift` and :func:`rule_adiabatic_point` the slow-learning limit on the
exact stationary density.

Determinism: ``rng`` is normalised once; one SeedSequence child is spawned for the call
and one grandchild per chain, so chain ``i`` is the same whatever ``n_chains`` is.
Noise is drawn per chain in consecutive blocks by numpy; the rule runs in the compiled
kernel :func:`predinfo_theory.simulate._rule_kernel.learn_map_block` (numba, disk-cached),
so the numbers do not depend on the block size either.

May import: numpy, scipy.optimize, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`, :mod:`predinfo_theory._progress`,
:mod:`predinfo_theory.transfer`, :mod:`.common`, :mod:`predinfo_theory.simulate._rule_kernel`
(inside :func:`learn_map`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

from .. import transfer
from .._progress import progress_bar
from .._rng import chain_streams
from .._validation import (
    check_finite,
    check_int,
    check_memory,
    check_positive,
    check_range,
)
from ..transfer.operator import resolvable_range
from .common import (
    MAX_RATE,
    LearningDiverged,
    _check_bounds,
    _infer_chains,
    _mean_std,
    _per_chain,
    _schedule,
    block_steps,
)

__all__ = [
    "LearningResult",
    "learning_rule_fixed_point",
    "rule_adiabatic_point",
    "rule_mean_drift",
    "learn_map",
]


@dataclasses.dataclass(frozen=True)
class LearningResult:
    """Result of :func:`learn_map`.

    ``t`` (n_recorded,): step of each recorded row (0: the initial gain); ``c_trace``
    (n_recorded, n_chains): the gain every ``decimate`` steps, time first; ``c_final``
    (n_chains,): after ``n_steps``; ``c_mean``, ``c_std`` (n_chains,): mean and standard
    deviation over every step of the last ``average_last`` of the run; ``x_final``
    (n_chains,): the last sensor value; ``settings``: the arguments (per-chain arrays).
    """

    t: np.ndarray
    c_trace: np.ndarray
    c_final: np.ndarray
    c_mean: np.ndarray
    c_std: np.ndarray
    x_final: np.ndarray
    settings: dict

    def __repr__(self) -> str:
        c = np.asarray(self.c_final)
        return (f"LearningResult({np.asarray(self.t).size} records, {c.size} chains, "
                f"c_final {c.min():.6g}..{c.max():.6g}, c_mean "
                f"{np.mean(self.c_mean):.6g})")


def learning_rule_fixed_point():
    """Stationary point of rule (30)/(35) with x at the fixed point (Sec. 5).

    Solves ``1 = 2 c x^2`` and ``x = tanh(c x)``: with ``c = 1/(2 x^2)`` the single
    equation ``x = tanh(1/(2x))`` (increasing minus decreasing on ``x > 0``, one root) is
    solved by Newton's method to machine precision.

    Returns ``(c, x)`` floats: c = 1.19104893894542..., x = 0.64791822902960... (the
    paper prints c = 1.191).

    Examples
    --------
    >>> c, x = learning_rule_fixed_point()
    >>> round(c, 12), abs(2 * c * x * x - 1) < 1e-15, abs(x - math.tanh(c * x)) < 1e-15
    (1.191048938945, True, True)
    """
    x = 0.65
    for _ in range(60):
        th = math.tanh(1.0 / (2.0 * x))
        f = x - th
        df = 1.0 + (1.0 - th * th) / (2.0 * x * x)
        dx = f / df
        x -= dx
        if abs(dx) < 1e-17:
            break
    return 1.0 / (2.0 * x * x), x


def rule_mean_drift(c: float, sigma: float, *, nodes: int | None = None) -> float:
    """Mean increment of rule (30) per unit eps, ``1 - 2 c E_{p_c}[x tanh(c x)]``.

    The expectation is over the exact stationary density ``p_c`` of the noisy map at the
    gain ``c`` (:func:`predinfo_theory.stationary_density`), which is what the state
    samples when learning is slow (eps -> 0).  Learning drifts up where this is positive
    and down where it is negative.

    ``c`` finite, ``sigma > 0``; ``nodes``: transfer-operator half-grid nodes (default: fine
    enough for c up to 3).  Returns a float.

    Examples
    --------
    >>> bool(rule_mean_drift(1.0, 0.1) > 0 > rule_mean_drift(1.4, 0.1))
    True
    """
    c = check_finite("c", c)
    sigma = check_positive("sigma", sigma)
    n = _default_nodes(sigma) if nodes is None else nodes
    d = transfer.stationary_density(c, sigma, nodes=n, refine=False)
    x = d.nodes
    return 1.0 - 2.0 * c * float(np.sum(d.weights * d.values * x * np.tanh(c * x)))


def _default_nodes(sigma: float) -> int:
    """The grid for gains up to 3 (the rule's root lies in [0.5, 3]), or a ValueError
    naming sigma and the range the transfer operator resolves."""
    n = transfer.auto_nodes(3.0, sigma)
    if n > transfer.MAX_NODES:
        raise ValueError(f"sigma = {sigma!r} needs {n} nodes > MAX_NODES = "
                         f"{transfer.MAX_NODES} on the grid for gains up to 3; "
                         f"{resolvable_range(3.0, sigma)}")
    return n


def rule_adiabatic_point(sigma: float, *, nodes: int | None = None,
                         progress: bool = True) -> float:
    """Where rule (30) stops on the noisy map in the slow-learning limit eps -> 0.

    For eps -> 0 the state samples the stationary density p_c of the map at the current
    gain, so learning stops where the mean increment vanishes:
    ``2 c E_{p_c}[x tanh(c x)] = 1`` (:func:`rule_mean_drift` = 0; root by Brent's
    method on [0.5, 3]).  ``sigma = 0`` gives :func:`learning_rule_fixed_point`.

    ``sigma >= 0``; ``nodes``: transfer-operator half-grid nodes (default: fine enough for
    c up to 3; each of Brent's ~10-40 evaluations is one solve on that grid);
    ``progress``: a tqdm bar over the evaluations, shown once the call has run a few
    seconds.  Returns the gain (float).

    Examples
    --------
    >>> round(rule_adiabatic_point(0.1), 4)
    1.2098
    """
    from scipy.optimize import brentq

    sigma = check_range("sigma", sigma, 0.0, math.inf)
    if sigma == 0:
        return learning_rule_fixed_point()[0]
    n = _default_nodes(sigma) if nodes is None else nodes
    bar = progress_bar(progress, None, "rule_adiabatic_point", unit="solve")

    def drift(c):
        out = -rule_mean_drift(c, sigma, nodes=n)
        bar.update()
        return out

    try:
        return float(brentq(drift, 0.5, 3.0, xtol=1e-13, rtol=4 * np.finfo(float).eps))
    finally:
        bar.close()


def learn_map(c0: ArrayLike, sigma: ArrayLike, n_steps: int, *, eps, n_chains=None, x0=None,
              decimate=None, average_last=0.5, rng=None, c_bounds=(-10.0, 10.0),
              progress=True) -> LearningResult:
    """Run rule (30) online on the noisy tanh map, many chains per call (Sec. 5).

    Per step: ``y_t = tanh(c_t x_t)``, ``c_{t+1} = c_t + eps (1 - 2 c_t x_t y_t)``,
    ``x_{t+1} = y_t + sigma xi_{t+1}``.

    Parameters
    ----------
    c0 : float or array_like, shape (n_chains,)
        Initial gain(s), finite, inside ``c_bounds``.
    sigma : float or array_like, shape (n_chains,)
        Noise standard deviation(s), >= 0 (0: the deterministic map).
    n_steps : int >= 1
    eps : float or array_like, shape (n_chains,)
        Learning rate(s) of eq. (30), > 0.
    n_chains : int, optional
        Number of chains; default: the length of any array argument, else 1.
    x0 : float or array_like, shape (n_chains,), optional
        Initial sensor value(s).  Default: drawn per chain uniformly on ``[-1, 1]`` from the
        chain's state stream, the same x_0 as :func:`predinfo_theory.simulate_map` draws for
        chain ``i`` with the same ``rng``.  (With ``sigma = 0`` and ``x0 = 0`` the map stays
        at 0 and c grows by eps per step.)
    decimate : int, optional
        Record every ``decimate``-th step; default ``max(1, n_steps // 1000)``.
    average_last : float in (0, 1]
        Fraction of the run (at the end) over which ``c_mean`` and ``c_std`` are taken.
    rng : None, int, SeedSequence or Generator
    c_bounds : (float, float)
        A chain whose gain leaves ``[low, high]`` raises :class:`LearningDiverged`.
    progress : bool, default True
        tqdm progress bar, shown once the call has run a few seconds.

    Returns
    -------
    LearningResult

    Raises
    ------
    ValueError
        ``eps <= 0``, ``sigma < 0``, non-finite or out-of-bounds ``c0``, bad sizes.
    LearningDiverged
        (a RuntimeError) if a gain leaves ``c_bounds``; it carries the trace so far.

    Notes
    -----
    ``c x_t y_t = z tanh z >= 0`` (z = c x_t), so ``Delta c <= eps`` at every step.  Without
    noise the joint fixed point of (x, c) is ``x = tanh(c x)``, ``1 = 2 c x^2`` for every
    eps (:func:`learning_rule_fixed_point`); eps sets the speed (App. A.4).

    The steps run in a compiled kernel, chain by chain, on normals numpy draws from each
    chain's stream; ``c_mean`` and ``c_std`` come from per-chain compensated sums in time
    order, so every result of chain ``i`` is the same bits whatever ``n_chains``.

    References
    ----------
    Ay et al. (2008), eqs. (29)-(30), (35) and App. A.4.

    Examples
    --------
    >>> r = learn_map(1.5, 0.0, 20000, eps=0.01)
    >>> bool(abs(r.c_final[0] - learning_rule_fixed_point()[0]) < 1e-6)
    True
    """
    from ..simulate._rule_kernel import learn_map_block  # numba loads on first use

    n_chains = _infer_chains(n_chains, c0, sigma, eps, x0)
    c = _per_chain("c0", c0, n_chains)
    sig = _per_chain("sigma", sigma, n_chains)
    if np.any(sig < 0) or np.any(sig > MAX_RATE):
        raise ValueError(f"sigma must be >= 0 and <= {MAX_RATE:g}, got {sigma!r}")
    ee = _per_chain("eps", eps, n_chains)
    if np.any(ee <= 0) or np.any(ee > MAX_RATE):
        raise ValueError(f"eps must be > 0 and <= {MAX_RATE:g}, got {eps!r}")
    gens, state = chain_streams(rng, n_chains)
    x = (np.array([g.uniform(-1.0, 1.0) for g in state]) if x0 is None
         else _per_chain("x0", x0, n_chains))
    n_steps = check_int("n_steps", n_steps, minimum=1)
    decimate, average_last, avg_from = _schedule(n_steps, decimate, average_last)
    lo, hi = _check_bounds(c_bounds, c)
    noisy = bool(np.any(sig > 0))
    settings = dict(c0=c.copy(), sigma=sig.copy(), eps=ee.copy(), x0=x.copy(),
                    n_steps=n_steps, decimate=decimate, average_last=average_last,
                    c_bounds=(lo, hi))

    n_rec = n_steps // decimate + 1
    check_memory("n_steps / decimate * n_chains (the trace)", 8.0 * n_rec * n_chains,
                 alternative="a larger decimate or fewer chains per call")
    rec = np.empty((n_rec, n_chains))
    rec[0] = c
    sums, comp = np.zeros((2, n_chains)), np.zeros((2, n_chains))
    bad_step, bad_value = np.full(n_chains, -1, dtype=np.int64), np.zeros(n_chains)
    block = block_steps(n_chains)
    noise = np.zeros((n_chains, min(block, n_steps)))
    two_eps = 2.0 * ee
    bar = progress_bar(progress, n_steps, "learn_map")
    done = 0
    while done < n_steps:
        nb = min(block, n_steps - done)
        if noisy:
            for j, g in enumerate(gens):
                g.standard_normal(out=noise[j, :nb])
        learn_map_block(c, x, ee, two_eps, sig, noise, done, nb, decimate, avg_from, lo, hi,
                        rec, sums, comp, bad_step, bad_value)
        if np.any(bad_step >= 0):
            bar.close()
            raise _diverged(bad_step, bad_value, rec, decimate, lo, hi, ee, sig, settings)
        done += nb
        bar.update(nb)
    bar.close()
    mean, std = _mean_std(sums[0] + comp[0], sums[1] + comp[1], n_steps - avg_from)
    return LearningResult(np.arange(n_rec) * decimate, rec, c.copy(), mean, std, x.copy(),
                          settings)


def _diverged(bad_step, bad_value, rec, decimate, lo, hi, ee, sig, settings):
    """The :class:`LearningDiverged` of the first step (then chain) out of bounds."""
    steps = np.where(bad_step >= 0, bad_step, np.iinfo(np.int64).max)
    chain = int(np.argmin(steps))
    step, value = int(steps[chain]), float(bad_value[chain])
    keep = step // decimate + 1
    return LearningDiverged(
        f"c left c_bounds [{lo}, {hi}] at step {step} in chain {chain} (c = {value!r}); "
        f"eps = {ee[chain]!r} may be too large (sigma = {sig[chain]!r}, "
        f"x0 = {settings['x0'][chain]!r})",
        t=np.arange(keep) * decimate, trace=rec[:keep].copy(), step=step, chain=chain,
        value=value)
