"""Hypothesis strategies for the paper's map and for Gaussian AR processes (needs hypothesis).

Parameters are drawn where the exact transfer-operator numerics resolve them (refinement
error below 1e-10 bits: noise σ in [0.05, 0.5], gain c in [0, 3], at most a few hundred
nodes), in three regimes defined relative to the onset of bimodality c_on(σ) of the
stationary density (:func:`predinfo_theory.transfer.bimodal_onset`, slightly above 1):

* ``"unimodal"``: c ≤ 0.9 c_on;
* ``"near-bifurcation"``: 0.95 c_on ≤ c ≤ 1.1 c_on;
* ``"bimodal"``: 1.25 c_on ≤ c ≤ 3.

σ is drawn on a grid of step 0.01 (so that c_on is computed once per σ).  Example::

    from hypothesis import given
    from predinfo_theory.testing import strategies as pst

    @given(pst.map_parameters("bimodal"))
    def test_mi_above_one_bit(params):
        c, sigma = params
        ...
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .._validation import check_finite, check_int, check_pair, check_positive, check_range

try:
    from hypothesis import strategies as st
except ImportError as err:  # pragma: no cover - optional dependency
    raise ImportError("predinfo_theory.testing.strategies needs hypothesis "
                      "(pip install hypothesis)") from err

__all__ = ["REGIMES", "noises", "gains", "map_parameters", "map_series", "ar_coefficients",
           "ar_series"]

REGIMES = ("unimodal", "near-bifurcation", "bimodal")
SIGMA_RANGE = (0.05, 0.5)
C_MAX = 3.0


@lru_cache(maxsize=128)
def _onset(sigma: float) -> float:
    from ..transfer import bimodal_onset

    return float(bimodal_onset(sigma))


def _check_regime(regime, optional: bool = True) -> None:
    if regime is None and not optional:
        raise ValueError(f"regime must be one of {REGIMES}, got None")
    if regime is not None and (not isinstance(regime, str) or regime not in REGIMES):
        raise ValueError(f"regime must be None or one of {REGIMES}, got {regime!r}")


def noises(low: float = SIGMA_RANGE[0], high: float = SIGMA_RANGE[1]):
    """Noise σ on the grid 0.01 within [low, high] ⊂ [0.05, 0.5]."""
    low, high = check_finite("low", low), check_finite("high", high)
    if not (SIGMA_RANGE[0] <= low <= high <= SIGMA_RANGE[1]):
        raise ValueError(f"low, high must satisfy 0.05 <= low <= high <= 0.5, got {low}, {high}")
    lo, hi = math.ceil(round(low * 100, 9)), math.floor(round(high * 100, 9))
    if lo > hi:
        raise ValueError(f"low, high must hold a point of the 0.01 grid, got {low}, {high}")
    return st.integers(lo, hi).map(lambda i: i / 100)


def _c_interval(regime: str, sigma: float) -> tuple[float, float]:
    on = _onset(sigma)
    return {"unimodal": (0.0, 0.9 * on), "near-bifurcation": (0.95 * on, 1.1 * on),
            "bimodal": (1.25 * on, C_MAX)}[regime]


def gains(regime: str, sigma: float):
    """Gains c of a regime at noise σ, rounded to 1e-6 (no subnormal gains: the spectral
    solver of :func:`predinfo_theory.mixing_time` fails for 0 < c < ~1e-300)."""
    _check_regime(regime, optional=False)
    sigma = check_range("sigma", sigma, *SIGMA_RANGE)
    lo, hi = _c_interval(regime, sigma)
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False).map(
        lambda c: min(max(round(c, 6), lo), hi))


def map_parameters(regime: str | None = None, *, sigma_range=SIGMA_RANGE,
                   max_mixing_time: float | None = None):
    """(c, σ) of the map in a regime (any of them when None).

    ``max_mixing_time`` keeps only parameters whose mixing time (steps,
    :func:`predinfo_theory.mixing_time`) is at most that, so that a sample of a few
    thousand steps visits both modes (for estimator tests against the exact values).
    """
    _check_regime(regime)
    if isinstance(sigma_range, (str, bytes)) or not hasattr(sigma_range, "__len__") \
            or len(sigma_range) != 2:
        raise ValueError(f"sigma_range must be a pair (low, high), got {sigma_range!r}")
    lo, hi = check_pair("sigma_range", sigma_range, low=SIGMA_RANGE[0], high=SIGMA_RANGE[1])
    if max_mixing_time is not None:
        max_mixing_time = check_positive("max_mixing_time", max_mixing_time)
    regimes = st.sampled_from(REGIMES) if regime is None else st.just(regime)

    def draw(pair):
        reg, sigma = pair
        return gains(reg, sigma).map(lambda c: (float(c), sigma))

    out = st.tuples(regimes, noises(lo, hi)).flatmap(draw)
    if max_mixing_time is not None:
        from ..transfer import mixing_time

        out = out.filter(lambda p: mixing_time(*p) <= max_mixing_time)
    return out


def map_series(n_steps: int = 2000, regime: str | None = None, **kwargs):
    """(c, σ, series (n_steps,)) with the series drawn from the stationary map."""
    from .processes import TanhMap

    n_steps = check_int("n_steps", n_steps, minimum=1, maximum=10**7)
    _check_regime(regime)

    def draw(args):
        (c, sigma), seed = args
        return (c, sigma, TanhMap(c, sigma).simulate(n_steps, rng=seed)["series"])

    return st.tuples(map_parameters(regime, **kwargs), st.integers(0, 2**32 - 1)).map(draw)


def ar_coefficients(order: int = 1, *, margin: float = 0.05):
    """Coefficients of a stationary AR(1) or AR(2) (roots at least ``margin`` inside the
    unit circle; ``margin`` in (0, 0.5): 0 would admit the non-stationary unit roots)."""
    order = check_int("order", order)
    margin = check_range("margin", margin, 0.0, 0.5, closed=(False, False))
    if order == 1:
        return st.floats(-1 + margin, 1 - margin).map(lambda a: (a,))
    if order != 2:
        raise ValueError(f"order must be 1 or 2, got {order!r}")

    def ok(a):
        roots = np.roots([1.0, -a[0], -a[1]])
        return bool(np.max(np.abs(roots)) <= 1 - margin)

    return st.tuples(st.floats(-1.9, 1.9), st.floats(-0.95, 0.95)).filter(ok)


def ar_series(n_steps: int = 2000, order: int = 1):
    """(coefficients, series (n_steps,)) of a unit-noise stationary AR process."""
    from .processes import ar_process

    n_steps = check_int("n_steps", n_steps, minimum=1, maximum=10**7)
    order = check_int("order", order)

    def draw(args):
        coef, seed = args
        return coef, ar_process(coef).simulate(n_steps, rng=seed)["series"][:, 0]

    return st.tuples(ar_coefficients(order), st.integers(0, 2**32 - 1)).map(draw)
