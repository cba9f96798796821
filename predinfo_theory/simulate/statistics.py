"""Streamed statistics of long runs of the noisy tanh map: binned MI, entropies, moments.

:func:`map_statistics` simulates like :func:`predinfo_theory.simulate.simulate_map` and
feeds the run chunk by chunk into :class:`~predinfo_theory.information.StreamingBinnedMI`
and running moment sums, so memory is one chunk whatever the run length: the paper's
measurement (Sec. 4.2, Fig. 3).  :func:`binned_run_task` is the same measurement as a
picklable :func:`predinfo_theory.sweeps.sweep` task.  The public names are re-exported by
:mod:`predinfo_theory.simulate`.

May import: numpy, tqdm, :mod:`predinfo_theory._rng` (types), :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._progress`, :mod:`predinfo_theory.information`, :mod:`.engine`,
:mod:`._kernel` (inside the functions), :mod:`predinfo_theory._units` (the unit's name).
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._rng import RngLike
from .._validation import check_int, check_memory, check_pair
from .engine import _chunks, _map_engine

__all__ = ["map_statistics", "MapStatistics", "binned_run_task"]


@dataclasses.dataclass(frozen=True, eq=False)
class MapStatistics:
    """Streamed statistics of :func:`map_statistics` (information in units of ``base``).

    Every field is the same, bit for bit, whatever the chunking, the number of chains and
    the other gains of the call: counts are integers, and the moments are per-series sums
    in time order (compensated).

    Attributes
    ----------
    c : ndarray
        The gains, shape ``np.shape(c)``.
    mi, entropy, conditional_entropy : ndarray (shape of ``c``)
        Plug-in binned I(X_{t+1}; X_t), H(X_t), H(X_{t+1} | X_t) of each gain (eq. (16)
        with its integral replaced by the sum over the bins, Sec. 4.2), with the joint counts
        summed over its chains.
    mi_chains, entropy_chains, conditional_entropy_chains : ndarray ``(*np.shape(c), n_chains)``
        The same per chain.
    mean, var, autocorr : ndarray ``(*np.shape(c), n_chains)``
        Time averages of x_t and (x_t - mean)^2 per chain, and the lag-1 sample
        autocorrelation.
    n_pairs : int
        Pairs (X_t, X_{t+1}) counted per chain.
    history_n : ndarray (m,) int
        ``history_n[k]`` pairs per chain had been counted at record k.
    history_mi : ndarray ``(m, *np.shape(c))``
        The pooled MI at record k.
    history_mi_chains : ndarray ``(m, *np.shape(c), n_chains)``
        The per-chain MI at record k.
    base : float
        Logarithm base of the information fields.
    """

    c: np.ndarray
    mi: np.ndarray
    entropy: np.ndarray
    conditional_entropy: np.ndarray
    mi_chains: np.ndarray
    entropy_chains: np.ndarray
    conditional_entropy_chains: np.ndarray
    mean: np.ndarray
    var: np.ndarray
    autocorr: np.ndarray
    n_pairs: int
    history_n: np.ndarray
    history_mi: np.ndarray
    history_mi_chains: np.ndarray
    base: float

    @property
    def unit(self) -> str:
        """The unit of the information fields (``"bit"`` for ``base=2``)."""
        from .._units import unit_name

        return unit_name(self.base)


class _Moments:
    """Running sums of x - k, (x - k)^2 and lag-1 products per series (k = first value).

    The sums run in time order per series with Neumaier compensation
    (:func:`._kernel.moments_update`), so they are the same bits whatever the chunking,
    the number of chains or the other gains of the call (issue 22, item 12).
    """

    def __init__(self):
        self.k = None

    def update(self, x):
        from . import _kernel

        x2 = np.ascontiguousarray(x, dtype=float).reshape(len(x), -1)
        if self.k is None:
            self.shape = x.shape[1:]
            self.k, self.last = x2[0].copy(), np.zeros(x2.shape[1])
            self.sums, self.comp = np.zeros((3, x2.shape[1])), np.zeros((3, x2.shape[1]))
            self.n = 0
        _kernel.moments_update(x2, self.k, self.last, self.sums, self.comp, self.n)
        self.n += len(x2)

    def result(self):
        from . import _kernel

        mean, var, r1 = (np.empty(self.k.shape) for _ in range(3))
        _kernel.moments_result(self.sums, self.comp, self.last, self.k, float(self.n),
                               mean, var, r1)
        return tuple(a.reshape(self.shape) for a in (mean, var, r1))


def map_statistics(c: ArrayLike, sigma: float, n_steps: int, *, n_chains: int | None = None,
                   bins: int = 30, value_range: tuple[float, float] = (-1.0, 1.0),
                   x0: ArrayLike | None = None, burn_in: int = 0,
                   restart_every: int | None = None, restart_scale: float | None = None,
                   track_every: int | str | None = "auto", chunk_steps: int | None = None,
                   rng: RngLike = None, base: float = 2, progress: bool = True
                   ) -> MapStatistics:
    """Binned MI, entropies and moments of long runs of the noisy tanh map, streamed.

    Simulates like :func:`simulate_map` (same arguments and streams: the numbers are those
    of the concatenated run) and feeds chunks into
    :class:`~predinfo_theory.information.StreamingBinnedMI` and running moment sums, so
    memory is one chunk, whatever ``n_steps``.  This is the paper's measurement (Sec. 4.2,
    Fig. 3): ``bins`` equal bins on ``value_range``, values outside clamped to the edge bins.

    Parameters
    ----------
    c, sigma, n_chains, x0, burn_in, restart_every, restart_scale, rng
        As in :func:`simulate_map`.
    n_steps : int
        Rows per chain, ``>= 2`` (``n_steps - 1`` pairs).
    bins : int, default 30
    value_range : (float, float), default (-1, 1)
    track_every : int, "auto" or None
        Record the pooled MI whenever the pairs per chain reach a multiple of this
        (``"auto"``: about 100 records; ``None``: none).  Independent of the chunking.
    chunk_steps : int, optional
        Rows per chunk; default keeps a chunk near 2^21 values (16 MB).
    base : float, default 2
    progress : bool, default True
        tqdm progress bar, shown once the call has run a few seconds.

    Returns
    -------
    MapStatistics

    Examples
    --------
    >>> s = map_statistics(0.5, 0.1, 20_000, n_chains=2, rng=1)
    >>> s.mi.shape, s.mi_chains.shape, s.history_mi.shape
    ((), (2,), (100,))
    >>> bool(abs(s.var.mean() - 0.1**2 / (1 - 0.25)) < 1.5e-3)   # eq. (13), linear regime
    True
    """
    from ..information import StreamingBinnedMI

    n_steps = check_int("n_steps", n_steps, minimum=2)
    if np.size(c) == 0 and not isinstance(c, (str, bytes)):
        raise ValueError(f"c must hold at least one gain, got {c!r}")
    value_range = check_pair("value_range", value_range)
    bins = check_int("bins", bins, minimum=2)
    eng, n_steps, burn_in, _ = _map_engine(
        c, sigma, n_steps, n_chains, x0, burn_in, restart_every, restart_scale, rng)
    size = int(np.prod(eng.shape))
    if chunk_steps is None:
        chunk_steps = int(np.clip((1 << 21) // size, 64, 65536))
    chunk_steps = check_int("chunk_steps", chunk_steps, minimum=1)
    if isinstance(track_every, str) and track_every == "auto":
        track_every = max(1, (n_steps - 1) // 100)
    elif track_every is not None:
        track_every = check_int("track_every", track_every, minimum=1)
    check_memory("bins**2 * n_chains (times the number of gains)",
                 3 * 8.0 * bins * bins * size,  # the counts and two temporaries of their size
                 alternative="fewer bins or fewer chains per call")
    acc = StreamingBinnedMI(bins=bins, value_range=value_range, base=base)
    mom = _Moments()
    hist_n, hist_v, hist_c = [], [], []
    bar = progress_bar(progress, n_steps, "map_statistics")
    rows = 0
    for chunk in _chunks(eng, n_steps, burn_in, chunk_steps, progress=False):  # own bar
        mom.update(chunk)
        cuts = [] if track_every is None else [
            r - rows for r in _ranges(rows, rows + len(chunk), track_every)]
        a = 0
        for b in cuts:
            acc.update(chunk[a:b])
            hist_n.append(acc.n_pairs)
            hist_c.append(np.asarray(acc.estimate()))
            hist_v.append(np.asarray(acc.estimate(axis=-1)))
            a = b
        if a < len(chunk):
            acc.update(chunk[a:])
        rows += len(chunk)
        bar.update(len(chunk))
    bar.close()
    mean, var, r1 = mom.result()
    shape = eng.shape[:-1]
    return MapStatistics(
        eng.c, np.asarray(acc.estimate(axis=-1)),
        np.asarray(acc.entropy(axis=-1)), np.asarray(acc.conditional_entropy(axis=-1)),
        np.asarray(acc.estimate()), np.asarray(acc.entropy()),
        np.asarray(acc.conditional_entropy()), mean, var, r1, acc.n_pairs,
        np.asarray(hist_n, dtype=np.int64),
        np.asarray(hist_v).reshape((len(hist_v), *shape)),
        np.asarray(hist_c).reshape((len(hist_c), *eng.shape)), float(base))


def _ranges(r0, r1, every):
    """Row counts in (r0, r1] at which the pairs (rows - 1) are a positive multiple."""
    first = max(every, -(-r0 // every) * every)
    return [p + 1 for p in range(first, r1, every)]


def binned_run_task(c: ArrayLike, sigma: float, n_steps: int, *,
                    restart_every: int | None = None, restart_scale: float | None = None,
                    burn_in: int = 0, bins: int = 30,
                    value_range: tuple[float, float] = (-1.0, 1.0), base: float = 2,
                    rng: RngLike = None, progress: bool = False) -> dict[str, np.ndarray]:
    """One run per gain reduced to its binned statistics, as a task of a sweep.

    :func:`map_statistics` with ``n_chains=1`` and ``track_every=None``, returned as a
    small dict of plain arrays (picklable, for process pools and the sweep store) for
    :func:`~predinfo_theory.sweeps.sweep`.  Sweep it over a replicate axis
    (``"seed": range(k)``, not passed on) to get ``k`` runs, each with its own child stream
    of the sweep's root seed: the numbers do not depend on the executor.  All gains of one
    task share the run's noise (common random numbers).

    Parameters
    ----------
    c : float or sequence of float
        Gain(s) of the run (a tuple of gains is one grid value: a block of gains).
    sigma, n_steps, restart_every, restart_scale, burn_in, bins, value_range, base, rng
        As in :func:`map_statistics`.
    progress : bool, default False
        :func:`map_statistics`' bar for this run; off by default, as a sweep's own bar
        (``sweep(..., progress=...)``) counts its tasks.

    Returns
    -------
    dict of str to ndarray of shape ``np.shape(c)``
        ``"mi"``, ``"entropy"``, ``"conditional_entropy"``: the binned plug-in
        I(X_{t+1}; X_t), H(X_t), H(X_{t+1} | X_t) of the run (units of ``base``);
        ``"mean"``, ``"var"``, ``"autocorr"``: its time average, variance and lag-1
        autocorrelation.

    Examples
    --------
    >>> from predinfo_theory.sweeps import sweep
    >>> grid = {"c": [(0.5, 1.2)], "sigma": [0.1], "n_steps": [2000],
    ...         "restart_every": [None, 500]}
    >>> res = sweep(binned_run_task, grid, executor="serial", rng=3, progress=False)
    >>> res.to_array("mi").shape   # grid (1, 1, 1, 2) + one value per gain
    (1, 1, 1, 2, 2)
    >>> task_1 = np.random.default_rng(np.random.SeedSequence(3).spawn(2)[1])
    >>> s = map_statistics((0.5, 1.2), 0.1, 2000, restart_every=500, track_every=None,
    ...                    rng=task_1)
    >>> bool(np.array_equal(res.to_array("mi")[0, 0, 0, 1], s.mi_chains[..., 0]))
    True
    """
    s = map_statistics(c, sigma, n_steps, n_chains=1, bins=bins, value_range=value_range,
                       burn_in=burn_in, restart_every=restart_every,
                       restart_scale=restart_scale, track_every=None, rng=rng, base=base,
                       progress=progress)
    return {"mi": s.mi_chains[..., 0], "entropy": s.entropy_chains[..., 0],
            "conditional_entropy": s.conditional_entropy_chains[..., 0],
            "mean": s.mean[..., 0], "var": s.var[..., 0], "autocorr": s.autocorr[..., 0]}
