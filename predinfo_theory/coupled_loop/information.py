"""Exact information quantities of the stationary two-channel loop, in bits.

From the stationary density of :mod:`.operator` (eqs. 15-16 and 21 in two dimensions):

* ``I(X_{t+1}; X_t) = H(X) - log2(2 pi e sigma^2)``: the conditional entropy of additive
  Gaussian noise in two channels is exactly ``2 * 1/2 log2(2 pi e sigma^2)``
  (:func:`loop_mutual_information`);
* the per-wheel ``I(X_{i,t+1}; X_{i,t})`` (what the robot of Sec. 4 measures on one sensor)
  from the joint density of ``(x_i', x_i)``, ``p(x_i', x_i) = int p(x) N(x_i'; tanh(C x)_i,
  sigma^2) dx_j`` (:func:`loop_wheel_mutual_information`);
* the transfer entropy from wheel j to wheel i with one-step histories,
  ``T_{j->i} = I(X_{i,t+1}; X_{j,t} | X_{i,t}) = H(X_i' | X_i) - 1/2 log2(2 pi e sigma^2)``
  (given both wheels, x_i' is the mean plus wheel i's noise) (:func:`loop_transfer_entropy`);
* the relaxation time ``1 / (1 - |lambda_2|)`` from the second eigenvalue of the operator
  (:func:`loop_mixing_time`).

Every function returns an :class:`~predinfo_theory.transfer.ExactValue` (``LoopValue`` is
its old name), the result type of the one-channel routes too: the value on the refinement
grid, the difference to the coarse grid as its error estimate, the grid size and the unit;
a stack of controllers C (..., 2, 2) and/or an array of sigma give an
:class:`~predinfo_theory.transfer.ExactArray` of the broadcast shape.  Wheels are numbered
1 and 2 (the paper's) in arguments; in arrays (C, states x of shape (..., 2)) wheel 1 is
index 0 and wheel 2 index 1.  For
diagonal C the loop is two independent one-channel maps, and every quantity reduces to
the one-channel exact numerics (:func:`predinfo_theory.exact_mutual_information`, ...).
:func:`loop_gaussian_information` gives the closed forms of the linearised loop
(log-determinants), the small-gain limit of the same quantities.

May import: numpy, scipy.sparse.linalg, :mod:`.operator`, :mod:`.solver`,
:mod:`predinfo_theory._threads`, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.transfer.result`,
:mod:`predinfo_theory.learning.loop` (its Lyapunov solver, inside
:func:`loop_gaussian_information`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .._threads import one_thread
from .._units import from_bits, unit_name
from .._validation import check_flag, warn_sigma_swapped
from ..transfer.result import ExactResult, ExactValue, broadcast
from .operator import _Operator, as_controller, check_sigma, check_wheel, loop_grid_size
from .solver import _solutions

__all__ = ["LoopValue", "loop_mutual_information", "loop_wheel_mutual_information",
           "loop_transfer_entropy", "loop_mixing_time", "loop_entropy",
           "loop_gaussian_information"]

_LN2 = math.log(2)


#: the result type of every exact route, one- and two-channel (:class:`ExactValue`, a
#: float with ``error``, ``nodes`` and ``unit``); ``LoopValue`` is its name up to 0.3
LoopValue = ExactValue


def _value(fn, C, sigma, base, refine) -> ExactValue:
    C = as_controller(C)
    sigma = check_sigma(sigma)
    unit = unit_name(base)
    coarse, fine, info = _solutions(C, sigma, refine)
    v0 = fn(coarse, sigma) / _LN2
    if fine is None:
        return ExactValue(float(from_bits(v0, base)), math.nan, info["n"], unit)
    v1 = fn(fine, sigma) / _LN2
    return ExactValue(float(from_bits(v1, base)), float(from_bits(abs(v1 - v0), base)),
                      info["n_refined"], unit)


def _over(extract, C, sigma, base, refine, *, route=None) -> ExactResult:
    """``_value(extract, ...)`` (or ``route(C, sigma)``) over broadcast controllers C of
    shape (..., 2, 2) and noises sigma of shape (...)."""
    warn_sigma_swapped(sigma, stacklevel=4)
    unit = "steps" if route is not None else unit_name(base)
    check_flag("refine", refine)
    if route is None:
        def route(C, sigma):
            return _value(extract, C, sigma, base, refine)
    return broadcast(route, {"C": C, "sigma": sigma}, unit=unit, core={"C": 2})


def _noise_nats(sigma: float) -> float:
    """Entropy of one channel's noise, 1/2 ln(2 pi e sigma^2) (eq. 19)."""
    return 0.5 * math.log(2 * math.pi * math.e * sigma * sigma)


