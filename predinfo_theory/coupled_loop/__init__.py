"""Exact transfer-operator numerics of the two-channel loop with a general 2x2 controller.

The loop of eqs. (2), (7)-(8), ``x_{t+1} = tanh(C x_t) + sigma xi_{t+1}`` with
``xi ~ N(0, 1_2)``, for any 2x2 C (the paper's eq. 3, ``C = diag(c, c)``, is the case the
one-channel code of :mod:`predinfo_theory.transfer` covers).  By concept:

* :mod:`.operator` — the 2-D grid, the symmetries of C, the product-structure Nystrom
  operator;
* :mod:`.solver` — the Krylov solver on the symmetry-invariant subspace, the stationary
  density and its entropies (cached);
* :mod:`.information` — exact MI of the 2-D process, per-wheel MI, transfer entropy
  between the wheels, mixing time, and the linear-Gaussian closed forms;
* :mod:`.maximum` — the MI over families of C, its maximum, exact gradient ascent;
* :mod:`.rules` — where the online rules of :func:`predinfo_theory.learn_loop` end
  relative to the exact maximum, and exact ground-truth cases for estimators.

Every value comes as an :class:`~predinfo_theory.transfer.ExactValue` (a float with its
grid-refinement error, grid size and unit; ``LoopValue`` is its old name), or an
:class:`~predinfo_theory.transfer.ExactArray` over a stack of controllers, in bits unless
``base=`` says otherwise.

May import: its own modules.
"""

from .information import (
    LoopValue,
    loop_entropy,
    loop_gaussian_information,
    loop_mixing_time,
    loop_mutual_information,
    loop_transfer_entropy,
    loop_wheel_mutual_information,
)
from .maximum import (
    LoopAscentResult,
    LoopMIMaximum,
    controller_distance,
    loop_controller,
    loop_gradient_ascent,
    loop_mi_family,
    loop_mi_maximum,
)
from .operator import loop_grid_size, symmetry_group
from .rules import GROUND_TRUTH_CONTROLLERS, loop_ground_truth, loop_rule_endpoints
from .solver import LoopDensity, loop_stationary_density

__all__ = [
    "LoopDensity", "LoopValue", "loop_stationary_density", "loop_grid_size",
    "symmetry_group", "loop_entropy", "loop_mutual_information",
    "loop_wheel_mutual_information", "loop_transfer_entropy", "loop_mixing_time",
    "loop_gaussian_information", "loop_controller", "loop_mi_family", "LoopMIMaximum",
    "loop_mi_maximum", "loop_gradient_ascent", "LoopAscentResult", "controller_distance",
    "loop_rule_endpoints", "loop_ground_truth", "GROUND_TRUTH_CONTROLLERS",
]
