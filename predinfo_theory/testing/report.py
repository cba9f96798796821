"""The verdict of :func:`.check_estimator`: bias with its standard error and interval.

One case at one length gives R independent estimates e_1..e_R of a quantity with exact
value v.  The bias is b = mean(e) − v, its standard error SE = s / √R (s the sample standard
deviation, ddof = 1), and its confidence interval b ± t_{R−1}(1 − α/2) SE (Student t).
Against a tolerance τ (bits) the verdict is

* ``"pass"`` when the interval lies inside [−τ, τ] (|bias| < τ at that confidence: an
  equivalence test),
* ``"biased"`` when it lies entirely outside, above τ or below −τ (|bias| > τ),
* ``"inconclusive"`` otherwise: the interval straddles ±τ, too noisy to tell.

May import: numpy, scipy.stats, :mod:`predinfo_theory._validation`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from .._validation import check_int

__all__ = ["CaseResult", "EstimatorReport"]

#: the verdicts of one case (and of a report: the worst of its cases, in this order)
VERDICTS = ("pass", "inconclusive", "biased")


def bias_interval(estimates: np.ndarray, exact: float, level: float
                  ) -> tuple[float, float, float, float]:
    """Bias of R >= 2 estimates with its standard error and confidence half-width.

    Parameters
    ----------
    estimates : ndarray of shape (R,)
        The estimates (bits).
    exact : float
        The exact value (bits).
    level : float
        Two-sided confidence of the interval, in (0, 1).

    Returns
    -------
    bias, sd, se, half : float
        mean − exact, the sample standard deviation (ddof = 1), sd / √R and the Student-t
        half-width t_{R−1}(½ + ½ level) · SE of the interval bias ± half.
    """
    r = estimates.size
    bias = float(estimates.mean()) - exact
    sd = float(estimates.std(ddof=1))
    se = sd / math.sqrt(r)
    half = float(stats.t.ppf(0.5 + 0.5 * level, r - 1)) * se
    return bias, sd, se, half


def verdict_of(low: float, high: float, tolerance: float) -> str:
    """Verdict of a bias interval [low, high] against the band [−τ, τ].

    Parameters
    ----------
    low, high : float
        The interval's ends (bits).
    tolerance : float
        τ (bits), > 0.

    Returns
    -------
    str
        ``"pass"`` if [low, high] ⊂ [−τ, τ] (closed), ``"biased"`` if disjoint from it,
        else ``"inconclusive"``.
    """
    if -tolerance <= low and high <= tolerance:
        return "pass"
    if low > tolerance or high < -tolerance:
        return "biased"
    return "inconclusive"


def repeats_to_resolve(bias: float, sd: float, tolerance: float, level: float) -> float:
    """Repeats at which an interval around ``bias`` would clear the nearer edge ±τ.

    Parameters
    ----------
    bias, sd : float
        The estimated bias and the spread of one estimate (bits).
    tolerance : float
        τ (bits).
    level : float
        Two-sided confidence of the interval, in (0, 1).

    Returns
    -------
    float
        ⌈(z sd / | |bias| − τ |)²⌉ with z the normal quantile of ``level`` (the normal
        approximation, an estimate: the bias and sd are themselves estimated); ``inf``
        when the bias sits on the band's edge.
    """
    gap = abs(abs(bias) - tolerance)
    if gap == 0:
        return math.inf
    z = float(stats.norm.ppf(0.5 + 0.5 * level))
    return float(math.ceil((z * sd / gap) ** 2))


@dataclass(frozen=True)
class CaseResult:
    """Estimates of one case at one length (values in bits).

    Attributes
    ----------
    case : str
    n : int
        Embedded samples per estimate.
    exact, mean, bias, sd, rmse : float
        Exact value, mean of the estimates, mean − exact, sample standard deviation
        (ddof = 1), root-mean-square error.
    estimates : tuple of float
        The R estimates (R = ``len(estimates)``).
    se : float
        Standard error of the bias, sd / √R.
    ci : (float, float)
        Confidence interval of the bias at ``level``.
    level : float
        Two-sided confidence of ``ci`` (the report's ``confidence``, divided among the
        looks of the sequential sizing at the largest length).
    verdict : str
        ``"pass"``, ``"biased"`` or ``"inconclusive"`` against the report's tolerance.
    """

    case: str
    n: int
    exact: float
    mean: float
    bias: float
    sd: float
    rmse: float
    estimates: tuple[float, ...]
    se: float = math.nan
    ci: tuple[float, float] = (math.nan, math.nan)
    level: float = math.nan
    verdict: str = "inconclusive"

    @property
    def n_repeats(self) -> int:
        """Number of estimates R."""
        return len(self.estimates)


@dataclass(frozen=True)
class EstimatorReport:
    """Result of :func:`check_estimator` (values in bits).

    Attributes
    ----------
    estimator : str
        Its repr (or the ``name`` given).
    tolerance : float
        Band [−τ, τ] (bits) the bias at the largest length is tested against.
    lengths : tuple of int
    n_repeats : int
        Repeats at the smaller lengths and the first look at the largest.
    rows : tuple of CaseResult
        One per (case, length), cases in order, lengths increasing.
    convergence : tuple of (case, exponent)
        Least-squares slope of log RMSE against log n per case.
    failures : tuple of str
        Cases whose verdict at the largest length is ``"biased"``.
    inconclusive : tuple of str
        Cases too noisy to tell at ``max_repeats`` (interval straddling ±τ).
    skipped : tuple of (case, reason)
        Cases not run (blocks wider than the estimator's ``max_dim``).
    confidence : float
        Overall confidence of the verdicts (each look of the sizing gets its share).
    max_repeats : int
        Most repeats a case was allowed at the largest length.
    """

    estimator: str
    tolerance: float
    lengths: tuple[int, ...]
    n_repeats: int
    rows: tuple[CaseResult, ...]
    convergence: tuple[tuple[str, float], ...]
    failures: tuple[str, ...]
    inconclusive: tuple[str, ...] = ()
    skipped: tuple[tuple[str, str], ...] = ()
    confidence: float = 0.95
    max_repeats: int = 0

    @property
    def verdict(self) -> str:
        """"biased" if any case is biased, else "inconclusive" if any is, else "pass"."""
        if self.failures:
            return "biased"
        return "inconclusive" if self.inconclusive else "pass"

    @property
    def passed(self) -> bool:
        """True when every case run passed (its interval inside [−τ, τ])."""
        return self.verdict == "pass"

    def row(self, case: str, n: int | None = None) -> CaseResult:
        """The row of a case at length n (default: the largest length).

        Parameters
        ----------
        case : str
            A case name of the report.
        n : int, optional
            One of the report's lengths; default the largest.

        Returns
        -------
        CaseResult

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
        """A plain-text table: one line per case at the largest length, then notes."""
        conv = dict(self.convergence)
        n = self.lengths[-1]
        lines = [f"{self.estimator}: bias within +-{self.tolerance:g} bits at n = {n} "
                 f"({self.confidence:.0%} intervals; {self.n_repeats} to "
                 f"{self.max_repeats} repeats) -> {self.verdict.upper()}",
                 f"{'case':40s} {'exact':>7s} {'bias':>8s} {'se':>7s} {'interval':>19s} "
                 f"{'R':>4s} {'slope':>6s}  verdict"]
        notes = []
        for r in self.rows:
            if r.n != n:
                continue
            lo, hi = r.ci
            lines.append(f"{r.case:40s} {r.exact:7.4f} {r.bias:+8.4f} {r.se:7.4f} "
                         f"[{lo:+8.4f},{hi:+8.4f}] {r.n_repeats:4d} {conv[r.case]:+6.2f}  "
                         f"{r.verdict}")
            if r.verdict == "inconclusive":
                need = repeats_to_resolve(r.bias, r.sd, self.tolerance, r.level)
                more = (f"about {need:.0f} repeats would resolve it" if math.isfinite(need)
                        else "the bias sits on the tolerance")
                notes.append(f"  {r.case}: too noisy to tell at {r.n_repeats} repeats "
                             f"(bias {r.bias:+.4f} +- {r.se:.4f} SE straddles "
                             f"+-{self.tolerance:g}); {more}")
        for case, why in self.skipped:
            notes.append(f"  {case}: skipped ({why})")
        return "\n".join(lines + (["notes:"] + notes if notes else []))

    def __str__(self) -> str:
        return self.table()
