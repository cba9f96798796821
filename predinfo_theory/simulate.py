"""Vectorised simulation of the noisy tanh map and of the two-channel sensorimotor loop.

The model of the paper (eqs 6-9) is x_{t+1} = tanh(c x_t) + sigma xi_{t+1} with white
Gaussian xi; the two-channel loop (eqs 2-8) is x_{t+1} = tanh(C x_t) + sigma xi_{t+1}.
One call simulates many independent chains, and for the 1-D map many gains at once.

Determinism rule
----------------
The ``rng`` keyword is normalised once (:func:`~predinfo_theory._validation.as_rng`); one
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
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ._validation import as_finite_array, as_rng, check_int, check_positive

__all__ = ["simulate_map", "stream_map", "simulate_loop", "simulate_linear", "map_statistics",
           "MapStatistics"]

#: noise values drawn per block (all chains), and chains per tile of the noise transpose
_BLOCK_VALUES = 1 << 21
_TILE = 64


def _validate_common(sigma, n_steps, n_chains, burn_in, chunk_steps=1):
    sigma = check_positive("sigma", sigma, allow_zero=True)
    n_steps = check_int("n_steps", n_steps, minimum=1)
    n_chains = check_int("n_chains", n_chains, minimum=1)
    burn_in = check_int("burn_in", burn_in, minimum=0)
    chunk_steps = check_int("chunk_steps", chunk_steps, minimum=1)
    return sigma, n_steps, n_chains, burn_in, chunk_steps


def _chain_streams(rng, n_chains):
    """(noise generators, state generators), one of each per chain (module docstring)."""
    seq = as_rng(rng).bit_generator.seed_seq
    if not hasattr(seq, "spawn"):
        raise ValueError(f"rng must carry a SeedSequence (spawnable), got {rng!r}")
    call = seq.spawn(1)[0]
    noise, state = [], []
    for child in call.spawn(n_chains):
        a, b = child.spawn(2)
        noise.append(np.random.Generator(np.random.PCG64(a)))
        state.append(np.random.Generator(np.random.PCG64(b)))
    return noise, state


class _Engine:
    """Advance x_{t+1} = f(x_t) + sigma xi_{t+1} for all chains, block by block.

    ``shape`` is the state shape ``(*lead, n_chains, *trail)``; the noise of chain ``i`` has
    ``dim`` values per step, laid out in the trailing axes (``trail == (dim,)`` if dim > 1).
    ``kind`` selects f: ``"tanh"`` f(x) = tanh(gain x), ``"linear"`` f(x) = gain x,
    ``"matrix"`` f(x) = tanh(x @ gain) (gain = C^T).  ``draw_state(gen, k)`` returns k
    random states of one chain, shape (k, dim).
    """

    def __init__(self, shape, n_lead, dim, sigma, kind, gain, x0, draw_state, rng,
                 restart_every=None):
        self.shape, self.dim, self.sigma, self.kind = shape, dim, sigma, kind
        self.gain = gain
        self.n_chains = shape[n_lead]
        self.bshape = (1,) * n_lead + (self.n_chains,) + ((dim,) if dim > 1 else ())
        self.noise, self.states = _chain_streams(rng, self.n_chains)
        self.draw_state, self.restart_every = draw_state, restart_every
        self.t = 0  # global index of the next row
        self.block = int(np.clip(_BLOCK_VALUES // (self.n_chains * dim), 256, 8192))
        self.x = None
        self.tmp = np.empty(shape)
        self.buf = None
        if x0 is None:
            self.x0 = self._states(1)[0]
        else:
            try:
                self.x0 = np.broadcast_to(x0, shape)
            except ValueError:
                raise ValueError(f"x0 must broadcast to the state shape {shape}, "
                                 f"got shape {np.shape(x0)}") from None

    def _states(self, k):
        """k random states per chain from the state streams, shape (k, *bshape)."""
        s = np.stack([self.draw_state(g, k) for g in self.states], axis=1)  # (k, N, dim)
        return s.reshape((k,) + self.bshape)

    def skip(self, n):
        """Advance ``n`` rows without keeping them (burn-in)."""
        buf = np.empty((min(n, self.block),) + self.shape)
        while n > 0:
            m = min(n, self.block)
            self.fill(buf[:m])
            n -= m

    def fill(self, out):
        """Write the next ``len(out)`` rows into ``out`` (C-contiguous, time first)."""
        n = out.shape[0]
        start = 0
        if self.t == 0:
            out[0] = self.x0
            start = 1
        prev = self.x
        nc, dim, block = self.n_chains, self.dim, self.block
        if self.buf is None or self.buf.shape[1] < min(block, n) * dim:
            self.buf = np.empty((nc, min(block, n) * dim))  # reused: no page faults
        buf = self.buf
        for s in range(start, n, block):
            e = min(n, s + block)
            m = e - s
            for i, g in enumerate(self.noise):
                g.standard_normal(out=buf[i, : m * dim])
            # sigma * noise into the rows, transposed in tiles of _TILE chains (cache)
            noise = buf[:, : m * dim].reshape(nc, m, dim).transpose(1, 0, 2)
            rows = out[s:e].reshape(m, -1, nc * dim)
            for a in range(0, nc, _TILE):
                b = min(nc, a + _TILE)
                np.multiply(noise[:, a:b].reshape(m, 1, (b - a) * dim), self.sigma,
                            out=rows[:, :, a * dim: b * dim])
            restarts = self._restart_rows(s, e)
            fresh = self._states(len(restarts)) if restarts else None
            a = s
            for k, r in enumerate([*restarts, e]):
                self._steps(out, a, r, prev)
                if r < e:  # a restart replaces the updated state by a fresh random one
                    out[r] = fresh[k]
                a = r + 1
        if n:
            self.x = out[n - 1].copy()
        self.t += n

    def _steps(self, out, a, b, prev):
        """Rows a..b-1: out[t] (holding sigma xi_t) += f(out[t-1])."""
        tmp, gain, add, mul, tanh = self.tmp, self.gain, np.add, np.multiply, np.tanh
        p = out[a - 1] if a > 0 else prev
        if self.kind == "tanh":
            for t in range(a, b):
                row = out[t]
                mul(p, gain, tmp)
                tanh(tmp, tmp)
                add(row, tmp, row)
                p = row
        elif self.kind == "linear":
            for t in range(a, b):
                row = out[t]
                mul(p, gain, tmp)
                add(row, tmp, row)
                p = row
        else:
            for t in range(a, b):
                row = out[t]
                np.matmul(p, gain, tmp)
                tanh(tmp, tmp)
                add(row, tmp, row)
                p = row

    def _restart_rows(self, s, e):
        """Local rows in [s, e) whose global index is a positive multiple of restart_every."""
        r = self.restart_every
        if r is None:
            return []
        g0 = self.t + s
        first = max(r, -(-g0 // r) * r)
        return [g - self.t for g in range(first, self.t + e, r)]


def _restart_args(restart_every, restart_scale):
    if restart_every is not None:
        restart_every = check_int("restart_every", restart_every, minimum=1)
    scale = 1.0 if restart_scale is None else check_positive("restart_scale", restart_scale)
    return restart_every, scale


def _gain(c):
    """c broadcast against the chain axis (a Python float for one gain: faster multiply)."""
    return float(c) if c.ndim == 0 else c[..., None]


def _x0(x0):
    return None if x0 is None else as_finite_array("x0", x0)


def _map_engine(c, sigma, n_steps, n_chains, x0, burn_in, restart_every, restart_scale, rng,
                chunk_steps=1):
    c = as_finite_array("c", c)
    sigma, n_steps, n_chains, burn_in, chunk_steps = _validate_common(
        sigma, n_steps, n_chains, burn_in, chunk_steps)
    restart_every, scale = _restart_args(restart_every, restart_scale)
    eng = _Engine(c.shape + (n_chains,), c.ndim, 1, sigma, "tanh", _gain(c), _x0(x0),
                  lambda g, k: g.uniform(-scale, scale, size=(k, 1)), rng, restart_every)
    eng.c = c
    return eng, n_steps, burn_in, chunk_steps


def _collect(eng, n_steps, burn_in):
    """The whole run as one array (filled in place, block by block)."""
    eng.skip(burn_in)
    out = np.empty((n_steps,) + eng.shape)
    for s in range(0, n_steps, 65536):
        eng.fill(out[s: s + 65536])
    return out


def _chunks(eng, n_steps, burn_in, chunk_steps):
    eng.skip(burn_in)
    done = 0
    while done < n_steps:
        m = min(chunk_steps, n_steps - done)
        out = np.empty((m,) + eng.shape)
        eng.fill(out)
        done += m
        yield out


def stream_map(c, sigma, n_steps, *, n_chains=1, x0=None, burn_in=0, restart_every=None,
               restart_scale=None, rng=None, chunk_steps=65536):
    """Simulate the noisy tanh map chunk by chunk (a generator), eqs (6)-(9).

    Same arguments and result as :func:`simulate_map`, plus ``chunk_steps``: the run is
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
    return _chunks(eng, n_steps, burn_in, chunk_steps)


