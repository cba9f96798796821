"""entropy_from_counts / mi_from_counts against hand values and independent routes."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from predinfo_theory.information import entropy_from_counts, mi_from_counts

counts_2d = hnp.arrays(np.int64, hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=6),
                       elements=st.integers(0, 50)).filter(lambda c: c.sum() > 0)


def test_entropy_hand_values():
    assert entropy_from_counts([1, 1, 1, 1]) == 2.0
    assert entropy_from_counts([3, 0, 0]) == 0.0
    assert entropy_from_counts([1, 1], base=math.e) == pytest.approx(math.log(2), abs=1e-15)
    # p = (1/4, 3/4): H = 2 - (3/4) log2 3
    assert entropy_from_counts([1.0, 3.0]) == pytest.approx(2 - 0.75 * math.log2(3), abs=1e-15)


def test_entropy_axis_and_batch():
    c = np.array([[5, 5, 0], [10, 0, 0]])
    np.testing.assert_allclose(entropy_from_counts(c, axis=-1), [1.0, 0.0], atol=1e-15)
    with pytest.raises(ValueError, match="counts must hold a non-empty"):
        entropy_from_counts(c, axis=0)  # third column is empty
    np.testing.assert_allclose(entropy_from_counts(c[:, :2], axis=0),
                               [entropy_from_counts([5, 10]), 0.0], atol=1e-15)


def test_miller_madow_entropy_adds_occupied_correction():
    c = np.array([4, 3, 0, 1])  # 3 occupied bins, N = 8: + (3 - 1) / (2 * 8) nats
    plain = entropy_from_counts(c, base=math.e)
    mm = entropy_from_counts(c, base=math.e, miller_madow=True)
    assert mm - plain == pytest.approx(2 / 16, abs=1e-14)


def test_mi_hand_values():
    assert mi_from_counts([[5, 0], [0, 5]]) == 1.0
    assert mi_from_counts([[1, 1], [1, 1]]) == 0.0
    assert mi_from_counts([[3, 0, 0], [0, 3, 0], [0, 0, 3]]) == pytest.approx(math.log2(3))
    assert mi_from_counts([[5, 0], [0, 5]], base=math.e) == pytest.approx(math.log(2))


@given(counts_2d)
def test_mi_equals_entropy_identity(c):
    # I = H(X) + H(Y) - H(X,Y): an independent route through entropy_from_counts
    h = (entropy_from_counts(c.sum(1)) + entropy_from_counts(c.sum(0))
         - entropy_from_counts(c.ravel()))
    mi = mi_from_counts(c)
    assert mi >= 0.0
    assert mi == pytest.approx(max(h, 0.0), abs=1e-12)


@given(counts_2d)
def test_miller_madow_mi_equals_corrected_entropies(c):
    h = (entropy_from_counts(c.sum(1), miller_madow=True)
         + entropy_from_counts(c.sum(0), miller_madow=True)
         - entropy_from_counts(c.ravel(), miller_madow=True))
    assert mi_from_counts(c, miller_madow=True) == pytest.approx(h, abs=1e-12)


def test_mi_batched_shape_matches_loop():
    rng = np.random.default_rng(1)
    c = rng.integers(0, 20, size=(3, 4, 5, 6))
    out = mi_from_counts(c)
    assert out.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            assert out[i, j] == pytest.approx(mi_from_counts(c[i, j]), abs=1e-14)


def test_mi_matches_sklearn_contingency():
    from sklearn.metrics import mutual_info_score
    rng = np.random.default_rng(2)
    c = rng.integers(0, 30, size=(7, 9))
    mi_nats = mutual_info_score(None, None, contingency=c)
    assert mi_from_counts(c, base=math.e) == pytest.approx(mi_nats, abs=1e-12)


@pytest.mark.parametrize("bad, match", [
    ([], "non-empty"), ([0, 0], "non-empty"), ([1, -1], ">= 0"), ([1, np.nan], "finite"),
    (3, "scalar"), ("ab", "numeric"),
])
def test_entropy_bad_input(bad, match):
    with pytest.raises(ValueError, match=match):
        entropy_from_counts(bad)


@pytest.mark.parametrize("bad, match", [
    ([1, 2], "shape"), ([[0, 0], [0, 0]], "non-empty"), ([[1, -2], [0, 1]], ">= 0"),
    (np.zeros((2, 0)), "non-empty"),
])
def test_mi_bad_input(bad, match):
    with pytest.raises(ValueError, match=match):
        mi_from_counts(bad)


def test_bad_axis_and_base():
    with pytest.raises(ValueError, match="axis"):
        entropy_from_counts([1, 2], axis=3)
    with pytest.raises(ValueError, match="base"):
        mi_from_counts([[1, 0], [0, 1]], base=1)
