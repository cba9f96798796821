"""Numeric integrals of the Gaussian models against closed forms (predinfo_theory.quadrature)."""

import math

import numpy as np
import pytest

from predinfo_theory import quadrature as Q

LN2 = math.log(2)


@pytest.mark.parametrize("c, sigma", [(0.1, 0.7), (0.9, 1.3), (-0.6, 0.06)])
def test_linear_channel_mi_and_entropies(c, sigma):
    l13, l14 = Q.linear_channel_log_densities(c, sigma)
    assert abs(Q.linear_channel_expectation(lambda a, b: 1.0, c, sigma) - 1) < 1e-9
    mi = Q.linear_channel_expectation(lambda a, b: (l14(a, b) - l13(a)) / LN2, c, sigma)
    # eq. 17: -1/2 log2(1 - c^2); dblquad tolerance 1e-11 on an integrand of size ~10
    assert abs(mi + 0.5 * math.log2(1 - c * c)) < 1e-8
    h = Q.linear_channel_expectation(lambda a, b: -l14(a, b) / LN2, c, sigma)
    assert abs(h - 0.5 * math.log2(2 * math.pi * math.e * sigma**2)) < 1e-8


def test_gaussian_entropy_quad():
    for m, v in ((0.0, 1.0), (2.0, 0.01)):
        assert abs(Q.gaussian_entropy_quad(m, v) - 0.5 * math.log2(2 * math.pi * math.e * v)) \
            < 1e-9


@pytest.mark.parametrize("c", [-0.9, 0.0, 0.5, 0.95])
def test_block_mi_is_markov(c):
    # App. A.1: every block MI of the AR(1) equals the one-step MI (slogdet rounding ~1e-13)
    one = -0.5 * math.log2(1 - c * c)
    assert max(abs(Q.block_mi(c, k, l) - one) for k in (1, 3, 7) for l in (1, 2, 9)) < 1e-11


def test_mixture_gap_routes_agree_and_vanish():
    for a in (0.25, 1.0, 3.0):
        # the lemma and the direct mixture entropy are the same number (trapezoid ~1e-12)
        assert abs(Q.mixture_gap(a) - Q.mixture_gap_direct(a)) < 1e-9
        assert 0 <= Q.mixture_gap(a) <= Q.mixture_gap_bound(a) + 1e-15
    assert Q.mixture_gap(0.0) == pytest.approx(LN2, abs=1e-12)  # one Gaussian: full bit
    assert Q.mixture_gap(6.0) < 1e-7


def test_joint_gap_matches_lemma():
    gain, u = 0.5, 1.5
    d = math.sqrt(2 * u * u * (1 - gain))
    assert abs(Q.joint_gap_direct(u, gain) - Q.mixture_gap(d)) < 1e-7


def test_mode_entropy_lines():
    v, J, lhs = Q.mode_entropy_lines(0.5, 0.06)
    h = 0.5 * math.log2(2 * math.pi * math.e * v)
    assert abs(J + h) < 1e-9 and abs(lhs - (1 + h)) < 1e-9


def test_bad_input_raises():
    with pytest.raises(ValueError, match="c must"):
        Q.block_mi(1.0, 1, 1)
    with pytest.raises(ValueError, match="sigma must"):
        Q.linear_channel_log_densities(0.5, -1.0)
    with pytest.raises(ValueError, match="k must"):
        Q.block_mi(0.5, 0, 1)
    assert np.isfinite(Q.mixture_gap_bound(2.0))
