"""The paper's robot and arena as a MuJoCo model (MJCF generated in code, issue 23 item 1).

The same parameters as the numpy arena (:class:`~predinfo_theory.arena.robot.RobotParams`,
:class:`~predinfo_theory.arena.geometry.Arena`) give a 3-D rigid-body scene:

* **Robot** (one free body per robot, frame at the body-box centre, x forward, y left):
  the body box ``body_length x body_width x body_width`` (mass ``body_mass``), its centre
  at axle height ``wheel_radius``; two spherical wheels of radius ``wheel_radius`` and mass
  ``wheel_mass`` on hinges about the body's y axis at ``(axle_offset, +-half_track)``
  (wheel 0 left, wheel 1 right; spin about +y drives forward); a frictionless rear skid
  (a small sphere under the box's tail) on which the body rests, as in the numpy arena.
* **Servos**: velocity actuators (``kv`` :data:`SERVO_GAIN`) on the wheel hinges, force
  limited to +-``max_torque`` (ODE's velocity motor with ``fMax``); ``ctrl`` is the target
  spin in rad/s.
* **Sensors**: ``jointvel`` of each wheel hinge (rad/s); the controller reads it divided by
  ``max_rate``, as in the numpy arena.
* **Contacts**: wheel-floor Coulomb friction ``mu`` (MuJoCo's soft pyramid-free elliptic
  cone, condim 3); body, skid and everything against walls and obstacles frictionless
  (condim 1, by geom ``priority``).  Robots never touch each other: robot geoms have
  ``contype=2, conaffinity=1``, the scene's ``contype=1, conaffinity=2``.
* **Arena**: a floor plane, four walls of ``wall_thickness`` outside the floor, the box
  obstacles as boxes and the discs as cylinders, all :data:`WALL_HEIGHT` high.

Time: the controller step ``dt`` (paper 0.01) is ``substeps`` MuJoCo steps of
``dt / substeps`` with the ``implicitfast`` integrator (the servo damping is implicit).

May import: numpy, mujoco (only inside :func:`import_mujoco`), :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory.arena.geometry`, :mod:`predinfo_theory.arena.robot`.
"""

from __future__ import annotations

import numpy as np

from ..._validation import check_int, check_positive, renamed_argument
from ..geometry import Arena
from ..robot import RobotParams

__all__ = ["CONTACT_TIMECONST", "MISSING_MESSAGE", "SERVO_GAIN", "WALL_HEIGHT", "build_model",
           "import_mujoco", "mjcf"]

#: velocity-servo gain kv (N m s / rad): the torque cap 25.6 N m is reached at a rate error
#: of 0.13 rad/s (1.3 % of max_rate); implicit in MuJoCo's ``implicitfast`` integrator
SERVO_GAIN = 200.0
#: height of walls and obstacles (m): above the robot's 0.8 m wheel tops
WALL_HEIGHT = 1.0
#: contact stiffness: solref time constant in MuJoCo timesteps (critically damped); 10
#: steps of 2 ms is MuJoCo's default 0.02 s.  Stiffer (2-5 steps) was tried: the robot
#: still rocks (braking traction lifts the skid: the traction moment about the centre of
#: mass exceeds gravity's M g 0.18 m), and the sensor MI below the peak only drops further
CONTACT_TIMECONST = 10.0
#: radius of the frictionless rear skid sphere (m)
SKID_RADIUS = 0.05

MISSING_MESSAGE = ("the MuJoCo embodiment needs the optional dependency mujoco: "
                   'pip install "predinfo_theory[mujoco]"')


def import_mujoco():
    """The ``mujoco`` module, or ImportError naming the extra that installs it."""
    try:
        import mujoco
    except ImportError as exc:  # pragma: no cover - exercised where mujoco is absent
        raise ImportError(MISSING_MESSAGE) from exc
    return mujoco


def _f(*v) -> str:
    return " ".join(f"{float(x):.9g}" for x in v)


def _robot(i: int, p: RobotParams, x: float, y: float, heading: float) -> str:
    L, W, r = p.body_length, p.body_width, p.wheel_radius
    q = (np.cos(heading / 2), 0.0, 0.0, np.sin(heading / 2))
    skid = (-L / 2 + SKID_RADIUS, 0.0, -(r - SKID_RADIUS))
    wheels = []
    for k, side in ((0, 1.0), (1, -1.0)):
        wheels.append(
            f'<body name="r{i}_wheel{k}" pos="{_f(p.axle_offset, side * p.half_track, 0)}">'
            f'<joint name="r{i}_hinge{k}" type="hinge" axis="0 1 0" damping="0"/>'
            f'<geom name="r{i}_wheel{k}" type="sphere" size="{_f(r)}" '
            f'mass="{_f(p.wheel_mass)}" friction="{_f(p.mu, 0, 0)}" condim="3" '
            f'contype="2" conaffinity="1"/></body>')
    return (f'<body name="r{i}" pos="{_f(x, y, r)}" quat="{_f(*q)}">'
            f'<freejoint name="r{i}_free"/>'
            f'<geom name="r{i}_body" type="box" size="{_f(L / 2, W / 2, W / 2)}" '
            f'mass="{_f(p.body_mass)}" friction="0 0 0" condim="1" priority="2" '
            f'contype="2" conaffinity="1"/>'
            f'<geom name="r{i}_skid" type="sphere" size="{_f(SKID_RADIUS)}" '
            f'pos="{_f(*skid)}" mass="0" friction="0 0 0" condim="1" priority="2" '
            f'contype="2" conaffinity="1"/>'
            + "".join(wheels) + "</body>")