def loop_entropy(C: ArrayLike, sigma: ArrayLike, *, base: float | str = 2,
                 refine: bool = True) -> ExactResult:
    """Differential entropy ``H(X_1, X_2)`` of the stationary loop (2-D eq. 18).

    Examples
    --------
    >>> s = 0.2                     # C = 0: two independent noise channels
    >>> h = loop_entropy(np.zeros((2, 2)), s)
    >>> bool(abs(h.value - np.log2(2 * np.pi * np.e * s * s)) < 1e-10)
    True
    """
    return _over(lambda r, s: r["H"], C, sigma, base, refine)


def loop_mutual_information(C: ArrayLike, sigma: ArrayLike, *, base: float | str = 2,
                            refine: bool = True) -> ExactResult:
    """Exact ``I(X_{t+1}; X_t)`` of the two-channel loop ``x' = tanh(C x) + sigma xi``.

    Parameters
    ----------
    C : array_like, shape (2, 2) or (..., 2, 2)
        Controller matrix (eq. 2), finite; a stack of them (leading dimensions broadcast
        against ``sigma``).  Row/column 0 of the array is wheel 1, row/column 1 wheel 2.
    sigma : float or array_like, > 0
        Noise standard deviation per channel (``UserWarning`` for sigma > 1: beyond the
        range of tanh).
    base : float or str
        Logarithm base of the result (2: bits; ``"bits"``, ``"nats"`` accepted).
    refine : bool
        Compute the refinement grid and report the error estimate (default True).

    Returns
    -------
    ExactValue or ExactArray
        The MI (eqs. 16, 21 in 2-D): ``H(X) - log2(2 pi e sigma^2)``, on the refinement
        grid, with ``error`` (``|refined - coarse|``), ``nodes`` and ``unit``; a float for
        one controller and one sigma, an array of the broadcast batch shape otherwise
        (the type of the one-channel :func:`~predinfo_theory.exact_mutual_information`).

    Raises
    ------
    ValueError
        Bad ``C`` or ``sigma``, or a grid too large for :data:`~.operator.MAX_BYTES`.

    Notes
    -----
    For ``C = diag(c1, c2)`` it is the sum of the one-channel values,
    ``exact_mutual_information(c1, sigma) + exact_mutual_information(c2, sigma)``.

    Examples
    --------
    >>> from predinfo_theory import exact_mutual_information
    >>> i2 = loop_mutual_information(np.diag([0.7, 1.1]), 0.2)
    >>> i1 = exact_mutual_information(0.7, 0.2) + exact_mutual_information(1.1, 0.2)
    >>> bool(abs(i2.value - i1) < 1e-10), i2.unit
    (True, 'bit')
    """
    return _over(lambda r, s: r["H"] - 2.0 * _noise_nats(s), C, sigma, base, refine)


def loop_wheel_mutual_information(C: ArrayLike, sigma: ArrayLike, wheel: int = 1, *,
                                  base: float | str = 2, refine: bool = True) -> ExactResult:
    """Exact per-wheel ``I(X_{i,t+1}; X_{i,t})`` of the loop (one sensor's MI, Sec. 4).

    Parameters
    ----------
    C, sigma, base, refine
        As for :func:`loop_mutual_information`.
    wheel : {1, 2}
        Which wheel, numbered 1 and 2 as in the paper (row/column 0 or 1 of the array C).

    Returns
    -------
    ExactValue or ExactArray

    Notes
    -----
    ``I = int p(x_i', x_i) log(p(x_i', x_i) / (p(x_i') p(x_i)))`` with the joint density
    ``p(x_i', x_i) = int p(x_i, x_j) N(x_i'; tanh(C x)_i, sigma^2) dx_j`` on the grid.  For
    diagonal C it equals ``exact_mutual_information(C_ii, sigma)``.

    Examples
    --------
    >>> from predinfo_theory import exact_mutual_information
    >>> v = loop_wheel_mutual_information(np.diag([0.7, 1.1]), 0.2, wheel=2)
    >>> bool(abs(v.value - exact_mutual_information(1.1, 0.2)) < 1e-10)
    True
    """
    wheel = check_wheel(wheel)
    return _over(lambda r, s: r[f"I{wheel}"], C, sigma, base, refine)


