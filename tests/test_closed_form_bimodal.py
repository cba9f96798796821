"""closed_form.mi_unimodal / mi_bimodal (eqs 25-26) and the A.3 asymptotic twins against
independent numpy routes."""

import math

import numpy as np
import pytest

from predinfo_theory import closed_form as cf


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
