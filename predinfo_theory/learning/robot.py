"""Rule (30) online in the arena robot (Secs. 4-5): :func:`learn_arena`.

The closed loop (sense, rule, physics step) runs compiled (:func:`._krun.learn_chunk` of
:mod:`predinfo_theory.arena`, issue 18), one robot after the other over each noise block.

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.arena`, :mod:`.common`.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._rng import robot_streams
from .._validation import check_int, check_positive
from . import common

__all__ = ["ArenaLearningResult", "learn_arena"]


@dataclasses.dataclass(frozen=True)
class ArenaLearningResult:
    """Result of :func:`learn_arena`.

    Attributes
    ----------
    t : ndarray (n_recorded,)
    c_trace : ndarray (n_recorded, n_chains) or (n_recorded, n_chains, 2)
        Shared gain, or per-wheel gains for ``channels="separate"``.
    poses : ndarray (n_recorded, n_chains, 3)
        Body pose at the recorded steps.
    c_final, c_mean, c_std : ndarray (n_chains,) or (n_chains, 2)
    contact_fraction : ndarray (n_chains,)
        Fraction of learning steps in contact with a wall or an obstacle.
    spatial_entropy : ndarray (n_chains,)
        Spatial entropy (bits, ``cells`` x ``cells`` grid) of a fixed-gain run at
        ``c_final`` (NaN if ``entropy_steps == 0``).
    evaluation : ArenaRun or None
        That run.
    settings : dict
    """

    t: np.ndarray
    c_trace: np.ndarray
    poses: np.ndarray
    c_final: np.ndarray
    c_mean: np.ndarray
    c_std: np.ndarray
    contact_fraction: np.ndarray
    spatial_entropy: np.ndarray
    evaluation: object
    settings: dict

    @property
    def unit(self) -> str:
        """The unit of ``spatial_entropy``: ``"bit"``."""
        return "bit"

    def __repr__(self) -> str:
        c = np.asarray(self.c_final)
        return (f"ArenaLearningResult({np.asarray(self.t).size} records, c_final "
                f"{np.round(c, 4).ravel().tolist()[:4]}{' ...' if c.size > 4 else ''}, "
                f"evaluated={self.evaluation is not None})")


def learn_arena(c0: ArrayLike, sigma: float, n_steps: int, *, eps, n_chains=None, rng=None,
                channels="shared", decimate=None, average_last=0.5, c_bounds=(-10.0, 10.0),
                arena=None, entropy_steps=None, cells=10, dt=0.01, start="random",
                progress=True) -> ArenaLearningResult:
    """Run rule (30) online in the arena robot (Secs. 4-5).

    Per step, robot i senses its wheel rates x (``World.sense``), adds its own sensor
    noise ``sigma xi`` (the controller sees ``xs = x + sigma xi``), sets ``y = tanh(c xs)``,
    updates the gain and drives (``World.step(y)``).  ``channels="shared"`` keeps C = c 1
    with ``Delta c = eps (1 - c (xs_1 y_1 + xs_2 y_2))`` (the mean of rule 30 over the two
    wheels: the gradient of the summed channel MI); ``"separate"`` learns C = diag(c_1, c_2)
    by rule 30 per wheel.

    Parameters
    ----------
    c0 : float or array_like (n_chains,)
        Initial gain(s), one per robot.
    sigma : float > 0
        Sensor noise (paper: 0.06).
    n_steps : int >= 1
    eps : float > 0
    n_chains : int >= 1, optional
        Robots (independent experiments; one chain = one robot, as in
        :func:`predinfo_theory.arena.run`); default: the length of ``c0``, else 1.
    rng : None, int, SeedSequence or Generator
        Robot ``i`` owns the stream ``as_rng(rng).spawn(n_chains)[i]``
        (:func:`predinfo_theory._rng.robot_streams`), exactly as in
        :func:`predinfo_theory.arena.run`: first its initial heading, then its sensor noise
        in consecutive blocks, so robot ``i`` starts with the same heading and sees the same
        noise as robot ``i`` of ``arena.run`` with the same ``rng``, whatever ``n_chains``.
        The evaluation run draws from a child spawned off robot 0's stream.
    channels : {"shared", "separate"}
    decimate, average_last, c_bounds
        As for :func:`predinfo_theory.learn_map`.
    arena : Arena, optional
        Default the paper's.
    start : {"random", "fixed"} or array_like
        As for :func:`predinfo_theory.arena.run`: random free positions from the robots'
        own streams by default (Sec. 4.2), the same as robot ``i`` of ``arena.run``.
    entropy_steps : int, optional
        Length of the fixed-gain evaluation run at ``c_final``: 0 (skip it: the spatial
        entropy is then NaN) or >= 2 (the shortest run with a one-step pair); default
        ``max(n_steps, 2)``.
    cells : int
        Floor cells per side of the spatial entropy (paper: 10).
    dt : float
    progress : bool, default True
        tqdm progress bar, shown once the call has run a few seconds.

    Returns
    -------
    ArenaLearningResult

    Raises
    ------
    ValueError
        Bad arguments (``entropy_steps = 1`` among them).
    LearningDiverged
        (a RuntimeError) if a gain leaves ``c_bounds``.

    Examples
    --------
    >>> r = learn_arena(1.0, 0.06, 100, eps=0.01, rng=1, entropy_steps=0)
    >>> r.c_trace.shape, bool(np.all(np.diff(r.c_trace[:, 0]) <= 0.01 + 1e-12))
    ((101, 1), True)
    """
    from ..arena import World
    from ..arena import run as arena_run
    from ..arena.world import resolve_starts

    if channels not in ("shared", "separate"):
        raise ValueError(f"channels must be 'shared' or 'separate', got {channels!r}")
    n_chains = common._infer_chains(n_chains, c0)
    c = common._per_chain("c0", c0, n_chains)
    eps = check_positive("eps", eps, maximum=common.MAX_RATE)
    sigma = check_positive("sigma", sigma, maximum=1e6)
    n_steps = check_int("n_steps", n_steps, minimum=1)
    decimate, average_last, avg_from = common._schedule(n_steps, decimate, average_last)
    entropy_steps = max(n_steps, 2) if entropy_steps is None else entropy_steps
    entropy_steps = check_int("entropy_steps", entropy_steps, minimum=0)
    if entropy_steps == 1:
        raise ValueError("entropy_steps must be 0 (no evaluation run) or >= 2 (a run with "
                         "at least one step pair), got 1")
    from ..arena.measures import FINE_BINS

    cells = check_int("cells", cells, minimum=1)
    if FINE_BINS % cells:  # checked before the run, not after it
        raise ValueError(f"cells must divide {FINE_BINS}, got {cells}")
    lo, hi = common._check_bounds(c_bounds, c)
    gens = robot_streams(rng, n_chains)
    heading = np.array([g.uniform(-np.pi, np.pi) for g in gens])
    g_eval = gens[0].spawn(1)[0]  # spawning does not consume robot 0's draws
    world = World(arena, n_chains, rng=0, dt=dt, heading=heading,
                  start=resolve_starts(arena, None, start, gens))
    loop = _Loop(world, np.stack([c, c], axis=1), n_steps, decimate, channels == "shared",
                 eps, lo, hi, avg_from)
    bar = progress_bar(progress, n_steps, f"learn_arena ({n_chains} robots)")
    done = 0
    while done < n_steps:
        nb = min(common.BLOCK, n_steps - done)
        noise = sigma * np.stack([g.standard_normal((nb, 2)) for g in gens])  # (n, nb, 2)
        loop.advance(noise, done, nb)
        done += nb
        bar.update(nb)
        if loop.stop.any():
            bar.close()
            raise loop.diverged(eps, sigma)
    bar.close()
    cc, s1, s2 = loop.cc, loop.s12[:, :2], loop.s12[:, 2:]
    contacts = loop.contacts
    mean, std = common._mean_std(s1, s2, n_steps - avg_from)
    trace = loop.rec_c
    evaluation, h = None, np.full(n_chains, np.nan)
    if entropy_steps >= 2:
        if channels == "shared":
            evaluation = arena_run(cc[:, 0], sigma, entropy_steps, n_chains=1, arena=world.arena,
                                   rng=g_eval, dt=dt,
                                   record_sensors=False, progress=progress)
        else:
            Cm = np.zeros((n_chains, 2, 2))
            Cm[:, 0, 0], Cm[:, 1, 1] = cc[:, 0], cc[:, 1]
            evaluation = arena_run(None, sigma, entropy_steps, C=Cm, n_chains=1,
                                   arena=world.arena, rng=g_eval, dt=dt,
                                   record_sensors=False, progress=progress)
        h = evaluation.spatial_entropy(cells)[:, 0]
    pick = (lambda a: a[..., 0]) if channels == "shared" else (lambda a: a)
    settings = dict(c0=c.copy(), eps=eps, sigma=sigma, n_steps=n_steps, n_chains=n_chains,
                    channels=channels, decimate=decimate, average_last=average_last,
                    c_bounds=(lo, hi), entropy_steps=entropy_steps, cells=cells, dt=dt)
    return ArenaLearningResult(loop.rec_t, pick(trace), loop.rec_p, pick(cc),
                               pick(mean), pick(std), contacts / n_steps, h, evaluation,
                               settings)


class _Loop:
    """State of :func:`learn_arena`'s closed loop, advanced block by block by the kernel."""

    def __init__(self, world, cc, n_steps, decimate, shared, eps, lo, hi, avg_from):
        n = world.n_chains
        self.world, self.cc = world, np.ascontiguousarray(cc, dtype=float)
        self.shared, self.eps, self.lo, self.hi = shared, eps, lo, hi
        self.avg_from, self.decimate = avg_from, decimate
        self.rec_t = np.arange(n_steps // decimate + 1) * decimate
        self.rec_c = np.empty((len(self.rec_t), n, 2))
        self.rec_p = np.empty((len(self.rec_t), n, 3))
        self.rec_c[0] = self.cc
        self.rec_p[0] = world.pose
        self.s12 = np.zeros((n, 4))
        self.contacts = np.zeros(n)
        self.stop = np.zeros(n, dtype=np.int64)

    def advance(self, noise, done, k):
        """``k`` steps of every robot still running (:func:`..arena._krun.learn_chunk`)."""
        from ..arena._krun import learn_chunk

        w = self.world
        p = w.params
        learn_chunk(w.state.S, w.state.in_contact, self.cc, np.ascontiguousarray(noise),
                    self.shared, self.eps, self.lo, self.hi, p.max_rate, p.com_offset, done, k,
                    self.avg_from, self.decimate, self.s12, self.contacts, self.stop,
                    self.rec_c, self.rec_p, w._kernel_args())
        w.time += k
        w._check_finite()

    def diverged(self, eps, sigma) -> common.LearningDiverged:
        """The error of the first robot (smallest index at the earliest step) that left
        c_bounds, with the trace recorded before that step."""
        step = int(self.stop[self.stop > 0].min())
        chain = int(np.flatnonzero(self.stop == step)[0])
        keep = self.rec_t < step
        return common.LearningDiverged(
            f"c left c_bounds [{self.lo}, {self.hi}] at step {step} in robot {chain} "
            f"(eps = {eps!r}, sigma = {sigma!r}); eps may be too large",
            t=self.rec_t[keep], trace=self.rec_c[keep], step=step, chain=chain,
            value=float(self.cc[chain, 0]))
