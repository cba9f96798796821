"""Closed-loop runs of the embodied experiment (Sec. 4, Figs. 3-4), streamed chunk by chunk.

Each step, for every robot (eqs 1-3 and Sec. 4): sense the wheel rates x (rate / max rate),
add the sensor noise sigma xi that the controller sees, y = tanh(C (x + sigma xi)), drive
the servos with target rate y * max rate, advance the physics by dt.  The measured sensor
series is the noisy one the controller sees (as the lpzrobots controller measured it);
the noiseless one is accumulated too (``source="clean"``).

Randomness: robot ``i`` owns the child stream ``as_rng(rng).spawn(n_chains)[i]`` (as
:class:`World`): its heading, then its noise in consecutive blocks; its random start comes
from :func:`~predinfo_theory._rng.start_stream` of it.  Robot ``i`` has the same start and
noise at every gain of a call (common random numbers), whatever ``n_chains`` or ``chunk_steps``.

The loop over robots and steps, the physics and the streamed measures run compiled
(:mod:`._krun`, issue 18); this module validates, draws the noise blocks and assembles
the :class:`ArenaRun`.

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.information`, :mod:`.measures`,
:mod:`.result` (:class:`ArenaRun`, re-exported), :mod:`.world`, :mod:`._krun`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._rng import robot_streams
from .._validation import (
    as_finite_array,
    check_flag,
    check_int,
    check_memory,
    check_positive,
    warn_sigma_swapped,
)
from ..information import StreamingBinnedMI
from . import measures
from .result import ArenaRun
from .world import World, check_headings, resolve_starts

#: largest sensor noise accepted: the sensors are O(1), tanh saturates beyond a few units
#: and sigma * xi must stay far from overflow
MAX_SIGMA = 1e6

__all__ = ["run", "ArenaRun"]


def _gains(c: ArrayLike, C: ArrayLike | None):
    if C is None:
        if c is None:
            raise ValueError("c must be given (a gain or an array of gains) when C is None")
        c = as_finite_array("c", c)
        Cm = c[..., None, None] * np.eye(2)
        return c, Cm
    if c is not None:
        raise ValueError("give either c (C = c I) or a matrix C, not both")
    Cm = as_finite_array("C", C)
    if Cm.ndim < 2 or Cm.shape[-2:] != (2, 2):
        raise ValueError(f"C must have shape (..., 2, 2), got shape {Cm.shape}")
    return np.full(Cm.shape[:-2], np.nan), Cm


def run(c: ArrayLike, sigma: float, n_steps: int, *, n_chains=None, arena=None, C=None, rng=None,
        decimate=None, record_sensors=True, record_poses=True, progress=True, chunk_steps=None,
        params=None, start="random", heading=None, dt=0.01, bins=30) -> ArenaRun:
    """Run the closed loop y = tanh(C (x + sigma xi)) of ``n_chains`` robots per gain.

    Parameters
    ----------
    c : float or array_like
        Gain(s) c of C = c I (eq. 3); pass ``c=None`` with a matrix ``C`` instead.
    sigma : float > 0
        Sensor noise seen by the controller (paper: 0.06); a ``UserWarning`` for sigma > 1
        (beyond the range of tanh: were c and sigma swapped?).
    n_steps : int >= 2
        Steps per robot (an integral float such as ``1e5`` is accepted).
    n_chains : int >= 1, optional
        Robots per gain (independent experiments; one chain = one robot, as in
        :func:`predinfo_theory.learn_arena`); default 1.
    arena : Arena, optional
        Default :meth:`Arena.paper`.
    C : array_like (2, 2) or (..., 2, 2), optional
        General controller matrices (then ``c`` must be None).
    rng : None, int, SeedSequence or Generator
    decimate : int, optional
        Keep every ``decimate``-th step of the recorded series (default: so that at most
        100 000 rows are kept).  The streamed measures use every step.
    record_sensors, record_poses : bool
        Keep the decimated noisy sensor series / poses and contact flags.
    progress : bool, default True
        tqdm progress bar over the chunks, shown once the call has run a few seconds.
    chunk_steps : int, optional
        Steps per streamed chunk (default: about 2^20 noise values per block).  The results
        do not depend on it.
    start : {"random", "fixed"} or array_like
        ``"random"`` (default, Sec. 4.2): random free positions from the robots' streams
        (:func:`~.world.random_starts`), the same at every gain; ``"fixed"`` (or None):
        ``arena.start``; or positions / poses as for :class:`World`.
    params, heading, dt
        As for :class:`World`.
    bins : int
        Sensor bins of the MI and entropies (paper: 30 on [-1, 1]).

    Returns
    -------
    ArenaRun

    Raises
    ------
    ValueError
        Bad gains, sizes, sigma <= 0, or a start in collision (see :class:`World`).

    Examples
    --------
    >>> r = run(0.5, 0.06, 400, n_chains=2, rng=3)
    >>> r.mutual_information().shape, r.sensors.shape, r.poses.shape
    ((2, 2), (400, 2, 2), (400, 2, 3))
    >>> bool(np.all(r.distance() < 5.0))   # at c = 0.5 the robot stays near its start
    True
    """
    c_arr, Cm = _gains(c, C)
    n_steps = check_int("n_steps", n_steps, minimum=2)
    n_chains = 1 if n_chains is None else check_int("n_chains", n_chains, minimum=1)
    sigma = check_positive("sigma", sigma, maximum=MAX_SIGMA)
    warn_sigma_swapped(sigma, c_arr, stacklevel=3)
    bins = check_int("bins", bins, minimum=2)
    flags = [check_flag(name, v) for name, v in (("record_sensors", record_sensors),
                                                 ("record_poses", record_poses),
                                                 ("progress", progress))]
    n_gain = int(np.prod(c_arr.shape, dtype=np.int64))
    if n_gain == 0:
        name = "c" if C is None else "C"
        raise ValueError(f"{name} must hold at least one gain, got shape {np.shape(c_arr)}")
    N = n_gain * n_chains
    if decimate is None:
        decimate = max(1, math.ceil(n_steps / 100_000))
    decimate = check_int("decimate", decimate, minimum=1)
    if chunk_steps is None:
        chunk_steps = int(np.clip((1 << 20) // (n_chains * 2), 64, 20_000))
    chunk_steps = check_int("chunk_steps", chunk_steps, minimum=1)
    _check_size(N, n_steps, decimate, bins, chunk_steps, n_chains, *flags[:2])
    children = robot_streams(rng, n_chains)
    acc = _Streams(_world(arena, children, n_gain, params, start, heading, dt),
                   Cm.reshape(n_gain, 2, 2), n_chains, n_steps, decimate, bins, *flags[:2])
    m = min(chunk_steps, n_steps)
    noise = np.empty((n_chains, m, 2))  # robot-major: each robot reads its block in order
    bar = progress_bar(flags[2], n_steps, f"arena run ({N} robots)")
    t0 = 0
    while t0 < n_steps:
        k = min(m, n_steps - t0)
        for i, g in enumerate(children):  # each robot's own stream, in consecutive blocks
            noise[i, :k, :] = g.standard_normal((k, 2))
        acc.advance(noise, sigma, t0, k)
        t0 += k
        bar.update(k)
    bar.close()
    return acc.result(c_arr, Cm, sigma, (*c_arr.shape, n_chains))


def _check_size(N, n_steps, decimate, bins, chunk_steps, n_chains, rec_s, rec_p):
    n_rec = (n_steps + decimate - 1) // decimate
    per_robot = (8 * measures.FINE_BINS ** 2 + 8 * (2 * 2 * bins * bins)
                 + n_rec * 8 * (2 * rec_s + 3 * rec_p))
    check_memory("n_steps * n_chains * gains (recorded series, buffers) and bins**2",
                 4096.0 * N + float(N) * per_robot
                 + 16.0 * min(chunk_steps, n_steps) * n_chains,
                 alternative="record_sensors=False, record_poses=False, a larger decimate "
                             "or fewer chains per call")


def _world(arena, children, n_gain, params, start, heading, dt) -> World:
    """The World of all (gain, robot) pairs: robot i's heading drawn first from its stream."""
    n_chains = len(children)
    th0 = np.array([g.uniform(-np.pi, np.pi) for g in children])
    if heading is not None:
        th0 = check_headings(heading, n_chains)
    start = resolve_starts(arena, params, start, children)
    if start is not None:
        s = as_finite_array("start", start)
        if s.ndim not in (1, 2) or (s.ndim == 2 and s.shape[0] != n_chains):
            raise ValueError(f"start must have shape (2,), (3,), ({n_chains}, 2) or "
                             f"({n_chains}, 3), got shape {s.shape}")
        s = np.broadcast_to(s, (n_chains, s.shape[-1]))
        start = np.tile(s, (n_gain, 1))
    return World(arena, n_gain * n_chains, params=params, start=start, dt=dt,
                 heading=np.tile(th0, n_gain), rng=0)


