"""``World``: many independent robots in one arena, stepped together (Sec. 4).

The stepping contract (used by :func:`predinfo_theory.learn_arena` and by :func:`run`)::

    world = World(arena=None, n_chains=1, *, params=None, rng=None, start=None, dt=0.01)
    x = world.sense()        # (n_chains, 2) noiseless wheel sensors: spin / max_rate
    world.step(y)            # y (n_chains, 2) motor values in [-1, 1]; advances dt
    world.pose               # (n_chains, 3) [x, y, heading] of the body-box centre
    world.in_contact         # (n_chains,) bool: touched a wall or an obstacle this step

Robots do not collide with each other (each is its own experiment).  Robot ``i`` draws its
random initial heading from its own child stream
(:func:`predinfo_theory._rng.robot_streams`, ``as_rng(rng).spawn(n_chains)[i]``), so it is
the same whatever ``n_chains``.  A World draws no noise: :func:`~predinfo_theory.arena.run`
and :func:`~predinfo_theory.learn_arena` take the same per-robot streams themselves (heading
first, then the sensor noise) and pass the headings in with ``heading=``; the World's own
streams are kept as :attr:`World.robot_rngs`.

:meth:`World.step` runs the compiled step (:mod:`._kstep`, built on first use);
:meth:`World.reference_step` the numpy reference (:func:`.physics.step`).

May import: numpy, :mod:`predinfo_theory._rng`, :mod:`predinfo_theory._validation`,
:mod:`.contacts`, :mod:`.geometry`, :mod:`.physics`, :mod:`.robot`, :mod:`._kstep`.
"""

from __future__ import annotations

import numpy as np

from .._rng import robot_streams, start_stream
from .._validation import (
    as_finite_array,
    check_int,
    check_memory,
    check_positive,
    renamed_argument,
)
from .contacts import Grid, detect
from .geometry import Arena
from .physics import Constants, State, step
from .robot import RobotParams

__all__ = ["World", "random_starts", "resolve_starts"]

#: largest time step accepted (s); the paper's is 0.01 and the solver is tested there
MAX_DT = 1.0
#: memory per robot of the state, the contact buffers and the solver's work arrays (bytes,
#: a generous bound) for the up-front size check
_BYTES_PER_ROBOT = 4096


def random_starts(arena: Arena, params, gens, *, max_tries: int = 100_000) -> np.ndarray:
    """Random free start positions, one per robot stream (paper Sec. 4.2).

    Robot ``i``'s position is drawn uniformly on the floor from :func:`start_stream` of
    ``gens[i]`` and redrawn until its bounding circle (``params.bounding_radius``) is clear
    of every wall and obstacle, so the robot is free at any heading.  Robot ``i``'s start
    does not depend on the other robots, nor does drawing it change ``gens[i]``.

    Parameters
    ----------
    arena : Arena
    params : RobotParams, dict or None
    gens : sequence of numpy.random.Generator
        The robots' generators (:func:`predinfo_theory._rng.robot_streams`).
    max_tries : int
        Candidates per robot before giving up (an arena with no free room).

    Returns
    -------
    ndarray (len(gens), 2)

    Raises
    ------
    ValueError
        No free position was found in ``max_tries`` candidates.
    """
    r = _as_params(params).bounding_radius
    hw, hh = arena.half_width - r, arena.half_height - r
    out = np.empty((len(gens), 2))
    for i, g in enumerate(gens):
        s, left = start_stream(g), max_tries
        while left > 0:
            k = min(256, left)
            x, y = s.uniform(-hw, hw, k), s.uniform(-hh, hh, k)
            free = np.flatnonzero(arena.obstacle_distance(x, y) >= r)
            if free.size:
                out[i] = x[free[0]], y[free[0]]
                break
            left -= k
        else:
            raise ValueError(f"no free start position for robot {i} in {max_tries} random "
                             f"candidates: the arena leaves no room of radius {r:.3g}")
    return out


