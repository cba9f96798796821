"""Learning the controller online (Sec. 5): rule (30) on the map, the loop and the robot.

- :mod:`.common`: shared pieces (per-chain arguments, streams, bounds, :class:`LearningDiverged`);
- :mod:`.rule`: :func:`learn_map`, the fixed point and the slow-learning limit of rule (30);
- :mod:`.gradient`: :func:`exact_gradient_ascent` on the exact MI (eq. 29);
- :mod:`.loop`: the two-channel rule on the loop ``x' = tanh(C x) + sigma xi``;
- :mod:`.robot`: :func:`learn_arena`, rule (30) in the arena robot.

The rules on the map and the loop run in compiled kernels
(:mod:`predinfo_theory.simulate._rule_kernel`, loaded on first use).

Re-exports the public names only.  May import: numpy, scipy, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`, :mod:`predinfo_theory.transfer`, :mod:`predinfo_theory.arena`,
:mod:`predinfo_theory.simulate` (its kernels, inside the functions).
"""

from .common import BLOCK, LearningDiverged
from .gradient import GradientAscentResult, exact_gradient_ascent
from .loop import LoopLearningResult, learn_loop, loop_mi_gradient
from .robot import ArenaLearningResult, learn_arena
from .rule import (
    LearningResult,
    learn_map,
    learning_rule_fixed_point,
    rule_adiabatic_point,
    rule_mean_drift,
)

__all__ = [
    "BLOCK",
    "ArenaLearningResult",
    "GradientAscentResult",
    "LearningDiverged",
    "LearningResult",
    "LoopLearningResult",
    "exact_gradient_ascent",
    "learn_arena",
    "learn_loop",
    "learn_map",
    "learning_rule_fixed_point",
    "loop_mi_gradient",
    "rule_adiabatic_point",
    "rule_mean_drift",
]
