"""Exact numerics of the stationary noisy tanh map from its discretised transfer operator.

One module per concept:

- :mod:`.operator`: the grid and the Nystrom solver (private helpers), and on it the
  stationary density; the trapezoid rule and the Gaussian kernel it shares with
  :mod:`predinfo_theory.coupled_loop` are in :mod:`._kernel`;
- :mod:`.information`: differential entropy, conditional entropy and the exact MI
  ``I(X_{t+1}; X_t)`` (eqs. 16, 18-21), over scalars or broadcast arrays of (c, sigma);
- :mod:`.result`: the result type of every exact route, one- and two-channel
  (:class:`ExactValue`, a float with ``error``, ``nodes`` and ``unit``; :class:`ExactArray`,
  its ndarray twin for array inputs);
- :mod:`.spectral`: the mode-switching (relaxation) time from the odd part of the operator;
- :mod:`.landmarks`: the maximum of the exact MI over c and the onset of bimodality;
- :mod:`.binned`: the exact infinite-sample limit of the paper's 30-bin plug-in estimates.

This package re-exports the public names only; private helpers are imported from the
module that defines them.  May import: numpy, scipy, :mod:`predinfo_theory._validation`,
its own modules.
"""

from .binned import BinnedQuantities, binned_quantities
from .information import exact_conditional_entropy, exact_entropy, exact_mutual_information
from .landmarks import MIMaximum, bimodal_onset, mi_maximum
from .operator import (
    MAX_NODES,
    StationaryDensity,
    auto_nodes,
    nystrom_entropy,
    stationary_density,
)
from .result import ExactArray, ExactResult, ExactValue
from .spectral import log_mixing_time, mixing_time

__all__ = [
    "MAX_NODES",
    "BinnedQuantities",
    "ExactArray",
    "ExactResult",
    "ExactValue",
    "MIMaximum",
    "StationaryDensity",
    "auto_nodes",
    "bimodal_onset",
    "binned_quantities",
    "exact_conditional_entropy",
    "exact_entropy",
    "exact_mutual_information",
    "log_mixing_time",
    "mi_maximum",
    "mixing_time",
    "nystrom_entropy",
    "stationary_density",
]
