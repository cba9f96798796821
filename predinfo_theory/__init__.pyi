# The public API of predinfo_theory, read by lazy_loader.attach_stub (SPEC 1) at import time
# and by type checkers and IDEs.  One line per defining module; names load on first use.
from . import arena as arena
from . import derivations as derivations
from . import information as information
from . import learning as learning
from . import simulate as simulate
from . import sweeps as sweeps
from . import transfer as transfer
from .closed_form import mi_bimodal as mi_bimodal
from .closed_form import mi_gaussian as mi_gaussian
from .closed_form import mi_unimodal as mi_unimodal
from .dynamics import fixed_points as fixed_points
from .dynamics import linear_gain as linear_gain
from .dynamics import stable_fixed_point as stable_fixed_point
from .information import KSG as KSG
from .information import Binned as Binned
from .information import Gaussian as Gaussian
from .information import MutualInformation as MutualInformation
from .information import PredictiveInformation as PredictiveInformation
from .information import ShortSeriesWarning as ShortSeriesWarning
from .information import StreamingBinnedMI as StreamingBinnedMI
from .information import entropy_from_counts as entropy_from_counts
from .information import mi_from_counts as mi_from_counts
from .information import mutual_information as mutual_information
from .information import permutation_test as permutation_test
from .information import predictive_information as predictive_information
from .learning import exact_gradient_ascent as exact_gradient_ascent
from .learning import learn_arena as learn_arena
from .learning import learn_loop as learn_loop
from .learning import learn_map as learn_map
from .learning import learning_rule_fixed_point as learning_rule_fixed_point
from .learning import rule_adiabatic_point as rule_adiabatic_point
from .learning import rule_mean_drift as rule_mean_drift
from .meanfield import effective_gain as effective_gain
from .meanfield import meanfield_solutions as meanfield_solutions
from .meanfield import mi_meanfield as mi_meanfield
from .simulate import map_statistics as map_statistics
from .simulate import simulate_linear as simulate_linear
from .simulate import simulate_loop as simulate_loop
from .simulate import simulate_map as simulate_map
from .simulate import stream_map as stream_map
from .sweeps import SweepResult as SweepResult
from .sweeps import sweep as sweep
from .transfer import bimodal_onset as bimodal_onset
from .transfer import binned_quantities as binned_quantities
from .transfer import exact_conditional_entropy as exact_conditional_entropy
from .transfer import exact_entropy as exact_entropy
from .transfer import exact_mutual_information as exact_mutual_information
from .transfer import log_mixing_time as log_mixing_time
from .transfer import mi_maximum as mi_maximum
from .transfer import mixing_time as mixing_time
from .transfer import stationary_density as stationary_density

__version__: str
__bibtex__: str
