"""Processes with exact information values: the paper's tanh map and linear Gaussian ones.

* :class:`TanhMap`: x_{t+1} = tanh(c x_t) + σ ξ (paper eqs 6–8), a stationary Markov chain
  of order 1 with a non-Gaussian (for c > 1 bimodal) stationary density.  The transfer
  operator (:mod:`predinfo_theory.transfer`) gives H(X) (eq. 18) and I(X_{t+1}; X_t)
  (eqs 16, 21) to ~1e-12 bits; H(X_{t+1} | X_t) = ½ log₂(2πeσ²) (eq. 19).  By the Markov
  property (Appendix A.1) the predictive information of any past/future lengths, and the
  active information storage of any history, equal the one-step MI, and the entropy rate
  h(k) of any k equals H(X_{t+1} | X_t).
* :class:`LinearGaussian`: a stationary VAR(1) state s_{t+1} = A s_t + ε, ε ~ N(0, Q),
  observed through some components (AR(p) in companion form, coupled channels).  Its
  stationary covariance Σ = A Σ Aᵀ + Q gives cov(s_{t+i}, s_{t+j}) = A^{i−j} Σ, hence the
  exact value of every embedded measure (transfer entropy, PI, AIS, entropy rate) through
  :meth:`predinfo_theory.information.Gaussian.mi_from_covariance`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .._rng import as_rng
from .._validation import (
    as_finite_array,
    check_finite,
    check_int,
    check_memory,
    check_positive,
    renamed_argument,
)
from ..exceptions import WorkTooLargeError

__all__ = ["TanhMap", "LinearGaussian", "ar_process"]

_MAP_MEASURES = ("mi", "pi", "ais", "entropy_rate", "entropy")


#: longest LinearGaussian.simulate (a Python loop over the steps: ~1 s per 10^6)
MAX_STEPS = 10**7
#: most (variable, offset) items of one covariance (a k x k matrix)
MAX_ITEMS = 2000
#: highest order of ar_process (its companion matrix and Lyapunov solve are p x p)
MAX_AR_ORDER = 50


@dataclass(frozen=True)
class TanhMap:
    """The one-channel map x_{t+1} = tanh(c x_t) + σ ξ_{t+1} (paper eqs 6–8).

    ``burn_in`` steps (20 mixing times, at least 200, at most 10⁶) are discarded so that a
    sample starts in the stationary law.  A sample much shorter than the mixing time
    (:func:`predinfo_theory.mixing_time`; 10⁵ steps and more above the bifurcation at small
    σ) stays in one mode and does not see the exact MI's extra bit (eq. 26): compare
    estimates with the exact values only where the mixing time is short (the built-in
    cases; ``max_mixing_time`` of :func:`.strategies.map_parameters`).
    """

    c: float
    sigma: float

    def __post_init__(self):
        check_finite("c", self.c)
        check_positive("sigma", self.sigma)

    @property
    def variables(self) -> tuple[str, ...]:
        return ("series",)

    def burn_in(self) -> int:
        from ..transfer import mixing_time

        tau = mixing_time(self.c, self.sigma)
        return int(max(200, min(20 * tau, 1e6))) if math.isfinite(tau) else 1_000_000

    def simulate(self, n_steps: int, *, rng=None) -> dict[str, np.ndarray]:
        """{"series": (n_steps,)} from the stationary law (after the burn-in)."""
        from ..simulate import simulate_map

        x = simulate_map(self.c, self.sigma, n_steps, n_chains=1, burn_in=self.burn_in(),
                         rng=rng)
        return {"series": x[:, 0]}

    def exact(self, definition, *, base=2) -> float:
        """Exact value of a one-series definition (MI/PI/AIS: the one-step MI, eq. 16;
        EntropyRate: ½ log(2πeσ²), eq. 19; Entropy: H(X), eq. 18)."""
        from ..transfer import exact_conditional_entropy, exact_entropy, exact_mutual_information

        kind = _definition_kind(definition)
        if kind == "mi":
            return exact_mutual_information(self.c, self.sigma, base=base)
        if kind == "cond_entropy":
            return exact_conditional_entropy(self.c, self.sigma, base=base)
        if kind == "entropy":
            return exact_entropy(self.c, self.sigma, base=base)
        raise ValueError(f"definition must be a one-series measure (PI, AIS, entropy rate, "
                         f"entropy) for the one-channel map, got {definition!r}")


def _definition_kind(definition) -> str:
    from ..information import Entropy

    if isinstance(definition, Entropy):
        return "entropy"
    spec = getattr(definition, "embedding_spec", None)
    if spec is None:
        raise ValueError(f"definition must be an information definition with an "
                         f"embedding_spec (or Entropy), got {definition!r}")
    return spec()[0]


def embedding_of(definition) -> tuple[str, list[tuple[str, list[int]]]]:
    """(kind, spec) of a definition; Entropy is H(X_t): [("series", [0])]."""
    if _definition_kind(definition) == "entropy":
        return "entropy", [("series", [0])]
    return definition.embedding_spec()


def _check_observe(observe, m: int) -> dict[str, list[int]]:
    """name -> non-empty list of state indices in [0, m) (ValueError naming observe)."""
    if not isinstance(observe, dict) or not observe:
        raise ValueError(f"observe must be a non-empty dict name -> list of state indices, "
                         f"got {observe!r}")
    out = {}
    for k, v in observe.items():
        idx = list(v) if isinstance(v, (list, tuple, np.ndarray)) else None
        if (not isinstance(k, str) or not idx
                or not all(isinstance(i, (int, np.integer)) and not isinstance(i, bool)
                           and 0 <= i < m for i in idx)):
            raise ValueError(f"observe must map names to non-empty lists of state indices "
                             f"in [0, {m}), got {k!r}: {v!r}")
        out[k] = [int(i) for i in idx]
    return out


class LinearGaussian:
    """Stationary linear Gaussian VAR(1) s_{t+1} = A s_t + ε, ε ~ N(0, Q), observed.

    Parameters
    ----------
    A : (m, m) array, spectral radius < 1
    Q : (m, m) array, positive semi-definite noise covariance
    observe : dict name -> list of state components (default {"series": [0]})
    """

    def __init__(self, A, Q, observe=None):
        self.A = as_finite_array("A", A, ndim=2)
        self.Q = as_finite_array("Q", Q, ndim=2)
        m = self.A.shape[0]
        if m == 0 or self.A.shape != (m, m) or self.Q.shape != (m, m):
            raise ValueError(f"A and Q must be square of the same size, got {self.A.shape} "
                             f"and {self.Q.shape}")
        if not np.allclose(self.Q, self.Q.T, rtol=1e-10, atol=0):
            raise ValueError("Q must be symmetric (a noise covariance)")
        scale = max(float(np.max(np.abs(self.Q))), 1e-300)
        if np.min(np.linalg.eigvalsh(self.Q)) < -1e-12 * scale or np.all(self.Q == 0):
            raise ValueError("Q must be positive semi-definite and not zero (a noise "
                             "covariance)")
        if np.max(np.abs(self.A)) > 1e150 or scale > 1e150 or scale < 1e-150:
            raise ValueError("A and Q must have entries within 1e-150..1e150 in magnitude "
                             "(the stationary covariance must stay finite)")
        rho = float(np.max(np.abs(np.linalg.eigvals(self.A))))
        if not rho < 1 - 1e-8:
            raise ValueError(f"A must have spectral radius < 1 - 1e-8 (stationary), got "
                             f"{rho:.4g}")
        self.observe = {"series": [0]} if observe is None else _check_observe(observe, m)
        self.sigma = scipy.linalg.solve_discrete_lyapunov(self.A, self.Q)
        self._chol_q = _psd_factor(self.Q)
        self._chol_s = _psd_factor(self.sigma)

    @property
    def variables(self) -> tuple[str, ...]:
        return tuple(self.observe)

    def __repr__(self) -> str:
        return (f"LinearGaussian(A={self.A.tolist()}, Q={self.Q.tolist()}, "
                f"observe={self.observe})")

    def simulate(self, n_steps: int, *, rng=None) -> dict[str, np.ndarray]:
        """{name: (n_steps, d)} started in the stationary law N(0, Σ).

        Raises WorkTooLargeError (naming n_steps) above MAX_STEPS or beyond the memory."""
        n_steps = check_int("n_steps", n_steps, minimum=1)
        if n_steps > MAX_STEPS:
            raise WorkTooLargeError(f"n_steps must be <= MAX_STEPS = {MAX_STEPS} (a Python "
                                    f"loop over the steps), got {n_steps!r}")
        check_memory(f"n_steps={n_steps}", 24.0 * n_steps * self.A.shape[0],
                     alternative="a shorter n_steps")
        gen = as_rng(rng)
        m = self.A.shape[0]
        e = gen.standard_normal((n_steps, m)) @ self._chol_q.T
        s = np.empty((n_steps, m))
        s[0] = self._chol_s @ gen.standard_normal(m)
        for t in range(1, n_steps):
            s[t] = self.A @ s[t - 1] + e[t]
        return {k: s[:, v] for k, v in self.observe.items()}

    def covariance(self, items: list[tuple[str, int]]) -> np.ndarray:
        """Covariance of the observed (variable, time offset) items, stacked in order."""
        if isinstance(items, (str, bytes)) or not isinstance(items, (list, tuple)) or not items:
            raise ValueError(f"items must be a non-empty list of (variable, offset) pairs, "
                             f"got {items!r}")
        for it in items:
            if (not isinstance(it, (list, tuple)) or len(it) != 2
                    or not isinstance(it[0], str) or it[0] not in self.observe
                    or isinstance(it[1], (bool, np.bool_))
                    or not isinstance(it[1], (int, np.integer))):
                raise ValueError(f"items must hold (variable, integer offset) pairs with a "
                                 f"variable in {sorted(self.observe)}, got {it!r}")
        if len(items) > MAX_ITEMS:
            raise WorkTooLargeError(f"items must hold at most MAX_ITEMS = {MAX_ITEMS} pairs, "
                                    f"got {len(items)}")
        rows = [(c, off) for name, off in items for c in self.observe[name]]
        k = len(rows)
        cov = np.empty((k, k))
        for i, (ci, ti) in enumerate(rows):
            for j, (cj, tj) in enumerate(rows):
                lag = ti - tj
                if lag >= 0:
                    cov[i, j] = (np.linalg.matrix_power(self.A, lag) @ self.sigma)[ci, cj]
                else:
                    cov[i, j] = (np.linalg.matrix_power(self.A, -lag) @ self.sigma)[cj, ci]
        return cov

    def exact(self, definition, *, base=2) -> float:
        """Exact value of a definition (TransferEntropy, PI, AIS, EntropyRate, Entropy)."""
        from ..information import Gaussian

        kind, spec = embedding_of(definition)
        items, index_blocks, pos = [], [], 0
        for name, offsets in spec:
            if name not in self.observe:
                raise ValueError(f"definition needs variable {name!r}, the process observes "
                                 f"{sorted(self.observe)}")
            width = len(self.observe[name])
            index_blocks.append(list(range(pos, pos + width * len(offsets))))
            pos += width * len(offsets)
            items += [(name, o) for o in offsets]
        cov = self.covariance(items)
        if kind == "entropy":
            return Gaussian.entropy_from_covariance(cov, base=base)
        if kind == "cond_entropy":
            return Gaussian.entropy_from_covariance(cov, index_blocks[0], index_blocks[1],
                                                    base=base)
        return Gaussian.mi_from_covariance(cov, *index_blocks, base=base)


def _psd_factor(m: np.ndarray) -> np.ndarray:
    """F with F Fᵀ = m for a symmetric positive semi-definite m."""
    w, v = np.linalg.eigh(0.5 * (m + m.T))
    if w.min() < -1e-10 * max(1.0, w.max()):
        raise ValueError(f"covariance must be positive semi-definite, got eigenvalue {w.min()}")
    return v * np.sqrt(np.clip(w, 0, None))


def ar_process(coefficients, sigma=1.0, *, noise=None) -> LinearGaussian:
    """AR(p) x_{t+1} = Σ_i a_i x_{t+1−i} + sigma·ξ as a LinearGaussian (companion form).

    ``sigma`` is the innovation's standard deviation (``noise`` up to 0.3, accepted with a
    ``DeprecationWarning``).

    Examples
    --------
    >>> from predinfo_theory.information import PredictiveInformation
    >>> ar = ar_process([0.8])                           # paper eq. (17): -½ log2(1 - c²)
    >>> round(ar.exact(PredictiveInformation(3, 2)), 12) == round(-0.5 * math.log2(0.36), 12)
    True
    """
    a = as_finite_array("coefficients", coefficients).ravel()
    if a.size == 0:
        raise ValueError("coefficients must hold at least one AR coefficient")
    # Q = sigma^2 must stay within the 1e-150..1e150 the LinearGaussian accepts
    sigma = renamed_argument("sigma", sigma, "noise", noise, 1.0)
    sigma = check_positive("sigma", sigma, minimum=1e-75, maximum=1e75)
    if a.size > MAX_AR_ORDER:
        raise WorkTooLargeError(f"coefficients must hold at most MAX_AR_ORDER = "
                                f"{MAX_AR_ORDER} values (the companion matrix is p x p), got "
                                f"{a.size}")
    if np.max(np.abs(a)) > 1e6 or np.max(np.abs(np.roots(np.r_[1.0, -a]))) >= 1 - 1e-8:
        raise ValueError(f"coefficients must give a stationary AR process (all roots inside "
                         f"the unit circle), got {a.tolist()}")
    p = a.size
    A = np.zeros((p, p))
    A[0] = a
    A[1:, :-1] = np.eye(p - 1)
    Q = np.zeros((p, p))
    Q[0, 0] = sigma * sigma
    return LinearGaussian(A, Q, {"series": [0]})
