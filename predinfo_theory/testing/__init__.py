"""Public test kit: exact ground truth for information estimators.

The transfer operator gives the exact information of a nonlinear, bimodal stationary
process (the paper's map); linear Gaussian processes give closed forms.  This package
exposes them for testing any estimator, ours or a third party's:

* :func:`check_estimator` runs an estimator on samples of registered exact cases at
  growing lengths and returns an :class:`EstimatorReport` (bias, spread, convergence,
  pass/fail against a stated tolerance);
* :class:`ExactCase`, :func:`register_exact_case`, :func:`exact_cases`,
  :func:`get_exact_case`: the registry of exact cases;
* :class:`TanhMap`, :class:`LinearGaussian`, :func:`ar_process`: the processes;
* :mod:`predinfo_theory.testing.strategies`: hypothesis strategies (needs hypothesis).

Re-exports the public names only.  May import: numpy, scipy, hypothesis (strategies only),
:mod:`predinfo_theory.information`, :mod:`predinfo_theory.transfer`,
:mod:`predinfo_theory.simulate`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.exceptions`,
:mod:`predinfo_theory.coupled_loop` (its exact transfer-entropy cases).

Example: scikit-learn's ``mutual_info_regression`` (KSG algorithm 1, k = 3, nats) and
our ``KSG(k=3)`` side by side on the one-dimensional MI cases (the documented example of
:func:`check_estimator`; lengths 250 and 1000, 3 repeats, seed 0).  Both pass a 0.05-bit
tolerance on ``|bias|`` at n = 1000; they agree to ~1e-4 bits (sklearn rescales the variables
and adds 1e-10 noise, otherwise it is the same estimator)::

    case                           exact     bias (sklearn / ours)      sd     slope
    tanh-map/unimodal/mi          0.1946    +0.0104 / +0.0104          0.043   -0.76
    tanh-map/near-bifurcation/mi  1.0313    +0.0069 / +0.0070          0.059   -0.78
    tanh-map/bimodal/mi           1.1906    -0.0245 / -0.0246          0.068   -1.02
    gaussian/ar1(0.8)/mi          0.7370    -0.0345 / -0.0344          0.023   -0.59
    gaussian/ar2(0.5,0.3)/pi(1,1) 0.5149    -0.0227 / -0.0225          0.075   +0.21

The Gaussian estimator passes the Gaussian cases and fails the bimodal map (its MI is
+0.10 bits too high there, the entropy of the bimodal density +0.27 bits): the exact
non-Gaussian cases are what catch it.
"""

from .check import check_estimator
from .exact import ExactCase, exact_cases, get_exact_case, register_exact_case
from .processes import LinearGaussian, TanhMap, ar_process
from .report import CaseResult, EstimatorReport

__all__ = ["CaseResult", "EstimatorReport", "ExactCase", "LinearGaussian", "TanhMap",
           "ar_process", "check_estimator", "exact_cases", "get_exact_case",
           "register_exact_case"]
