"""The one BLAS thread limiter (issue 20 §4): ``predinfo_theory._threads.one_thread``."""

import contextlib

import pytest

from predinfo_theory._threads import LARGE, one_thread

threadpoolctl = pytest.importorskip("threadpoolctl")


def _blas_threads():
    return [i["num_threads"] for i in threadpoolctl.threadpool_info()
            if i["user_api"] == "blas"]


def test_limits_blas_to_one_thread_and_restores():
    import numpy  # noqa: F401  (loads numpy's BLAS)
    import scipy.linalg  # noqa: F401  (and scipy's)

    before = _blas_threads()
    with one_thread():
        assert all(n == 1 for n in _blas_threads())
    with one_thread(LARGE - 1):
        assert all(n == 1 for n in _blas_threads())
    assert _blas_threads() == before


def test_large_problems_keep_their_threads():
    assert isinstance(one_thread(LARGE), contextlib.nullcontext)
    before = _blas_threads()
    with one_thread(LARGE):
        assert _blas_threads() == before
