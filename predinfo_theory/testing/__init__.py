"""Public test kit: exact ground truth for information estimators.

The transfer operator gives the exact information of a nonlinear, bimodal stationary
process (the paper's map); linear Gaussian processes give closed forms.  This package
exposes them for testing any estimator, ours or a third party's:

* :func:`check_estimator` runs an estimator on samples of registered exact cases at
  growing lengths and returns an :class:`EstimatorReport`: per case the bias with its
  standard error and confidence interval, the spread, the convergence exponent and a
  verdict against a stated tolerance, ``"pass"``, ``"biased"`` or ``"inconclusive"`` (too
  noisy to tell at the most repeats allowed); cases wider than the estimator declares it
  takes (``max_dim``) are skipped with a message;
* :class:`ExactCase`, :func:`register_exact_case`, :func:`exact_cases`,
  :func:`get_exact_case`: the registry of exact cases;
* :class:`TanhMap`, :class:`LinearGaussian`, :func:`ar_process`: the processes;
* :mod:`predinfo_theory.testing.strategies`: hypothesis strategies (needs hypothesis).

Re-exports the public names only.  May import: numpy, scipy, hypothesis (strategies only),
:mod:`predinfo_theory.information`, :mod:`predinfo_theory.transfer`,
:mod:`predinfo_theory.simulate`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.exceptions`,
:mod:`predinfo_theory.coupled_loop` (its exact transfer-entropy cases).

Example: scikit-learn's ``mutual_info_regression`` (KSG algorithm 1, k = 3, nats, one MI
per column of x, so declared ``max_dim = 1``) at the defaults of :func:`check_estimator`
(lengths 1000 and 4000, 10 to 80 repeats, tolerance 0.025 bit, 95 % intervals, seed 0;
the documented example there).  It passes the five one-dimensional MI cases, the eight
wider ones are skipped with a message; the library's ``KSG()`` (k = 4) passes all 22 MI and
CMI cases, and the same KSG plus 0.03 bit is reported ``"biased"`` (11 cases biased, 11 too
noisy to tell at 80 repeats, none passing)::

    case                             exact     bias      se            interval    R  verdict
    tanh-map/unimodal/mi            0.1946  +0.0061  0.0047 [ -0.0069, +0.0191]   20  pass
    tanh-map/near-bifurcation/mi    1.0313  +0.0053  0.0062 [ -0.0117, +0.0223]   20  pass
    tanh-map/bimodal/mi             1.1906  -0.0119  0.0046 [ -0.0240, +0.0001]   40  pass
    gaussian/ar1(0.8)/mi            0.7370  -0.0017  0.0047 [ -0.0141, +0.0106]   40  pass
    gaussian/ar2(0.5,0.3)/pi(1,1)   0.5149  -0.0000  0.0055 [ -0.0144, +0.0144]   40  pass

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
