"""The 2-D transfer operator of the loop: grid, symmetries, normalisation, bad input."""

import math

import numpy as np
import pytest

from predinfo_theory.coupled_loop import (
    loop_grid_size,
    loop_mutual_information,
    loop_stationary_density,
    symmetry_group,
)
from predinfo_theory.coupled_loop.operator import _SIGNED_PERMUTATIONS, MAX_BYTES


def test_symmetry_groups_of_the_families():
    assert len(symmetry_group(np.diag([1.1, 1.1]))) == 8
    assert set(symmetry_group(np.diag([1.1, 0.7]))) == {"identity", "x->-x", "x1->-x1",
                                                        "x2->-x2"}
    assert "x1<->x2" in symmetry_group([[1.0, 0.3], [0.3, 1.0]])
    assert "quarter turn" in symmetry_group([[1.0, 0.3], [-0.3, 1.0]])
    assert symmetry_group([[1.0, 0.3], [0.1, 0.9]]) == ("identity", "x->-x")


@pytest.mark.parametrize("C", [[[1.2, 0.3], [0.1, 0.9]], [[1.0, 0.4], [-0.4, 1.0]],
                               [[0.9, 0.3], [0.3, 0.9]]])
def test_density_is_normalised_and_invariant(C):
    d = loop_stationary_density(C, 0.2)
    assert d.weights @ d.values @ d.weights == pytest.approx(1.0, abs=1e-12)
    assert abs(d.eigenvalue - 1.0) < 1e-10      # mass leaving the box ~ 1e-15 per step
    assert np.all(d.values >= 0)
    # the density is invariant under every symmetry of C (to rounding: the projection)
    assert np.allclose(d.values, d.values[::-1, ::-1], atol=1e-12 * d.values.max())
    if "x1<->x2" in d.symmetries:
        assert np.allclose(d.values, d.values.T, atol=1e-12 * d.values.max())
    assert d.error < 1e-8


def test_mi_is_invariant_under_conjugation_and_sign():
    # I(T C T^T) = I(C) for a signed permutation T (a relabelling of the wheels and their
    # signs) and I(-C) = I(C) (u_t = (-1)^t x_t is the loop of -C): different operators
    # on the grid, the same MI to the grid error
    C = np.array([[1.1, 0.35], [-0.15, 0.8]])
    ref = loop_mutual_information(C, 0.2)
    for T in _SIGNED_PERMUTATIONS[2:]:
        assert loop_mutual_information(T @ C @ T.T, 0.2).value == pytest.approx(
            ref.value, abs=1e-10)
    assert loop_mutual_information(-C, 0.2).value == pytest.approx(ref.value, abs=1e-10)


def test_four_modal_regime_keeps_all_modes_however_rare_the_switching():
    # c = 1.6, sigma = 0.1: one-channel switching time ~1e13 steps (beyond any run); the
    # group projection keeps the four modes (+-u, +-u) at weight 1/4 each
    d = loop_stationary_density(np.diag([1.6, 1.6]), 0.1)
    x, w, p = d.nodes, d.weights, d.values
    quad = [(x[:, None] > 0) & (x[None, :] > 0), (x[:, None] < 0) & (x[None, :] > 0)]
    mass = [float(np.sum(np.outer(w, w) * p * q)) for q in quad]
    assert mass[0] == pytest.approx(mass[1], abs=1e-13)
    # the nodes on the axes (x_i = 0, excluded above) carry the remaining ~1e-9
    assert mass == pytest.approx([0.25, 0.25], abs=1e-8)


def test_too_small_sigma_raises_with_the_numbers():
    with pytest.raises(ValueError, match="nodes per axis.*GB.*MAX_BYTES.*sigma too small"):
        loop_grid_size(np.diag([1.1, 1.1]), 0.003)
    info = loop_grid_size(np.diag([1.1, 1.1]), 0.1)
    assert info["bytes"] <= MAX_BYTES and info["n_refined"] > info["n"]
    # the box is the invariant box of the map plus 8 sigma: smaller for small gains
    assert loop_grid_size(np.diag([0.3, 0.3]), 0.1)["half_width"] == pytest.approx(
        0.8 / 0.7, rel=0.05)


@pytest.mark.parametrize("bad", [np.eye(3), [[1.0, math.nan], [0.0, 1.0]], "C"])
def test_bad_controller_raises(bad):
    with pytest.raises(ValueError, match="C must"):
        loop_stationary_density(bad, 0.2)


def test_bad_sigma_raises():
    with pytest.raises(ValueError, match="sigma must be > 0, got -0.1"):
        loop_stationary_density(np.eye(2), -0.1)


@pytest.mark.parametrize("C, sigma", [(np.eye(2) * 1e300, 0.1), (np.eye(2), 1e300),
                                      (np.eye(2), 1e-300)])
def test_extreme_arguments_raise_clear_errors(C, sigma):
    # refused up front from the node/memory estimate (no overflow, no hang)
    with pytest.raises(ValueError, match="sigma"):
        loop_mutual_information(C, sigma)