def simulate_map(c, sigma, n_steps, *, n_chains=1, x0=None, burn_in=0, restart_every=None,
                 restart_scale=None, rng=None):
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
    n_chains : int, default 1
        Independent chains per gain, ``>= 1``.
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

    Returns
    -------
    ndarray of shape (n_steps, *np.shape(c), n_chains)
        x_t for t = burn_in, ..., burn_in + n_steps - 1 (time first).

    Raises
    ------
    ValueError
        Non-finite ``c``, ``sigma`` or ``x0``; ``sigma < 0``; ``n_steps < 1``;
        ``n_chains < 1``; ``burn_in < 0``; ``restart_every < 1``; ``restart_scale <= 0``;
        an ``x0`` that does not broadcast.

    Notes
    -----
    Noise is drawn per chain in blocks and the update is one vectorised
    ``tanh(c * x) + noise`` over all gains and chains per step.  For long runs stream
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
    return _collect(eng, n_steps, burn_in)


def simulate_linear(c, sigma, n_steps, *, n_chains=1, x0=None, burn_in=0, rng=None):
    """Simulate the linear Gaussian channel x_{t+1} = c x_t + sigma xi_{t+1}, eqs (11)-(14).

    Parameters
    ----------
    c : float or array_like
        Gain(s); with the default ``x0`` every ``|c| < 1``.
    sigma, n_steps, n_chains, burn_in, rng
        As in :func:`simulate_map` (here ``sigma > 0`` is not required either).
    x0 : float or array_like, optional
        Initial state; default drawn per chain from the stationary density of eq. (13),
        N(0, sigma^2 / (1 - c^2)) (one standard normal per chain, scaled per gain), so the
        run is stationary from its first row.

    Returns
    -------
    ndarray of shape (n_steps, *np.shape(c), n_chains)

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
                  lambda g, k: g.standard_normal(size=(k, 1)), rng)
    if x0 is None:
        eng.x0 = eng.x0 * (sigma / np.sqrt(1.0 - cb**2))
    return _collect(eng, n_steps, burn_in)


def simulate_loop(C, sigma, n_steps, *, n_chains=1, x0=None, burn_in=0, rng=None):
    """Simulate the two-channel loop x_{t+1} = tanh(C x_t) + sigma xi_{t+1}, eqs (2)-(8).

    Parameters
    ----------
    C : array_like of shape (2, 2)
        Controller matrix of eq. (2) (eq. 3: ``C = diag(c, c)``).
    sigma, n_steps, n_chains, burn_in, rng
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
    return _collect(eng, n_steps, burn_in)


