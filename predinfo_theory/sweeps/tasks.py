"""Example sweep tasks: small, real, picklable functions of the grid and ``rng``.

:func:`demo_task` is the documented example of :func:`predinfo_theory.sweep` (and of the
``predinfo sweep`` command and the benchmarks).  The paper-sized task that reduces a run of
the map to its binned statistics is :func:`predinfo_theory.simulate.binned_run_task`.

May import: numpy, :mod:`predinfo_theory._validation`, :mod:`predinfo_theory._rng`.
"""

from __future__ import annotations

import math

import numpy as np

from .._rng import as_rng
from .._validation import check_finite, check_int, check_memory, check_positive

__all__ = ["demo_task"]


def demo_task(c: float, sigma: float, n_steps: int = 1000, *, rng=None) -> float:
    r"""Sample variance of a simulated linear channel :math:`x_{t+1} = c x_t + \xi_{t+1}`.

    A small, real sweep task (the linearised channel of eqs 11-14, lost in the text):
    ``n_steps`` steps of the AR(1) process with Gaussian noise :math:`\xi \sim N(0,
    \sigma^2)`, started in its stationary law when :math:`|c| < 1`, else at 0.

    Parameters
    ----------
    c : float
        Gain, finite.  For :math:`|c| < 1` the process is stationary; for :math:`|c| > 1`
        it grows like :math:`\sigma |c|^n`, and a run that would overflow is refused.
    sigma : float
        Noise standard deviation, ``> 0``.
    n_steps : int, default 1000
        Length of the run, ``>= 2``.
    rng : None, int, SeedSequence or Generator
        Randomness (a sweep passes each task its own child generator).

    Returns
    -------
    float
        The sample variance of the run; for :math:`|c| < 1` it estimates the stationary
        variance :math:`\sigma^2 / (1 - c^2)` (eq. 13).

    Examples
    --------
    >>> v = demo_task(0.5, 1.0, n_steps=20000, rng=1)
    >>> abs(v / (1 / (1 - 0.5**2)) - 1) < 0.07   # relative sd ~ 1.3 % at this length
    True
    """
    c = check_finite("c", c)
    sigma = check_positive("sigma", sigma, maximum=1e100)
    n_steps = check_int("n_steps", n_steps, minimum=2)
    # for |c| > 1 the run grows like sigma |c|^n: refuse what would overflow (variance of
    # values up to ~1e150 still fits in a float)
    if abs(c) > 1 and n_steps * math.log(abs(c)) + math.log(sigma) > 340:
        raise ValueError(f"c = {c!r} with n_steps = {n_steps} and sigma = {sigma!r} grows "
                         f"like sigma |c|^n_steps beyond the float range; use |c| <= 1 or "
                         f"fewer steps")
    check_memory("n_steps", 64.0 * n_steps, alternative="fewer steps (a sweep of shorter "
                 "runs with a seed axis)")
    gen = as_rng(rng)
    noise = (sigma * gen.standard_normal(n_steps)).tolist()
    x = noise[0] / np.sqrt(1 - c * c) if abs(c) < 1 else 0.0
    xs = [0.0] * n_steps
    for t in range(n_steps):
        x = c * x + noise[t]
        xs[t] = x
    return float(np.var(xs))
