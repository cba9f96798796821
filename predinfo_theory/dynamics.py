"""Fixed points, linear gain and stability of the noiseless loop x -> tanh(cx), eqs (7)-(10), (24).

The single-channel map (eq. 9) ``x_{t+1} = tanh(c x_t)`` has the fixed point 0 for every
``c`` and, for ``c > 1``, the pair ``+-u`` with ``u = tanh(c u)``.  The fixed points are
found by bracketing root finding (:func:`scipy.optimize.brentq`) on the equivalent,
well-conditioned equation

    q(x) = artanh(x) / x - 1 = c - 1,   0 < x < 1,

where ``q`` is strictly increasing from 0 to infinity and is evaluated by its series
``sum_{n>=1} x^{2n} / (2n + 1)`` for small ``x``; so ``u`` has full relative precision
even for ``c = 1 + 1e-9`` (where ``u ~ 5e-5``), and for large ``c`` it rounds to 1.0 as
soon as ``1 - u < 2^-53`` (``c >~ 19``).

Conventions for ``c <= 1``
--------------------------
For ``c <= 1`` the only real fixed point is 0 (``|tanh(cx)| < |cx| <= |x|`` for
``0 < c <= 1``; for ``c <= 0`` ``tanh(cx)`` has the sign opposite to ``x``).  Its linear
gain is ``L = c``: it is linearly stable for ``|c| < 1``, marginal for ``c = +-1`` (still
attracting through the cubic term: ``tanh(tanh(x)) < x`` for ``x > 0``), and *unstable*
for ``c < -1``, where the attractor is the 2-cycle ``+-u(|c|)`` rather than a fixed
point.  :func:`stable_fixed_point` and :func:`linear_gain` therefore raise ``ValueError``
for ``c < -1``: there is no stable fixed point to report.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from ._validation import as_finite_array, check_finite, check_tolerance

__all__ = [
    "fixed_points",
    "stable_fixed_point",
    "linear_gain",
    "jacobian",
    "is_stable",
    "eq10_fixed_point",
    "eq10_error",
    "Eq10Error",
]

_SERIES_MAX_X = 0.1  # below: series for q(x); x^2 <= 1e-2, 20 terms reach 1e-40
_ONE_MINUS = math.nextafter(1.0, 0.0)


def _q(x: float) -> float:
    """artanh(x)/x - 1 for 0 < x < 1 with full relative precision."""
    if x < _SERIES_MAX_X:
        x2 = x * x
        total, term = 0.0, 1.0
        for n in range(1, 21):
            term *= x2
            total += term / (2 * n + 1)
        return total
    return math.atanh(x) / x - 1.0


def _positive_root(c: float) -> float:
    """The positive solution u of u = tanh(c u) for c > 1."""
    target = c - 1.0  # exact in floating point near c = 1 (Sterbenz)
    if _q(_ONE_MINUS) <= target:
        return 1.0  # 1 - u < 2^-53: u rounds to 1
    lo = 0.5 * min(math.sqrt(target), 0.5)  # q(lo) ~ lo^2/3 < target
    hi = _ONE_MINUS
    from scipy.optimize import brentq

    return brentq(lambda t: _q(t) - target, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps,
                  maxiter=500)


def fixed_points(c: float) -> np.ndarray:
    """All real solutions of the fixed-point equation x = tanh(cx), eq. (9).

    Parameters
    ----------
    c : float
        Controller gain (eq. 3), any finite real.

    Returns
    -------
    ndarray, shape (1,) or (3,)
        Sorted fixed points: ``[0.]`` for ``c <= 1``, ``[-u, 0., u]`` for ``c > 1``
        (residual ``|tanh(c x) - x| <= 1e-12``; ``u`` rounds to 1.0 for ``c >~ 19``).

    Raises
    ------
    ValueError
        If ``c`` is not a finite real scalar.

    Notes
    -----
    ``u`` is found by ``brentq`` on ``artanh(x)/x - 1 = c - 1`` (see the module notes).

    References
    ----------
    Ay et al. (2008), eq. (9), Sec. 2.3.

    Examples
    --------
    >>> fixed_points(0.5)
    array([0.])
    >>> fp = fixed_points(2.0)
    >>> bool(abs(np.tanh(2.0 * fp[2]) - fp[2]) < 1e-15), round(float(fp[2]), 6)
    (True, 0.957504)
    """
    cc = check_finite("c", c)
    if cc <= 1.0:
        return np.zeros(1)
    u = _positive_root(cc)
    return np.array([-u, 0.0, u])


def _stable_scalar(c: float) -> float:
    return 0.0 if c <= 1.0 else _positive_root(c)


def _gain_with_fixed_point(c) -> np.ndarray:
    """``c`` as a finite float array with ``c >= -1`` (a stable fixed point exists)."""
    cc = as_finite_array("c", c)
    if np.any(cc < -1):
        bad = cc[cc < -1].ravel()[0]
        raise ValueError(
            f"c must be >= -1 (for c < -1 the fixed point 0 of x -> tanh(cx) is unstable and "
            f"the attractor is a 2-cycle), got {bad!r}")
    return cc


def _out(arr):
    return arr.item() if np.ndim(arr) == 0 else arr


def stable_fixed_point(c: ArrayLike) -> float | np.ndarray:
    """The non-negative stable fixed point of x -> tanh(cx), eq. (9).

    Parameters
    ----------
    c : float or array_like
        Gain, finite, ``c >= -1``.

    Returns
    -------
    float or ndarray (shape of ``c``)
        0 for ``-1 <= c <= 1``, ``u > 0`` with ``u = tanh(cu)`` for ``c > 1``.  At
        ``c = +-1`` the fixed point 0 is marginal (``|L| = 1``) and attracting only
        through the cubic term; by symmetry ``-u`` is the other stable point for ``c > 1``.

    Raises
    ------
    ValueError
        If ``c`` is not finite, or ``c < -1`` (no stable fixed point exists there).

    References
    ----------
    Ay et al. (2008), eq. (9), Sec. 2.3.

    Examples
    --------
    >>> stable_fixed_point([0.5, 2.0]).round(6)
    array([0.      , 0.957504])
    """
    cc = _gain_with_fixed_point(c)
    flat = np.array([_stable_scalar(float(v)) for v in cc.ravel()])
    return _out(flat.reshape(cc.shape))


def _sech2(z):
    """1 - tanh(z)^2 = 4 e^{-2|z|} / (1 + e^{-2|z|})^2, without overflow."""
    with np.errstate(over="ignore"):  # |z| near 1e308: -2|z| = -inf, exp(-inf) = 0 exactly
        e = np.exp(-2.0 * np.abs(z))
    return 4.0 * e / (1.0 + e) ** 2


def linear_gain(c: ArrayLike) -> float | np.ndarray:
    """Linear gain L = c g'(c x*) = c (1 - tanh(c x*)^2) at the stable fixed point, eq. (24).

    Parameters
    ----------
    c : float or array_like
        Gain, finite, ``c >= -1``; x* is :func:`stable_fixed_point` of ``c``.

    Returns
    -------
    float or ndarray (shape of ``c``)
        ``L = c`` for ``c <= 1``; ``L = c sech^2(c u)`` in ``(0, 1)`` for ``c > 1``,
        computed without cancellation so that ``L ~ 4 c e^{-2c}`` is accurate for large
        ``c``.

    Raises
    ------
    ValueError
        If ``c`` is not finite or ``c < -1``.

    References
    ----------
    Ay et al. (2008), eqs. (23)-(25) and App. A.3.

    Examples
    --------
    >>> linear_gain(0.5)
    0.5
    >>> L = linear_gain(2.0)
    >>> bool(abs(L - 2.0 * (1 - np.tanh(2.0 * stable_fixed_point(2.0)) ** 2)) < 1e-15)
    True
    """
    cc = _gain_with_fixed_point(c)
    x = np.asarray(stable_fixed_point(cc), dtype=float)
    return _out(cc * _sech2(cc * x))


def jacobian(C: ArrayLike, x: ArrayLike) -> np.ndarray:
    """Jacobian of the loop map psi(x) = G(Cx) = tanh(Cx), eqs. (7)-(8).

    Parameters
    ----------
    C : array_like, shape (n, n)
        Controller matrix (eq. 2; eq. 3 is ``C = diag(c, c)``), finite.
    x : array_like, shape (..., n)
        Points (time-first or batched), finite.

    Returns
    -------
    ndarray, shape (..., n, n)
        ``J_ij = (1 - tanh((Cx)_i)^2) C_ij``.

    Raises
    ------
    ValueError
        If ``C`` is not square, ``x``'s last axis does not match, or values are not finite.

    References
    ----------
    Ay et al. (2008), eqs. (2), (7)-(8).

    Examples
    --------
    >>> jacobian(np.diag([2.0, 2.0]), [0.0, 0.0])
    array([[2., 0.],
           [0., 2.]])
    """
    CC = as_finite_array("C", C)
    if CC.ndim != 2 or CC.shape[0] != CC.shape[1]:
        raise ValueError(f"C must be a square matrix, got shape {CC.shape}")
    xx = as_finite_array("x", x)
    if xx.ndim == 0 or xx.shape[-1] != CC.shape[0]:
        raise ValueError(f"x must have shape (..., {CC.shape[0]}), got shape {xx.shape}")
    zz = xx @ CC.T
    return _sech2(zz)[..., :, None] * CC


def is_stable(c: ArrayLike, x: ArrayLike, *, atol: float = 1e-9) -> bool | np.ndarray:
    """Whether the fixed point x of x -> tanh(cx) is linearly stable, ``|c g'(cx)| < 1``.

    Parameters
    ----------
    c : float or array_like
        Gain, finite.
    x : float or array_like
        Fixed point(s) of eq. (9), broadcastable with ``c``.
    atol : float, default 1e-9
        Tolerance on the residual ``|tanh(cx) - x|`` for ``x`` to count as a fixed point.

    Returns
    -------
    bool or ndarray of bool
        Strict linear stability; the marginal cases ``c = +-1, x = 0`` give False.

    Raises
    ------
    ValueError
        If inputs are not finite or some ``x`` is not a fixed point for its ``c``.

    References
    ----------
    Ay et al. (2008), eq. (9) and Sec. 2.3 ("standard FP analysis").

    Examples
    --------
    >>> is_stable([0.5, 2.0], 0.0).tolist()
    [True, False]
    >>> bool(is_stable(2.0, fixed_points(2.0)[2]))
    True
    """
    atol = check_tolerance("atol", atol)
    cc, xx = np.broadcast_arrays(as_finite_array("c", c), as_finite_array("x", x))
    with np.errstate(over="ignore"):  # tanh(+-inf) = +-1 exactly
        res = np.abs(np.tanh(cc * xx) - xx)
    if np.any(res > atol):
        i = np.flatnonzero(res.ravel() > atol)[0]
        raise ValueError(f"x must be a fixed point of x = tanh(cx), got x={xx.ravel()[i]!r} "
                         f"for c={cc.ravel()[i]!r} (residual {res.ravel()[i]:.3g})")
    return _out(np.abs(cc * _sech2(cc * xx)) < 1.0)


def eq10_fixed_point(c: ArrayLike) -> float | np.ndarray:
    """The small-u approximation x* = sqrt(3 (c - 1) / c^3) of eq. (10) (positive branch).

    Parameters
    ----------
    c : float or array_like
        Gain, finite, ``c >= 1``.

    Returns
    -------
    float or ndarray
        The eq. (10) value, lambdified from :func:`predinfo_theory.derivations.loop.eq10_expr`.

    Raises
    ------
    ValueError
        If ``c`` is not finite or ``c < 1``.

    References
    ----------
    Ay et al. (2008), eq. (10).

    Examples
    --------
    >>> bool(abs(eq10_fixed_point(1.01) - np.sqrt(0.03 / 1.01 ** 3)) < 1e-15)
    True
    """
    from .closed_form import numeric

    cc = as_finite_array("c", c)
    if np.any(cc < 1):
        raise ValueError(f"c must be >= 1 (eq. 10 holds above the bifurcation), "
                         f"got {cc[cc < 1].ravel()[0]!r}")
    if np.any(cc > 1e100):  # c**1.5 overflows near 1e205; eq. (10) is a near-c=1 expansion
        raise ValueError(f"c must be <= 1e100 for eq. (10), got {cc[cc > 1e100].ravel()[0]!r}")
    return _out(np.asarray(numeric("eq10")(cc), dtype=float))


class Eq10Error(NamedTuple):
    """Eq. (10) against the exact fixed point: arrays of the shape of ``c``."""

    approx: np.ndarray
    exact: np.ndarray
    abs_error: np.ndarray
    rel_error: np.ndarray


def eq10_error(c: ArrayLike) -> Eq10Error:
    """Error of the small-u fixed point (eq. 10) against the exact root of eq. (9).

    Parameters
    ----------
    c : float or array_like
        Gain, finite, ``c > 1``.

    Returns
    -------
    Eq10Error
        ``approx``, ``exact``, ``abs_error = |approx - exact|`` and
        ``rel_error = abs_error / exact``.  To leading order ``rel_error ~ 3 (c - 1) / 5``
        (see :mod:`predinfo_theory.derivations.loop`, ``eq10.error``).

    Raises
    ------
    ValueError
        If ``c`` is not finite or ``c <= 1``.

    Examples
    --------
    >>> e = eq10_error(1.01)
    >>> bool(abs(e.rel_error - 0.006) < 3e-4)
    True
    """
    cc = as_finite_array("c", c)
    if np.any(cc <= 1):
        raise ValueError(f"c must be > 1, got {cc[cc <= 1].ravel()[0]!r}")
    approx = np.asarray(eq10_fixed_point(cc), dtype=float)
    exact = np.asarray(stable_fixed_point(cc), dtype=float)
    err = np.abs(approx - exact)
    return Eq10Error(_out(approx), _out(exact), _out(err), _out(err / exact))

