"""The public exception module (issue 20 section 3, issue 22): one home, old paths kept."""

import warnings

import numpy as np
import pytest

import predinfo_theory as P
from predinfo_theory import exceptions


def test_exceptions_are_public_and_the_old_paths_are_the_same_classes():
    from predinfo_theory._validation import WorkTooLargeError as old
    from predinfo_theory.information import ShortSeriesWarning as old_warning

    assert P.WorkTooLargeError is exceptions.WorkTooLargeError is old
    assert P.ShortSeriesWarning is exceptions.ShortSeriesWarning is old_warning
    assert P.DegenerateCovarianceWarning is exceptions.DegenerateCovarianceWarning
    assert issubclass(P.WorkTooLargeError, ValueError)
    assert issubclass(P.WorkTooLargeError, MemoryError)
    assert set(exceptions.__all__) <= set(dir(P))


@pytest.mark.parametrize("call, name", [
    (lambda: P.permutation_test(np.arange(50.0), np.arange(50.0) % 7, "gaussian", 10**12,
                                rng=1), "n_permutations"),
    (lambda: P.MutualInformation().significance(np.arange(50.0), np.arange(50.0) % 7,
                                                "gaussian", 10**12, rng=1), "n_permutations"),
    (lambda: P.ActiveInformationStorage(k=10**9), "k"),
    (lambda: P.TransferEntropy(k=1, l=10**9), "l"),
    (lambda: P.PredictiveInformation(past=10**9), "past"),
    (lambda: P.EntropyRate(k=10**12), "k"),
])
def test_work_is_sized_up_front(call, name):
    # finding 5: a MemoryError after 8-20 s (or growth to the memory cap) before
    with pytest.raises(P.WorkTooLargeError, match=name):
        call()


def test_large_but_feasible_history_is_still_refused_only_by_the_series():
    with pytest.raises(ValueError, match="series"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        P.ActiveInformationStorage(k=1000).estimate(np.arange(50.0), "gaussian")
