import math

import numpy as np
import pytest

from predinfo_theory import _validation as v


@pytest.mark.parametrize("bad", [math.nan, math.inf, "1", None, [1.0], True])
def test_check_finite_rejects(bad):
    with pytest.raises(ValueError, match="sigma"):
        v.check_finite("sigma", bad)


def test_check_positive_message_names_argument_and_value():
    with pytest.raises(ValueError, match=r"sigma must be > 0, got -0.1"):
        v.check_positive("sigma", -0.1)
    assert v.check_positive("sigma", 0, allow_zero=True) == 0.0


def test_check_int():
    assert v.check_int("n_steps", np.int64(5), minimum=2) == 5
    for bad in (1.5, True, "3"):
        with pytest.raises(ValueError, match="n_steps"):
            v.check_int("n_steps", bad)
    with pytest.raises(ValueError, match="n_steps must be >= 2, got 1"):
        v.check_int("n_steps", 1, minimum=2)


def test_as_finite_array():
    with pytest.raises(ValueError, match="x must be finite"):
        v.as_finite_array("x", [1.0, np.nan])


def test_check_int_takes_integral_floats():
    # issue 21 item 5: n_steps=1e5 is a count; 2.5, nan, inf and floats beyond 2**53 are not
    from predinfo_theory._validation import check_int

    assert check_int("n_steps", 1e5) == 100000 and type(check_int("n", 3.0)) is int
    assert check_int("n", np.float64(7.0)) == 7
    for bad in (2.5, math.nan, math.inf, 1e300, True):
        with pytest.raises(ValueError, match="n must be an integer"):
            check_int("n", bad)
    with pytest.raises(ValueError, match="wheel must be an integer, got 1.0"):
        check_int("wheel", 1.0, integral_float=False)
    with pytest.raises(ValueError, match="n must be >= 2, got 1"):
        check_int("n", 1.0, minimum=2)



def test_renamed_argument_warns_and_refuses_both():
    # issue 20 sec. 4: robots per call are n_chains everywhere; n_robots still works, warned
    from predinfo_theory.arena import World

    with pytest.warns(DeprecationWarning, match="n_robots is renamed n_chains"):
        w = World(n_robots=3, rng=0)
    assert w.n_chains == 3
    with pytest.warns(DeprecationWarning, match="renamed World.n_chains"):
        assert w.n_robots == 3
    with pytest.raises(ValueError, match="n_robots is the old name of n_chains"):
        World(n_chains=2, n_robots=3)
    assert v.renamed_argument("n_chains", 4, "n_robots", None, 1) == 4


def test_floor_cells_have_one_name():
    # issue 20 sec. 4: floor cells are "cells" in every measure and plot; "bins" (the old
    # name of visit_counts, draw_grid and the measures) is accepted with a warning
    from predinfo_theory.arena import measures

    fine = np.zeros((2, measures.FINE_BINS ** 2), dtype=np.int64)
    fine[:, 0] = 7
    fine[1, -1] = 7
    assert measures.spatial_entropy(fine, cells=10).tolist() == [0.0, 1.0]
    with pytest.warns(DeprecationWarning, match="bins is renamed cells"):
        assert measures.spatial_entropy(fine, bins=10).tolist() == [0.0, 1.0]
    with pytest.warns(DeprecationWarning, match="bins is renamed cells"):
        assert measures.cells_visited(fine, bins=5).tolist() == [1, 2]
    with pytest.raises(ValueError, match="cells must divide 60, got 7"):
        measures.coarsen_counts(fine, cells=7)


def test_ar_process_noise_is_sigma():
    from predinfo_theory.testing import ar_process

    new = ar_process([0.5], sigma=2.0)
    with pytest.warns(DeprecationWarning, match="noise is renamed sigma"):
        old = ar_process([0.5], noise=2.0)
    np.testing.assert_array_equal(new.Q, old.Q)
    assert new.Q[0, 0] == 4.0
    with pytest.raises(ValueError, match="sigma must be"):
        ar_process([0.5], sigma=-1.0)
