"""The two-wheel robot of the embodied experiment (Sec. 2, Sec. 4): its parameters.

The robot is lpzrobots' ``Nimm2`` in "cigar mode" (the paper simulates it in lpzrobots, Sec.
4 and ref. [18]; the values below are read from lpzrobots' ``Nimm2`` source): a long, narrow
body box (2.13 along the driving direction x 0.27 across) carrying two spherical wheels of
radius 0.4 on an axle across the body, 0.2 ahead of the box centre, at lateral +-0.56 (outer
extent +-0.96).  The box's long axis is the driving direction: in ``Nimm2`` cigar mode the
body length is the size times ``cigarLength`` along the driving direction and the wheels are
offset along it (``wheeloffset``), which is what "axle 0.2 ahead of the box centre"
describes.  The body is frictionless against everything and, being behind the axle with the
centre of mass, rests on a frictionless rear skid (the box's tail): the skid carries part of
the weight, the wheels the rest (see :attr:`RobotParams.wheel_load`).  Body frame: x forward
(heading), y to the left.  Wheel 0 is the left wheel (y = +0.56),
wheel 1 the right one; the sensor/motor channel order is (left, right).  The pose
reference point is the centre of the body box (lpzrobots places and reports a robot by
its main body), the physics state is the centre of mass.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._validation import check_int, check_positive, check_range

__all__ = ["RobotParams"]


#: physically sensible ranges (SI units; lower bound 0: just "> 0", or ">= 0" for those in
#: ``_NONNEGATIVE``).
#: The solver (dt = 0.01 s, contact margins of centimetres) is built for a robot of about
#: a metre and a few kilograms; far outside these ranges its state overflows or stalls
#: (a denormal wheel mass turned the pose into NaN), so such values are refused up front.
_BOUNDS = {
    "body_length": (1e-3, 100.0), "body_width": (1e-3, 100.0), "body_mass": (1e-3, 1e4),
    "wheel_radius": (1e-3, 100.0), "half_track": (1e-3, 100.0), "wheel_mass": (1e-3, 1e4),
    "max_rate": (0.0, 1e4), "max_torque": (0.0, 1e6), "mu": (0.0, 100.0),
    "gravity": (0.0, 1e3), "contact_margin": (0.0, 1.0), "wheel_slip": (0.0, 1e3),
    "bounce_threshold": (0.0, 1e3), "slop": (0.0, 1.0),
}
_NONNEGATIVE = ("wheel_slip", "bounce_threshold", "slop")


@dataclasses.dataclass(frozen=True)
class RobotParams:
    """Physical and numerical parameters of the robot (defaults: lpzrobots' ``Nimm2``, the
    robot of the paper's Sec. 4 simulated in lpzrobots, ref. [18]).

    Parameters
    ----------
    body_length, body_width, body_mass : float > 0
        Body box 2.13 x 0.27 (long axis = driving direction), mass 6.4.
    axle_offset : float
        Axle position ahead of the body-box centre, 0.2.
    wheel_radius, half_track, wheel_mass : float > 0
        Wheels (spheres) of radius 0.4 at lateral +-0.56, mass 0.32 each.
    max_rate : float > 0
        Wheel rate for motor value 1 and sensor value 1: 10 rad/s (4 m/s at the ground).
    max_torque : float > 0
        Servo torque cap per wheel: 25.6 N m (64 N at the ground).
    mu : float > 0
        Wheel-ground Coulomb friction coefficient, 1.95.
    gravity : float > 0
        9.81 m/s^2; only sets the wheel loads.
    wheel_load : float in (0, 1] or None
        Fraction of the total weight carried by the two wheels (each wheel half of it).
        ``None`` (default): the static balance on the rear skid, ``1 - d/l`` with d the
        distance of the centre of mass behind the axle and l that of the skid (0.856 for
        the default geometry: mu N = 57.6 N per wheel, below the 64 N the motor can push,
        so a blocked robot's wheels slip and keep turning).
    wheel_slip : float >= 0
        Force-dependent slip of the wheel-ground contact (ODE's ``dContactSlip``): slip
        velocity per newton of traction, m/(s N).  0: rigid Coulomb friction.
    restitution : float in [0, 1]
        Coefficient of restitution of the body and wheels against walls and obstacles.
    bounce_threshold : float >= 0
        Approach speeds below it (m/s) do not bounce (resting contact).
    iterations : int >= 1
        Projected Gauss-Seidel sweeps over traction, lateral friction and contacts.
    contact_sweeps : int >= 0
        Extra sweeps over the contacts alone after those (contacts get the last word).
        (``iterations`` and the sweeps are at most 1000.)
    position_sweeps : int >= 0
        Sweeps of the pseudo-velocity (split impulse) projection of the penetration.
    contact_margin : float > 0
        Speculative contact distance: pairs closer than it are constrained not to close
        the gap faster than gap / dt (prevents penetration at any speed below margin/dt).
    slop : float >= 0
        Penetration left uncorrected by the position projection.
    correction : float in (0, 1]
        Fraction of the excess penetration removed per step.

    Raises
    ------
    ValueError
        A value outside its physically sensible range (sizes in [1e-3, 100] m, masses in
        [1e-3, 1e4] kg, ``mu`` in (0, 100], ``gravity`` in (0, 1000], ...: see
        ``_BOUNDS``), naming the parameter and the range.
    """

    body_length: float = 2.13
    body_width: float = 0.27
    body_mass: float = 6.4
    axle_offset: float = 0.2
    wheel_radius: float = 0.4
    half_track: float = 0.56
    wheel_mass: float = 0.32
    max_rate: float = 10.0
    max_torque: float = 25.6
    mu: float = 1.95
    gravity: float = 9.81
    wheel_load: float | None = None
    wheel_slip: float = 0.0
    restitution: float = 0.2
    bounce_threshold: float = 0.2
    iterations: int = 4
    contact_sweeps: int = 2
    position_sweeps: int = 3
    contact_margin: float = 0.06
    slop: float = 0.002
    correction: float = 0.8

    def __post_init__(self):
        for name, (lo, hi) in _BOUNDS.items():
            object.__setattr__(self, name, check_positive(
                name, getattr(self, name), allow_zero=name in _NONNEGATIVE,
                minimum=lo or None, maximum=hi))
        half = self.body_length / 2
        if not -half <= check_range("axle_offset", self.axle_offset) <= half:
            raise ValueError(f"axle_offset must be in [-body_length/2, body_length/2] = "
                             f"[{-half:g}, {half:g}], got {self.axle_offset!r}")
        object.__setattr__(self, "axle_offset", float(self.axle_offset))
        object.__setattr__(self, "restitution",
                           check_range("restitution", self.restitution, 0.0, 1.0))
        object.__setattr__(self, "correction",
                           check_range("correction", self.correction, 0.0, 1.0,
                                       closed=(False, True)))
        object.__setattr__(self, "iterations", check_int("iterations", self.iterations,
                                                         minimum=1, maximum=1000))
        for name in ("contact_sweeps", "position_sweeps"):
            object.__setattr__(self, name, check_int(name, getattr(self, name), minimum=0,
                                                     maximum=1000))
        if self.body_width > self.body_length:
            raise ValueError(f"body_width must be <= body_length, got {self.body_width} > "
                             f"{self.body_length}")
        if self.wheel_load is not None:
            object.__setattr__(self, "wheel_load",
                               check_range("wheel_load", self.wheel_load, 0.0, 1.0,
                                           closed=(False, True)))

    # ------------------------------------------------------------------ derived
    @property
    def mass(self) -> float:
        """Total mass M (body + two wheels)."""
        return self.body_mass + 2 * self.wheel_mass

    @property
    def com_offset(self) -> float:
        """Centre of mass ahead of the body-box centre."""
        return 2 * self.wheel_mass * self.axle_offset / self.mass

    @property
    def axle_x(self) -> float:
        """Axle position ahead of the centre of mass (body frame)."""
        return self.axle_offset - self.com_offset

    @property
    def inertia(self) -> float:
        """Yaw moment of inertia about the centre of mass."""
        L, W, m = self.body_length, self.body_width, self.body_mass
        body = m * (L * L + W * W) / 12 + m * self.com_offset ** 2
        wheels = 2 * self.wheel_mass * (0.4 * self.wheel_radius ** 2 + self.axle_x ** 2
                                        + self.half_track ** 2)
        return body + wheels

    @property
    def wheel_inertia(self) -> float:
        """Spin inertia of one (spherical) wheel about its axle, 2/5 m r^2."""
        return 0.4 * self.wheel_mass * self.wheel_radius ** 2

    @property
    def load_fraction(self) -> float:
        """Fraction of the weight on the wheels (:attr:`wheel_load` or the skid balance)."""
        if self.wheel_load is not None:
            return self.wheel_load
        d = self.axle_x  # centre of mass behind the axle by d
        lever = self.axle_offset + self.body_length / 2  # skid (box tail) behind the axle
        if d <= 0:
            return 1.0
        return 1.0 - d / lever

    @property
    def wheel_normal_force(self) -> float:
        """Normal force N on one wheel (half the wheel load), newtons."""
        return 0.5 * self.load_fraction * self.mass * self.gravity

    @property
    def max_speed(self) -> float:
        """Ground speed at the maximal wheel rate, r * max_rate."""
        return self.wheel_radius * self.max_rate

    def points(self) -> tuple[np.ndarray, np.ndarray]:
        """Collision points in the body frame (relative to the centre of mass) and radii.

        Rows: capsule rear end, capsule front end (the body box as a capsule of radius
        body_width / 2 whose segment spans the box length minus its width: same length and
        width, corners rounded; the largest shape error is (sqrt 2 - 1) w / 2 = 0.056 at
        the four corners), left wheel, right wheel (spheres seen as discs of their radius).
        Rows 0 and 1 are also the end points of the capsule's segment.
        """
        h = self.body_length / 2 - self.body_width / 2
        bx = -self.com_offset
        pts = np.array([[bx - h, 0.0], [bx + h, 0.0],
                        [self.axle_x, self.half_track], [self.axle_x, -self.half_track]])
        radii = np.array([self.body_width / 2] * 2 + [self.wheel_radius] * 2)
        return pts, radii

    @property
    def bounding_radius(self) -> float:
        """Radius of a disc about the centre of mass enclosing the collision shape."""
        pts, radii = self.points()
        return float(np.max(np.hypot(pts[:, 0], pts[:, 1]) + radii))

    def describe(self) -> str:
        """One line with the derived quantities (for reports)."""
        return (f"M={self.mass:.3g} kg, I={self.inertia:.3g} kg m^2, I_w={self.wheel_inertia:.3g}, "
                f"mu N={self.mu * self.wheel_normal_force:.3g} N vs motor "
                f"{self.max_torque / self.wheel_radius:.3g} N per wheel, "
                f"top speed {self.max_speed:.3g} m/s, turn rate "
                f"{self.max_speed / self.half_track:.3g} rad/s")