def loop_transfer_entropy(C: ArrayLike, sigma: ArrayLike, source: int = 2, target: int = 1,
                          *, base: float | str = 2, refine: bool = True) -> ExactResult:
    """Exact transfer entropy ``T_{source -> target}`` between the wheels, one-step histories.

    Parameters
    ----------
    C, sigma, base, refine
        As for :func:`loop_mutual_information`.
    source, target : {1, 2}
        The two different wheels, numbered 1 and 2 as in the paper (row/column 0 or 1 of
        the array C): ``T_{j->i} = I(X_{i,t+1}; X_{j,t} | X_{i,t})``.

    Returns
    -------
    ExactValue or ExactArray

    Notes
    -----
    ``T_{j->i} = H(X_i' | X_i) - H(X_i' | X_i, X_j)`` and the second term is exactly the
    noise entropy ``1/2 log2(2 pi e sigma^2)`` (the loop is Markov in (x_1, x_2) and the
    noise is independent per channel), so ``T = H(X_i', X_i) - H(X_i) - 1/2 log2(2 pi e
    sigma^2)``.  Zero for ``C_ij = 0`` (nothing flows from j to i).

    Examples
    --------
    >>> t = loop_transfer_entropy(np.diag([0.7, 1.1]), 0.2)
    >>> bool(abs(t.value) < 1e-10)
    True
    >>> loop_transfer_entropy([[0.5, 0.4], [0.0, 0.5]], 0.2).value > 0.05
    True
    """
    source, target = check_wheel(source, "source"), check_wheel(target, "target")
    if source == target:
        raise ValueError(f"source and target must differ, got {source!r} and {target!r}")
    i = target
    return _over(lambda r, s: r[f"H{i}_joint"] - r[f"H{i}"] - _noise_nats(s), C, sigma,
                 base, refine)


#: below this spectral gap 1 - |lambda_2| the eigenvalue has no reliable digits left
_GAP_FLOOR = 1e-10


def _second_eigenvalue(C, sigma, X, n) -> complex:
    """lambda_2 of the Nystrom operator, by ARPACK on the deflated operator K - p 1^T W."""
    from scipy.sparse.linalg import LinearOperator, eigs

    from .solver import _solve

    p = np.asarray(_solve(tuple(float(v) for v in C.ravel()), sigma, X, n)["p"]).ravel()
    op = _Operator(C, sigma, X, n)
    N = n * n
    with one_thread():
        lin = LinearOperator((N, N), dtype=float,
                             matvec=lambda v: op.apply(v.ravel()) - p * (op.W @ v.ravel()))
        v0 = np.cos(np.add.outer(op.x, 0.7 * op.x)).ravel()
        vals = eigs(lin, k=3, which="LM", v0=v0, tol=1e-13, ncv=min(N - 2, 30),
                    maxiter=50 * N, return_eigenvectors=False)
    return complex(vals[np.argmax(np.abs(vals))])


