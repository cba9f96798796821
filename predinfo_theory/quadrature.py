"""Numeric integrals of the Gaussian models, independent of the sympy derivations.

These are the numeric routes that cross-check the derivations of eqs (13)-(22), (32),
App. A.1 and A.3: plain quadrature (scipy ``dblquad``/``quad``, or trapezoid grids, which
are exponentially accurate for these smooth, rapidly decaying integrands) and
log-determinants of block covariances.  No sympy, no lambdified expressions: every
integrand is written out in numpy from the model's definition.

Entropies and informations are in bits unless a docstring says nats.

May import: numpy, scipy, :mod:`predinfo_theory._validation`.
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import check_int, check_range

__all__ = ["linear_channel_expectation", "gaussian_entropy_quad", "block_mi",
           "mixture_gap", "mixture_gap_bound", "mixture_gap_direct", "joint_gap_direct",
           "mode_entropy_lines", "linear_channel_log_densities", "LN2"]

LN2 = math.log(2.0)


def _phi(y):
    return np.exp(-0.5 * y * y) / math.sqrt(2 * math.pi)


def _channel(c, sigma):
    c = check_range("c", c, -1.0, 1.0, closed=(False, False))
    sigma = check_range("sigma", sigma, 0.0, math.inf, closed=(False, False))
    return c, sigma, sigma**2 / (1 - c**2)


def linear_channel_expectation(f, c: float, sigma: float, *, width: float = 14.0) -> float:
    """``int int p(x1, x) f(x1, x) dx1 dx`` under the stationary joint of x1 = c x + sigma xi.

    ``p(x1, x) = N(x1; c x, sigma^2) N(x; 0, sigma^2/(1 - c^2))`` (eqs 13-15), integrated
    by scipy ``dblquad`` over ``width`` standard deviations of each factor; ``f`` takes
    ``(x1, x)`` floats.  The joint density itself is ``f = 1``.

    Raises
    ------
    ValueError
        ``|c| >= 1`` (no stationary state) or ``sigma <= 0``.
    """
    from scipy.integrate import dblquad

    c, sigma, v = _channel(c, sigma)
    R = width * math.sqrt(v)

    def joint(xn, xo):
        return (math.exp(-(xn - c * xo) ** 2 / (2 * sigma**2) - xo * xo / (2 * v))
                / (2 * math.pi * sigma * math.sqrt(v)))

    val, _ = dblquad(lambda xn, xo: joint(xn, xo) * f(xn, xo), -R, R,
                     lambda xo: c * xo - width * sigma, lambda xo: c * xo + width * sigma,
                     epsabs=1e-11, epsrel=1e-11)
    return float(val)


def linear_channel_log_densities(c: float, sigma: float):
    """``(log p13(x), log p14(x1 | x))`` of the linear channel as numpy functions (nats)."""
    c, sigma, v = _channel(c, sigma)

    def log13(q):
        return -q * q / (2 * v) - 0.5 * math.log(2 * math.pi * v)

    def log14(xn, xo):
        return -(xn - c * xo) ** 2 / (2 * sigma**2) - 0.5 * math.log(2 * math.pi * sigma**2)

    return log13, log14


def gaussian_entropy_quad(mean: float, variance: float) -> float:
    """``-int p log2 p`` of N(mean, variance) by scipy ``quad`` (eq. 32), bits."""
    from scipy.integrate import quad

    variance = check_range("variance", variance, 0.0, math.inf, closed=(False, False))

    def f(q):
        lp = -(q - mean) ** 2 / (2 * variance) - 0.5 * math.log(2 * math.pi * variance)
        return -math.exp(lp) * lp / LN2

    R = 14 * math.sqrt(variance)
    return float(quad(f, mean - R, mean + R, epsabs=1e-12, epsrel=1e-12, limit=200)[0])


def block_mi(c: float, k: int, l: int) -> float:
    """I(past k; future l) of the stationary AR(1) x' = c x + xi (App. A.1), bits.

    ``1/2 log2(det S_k det S_l / det S_{k+l})`` with ``S_ij = c^|i-j| / (1 - c^2)``
    (numpy ``slogdet``).

    Raises
    ------
    ValueError
        ``|c| >= 1``, ``k`` or ``l`` < 1, or a covariance not positive definite.
    """
    c = check_range("c", c, -1.0, 1.0, closed=(False, False))
    k, l = check_int("k", k, minimum=1), check_int("l", l, minimum=1)

    def logdet(n):
        i = np.arange(n)
        sign, val = np.linalg.slogdet(c ** np.abs(i[:, None] - i[None, :]) / (1 - c * c))
        if sign <= 0:
            raise ValueError(f"covariance not positive definite for c={c}, n={n}")
        return val

    return 0.5 * (logdet(k) + logdet(l) - logdet(k + l)) / LN2


def mixture_gap(a: float) -> float:
    """``Delta(a) = E_{Y~N(a,1)} ln(1 + e^{-2aY})`` (nats), trapezoid on a 20-sd grid (A.3).

    The entropy of ``(N(u, v) + N(-u, v))/2`` is ``1 + H(N(0, v)) - Delta(a)/ln 2`` bits
    with ``a = u/sqrt(v)``.
    """
    y = np.linspace(a - 20.0, a + 20.0, 8001)
    return float(np.trapezoid(_phi(y - a) * np.logaddexp(0.0, -2.0 * a * y), y))


def mixture_gap_bound(a: float) -> float:
    """The closed-form bound ``B(a) >= Delta(a)`` (from ln(1 + t) <= t), nats."""
    from scipy.special import erfc

    e = erfc(a / math.sqrt(2))
    return float(-a * a * e + math.sqrt(2 / math.pi) * a * math.exp(-a * a / 2)
                 + (LN2 + 1) * e / 2)


def mixture_gap_direct(a: float) -> float:
    """``ln 2 + H(N(0,1)) - H((N(a,1) + N(-a,1))/2)`` (nats) by quadrature of ``-p ln p``."""
    y = np.linspace(-a - 20.0, a + 20.0, 16001)
    logp = np.logaddexp(-0.5 * (y - a) ** 2, -0.5 * (y + a) ** 2) - math.log(
        2 * math.sqrt(2 * math.pi))
    h = -np.trapezoid(np.exp(logp) * logp, y)
    return LN2 + 0.5 * math.log(2 * math.pi * math.e) - float(h)


def joint_gap_direct(u: float, gain: float, n: int = 801) -> float:
    """``ln 2 + H(q+) - H((q+ + q-)/2)`` (nats) of the persisting-mode joint, sigma = 1.

    ``q+-(x, s) = N(s; +-u, v) N(x; +-u + gain (s -+ u), 1)``, ``v = 1/(1 - gain^2)``,
    integrated on an ``n x n`` trapezoid grid.
    """
    gain = check_range("gain", gain, -1.0, 1.0, closed=(False, False))
    v = 1.0 / (1.0 - gain * gain)
    half = u + 12.0 * math.sqrt(v)
    g = np.linspace(-half, half, n)
    xx, ss = np.meshgrid(g, g, indexing="ij")

    def logq(m):
        return (-0.5 * (ss - m) ** 2 / v - 0.5 * (xx - m - gain * (ss - m)) ** 2
                - math.log(2 * math.pi * math.sqrt(v)))

    logmix = np.logaddexp(logq(u), logq(-u)) - LN2
    h = -np.trapezoid(np.trapezoid(np.exp(logmix) * logmix, g, axis=1), g)
    hq = math.log(2 * math.pi * math.e) + 0.5 * math.log(v)
    return LN2 + hq - float(h)


def mode_entropy_lines(gain: float = 0.5, sigma: float = 0.06):
    """Quadrature of the sides of App. A.3's lines 1-3 for one mode, bits.

    Returns ``(v, J, lhs)``: the mode variance ``sigma^2/(1 - gain^2)``,
    ``J = int p+ log2 p+`` and ``lhs = -2 int (p+/2) log2(p+/2)`` (trapezoid, 20 sd).
    """
    gain = check_range("gain", gain, -1.0, 1.0, closed=(False, False))
    v = sigma**2 / (1 - gain**2)
    x = np.linspace(-20 * math.sqrt(v), 20 * math.sqrt(v), 8001)
    logp = -0.5 * x * x / v - 0.5 * math.log(2 * math.pi * v)
    p = np.exp(logp)
    ip = float(np.trapezoid(p * logp, x)) / LN2
    lhs = float(-2 * np.trapezoid(p / 2 * (logp - LN2), x)) / LN2
    return v, ip, lhs
