"""Gauss-Seidel levels of the contact solver (used by :func:`.physics.step`).

The contacts of one step are solved by projected Gauss-Seidel sweeps in levels
(:func:`.solver.sweep_rows`): level k holds the k-th deepest contact of every robot that
has more than k contacts, so a level updates distinct robots and is one vectorised update.
The robots are reordered so that every level acts on a prefix of them (:func:`level_plan`):
the sweeps then work on slices of the (3, n) velocity array, without gathering and
scattering rows.  The arithmetic is
that of the row-per-robot form, operation for operation (the dot products are summed in
the order of ``einsum("ij,ij->i")``), so the results are the same bit for bit.
"""

from __future__ import annotations

import numpy as np

__all__ = ["dot3", "level_plan", "level_views"]


def level_plan(robot, gap, one_robot=False):
    """Gauss-Seidel levels of the contacts: level k holds the k-th deepest contact (stable
    in ``gap``) of every robot that has more than k contacts.

    Returns ``sel`` (the contacts in level order), ``ur`` (the robots with contacts, most
    contacts first) and ``sizes`` (contacts per level).  The robots of level k are
    ``ur[:sizes[k]]``, in that order, so a level is a prefix of the robots reordered by
    ``ur`` and the solver works on slices instead of gathering and scattering rows;
    ``loc`` is the slot of each contact's robot in that order (``ur[loc] = robot[sel]``).
    ``one_robot``: all contacts belong to one robot (a shortcut, same result).
    """
    n = len(robot)
    o = gap.argsort(kind="stable")
    if one_robot:  # all contacts of robot[0]: one per level (what follows reduces to this)
        return o, robot[:1].copy(), np.ones(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
    r = robot[o]
    if n and r.max() < 65536:  # a stable sort of 16-bit keys is a radix sort
        r = r.astype(np.uint16)
    o = o[r.argsort(kind="stable")]  # = lexsort((gap, robot))
    r = robot[o]
    first = np.empty(n, dtype=bool)
    first[0] = True
    np.not_equal(r[1:], r[:-1], out=first[1:])
    starts = first.nonzero()[0]
    grp = first.cumsum()
    grp -= 1  # robot group of each contact
    rank = np.arange(n)
    rank -= starts[grp]  # its depth rank within the robot
    cnt = np.empty(len(starts), dtype=np.int64)
    np.subtract(starts[1:], starts[:-1], out=cnt[:-1])
    cnt[-1] = n - starts[-1]
    cmax = cnt.max()
    key = cmax - cnt  # most contacts first
    by_count = (key.astype(np.uint16) if cmax < 65536 else key).argsort(kind="stable")
    slot = np.empty(len(cnt), dtype=np.int64)
    slot[by_count] = np.arange(len(cnt))
    sizes = np.bincount(rank)
    dest = (sizes.cumsum() - sizes)[rank]
    dest += slot[grp]
    sel = np.empty(n, dtype=np.int64)
    sel[dest] = o
    loc = np.empty(n, dtype=np.int64)  # slot (column) of each contact's robot
    loc[dest] = slot[grp]
    return sel, r[starts][by_count], sizes, loc


def level_views(sizes, J, Jm, ikl, tgt, lam):
    """Per level: (number of robots, J, M^-1 J, 1 / (J M^-1 J), targets, impulses); the
    Jacobians are stored by rows, (3, n_contacts)."""
    out, a = [], 0
    for m in sizes.tolist():
        b = a + m
        out.append((m, J[:, a:b], Jm[:, a:b], ikl[a:b], tgt[a:b], lam[a:b]))
        a = b
    return out


def dot3(A, B):
    """Column-wise dot product of (3, m) arrays, summed as (0 + 2) + 1 (the order of
    ``einsum("ij,ij->i")`` on rows, kept so that the results stay bit for bit the same)."""
    p = A * B
    d = p[0] + p[2]
    d += p[1]
    return d
