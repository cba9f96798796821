"""closed_form.mi_unimodal / mi_bimodal (eqs 25-26) and the A.3 asymptotic twins against
independent numpy routes."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory import closed_form as cf

gains = st.floats(-0.999, 0.999, allow_nan=False, allow_infinity=False)
sigmas = st.floats(0.01, 10.0)


def _mi_slogdet(gain, sigma):
    """I = H(X) + H(X') - H(X, X') of the stationary Gaussian pair, via log-determinants.

    Covariance v [[1, L], [L, 1]] with v = sigma^2/(1 - L^2): I = 1/2 log2(v^2 / det).
    """
    v = sigma**2 / (1 - gain**2)
    cov = np.array([[v, gain * v], [gain * v, v]])
    _, logdet = np.linalg.slogdet(cov)
    return 0.5 * (2 * math.log(v) - logdet) / math.log(2)


@given(gains, sigmas)
def test_mi_unimodal_matches_gaussian_entropies(gain, sigma):
    # slogdet of a 2x2 matrix with condition number (1+|L|)/(1-|L|) <= 2000: relative error
    # ~ 2000 eps ~ 5e-13 in the determinant; 1e-9 absolute is a safe margin.
    assert abs(cf.mi_unimodal(gain) - _mi_slogdet(gain, sigma)) < 1e-9


def _mixture_mi_quadrature(gain, sep=15.0, n=1201):
    """2 H(X) - H(X', X) of two persisting modes N(+-u, v) (u = sep * sd), sigma = 1, on grids.

    Trapezoid sums are exponentially accurate for these smooth Gaussian integrands; the
    overlap of modes 30 sd apart is e^{-112}, far below double precision.
    """
    v = 1 / (1 - gain**2)
    u = sep * math.sqrt(v)
    g = np.linspace(-u - 12 * math.sqrt(v), u + 12 * math.sqrt(v), n)
    log_n = -0.5 * math.log(2 * math.pi * v)
    lp = np.logaddexp(log_n - 0.5 * (g - u) ** 2 / v, log_n - 0.5 * (g + u) ** 2 / v) - math.log(2)
    hx = -np.trapezoid(np.exp(lp) * lp, g)
    xx, ss = np.meshgrid(g, g, indexing="ij")

    def lq(m):
        return (log_n - 0.5 * (ss - m) ** 2 / v - 0.5 * math.log(2 * math.pi)
                - 0.5 * (xx - m - gain * (ss - m)) ** 2)

    lj = np.logaddexp(lq(u), lq(-u)) - math.log(2)
    hxs = -np.trapezoid(np.trapezoid(np.exp(lj) * lj, g, axis=1), g)
    return (2 * hx - hxs) / math.log(2)


@pytest.mark.parametrize("gain", [-0.6, 0.0, 0.3, 0.75, 0.9])
def test_mi_bimodal_matches_mixture_quadrature(gain):
    # grid spacing <= 0.3 conditional sd for |L| <= 0.9: trapezoid error far below 1e-8
    assert abs(cf.mi_bimodal(gain) - _mixture_mi_quadrature(gain)) < 1e-8


@given(gains)
def test_extra_bit_and_evenness(gain):
    assert abs(cf.mi_bimodal(gain) - cf.mi_unimodal(gain) - 1.0) < 1e-12
    assert cf.mi_unimodal(-gain) == cf.mi_unimodal(gain)


@given(gains, st.sampled_from([math.e, 10.0, 0.5, 3.0]))
def test_base(gain, base):
    for f in (cf.mi_unimodal, cf.mi_bimodal):
        bits = f(gain)
        assert abs(f(gain, base=base) - bits * math.log(2) / math.log(base)) <= 1e-12 * (
            1 + abs(bits))


@pytest.mark.parametrize("bad", [1.0, -1.0, 1.5, -3.0, [0.2, 1.0], np.array([[0.1], [-1.2]])])
def test_gain_out_of_range(bad):
    for f in (cf.mi_unimodal, cf.mi_bimodal):
        with pytest.raises(ValueError, match="L"):
            f(bad)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "0.5", None])
def test_gain_not_finite(bad):
    for f in (cf.mi_unimodal, cf.mi_bimodal):
        with pytest.raises(ValueError, match="L"):
            f(bad)


@pytest.mark.parametrize("base", [1, 0, -2.0, float("nan")])
def test_bad_base(base):
    with pytest.raises(ValueError, match="base"):
        cf.mi_bimodal(0.5, base=base)


def test_shapes_and_scalars():
    arr = np.linspace(-0.9, 0.9, 12).reshape(3, 4)
    out = cf.mi_bimodal(arr)
    assert out.shape == (3, 4)
    assert isinstance(cf.mi_unimodal(0.4), float)
    np.testing.assert_allclose(out, [[cf.mi_bimodal(v) for v in row] for row in arr], rtol=0,
                               atol=1e-15)


# ---------------------------------------------------- the A.3 entries added by this area
@given(st.floats(1e-12, 0.999))
def test_log1p_form(gain):
    f = cf.numeric("eq25_log1p")
    ref = -np.log1p(-gain * gain) / (2 * math.log(2))
    assert abs(f(gain) - ref) <= 1e-14 * ref
    # the plain log(1 - L^2) form rounds 1 - L^2 (absolute error <= eps/2 = 1.1e-16), so its
    # relative error is ~ eps / (2 L^2): compare within 4e-16 / L^2 (+ 1e-14 for the rest)
    assert abs(f(gain) - cf.mi_unimodal(gain)) <= (4e-16 / gain**2 + 1e-14) * ref


@given(st.floats(1e-8, 0.5))
def test_near_bp_twins(d):
    assert abs(cf.numeric("eq33")(d) + math.log(d) / (2 * math.log(2))) < 1e-12
    assert abs(cf.numeric("eq33_gain")(d) - (1 - 2 * d)) < 1e-15


@given(st.floats(1.0, 30.0))
def test_large_c_twins(c):
    q = math.exp(-2 * c)
    assert abs(cf.numeric("large_c_gain")(c) / (4 * c * q) - 1) < 1e-13
    excess = 8 * c * c * q * q / math.log(2)
    assert abs(cf.numeric("large_c_mi_excess")(c) / excess - 1) < 1e-13
    assert abs(cf.numeric("large_c_mi")(c) - (1 + excess)) < 1e-15
