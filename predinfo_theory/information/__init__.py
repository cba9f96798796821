"""Information measures: definitions (what is measured) apart from estimators (how).

Definitions: :class:`MutualInformation`, :class:`PredictiveInformation` (unit bits unless
``base``).  Estimators: :class:`Binned` (plug-in histogram; the paper's 30 bins on [−1, 1]),
:class:`Gaussian` (covariance), :class:`KSG` (nearest neighbours).  Histogram kernels:
:func:`entropy_from_counts`, :func:`mi_from_counts`; streaming accumulation of the one-step
MI of long runs: :class:`StreamingBinnedMI` (the paper's Fig. 3 measurement).  Significance:
:func:`permutation_test`.  Too-short series: :class:`ShortSeriesWarning`.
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
from .gaussian import Gaussian
from .ksg import KSG
from .significance import PermutationResult, permutation_test
from .streaming import ConvergenceTrace, StreamingBinnedMI

__all__ = [
    "KSG",
    "Binned",
    "ConvergenceTrace",
    "Estimator",
    "Gaussian",
    "MutualInformation",
    "PermutationResult",
    "PredictiveInformation",
    "ShortSeriesWarning",
    "StreamingBinnedMI",
    "delay_embed",
    "entropy_from_counts",
    "mi_from_counts",
    "mutual_information",
    "permutation_test",
    "predictive_information",
    "resolve_estimator",
]