class _Streams:
    """The streamed measures and recorded series of a run, accumulated by the kernel."""

    def __init__(self, world, Cg, n_chains, n_steps, decimate, bins, rec_s, rec_p):
        N = world.n_chains
        p, a = world.params, world.arena
        self.world, self.n_steps, self.decimate, self.bins = world, n_steps, decimate, bins
        self.robot_of = np.tile(np.arange(n_chains), len(Cg))  # world robot -> stream
        self.C = np.ascontiguousarray(np.repeat(Cg, n_chains, axis=0))  # (N, 2, 2)
        self.diag = bool(np.all(self.C[:, 0, 1] == 0) and np.all(self.C[:, 1, 0] == 0))
        nf = measures.FINE_BINS
        self.f = np.array([p.max_rate, p.com_offset, measures.BLOCK_SPEED * p.max_speed,
                           measures.BLOCK_TURN * p.max_speed / p.half_track,
                           measures.BLOCK_WHEEL * p.max_rate, a.half_width, a.half_height,
                           nf, -1.0, bins / 2.0, bins, decimate, measures.DEADLOCK_STEPS])
        self.ia = np.zeros((N, 5), dtype=np.int64)
        self.acc = np.zeros((N, 4))
        self.acc[:, 2:4] = world.pose[:, :2]
        self.visits = np.zeros((N, nf * nf), dtype=np.int64)
        self.mi = np.zeros((2, N, 2, bins * bins), dtype=np.int64)
        self.prev_bin = np.full((2, N, 2), -1, dtype=np.int64)
        n_rec = (n_steps + decimate - 1) // decimate
        self.rec_s = np.empty((n_rec if rec_s else 0, N, 2))
        self.rec_p = np.empty((n_rec if rec_p else 0, N, 3))
        self.rec_c = np.zeros((n_rec if rec_p else 0, N), dtype=bool)
        self.keep = (rec_s, rec_p)
        self.bad = np.zeros(N, dtype=bool)

    def advance(self, noise, sigma, t0, k):
        """``k`` steps of every robot (the kernel), then stop on a non-finite state."""
        from ._krun import run_chunk

        w = self.world
        st = w.state
        run_chunk(st.S, st.in_contact, self.C, self.diag, noise, self.robot_of, sigma, t0, k,
                  self.f, self.ia, self.acc, self.visits, self.mi, self.prev_bin, self.rec_s,
                  self.rec_p, self.rec_c, self.bad, w._kernel_args())
        w.time += k
        w._check_finite()  # a non-finite state stops the run, naming the robot

    def result(self, c_arr, Cm, sigma, shape) -> ArenaRun:
        def shaped(a, tail=()):
            return a.reshape(*shape, *tail)

        def rec(a, keep):
            return a.reshape(a.shape[0], *shape, *a.shape[2:]) if keep else None

        w, ia = self.world, self.ia
        mi = [_counts_to_mi(self.mi[j], self.prev_bin[j], shape, self.bins, self.n_steps)
              for j in range(2)]
        return ArenaRun(c=c_arr, C=Cm, n_steps=self.n_steps, n_chains=shape[-1], sigma=sigma,
                        dt=w.dt, decimate=self.decimate, arena=w.arena,
                        sensors=rec(self.rec_s, self.keep[0]),
                        poses=rec(self.rec_p, self.keep[1]),
                        contact=rec(self.rec_c, self.keep[1]), mi_counts=mi[0],
                        mi_counts_clean=mi[1], visits=shaped(self.visits, (-1,)),
                        path_length=shaped(self.acc[:, 0].copy()),
                        contact_steps=shaped(ia[:, 0].copy()),
                        blocked_steps=shaped(ia[:, 1].copy()),
                        deadlock_steps=shaped(ia[:, 2].copy()),
                        longest_blocked_steps=shaped(ia[:, 4].copy()),
                        max_penetration_depth=shaped(self.acc[:, 1].copy()))


def _counts_to_mi(counts, last, shape, bins, n_steps) -> StreamingBinnedMI:
    """A :class:`StreamingBinnedMI` holding the kernel's joint counts (N, 2, bins**2) of the
    series ``(n_steps, *shape, 2)``, as if the series had been fed to ``update``."""
    mi = StreamingBinnedMI(bins=bins, value_range=(-1.0, 1.0), lag=1)
    mi._init_shape((*shape, 2))
    mi._counts[:] = counts.ravel()
    mi._n_pairs = n_steps - 1
    mi._tail = last.reshape(1, -1).copy()
    return mi
