"""Conformance harness run over every MI estimator (architecture habit 8).

A new estimator's test is one line: add a ``Case`` to ``CASES``.  Each check takes a case
and asserts one property every estimator must have: units/base, shapes, determinism,
symmetry, invariance under a joint permutation of the samples, local values averaging to
the estimate, the Gaussian truth I = −½ log₂(1 − ρ²), i.i.d. → ~0, bad input → ValueError,
and ShortSeriesWarning carrying the estimate.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from predinfo_theory.information import KSG, Binned, Gaussian, ShortSeriesWarning

RHO = 0.6
TRUTH = -0.5 * math.log2(1 - RHO**2)  # 0.3219 bits for a bivariate normal, correlation rho


@dataclass(frozen=True)
class Case:
    id: str
    make: Callable
    n: int  # sample size of the statistical checks
    tol_truth: float  # bits; ~4-5 sd of the estimate at n (sd measured over 20-400 seeds)
    tol_zero: float  # bits; bound on the i.i.d. estimate (bias + ~5 sd)
    permutation_invariant: bool = True  # False for Theiler windows (time order matters)


CASES = [
    # plug-in, 20 bins over the data range, n = 2e4: sd 0.0063, bias -0.002 at rho = 0.6;
    # i.i.d. bias (m-1)^2 / (2 N ln 2) = 0.013 bits
    Case("binned", lambda: Binned(bins=20), 20000, 0.03, 0.02),
    # Miller-Madow: i.i.d. bias 0.0025, sd 0.0007; Gaussian-truth bias -0.009, sd 0.006
    Case("binned-mm", lambda: Binned(bins=20, miller_madow=True), 20000, 0.035, 0.006),
    # the paper's style: fixed range, 30 bins, clamped tails; i.i.d. bias 0.031 (sd 0.0014)
    Case("binned-range", lambda: Binned(bins=30, value_range=(-3, 3)), 20000, 0.05, 0.04),
    # covariance: sd 0.0134 at n = 2000 (unbiased to 1e-3); i.i.d. sd 0.0004
    Case("gaussian", Gaussian, 2000, 0.06, 0.004),
    # KSG k = 4: sd 0.021 at n = 2000, 0.014 at 4000; i.i.d. sd 0.010 at 4000
    Case("ksg", KSG, 4000, 0.07, 0.05),
    Case("ksg-theiler", lambda: KSG(k=3, theiler=2), 4000, 0.08, 0.06, False),
    # algorithm 2: sd 0.018 at n = 4000 (measured), i.i.d. bias ~ -0.003
    Case("ksg2", lambda: KSG(k=4, algorithm=2), 4000, 0.07, 0.05),
    # Euclidean norm within each variable (1-D here: the same as max-norm, other route)
    Case("ksg-euclidean", lambda: KSG(k=4, metric="euclidean"), 4000, 0.07, 0.05),
    Case("ksg2-euclidean-theiler", lambda: KSG(k=3, algorithm=2, metric="euclidean",
                                               theiler=1), 4000, 0.08, 0.06, False),
    # drop_redundant changes nothing on regular data
    Case("gaussian-drop", lambda: Gaussian(drop_redundant=True), 2000, 0.06, 0.004),
]


def _gauss_pair(n, seed, rho=RHO):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    return x, rho * x + math.sqrt(1 - rho**2) * rng.standard_normal(n)


def _quiet(fn, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ShortSeriesWarning)
        return fn(*args, **kw)


def check_units(case):
    est = case.make()
    x, y = _gauss_pair(case.n, 1)
    bits = est.estimate(x, y)
    assert isinstance(bits, float)
    assert est.estimate(x, y, base=math.e) == pytest.approx(bits * math.log(2), rel=1e-12)
    assert est.estimate(x, y, base=10) == pytest.approx(bits * math.log10(2), rel=1e-12)
    with pytest.raises(ValueError, match="base"):
        est.estimate(x, y, base=1)


def check_shapes(case):
    est = case.make()
    x, y = _gauss_pair(case.n, 2)
    assert est.estimate(x, y) == est.estimate(x[:, None], y[:, None])
    loc = est.local(x, y)
    assert loc.shape == (case.n,) and np.all(np.isfinite(loc))
    rng = np.random.default_rng(3)
    x2 = np.column_stack([x, rng.standard_normal(case.n)])  # (n, 2) against (n,)
    v = _quiet(est.estimate, x2, y)
    assert isinstance(v, float) and math.isfinite(v)
    assert _quiet(est.local, x2, y).shape == (case.n,)


def check_local_mean(case):
    est = case.make()
    x, y = _gauss_pair(case.n, 4)
    assert np.mean(est.local(x, y)) == pytest.approx(est.estimate(x, y), abs=1e-10)
    assert np.mean(est.local(x, y, base=math.e)) == pytest.approx(
        est.estimate(x, y, base=math.e), abs=1e-10)


def check_determinism(case):
    x, y = _gauss_pair(case.n, 5)
    assert case.make().estimate(x, y) == case.make().estimate(x.copy(), y.copy())


def check_symmetry(case):
    est = case.make()
    x, y = _gauss_pair(case.n, 6)
    assert est.estimate(x, y) == pytest.approx(est.estimate(y, x), abs=1e-10)


def check_permutation_invariance(case):
    if not case.permutation_invariant:
        pytest.skip("time order matters for this estimator (Theiler window)")
    est = case.make()
    x, y = _gauss_pair(case.n, 7)
    p = np.random.default_rng(8).permutation(case.n)
    assert est.estimate(x[p], y[p]) == pytest.approx(est.estimate(x, y), abs=1e-10)


def check_gaussian_truth(case):
    x, y = _gauss_pair(case.n, 9)
    assert case.make().estimate(x, y) == pytest.approx(TRUTH, abs=case.tol_truth)


def check_iid_zero(case):
    rng = np.random.default_rng(10)
    x, y = rng.standard_normal((2, case.n))
    assert abs(case.make().estimate(x, y)) < case.tol_zero


def check_bad_input(case):
    est = case.make()
    x, y = _gauss_pair(50, 11)
    bad = x.copy()
    bad[3] = np.nan
    for args, match in [((bad, y), "x must be finite"), ((x, np.append(y, 1.0)), "same"),
                        ((x[:1], y[:1]), "at least 2"), ((x, y[:-1]), "same number"),
                        ((np.zeros((50, 2, 2)), y), "shape"), (("ab", y), "numeric"),
                        ((x, [[np.inf]] * 50), "y must be finite")]:
        with pytest.raises(ValueError, match=match):
            est.estimate(*args)
        with pytest.raises(ValueError, match=match):
            est.local(*args)


def check_short_warning(case):
    est = case.make()
    x, y = _gauss_pair(12, 12)
    with pytest.warns(ShortSeriesWarning) as rec:
        value = est.estimate(x, y)
    w = rec[0].message
    assert isinstance(w, UserWarning) and w.estimate == value
    assert w.n_samples == 12 and w.min_samples > 12


CHECKS = [check_units, check_shapes, check_local_mean, check_determinism, check_symmetry,
          check_permutation_invariance, check_gaussian_truth, check_iid_zero, check_bad_input,
          check_short_warning]
