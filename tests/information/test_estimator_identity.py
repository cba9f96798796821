"""An estimator holds its definition (issue 20 sec. 3): its parameters are fixed once it is
made, equality and hashing are by type and parameters, and ``replace`` makes a variant."""

from __future__ import annotations

import copy
import pickle

import pytest

from predinfo_theory.information import KSG, Binned, Discrete, Gaussian, KozachenkoLeonenko

MADE = [KSG(k=5, theiler=2), KSG(algorithm=2), KozachenkoLeonenko(k=3), Binned.paper(),
        Binned(bins=10, miller_madow=True), Gaussian(drop_redundant=True),
        Discrete(miller_madow=True)]


@pytest.mark.parametrize("est", MADE, ids=repr)
def test_parameters_are_fixed_and_private_state_is_not(est):
    name = next(iter(est.params()))
    before = est.params()
    with pytest.raises(AttributeError, match="fixed once it is made"):
        setattr(est, name, getattr(est, name))
    with pytest.raises(AttributeError, match="fixed once it is made"):
        delattr(est, name)
    assert est.params() == before
    est._scratch = 1  # a private cache may still be kept
    assert est.params() == before and est == type(est)(**before)


@pytest.mark.parametrize("est", MADE, ids=repr)
def test_equality_hash_and_copies_follow_the_parameters(est):
    twin = type(est)(**est.params())
    assert twin == est and hash(twin) == hash(est) and twin is not est
    for other in (pickle.loads(pickle.dumps(est)), copy.copy(est), copy.deepcopy(est)):
        assert other == est
        with pytest.raises(AttributeError):
            setattr(other, next(iter(est.params())), None)


def test_replace_makes_a_validated_variant():
    est = KSG(k=4)
    five = est.replace(k=5)
    assert five == KSG(k=5) and est == KSG(k=4) and five != est
    assert {est, five, KSG(k=4)} == {est, five}
    with pytest.raises(ValueError, match="no parameter"):
        est.replace(neighbours=5)
    with pytest.raises(ValueError, match="k must be"):
        est.replace(k=0)
    assert Binned.paper().replace(bins=10).value_range == Binned.paper().value_range
