"""The MI over families of C, its maximum, gradient ascent, rule end points, ground truth."""

import numpy as np
import pytest

from predinfo_theory import mi_maximum, rule_adiabatic_point
from predinfo_theory.coupled_loop import (
    controller_distance,
    loop_controller,
    loop_gradient_ascent,
    loop_ground_truth,
    loop_mi_family,
    loop_mi_maximum,
    loop_mutual_information,
    loop_rule_endpoints,
)

SIGMA = 0.3


def test_diagonal_family_maximum_is_the_one_channel_maximum():
    # I(diag(c1, c2)) = I_1(c1) + I_1(c2): maximal at c1 = c2 = c* of the 1-D code; the
    # Nelder-Mead tolerance 1e-4 and the scan grid (errors ~1e-9 bit here) bound the gap
    m = loop_mi_maximum(SIGMA, family="diagonal", c_range=(0.9, 1.7), d_range=(0.9, 1.7),
                        n_scan=(5, 5))
    ref = mi_maximum(SIGMA)
    assert m.c == pytest.approx(ref.c, abs=2e-3) and m.d == pytest.approx(ref.c, abs=2e-3)
    assert m.mi_total == pytest.approx(2 * ref.mi, abs=1e-6)


def test_family_scan_symmetries():
    # d -> -d is a symmetry of the MI in both families (conjugation by x1 -> -x1)
    for fam in ("symmetric", "antisymmetric"):
        r = loop_mi_family(fam, [0.9], [-0.3, 0.3], SIGMA)
        assert r["mi"][0, 0] == pytest.approx(r["mi"][0, 1], abs=1e-10)
    with pytest.raises(ValueError, match="family must be one of"):
        loop_controller("upper", 1.0, 0.1)


def test_controller_distance_modulo_symmetries():
    assert controller_distance([[1.0, 0.2], [0.2, 1.0]], [[1.0, -0.2], [-0.2, 1.0]]) == 0.0
    assert controller_distance(-np.eye(2), np.eye(2)) == 0.0
    assert controller_distance(np.diag([1.0, 1.1]), np.eye(2)) == pytest.approx(0.1)


def test_gradient_ascent_from_a_diagonal_start_finds_the_1d_optimum():
    # from C0 = diag(1.4, 1.4) the gradient keeps C diagonal (the off-diagonal derivative
    # vanishes by the x1 -> -x1 symmetry) and ends at c* of the one-channel code
    r = loop_gradient_ascent(np.diag([1.4, 1.4]), 0.2)
    ref = mi_maximum(0.2)
    assert r.converged
    assert np.allclose(r.C_final, np.diag([ref.c, ref.c]), atol=2e-3)
    assert r.mi_final == pytest.approx(2 * ref.mi, abs=1e-6)
    assert np.all(np.diff(r.mi_path) > -1e-12)   # ascent never lowers the MI


def test_rule_end_points_diagonal_rule_matches_the_adiabatic_point():
    # the "diagonal" rule is rule 35 per channel; for slow learning it ends near the 1-D
    # adiabatic point (the mean over the last half fluctuates ~ sqrt(eps) ~ 0.03)
    c_star = mi_maximum(SIGMA).c
    C_star = np.diag([c_star, c_star])
    mi_star = loop_mutual_information(C_star, SIGMA).value
    rows = loop_rule_endpoints(SIGMA, [np.diag([1.0, 1.0])], C_star=C_star, mi_star=mi_star,
                               rules=("diagonal",), n_steps=20000, eps=1e-3, rng=5)
    (row,) = rows
    assert row["failure"] == ""
    assert np.allclose(np.diag(row["C_end"]), rule_adiabatic_point(SIGMA), atol=0.05)
    # the exact MI there is below the maximum, and the gap is the distance of two diagonals
    assert row["mi_lost"] > 0
    assert row["gap_C"] == pytest.approx(np.linalg.norm(row["C_end"] - C_star), rel=1e-12)
    # the run is the learn_loop run with the child stream: reproducible
    again = loop_rule_endpoints(SIGMA, [np.diag([1.0, 1.0])], C_star=C_star, mi_star=mi_star,
                                rules=("diagonal",), n_steps=20000, eps=1e-3, rng=5)
    assert np.array_equal(again[0]["C_end"], row["C_end"])


def test_ground_truth_cases():
    cases = loop_ground_truth(0.2, names=["one_way", "mutual"])
    by = {(c["name"], c["quantity"]): c for c in cases}
    assert abs(by["one_way", "te_1->2"]["value"]) < 1e-10      # C_21 = 0
    assert by["one_way", "te_2->1"]["value"] > 0.1
    # the swap symmetry of [[c, d], [d, c]]: both wheels alike
    assert by["mutual", "wheel_mi_1"]["value"] == pytest.approx(
        by["mutual", "wheel_mi_2"]["value"], abs=1e-12)
    assert all(c["error"] < 1e-8 for c in cases)
    with pytest.raises(ValueError, match="names must be among"):
        loop_ground_truth(0.2, names=["nope"])


def test_conformance_kit_uses_the_exact_transfer_entropy():
    # the kit registers the coupled loop's exact TE cases; KSG (Frenzel-Pompe CMI) on
    # simulated series must pass the kit's default 0.025-bit band at n = 4000 (measured
    # |bias| <= 0.007 bit, sd 0.009; the repeats are sized from 3 until the interval is
    # inside the band) on the one-way drive, both directions
    from predinfo_theory.information import KSG
    from predinfo_theory.testing import check_estimator, exact_cases

    cases = exact_cases(tags="coupled-loop")
    assert len(cases) == 6 and all(c.kind == "cmi" for c in cases)
    rep = check_estimator(KSG(k=4), cases[:2], lengths=(1000, 4000), n_repeats=3)
    assert rep.passed, rep.table()
    assert abs(cases[1].exact_bits) < 1e-10          # one way: nothing flows 1 -> 2
