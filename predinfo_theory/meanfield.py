"""Self-consistent mean-field gain of the noisy tanh map (eqs. 27-28, Sec. 3.3).

Writing ``tanh(c x) = gamma(c x) c x`` with ``gamma(z) = tanh(z)/z`` and replacing gamma by
its average gives the linear dynamics ``x_{t+1} = c_eff x_t + xi`` (eq. 27) with

    c_eff = c <gamma(c x)>,   x ~ N(0, sigma^2 / (1 - c_eff^2))          (eq. 13 at c_eff)

and the mean-field MI ``I ~ -1/2 log2(1 - c_eff^2)`` (eq. 28).

Existence and uniqueness
------------------------
For ``c > 0`` let ``f(k) = c G(c^2 sigma^2 / (1 - k^2)) - k`` on ``0 <= k < 1``, with
``G(v) = E gamma(sqrt(v) Z)``, ``Z ~ N(0, 1)``.  gamma is even and strictly decreasing in
``|z|`` with ``0 < gamma <= 1``, so G is strictly decreasing in v, from ``G(0) = 1`` to
``G(inf) = 0``; the variance ``c^2 sigma^2/(1 - k^2)`` increases with k, so f is strictly
decreasing, ``f(0) = c G(c^2 sigma^2) > 0`` and ``f(k) -> -1`` as ``k -> 1``.  Hence for every
``c > 0`` and ``sigma > 0`` there is exactly one solution ``0 < c_eff < 1``, and
``c_eff = c G(.) < c``.  For ``c < 0`` the solution is ``-c_eff(|c|)``; for ``c = 0`` it is 0.
The solution is therefore also the physically relevant one (:func:`effective_gain`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ._units import from_bits
from ._validation import as_finite_array, check_finite, check_positive

__all__ = ["gamma_mean", "effective_gain", "mi_meanfield", "meanfield_solutions"]

_GX, _GW = np.polynomial.legendre.leggauss(16)


def _gamma(z: np.ndarray) -> np.ndarray:
    out = np.ones_like(z)
    nz = z != 0
    out[nz] = np.tanh(z[nz]) / z[nz]
    return out


def gamma_mean(v: float) -> float:
    """``G(v) = E[tanh(sqrt(v) Z) / (sqrt(v) Z)]`` for ``Z ~ N(0, 1)`` (``G(0) = 1``).

    Computed as ``2 int_0^inf gamma(z) phi(z / s) / s dz`` (``s = sqrt(v)``) by 16-point
    Gauss-Legendre panels: width ``min(1, s)/2`` up to 4 (gamma's scale), ``s/2`` up to
    ``9 s`` (the normal's) and geometric (ratio 1.25) where gamma ~ 1/z; relative accuracy
    ~1e-15 for all v (checked against ``scipy.integrate.quad`` in the tests).

    Examples
    --------
    >>> gamma_mean(0.0)
    1.0
    >>> round(gamma_mean(1e-6), 9)   # 1 - v/3 + ...: E[1 - z^2/3] for small v
    0.999999667
    """
    v = check_positive("v", v, allow_zero=True)
    if v == 0.0:
        return 1.0
    s = math.sqrt(v)
    top = 9.0 * s
    step = min(1.0, s) / 2.0
    near = np.arange(0.0, min(top, 4.0) + step, step)  # gamma's own scale
    normal = 0.5 * s * np.arange(19)  # the normal's scale
    geo = 2.0 * 1.25 ** np.arange(0, 200)  # gamma ~ 1/z
    brk = np.unique(np.concatenate([near, normal, geo[geo < top], [top]]))
    brk = brk[brk <= top]
    lo, hi = brk[:-1], brk[1:]
    half = 0.5 * (hi - lo)
    z = ((_GX[None, :] + 1.0) * half[:, None] + lo[:, None]).ravel()
    w = (_GW[None, :] * half[:, None]).ravel()
    dens = np.exp(-0.5 * (z / s) ** 2) / (s * math.sqrt(2 * math.pi))
    return float(2.0 * np.sum(w * _gamma(z) * dens))


#: largest |c| sigma for which the variance c^2 sigma^2 / (1 - k^2) of eq. (27) stays finite
_MAX_C_SIGMA = 1e100
_K_TOP = 1.0 - 1e-15


def _check_resolvable(c: float, sigma: float) -> None:
    """ValueError (naming c and sigma) where eq. (27) cannot be solved in floating point."""
    if abs(c) * sigma > _MAX_C_SIGMA:
        raise ValueError(f"|c| * sigma must be <= {_MAX_C_SIGMA:g} for the mean-field "
                         f"variance c^2 sigma^2 / (1 - c_eff^2) to be finite, got c = {c!r}, "
                         f"sigma = {sigma!r}")
    if c != 0.0 and _residual(_K_TOP, abs(c), sigma) > 0:
        raise ValueError(f"sigma = {sigma!r} is too small to resolve c_eff at c = {c!r}: the "
                         f"root of eq. (27) lies within 1e-15 of 1 (below about sigma = 1e-7 "
                         f"for |c| > 1); use a larger sigma or the noiseless limit "
                         f"c_eff = min(|c|, 1)")


def _residual(k: float, c: float, sigma: float) -> float:
    return c * gamma_mean(c * c * sigma * sigma / (1.0 - k * k)) - k


def meanfield_solutions(c: float, sigma: float) -> np.ndarray:
    """All solutions ``c_eff`` of the self-consistency equation (eq. 27 with eq. 13).

    Scans ``f(k) = c G(c^2 sigma^2/(1 - k^2)) - k`` on 200 points of ``[0, 1)`` (``(-1, 0]``
    for ``c < 0``) and refines every sign change with Brent's method.  By the argument in
    the module docstring there is exactly one solution; the scan is an independent check.

    Returns
    -------
    ndarray, shape (n_solutions,)

    Examples
    --------
    >>> meanfield_solutions(0.5, 0.01).round(4)
    array([0.5])
    """
    from scipy.optimize import brentq

    c = check_finite("c", c)
    sigma = check_positive("sigma", sigma)
    _check_resolvable(c, sigma)
    if c == 0.0:
        return np.array([0.0])
    a = abs(c)
    ks = np.concatenate([np.linspace(0.0, 0.99, 199), [1.0 - 1e-12]])
    fs = np.array([_residual(k, a, sigma) for k in ks])
    roots = [float(k) for k, f in zip(ks, fs, strict=True) if f == 0.0]
    for i in np.nonzero(np.sign(fs[:-1]) * np.sign(fs[1:]) < 0)[0]:
        roots.append(brentq(_residual, ks[i], ks[i + 1], args=(a, sigma),
                            xtol=1e-15, rtol=4 * np.finfo(float).eps))
    return math.copysign(1.0, c) * np.array(sorted(roots))


def _effective_scalar(c: float, sigma: float) -> float:
    from scipy.optimize import brentq

    if c == 0.0:
        return 0.0
    a = abs(c)
    k = brentq(_residual, 0.0, 1.0 - 1e-15, args=(a, sigma), xtol=1e-15,
               rtol=4 * np.finfo(float).eps)
    return math.copysign(k, c)


def effective_gain(c: ArrayLike, sigma: ArrayLike) -> float | np.ndarray:
    """The self-consistent mean-field gain ``c_eff(c, sigma)`` (eq. 27), the unique root.

    Parameters
    ----------
    c : float or array_like
        Gain(s); ``c_eff`` is odd in c.
    sigma : float, > 0

    Returns
    -------
    float or ndarray
        ``|c_eff| < min(|c|, 1)``; same shape as ``c``.

    Raises
    ------
    ValueError
        Non-finite or boolean ``c``, ``sigma <= 0``, ``|c| sigma > 1e100`` (the variance
        of eq. 27 overflows), or a ``sigma`` so small (about 1e-7 for ``|c| > 1``) that
        ``c_eff`` lies within 1e-15 of 1 and cannot be resolved.

    Examples
    --------
    >>> round(effective_gain(0.5, 1e-3), 6)   # small noise: c_eff -> c
    0.5
    >>> 0.9 < effective_gain(1.2, 0.06) < 1.0
    True
    """
    cc = as_finite_array("c", c)
    sigma = check_positive("sigma", sigma)
    for x in cc.ravel():
        _check_resolvable(float(x), sigma)
    out = np.array([_effective_scalar(float(x), sigma) for x in cc.ravel()]).reshape(cc.shape)
    return float(out) if out.ndim == 0 else out


def mi_meanfield(c: ArrayLike, sigma: ArrayLike, *, base: float = 2) -> float | np.ndarray:
    """Mean-field MI ``-1/2 log2(1 - c_eff^2)`` (eq. 28), in units of ``base``.

    Examples
    --------
    >>> round(mi_meanfield(0.5, 1e-4), 6)   # -> eq. 17: -0.5 log2(0.75)
    0.207519
    """
    ce = np.asarray(effective_gain(c, sigma))
    val = -0.5 * np.log2(1.0 - ce * ce)
    val = from_bits(val, base)
    return float(val) if np.ndim(val) == 0 else val
