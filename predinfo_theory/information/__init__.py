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

===========================  ===  ===  ===  ===  ===============================
estimator                    H    H|   I    I|   data
===========================  ===  ===  ===  ===  ===============================
:class:`Discrete`            yes  yes  yes  yes  integer / categorical, plug-in
:class:`Binned`              yes  yes  yes  yes  real, equal bins, plug-in
:class:`Gaussian`            yes  yes  yes  yes  real, covariance (or given cov)
:class:`KSG`                 –    –    yes  yes  real, nearest neighbours
:class:`KozachenkoLeonenko`  yes  yes  –    –    real, nearest neighbours
===========================  ===  ===  ===  ===  ===============================

Conventions where the peers differ (JIDT, pyinform, infomeasure, NPEET, scikit-learn)
-----------------------------------------------------------------------------------
* KSG: algorithm 1 by default (scikit-learn, NPEET, infomeasure; JIDT and MILCA default
  to 2); digamma terms ψ(k) + ψ(N) − ⟨ψ(n_x + 1) + ψ(n_y + 1)⟩ (ψ(N), not ψ(N − 1));
  the joint norm is the max of the variables' norms (infomeasure's Euclidean KSG uses the
  norm of the stacked coordinates instead); no noise is added and no rescaling is done
  (scikit-learn scales to unit variance and adds 1e-10·mean|x| noise, infomeasure adds
  N(0, 1e-10²), JIDT normalises and adds 1e-8): ties raise ValueError instead.
* Kozachenko–Leonenko: ψ(N) − ψ(k) + log V_d + d⟨log ε⟩ with the unit ball of the norm
  (infomeasure's ``"kl"`` convention).
* Gaussian: maximum-likelihood covariance (``ddof=0``); MI and CMI do not depend on it,
  entropies differ from ``ddof=1`` by ½ d log(N/(N − 1)).
* Discrete / Binned: plug-in; Miller–Madow adds (m − 1)/(2N) nats per joint entropy
  (m occupied states), as infomeasure's ``"miller_madow"``.
* Transfer entropy: JIDT's embedding (k, l, one τ, lag u); pyinform's
  ``transfer_entropy(s, t, k)`` is l = τ = u = 1; infomeasure's ``prop_time`` is u − 1 and
  its ``step_size`` subsamples time (not τ).
* Ensembles: pooled like pyinform's initial conditions (no embedding across trials).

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