def loop_mixing_time(C: ArrayLike, sigma: ArrayLike, *, refine: bool = True) -> ExactResult:
    """Relaxation time ``1 / (1 - |lambda_2|)`` of the loop, in steps.

    ``lambda_2`` is the second-largest eigenvalue (in modulus) of the transfer operator
    (the slowest relaxation of any perturbation of the stationary density: the switching
    between modes above the bifurcation point, a rotation for rotation-like C).

    Parameters
    ----------
    C, sigma, refine
        As for :func:`loop_mutual_information`.

    Returns
    -------
    ExactValue or ExactArray
        Unit ``"steps"``; ``value = inf`` (error ``nan``) where ``1 - |lambda_2| < 1e-10``,
        beyond what a double-precision eigenvalue resolves.

    Notes
    -----
    For ``C = diag(c1, c2)`` the operator is the tensor product of the one-channel
    operators, its eigenvalues are the products, and the time is
    ``max(mixing_time(c1, sigma), mixing_time(c2, sigma))``.

    Examples
    --------
    >>> from predinfo_theory import mixing_time
    >>> t = loop_mixing_time(np.diag([0.5, 0.8]), 0.2)
    >>> bool(abs(t.value - mixing_time(0.8, 0.2)) < 1e-8), t.unit
    (True, 'steps')
    """
    return _over(None, C, sigma, 2, refine,
                 route=lambda C, sigma: _mixing_time(C, sigma, refine))


def _mixing_time(C, sigma, refine) -> ExactValue:
    C = as_controller(C)
    sigma = check_sigma(sigma)
    info = loop_grid_size(C, sigma, refine=refine)
    grids = [info["n"]] + ([info["n_refined"]] if refine else [])
    times = []
    for n in grids:
        gap = 1.0 - abs(_second_eigenvalue(C, sigma, info["half_width"], n))
        if gap < _GAP_FLOOR:
            return ExactValue(math.inf, math.nan, n, "steps")
        times.append(1.0 / gap)
    err = abs(times[-1] - times[0]) if refine else math.nan
    return ExactValue(times[-1], err, grids[-1], "steps")


def loop_gaussian_information(C: ArrayLike, sigma: float = 1.0, *, base: float = 2) -> dict:
    """Closed forms for the linear loop ``x' = C x + sigma xi`` (small-gain limit of tanh).

    Parameters
    ----------
    C : array_like (2, 2)
        Spectral radius < 1 (else there is no stationary state).
    sigma : float, > 0
        Noise (the results do not depend on it: the linear loop is scale-free).
    base : float

    Returns
    -------
    dict
        ``mi`` = 1/2 log det(S) with ``S = C S C^T + 1`` (Sigma = sigma^2 S), ``wheel_mi``
        (2,) = -1/2 log(1 - rho_i^2), rho_i = (C S)_ii / sqrt(S_ii (C S C^T + 1)_ii), and
        ``te`` {"2->1", "1->2"} = 1/2 log((S_ii - (C S)_ii^2 / S_ii) / 1): the conditional
        variance of x_i' given x_i over the noise variance; all in units of ``base``.

    Raises
    ------
    ValueError
        If the spectral radius of C is >= 1.

    Examples
    --------
    >>> g = loop_gaussian_information(np.diag([0.6, 0.0]))
    >>> bool(abs(g["mi"] + 0.5 * np.log2(1 - 0.36)) < 1e-12), abs(g["te"]["2->1"])
    (True, 0.0)
    """
    C = as_controller(C)
    check_sigma(sigma)
    unit_name(base)
    rho = float(np.max(np.abs(np.linalg.eigvals(C))))
    if not rho < 1.0 - 1e-8:   # at 1 - 1e-8 the stationary variance is ~1e8 sigma^2
        raise ValueError(f"C must have spectral radius < 1 - 1e-8 for the linear loop "
                         f"(else no stationary state), got {rho!r}")
    from ..learning.loop import _lyapunov  # S = C S C^T + 1 (the rule's solver)

    S = _lyapunov(C, np.eye(2))
    CS = C @ S
    out = {"mi": 0.5 * math.log2(np.linalg.det(S))}
    wheel, te = [], {}
    for i in (0, 1):
        cov = CS[i, i]                       # Cov(x_i', x_i) = (C S)_ii (units sigma^2)
        r2 = cov * cov / (S[i, i] * S[i, i])  # S'_ii = S_ii by stationarity
        wheel.append(-0.5 * math.log2(1.0 - r2))
        te[f"{2 - i}->{i + 1}"] = 0.5 * math.log2(S[i, i] - cov * cov / S[i, i])
    return {"mi": float(from_bits(out["mi"], base)),
            "wheel_mi": np.asarray(from_bits(np.array(wheel), base)),
            "te": {k: float(from_bits(v, base)) for k, v in te.items()}}
