"""The velocity solver of :func:`.physics.step` (the numpy reference of the compiled step).

The wheel servo + traction root, the lateral friction, the impulse-to-velocity map and the
contact impulse are written once (:func:`traction_impulse`, :func:`solve`,
:func:`contact_increment`), in plain arithmetic on their operands and a ``minimum``
/ ``maximum`` that are passed in; :func:`.physics.step` runs them on numpy rows, one entry
per robot (``ops=ARRAY_OPS``, contacts by Gauss-Seidel levels, :func:`sweep_rows`).  The
compiled :mod:`._kstep` does the same operations on one robot's floats, in the same order
(``tests/arena/test_arena_kernel.py`` compares them step by step).

May import: numpy, :mod:`.levels`.
"""

from __future__ import annotations

import numpy as np

from .levels import dot3

__all__ = ["ARRAY_OPS", "WheelRoot", "contact_increment", "solve", "spin_after",
           "sweep_rows", "traction_impulse"]


#: (minimum, maximum) of the rows: numpy ufuncs
ARRAY_OPS = (np.minimum, np.maximum)


def _wheel_solve(g0, spin0, target, K, Tm, Iw, R, R2_Iw, Pm):
    """Traction impulse P and new spin of each wheel, exactly, other impulses fixed.

    slip(P) = g0 + K P - R spin'(P) = 0 with spin'(P) = clip(target, spin0 - (Tm + R P)/Iw,
    spin0 + (Tm - R P)/Iw) (the servo reaches the target unless its impulse cap binds);
    slip is increasing in P, so the root is found piece by piece and clipped at +-Pm.
    (Reference form, tested against :class:`WheelRoot`, the closed form that the solver
    uses.)
    """
    base = Iw * (spin0 - target)
    P_lo = (base - Tm) / R  # below: servo saturated at -Tm
    P_hi = (base + Tm) / R  # above: servo saturated at +Tm
    free = g0 - R * target  # slip in the unsaturated piece at P = 0
    P_A = -free / K
    kk = K + R2_Iw
    P_B = (R * spin0 + R * Tm / Iw - g0) / kk
    P_C = (R * spin0 - R * Tm / Iw - g0) / kk
    P = np.where(free + K * P_lo > 0, P_C, np.where(free + K * P_hi < 0, P_B, P_A))
    P = np.minimum(np.maximum(P, -Pm), Pm)
    return P, spin_after(P, spin0, target, Tm, Iw, R)


def spin_after(P, spin0, target, Tm, Iw, R):
    """Wheel rate after the step given its traction impulse P (servo capped at Tm)."""
    mid = spin0 - (R / Iw) * P
    return np.minimum(np.maximum(target, mid - Tm / Iw), mid + Tm / Iw)


def traction_impulse(g0, wheel, Pm, minimum, maximum):
    """The root of :func:`_wheel_solve` as one clipped linear form in the current slip g0.

    With delta = target - spin0, e = g0 - R spin0 and z = e - delta (R + K Iw / R):
    P = (R delta - delta (R + K Iw/R) - clip(z, -t, t)) / K - (z - clip(z, -t, t)) / kk,
    t = K Tm / R, kk = K + R^2/Iw (the three pieces: servo free, saturated up or down),
    then clipped at +-Pm; ``minimum, maximum`` are :data:`ARRAY_OPS`.
    ``wheel`` = (R spin0, h = delta (R + K Iw / R), a = (R delta - h) / K, t, 1 / K,
    1 / kk), fixed within a step (:meth:`WheelRoot.wheel`).
    """
    Rspin0, h, a, t, iK, ikk = wheel
    z = g0 - Rspin0 - h
    zc = minimum(maximum(z, -t), t)
    return minimum(maximum(a - zc * iK - (z - zc) * ikk, -Pm), Pm)


