"""The embodied experiment (Sec. 4, Figs. 2-4): a blind two-wheel robot in a 2-D arena.

:class:`Arena` (walls, boxes, discs; :meth:`Arena.paper` is the paper's layout),
:class:`RobotParams` (the values of lpzrobots' Nimm2, the robot the paper simulates in
lpzrobots, Sec. 4 and ref. [18]), :class:`World` (the stepping contract sense / step /
pose / in_contact) and :func:`run` (the closed loop y = tanh(C (x + noise)) with streamed
measures: MI per channel, entropies, spatial entropy, distance, contacts, deadlocks).
The step and the closed loops are compiled with numba on first use (issue 18:
:mod:`._kcontacts`, :mod:`._kstep`, :mod:`._krun`), looping over robots and steps; the
numpy step of :mod:`.physics` is kept as the test reference of one step.
:mod:`.twin` rebuilds the same scene in pymunk for cross-checks (optional dependency).

May import: :mod:`.geometry`, :mod:`.robot`, :mod:`.run`, :mod:`.world`.

Model choices and departures from lpzrobots (the paper's Sec. 4 ran ODE in 3-D)
--------------------------------------------------------------------------------
* Planar rigid body (x, y, heading and their rates) with two wheel spin states; no pitch,
  no tumbling (the paper mentions tumbling); gravity enters only the wheel loads.
* The body box (2.13 x 0.27) lies along the driving direction (Nimm2's cigar mode: the
  axle is 0.2 ahead of the box centre); for contacts it is a capsule of the same length
  and width (corner error 0.056); the wheels are discs of radius 0.4.
* The centre of mass lies 0.18 behind the axle, so the box's tail rests on the ground as
  a frictionless skid carrying 14.4 % of the weight; each wheel carries N = 0.428 M g and
  mu N = 57.7 N, a little below the 64 N the servo can push: a blocked robot's wheels
  slip and keep turning (paper, Sec. 4.3: the wheel counters feel
  a collision only as a transient), so collisions are felt by the sensors only through
  the impact transient.  ``RobotParams(wheel_load=1.0)`` gives 67.3 N > 64 N instead
  (wheels held when blocked; then there are no deadlocks, see the report).
* Coulomb traction per wheel and lateral friction at the axle as independent bounds (a
  friction pyramid, like ODE's approximation); servo and traction are velocity-level
  constraints solved implicitly, stable at dt = 0.01 without substeps.
* Contacts with walls and obstacles are frictionless for body and wheels, restitution
  0.2 (not given in the paper, whose Sec. 4 says only that collisions are soft).
* Robots start at random free positions with random headings, each drawn from the
  robot's own stream (Sec. 4.2: "at a random position"); ``start="fixed"`` starts them
  at ``arena.start`` = (-5, 5).
* The sensor is spin / 10 rad/s (not clipped); noise sigma is added to what the controller
  sees, and the MI is measured on that noisy value (as in the lpzrobots controller).
"""

from .geometry import Arena
from .robot import RobotParams
from .run import ArenaRun, run
from .world import World

__all__ = ["Arena", "ArenaRun", "RobotParams", "World", "run"]
