"""Exact information quantities of the loop against the one-channel code and closed forms."""

import math

import numpy as np
import pytest

from predinfo_theory import coupled_loop as cl
from predinfo_theory import exact_mutual_information, mixing_time

SIGMA = 0.15
# unimodal/unimodal, unimodal/bimodal, bimodal/bimodal (four modes), near the 1-D maximum
DIAGONAL = [(0.6, 0.9), (0.8, 1.3), (1.2, 1.2), (1.15, 1.15)]


@pytest.mark.parametrize("c1, c2", DIAGONAL)
def test_diagonal_C_is_two_one_channel_maps(c1, c2):
    # product structure: the 2-D density is the product of the 1-D ones, so every quantity
    # reduces to the one-channel exact numerics (error of both ~1e-13 bit; 1e-9 leaves room
    # for the eigen-solvers' tolerance)
    C = np.diag([c1, c2])
    i1, i2 = exact_mutual_information(c1, SIGMA), exact_mutual_information(c2, SIGMA)
    mi = cl.loop_mutual_information(C, SIGMA)
    assert mi.value == pytest.approx(i1 + i2, abs=1e-9) and mi.error < 1e-9
    assert mi.unit == "bit" and mi.nodes > 0
    assert cl.loop_wheel_mutual_information(C, SIGMA, 1).value == pytest.approx(i1, abs=1e-9)
    assert cl.loop_wheel_mutual_information(C, SIGMA, 2).value == pytest.approx(i2, abs=1e-9)
    assert abs(cl.loop_transfer_entropy(C, SIGMA, 2, 1).value) < 1e-9
    assert abs(cl.loop_transfer_entropy(C, SIGMA, 1, 2).value) < 1e-9


@pytest.mark.parametrize("c1, c2", [(0.6, 0.9), (0.8, 1.1)])
def test_diagonal_mixing_time_is_the_slower_channel(c1, c2):
    # eigenvalues of a tensor product are the products: lambda_2 = max of the channels'
    t = cl.loop_mixing_time(np.diag([c1, c2]), SIGMA)
    ref = max(mixing_time(c1, SIGMA), mixing_time(c2, SIGMA))
    assert t.value == pytest.approx(ref, rel=1e-8) and t.unit == "steps"


def test_entropy_and_base():
    C = np.array([[0.7, 0.3], [-0.2, 0.8]])
    h, mi = cl.loop_entropy(C, 0.2), cl.loop_mutual_information(C, 0.2)
    # I = H(X) - H(X'|X), H(X'|X) = log2(2 pi e sigma^2) for two Gaussian channels
    assert mi.value == pytest.approx(h.value - math.log2(2 * math.pi * math.e * 0.04), abs=1e-12)
    nats = cl.loop_mutual_information(C, 0.2, base=math.e)
    assert nats.unit == "nat" and nats.value == pytest.approx(mi.value * math.log(2), rel=1e-12)


# small gains: tanh(z) = z - z^3/3, so with x ~ sigma the drift differs from the linear loop by
# a relative ~ |C x|^2 / 3 ~ sigma^2; the information quantities differ by O(sigma^2) too.  The
# test asserts the error is small and shrinks 4x (within [3.5, 4.5]) when sigma halves.
LINEAR_C = np.array([[0.3, 0.2], [-0.1, 0.25]])


def _errors(sigma):
    g = cl.loop_gaussian_information(LINEAR_C)
    return np.array([
        cl.loop_mutual_information(LINEAR_C, sigma).value - g["mi"],
        cl.loop_wheel_mutual_information(LINEAR_C, sigma, 1).value - g["wheel_mi"][0],
        cl.loop_wheel_mutual_information(LINEAR_C, sigma, 2).value - g["wheel_mi"][1],
        cl.loop_transfer_entropy(LINEAR_C, sigma, 2, 1).value - g["te"]["2->1"],
        cl.loop_transfer_entropy(LINEAR_C, sigma, 1, 2).value - g["te"]["1->2"],
    ])


def test_linear_regime_matches_the_gaussian_log_determinants():
    e1, e2 = _errors(0.1), _errors(0.05)
    assert np.all(np.abs(e1) < 1e-3)            # measured: |err| <= 4e-4 bit at sigma = 0.1
    ratio = e1 / e2
    assert np.all((ratio > 3.5) & (ratio < 4.5)), ratio


def test_gaussian_closed_form_on_a_diagonal_and_its_bad_input():
    g = cl.loop_gaussian_information(np.diag([0.6, 0.3]))
    assert g["mi"] == pytest.approx(-0.5 * math.log2(0.64) - 0.5 * math.log2(0.91), rel=1e-12)
    assert g["wheel_mi"][0] == pytest.approx(-0.5 * math.log2(0.64), rel=1e-12)
    assert g["te"]["2->1"] == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="spectral radius"):
        cl.loop_gaussian_information(np.diag([1.1, 0.3]))


def test_transfer_entropy_follows_the_coupling():
    # one-way drive 2 -> 1: positive T_{2->1}, T_{1->2} = 0 exactly (C_21 = 0)
    C = [[0.6, 0.5], [0.0, 0.6]]
    assert cl.loop_transfer_entropy(C, 0.2, 2, 1).value > 0.1
    assert abs(cl.loop_transfer_entropy(C, 0.2, 1, 2).value) < 1e-10


def test_bad_wheels_raise():
    with pytest.raises(ValueError, match="wheel must be 1 or 2, got 3"):
        cl.loop_wheel_mutual_information(np.eye(2), 0.2, 3)
    with pytest.raises(ValueError, match="source and target must differ"):
        cl.loop_transfer_entropy(np.eye(2), 0.2, 1, 1)


def test_mixing_time_of_the_linear_regime_and_of_a_rotation():
    # the linear loop's operator has the eigenvalues of C (and their products): lambda_2 =
    # the spectral radius, complex for a rotation; tanh's cubic term shifts it by O(sigma^2)
    # (relative error 7.0e-3 at sigma = 0.1, 1.8e-3 at 0.05 for the rotation: ratio ~4)
    C = np.array([[0.5, 0.3], [-0.3, 0.5]])
    lin = 1.0 / (1.0 - max(abs(np.linalg.eigvals(C))))
    e1 = cl.loop_mixing_time(C, 0.1).value / lin - 1
    e2 = cl.loop_mixing_time(C, 0.05).value / lin - 1
    assert abs(e1) < 0.01 and 3.5 < e1 / e2 < 4.5
