"""The stepping engine behind :mod:`predinfo_theory.simulate`.

:class:`_Engine` advances ``x_{t+1} = f(x_t) + sigma xi_{t+1}`` for many chains block by
block, with the per-chain noise and state streams of the determinism rule in
:mod:`.simulators`' docstring; the ``_map_engine`` / ``_collect`` / ``_chunks`` helpers
build and drive it for the public simulators and for :mod:`.statistics`.

May import: numpy, :mod:`predinfo_theory._rng`, :mod:`predinfo_theory._validation`.
"""

from __future__ import annotations

import numpy as np

from .._rng import chain_streams
from .._validation import as_finite_array, check_int, check_memory, check_positive

#: noise values drawn per block (all chains), and chains per tile of the noise transpose
_BLOCK_VALUES = 1 << 21
_TILE = 64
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
    ``kind`` selects f: ``"tanh"`` f(x) = tanh(gain x), ``"linear"`` f(x) = gain x,
    ``"matrix"`` f(x) = tanh(x @ gain) (gain = C^T).  ``draw_state(gen, k)`` returns k
    random states of one chain, shape (k, dim).  ``c`` (the gains as given) is kept for
    the callers' records; ``x0_scale`` multiplies the random initial states.  Every
    attribute is set here; the stepping methods only advance the state.
    """

    def __init__(self, shape, n_lead, dim, sigma, kind, gain, x0, draw_state, rng,
                 restart_every=None, *, c=None, x0_scale=None):
        self.shape, self.dim, self.sigma, self.kind = shape, dim, sigma, kind
        self.c = c  # the gains as given (for the callers' records)
        self.gain = gain
        self.n_chains = shape[n_lead]
        self.bshape = (1,) * n_lead + (self.n_chains,) + ((dim,) if dim > 1 else ())
        n_state = float(np.prod(shape, dtype=float))
        check_memory("n_chains (times the number of gains)",
                     _STREAM_BYTES * float(self.n_chains) + 8.0 * 4 * n_state,
                     alternative="fewer chains per call (chains are independent: split "
                                 "them over several calls, or use map_statistics)")
        self.noise, self.states = _chain_streams(rng, self.n_chains)
        self.draw_state, self.restart_every = draw_state, restart_every
        self.t = 0  # global index of the next row
        self.block = int(np.clip(_BLOCK_VALUES // (self.n_chains * dim), 256, 8192))
        self.x = None
        self.tmp = np.empty(shape)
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
    scale = 1.0 if restart_scale is None else check_positive("restart_scale", restart_scale,
                                                             maximum=MAX_SIGMA)
    return restart_every, scale


def _gain(c):
    """c broadcast against the chain axis (a Python float for one gain: faster multiply)."""
    return float(c) if c.ndim == 0 else c[..., None]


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


def _collect(eng, n_steps, burn_in):
    """The whole run as one array (filled in place, block by block)."""
    check_memory("n_steps * n_chains (times the number of gains)",
                 8.0 * n_steps * float(np.prod(eng.shape, dtype=float)), alternative=STREAMING)
    eng.skip(burn_in)
    out = np.empty((n_steps,) + eng.shape)
    for s in range(0, n_steps, 65536):
        eng.fill(out[s: s + 65536])
    return out


def _chunks(eng, n_steps, burn_in, chunk_steps):
    """The run as a generator of chunks (the chunk size is checked now, not lazily)."""
    check_memory("chunk_steps * n_chains (times the number of gains)",
                 8.0 * min(chunk_steps, n_steps) * float(np.prod(eng.shape, dtype=float)),
                 alternative="a smaller chunk_steps")
    return _chunk_gen(eng, n_steps, burn_in, chunk_steps)


def _chunk_gen(eng, n_steps, burn_in, chunk_steps):
    eng.skip(burn_in)
    done = 0
    while done < n_steps:
        m = min(chunk_steps, n_steps - done)
        out = np.empty((m,) + eng.shape)
        eng.fill(out)
        done += m
        yield out

