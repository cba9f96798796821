"""closed_form twins of the Gaussian-channel derivations against independent numpy routes."""

import math

import numpy as np
import pytest

from predinfo_theory.closed_form import mi_gaussian, numeric


def _mi_quadrature(c, sigma):
    from scipy.integrate import dblquad

    v = sigma**2 / (1 - c * c)

    def p13(q):
        return math.exp(-q * q / (2 * v)) / math.sqrt(2 * math.pi * v)

    def integrand(xn, xo):
        p14 = math.exp(-(xn - c * xo) ** 2 / (2 * sigma**2)) / math.sqrt(2 * math.pi * sigma**2)
        return p14 * p13(xo) * math.log2(p14 / p13(xn))

    R = 12 * math.sqrt(v)
    val, _ = dblquad(integrand, -R, R, lambda xo: c * xo - 12 * sigma,
                     lambda xo: c * xo + 12 * sigma, epsabs=1e-10, epsrel=1e-10)
    return val


@pytest.mark.parametrize("c,sigma", [(0.3, 0.06), (-0.8, 1.0), (0.95, 2.5)])
def test_mi_gaussian_vs_double_integral(c, sigma):
    # eq. 16 by scipy quadrature (tolerance 1e-10 requested; tails beyond 12 sd < 1e-30)
    assert abs(mi_gaussian(c) - _mi_quadrature(c, sigma)) < 1e-8


@pytest.mark.parametrize("c", [1e-9, -3e-5, 1e-3])
def test_mi_gaussian_small_c_relative_precision(c):
    # I = -1/2 log2(1 - c^2) = c^2/(2 ln 2) (1 + c^2/2 + ...): full relative precision
    series = c * c / (2 * math.log(2)) * (1 + c * c / 2)
    assert abs(mi_gaussian(c) / series - 1) < 1e-12


def test_mi_gaussian_array_base_and_zero():
    cs = np.array([[0.0, 0.5], [-0.5, 0.9]])
    out = mi_gaussian(cs)
    assert out.shape == cs.shape and out[0, 0] == 0.0
    assert out[0, 1] == out[1, 0]
    np.testing.assert_allclose(mi_gaussian(cs, base=math.e), out * math.log(2), rtol=1e-14)
    assert isinstance(mi_gaussian(0.5), float)


@pytest.mark.parametrize("bad", [1.0, -1.0, 1.5, math.nan, math.inf])
def test_mi_gaussian_rejects(bad):
    with pytest.raises(ValueError, match="c must"):
        mi_gaussian(bad)


def test_eq10_twin():
    f = numeric("eq10")
    c = np.array([1.0, 1.01, 1.5, 3.0])
    np.testing.assert_allclose(f(c), np.sqrt(3 * (c - 1) / c**3), rtol=1e-14, atol=0)
