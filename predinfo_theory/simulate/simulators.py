"""Vectorised simulation of the noisy tanh map and of the two-channel sensorimotor loop.

The model of the paper (eqs 6-9) is x_{t+1} = tanh(c x_t) + sigma xi_{t+1} with white
Gaussian xi; the two-channel loop (eqs 2-8) is x_{t+1} = tanh(C x_t) + sigma xi_{t+1}.
One call simulates many independent chains, and for the 1-D map many gains at once.

Determinism rule
----------------
The ``rng`` keyword is normalised once (:func:`~predinfo_theory._rng.as_rng`); one
child :class:`numpy.random.SeedSequence` is spawned from it for the call, and from that
one child per chain index ``i``, which spawns two streams: the *noise* stream (one normal
per step, or two for the loop, drawn in consecutive blocks) and the *state* stream (the
random initial state and the random restart states, drawn in order of use).  The noise of
chain ``i`` is shared by every gain of the call (common random numbers).  Hence the path
of chain ``i`` at gain ``c`` is the same, bit for bit, whatever ``n_chains`` is, however the
run is chunked (:func:`stream_map`) and whichever other gains are in the same call.  An int
seed gives the same numbers on every call; a Generator or SeedSequence passed in is spawned
from, so successive calls with it give fresh numbers (numpy's SPEC 7 semantics).

Array convention: time first, ``(n_steps, *np.shape(c), n_chains)``; row ``t`` holds x_t
of the full run with x_0 the initial state, after discarding ``burn_in`` rows.

The stepping engine lives in :mod:`.engine`; the streamed statistics in :mod:`.statistics`.

May import: numpy, :mod:`predinfo_theory._rng` (types), :mod:`predinfo_theory._validation`,
:mod:`.engine`.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from numpy.typing import ArrayLike

from .._rng import RngLike
from .._validation import as_finite_array
from .engine import (
    _chunks,
    _collect,
    _Engine,
    _gain,
    _map_engine,
    _validate_common,
    _x0,
)

__all__ = ["simulate_map", "stream_map", "simulate_loop", "simulate_linear"]


def stream_map(c: ArrayLike, sigma: float, n_steps: int, *, n_chains: int | None = None,
               x0: ArrayLike | None = None, burn_in: int = 0,
               restart_every: int | None = None, restart_scale: float | None = None,
               rng: RngLike = None, chunk_steps: int = 65536,
               progress: bool = True) -> Iterator[np.ndarray]:
    """Simulate the noisy tanh map chunk by chunk (a generator), eqs (6)-(9).

    Same arguments and result as :func:`simulate_map` (the progress bar counts the rows
    simulated, burn-in included, as the chunks are consumed), plus ``chunk_steps``: the run is
    yielded as consecutive arrays of shape ``(n, *np.shape(c), n_chains)`` with
    ``n <= chunk_steps``; their concatenation equals :func:`simulate_map` with the same
    ``rng``, bit for bit (see the determinism rule in the module docstring).  Memory is
    one chunk (``8 * chunk_steps * c.size * n_chains`` bytes), so runs of any length fit.
    Arguments are validated when the function is called, not at the first ``next``.

    Examples
    --------
    >>> parts = list(stream_map([0.5, 1.2], 0.1, 10, n_chains=3, chunk_steps=4, rng=1))
    >>> [p.shape for p in parts]
    [(4, 2, 3), (4, 2, 3), (2, 2, 3)]
    >>> bool(np.array_equal(np.concatenate(parts), simulate_map([0.5, 1.2], 0.1, 10,
    ...                                                         n_chains=3, rng=1)))
    True
    """
    eng, n_steps, burn_in, chunk_steps = _map_engine(
        c, sigma, n_steps, n_chains, x0, burn_in, restart_every, restart_scale, rng,
        chunk_steps)
    return _chunks(eng, n_steps, burn_in, chunk_steps, progress)


def simulate_map(c: ArrayLike, sigma: float, n_steps: int, *, n_chains: int | None = None,
                 x0: ArrayLike | None = None, burn_in: int = 0,
                 restart_every: int | None = None, restart_scale: float | None = None,
                 rng: RngLike = None, progress: bool = True) -> np.ndarray:
    """Simulate x_{t+1} = tanh(c x_t) + sigma xi_{t+1}, the one-channel model, eqs (6)-(9).

    Parameters
    ----------
    c : float or array_like
        Gain(s), any finite real numbers; an array sweeps many gains in one call
        (all share the chains' noise: common random numbers).
    sigma : float
        Noise amplitude, ``>= 0``; ``0`` is the deterministic map of eq. (9).
    n_steps : int
        Rows returned, ``>= 1`` (estimators need at least 2; they check that themselves).
    n_chains : int, optional
        Independent chains per gain, ``>= 1``; default (None) 1.
    x0 : float or array_like, optional
        Initial state x_0, broadcastable to ``(*np.shape(c), n_chains)``.  Default: drawn
        per chain uniformly on ``[-restart_scale, restart_scale]`` (``[-1, 1]``), i.e. the
        run starts with a random restart; the same x_0 for every gain.
    burn_in : int, default 0
        Rows x_0 ... x_{burn_in - 1} are simulated and discarded.
    restart_every : int, optional
        Random restarts (the paper's "theory with random restarts", Sec. 4.3, Fig. 3):
        at every global step t that is a positive multiple of ``restart_every`` the state
        x_t is replaced by a fresh draw, uniform on ``[-restart_scale, restart_scale]``,
        from the chain's state stream.  By the symmetry of the map a uniform restart falls
        into the basin of +x* or -x* with probability 1/2 each (c > 1), so both modes are
        visited in a finite run and the extra bit of eq. (26) shows up; the transient from
        the restart state to x* lasts a few steps only (far from the bifurcation point).
        One pair (x_{t-1}, x_t) in ``restart_every`` is an uninformative jump.
    restart_scale : float, optional
        Half-width of the uniform restart (and default initial) distribution, ``> 0``;
        default 1 (the range of tanh and of the paper's bins).
    rng : None, int, SeedSequence or Generator
        Randomness (module docstring: each chain has its own child streams).
    progress : bool, default True
        tqdm progress bar over the rows simulated (burn-in included), shown once the call
        has run a few seconds; the run can be interrupted (Ctrl-C) between blocks.

    Returns
    -------
    ndarray of shape ``(n_steps, *np.shape(c), n_chains)``
        x_t for t = burn_in, ..., burn_in + n_steps - 1 (time first).

    Raises
    ------
    ValueError
        Non-finite ``c``, ``sigma`` or ``x0``; ``sigma < 0``; ``n_steps < 1``;
        ``n_chains < 1``; ``burn_in < 0``; ``restart_every < 1``; ``restart_scale <= 0``;
        an ``x0`` that does not broadcast.

    Notes
    -----
    Noise is drawn per chain in blocks by numpy from the chain's Generator and the
    update ``sigma xi + tanh(c x)`` runs in a compiled kernel (numba, disk-cached:
    :mod:`predinfo_theory.simulate._kernel`), with the C library's ``tanh``.  For long runs stream
    with :func:`stream_map` or accumulate with :func:`map_statistics`.

    Examples
    --------
    The deterministic map (sigma = 0) converges to the fixed points of eq. (9):

    >>> x = simulate_map([0.5, 2.0], 0.0, 200, x0=0.3)
    >>> x.shape
    (200, 2, 1)
    >>> np.round(x[-1, :, 0], 6).tolist()   # 0 for c < 1, x* = tanh(2 x*) for c = 2
    [0.0, 0.957504]
    """
    eng, n_steps, burn_in, _ = _map_engine(
        c, sigma, n_steps, n_chains, x0, burn_in, restart_every, restart_scale, rng)
    return _collect(eng, n_steps, burn_in, progress, "simulate_map")


def simulate_linear(c: ArrayLike, sigma: float, n_steps: int, *, n_chains: int | None = None,
                    x0: ArrayLike | None = None, burn_in: int = 0,
                    rng: RngLike = None, progress: bool = True) -> np.ndarray:
    """Simulate the linear Gaussian channel x_{t+1} = c x_t + sigma xi_{t+1}, eqs (11)-(14).

    Parameters
    ----------
    c : float or array_like
        Gain(s); with the default ``x0`` every ``|c| < 1``.
    sigma, n_steps, n_chains, burn_in, rng, progress
        As in :func:`simulate_map` (here ``sigma > 0`` is not required either).
    x0 : float or array_like, optional
        Initial state; default drawn per chain from the stationary density of eq. (13),
        N(0, sigma^2 / (1 - c^2)) (one standard normal per chain, scaled per gain), so the
        run is stationary from its first row.

    Returns
    -------
    ndarray of shape ``(n_steps, *np.shape(c), n_chains)``

    Raises
    ------
    ValueError
        As :func:`simulate_map`, and ``|c| >= 1`` without an explicit ``x0``.

    Examples
    --------
    >>> x = simulate_linear(0.5, 1.0, 100_000, rng=0)
    >>> abs(float(x.var()) - 1 / (1 - 0.25)) < 0.03     # eq. (13); sd of var ~ 0.008
    True
    """
    c = as_finite_array("c", c)
    sigma, n_steps, n_chains, burn_in, _ = _validate_common(sigma, n_steps, n_chains,
                                                           burn_in)
    x0 = _x0(x0)
    if x0 is None and np.any(np.abs(c) >= 1):
        bad = c[np.abs(c) >= 1].ravel()[0]
        raise ValueError(f"c must satisfy |c| < 1 for the stationary default x0, got {bad}")
    cb = c[..., None]
    eng = _Engine(c.shape + (n_chains,), c.ndim, 1, sigma, "linear", _gain(c), x0,
                  lambda g, k: g.standard_normal(size=(k, 1)), rng,
                  x0_scale=None if x0 is not None else sigma / np.sqrt(1.0 - cb**2))
    return _collect(eng, n_steps, burn_in, progress, "simulate_linear")


def simulate_loop(C: ArrayLike, sigma: float, n_steps: int, *, n_chains: int | None = None,
                  x0: ArrayLike | None = None, burn_in: int = 0,
                  rng: RngLike = None, progress: bool = True) -> np.ndarray:
    """Simulate the two-channel loop x_{t+1} = tanh(C x_t) + sigma xi_{t+1}, eqs (2)-(8).

    Parameters
    ----------
    C : array_like of shape (2, 2)
        Controller matrix of eq. (2) (eq. 3: ``C = diag(c, c)``).
    sigma, n_steps, n_chains, burn_in, rng, progress
        As in :func:`simulate_map`; each chain's noise stream draws xi_t = (xi_t1, xi_t2)
        as two consecutive normals per step.
    x0 : array_like, optional
        Initial state, broadcastable to ``(n_chains, 2)``; default uniform on [-1, 1]^2.

    Returns
    -------
    ndarray of shape (n_steps, n_chains, 2)

    Raises
    ------
    ValueError
        ``C`` not a finite 2x2 matrix, and the cases of :func:`simulate_map`.

    Examples
    --------
    >>> x = simulate_loop([[2.0, 0.0], [0.0, 0.5]], 0.0, 100, x0=[0.4, 0.4])
    >>> np.round(x[-1, 0], 6).tolist()   # channel 1 at x* of c = 2, channel 2 at 0
    [0.957504, 0.0]
    """
    C = as_finite_array("C", C)
    if C.shape != (2, 2):
        raise ValueError(f"C must be a 2x2 matrix, got shape {C.shape}")
    sigma, n_steps, n_chains, burn_in, _ = _validate_common(sigma, n_steps, n_chains,
                                                           burn_in)
    CT = np.ascontiguousarray(C.T)
    eng = _Engine((n_chains, 2), 0, 2, sigma, "matrix", CT, _x0(x0),
                  lambda g, k: g.uniform(-1.0, 1.0, size=(k, 2)), rng)
    return _collect(eng, n_steps, burn_in, progress, "simulate_loop")

