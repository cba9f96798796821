"""Exact numerics of the stationary noisy tanh map from its discretised transfer operator.

One module per concept:

- :mod:`.operator`: the grid and the Nystrom solver (private helpers), and on it the
  stationary density, differential entropy, conditional entropy and the exact MI
  ``I(X_{t+1}; X_t)`` (eqs. 16, 18-21); the trapezoid rule and the Gaussian kernel it
  shares with :mod:`predinfo_theory.coupled_loop` are in :mod:`._kernel`;
- :mod:`.spectral`: the mode-switching (relaxation) time from the odd part of the operator;
- :mod:`.landmarks`: the maximum of the exact MI over c and the onset of bimodality;
- :mod:`.binned`: the exact infinite-sample limit of the paper's 30-bin plug-in estimates.

This package re-exports the public names only; private helpers are imported from the
module that defines them.  May import: numpy, scipy, :mod:`predinfo_theory._validation`.
"""

from .binned import BinnedQuantities, binned_quantities
from .landmarks import MIMaximum, bimodal_onset, mi_maximum
from .operator import (
    MAX_NODES,
    StationaryDensity,
    auto_nodes,
    exact_conditional_entropy,
    exact_entropy,
    exact_mutual_information,
    nystrom_entropy,
    stationary_density,
)
from .spectral import log_mixing_time, mixing_time

__all__ = [
    "MAX_NODES",
    "BinnedQuantities",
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
