"""The maximum of the exact MI of the two-channel loop over the controller C.

Two one-parameter extensions of the paper's ``C = diag(c, c)`` (eq. 3) are scanned, the
symmetric ``[[c, d], [d, c]]`` (mutual excitation, eigenvalues c +- d) and the
antisymmetric ``[[c, d], [-d, c]]`` (a rotation by atan(d/c) scaled by sqrt(c^2 + d^2)),
and the general four entries are climbed by an exact gradient ascent (eq. 29 with the true
MI of the nonlinear loop, central differences on one fixed grid).

``I`` is invariant under ``C -> T C T^T`` for the eight signed permutations T and under
``C -> -C`` (``u_t = (-1)^t x_t`` is the loop of ``-C``), so ``d -> -d`` leaves both families'
MI unchanged and the maximisers come as orbits; :func:`controller_distance` measures a
gap in C to the nearest member of the orbit.

Scans evaluate every C on its own coarse grid (:data:`SCAN_RESOLUTION`); the maximiser is
re-evaluated with the default grids and refinement.  The gradient ascent uses one grid
fixed for the whole call, so that the MI is a smooth function of the entries there.

May import: numpy, scipy.optimize, :mod:`.operator`, :mod:`.solver`, :mod:`.information`,
:mod:`predinfo_theory._units`, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory.exceptions`, :mod:`predinfo_theory._progress`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._units import check_base, from_bits, unit_name
from .._validation import (
    as_finite_array,
    check_choice,
    check_finite,
    check_int,
    check_pair,
    check_positive,
    check_tolerance,
)
from ..exceptions import WorkTooLargeError
from .operator import (
    _SIGNED_PERMUTATIONS,
    TAIL,
    _gain,
    _half_width,
    as_controller,
    check_sigma,
)
from .solver import _solve

__all__ = ["FAMILIES", "loop_controller", "loop_mi_family", "LoopMIMaximum",
           "loop_mi_maximum", "loop_gradient_ascent", "controller_distance",
           "LoopAscentResult"]

FAMILIES = ("symmetric", "antisymmetric", "diagonal")
#: largest |gain| of a family scan or an ascent box (beyond it the kernel is a step)
MAX_GAIN = 100.0
#: most controllers one family scan may solve (each a 2-D stationary density)
MAX_FAMILY_POINTS = 10_000
#: most quasi-Newton iterations of loop_gradient_ascent (each 9 exact 2-D solves)
MAX_ITER = 1000
_LN2 = math.log(2)


def loop_controller(family: str, c: float, d: float = 0.0) -> np.ndarray:
    """The 2x2 matrix of a family: ``[[c, d], [d, c]]``, ``[[c, d], [-d, c]]`` or
    ``diag(c, d)``.

    Examples
    --------
    >>> loop_controller("antisymmetric", 1.0, 0.2).tolist()
    [[1.0, 0.2], [-0.2, 1.0]]
    """
    family = check_choice("family", family, FAMILIES)
    c, d = check_finite("c", c), check_finite("d", d)
    if family == "symmetric":
        return np.array([[c, d], [d, c]], dtype=float)
    if family == "antisymmetric":
        return np.array([[c, d], [-d, c]], dtype=float)
    return np.array([[c, 0.0], [0.0, d]], dtype=float)


def _fixed_grid(sigma: float, g_max: float) -> tuple[float, int]:
    """Box ``[-(1 + TAIL sigma), 1 + TAIL sigma]^2`` and nodes for gains up to g_max."""
    X = 1.0 + TAIL * sigma
    h = min(sigma, 0.5) / (SCAN_RESOLUTION * max(1.0, g_max))
    n = max(21, 2 * int(math.ceil(X / h)) + 1)
    from .operator import MAX_BYTES

    if 24.0 * n ** 3 > MAX_BYTES:
        raise ValueError(f"sigma={sigma!r} with gains up to {g_max:.3g} needs {n} nodes per "
                         f"axis ({24.0 * n ** 3 / 1e9:.2f} GB) > MAX_BYTES")
    return X, n


#: nodes per kernel width of the scans (errors <= 2e-5 bit at sigma = 0.06, measured;
#: the maximiser is then re-evaluated on the default grids with refinement)
SCAN_RESOLUTION = 0.8


def _exact(C: np.ndarray, sigma: float, X: float | None = None,
           n: int | None = None) -> tuple[float, float]:
    """(2-D MI, wheel-1 MI) in bits on the grid (X, n), by default the scan grid of C."""
    if n is None:
        X = _half_width(C, sigma)
        n = max(21, 2 * int(math.ceil(X * SCAN_RESOLUTION * max(1.0, _gain(C))
                                      / min(sigma, 0.5))) + 1)
    from .operator import MAX_BYTES

    if 24.0 * n ** 3 > MAX_BYTES:
        raise ValueError(f"C = {C.tolist()} (gain {_gain(C):.3g}) at sigma={sigma!r} needs "
                         f"{n} nodes per axis ({24.0 * n ** 3 / 1e9:.3g} GB) > MAX_BYTES: "
                         "c, d or sigma outside what the scan grid resolves")
    r = _solve(tuple(float(v) for v in C.ravel()), sigma, X, n)
    mi = (r["H"] - math.log(2 * math.pi * math.e * sigma * sigma)) / _LN2
    return mi, r["I1"] / _LN2


def loop_mi_family(family: str, c: ArrayLike, d: ArrayLike, sigma: float, *,
                   base: float = 2, progress: bool = True) -> dict:
    """Exact 2-D MI and per-wheel MI over a grid of a family of C.

    Parameters
    ----------
    family : {"symmetric", "antisymmetric", "diagonal"}
        See :func:`loop_controller`.
    c, d : array_like, 1-D
        Parameter values (``d`` is the coupling, or the second gain for "diagonal").
    sigma : float, > 0
    base : float
    progress : bool
        Show a progress bar over the controllers once the scan has run for 3 s.

    Returns
    -------
    dict
        ``c`` (nc,), ``d`` (nd,), ``mi`` (nc, nd) I(X_{t+1}; X_t), ``wheel_mi`` (nc, nd)
        I(X_{1,t+1}; X_{1,t}) (equal for both wheels in the symmetric and antisymmetric
        families, by the swap / quarter-turn symmetry).  Each C on its own scan grid
        (:data:`SCAN_RESOLUTION` nodes per kernel width; errors <= 2e-5 bit).

    Examples
    --------
    >>> r = loop_mi_family("symmetric", [0.5], [0.0, 0.3], 0.3)
    >>> r["mi"].shape, bool(r["mi"][0, 1] > r["mi"][0, 0])
    ((1, 2), True)
    """
    family = check_choice("family", family, FAMILIES)
    sigma = check_sigma(sigma)
    check_base(base)
    c = as_finite_array("c", c, ndim=(0, 1)).ravel()
    d = as_finite_array("d", d, ndim=(0, 1)).ravel()
    for name, v in (("c", c), ("d", d)):
        if v.size == 0:
            raise ValueError(f"{name} must not be empty")
        if np.max(np.abs(v)) > MAX_GAIN:
            raise ValueError(f"{name} must lie in [-{MAX_GAIN:g}, {MAX_GAIN:g}] (the grid "
                             f"resolves the kernel for gains up to that), got {v.tolist()}")
    if c.size * d.size > MAX_FAMILY_POINTS:
        raise WorkTooLargeError(f"c and d span {c.size} x {d.size} controllers, more than "
                                f"MAX_FAMILY_POINTS = {MAX_FAMILY_POINTS}")
    mi = np.empty((c.size, d.size))
    wheel = np.empty_like(mi)
    bar = progress_bar(progress, c.size * d.size, "loop_mi_family", unit="C")
    try:
        for i, ci in enumerate(c):
            for j, dj in enumerate(d):
                mi[i, j], wheel[i, j] = _exact(loop_controller(family, ci, dj), sigma)
                bar.update()
    finally:
        bar.close()
    return {"c": c, "d": d, "mi": np.asarray(from_bits(mi, base)),
            "wheel_mi": np.asarray(from_bits(wheel, base))}


@dataclasses.dataclass(frozen=True)
class LoopMIMaximum:
    """Maximum of the exact MI over a family: ``family``, ``c``, ``d``, ``C`` (2, 2),
    ``mi`` (the maximised quantity there), ``mi_total`` and ``wheel_mi`` at the maximiser,
    ``error`` (refinement error of ``mi_total``), ``nodes``, ``unit``, ``quantity``."""

    family: str
    c: float
    d: float
    C: np.ndarray
    mi: float
    mi_total: float
    wheel_mi: float
    error: float
    nodes: int
    unit: str
    quantity: str

    def __repr__(self) -> str:
        return (f"LoopMIMaximum({self.family}: c={self.c:.6g}, d={self.d:.6g}, "
                f"{self.quantity}={self.mi:.6g} {self.unit}, error={self.error:.2g})")


def loop_mi_maximum(sigma: float, *, family: str = "symmetric", quantity: str = "mi",
                    c_range: tuple = (0.8, 1.4), d_range: tuple = (0.0, 0.6),
                    n_scan: tuple = (7, 7), base: float = 2,
                    xatol: float = 1e-4) -> LoopMIMaximum:
    """Maximise the exact MI of the loop over a family of C (Sec. 5's target, in 2-D).

    A scan over ``n_scan`` values of (c, d) in the ranges brackets the largest value; a
    Nelder-Mead search (``xatol``) refines it, both on the scan grids; the values at the
    maximiser come from the default grids (``mi_total`` with its refinement error).
    ``d >= 0`` suffices (``d -> -d`` is a symmetry of the MI; see the module docstring).

    Parameters
    ----------
    sigma : float, > 0
    family : {"symmetric", "antisymmetric", "diagonal"}
    quantity : {"mi", "wheel"}
        Maximise the 2-D ``I(X_{t+1}; X_t)`` or the per-wheel ``I(X_{1,t+1}; X_{1,t})``.
    c_range, d_range : (float, float)
    n_scan : (int, int)
    base : float

    Returns
    -------
    LoopMIMaximum
        Includes the refinement error of the total MI at the maximiser
        (:func:`~.information.loop_mutual_information`).

    Examples
    --------
    >>> m = loop_mi_maximum(0.3, family="diagonal", c_range=(1.2, 1.8), d_range=(1.2, 1.8),
    ...                     n_scan=(3, 3), xatol=1e-3)
    >>> bool(abs(m.c - m.d) < 3e-3)     # the diagonal optimum is c1 = c2 (the 1-D c*)
    True
    """
    from scipy.optimize import minimize

    from .information import loop_mutual_information, loop_wheel_mutual_information

    sigma = check_sigma(sigma)
    family = check_choice("family", family, FAMILIES)
    quantity = check_choice("quantity", quantity, ("mi", "wheel"))
    c_range = check_pair("c_range", c_range, low=-MAX_GAIN, high=MAX_GAIN)
    d_range = check_pair("d_range", d_range, low=-MAX_GAIN, high=MAX_GAIN)
    if isinstance(n_scan, (str, bytes)) or not hasattr(n_scan, "__len__") or len(n_scan) != 2:
        raise ValueError(f"n_scan must be a pair of integers (n_c, n_d), got {n_scan!r}")
    nc, nd = (check_int("n_scan[0]", n_scan[0], minimum=3, maximum=MAX_FAMILY_POINTS),
              check_int("n_scan[1]", n_scan[1], minimum=3, maximum=MAX_FAMILY_POINTS))
    if nc * nd > MAX_FAMILY_POINTS:
        raise WorkTooLargeError(f"n_scan = {n_scan!r} asks for {nc * nd} controllers, more "
                                f"than MAX_FAMILY_POINTS = {MAX_FAMILY_POINTS}")
    check_base(base)
    xatol = check_tolerance("xatol", xatol)
    if xatol < 1e-8:   # below, Nelder-Mead chases the scan grid's rounding
        raise ValueError(f"xatol must be >= 1e-8, got {xatol!r}")
    # maxiter 400: scipy's Nelder-Mead default for two variables, stated so a tiny
    # xatol cannot run on
    cs = np.linspace(*c_range, nc)
    ds = np.linspace(*d_range, nd)
    scan = loop_mi_family(family, cs, ds, sigma, progress=False)
    vals = scan["mi" if quantity == "mi" else "wheel_mi"]
    i, j = np.unravel_index(int(np.argmax(vals)), vals.shape)
    k = 0 if quantity == "mi" else 1

    def neg(v):
        a = float(np.clip(v[0], *c_range))
        b = float(np.clip(v[1], *d_range))
        return -_exact(loop_controller(family, a, b), sigma)[k]

    res = minimize(neg, x0=[cs[i], ds[j]], method="Nelder-Mead",
                   options={"xatol": xatol, "fatol": 1e-7, "maxiter": 400,
                            "initial_simplex": [[cs[i], ds[j]],
                                                [cs[i] + 0.5 * (cs[1] - cs[0]), ds[j]],
                                                [cs[i], ds[j] + 0.5 * (ds[1] - ds[0])]]})
    c_best = float(np.clip(res.x[0], *c_range))
    d_best = float(np.clip(res.x[1], *d_range))
    C = loop_controller(family, c_best, d_best)
    ref = loop_mutual_information(C, sigma)
    wheel = loop_wheel_mutual_information(C, sigma, 1, refine=False).value
    value = ref.value if quantity == "mi" else wheel
    return LoopMIMaximum(family, c_best, d_best, C, float(from_bits(value, base)),
                         float(from_bits(ref.value, base)), float(from_bits(wheel, base)),
                         float(from_bits(ref.error, base)), ref.nodes, unit_name(base), quantity)


def controller_distance(C: ArrayLike, C_star: ArrayLike) -> float:
    """Frobenius distance from C to the nearest of ``+-T C_star T^T`` (T signed
    permutations): the gap in C modulo the symmetries of the MI.

    Examples
    --------
    >>> controller_distance([[1.0, 0.2], [0.2, 1.0]], [[1.0, -0.2], [-0.2, 1.0]])
    0.0
    """
    C, S = as_controller(C), as_controller(C_star, "C_star")
    return float(min(np.linalg.norm(C - s * T @ S @ T.T)
                     for T in _SIGNED_PERMUTATIONS for s in (1.0, -1.0)))


@dataclasses.dataclass(frozen=True)
class LoopAscentResult:
    """Result of :func:`loop_gradient_ascent`: ``C_final`` (2, 2), ``mi_final`` (units of
    ``base``), ``gradient`` (2, 2) dI/dC there, ``path`` (n_iter + 1, 2, 2), ``mi_path``,
    ``converged``, ``nodes`` (the fixed grid), ``settings``, ``unit`` (``"bit"`` for
    ``base=2``)."""

    C_final: np.ndarray
    mi_final: float
    gradient: np.ndarray
    path: np.ndarray
    mi_path: np.ndarray
    converged: bool
    nodes: int
    settings: dict
    unit: str = "bit"

    def __repr__(self) -> str:
        return (f"LoopAscentResult(C_final={np.round(self.C_final, 6).tolist()}, "
                f"mi_final={self.mi_final:.6g}, {len(self.path) - 1} iterations, "
                f"converged={self.converged})")


def loop_gradient_ascent(C0: ArrayLike, sigma: float, *, bound: float = 1.5,
                         h: float | None = None, gtol: float = 1e-5, max_iter: int = 40,
                         base: float = 2) -> LoopAscentResult:
    """Exact gradient ascent of eq. (29) on the 2-D MI over the four entries of C.

    ``dI/dC`` by central differences (step ``h``, default ``min(1e-3, 0.02 sigma)``) of
    the exact 2-D MI on one grid fixed for the call (:data:`SCAN_RESOLUTION`, resolving
    every C with ``|C_ij| <= bound``); quasi-Newton steps (L-BFGS-B on -I with the box
    ``|C_ij| <= bound``, ``scipy.optimize.minimize``), stopping when the projected
    gradient is below ``gtol`` bit per unit of C.

    Parameters
    ----------
    C0 : array_like (2, 2)
        Start, inside the box.
    sigma : float, > 0
    bound : float
        Box ``|C_ij| <= bound`` (the grid resolves row sums up to ``2 bound``).
    h, gtol, max_iter
    base : float

    Returns
    -------
    LoopAscentResult
        ``converged`` is False if the iteration limit was hit; ``settings["at_bound"]``
        says whether the end point lies on the box.

    Examples
    --------
    >>> r = loop_gradient_ascent(np.diag([1.4, 1.4]), 0.3, max_iter=2)
    >>> bool(r.mi_final > r.mi_path[0])
    True
    """
    from scipy.optimize import minimize

    C0 = as_controller(C0, "C0")
    sigma = check_sigma(sigma)
    bound = check_positive("bound", bound, maximum=MAX_GAIN)
    gtol = check_tolerance("gtol", gtol)
    check_base(base)
    if np.max(np.abs(C0)) > bound:
        raise ValueError(f"C0 must lie in the box |C_ij| <= bound={bound!r}, got {C0.tolist()}")
    h = min(1e-3, 0.02 * sigma) if h is None else check_positive("h", h, minimum=1e-8,
                                                                   maximum=bound)
    max_iter = check_int("max_iter", max_iter, minimum=1, maximum=MAX_ITER)
    try:
        X, n = _fixed_grid(sigma, 2.0 * bound)
    except ValueError as exc:   # the grid for row sums up to 2 bound: name the argument
        raise type(exc)(f"bound={bound!r} is too large at this sigma: {exc}") from None

    def f(v):
        return -_exact(np.asarray(v, dtype=float).reshape(2, 2), sigma, X, n)[0]

    def grad(v):
        g = np.empty(4)
        for k in range(4):
            e = np.zeros(4)
            e[k] = h
            lo, hi = np.clip(v - e, -bound, bound), np.clip(v + e, -bound, bound)
            g[k] = (f(hi) - f(lo)) / (hi[k] - lo[k])
        return g

    path = [C0.ravel().copy()]
    res = minimize(f, C0.ravel(), jac=grad, method="L-BFGS-B", bounds=[(-bound, bound)] * 4,
                   callback=lambda v: path.append(np.array(v, dtype=float)),
                   options={"gtol": gtol, "maxiter": max_iter})
    path = np.array(path)
    mis = np.array([-f(v) for v in path])
    g_final = -grad(path[-1]).reshape(2, 2)
    at_bound = bool(np.any(np.abs(path[-1]) >= bound - 1e-12))
    settings = dict(C0=C0.copy(), sigma=sigma, bound=bound, h=h, gtol=gtol,
                    max_iter=max_iter, at_bound=at_bound, message=str(res.message))
    return LoopAscentResult(path[-1].reshape(2, 2), float(from_bits(mis[-1], base)),
                            np.asarray(from_bits(g_final, base)), path.reshape(-1, 2, 2),
                            np.asarray(from_bits(mis, base)), bool(res.success), n, settings,
                            unit_name(base))
