"""predinfo_theory: the mathematics of Ay et al. (2008), verified and executable.

N. Ay, N. Bertschinger, R. Der, F. Güttler, E. Olbrich, *Predictive information and
explorative behavior of autonomous robots*, Eur. Phys. J. B 63, 329-339 (2008).

The public API is imported lazily: ``import predinfo_theory`` is cheap (no sympy, no
scipy) and each name loads its module on first use.  The table ``_API`` below maps every
public name to the module that defines it.

Information is in bits unless a ``base=`` argument says otherwise; time-series arrays
are time-first, ``(n_steps, ...)``; randomness enters only through an ``rng`` keyword.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

__bibtex__ = """@article{ay2008predictive,
  author  = {Ay, Nihat and Bertschinger, Nils and Der, Ralf and G{\\"u}ttler, Frank
             and Olbrich, Eckehard},
  title   = {Predictive information and explorative behavior of autonomous robots},
  journal = {The European Physical Journal B},
  volume  = {63},
  number  = {3},
  pages   = {329--339},
  year    = {2008},
  doi     = {10.1140/epjb/e2008-00175-0},
}"""

#: public name -> submodule (relative to the package) that defines it
_API: dict[str, str] = {
    # dynamics: fixed points, linearisation, stability (eqs 9, 10, 23-24)
    "fixed_points": "dynamics",
    "stable_fixed_point": "dynamics",
    "linear_gain": "dynamics",
    # closed forms (lambdified derivations)
    "mi_gaussian": "closed_form",
    "mi_unimodal": "closed_form",
    "mi_bimodal": "closed_form",
    # learning rule (eqs 29-30, 34-35, A.4) and learning in the loop (Sec. 5)
    "learning_rule_fixed_point": "learning",
    "learn_map": "learning",
    "learn_loop": "learning",
    "exact_gradient_ascent": "learning",
    "learn_arena": "learning",
    "rule_adiabatic_point": "learning",
    "rule_mean_drift": "learning",
    # simulation of the noisy tanh map (eqs 6-8)
    "simulate_map": "simulate",
    "simulate_loop": "simulate",
    "stream_map": "simulate",
    "simulate_linear": "simulate",
    "map_statistics": "simulate_stats",
    # information measures: definitions and estimators
    "MutualInformation": "information",
    "PredictiveInformation": "information",
    "Binned": "information",
    "Gaussian": "information",
    "KSG": "information",
    "StreamingBinnedMI": "information",
    "mutual_information": "information",
    "predictive_information": "information",
    "permutation_test": "information",
    "mi_from_counts": "information",
    "entropy_from_counts": "information",
    "ShortSeriesWarning": "information",
    # exact numerics of the stationary process
    "exact_mutual_information": "transfer",
    "stationary_density": "transfer",
    "exact_entropy": "transfer",
    "exact_conditional_entropy": "transfer",
    "mixing_time": "transfer_spectral",
    "mi_maximum": "transfer_landmarks",
    "bimodal_onset": "transfer_landmarks",
    "binned_quantities": "transfer_binned",
    "log_mixing_time": "transfer_spectral",
    # exact numerics of the two-channel loop with a general 2x2 C (beyond the paper)
    "loop_stationary_density": "coupled_loop",
    "loop_mutual_information": "coupled_loop",
    "loop_wheel_mutual_information": "coupled_loop",
    "loop_transfer_entropy": "coupled_loop",
    "loop_mixing_time": "coupled_loop",
    "loop_entropy": "coupled_loop",
    "loop_gaussian_information": "coupled_loop",
    "loop_mi_family": "coupled_loop",
    "loop_mi_maximum": "coupled_loop",
    "loop_gradient_ascent": "coupled_loop",
    "loop_rule_endpoints": "coupled_loop",
    "loop_ground_truth": "coupled_loop",
    "LoopValue": "coupled_loop",
    # mean field (eqs 27-28)
    "effective_gain": "meanfield",
    "mi_meanfield": "meanfield",
    "meanfield_solutions": "meanfield",
    # parameter sweeps
    "sweep": "sweeps",
    "SweepResult": "_sweep_result",
}

__all__ = sorted([*_API, "__version__", "__bibtex__", "arena"])


def __getattr__(name: str):
    if name == "arena":
        return importlib.import_module(".arena", __name__)
    try:
        module = _API[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