def resolve_starts(arena, params, start, gens):
    """The ``start`` of a run (``run``, ``run_mujoco``, ``learn_arena``) as World takes it.

    ``"random"``: :func:`random_starts` of ``gens`` (n, 2); ``"fixed"`` or None: None
    (``arena.start``); positions or poses are returned as given (World checks them).
    ``arena`` None is the paper's arena.
    """
    if not isinstance(start, str):
        return start
    if start == "fixed":
        return None
    if start != "random":
        raise ValueError(f"start must be 'random', 'fixed', None or positions, got {start!r}")
    arena = Arena.paper() if arena is None else arena
    if not isinstance(arena, Arena):
        raise ValueError(f"arena must be an Arena or None, got {arena!r}")
    return random_starts(arena, params, gens)


def _as_params(params) -> RobotParams:
    if params is None:
        return RobotParams()
    if isinstance(params, RobotParams):
        return params
    if isinstance(params, dict):
        return RobotParams(**params)
    raise ValueError(f"params must be a RobotParams, a dict or None, got {params!r}")


def check_headings(heading, n_chains: int) -> np.ndarray:
    """``heading`` (a scalar or ``(n_chains,)``) as a float array of shape ``(n_chains,)``."""
    h = as_finite_array("heading", heading)
    if h.ndim > 1 or (h.ndim == 1 and len(h) != n_chains):
        raise ValueError(f"heading must be a scalar or of shape ({n_chains},), got shape "
                         f"{h.shape}")
    return np.broadcast_to(h, (n_chains,)).astype(float)