class MapStatistics(NamedTuple):
    """Streamed statistics of :func:`map_statistics` (information in units of ``base``).

    ``mi``, ``entropy``, ``conditional_entropy`` have shape ``np.shape(c)``: plug-in binned
    I(X_{t+1}; X_t), H(X_t), H(X_{t+1} | X_t) of each gain with the joint counts summed over
    its chains; the ``*_chains`` fields (shape ``(*np.shape(c), n_chains)``) are the same per
    chain, as are ``mean``, ``var`` (time averages) and ``autocorr`` (lag-1 sample
    autocorrelation).  ``history_n[k]`` pairs per chain had been counted when the pooled
    MI was ``history_mi[k]`` (shape ``(m, *np.shape(c))``) and the per-chain MI
    ``history_mi_chains[k]`` (shape ``(m, *np.shape(c), n_chains)``).  Count-based fields
    do not depend on the chunking; the moments are float sums, equal to round-off.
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


class _Moments:
    """Running sums of x - k, (x - k)^2 and lag-1 products per series (k = first value)."""

    def __init__(self):
        self.k = None

    def update(self, x):
        if self.k is None:
            self.k, self.last = x[0].copy(), np.zeros(x.shape[1:])
            self.n, self.s1, self.s2, self.s12 = 0, 0.0, 0.0, 0.0
        a = x - self.k
        self.s12 = (self.s12 + self.last * a[0] * (self.n > 0)
                    + np.einsum("t...,t...->...", a[:-1], a[1:]))
        self.s1 = self.s1 + a.sum(axis=0)
        self.s2 = self.s2 + np.einsum("t...,t...->...", a, a)
        self.n += a.shape[0]
        self.last = a[-1].copy()

    def result(self):
        n, m = self.n, self.s1 / self.n
        var = np.maximum(self.s2 / n - m * m, 0.0)
        # sum over the n-1 pairs of (a_t - m)(a_{t+1} - m); a_first = 0 by the shift
        pairs = self.s12 - m * ((self.s1 - self.last) + self.s1) + (n - 1) * m * m
        with np.errstate(invalid="ignore", divide="ignore"):
            r1 = np.where(var > 0, pairs / np.where(var > 0, n * var, 1.0), 0.0)
        return self.k + m, var, r1


def map_statistics(c, sigma, n_steps, *, n_chains=1, bins=30, range=(-1.0, 1.0),
                   x0=None, burn_in=0, restart_every=None, restart_scale=None,
                   track_every="auto", chunk_steps=None, rng=None, base=2, progress=False):
    """Binned MI, entropies and moments of long runs of the noisy tanh map, streamed.

    Simulates like :func:`simulate_map` (same arguments and streams: the numbers are those
    of the concatenated run) and feeds chunks into
    :class:`~predinfo_theory.information.StreamingBinnedMI` and running moment sums, so
    memory is one chunk, whatever ``n_steps``.  This is the paper's measurement (Sec. 4.2,
    Fig. 3): ``bins`` equal bins on ``range``, values outside clamped to the edge bins.

    Parameters
    ----------
    c, sigma, n_chains, x0, burn_in, restart_every, restart_scale, rng
        As in :func:`simulate_map`.
    n_steps : int
        Rows per chain, ``>= 2`` (``n_steps - 1`` pairs).
    bins : int, default 30
    range : (float, float), default (-1, 1)
    track_every : int, "auto" or None
        Record the pooled MI whenever the pairs per chain reach a multiple of this
        (``"auto"``: about 100 records; ``None``: none).  Independent of the chunking.
    chunk_steps : int, optional
        Rows per chunk; default keeps a chunk near 2^21 values (16 MB).
    base : float, default 2
    progress : bool, default False
        Show a tqdm progress bar.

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
    from .information import StreamingBinnedMI

    n_steps = check_int("n_steps", n_steps, minimum=2)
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
    acc = StreamingBinnedMI(bins=bins, range=range, base=base)
    mom = _Moments()
    hist_n, hist_v, hist_c = [], [], []
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=n_steps, unit="step", leave=False)
    rows = 0
    for chunk in _chunks(eng, n_steps, burn_in, chunk_steps):
        mom.update(chunk)
        cuts = [] if track_every is None else [
            r - rows for r in _ranges(rows, rows + len(chunk), track_every)]
        a = 0
        for b in cuts:
            acc.update(chunk[a:b])
            hist_n.append(acc.n_pairs)
            hist_c.append(np.asarray(acc.value()))
            hist_v.append(np.asarray(acc.value(axis=-1)))
            a = b
        if a < len(chunk):
            acc.update(chunk[a:])
        rows += len(chunk)
        if bar is not None:
            bar.update(len(chunk))
    if bar is not None:
        bar.close()
    mean, var, r1 = mom.result()
    shape = eng.shape[:-1]
    return MapStatistics(
        eng.c, np.asarray(acc.value(axis=-1)),
        np.asarray(acc.entropy(axis=-1)), np.asarray(acc.conditional_entropy(axis=-1)),
        np.asarray(acc.value()), np.asarray(acc.entropy()),
        np.asarray(acc.conditional_entropy()), mean, var, r1, acc.n_pairs,
        np.asarray(hist_n, dtype=np.int64),
        np.asarray(hist_v).reshape((len(hist_v), *shape)),
        np.asarray(hist_c).reshape((len(hist_c), *eng.shape)), float(base))


def _ranges(r0, r1, every):
    """Row counts in (r0, r1] at which the pairs (rows - 1) are a positive multiple."""
    first = max(every, -(-r0 // every) * every)
    return [p + 1 for p in range(first, r1, every)]
