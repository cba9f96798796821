"""Information measures: definitions (what is measured) apart from estimators (how).

Definitions (value objects, bits unless ``base``; each has ``estimate``, ``local`` and,
where a permutation null exists, ``significance``): :class:`Entropy`,
:class:`ConditionalEntropy`, :class:`MutualInformation`,
:class:`ConditionalMutualInformation`, :class:`PredictiveInformation`,
:class:`ActiveInformationStorage`, :class:`EntropyRate`, :class:`TransferEntropy`; the
functions :func:`entropy`, :func:`conditional_entropy`, :func:`mutual_information`,
:func:`conditional_mutual_information`, :func:`predictive_information`,
:func:`active_information_storage`, :func:`entropy_rate`, :func:`transfer_entropy`.
Time series are time-first; ensembles of trials with ``trials=True`` (see
:mod:`.embedding`).

Estimators and the queries they answer (H: entropy, H|: conditional entropy, I: MI,
I|: conditional MI; every time-series measure is one of these on embedded blocks):

=========================  =====  =====  =====  =====  ==================================
estimator                  H      H|     I      I|     data
=========================  =====  =====  =====  =====  ==================================
:class:`Discrete`          yes    yes    yes    yes    integer / categorical, plug-in
:class:`Binned`            yes    yes    yes    yes    real, equal bins, plug-in
:class:`Gaussian`          yes    yes    yes    yes    real, covariance (or given cov)
:class:`KSG`               –      –      yes    yes    real, nearest neighbours
:class:`KozachenkoLeonenko` yes   yes    –      –      real, nearest neighbours
=========================  =====  =====  =====  =====  ==================================

Histogram kernels: :func:`entropy_from_counts`, :func:`mi_from_counts`; streaming
accumulation of the one-step MI of long runs: :class:`StreamingBinnedMI` (the paper's
Fig. 3 measurement).  Significance: :func:`permutation_test`.  Too-short series:
:class:`ShortSeriesWarning`.
"""

from ._core import Estimator, ShortSeriesWarning, delay_embed
from .binned import Binned
from .counts import entropy_from_counts, mi_from_counts
from .definitions import (
    MutualInformation,
    PredictiveInformation,
    mutual_information,
    predictive_information,
    resolve_estimator,
)
from .discrete import Discrete
from .gaussian import Gaussian
from .infodynamics import (
    ActiveInformationStorage,
    EntropyRate,
    TransferEntropy,
    active_information_storage,
    entropy_rate,
    transfer_entropy,
)
from .kl import KozachenkoLeonenko
from .ksg import KSG
from .measures import (
    ConditionalEntropy,
    ConditionalMutualInformation,
    Entropy,
    conditional_entropy,
    conditional_mutual_information,
    entropy,
)
from .significance import PermutationResult, permutation_test
from .streaming import ConvergenceTrace, StreamingBinnedMI

__all__ = [
    "KSG",
    "ActiveInformationStorage",
    "Binned",
    "ConditionalEntropy",
    "ConditionalMutualInformation",
    "ConvergenceTrace",
    "Discrete",
    "Entropy",
    "EntropyRate",
    "Estimator",
    "Gaussian",
    "KozachenkoLeonenko",
    "MutualInformation",
    "PermutationResult",
    "PredictiveInformation",
    "ShortSeriesWarning",
    "StreamingBinnedMI",
    "TransferEntropy",
    "active_information_storage",
    "conditional_entropy",
    "conditional_mutual_information",
    "delay_embed",
    "entropy",
    "entropy_from_counts",
    "entropy_rate",
    "mi_from_counts",
    "mutual_information",
    "permutation_test",
    "predictive_information",
    "resolve_estimator",
    "transfer_entropy",
]