class World:
    """Robots in an arena (see the module docstring for the contract).

    Parameters
    ----------
    arena : Arena, optional
        Default :meth:`Arena.paper`.
    n_chains : int >= 1
        Number of robots, one chain each (``n_robots`` up to 0.3, still accepted with a
        ``DeprecationWarning``).
    params : RobotParams or dict, optional
        Robot parameters (defaults: :class:`RobotParams`, lpzrobots' Nimm2, paper Sec. 4
        and ref. [18]).
    rng : None, int, SeedSequence or Generator
        Source of the per-robot child streams (initial headings).
    start : {None, "fixed", "random"} or array_like, optional
        Start of the body centre: (2,) or (n_chains, 2) positions, or (3,) /
        (n_chains, 3) poses with heading; ``"random"``: random free positions
        (:func:`random_starts`, from the robots' streams); None or ``"fixed"``:
        ``arena.start`` (the default of a World; :func:`~predinfo_theory.arena.run` starts
        at random positions by default).
    dt : float > 0
        Time step, 0.01 s in the paper.
    heading : float or array_like (n_chains,), optional
        Initial headings (override the random ones and a pose's third column).

    Raises
    ------
    ValueError
        Bad n_chains, dt, params, start shape, or a start pose at which a robot's shape
        overlaps a wall or an obstacle (the message names robot and obstacle).

    Examples
    --------
    >>> w = World(n_chains=2, rng=1, heading=0.0)
    >>> for _ in range(100):
    ...     w.step(np.ones((2, 2)))
    >>> w.sense().round(2)     # both wheels at the commanded rate after the servo transient
    array([[1., 1.],
           [1., 1.]])
    >>> w.pose[:, 0].round(1)  # 1 s of driving towards +x from x = -5
    array([-1.5, -1.5])
    """

    def __init__(self, arena=None, n_chains=1, *, params=None, rng=None, start=None,
                 dt=0.01, heading=None, n_robots=None):
        n_chains = renamed_argument("n_chains", n_chains, "n_robots", n_robots, 1)
        self.arena = Arena.paper() if arena is None else arena
        if not isinstance(self.arena, Arena):
            raise ValueError(f"arena must be an Arena or None, got {arena!r}")
        self.n_chains = check_int("n_chains", n_chains, minimum=1)
        check_memory("n_chains", _BYTES_PER_ROBOT * self.n_chains,
                     alternative="fewer robots per World (several runs)")
        self.dt = check_positive("dt", dt, maximum=MAX_DT)
        self.params = _as_params(params)
        self.robot_rngs = robot_streams(rng, self.n_chains)
        n = self.n_chains
        random_heading = np.array([g.uniform(-np.pi, np.pi) for g in self.robot_rngs])
        pos, th = self._start(start, random_heading)
        if heading is not None:
            th = check_headings(heading, n)
        off = self.params.com_offset
        self._K = Constants(self.params, self.dt)
        self.state = State(pos[:, 0] + off * np.cos(th), pos[:, 1] + off * np.sin(th), th)
        self._check_free()
        self.time = 0
        self._work = None

    def _start(self, start, random_heading):
        n = self.n_chains
        start = resolve_starts(self.arena, self.params, start, self.robot_rngs)
        if start is None:
            return np.tile(np.asarray(self.arena.start, float), (n, 1)), random_heading
        s = as_finite_array("start", start)
        if s.ndim == 0:
            raise ValueError(f"start must be a position (2,) or pose (3,) per robot, got "
                             f"{start!r}")
        if s.ndim == 1:
            s = np.tile(s, (n, 1))
        if s.ndim != 2 or s.shape[0] != n or s.shape[1] not in (2, 3):
            raise ValueError(f"start must have shape (2,), (3,), ({n}, 2) or ({n}, 3), got "
                             f"shape {np.shape(start)}")
        th = s[:, 2].copy() if s.shape[1] == 3 else random_heading
        return s[:, :2].copy(), th

    def _check_free(self):
        st, K = self.state, self._K
        c, s = np.cos(st.theta), np.sin(st.theta)
        con = detect(st.x, st.y, c, s, K.pts, K.radii, self.arena, 1e-9, K.bounding)
        bad = con.robot[con.gap < 0]
        if len(bad) == 0:
            return
        i = int(bad[0])
        pose = tuple(round(float(v), 4) for v in self.pose[i])
        hw, hh = self.arena.half_width, self.arena.half_height
        if abs(pose[0]) >= hw or abs(pose[1]) >= hh:
            raise ValueError(f"start pose {pose} of robot {i} is outside the arena floor "
                             f"[-{hw}, {hw}] x [-{hh}, {hh}]")
        what = "a wall"
        for j, b in enumerate(self.arena.boxes):
            one = Arena(hw + 10, hh + 10, b[None], np.zeros((0, 3)), (b[0] + b[2] + 5, b[1]))
            if np.any(detect(st.x[i:i + 1], st.y[i:i + 1], c[i:i + 1], s[i:i + 1], K.pts,
                             K.radii, one, 1e-9, K.bounding).gap < 0):
                what = f"box {j} at ({b[0]:g}, {b[1]:g})"
                break
        else:
            for j, d in enumerate(self.arena.discs):
                one = Arena(hw + 10, hh + 10, np.zeros((0, 4)), d[None], (d[0] + d[2] + 5, d[1]))
                if np.any(detect(st.x[i:i + 1], st.y[i:i + 1], c[i:i + 1], s[i:i + 1], K.pts,
                                 K.radii, one, 1e-9, K.bounding).gap < 0):
                    what = f"disc {j} at ({d[0]:g}, {d[1]:g})"
                    break
        raise ValueError(f"start pose {pose} of robot {i}: the robot overlaps {what} "
                         f"(it must start in free space)")

    # ------------------------------------------------------------------ contract
    @property
    def n_robots(self) -> int:
        """Old name of :attr:`n_chains` (up to 0.3); warns ``DeprecationWarning``."""
        import warnings

        warnings.warn("World.n_robots is renamed World.n_chains (since 0.4)",
                      DeprecationWarning, stacklevel=2)
        return self.n_chains

    def sense(self) -> np.ndarray:
        """Noiseless wheel sensors (n_chains, 2): spin rate / max_rate (not clipped)."""
        return self.state.spin / self.params.max_rate

    def step(self, y) -> None:
        """Apply motor values ``y`` (n_chains, 2) in [-1, 1] and advance one dt."""
        self._advance(self._motor(y) * self.params.max_rate)
        self._check_finite()

    def _motor(self, y) -> np.ndarray:
        """``y`` checked: finite, shape (n_chains, 2), values in [-1, 1]."""
        y = as_finite_array("y", y)
        if y.shape != (self.n_chains, 2):
            raise ValueError(f"y must have shape ({self.n_chains}, 2), got {y.shape}")
        if not (np.abs(y) <= 1.0).all():  # also catches NaN
            bad = y[~(np.abs(y) <= 1.0)][0]
            raise ValueError(f"y must hold motor values in [-1, 1], got {bad}")
        return y

    def _advance(self, target) -> None:
        """One compiled step (:func:`._kstep.step_all`) towards the wheel rates ``target``."""
        from ._kstep import step_all

        step_all(self.state.S, self.state.in_contact,
                 np.ascontiguousarray(target, dtype=float), *self._kernel_args())
        self.time += 1

    def _kernel_args(self) -> tuple:
        """The constant and work arguments of the compiled step (built on first use)."""
        if self._work is None:
            from ._kstep import pack

            K = self._K
            if K.grid is None or K.grid.arena is not self.arena:
                K.grid = Grid(self.arena, K.bounding + K.margin)
            self._work = pack(K, K.grid).args()
        return self._work

    def reference_step(self, y) -> None:
        """:meth:`step` by the numpy reference (:func:`.physics.step`), for the tests: the
        same physics written once more in numpy, stepped in the same state (same checks)."""
        step(self.state, self._motor(y) * self.params.max_rate, self._K, self.arena)
        self.time += 1
        self._check_finite()

    def _check_finite(self) -> None:
        """Raise ValueError naming the first robot whose state is no longer finite.

        The physics never produces NaN or inf for parameters in their documented ranges;
        if it does (an extreme combination), continuing would silently fill every
        measure with NaN, so :meth:`step` and :func:`run` stop here instead.
        """
        st = self.state
        parts = (st.x, st.y, st.theta, st.vx, st.vy, st.omega, st.spin)
        if all(np.isfinite(a).all() for a in parts):
            return
        bad = ~np.logical_and.reduce([np.isfinite(a).reshape(self.n_chains, -1).all(axis=1)
                                      for a in parts])
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"robot {i}: its state became non-finite by step {self.time} "
                         f"(x={st.x[i]:.4g}, y={st.y[i]:.4g}, vx={st.vx[i]:.4g}, "
                         f"vy={st.vy[i]:.4g}, omega={st.omega[i]:.4g}); params = "
                         f"{self.params}, dt = {self.dt}: the parameters are outside what "
                         "the solver can integrate")

    @property
    def pose(self) -> np.ndarray:
        """(n_chains, 3): body-box centre x, y and heading in (-pi, pi]."""
        st = self.state
        off = self.params.com_offset
        th = np.angle(np.exp(1j * st.theta))
        return np.stack([st.x - off * np.cos(st.theta), st.y - off * np.sin(st.theta), th],
                        axis=1)

    @property
    def in_contact(self) -> np.ndarray:
        """(n_chains,) bool: a wall or obstacle was touched in the last step."""
        return self.state.in_contact.copy()

    # ------------------------------------------------------------------ extras
    @property
    def penetration(self) -> np.ndarray:
        """(n_chains,) largest penetration depth seen at the start of the last step."""
        return self.state.penetration.copy()

    @property
    def velocity(self) -> np.ndarray:
        """(n_chains, 3): centre-of-mass vx, vy and yaw rate."""
        st = self.state
        return np.stack([st.vx, st.vy, st.omega], axis=1)

    def outline(self, i: int = 0):
        """World outline of robot ``i`` for drawing: (body corners (4, 2), wheel centres
        (2, 2), wheel radius)."""
        i = check_int("i", i, minimum=-self.n_chains, maximum=self.n_chains - 1)
        p = self.params
        x, y, th = self.pose[i]
        c, s = np.cos(th), np.sin(th)
        rot = np.array([[c, -s], [s, c]])
        hl, hw = p.body_length / 2, p.body_width / 2
        body = np.array([[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]]) @ rot.T + [x, y]
        wheels = np.array([[p.axle_offset, p.half_track],
                           [p.axle_offset, -p.half_track]]) @ rot.T + [x, y]
        return body, wheels, p.wheel_radius
