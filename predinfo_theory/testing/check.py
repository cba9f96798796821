"""check_estimator: bias, spread and convergence of an estimator against exact values.

Runs any estimator — one of :mod:`predinfo_theory.information`, or a third party's
callable — on samples of registered exact cases (:mod:`.exact`) at growing lengths and
reports, per case and length, the mean, bias, standard deviation and RMSE of the estimates,
the convergence exponent (slope of log RMSE against log n: −½ for an unbiased estimator
with √n errors, near 0 once a bias dominates) and a verdict: a case passes when
``|bias|`` ≤ ``tolerance`` at the largest length.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from .._rng import as_rng
from .._validation import check_base, check_int, check_memory, check_positive
from ..information import Estimator, ShortSeriesWarning
from .exact import ExactCase, exact_cases, get_exact_case

__all__ = ["CaseResult", "EstimatorReport", "check_estimator"]


@dataclass(frozen=True)
class CaseResult:
    """Estimates of one case at one length (values in bits)."""

    case: str
    n: int
    exact: float
    mean: float
    bias: float
    sd: float
    rmse: float
    estimates: tuple[float, ...]


@dataclass(frozen=True)
class EstimatorReport:
    """Result of :func:`check_estimator` (values in bits).

    Attributes
    ----------
    estimator : str
        Its repr (or the ``name`` given).
    tolerance : float
        Largest ``|bias|`` (bits) at the largest length for a case to pass.
    rows : tuple of CaseResult
        One per (case, length), cases in order, lengths increasing.
    convergence : tuple of (case, exponent)
        Least-squares slope of log RMSE against log n per case.
    failures : tuple of str
        Cases whose ``|bias|`` at the largest length exceeds the tolerance.
    """

    estimator: str
    tolerance: float
    lengths: tuple[int, ...]
    n_repeats: int
    rows: tuple[CaseResult, ...]
    convergence: tuple[tuple[str, float], ...]
    failures: tuple[str, ...]

    @property
    def passed(self) -> bool:
        """True when every case's ``|bias|`` at the largest length is within the tolerance."""
        return not self.failures

    def row(self, case: str, n: int | None = None) -> CaseResult:
        """The row of a case at length n (default: the largest length).

        Raises
        ------
        ValueError
            ``case`` not a case of the report or ``n`` not one of its lengths.
        """
        if not isinstance(case, str):
            raise ValueError(f"case must be a case name (str), got {case!r}")
        n = self.lengths[-1] if n is None else check_int("n", n, minimum=1)
        for r in self.rows:
            if r.case == case and r.n == n:
                return r
        raise ValueError(f"case must be one of the report's cases at n in {self.lengths}, "
                         f"got {case!r}, n = {n}")

    def table(self) -> str:
        """A plain-text table: one line per case at the largest length."""
        conv = dict(self.convergence)
        lines = [f"{self.estimator}: tolerance {self.tolerance:g} bits on |bias| at "
                 f"n = {self.lengths[-1]} ({self.n_repeats} repeats) -> "
                 f"{'PASS' if self.passed else 'FAIL'}",
                 f"{'case':44s} {'exact':>8s} {'bias':>8s} {'sd':>7s} {'rmse':>7s} "
                 f"{'slope':>6s}"]
        for r in self.rows:
            if r.n == self.lengths[-1]:
                flag = "" if r.case not in self.failures else "  FAIL"
                lines.append(f"{r.case:44s} {r.exact:8.4f} {r.bias:+8.4f} {r.sd:7.4f} "
                             f"{r.rmse:7.4f} {conv[r.case]:+6.2f}{flag}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.table()


_ENTROPIES = ("entropy", "cond_entropy")
#: the queries an exact case can pose (:attr:`ExactCase.kind`)
_KINDS = (*_ENTROPIES, "mi", "cmi")
#: bytes per repeat kept while a case runs (its child stream and its estimate)
_REPEAT_BYTES = 1024
#: bytes per embedded sample and block column (the simulated series, its blocks, copies)
_SAMPLE_BYTES = 64


def _check_kinds(kinds) -> tuple[str, ...]:
    kinds = (kinds,) if isinstance(kinds, str) else kinds
    if not isinstance(kinds, Iterable) or not (kinds := tuple(kinds)) or any(
            not isinstance(k, str) or k not in _KINDS for k in kinds):
        raise ValueError(f"kinds must be a non-empty tuple of queries from {_KINDS}, got "
                         f"{kinds!r}")
    return kinds


def _check_lengths(lengths) -> tuple[int, ...]:
    if isinstance(lengths, (str, bytes)) or not isinstance(lengths, Iterable):
        raise ValueError(f"lengths must be an iterable of integers, got {lengths!r}")
    lengths = tuple(check_int("lengths", n, minimum=10) for n in lengths)
    if not lengths or any(b <= a for a, b in zip(lengths, lengths[1:], strict=False)):
        raise ValueError(f"lengths must be non-empty and increasing, got {lengths}")
    return lengths


def _resolve_cases(cases, kinds) -> list[ExactCase]:
    if cases is None:
        return [c for c in exact_cases() if c.kind in kinds]
    if isinstance(cases, (str, ExactCase)):
        cases = [cases]
    if not isinstance(cases, Iterable):
        raise ValueError(f"cases must be None, an ExactCase, a case name or an iterable of "
                         f"them, got {cases!r}")
    out = []
    for c in cases:
        try:
            case = get_exact_case(c) if isinstance(c, str) else c
        except ValueError as exc:
            raise ValueError(f"cases must name registered cases, got {c!r} ({exc})") from None
        if not isinstance(case, ExactCase):
            raise ValueError(f"cases must hold ExactCase objects or names, got {c!r}")
        if case.kind not in kinds:
            raise ValueError(f"cases must be of a kind the estimator supports {kinds}, got "
                             f"{case.name!r} ({case.kind})")
        out.append(case)
    if not out:
        raise ValueError("cases must select at least one exact case, got none")
    return out


def _runner(estimator, estimator_base) -> tuple[Callable, tuple[str, ...], str]:
    if isinstance(estimator, Estimator):
        def run(kind, blocks):
            prepared = [estimator._prepare(f"block {i}", b) for i, b in enumerate(blocks)]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ShortSeriesWarning)
                return estimator.query(kind, prepared, base=2)
        kinds = estimator.kinds if estimator.differential else tuple(
            k for k in estimator.kinds if k not in _ENTROPIES)  # exact values are differential
        return run, kinds, repr(estimator)
    if callable(estimator):
        scale = math.log(estimator_base) / math.log(2)

        def run(kind, blocks):
            return float(estimator(*blocks)) * scale
        return run, None, getattr(estimator, "__name__", repr(estimator))
    raise ValueError(f"estimator must be an Estimator or a callable, got {estimator!r}")


