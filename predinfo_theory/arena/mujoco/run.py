"""The closed loop of :func:`predinfo_theory.arena.run` on the MuJoCo robot (issue 23 item 2).

:func:`run_mujoco` has :func:`~predinfo_theory.arena.run`'s signature and returns the same
:class:`~predinfo_theory.arena.run.ArenaRun` (sensor MI and entropies on the 30 bins,
spatial entropy, contacts, blocked spells and deadlocks, recorded series), so every
measure and plot works on both engines.  Each step, for every robot: x = wheel rate /
max_rate (MuJoCo's ``jointvel``), the controller sees x + sigma xi, y = tanh(C (x + sigma
xi)), the servos get the target y * max_rate, MuJoCo advances ``dt``.

Randomness is :func:`~predinfo_theory.arena.run`'s: robot ``i`` owns
``robot_streams(rng, n_chains)[i]`` (its heading first, then its noise in consecutive
blocks), the same at every gain of a call.  With ``layout="separate"`` robot i's run is
the same whatever ``n_chains``.

Differences from the numpy arena (measured, not tuned away): the contact is soft
(MuJoCo's default ``solref``), collisions are inelastic (no restitution 0.2), the body
pitches and rolls on its wheels and skid, and the blocked test uses the body-centre
velocity (the numpy arena uses the centre of mass, 0.018 ahead).

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._rng`,
:mod:`predinfo_theory._validation`, :mod:`predinfo_theory.arena.geometry`,
:mod:`predinfo_theory.arena.robot`, :mod:`predinfo_theory.arena.measures`,
:mod:`predinfo_theory.arena.run`, :mod:`predinfo_theory.arena.world`, :mod:`.engine`.
"""

from __future__ import annotations

import math

import numpy as np

from ..._progress import progress_bar
from ..._rng import robot_streams
from ..._validation import as_finite_array, check_choice, check_flag, check_int, check_positive
from .. import measures
from ..geometry import Arena
from ..robot import RobotParams
from ..run import MAX_SIGMA, ArenaRun, _counts_to_mi, _gains
from ..world import resolve_starts
from .engine import LAYOUTS, Scene

__all__ = ["run_mujoco"]


def _bins(v, bins):
    """Bins of ``v`` on [-1, 1] (:func:`predinfo_theory.information.streaming.bin_index`).

    Edge-clamped; NaN goes to bin 0.
    """
    t = np.nan_to_num((v + 1.0) * (bins / 2.0), nan=0.0)
    return np.clip(np.floor(t), 0, bins - 1).astype(np.int64)


def _start(arena, start, n_chains):
    if start is None:
        return np.tile(np.asarray(arena.start, float), (n_chains, 1))
    s = as_finite_array("start", start)
    if s.ndim == 1 and s.shape[0] in (2, 3):
        return np.tile(s[:2], (n_chains, 1))
    if s.ndim == 2 and s.shape[0] == n_chains and s.shape[1] in (2, 3):
        return s[:, :2].copy()
    raise ValueError(f"start must have shape (2,), (3,), ({n_chains}, 2) or ({n_chains}, 3), "
                     f"got shape {s.shape}")


