"""Stepping the MuJoCo scene: one model with many robots, or one model per robot.

:class:`Scene` holds the compiled model(s) and data of ``N`` robots and gives, per
controller step, the wheel rates (rad/s), the body-centre poses, the body velocities and
the contacts with walls and obstacles.  ``layout="separate"`` (default) steps one
one-robot model per robot (robot i's numbers are exactly the same whatever the number of
robots: MuJoCo's solver works on the whole model, so in one shared model the robots'
round-off couples them); ``layout="shared"`` puts all robots in one model (they do not
collide with each other) and steps it with one call.

May import: numpy, :mod:`.model`.
"""

from __future__ import annotations

import numpy as np

from .model import build_model, import_mujoco

__all__ = ["LAYOUTS", "Scene"]

LAYOUTS = ("separate", "shared")
#: seconds of settling (servos at rate 0) before the first step: the model starts with its
#: contacts just touching, and the drop onto their soft equilibrium would otherwise be
#: felt by the wheel sensors (the hinge rate is relative to the pitching body)
SETTLE = 0.5


class Scene:
    """``N`` robots in MuJoCo (see the module docstring).

    Parameters
    ----------
    arena, params : Arena, RobotParams
    start : ndarray (N, 2)
        Body-centre start positions.
    heading : ndarray (N,)
    dt : float
    substeps : int
    layout : {"separate", "shared"}
    """

    def __init__(self, arena, params, start, heading, dt, substeps, layout):
        mj = import_mujoco()
        self.mj, self.params, self.substeps = mj, params, substeps
        N = len(heading)
        self.N = N
        if layout == "shared":
            m = build_model(arena, params, n_chains=N, start=start, heading=heading, dt=dt,
                            substeps=substeps)
            self.groups = [(m, mj.MjData(m), np.arange(N))]
        else:
            self.groups = []
            for i in range(N):
                m = build_model(arena, params, n_chains=1, start=start[i], heading=heading[i],
                                dt=dt, substeps=substeps)
                self.groups.append((m, mj.MjData(m), np.array([i])))
        self._index()
        for m, d, _ in self.groups:  # settle on wheels and skid, servos holding rate 0
            d.ctrl[:] = 0.0
            mj.mj_step(m, d, nstep=max(1, round(SETTLE / m.opt.timestep)))

    def _index(self):
        mj = self.mj
        self.idx = []
        for m, _, rob in self.groups:
            n = len(rob)
            name = [mj.mj_id2name(m, mj.mjtObj.mjOBJ_GEOM, g) or "" for g in range(m.ngeom)]
            owner = np.full(m.ngeom, -1)
            for g, s in enumerate(name):
                if s.startswith("r") and "_" in s:
                    owner[g] = int(s[1:s.index("_")])
            static = np.array([s.startswith(("wall", "box", "disc")) for s in name])
            qv = np.array([[m.jnt_dofadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT,
                                                       f"r{i}_hinge{k}")] for k in range(2)]
                           for i in range(n)])
            fq = np.array([m.jnt_qposadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"r{i}_free")]
                           for i in range(n)])
            fv = np.array([m.jnt_dofadr[mj.mj_name2id(m, mj.mjtObj.mjOBJ_JOINT, f"r{i}_free")]
                           for i in range(n)])
            self.idx.append((qv, fq, fv, owner, static))

    def spin(self) -> np.ndarray:
        """Wheel rates relative to the body (rad/s) ``(N, 2)`` (left, right)."""
        out = np.empty((self.N, 2))
        for (_, d, rob), (qv, *_rest) in zip(self.groups, self.idx, strict=True):
            out[rob] = d.qvel[qv]
        return out

    def step(self, target) -> None:
        """One controller step: servo targets ``target`` (N, 2) rad/s, ``substeps`` steps."""
        mj, k = self.mj, self.substeps
        for m, d, rob in self.groups:
            d.ctrl[:] = target[rob].ravel()
            mj.mj_step(m, d, nstep=k)

    def state(self):
        """``(pose (N, 3), velocity (N, 3), contact (N,) bool, penetration (N,))``.

        Pose: body-box centre x, y and heading; velocity: body-centre vx, vy and yaw rate;
        contact: a robot geom touches a wall or an obstacle; penetration: its largest depth.
        """
        pose = np.empty((self.N, 3))
        vel = np.empty((self.N, 3))
        con = np.zeros(self.N, dtype=bool)
        pen = np.zeros(self.N)
        for (_, d, rob), (_, fq, fv, owner, static) in zip(self.groups, self.idx, strict=True):
            q = d.qpos
            pose[rob, 0] = q[fq]
            pose[rob, 1] = q[fq + 1]
            w, z = q[fq + 3], q[fq + 6]
            x, y = q[fq + 4], q[fq + 5]
            pose[rob, 2] = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
            vel[rob, 0] = d.qvel[fv]
            vel[rob, 1] = d.qvel[fv + 1]
            vel[rob, 2] = d.qvel[fv + 5]  # free joint: angular velocity in the body frame
            n = d.ncon
            if n:
                c = d.contact
                g1, g2, dist = c.geom[:n, 0], c.geom[:n, 1], c.dist[:n]
                hit1 = static[g2] & (owner[g1] >= 0)
                hit2 = static[g1] & (owner[g2] >= 0)
                for who, hit in ((owner[g1], hit1), (owner[g2], hit2)):
                    if np.any(hit):
                        r = rob[who[hit]]
                        con[r] = True
                        np.maximum.at(pen, r, np.maximum(-dist[hit], 0.0))
        return pose, vel, con, pen
