"""Hypothesis properties of closed_form (eqs. 17, 25, 26, 33 and App. A.3).

Where property tests live and how a counterexample is pinned: CONTRIBUTING.md.
"""

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from predinfo_theory import closed_form as cf
from predinfo_theory.closed_form import mi_gaussian
from predinfo_theory.testing import strategies as pst

# the linear gain L (eqs. 17, 25, 26) is the coefficient of a stationary AR(1):
# |L| <= 1 - margin = 0.999, the bound the tolerances below are derived for
gains = pst.ar_coefficients(1, margin=0.001).map(lambda coef: coef[0])


sigmas = st.floats(0.01, 10.0)


def _mi_slogdet(gain, sigma):
    """I = H(X) + H(X') - H(X, X') of the stationary Gaussian pair, via log-determinants.

    Covariance v [[1, L], [L, 1]] with v = sigma^2/(1 - L^2): I = 1/2 log2(v^2 / det).
    """
    v = sigma**2 / (1 - gain**2)
    cov = np.array([[v, gain * v], [gain * v, v]])
    _, logdet = np.linalg.slogdet(cov)
    return 0.5 * (2 * math.log(v) - logdet) / math.log(2)


def mi_by_determinant(c, sigma=1.0):
    """1/2 log2(det diag(S) / det S), S the stationary covariance of (x_{t+1}, x_t)."""
    v = sigma**2 / (1 - c * c)
    S = v * np.array([[1.0, c], [c, 1.0]])
    return 0.5 * math.log2(S[0, 0] * S[1, 1] / np.linalg.det(S))


@given(gains, sigmas)
def test_mi_unimodal_matches_gaussian_entropies(gain, sigma):
    # slogdet of a 2x2 matrix with condition number (1+|L|)/(1-|L|) <= 2000: relative error
    # ~ 2000 eps ~ 5e-13 in the determinant; 1e-9 absolute is a safe margin.
    assert abs(cf.mi_unimodal(gain) - _mi_slogdet(gain, sigma)) < 1e-9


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


@given(gains, st.floats(0.01, 10))
def test_mi_gaussian_vs_covariance_determinant(c, sigma):
    # det route loses ~eps * cond(S) = eps (1+|c|)/(1-|c|) <= 5e-13 relative for |c| <= 0.999
    assert abs(mi_gaussian(c) - mi_by_determinant(c, sigma)) < 1e-9
