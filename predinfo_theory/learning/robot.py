"""Rule (30) online in the arena robot (Secs. 4-5): :func:`learn_arena`.

May import: numpy, :mod:`predinfo_theory._validation`, :mod:`predinfo_theory.arena`,
:mod:`.common`.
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


def learn_arena(c0: ArrayLike, sigma: float, n_steps: int, *, eps, n_chains=None, rng=None,
                channels="shared", decimate=None, average_last=0.5, c_bounds=(-10.0, 10.0),
                arena=None, entropy_steps=None, cells=10, dt=0.01,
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
    entropy_steps : int, optional
        Length of the fixed-gain evaluation run at ``c_final`` (default ``n_steps``;
        0 skips it).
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
        Bad arguments; LearningDiverged if a gain leaves ``c_bounds``.

    Examples
    --------
    >>> r = learn_arena(1.0, 0.06, 100, eps=0.01, rng=1, entropy_steps=0)
    >>> r.c_trace.shape, bool(np.all(np.diff(r.c_trace[:, 0]) <= 0.01 + 1e-12))
    ((101, 1), True)
    """
    from ..arena import World
    from ..arena import run as arena_run

    if channels not in ("shared", "separate"):
        raise ValueError(f"channels must be 'shared' or 'separate', got {channels!r}")
    n_robots = common._infer_chains(n_chains, c0)
    c = common._per_chain("c0", c0, n_robots)
    eps = check_positive("eps", eps, maximum=common.MAX_RATE)
    sigma = check_positive("sigma", sigma, maximum=1e6)
    n_steps = check_int("n_steps", n_steps, minimum=1)
    decimate, average_last, avg_from = common._schedule(n_steps, decimate, average_last)
    entropy_steps = n_steps if entropy_steps is None else entropy_steps
    entropy_steps = check_int("entropy_steps", entropy_steps, minimum=0)
    from ..arena.measures import FINE_BINS

    cells = check_int("cells", cells, minimum=1)
    if FINE_BINS % cells:  # checked before the run, not after it
        raise ValueError(f"cells must divide {FINE_BINS}, got {cells}")
    lo, hi = common._check_bounds(c_bounds, c)
    gens = robot_streams(rng, n_robots)
    heading = np.array([g.uniform(-np.pi, np.pi) for g in gens])
    g_eval = gens[0].spawn(1)[0]  # spawning does not consume robot 0's draws
    world = World(arena, n_robots, rng=0, dt=dt, heading=heading)
    cc = np.stack([c, c], axis=1)  # per-wheel gains (equal for "shared")
    rec_t, rec_c, rec_p = [0], [cc.copy()], [world.pose]
    s1 = np.zeros((n_robots, 2))
    s2 = np.zeros((n_robots, 2))
    contacts = np.zeros(n_robots)
    bar = progress_bar(progress, n_steps, f"learn_arena ({n_robots} robots)")
    done = 0
    while done < n_steps:
        nb = min(common.BLOCK, n_steps - done)
        noise = sigma * np.stack([g.standard_normal((nb, 2)) for g in gens], axis=1)
        for i in range(nb):
            xs = world.sense() + noise[i]
            y = np.tanh(cc * xs)
            prod = cc * xs * y
            if channels == "shared":
                cc = cc + eps * (1.0 - prod.sum(axis=1, keepdims=True))
            else:
                cc = cc + eps * (1.0 - 2.0 * prod)
            world.step(y)
            contacts += world.in_contact
            step = done + i + 1
            if not np.all((cc >= lo) & (cc <= hi)):
                chain = int(np.argwhere(~((cc >= lo) & (cc <= hi)).all(axis=1))[0, 0])
                bar.close()
                raise common.LearningDiverged(
                    f"c left c_bounds [{lo}, {hi}] at step {step} in robot {chain} "
                    f"(eps = {eps!r}, sigma = {sigma!r}); eps may be too large",
                    t=np.array(rec_t), trace=np.array(rec_c), step=step, chain=chain,
                    value=float(cc[chain, 0]))
            if step > avg_from:
                s1 += cc
                s2 += cc * cc
            if step % decimate == 0:
                rec_t.append(step)
                rec_c.append(cc.copy())
                rec_p.append(world.pose)
        done += nb
        bar.update(nb)
    bar.close()
    mean, std = common._mean_std(s1, s2, n_steps - avg_from)
    trace = np.array(rec_c)
    evaluation, h = None, np.full(n_robots, np.nan)
    if entropy_steps >= 2:
        if channels == "shared":
            evaluation = arena_run(cc[:, 0], sigma, entropy_steps, n_chains=1, arena=world.arena,
                                   rng=g_eval, dt=dt,
                                   record_sensors=False, progress=progress)
        else:
            Cm = np.zeros((n_robots, 2, 2))
            Cm[:, 0, 0], Cm[:, 1, 1] = cc[:, 0], cc[:, 1]
            evaluation = arena_run(None, sigma, entropy_steps, C=Cm, n_chains=1,
                                   arena=world.arena, rng=g_eval, dt=dt,
                                   record_sensors=False, progress=progress)
        h = evaluation.spatial_entropy(cells)[:, 0]
    pick = (lambda a: a[..., 0]) if channels == "shared" else (lambda a: a)
    settings = dict(c0=c.copy(), eps=eps, sigma=sigma, n_steps=n_steps, n_chains=n_robots,
                    channels=channels, decimate=decimate, average_last=average_last,
                    c_bounds=(lo, hi), entropy_steps=entropy_steps, cells=cells, dt=dt)
    return ArenaLearningResult(np.array(rec_t), pick(trace), np.array(rec_p), pick(cc),
                               pick(mean), pick(std), contacts / n_steps, h, evaluation,
                               settings)