def _scene(a: Arena, mu: float) -> str:
    hw, hh, t, h = a.half_width, a.half_height, a.wall_thickness, WALL_HEIGHT / 2
    static = 'contype="1" conaffinity="2" condim="1" priority="1" friction="0 0 0"'
    g = [f'<geom name="floor" type="plane" size="{_f(hw + t, hh + t, 0.1)}" '
         f'friction="{_f(mu, 0, 0)}" condim="3" contype="1" conaffinity="2"/>']
    walls = [(hw + t / 2, 0, t / 2, hh + t), (-hw - t / 2, 0, t / 2, hh + t),
             (0, hh + t / 2, hw + t, t / 2), (0, -hh - t / 2, hw + t, t / 2)]
    for k, (cx, cy, sx, sy) in enumerate(walls):
        g.append(f'<geom name="wall{k}" type="box" pos="{_f(cx, cy, h)}" '
                 f'size="{_f(sx, sy, h)}" {static}/>')
    for k, (cx, cy, sx, sy) in enumerate(a.boxes):
        g.append(f'<geom name="box{k}" type="box" pos="{_f(cx, cy, h)}" '
                 f'size="{_f(sx, sy, h)}" {static}/>')
    for k, (cx, cy, rad) in enumerate(a.discs):
        g.append(f'<geom name="disc{k}" type="cylinder" pos="{_f(cx, cy, h)}" '
                 f'size="{_f(rad, h)}" {static}/>')
    return "".join(g)


def mjcf(arena: Arena | None = None, params: RobotParams | None = None, *, n_chains=1,
         start=None, heading=0.0, dt=0.01, substeps=5, n_robots=None) -> str:
    """The MJCF text of ``n_chains`` robots in ``arena``.

    Parameters
    ----------
    arena : Arena, optional
        Default :meth:`Arena.paper`.
    params : RobotParams, optional
        Default ``RobotParams()`` (lpzrobots' Nimm2).
    n_chains : int >= 1
        Robots in the one model (they do not collide with each other); ``n_robots``
        up to 0.3 (still accepted with a ``DeprecationWarning``).
    start : array_like (2,) or (n_chains, 2), optional
        Body-centre positions; default ``arena.start`` for every robot.
    heading : float or array_like (n_chains,)
        Initial headings (rad).
    dt : float > 0
        Controller step (s); the MuJoCo timestep is ``dt / substeps``.
    substeps : int >= 1

    Returns
    -------
    str
        An MJCF document (``mujoco.MjModel.from_xml_string`` builds it).

    Raises
    ------
    ValueError
        Bad ``n_chains``, ``dt``, ``substeps``, ``start`` or ``heading`` shapes.
    """
    arena = Arena.paper() if arena is None else arena
    params = RobotParams() if params is None else params
    if not isinstance(arena, Arena):
        raise ValueError(f"arena must be an Arena, got {arena!r}")
    if not isinstance(params, RobotParams):
        raise ValueError(f"params must be a RobotParams, got {params!r}")
    n_chains = renamed_argument("n_chains", n_chains, "n_robots", n_robots, 1)
    n_chains = check_int("n_chains", n_chains, minimum=1)
    dt = check_positive("dt", dt, maximum=1.0)
    substeps = check_int("substeps", substeps, minimum=1, maximum=1000)
    xy = np.broadcast_to(np.asarray(arena.start if start is None else start, float),
                         (n_chains, 2)) if np.ndim(start) < 2 else np.asarray(start, float)
    if xy.shape != (n_chains, 2) or not np.all(np.isfinite(xy)):
        raise ValueError(f"start must be finite of shape (2,) or ({n_chains}, 2), "
                         f"got {start!r}")
    th = np.broadcast_to(np.asarray(heading, float), (n_chains,)) \
        if np.ndim(heading) == 0 else np.asarray(heading, float)
    if th.shape != (n_chains,) or not np.all(np.isfinite(th)):
        raise ValueError(f"heading must be finite of shape () or ({n_chains},), "
                         f"got {heading!r}")
    robots = "".join(_robot(i, params, xy[i, 0], xy[i, 1], th[i]) for i in range(n_chains))
    acts = "".join(
        f'<velocity name="r{i}_servo{k}" joint="r{i}_hinge{k}" kv="{_f(SERVO_GAIN)}" '
        f'forcelimited="true" forcerange="{_f(-params.max_torque, params.max_torque)}"/>'
        for i in range(n_chains) for k in range(2))
    sens = "".join(f'<jointvel name="r{i}_rate{k}" joint="r{i}_hinge{k}"/>'
                   for i in range(n_chains) for k in range(2))
    return (f'<mujoco model="predinfo_arena">'
            f'<option timestep="{_f(dt / substeps)}" integrator="implicitfast" '
            f'gravity="{_f(0, 0, -params.gravity)}" cone="elliptic"/>'
            f'<default><geom solref="{_f(CONTACT_TIMECONST * dt / substeps, 1)}"/></default>'
            f'<worldbody>{_scene(arena, params.mu)}{robots}</worldbody>'
            f'<actuator>{acts}</actuator><sensor>{sens}</sensor></mujoco>')


def build_model(arena: Arena | None = None, params: RobotParams | None = None, *,
                n_chains=1, start=None, heading=0.0, dt=0.01, substeps=5):
    """The compiled ``mujoco.MjModel`` of :func:`mjcf` (same arguments).

    Raises
    ------
    ImportError
        mujoco is not installed (the message names ``pip install "predinfo_theory[mujoco]"``).
    ValueError
        As :func:`mjcf`.
    """
    text = mjcf(arena, params, n_chains=n_chains, start=start, heading=heading, dt=dt,
                substeps=substeps)
    return import_mujoco().MjModel.from_xml_string(text)