def run_mujoco(c, sigma, n_steps, *, n_chains=None, arena=None, C=None, rng=None,
               decimate=None, record_sensors=True, record_poses=True, progress=True,
               chunk_steps=None, params=None, start="random", heading=None, dt=0.01, bins=30,
               substeps=5, layout="separate") -> ArenaRun:
    """Run y = tanh(C (x + sigma xi)) of ``n_chains`` MuJoCo robots per gain.

    Parameters
    ----------
    c, sigma, n_steps, n_chains, arena, C, rng, decimate, record_sensors, record_poses,
    progress, chunk_steps, params, start, heading, dt, bins
        As for :func:`predinfo_theory.arena.run` (``start`` is the body centre; a third
        column, if given, is ignored: give ``heading``).
    substeps : int >= 1
        MuJoCo steps per controller step (timestep ``dt / substeps``; default 5: 2 ms).
    layout : {"separate", "shared"}
        One one-robot model per robot (robot i independent of the others to the bit) or
        one model holding all robots (one ``mj_step`` call; robots do not collide).

    Returns
    -------
    ArenaRun
        Streamed measures, every step; ``max_penetration_depth`` is MuJoCo's contact depth.

    Raises
    ------
    ValueError
        Bad gains, sizes, ``sigma <= 0``, ``substeps`` or ``layout`` (naming the argument).
    ImportError
        mujoco is not installed (``pip install "predinfo_theory[mujoco]"``).

    Examples
    --------
    >>> r = run_mujoco(0.5, 0.06, 200, n_chains=2, rng=3, progress=False)  # doctest: +SKIP
    >>> r.mutual_information().shape                                       # doctest: +SKIP
    (2, 2)
    """
    c_arr, Cm = _gains(c, C)
    n_steps = check_int("n_steps", n_steps, minimum=2)
    n_chains = 1 if n_chains is None else check_int("n_chains", n_chains, minimum=1)
    sigma = check_positive("sigma", sigma, maximum=MAX_SIGMA)
    bins = check_int("bins", bins, minimum=2)
    substeps = check_int("substeps", substeps, minimum=1, maximum=1000)
    layout = check_choice("layout", layout, LAYOUTS)
    rec_s, rec_p, prog = (check_flag(n, v) for n, v in (
        ("record_sensors", record_sensors), ("record_poses", record_poses),
        ("progress", progress)))
    arena = Arena.paper() if arena is None else arena
    params = RobotParams() if params is None else params
    if not isinstance(arena, Arena):
        raise ValueError(f"arena must be an Arena, got {arena!r}")
    if not isinstance(params, RobotParams):
        raise ValueError(f"params must be a RobotParams, got {params!r}")
    dt = check_positive("dt", dt, maximum=1.0)
    n_gain = int(np.prod(c_arr.shape, dtype=np.int64))
    if n_gain == 0:
        raise ValueError(f"{'c' if C is None else 'C'} must hold at least one gain, "
                         f"got shape {np.shape(c_arr)}")
    if decimate is None:
        decimate = max(1, math.ceil(n_steps / 100_000))
    decimate = check_int("decimate", decimate, minimum=1)
    chunk_steps = check_int("chunk_steps", 2000 if chunk_steps is None else chunk_steps,
                            minimum=1)
    N = n_gain * n_chains
    if N * (n_steps // decimate) * 5 > 2e8 and (rec_s or rec_p):
        raise ValueError(f"n_steps * n_chains * gains = {n_steps * N} recorded values are "
                         "too many: pass record_sensors=False, record_poses=False or a "
                         "larger decimate")
    children = robot_streams(rng, n_chains)
    th0 = np.array([g.uniform(-np.pi, np.pi) for g in children])
    if heading is not None:
        th0 = as_finite_array("heading", heading)
        th0 = np.broadcast_to(th0, (n_chains,)) if th0.ndim == 0 else th0
        if th0.shape != (n_chains,):
            raise ValueError(f"heading must have shape () or ({n_chains},), got {heading!r}")
    xy = _start(arena, resolve_starts(arena, params, start, children), n_chains)
    for i, (sx, sy) in enumerate(xy):
        if arena.clearance(sx, sy) < params.bounding_radius:
            raise ValueError(f"start of robot {i} ({sx:g}, {sy:g}) is within the robot's "
                             f"radius {params.bounding_radius:.3g} of an obstacle or wall")
    scene = Scene(arena, params, np.tile(xy, (n_gain, 1)), np.tile(th0, n_gain), dt,
                  substeps, layout)
    acc = _Acc(N, n_steps, decimate, bins, rec_s, rec_p, arena, params, scene)
    Cg = np.repeat(Cm.reshape(n_gain, 2, 2), n_chains, axis=0)  # (N, 2, 2)
    robot_of = np.tile(np.arange(n_chains), n_gain)
    bar = progress_bar(prog, n_steps, f"mujoco run ({N} robots)")
    t0, m = 0, min(chunk_steps, n_steps)
    rate = params.max_rate
    while t0 < n_steps:
        k = min(m, n_steps - t0)
        noise = np.stack([g.standard_normal((k, 2)) for g in children])[robot_of]  # (N,k,2)
        for t in range(k):
            x = scene.spin() / rate
            xn = x + sigma * noise[:, t]
            target = np.tanh(np.einsum("nij,nj->ni", Cg, xn)) * rate
            scene.step(target)
            acc.add(t0 + t, x, xn, *scene.state(), scene.spin())
        t0 += k
        bar.update(k)
    bar.close()
    return acc.result(c_arr, Cm, sigma, dt, (*c_arr.shape, n_chains))


class _Acc:
    """Streamed measures of a MuJoCo run, in the layout of :class:`ArenaRun`."""

    def __init__(self, N, n_steps, decimate, bins, rec_s, rec_p, arena, params, scene):
        self.N, self.n_steps, self.dec, self.bins = N, n_steps, decimate, bins
        self.arena, self.keep = arena, (rec_s, rec_p)
        p = params
        self.v_block = measures.BLOCK_SPEED * p.max_speed
        self.w_block = measures.BLOCK_TURN * p.max_speed / p.half_track
        self.wheel_block = measures.BLOCK_WHEEL * p.max_rate
        self.rate = p.max_rate
        nf = measures.FINE_BINS
        self.visits = np.zeros((N, nf * nf), dtype=np.int64)
        self.mi = np.zeros((2, N, 2, bins * bins), dtype=np.int64)
        self.prev = np.full((2, N, 2), -1, dtype=np.int64)
        self.ia = np.zeros((N, 5), dtype=np.int64)
        self.path = np.zeros(N)
        self.pen = np.zeros(N)
        self.last = scene.state()[0][:, :2].copy()
        n_rec = (n_steps + decimate - 1) // decimate
        self.rs = np.empty((n_rec if rec_s else 0, N, 2))
        self.rp = np.empty((n_rec if rec_p else 0, N, 3))
        self.rc = np.zeros((n_rec if rec_p else 0, N), dtype=bool)
        self.rows = np.arange(N)

    def add(self, t, x, xn, pose, vel, con, pen, spin):
        b, nb = self.bins, self.bins * self.bins
        for src, v in ((0, xn), (1, x)):
            cur = _bins(v, b)
            p = self.prev[src]
            if p[0, 0] >= 0:
                flat = (self.rows[:, None] * 2 + np.arange(2)) * nb + p * b + cur
                self.mi[src].reshape(-1)[flat.ravel()] += 1
            self.prev[src] = cur
        a, nf = self.arena, measures.FINE_BINS
        ix = _bins(pose[:, 0] / a.half_width, nf)
        iy = _bins(pose[:, 1] / a.half_height, nf)
        self.visits[self.rows, ix * nf + iy] += 1
        self.path += np.hypot(pose[:, 0] - self.last[:, 0], pose[:, 1] - self.last[:, 1])
        self.last = pose[:, :2].copy()
        np.maximum(self.pen, pen, out=self.pen)
        blocked = (con & (np.hypot(vel[:, 0], vel[:, 1]) < self.v_block)
                   & (np.abs(vel[:, 2]) < self.w_block)
                   & (np.abs(spin).max(axis=1) > self.wheel_block))
        ia = self.ia
        ia[:, 0] += con
        ia[:, 1] += blocked
        ia[:, 3] = np.where(blocked, ia[:, 3] + 1, 0)
        ia[:, 2] += ia[:, 3] >= measures.DEADLOCK_STEPS
        np.maximum(ia[:, 4], ia[:, 3], out=ia[:, 4])
        if t % self.dec == 0:
            r = t // self.dec
            if self.keep[0]:
                self.rs[r] = xn
            if self.keep[1]:
                self.rp[r] = pose
                self.rc[r] = con

    def result(self, c_arr, Cm, sigma, dt, shape) -> ArenaRun:
        def shaped(v, tail=()):
            return v.reshape(*shape, *tail)

        def rec(v, keep):
            return v.reshape(v.shape[0], *shape, *v.shape[2:]) if keep else None

        mi = [_counts_to_mi(self.mi[j], self.prev[j], shape, self.bins, self.n_steps)
              for j in range(2)]
        ia = self.ia
        return ArenaRun(c=c_arr, C=Cm, n_steps=self.n_steps, n_chains=shape[-1], sigma=sigma,
                        dt=dt, decimate=self.dec, arena=self.arena,
                        sensors=rec(self.rs, self.keep[0]), poses=rec(self.rp, self.keep[1]),
                        contact=rec(self.rc, self.keep[1]), mi_counts=mi[0],
                        mi_counts_clean=mi[1], visits=shaped(self.visits, (-1,)),
                        path_length=shaped(self.path.copy()),
                        contact_steps=shaped(ia[:, 0].copy()),
                        blocked_steps=shaped(ia[:, 1].copy()),
                        deadlock_steps=shaped(ia[:, 2].copy()),
                        longest_blocked_steps=shaped(ia[:, 4].copy()),
                        max_penetration_depth=shaped(self.pen.copy()))
