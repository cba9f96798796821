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
"""

from .check import CaseResult, EstimatorReport, check_estimator
from .exact import ExactCase, exact_cases, get_exact_case, register_exact_case
from .processes import LinearGaussian, TanhMap, ar_process

__all__ = ["CaseResult", "EstimatorReport", "ExactCase", "LinearGaussian", "TanhMap",
           "ar_process", "check_estimator", "exact_cases", "get_exact_case",
           "register_exact_case"]
