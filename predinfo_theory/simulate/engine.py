"""The stepping engine behind :mod:`predinfo_theory.simulate`.

:class:`_Engine` advances ``x_{t+1} = f(x_t) + sigma xi_{t+1}`` for many chains block by
block, with the per-chain noise and state streams of the determinism rule in
:mod:`.simulators`' docstring; the ``_map_engine`` / ``_collect`` / ``_chunks`` helpers
build and drive it for the public simulators and for :mod:`.statistics`.

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`,
:mod:`._kernel` (inside :class:`_Engine`, so numba loads on first use).
"""

from __future__ import annotations

import numpy as np

from .._progress import progress_bar
from .._rng import chain_streams
from .._validation import as_finite_array, check_int, check_memory, check_positive

#: noise values drawn per block (all chains): a block is at most 2^21 values (16 MB)
_BLOCK_VALUES = 1 << 21
#: bytes per chain of its two random streams (Generator + PCG64 + SeedSequence, measured
#: ~1.4 KB each), for the up-front size check
_STREAM_BYTES = 4096
#: largest noise amplitude and restart half-width accepted (sigma * xi must not overflow)
MAX_SIGMA = 1e100
STREAMING = ("stream_map (yields chunks) or map_statistics (streamed MI, entropies), or "
             "fewer chains per call")


def _validate_common(sigma, n_steps, n_chains, burn_in, chunk_steps=1):
    sigma = check_positive("sigma", sigma, allow_zero=True, maximum=MAX_SIGMA)
    n_steps = check_int("n_steps", n_steps, minimum=1)
    n_chains = 1 if n_chains is None else check_int("n_chains", n_chains, minimum=1)
    burn_in = check_int("burn_in", burn_in, minimum=0)
    chunk_steps = check_int("chunk_steps", chunk_steps, minimum=1)
    return sigma, n_steps, n_chains, burn_in, chunk_steps


def _chain_streams(rng, n_chains):
    """(noise generators, state generators), one of each per chain (module docstring)."""
    return chain_streams(rng, n_chains)


