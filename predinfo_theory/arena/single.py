"""The velocity solver of :func:`.physics.step` for a single robot, in Python floats.

With one robot every numpy call of the vectorised solver works on one or two numbers and
costs its call overhead (about a microsecond) for nothing; :func:`solve_one` does the
same operations, in the same order, on Python floats (IEEE double like numpy's float64;
``max``/``min`` pick the same operand as ``np.maximum``/``np.minimum`` for non-NaN
values), so the results are those of the vectorised form (compared bit for bit on
reference runs when it was written).  This matters for
:func:`predinfo_theory.learn_arena`, which steps one robot at a time.
"""

from __future__ import annotations

__all__ = ["solve_one", "sweep_one"]


def sweep_one(X, contacts, lam) -> None:
    """One projected Gauss-Seidel sweep over the contacts of one robot (in level order):
    ``X`` [u, w, omega] (list, updated), ``contacts`` tuples (J0, J1, J2, Jm0, Jm1, Jm2,
    1 / (J M^-1 J), target), ``lam`` the accumulated impulses (list, updated)."""
    u, w, om = X
    for i, (j0, j1, j2, m0, m1, m2, ikl, tl) in enumerate(contacts):
        li = lam[i]
        d = (u * j0 + om * j2) + w * j1  # summation order of levels.dot3
        d = max(li - (d - tl) * ikl, 0.0) - li
        u += d * m0
        w += d * m1
        om += d * m2
        lam[i] = li + d
    X[0], X[1], X[2] = u, w, om


def solve_one(V, consts, K, contacts, lam):
    """Wheel iterations interleaved with contact sweeps, then the extra contact sweeps.

    ``V`` [u, w, omega]; ``consts`` (Rspin0, h, a) per wheel as pairs and (t, 1/K, 1/kk)
    of :class:`.physics._WheelRoot`; returns the impulses [P_left, P_right, Q]."""
    (rs0, rs1), (h0, h1), (a0, a1), (tcap, iK, ikk) = consts
    s0, s1 = float(K.S[0]), float(K.S[1])
    kw, Pm, Qm, la, ik_lat = K.k_wheel, K.Pm, K.Qm, K.a, K.ik_lat
    iM, iI, hs = K.iM, K.iI, K.s
    X = V
    P0 = P1 = Q = 0.0
    for _ in range(K.iterations):
        u, w, om = X
        g = ((u - s0 * om) - kw * P0 - rs0) - h0
        zc = min(max(g, -tcap), tcap)
        n0 = min(max((a0 - zc * iK) - (g - zc) * ikk, -Pm), Pm)
        g = ((u - s1 * om) - kw * P1 - rs1) - h1
        zc = min(max(g, -tcap), tcap)
        n1 = min(max((a1 - zc * iK) - (g - zc) * ikk, -Pm), Pm)
        q = min(max(Q - (w + la * om) * ik_lat, -Qm), Qm)
        d0, d1, dq = n0 - P0, n1 - P1, q - Q
        X[0] = u + (d0 + d1) * iM
        X[1] = w + dq * iM
        X[2] = om + ((d1 - d0) * hs + la * dq) * iI
        P0, P1, Q = n0, n1, q
        if contacts:
            sweep_one(X, contacts, lam)
    if contacts:
        for _ in range(K.contact_sweeps):
            sweep_one(X, contacts, lam)
    return [P0, P1, Q]
