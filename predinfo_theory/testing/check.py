"""check_estimator: bias, its uncertainty and convergence of an estimator on exact cases.

Runs any estimator — one of :mod:`predinfo_theory.information`, or a third party's
callable — on samples of registered exact cases (:mod:`.exact`) at growing lengths and
reports, per case and length, the mean, bias, standard deviation, standard error,
confidence interval and RMSE of the estimates, the convergence exponent (slope of log RMSE
against log n: −½ for an unbiased estimator with √n errors, near 0 once a bias dominates)
and a three-way verdict at the largest length (:mod:`.report`): ``"pass"`` (interval inside
[−τ, τ]), ``"biased"`` (entirely outside) or ``"inconclusive"`` (too noisy to tell).  The
repeats at the largest length are sized sequentially until the verdict is resolved or
``max_repeats`` is reached.

May import: numpy, scipy, :mod:`predinfo_theory._rng`, :mod:`predinfo_theory._units`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.information`, :mod:`.exact`,
:mod:`.report`.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Iterable

import numpy as np

from .._rng import as_rng
from .._units import check_base
from .._validation import check_int, check_memory, check_positive, check_range
from ..information import Estimator, ShortSeriesWarning
from .exact import ExactCase, exact_cases, get_exact_case
from .report import CaseResult, EstimatorReport, bias_interval, verdict_of

__all__ = ["check_estimator"]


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
            prepared = [estimator.prepare(f"block {i}", b) for i, b in enumerate(blocks)]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ShortSeriesWarning)
                return estimator.query(kind, prepared, base=2)
        kinds = estimator.kinds if estimator.differential else tuple(
            k for k in estimator.kinds if k not in _ENTROPIES)  # exact values are differential
        return run, kinds, repr(estimator)
    if callable(estimator):
        scale = math.log(estimator_base) / math.log(2)

        def run(kind, blocks):
            value = np.asarray(estimator(*blocks))
            if value.size != 1:
                raise ValueError(
                    f"estimator must return one number per call, got shape {value.shape} on "
                    f"blocks of widths {[b.shape[1] for b in blocks]} (e.g. sklearn's "
                    f"mutual_info_regression gives one MI per column of x: declare "
                    f"max_dim=1 instead of wrapping it)")
            return float(value.reshape(())) * scale
        return run, None, getattr(estimator, "__name__", repr(estimator))
    raise ValueError(f"estimator must be an Estimator or a callable, got {estimator!r}")


def _max_dim(max_dim, estimator) -> int | None:
    if max_dim is None:
        max_dim = getattr(estimator, "max_dim", None)
        if max_dim is None:
            return None
        return check_int("max_dim (the estimator's attribute)", max_dim, minimum=1)
    return check_int("max_dim", max_dim, minimum=1)


def _looks(n_repeats: int, max_repeats: int) -> list[int]:
    """Repeat counts at which the largest length is judged: R0, 2 R0, 4 R0, ..., max."""
    out = [n_repeats]
    while out[-1] < max_repeats:
        out.append(min(2 * out[-1], max_repeats))
    return out


def _row(case, n, est, level, tolerance) -> CaseResult:
    exact = case.exact_bits
    bias, sd, se, half = bias_interval(est, exact, level)
    ci = (bias - half, bias + half)
    return CaseResult(case.name, n, exact, float(est.mean()), bias, sd,
                      float(np.sqrt(np.mean((est - exact) ** 2))), tuple(map(float, est)),
                      se, ci, level, verdict_of(*ci, tolerance))


def check_estimator(estimator, cases=None, *, lengths: Iterable[int] = (1000, 4000),
                    n_repeats: int = 10, max_repeats: int = 80, tolerance: float = 0.025,
                    confidence: float = 0.95, max_dim: int | None = None, rng=0,
                    estimator_base: float = 2, kinds=("mi",),
                    name: str | None = None) -> EstimatorReport:
    """Run an estimator on exact cases; report its bias with standard error and verdict.

    Parameters
    ----------
    estimator : Estimator or callable
        One of ours (its supported kinds select the default cases), or a callable taking
        the sample blocks of a case, e.g. ``f(x, y)`` for MI with x (n, dx), y (n, dy)
        (``f(x, y, z)`` for conditional MI, ``f(x)`` for entropy) and returning one float in
        units of ``estimator_base``.  It may declare the widest block it accepts in an
        attribute ``max_dim``.
    cases : None, ExactCase, name or iterable of them
        Default: every registered case of a supported kind (for a callable: of ``kinds``).
    lengths : iterable of int, default (1000, 4000)
        Sample sizes n (embedded samples), increasing, each >= 10.
    n_repeats : int, default 10
        Independent samples at the smaller lengths and at the first look at the largest
        (>= 2).
    max_repeats : int, default 80
        Most samples at the largest length, ``>= 2`` and at least ``n_repeats``.  Repeats
        are doubled from ``n_repeats`` (10, 20, 40, 80) until the case's verdict is
        resolved.
    tolerance : float, default 0.025
        Half-width τ (bits) of the band [−τ, τ] the bias at the largest length is tested
        against.
    confidence : float, default 0.95
        Overall two-sided confidence of each case's verdict, ``in (0, 1)``.  With L looks of
        the sequential sizing each look uses ``1 − (1 − confidence) / L`` (Bonferroni),
        so the chance of a wrong "pass" or "biased" stays below ``1 − confidence``.
    max_dim : int, optional
        Widest block the estimator accepts, ``>= 1``; cases with wider blocks are skipped with a
        message in ``report.skipped``.  Default: the estimator's ``max_dim`` attribute, or
        no limit.
    rng : seed, default 0
        Case i, length j, repeat r uses the child stream spawn order (i, j, r): the same
        numbers whatever the cases' order of evaluation or the sizing's batches.
    estimator_base : float, default 2
        Unit of a callable's return value (``math.e`` for scikit-learn's nats).
    kinds : tuple of str, default ("mi",)
        The queries a callable answers (ignored for our estimators).
    name : str, optional
        Label of the estimator in the report.

    Returns
    -------
    EstimatorReport
        Per case and length a :class:`CaseResult` (bias, SE, interval, verdict); the
        report's ``verdict`` is ``"biased"`` if any case is, else ``"inconclusive"`` if
        any case is too noisy to tell at ``max_repeats``, else ``"pass"``.

    Raises
    ------
    ValueError
        A bad argument (named), or no case left once those wider than ``max_dim`` are
        skipped.

    Notes
    -----
    Bias b = mean − exact over R estimates, SE = sd / √R, interval b ± t_{R−1} SE.  The
    verdict is "pass" when the interval lies inside [−τ, τ], "biased" when it lies entirely
    outside and "inconclusive" otherwise (:mod:`predinfo_theory.testing.report`).  The
    sizing stops at the first look that resolves the verdict; a case whose bias is close
    to ±τ stays inconclusive at ``max_repeats``, and the table says how many repeats would
    resolve it.

    Examples
    --------
    scikit-learn's KSG (``mutual_info_regression``, nats, k = 3, with its small added
    noise) declares that it takes one-dimensional x and y (it returns one MI per column of
    x), so the cases with wider blocks are skipped, not truncated:

    >>> import math
    >>> from sklearn.feature_selection import mutual_info_regression
    >>> from predinfo_theory.testing import check_estimator
    >>> def sk(x, y):
    ...     return mutual_info_regression(x, y.ravel(), n_neighbors=3, random_state=0)[0]
    >>> sk.max_dim = 1
    >>> rep = check_estimator(sk, estimator_base=math.e, name="sklearn")  # doctest: +SKIP
    >>> rep.verdict, len(rep.skipped)  # doctest: +SKIP
    ('pass', 8)
    """
    lengths = _check_lengths(lengths)
    n_repeats = check_int("n_repeats", n_repeats, minimum=2)
    check_memory("n_repeats", float(n_repeats) * _REPEAT_BYTES,
                 alternative="fewer repeats (the spread converges as 1/sqrt(n_repeats))")
    max_repeats = check_int("max_repeats", max_repeats, minimum=n_repeats)
    check_memory("max_repeats", float(max_repeats) * _REPEAT_BYTES,
                 alternative="fewer repeats (the SE converges as 1/sqrt(max_repeats))")
    tolerance = check_positive("tolerance", tolerance)
    confidence = check_range("confidence", confidence, 0.0, 1.0, closed=(False, False))
    check_base(estimator_base, "estimator_base")
    kinds = _check_kinds(kinds)
    if name is not None and (not isinstance(name, str) or not name.strip()):
        raise ValueError(f"name must be a non-empty string or None, got {name!r}")
    run, own_kinds, label = _runner(estimator, estimator_base)
    widest = _max_dim(max_dim, estimator)
    chosen = _resolve_cases(cases, own_kinds or kinds)
    skipped = tuple((c.name, f"blocks of widths {c.dims}, the estimator takes at most "
                             f"{widest}") for c in chosen
                    if widest is not None and max(c.dims) > widest)
    if skipped:
        chosen = [c for c in chosen if max(c.dims) <= widest]
        if not chosen:
            raise ValueError(f"max_dim must leave at least one case, got {widest} (every "
                             f"chosen case has wider blocks: {[s[0] for s in skipped]})")
    width = max(sum(case.dims) for case in chosen)
    check_memory("lengths", float(lengths[-1]) * width * _SAMPLE_BYTES,
                 alternative="shorter lengths")
    looks = _looks(n_repeats, max_repeats)
    level = 1.0 - (1.0 - confidence) / len(looks)
    streams = as_rng(rng).spawn(len(chosen))
    rows, conv, failures, unresolved = [], [], [], []
    for case, stream in zip(chosen, streams, strict=True):
        per_len = stream.spawn(len(lengths))
        rmses = []
        for j, (n, s) in enumerate(zip(lengths, per_len, strict=True)):
            last = j == len(lengths) - 1
            est = np.empty(0)
            for size in (looks if last else [n_repeats]):
                more = [run(case.kind, case.sample(n, rng=g)) for g in s.spawn(size - est.size)]
                est = np.concatenate([est, more])
                row = _row(case, n, est, level if last else confidence, tolerance)
                if row.verdict != "inconclusive":
                    break
            rows.append(row)
            rmses.append(max(row.rmse, 1e-300))
        slope = (float(np.polyfit(np.log(lengths), np.log(rmses), 1)[0])
                 if len(lengths) > 1 else math.nan)
        conv.append((case.name, slope))
        if rows[-1].verdict == "biased":
            failures.append(case.name)
        elif rows[-1].verdict == "inconclusive":
            unresolved.append(case.name)
    return EstimatorReport(name or label, tolerance, lengths, n_repeats, tuple(rows),
                           tuple(conv), tuple(failures), tuple(unresolved), skipped,
                           confidence, max_repeats)
