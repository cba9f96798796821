"""The paper's robot in MuJoCo (issue 23): a 3-D second embodiment beside the 2-D arena.

:func:`mjcf` / :func:`build_model` generate the scene from the numpy arena's
:class:`~predinfo_theory.arena.robot.RobotParams` and
:class:`~predinfo_theory.arena.geometry.Arena` (:mod:`.model`); :func:`run_mujoco` is
:func:`predinfo_theory.arena.run` on it, returning the same
:class:`~predinfo_theory.arena.run.ArenaRun` (:mod:`.run`).  mujoco is an optional
dependency (``pip install "predinfo_theory[mujoco]"``), imported only when a model is
built; this package imports without it.

May import: its own submodules.
"""

from .model import MISSING_MESSAGE, build_model, import_mujoco, mjcf
from .run import run_mujoco

__all__ = ["MISSING_MESSAGE", "build_model", "import_mujoco", "mjcf", "run_mujoco"]