def check_estimator(estimator, cases=None, *, lengths: Iterable[int] = (500, 1000, 2000),
                    n_repeats: int = 5, tolerance: float = 0.05, rng=0,
                    estimator_base: float = 2, kinds=("mi",),
                    name: str | None = None) -> EstimatorReport:
    """Run an estimator on exact cases and report bias, spread and convergence.

    Parameters
    ----------
    estimator : Estimator or callable
        One of ours (its supported kinds select the default cases), or a callable taking
        the sample blocks of a case, e.g. ``f(x, y)`` for MI with x (n, dx), y (n, dy)
        (``f(x, y, z)`` for conditional MI, ``f(x)`` for entropy) and returning a float in
        units of ``estimator_base``.
    cases : None, ExactCase, name or iterable of them
        Default: every registered case of a supported kind (for a callable: of ``kinds``).
    lengths : iterable of int
        Sample sizes n (embedded samples), increasing, each >= 10.
    n_repeats : int, default 5
        Independent samples per length (>= 2).
    tolerance : float, default 0.05
        Largest ``|bias|`` in bits at the largest length for a case to pass.
    rng : seed, default 0
        Case i, length j, repeat r uses the child stream spawn order (i, j, r): the same
        numbers whatever the cases' order of evaluation.
    estimator_base : float, default 2
        Unit of a callable's return value (``math.e`` for scikit-learn's nats).
    kinds : tuple of str, default ("mi",)
        The queries a callable answers (ignored for our estimators).
    name : str, optional
        Label of the estimator in the report.

    Returns
    -------
    EstimatorReport

    Examples
    --------
    scikit-learn's KSG (``mutual_info_regression``, nats, k = 3, with its small added
    noise) and ours side by side on the one-dimensional MI cases (the paper's map in three
    regimes and Gaussian AR processes; ``max_dim=1`` keeps cases sklearn can take):

    >>> import math
    >>> from sklearn.feature_selection import mutual_info_regression
    >>> from predinfo_theory.information import KSG
    >>> from predinfo_theory.testing import check_estimator, exact_cases
    >>> cases = exact_cases(kind="mi", max_dim=1)
    >>> def sk(x, y):
    ...     return mutual_info_regression(x, y[:, 0], n_neighbors=3, random_state=0)[0]
    >>> a = check_estimator(sk, cases, lengths=(250, 1000), n_repeats=3,
    ...                     estimator_base=math.e, name="sklearn")
    >>> b = check_estimator(KSG(k=3), cases, lengths=(250, 1000), n_repeats=3)
    >>> a.passed, b.passed
    (True, True)
    >>> print(b.table())  # doctest: +SKIP
    """
    lengths = _check_lengths(lengths)
    n_repeats = check_int("n_repeats", n_repeats, minimum=2)
    tolerance = check_positive("tolerance", tolerance)
    check_base(estimator_base, "estimator_base")
    kinds = _check_kinds(kinds)
    if name is not None and (not isinstance(name, str) or not name.strip()):
        raise ValueError(f"name must be a non-empty string or None, got {name!r}")
    run, own_kinds, label = _runner(estimator, estimator_base)
    chosen = _resolve_cases(cases, own_kinds or kinds)
    check_memory("n_repeats", float(n_repeats) * _REPEAT_BYTES,
                 alternative="fewer repeats (the spread converges as 1/sqrt(n_repeats))")
    width = max(sum(case.dims) for case in chosen)
    check_memory("lengths", float(lengths[-1]) * width * _SAMPLE_BYTES,
                 alternative="shorter lengths")
    root = as_rng(rng)
    streams = root.spawn(len(chosen))
    rows, conv, failures = [], [], []
    for case, stream in zip(chosen, streams, strict=True):
        exact = case.exact_bits
        per_len = stream.spawn(len(lengths))
        rmses = []
        for n, s in zip(lengths, per_len, strict=True):
            est = np.array([run(case.kind, case.sample(n, rng=g)) for g in s.spawn(n_repeats)])
            mean = float(est.mean())
            rmse = float(np.sqrt(np.mean((est - exact) ** 2)))
            rows.append(CaseResult(case.name, n, exact, mean, mean - exact,
                                   float(est.std(ddof=1)), rmse, tuple(map(float, est))))
            rmses.append(max(rmse, 1e-300))
        slope = (float(np.polyfit(np.log(lengths), np.log(rmses), 1)[0])
                 if len(lengths) > 1 else math.nan)
        conv.append((case.name, slope))
        if abs(rows[-1].bias) > tolerance:
            failures.append(case.name)
    return EstimatorReport(name or label, tolerance, lengths, n_repeats, tuple(rows),
                           tuple(conv), tuple(failures))