class WheelRoot:
    """The constants of :func:`traction_impulse` for wheels with rates ``spin0`` and servo
    targets ``target`` (arrays of any shape; (2, n) in the solver: left, right)."""

    __slots__ = ("Rspin0", "h", "a", "t", "iK", "ikk")

    def __init__(self, spin0, target, K, Tm, Iw, R):
        delta = target - spin0
        h = delta * (R + K * Iw / R)
        self.Rspin0 = R * spin0
        self.h = h
        self.a = (R * delta - h) / K
        self.t = K * Tm / R
        self.iK = 1.0 / K
        self.ikk = 1.0 / (K + R * R / Iw)

    def __call__(self, g0, Pm, ops=ARRAY_OPS):
        """Traction impulse of every wheel at slip ``g0`` (same shape as ``spin0``)."""
        return traction_impulse(g0, self.wheel(slice(None)), Pm, *ops)

    def wheel(self, i: int) -> tuple:
        """The ``wheel`` argument of :func:`traction_impulse` for row i (or a slice)."""
        return self.Rspin0[i], self.h[i], self.a[i], self.t, self.iK, self.ikk


def solve(X, root: WheelRoot, K, ops, sweep=None):
    """Wheel iterations interleaved with contact sweeps, then the extra contact sweeps.

    ``X`` the body-frame velocities [u, w, omega] (a (3, n) array), updated in place;
    ``root`` the wheels' :class:`WheelRoot`; ``K`` the :class:`.physics.Constants`; ``ops``
    :data:`ARRAY_OPS`; ``sweep(X)`` one contact sweep, or None
    without contacts.  The wheels and the lateral friction are solved by Jacobi (weakly
    coupled), each exactly.  Returns the accumulated impulses (P_left, P_right, Q).
    """
    s0, s1 = K.s, -K.s  # lateral positions of the wheels (left, right)
    kw, Pm, Qm, la, ik_lat = K.k_wheel, K.Pm, K.Qm, K.a, K.ik_lat
    iM, iI, hs = K.iM, K.iI, K.s
    left, right = root.wheel(0), root.wheel(1)
    minimum, maximum = ops
    P0 = P1 = Q = 0.0
    for _ in range(K.iterations):
        u, w, om = X[0], X[1], X[2]
        n0 = traction_impulse((u - s0 * om) - kw * P0, left, Pm, minimum, maximum)
        n1 = traction_impulse((u - s1 * om) - kw * P1, right, Pm, minimum, maximum)
        q = minimum(maximum(Q - (w + la * om) * ik_lat, -Qm), Qm)  # lateral slip of the axle
        d0, d1, dq = n0 - P0, n1 - P1, q - Q
        X[0] = u + (d0 + d1) * iM
        X[1] = w + dq * iM
        X[2] = om + ((d1 - d0) * hs + la * dq) * iI
        P0, P1, Q = n0, n1, q
        if sweep is not None:
            sweep(X)
    if sweep is not None:
        for _ in range(K.contact_sweeps):  # contacts have the last word (no penetration)
            sweep(X)
    return P0, P1, Q


def contact_increment(vn, lam, target, ikl, maximum):
    """Change of a contact's accumulated impulse ``lam`` >= 0 that pushes its normal speed
    ``vn`` up to ``target`` (projected Gauss-Seidel; ``ikl`` = 1 / (J M^-1 J))."""
    return maximum(lam - (vn - target) * ikl, 0.0) - lam


def sweep_rows(X, levels) -> None:
    """One projected Gauss-Seidel sweep over contact levels (distinct robots per level).

    ``X`` (3, n) holds the robots in the order of :func:`.levels.level_plan` (level k acts
    on ``X[:, :m_k]``), ``levels`` from :func:`.levels.level_views`.  A fixed number of
    sweeps (no global convergence test), so robot i's result does not depend on the other
    robots."""
    for m, Jl, Jml, ikl, tl, lam in levels:
        Xl = X[:, :m]
        d = contact_increment(dot3(Xl, Jl), lam, tl, ikl, np.maximum)
        Xl += d * Jml
        lam += d