class _Engine:
    """Advance x_{t+1} = f(x_t) + sigma xi_{t+1} for all chains, block by block.

    ``shape`` is the state shape ``(*lead, n_chains, *trail)``; the noise of chain ``i`` has
    ``dim`` values per step, laid out in the trailing axes (``trail == (dim,)`` if dim > 1).
    ``kind`` selects f and its compiled kernel in :mod:`._kernel`: ``"tanh"`` f(x) =
    tanh(gain x) (eq. 6), ``"linear"`` f(x) = gain x (eq. 11), ``"matrix"`` f(x) =
    tanh(x @ gain) (eq. 2, gain = C^T).  ``draw_state(gen, k)`` returns k random states of
    one chain, shape (k, dim).  ``c`` (the gains as given) is kept for the callers'
    records; ``x0_scale`` multiplies the random initial states.  Every attribute is set
    here; the stepping methods only advance the state.
    """

    def __init__(self, shape, n_lead, dim, sigma, kind, gain, x0, draw_state, rng,
                 restart_every=None, *, c=None, x0_scale=None):
        from . import _kernel  # numba loads here, on first use (not at import)

        self.shape, self.dim, self.sigma, self.kind = shape, dim, float(sigma), kind
        self.c = c  # the gains as given (for the callers' records)
        self.n_chains = shape[n_lead]
        self.bshape = (1,) * n_lead + (self.n_chains,) + ((dim,) if dim > 1 else ())
        # the kernels' view of a row: (gains, chains) for the 1-D maps, (chains, 2) for
        # the loop; their parameter: the flat gains, or C^T
        if kind == "matrix":
            self.kshape, self.gain = (self.n_chains, dim), np.ascontiguousarray(gain, float)
            self.kernel = _kernel.loop_rows
        else:
            g = np.ascontiguousarray(np.reshape(gain, -1), dtype=float)
            self.kshape, self.gain = (g.size, self.n_chains), g
            self.kernel = _kernel.map_rows if kind == "tanh" else _kernel.linear_rows
        n_state = float(np.prod(shape, dtype=float))
        check_memory("n_chains (times the number of gains)",
                     _STREAM_BYTES * float(self.n_chains) + 8.0 * 4 * n_state,
                     alternative="fewer chains per call (chains are independent: split "
                                 "them over several calls, or use map_statistics)")
        self.noise, self.states = _chain_streams(rng, self.n_chains)
        self.draw_state, self.restart_every = draw_state, restart_every
        self.t = 0  # global index of the next row
        self.block = int(np.clip(_BLOCK_VALUES // (self.n_chains * dim), 256, 65536))
        self.x = np.empty(self.kshape)  # the last row, in the kernels' layout
        self.buf = None
        if x0 is None:
            self.x0 = self._states(1)[0]
            if x0_scale is not None:  # e.g. the stationary sd of the linear channel
                self.x0 = self.x0 * x0_scale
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

    def skip(self, n, bar=None):
        """Advance ``n`` rows without keeping them (burn-in), counting them on ``bar``."""
        buf = np.empty((min(n, self.block),) + self.shape)
        while n > 0:
            m = min(n, self.block)
            self.fill(buf[:m])
            n -= m
            if bar is not None:
                bar.update(m)

    def fill(self, out):
        """Write the next ``len(out)`` rows into ``out`` (C-contiguous, time first)."""
        if not out.flags.c_contiguous:  # the kernels write through a reshaped view
            raise ValueError("out must be C-contiguous")
        n = out.shape[0]
        rows = out.reshape((n,) + self.kshape)
        start = 0
        if self.t == 0 and n:
            out[0] = self.x0
            self.x[...] = rows[0]
            start = 1
        nc, dim, block = self.n_chains, self.dim, self.block
        if self.buf is None or self.buf.shape[1] < min(block, n) * dim:
            self.buf = np.empty((nc, min(block, n) * dim))  # reused: no page faults
        buf = self.buf
        for s in range(start, n, block):
            e = min(n, s + block)
            m = e - s
            for i, g in enumerate(self.noise):
                g.standard_normal(out=buf[i, : m * dim])
            restarts = self._restart_rows(s, e)
            fresh = self._states(len(restarts)) if restarts else None
            a = s
            for k, r in enumerate([*restarts, e]):
                self.kernel(rows[a:r], buf, a - s, self.sigma, self.gain, self.x)
                if r < e:  # a restart replaces the updated state by a fresh random one
                    out[r] = fresh[k]
                    self.x[...] = rows[r]
                a = r + 1
        self.t += n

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
    scale = 1.0 if restart_scale is None else check_positive("restart_scale", restart_scale,
                                                             maximum=MAX_SIGMA)
    return restart_every, scale


def _gain(c):
    """The gains as the kernels take them: flat, float64 (chains share them)."""
    return np.ascontiguousarray(np.reshape(c, -1), dtype=float)


def _x0(x0):
    if x0 is None:
        return None
    x = as_finite_array("x0", x0)
    if x.size and np.max(np.abs(x)) > MAX_SIGMA:  # its moments must stay finite
        raise ValueError(f"x0 must lie within [-{MAX_SIGMA:g}, {MAX_SIGMA:g}], got {x0!r}")
    return x


def _map_engine(c, sigma, n_steps, n_chains, x0, burn_in, restart_every, restart_scale, rng,
                chunk_steps=1):
    c = as_finite_array("c", c)
    sigma, n_steps, n_chains, burn_in, chunk_steps = _validate_common(
        sigma, n_steps, n_chains, burn_in, chunk_steps)
    restart_every, scale = _restart_args(restart_every, restart_scale)
    eng = _Engine(c.shape + (n_chains,), c.ndim, 1, sigma, "tanh", _gain(c), _x0(x0),
                  lambda g, k: g.uniform(-scale, scale, size=(k, 1)), rng, restart_every, c=c)
    return eng, n_steps, burn_in, chunk_steps


def _collect(eng, n_steps, burn_in, progress=True, desc="simulate"):
    """The whole run as one array (filled in place, block by block); the progress bar
    counts the burn-in and the kept rows (it appears once the call has run a few
    seconds, :mod:`predinfo_theory._progress`)."""
    check_memory("n_steps * n_chains (times the number of gains)",
                 8.0 * n_steps * float(np.prod(eng.shape, dtype=float)), alternative=STREAMING)
    bar = progress_bar(progress, burn_in + n_steps, desc)
    try:
        eng.skip(burn_in, bar)
        out = np.empty((n_steps,) + eng.shape)
        for s in range(0, n_steps, 65536):
            eng.fill(out[s: s + 65536])
            bar.update(min(65536, n_steps - s))
    finally:
        bar.close()
    return out


def _chunks(eng, n_steps, burn_in, chunk_steps, progress=True):
    """The run as a generator of chunks (the chunk size is checked now, not lazily)."""
    check_memory("chunk_steps * n_chains (times the number of gains)",
                 8.0 * min(chunk_steps, n_steps) * float(np.prod(eng.shape, dtype=float)),
                 alternative="a smaller chunk_steps")
    if not isinstance(progress, bool):  # checked now, like the other arguments
        raise ValueError(f"progress must be True or False, got {progress!r}")
    return _chunk_gen(eng, n_steps, burn_in, chunk_steps, progress)


def _chunk_gen(eng, n_steps, burn_in, chunk_steps, progress):
    bar = progress_bar(progress, burn_in + n_steps, "stream_map")
    try:
        eng.skip(burn_in, bar)
        done = 0
        while done < n_steps:
            m = min(chunk_steps, n_steps - done)
            out = np.empty((m,) + eng.shape)
            eng.fill(out)
            done += m
            bar.update(m)
            yield out
    finally:
        bar.close()

