"""Self-consistent mean-field gain (predinfo_theory.meanfield, eqs. 27-28)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from predinfo_theory import meanfield as M


@pytest.mark.parametrize("v", [1e-10, 1e-3, 0.3, 1.0, 7.0, 1e3, 1e7, 1e12])
def test_gamma_mean_against_adaptive_quadrature(v):
    s = math.sqrt(v)

    def f(t):
        return (math.tanh(s * t) / (s * t) if t > 0 else 1.0) * math.exp(-t * t / 2)

    b = min(1 / s, 8.0)  # split at gamma's scale (or the normal's, whichever is smaller)
    q = (quad(f, 0, b, epsabs=0, epsrel=1e-13, limit=400)[0]
         + quad(f, b, np.inf, epsabs=0, epsrel=1e-13, limit=400)[0])
    q *= 2 / math.sqrt(2 * math.pi)
    assert M.gamma_mean(v) == pytest.approx(q, rel=1e-12)


def test_small_noise_expansion():
    # gamma(z) = 1 - z^2/3 + ..., Var x = s^2/(1-c^2): c_eff = c (1 - c^2 s^2 / (3 (1-c^2)))
    # + O(s^4); at s = 1e-3 the O(s^4) term is ~1e-12.
    c, s = 0.5, 1e-3
    expected = c * (1 - c * c * s * s / (3 * (1 - c * c)))
    assert M.effective_gain(c, s) == pytest.approx(expected, abs=1e-11)
    assert M.mi_meanfield(c, s) == pytest.approx(-0.5 * math.log2(1 - c * c), abs=1e-6)


@pytest.mark.parametrize("c,s", [(0.5, 0.06), (1.0, 0.02), (1.2, 0.06), (2.5, 0.2)])
def test_unique_solution_and_monotone_residual(c, s):
    sols = M.meanfield_solutions(c, s)
    assert sols.shape == (1,)
    assert sols[0] == pytest.approx(M.effective_gain(c, s), abs=1e-14)
    k = np.linspace(0, 1 - 1e-9, 400)
    f = np.array([M._residual(x, c, s) for x in k])
    assert np.all(np.diff(f) < 0)  # strictly decreasing: the uniqueness argument


def test_symmetry_zero_and_arrays():
    assert M.effective_gain(0.0, 0.1) == 0.0
    assert M.effective_gain(-1.1, 0.1) == pytest.approx(-M.effective_gain(1.1, 0.1))
    assert M.meanfield_solutions(-0.7, 0.1)[0] < 0
    out = M.effective_gain(np.array([[0.5, 1.0], [1.5, 2.0]]), 0.06)
    assert out.shape == (2, 2) and np.all(np.diff(out.ravel()) > 0)
    mi = M.mi_meanfield(np.array([0.5, 1.0]), 0.06, base=math.e)
    assert mi == pytest.approx(M.mi_meanfield(np.array([0.5, 1.0]), 0.06) * math.log(2))


def test_meanfield_exceeds_exact_above_bp_small_noise():
    # eq. 28 is a crude approximation: for small noise above the BP the linear surrogate
    # (c_eff -> 1) overestimates the MI by bits (the exact MI tends to eq. 26 instead)
    from predinfo_theory.transfer import exact_mutual_information

    assert M.mi_meanfield(1.5, 0.02) > exact_mutual_information(1.5, 0.02) + 3


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan])
def test_bad_sigma(bad):
    with pytest.raises(ValueError, match="sigma"):
        M.effective_gain(1.0, bad)
    with pytest.raises(ValueError, match="sigma"):
        M.meanfield_solutions(1.0, bad)


def test_bad_c():
    with pytest.raises(ValueError, match="c must be finite"):
        M.mi_meanfield(math.inf, 0.1)
    with pytest.raises(ValueError, match="v must be"):
        M.gamma_mean(-1.0)
