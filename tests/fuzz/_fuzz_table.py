"""The fuzz table: every public callable, a valid baseline call, and each parameter's kind.

*Every public callable* is every callable name in the ``__all__`` of the public modules
(:data:`PUBLIC_MODULES`), plus the public methods (classmethods included) of every class
among them.  Each needs a line in :data:`BASELINES` (the valid values of its required
arguments, chosen small so a probe is cheap) or in :data:`EXEMPT` (with the reason), and
every parameter must be classifiable by :func:`_fuzz_kinds.classify` (or be listed in
:data:`KIND_OVERRIDES`): a new public function therefore fails ``test_table_is_complete``
until it is described, and is fuzzed from then on.
"""

from __future__ import annotations

import importlib
import inspect
from dataclasses import dataclass

import numpy as np
from _fuzz_kinds import Kind, classify

PUBLIC_MODULES = ("predinfo_theory", "predinfo_theory.arena", "predinfo_theory.information",
                  "predinfo_theory.sweeps", "predinfo_theory.derivations",
                  "predinfo_theory.transfer", "predinfo_theory.simulate",
                  "predinfo_theory.learning", "predinfo_theory.dynamics",
                  "predinfo_theory.meanfield", "predinfo_theory.closed_form",
                  "predinfo_theory.coupled_loop", "predinfo_theory.testing",
                  "predinfo_theory.testing.strategies", "predinfo_theory.display",
                  "predinfo_theory.exceptions")

_rs = np.random.default_rng(20080)
X = _rs.normal(size=300)
Y = X + 0.5 * _rs.normal(size=300)
AR = np.zeros(300)
for _t in range(1, 300):
    AR[_t] = 0.8 * AR[_t - 1] + _rs.normal()
C2 = [[0.9, 0.0], [0.0, 0.9]]
Z = _rs.normal(size=300)
XD = _rs.integers(0, 3, size=300)                 # discrete samples for the plug-in kinds
YD = (XD + _rs.integers(0, 2, size=300)) % 3
COV = np.array([[1.0, 0.5], [0.5, 1.0]])
SMALL_GRID = {"c": [0.5], "sigma": [0.1], "n_steps": [50]}
#: the coupled loop's cheap settings: sigma >= 0.2, a small gain, no refinement grid
CL = np.diag([0.5, 0.5])
CL_SIGMA = 0.3


@dataclass(frozen=True)
class Lazy:
    """A baseline value built in the probe worker (``factory`` names a function here)."""

    factory: str

    def build(self):
        return globals()[self.factory]()


def _demo():
    from predinfo_theory.sweeps import demo_task
    return demo_task


def _binned():
    import predinfo_theory as P

    return P.Binned()


def _linear_drift():
    return lambda x: 0.6 * x


def _streaming():
    import predinfo_theory as P

    s = P.StreamingBinnedMI()
    s.update(np.tanh(AR[:, None] / 3))
    return s


def _loop_density():
    from predinfo_theory.coupled_loop import loop_stationary_density

    return loop_stationary_density(CL, CL_SIGMA, refine=False)


def _report():
    import predinfo_theory as P
    from predinfo_theory.testing import check_estimator

    return check_estimator(P.Gaussian(), "gaussian/ar1(0.8)/mi", lengths=(100, 200),
                           n_repeats=2)


def _exact_case():
    from predinfo_theory.testing import get_exact_case

    return get_exact_case("gaussian/ar1(0.8)/mi")


def _tanh_map():
    from predinfo_theory.testing import TanhMap

    return TanhMap(0.5, 0.3)


def _ar1():
    from predinfo_theory.testing import ar_process

    return ar_process([0.5])


def _pi11():
    import predinfo_theory as P

    return P.PredictiveInformation(1, 1)


#: record types (results a producer builds; the values they hold are the producer's) ->
#: a producer of a valid instance: the constructor is called with that instance's fields
#: and every field is probed with values a record must store as given ("record" kind)
RECORDS = {
    "ArenaLearningResult": ("predinfo_theory.learning", "learn_arena",
                            dict(c0=0.9, sigma=0.06, n_steps=40, eps=0.01, rng=1)),
    "ArenaRun": ("predinfo_theory.arena", "run", dict(c=0.9, sigma=0.06, n_steps=50, rng=1)),
    "BinnedQuantities": ("predinfo_theory", "binned_quantities", dict(c=0.9, sigma=0.06)),
    "Eq10Error": ("predinfo_theory.dynamics", "eq10_error", dict(c=1.1)),
    "GradientAscentResult": ("predinfo_theory", "exact_gradient_ascent",
                             dict(c0=0.9, sigma=0.06)),
    "LearningResult": ("predinfo_theory", "learn_map",
                       dict(c0=0.9, sigma=0.06, n_steps=50, eps=0.01, rng=1)),
    "LoopLearningResult": ("predinfo_theory", "learn_loop",
                           dict(C0=C2, sigma=0.06, n_steps=50, eps=0.01, rng=1)),
    "MIMaximum": ("predinfo_theory", "mi_maximum", dict(sigma=0.06)),
    "MapStatistics": ("predinfo_theory", "map_statistics",
                      dict(c=0.9, sigma=0.06, n_steps=200, rng=1)),
    "StationaryDensity": ("predinfo_theory", "stationary_density", dict(c=0.9, sigma=0.06)),
    "PermutationResult": ("predinfo_theory", "permutation_test",
                          dict(x=X, y=Y, n_permutations=5, rng=1)),
    "LoopValue": ("predinfo_theory", "loop_mutual_information",
                  dict(C=CL, sigma=CL_SIGMA, refine=False)),
    "ExactValue": ("predinfo_theory", "exact_mutual_information", dict(c=0.9, sigma=0.06)),
    "ExactArray": ("predinfo_theory", "exact_mutual_information",
                   dict(c=[0.5, 0.9], sigma=0.06)),
    "LoopDensity": ("predinfo_theory", "loop_stationary_density",
                    dict(C=CL, sigma=CL_SIGMA, refine=False)),
    "LoopMIMaximum": ("predinfo_theory", "loop_mi_maximum",
                      dict(sigma=CL_SIGMA, c_range=(0.4, 0.6), d_range=(0.0, 0.2),
                           n_scan=(3, 3), xatol=0.05)),
    "LoopAscentResult": ("predinfo_theory", "loop_gradient_ascent",
                         dict(C0=CL, sigma=CL_SIGMA, bound=0.6, max_iter=1, gtol=1e-2)),
    "CaseResult": (None, "_report_row", {}),
    "EstimatorReport": (None, "_report", {}),
    "Derivation": ("predinfo_theory.derivations", "derive", dict(paper_id="eq9")),
    "SweepResult": (None, "_sweep_result", {}),
    "ConvergenceTrace": (None, "_trace", {}),
}


def _report_row():
    return _report().rows[0]


def _sweep_result():
    import predinfo_theory as P

    return P.sweep(_demo(), SMALL_GRID, executor="serial", progress=False)


def _trace():
    return _streaming().history


_RECORD_CACHE: dict = {}


def record_instance(name: str):
    """A valid instance of the record type ``name`` (built once per process)."""
    if name not in _RECORD_CACHE:
        module, fn, kwargs = RECORDS[name]
        if module is None:
            _RECORD_CACHE[name] = globals()[fn]()
        else:
            _RECORD_CACHE[name] = getattr(importlib.import_module(module), fn)(**kwargs)
    return _RECORD_CACHE[name]


@dataclass(frozen=True)
class FieldOf:
    """A baseline value: field ``field`` of a valid instance of record ``record``."""

    record: str
    field: str

    def build(self):
        return getattr(record_instance(self.record), self.field)


#: exception and warning types: called with a message (and their documented attributes)
EXCEPTIONS = {
    "WorkTooLargeError": {"args": ("n_steps too large",)},
    "DegenerateCovarianceWarning": {"args": ("singular",)},
    "SweepTaskWarning": {"args": ("task failed",)},
    "ShortSeriesWarning": {"message": "short", "estimate": 0.1, "n_samples": 5,
                           "min_samples": 10},
    "LearningDiverged": {"message": "diverged", "t": np.arange(2), "trace": np.zeros(2),
                         "step": 1, "chain": 0, "value": 2.0},
}

#: entries whose every call is refused by design (the inherited MI methods of an entropy
#: estimator): their baseline must be a clean ValueError
ALWAYS_REFUSES = {"KozachenkoLeonenko.estimate", "KozachenkoLeonenko.local"}

def _record_fields(name: str) -> list[str]:
    """The constructor parameters of a record type (its dataclass / namedtuple fields)."""
    import dataclasses as dc

    cls = next(getattr(m, name) for m in map(importlib.import_module, PUBLIC_MODULES)
               if name in getattr(m, "__all__", ()))
    if dc.is_dataclass(cls):
        return [f.name for f in dc.fields(cls) if f.init]
    return list(getattr(cls, "_fields", ()))   # namedtuples, the exact results


#: entry id -> valid values of the required (and speed-relevant) arguments
BASELINES: dict[str, dict] = {
    "bimodal_onset": {"sigma": 0.06},
    "binned_quantities": {"c": 0.9, "sigma": 0.06},
    "effective_gain": {"c": 1.2, "sigma": 0.06},
    "entropy_from_counts": {"counts": np.array([3.0, 1.0, 0.0, 4.0])},
    "exact_conditional_entropy": {"c": 0.9, "sigma": 0.06},
    "exact_entropy": {"c": 0.9, "sigma": 0.06},
    "exact_gradient_ascent": {"c0": 0.9, "sigma": 0.06},
    "exact_mutual_information": {"c": 0.9, "sigma": 0.06},
    "fixed_points": {"c": 1.5},
    "learn_arena": {"c0": 0.9, "sigma": 0.06, "n_steps": 40, "eps": 0.01, "rng": 1},
    "learn_loop": {"C0": C2, "sigma": 0.06, "n_steps": 50, "eps": 0.01, "rng": 1},
    "learn_map": {"c0": 0.9, "sigma": 0.06, "n_steps": 50, "eps": 0.01, "rng": 1},
    "learning_rule_fixed_point": {},
    "linear_gain": {"c": 1.5},
    "log_mixing_time": {"c": 0.9, "sigma": 0.06},
    "map_statistics": {"c": 0.9, "sigma": 0.06, "n_steps": 200, "rng": 1},
    "meanfield_solutions": {"c": 1.2, "sigma": 0.06},
    "mi_bimodal": {"L": 0.5},
    "mi_from_counts": {"joint": np.array([[3.0, 1.0], [1.0, 3.0]])},
    "mi_gaussian": {"c": 0.5},
    "mi_maximum": {"sigma": 0.06},
    "mi_meanfield": {"c": 1.2, "sigma": 0.06},
    "mi_unimodal": {"L": 0.5},
    "mixing_time": {"c": 0.9, "sigma": 0.06},
    "mutual_information": {"x": X, "y": Y},
    "permutation_test": {"x": X, "y": Y, "n_permutations": 20, "rng": 1},
    "predictive_information": {"series": AR},
    "rule_adiabatic_point": {"sigma": 0.06},
    "rule_mean_drift": {"c": 0.9, "sigma": 0.06},
    "simulate_linear": {"c": 0.5, "sigma": 0.06, "n_steps": 50, "rng": 1},
    "simulate_loop": {"C": C2, "sigma": 0.06, "n_steps": 50, "rng": 1},
    "simulate_map": {"c": 0.9, "sigma": 0.06, "n_steps": 50, "rng": 1},
    "stable_fixed_point": {"c": 1.5},
    "stationary_density": {"c": 0.9, "sigma": 0.06},
    "stream_map": {"c": 0.9, "sigma": 0.06, "n_steps": 50, "chunk_steps": 16, "rng": 1},
    "sweep": {"fn": Lazy("_demo"), "grid": SMALL_GRID, "executor": "serial", "progress": False},
    "demo_task": {"c": 0.5, "sigma": 0.1, "n_steps": 50, "rng": 1},
    "derive": {"paper_id": "eq9"},
    "auto_nodes": {"c": 0.9, "sigma": 0.06},
    "nystrom_entropy": {"drift": Lazy("_linear_drift"), "sigma": 0.1, "half_width": 1.5,
                        "nodes": 200},
    "binned_run_task": {"c": 0.9, "sigma": 0.06, "n_steps": 200, "rng": 1},
    "loop_mi_gradient": {"C": C2, "x": np.array([0.1, 0.2])},
    "jacobian": {"C": C2, "x": np.array([0.1, 0.2])},
    "is_stable": {"c": 1.5, "x": 0.0},
    "eq10_fixed_point": {"c": 1.1}, "eq10_error": {"c": 1.1},
    "gamma_mean": {"v": 0.5},
    "numeric": {"name": "eq17"},
    "statements": {},
    "Binned": {}, "KSG": {}, "Gaussian": {}, "MutualInformation": {},
    "PredictiveInformation": {}, "StreamingBinnedMI": {}, "Arena": {}, "RobotParams": {},
    "World": {"rng": 1},
    "run": {"c": 0.9, "sigma": 0.06, "n_steps": 50, "rng": 1},
    "delay_embed": {"series": AR[:, None], "past": 1, "future": 1},
    "resolve_estimator": {"estimator": "binned"},
    # information dynamics (issue 13) and the estimator conformance harness
    "ActiveInformationStorage": {}, "ActiveInformationStorage.embedding_spec": {},
    "ActiveInformationStorage.estimate": {"series": AR},
    "ActiveInformationStorage.local": {"series": AR},
    "ActiveInformationStorage.significance": {"series": AR, "n_permutations": 5, "rng": 1},
    "EntropyRate": {}, "EntropyRate.embedding_spec": {}, "EntropyRate.estimate": {"series": AR},
    "EntropyRate.local": {"series": AR},
    "EntropyRate.significance": {"series": AR, "n_permutations": 5, "rng": 1},
    "ConditionalEntropy": {}, "ConditionalEntropy.estimate": {"x": XD, "y": YD},
    "ConditionalEntropy.local": {"x": XD, "y": YD},
    "ConditionalEntropy.significance": {"x": XD, "y": YD, "n_permutations": 5, "rng": 1},
    "ConditionalMutualInformation": {},
    "ConditionalMutualInformation.estimate": {"x": X, "y": Y, "z": Z},
    "ConditionalMutualInformation.local": {"x": X, "y": Y, "z": Z},
    "ConditionalMutualInformation.significance": {"x": X, "y": Y, "z": Z,
                                                  "n_permutations": 5, "rng": 1},
    "Discrete": {}, "Discrete.entropy": {"x": XD}, "Discrete.estimate": {"x": XD, "y": YD},
    "Discrete.local": {"x": XD, "y": YD},
    "Entropy": {}, "Entropy.estimate": {"x": XD}, "Entropy.local": {"x": XD},
    "Gaussian.entropy_from_covariance": {"cov": COV},
    "Gaussian.mi_from_covariance": {"cov": COV, "x": [0], "y": [1]},
    "KozachenkoLeonenko": {}, "KozachenkoLeonenko.estimate": {"x": X, "y": Y},
    "KozachenkoLeonenko.local": {"x": X, "y": Y},
    "MutualInformation.significance": {"x": X, "y": Y, "n_permutations": 5, "rng": 1},
    "PredictiveInformation.embedding_spec": {},
    "PredictiveInformation.significance": {"series": AR, "n_permutations": 5, "rng": 1},
    "TransferEntropy": {}, "TransferEntropy.embedding_spec": {},
    "TransferEntropy.estimate": {"source": X, "target": Y},
    "TransferEntropy.local": {"source": X, "target": Y},
    "TransferEntropy.significance": {"source": X, "target": Y, "n_permutations": 5,
                                     "rng": 1},
    "active_information_storage": {"series": AR},
    "conditional_entropy": {"x": XD, "y": YD},
    "conditional_mutual_information": {"x": X, "y": Y, "z": Z},
    "entropy": {"x": XD}, "entropy_rate": {"series": AR},
    "transfer_entropy": {"source": X, "target": Y},
    "check_estimator": {"estimator": Lazy("_binned"), "cases": "gaussian/ar1(0.8)/mi",
                        "lengths": (100, 200), "n_repeats": 2},
    # the coupled loop (issue 14): the cheap entry points (the density-based ones: EXEMPT)
    "symmetry_group": {"C": C2}, "controller_distance": {"C": C2, "C_star": np.eye(2)},
    "loop_controller": {"family": "symmetric", "c": 1.0, "d": 0.1},
    "loop_gaussian_information": {"C": [[0.5, 0.1], [0.1, 0.5]], "sigma": 0.3},
    "loop_stationary_density": {"C": CL, "sigma": CL_SIGMA, "refine": False},
    "loop_grid_size": {"C": CL, "sigma": CL_SIGMA},
    **{f: {"C": CL, "sigma": CL_SIGMA, "refine": False}
       for f in ("loop_entropy", "loop_mutual_information", "loop_wheel_mutual_information",
                 "loop_mixing_time")},
    "loop_transfer_entropy": {"C": [[0.5, 0.2], [0.0, 0.5]], "sigma": CL_SIGMA,
                              "refine": False},
    "loop_mi_family": {"family": "symmetric", "c": [0.5], "d": [0.0], "sigma": CL_SIGMA},
    "loop_mi_maximum": {"sigma": CL_SIGMA, "c_range": (0.4, 0.6), "d_range": (0.0, 0.2),
                        "n_scan": (3, 3), "xatol": 0.05},
    "loop_gradient_ascent": {"C0": CL, "sigma": CL_SIGMA, "bound": 0.6, "max_iter": 1,
                             "gtol": 1e-2},
    "loop_rule_endpoints": {"sigma": CL_SIGMA, "starts": [CL], "C_star": CL,
                            "mi_star": 0.1, "rules": ["local"], "n_steps": 50, "rng": 1},
    "loop_ground_truth": {"sigma": CL_SIGMA, "names": ["one_way"]},
    "LoopDensity.marginal": {"wheel": 1},
    # the estimator protocol on prepared blocks (the definitions build them)
    **{f"{est}.{m}": {"kind": "mi", "blocks": [X[:, None], Y[:, None]]}
       for est in ("Gaussian", "KSG") for m in ("query", "local_query")},
    # Binned (also the receiver of the abstract Estimator entries) works on bin numbers
    **{f"{est}.{m}": {"kind": "mi", "blocks": [np.digitize(X, [-1, 0, 1])[:, None],
                                               np.digitize(Y, [-1, 0, 1])[:, None]]}
       for est in ("Estimator", "Binned") for m in ("query", "local_query")},
    **{f"Discrete.{m}": {"kind": "mi", "blocks": [XD[:, None], YD[:, None]]}
       for m in ("query", "local_query")},
    **{f"KozachenkoLeonenko.{m}": {"kind": "entropy", "blocks": [X[:, None]]}
       for m in ("query", "local_query")},
    "Estimator.estimate": {"x": X, "y": Y}, "Estimator.local": {"x": X, "y": Y},
    "Estimator": {},
    # the public estimator protocol (issue 20 sec. 3): prepare / pair, require / supports
    # (errors name the variable by the name given: here "value", the fuzzed parameter)
    **{f"{est}.prepare": {"name": "value", "value": XD if est == "Discrete" else X}
       for est in ("Estimator", "Binned", "KSG", "Gaussian", "KozachenkoLeonenko", "Discrete")},
    **{f"{est}.pair": ({"x": XD, "y": YD} if est == "Discrete" else {"x": X, "y": Y})
       for est in ("Estimator", "Binned", "KSG", "Gaussian", "KozachenkoLeonenko", "Discrete")},
    **{f"{est}.{m}": {"kind": "entropy" if est == "KozachenkoLeonenko" else "mi"}
       for est in ("Estimator", "Binned", "KSG", "Gaussian", "KozachenkoLeonenko", "Discrete")
       for m in ("require", "supports")},
    # an estimator holds its definition (issue 20 sec. 3): params(), replace(**changes)
    **{f"{est}.{m}": {}
       for est in ("Estimator", "Binned", "KSG", "Gaussian", "KozachenkoLeonenko", "Discrete")
       for m in ("params", "replace")},
    # the public test kit (predinfo_theory.testing) and the notebook display helper
    "ExactCase": {"name": "fuzz/pi", "process": Lazy("_tanh_map"), "definition": Lazy("_pi11")},
    "ExactCase.exact": {}, "ExactCase.sample": {"n": 50, "rng": 1},
    "EstimatorReport.row": {"case": "gaussian/ar1(0.8)/mi"}, "EstimatorReport.table": {},
    "LinearGaussian": {"A": [[0.5]], "Q": [[1.0]]},
    "LinearGaussian.covariance": {"items": [("series", 0), ("series", 1)]},
    "LinearGaussian.exact": {"definition": Lazy("_pi11")},
    "LinearGaussian.simulate": {"n_steps": 50, "rng": 1},
    "TanhMap": {"c": 0.5, "sigma": 0.3}, "TanhMap.burn_in": {},
    "TanhMap.exact": {"definition": Lazy("_pi11")},
    "TanhMap.simulate": {"n_steps": 50, "rng": 1},
    "ar_process": {"coefficients": [0.5]},
    "exact_cases": {}, "get_exact_case": {"name": "gaussian/ar1(0.8)/mi"},
    "register_exact_case": {"case": Lazy("_exact_case"), "replace": True},
    "noises": {}, "gains": {"regime": "bimodal", "sigma": 0.3}, "map_parameters": {},
    "map_series": {"n_steps": 50}, "ar_coefficients": {}, "ar_series": {"n_steps": 50},
    "show_derivation": {"paper_id": "eq9"},
    # methods
    "Binned.digits": {"a": X[:, None]}, "Binned.codes": {"digits": np.array([[0, 1], [2, 3]])},
    "Binned.shuffle_bias": {"x": X, "y": Y, "n_shuffles": 3, "rng": 1},
    "Binned.estimate": {"x": X, "y": Y}, "Binned.local": {"x": X, "y": Y},
    "KSG.estimate": {"x": X, "y": Y}, "KSG.local": {"x": X, "y": Y},
    "Gaussian.estimate": {"x": X, "y": Y}, "Gaussian.local": {"x": X, "y": Y},
    "MutualInformation.estimate": {"x": X, "y": Y}, "MutualInformation.local": {"x": X, "y": Y},
    "PredictiveInformation.embed": {"series": AR},
    "PredictiveInformation.estimate": {"series": AR},
    "PredictiveInformation.local": {"series": AR},
    "StreamingBinnedMI.update": {"chunk": np.tanh(AR[:, None] / 3)},
    "StreamingBinnedMI.merge": {"other": Lazy("_streaming")},
    "StreamingBinnedMI.estimate": {}, "StreamingBinnedMI.value": {},
    "StreamingBinnedMI.entropy": {},
    "StreamingBinnedMI.joint_entropy": {}, "StreamingBinnedMI.conditional_entropy": {},
    "Binned.paper": {}, "ExactResult": {},
    "Arena.paper": {}, "Arena.empty": {}, "Arena.mirrored": {},
    "Arena.obstacle_distance": {"x": 0.5, "y": 0.5}, "Arena.clearance": {"x": 0.5, "y": 0.5},
    "Arena.obstacle_at": {"x": 0.5, "y": 0.5}, "Arena.free_fraction": {"resolution": 41},
    "Arena.cell_index": {"x": 0.5, "y": 0.5},
    "RobotParams.points": {}, "RobotParams.describe": {},
    "World.sense": {}, "World.step": {"y": np.array([[0.1, 0.1]])}, "World.outline": {},
    "World.reference_step": {"y": np.array([[0.1, 0.1]])},
    "ArenaRun.mutual_information": {}, "ArenaRun.entropy": {},
    "ArenaRun.conditional_entropy": {}, "ArenaRun.visit_counts": {},
    "ArenaRun.spatial_entropy": {}, "ArenaRun.cells_visited": {},
    "ArenaRun.radius_of_gyration": {}, "ArenaRun.distance": {},
    "ArenaRun.contact_fraction": {}, "ArenaRun.blocked_fraction": {},
    "ArenaRun.deadlock_fraction": {}, "ArenaRun.longest_blocked": {},
    "ArenaRun.max_penetration": {},
    **{name: {k: FieldOf(name, k) for k in _record_fields(name)} for name in RECORDS},
    **{name: dict(kw) for name, kw in EXCEPTIONS.items()},
    "SweepResult.params": {"index": 0}, "SweepResult.to_array": {},
    "SweepResult.stack": {}, "SweepResult.to_dict": {},
    "SweepResult.to_xarray": {}, "SweepResult.to_dataframe": {},
    "Derivation.latex": {}, "Derivation.show": {},
}

#: multi-argument probes: the examples of issue 11, pinned (entry, kwargs, verdict)
EXTRA_PROBES = [
    ("mutual_information", {"x": np.ones(500), "y": np.ones(500), "estimator": "ksg"},
     "either"),
    ("mutual_information", {"x": X, "y": 2 * X + 1, "estimator": "gaussian"}, "either"),
    ("mutual_information", {"x": np.repeat(np.arange(20.0), 15),
                            "y": np.repeat(np.arange(20.0), 15), "estimator": "ksg"},
     "either"),
    ("entropy_from_counts", {"counts": np.array([1e308, 1e308])}, "either"),
    ("entropy_from_counts", {"counts": np.array([1.5, 2.5]), "miller_madow": True},
     "refuse"),
    ("mi_from_counts", {"joint": np.array([[0.5, 1.5], [1.0, 1.0]]), "miller_madow": True},
     "refuse"),
    ("exact_mutual_information", {"c": 1.07, "sigma": 1e-320}, "either"),
    ("Arena.cell_index", {"x": float("nan"), "y": float("nan")}, "refuse"),
    ("run", {"c": [], "n_steps": 100}, "either"),
    ("simulate_map", {"c": 0.9, "sigma": 0.06, "n_steps": 100, "n_chains": 10**12},
     "either"),
    ("simulate_map", {"c": 0.9, "sigma": 0.06, "n_steps": 10**12}, "either"),
    ("mi_maximum", {"sigma": 0.06, "xatol": float("nan")}, "refuse"),
    ("RobotParams", {"wheel_mass": 5e-324}, "either"),
    ("RobotParams", {"body_mass": 5e-324}, "either"),
]

#: no exemptions: every public callable has a baseline (issue 22)
EXEMPT: dict[str, str] = {}

#: entry id -> findings left to the branch that owns the code (reported, not asserted)
KNOWN_GAPS: dict[str, str] = {}

#: (entry id, parameter) -> kind, where the docstring does not say enough
KIND_OVERRIDES: dict[tuple[str, str], Kind] = {
    **{(name, f): Kind("record") for name in RECORDS for f in _record_fields(name)},
    **{(name, f): Kind("record") for name, kw in EXCEPTIONS.items() for f in kw
       if f != "args"},
    **{(f"{est}.{m}", "kind"): Kind("choice", choices=("entropy", "cond_entropy", "mi", "cmi"))
       for est in ("Estimator", "Binned", "Gaussian", "KSG", "Discrete", "KozachenkoLeonenko")
       for m in ("query", "local_query")},
    **{(f"{est}.{m}", "blocks"): Kind("object")
       for est in ("Estimator", "Binned", "Gaussian", "KSG", "Discrete", "KozachenkoLeonenko")
       for m in ("query", "local_query")},
    **{(f"{est}.query", "what"): Kind("text", optional=True)
       for est in ("Estimator", "Binned", "Gaussian", "KSG", "Discrete", "KozachenkoLeonenko")},
    ("ExactCase", "name"): Kind("text"),
    ("ExactCase", "process"): Kind("object"),
    ("ExactCase", "definition"): Kind("object"),
    ("ExactCase", "tags"): Kind("object", optional=True, accept=((),)),
    ("LinearGaussian", "observe"): Kind("object", optional=True),
    ("LinearGaussian", "A"): Kind("array"), ("LinearGaussian", "Q"): Kind("array"),
    ("LinearGaussian.covariance", "items"): Kind("object"),
    ("LinearGaussian.exact", "definition"): Kind("object"),
    ("TanhMap.exact", "definition"): Kind("object"),
    ("EstimatorReport.row", "case"): Kind("text"),
    ("get_exact_case", "name"): Kind("text"),
    ("register_exact_case", "case"): Kind("object"),
    ("exact_cases", "kind"): Kind("text", optional=True),
    ("exact_cases", "measure"): Kind("text", optional=True),
    ("exact_cases", "tags"): Kind("object", optional=True, accept=((), "x")),
    ("exact_cases", "max_dim"): Kind("int", low=1, optional=True),
    ("ar_process", "coefficients"): Kind("array"),
    # a run's start: "random" (the default, Sec. 4.2), "fixed" / None (arena.start) or
    # positions (issue 19 sec. 5)
    **{(eid, "start"): Kind("object", optional=True, accept=("random", "fixed"),
                            extra=("corner", 1.5, np.array([np.nan, 0.0])))
       for eid in ("run", "learn_arena", "run_mujoco")},
    # old names still accepted with a DeprecationWarning (issue 20 sec. 4)
    ("ar_process", "noise"): Kind("positive", low=0.0, closed=(False, True), optional=True),
    ("World", "n_robots"): Kind("int", low=1, optional=True),
    ("ArenaRun.visit_counts", "bins"): Kind("int", low=1, optional=True),
    ("Arena.cell_index", "bins"): Kind("int", low=1, optional=True),
    ("show_derivation", "paper_id"): Kind("text"),
    ("loop_rule_endpoints", "starts"): Kind("array"),
    ("loop_rule_endpoints", "C_star"): Kind("array"),
    ("loop_rule_endpoints", "rules"): Kind("object", accept=("local",)),
    ("loop_ground_truth", "names"): Kind("object", optional=True, accept=("one_way",)),
    ("loop_mi_maximum", "n_scan"): Kind("pair"),
    ("loop_mi_family", "c"): Kind("array"), ("loop_mi_family", "d"): Kind("array"),
    ("loop_wheel_mutual_information", "wheel"): Kind("object", accept=(1, 2), extra=(0, 3)),
    ("loop_transfer_entropy", "source"): Kind("object", accept=(1, 2), extra=(0, 3)),
    ("loop_transfer_entropy", "target"): Kind("object", accept=(1, 2), extra=(0, 3)),
    ("LoopDensity.marginal", "wheel"): Kind("object", accept=(1, 2), extra=(0, 3)),
    # the coupled loop's cheap settings (issue 22): a valid sigma below 0.2 is not probed
    # (each 2-D solve costs ~sigma^-4; the grid-size limit MAX_BYTES refuses the extremes)
    **{(eid, "sigma"): Kind("interval", low=0.0, closed=(False, True), cheap_low=0.2)
       for eid in ("loop_stationary_density", "loop_grid_size", "loop_mi_family",
                   "loop_mi_maximum", "loop_gradient_ascent", "loop_rule_endpoints",
                   "loop_ground_truth", "loop_gaussian_information")},
    # the exact loop routes broadcast over an array of sigma (issue 21 item 1)
    **{(eid, "sigma"): Kind("interval", low=0.0, closed=(False, True), cheap_low=0.2,
                            vector=True)
       for eid in ("loop_entropy", "loop_mutual_information", "loop_wheel_mutual_information",
                   "loop_mixing_time", "loop_transfer_entropy")},
    ("sweep", "fn"): Kind("object"),
    ("sweep", "grid"): Kind("object"),
    ("sweep", "executor"): Kind("object", optional=True, accept=(1, "serial", "local"),
                                extra=(0, -1, 1.5, True, "threads")),
    ("sweep", "store"): Kind("text", optional=True, extra=("a_file",)),
    ("Arena", "boxes"): Kind("array", optional=True, empty_ok=True),
    ("Arena", "discs"): Kind("array", optional=True, empty_ok=True),
    ("Arena.cell_index", "x"): Kind("real", vector=True),
    ("Arena.cell_index", "y"): Kind("real", vector=True),
    ("Arena.obstacle_distance", "x"): Kind("real", vector=True),
    ("Arena.obstacle_distance", "y"): Kind("real", vector=True),
    ("derive", "paper_id"): Kind("text"),
    ("derive", "printed"): Kind("object", optional=True),
    ("numeric", "name"): Kind("text"),
    **{(f"ArenaRun.{m}", "source"): Kind("choice", choices=("noisy", "clean"))
       for m in ("mutual_information", "entropy", "conditional_entropy")},
    ("Gaussian.entropy_from_covariance", "given"): Kind("object", optional=True),
    ("Gaussian.mi_from_covariance", "z"): Kind("object", optional=True),
    ("Gaussian.entropy_from_covariance", "x"): Kind("object", optional=True),
    ("Gaussian.mi_from_covariance", "x"): Kind("object"),
    ("Gaussian.mi_from_covariance", "y"): Kind("object"),
    ("KSG", "algorithm"): Kind("object", accept=(1, 2)),
    ("controller_distance", "C_star"): Kind("array"),
    **{(eid, p): Kind("array", labels=True)
       for eid in ("entropy", "conditional_entropy", "Entropy.estimate", "Entropy.local",
                   "ConditionalEntropy.estimate", "ConditionalEntropy.local",
                   "ConditionalEntropy.significance", "Discrete.entropy", "Discrete.estimate",
                   "Discrete.local", "Discrete.pair") for p in ("x", "y")},
    ("check_estimator", "estimator"): Kind("object"),
    ("check_estimator", "cases"): Kind("object", optional=True),
    ("check_estimator", "lengths"): Kind("object"),
    ("check_estimator", "kinds"): Kind("object"),
    ("nystrom_entropy", "drift"): Kind("object"),
    ("nystrom_entropy", "half_width"): Kind("positive", low=0.0, closed=(False, True)),
    ("is_stable", "x"): Kind("real", vector=True),
    ("gamma_mean", "v"): Kind("interval", low=0.0),
    ("StreamingBinnedMI.merge", "other"): Kind("object"),
    ("Binned.digits", "name"): Kind("text"),
    **{(f"{est}.prepare", "value"): Kind("array", labels=est == "Discrete")
       for est in ("Estimator", "Binned", "KSG", "Gaussian", "KozachenkoLeonenko", "Discrete")},
    ("SweepResult.params", "index"): Kind("int", low=0),
    ("SweepResult.to_array", "key"): Kind("object", optional=True),
    ("SweepResult.to_xarray", "key"): Kind("object", optional=True),
    ("SweepResult.to_dataframe", "key"): Kind("object", optional=True),
}


def _receivers():
    """Factories of the instance each method entry is called on (cheap, deterministic)."""
    import predinfo_theory as P
    from predinfo_theory import arena
    from predinfo_theory.derivations import derive

    return {
        "Binned": P.Binned, "KSG": P.KSG, "Gaussian": P.Gaussian,
        "MutualInformation": P.MutualInformation,
        "PredictiveInformation": P.PredictiveInformation,
        "StreamingBinnedMI": _streaming,
        "Arena": arena.Arena.paper, "RobotParams": arena.RobotParams,
        "World": lambda: arena.World(rng=1),
        "ArenaRun": lambda: arena.run(0.9, 0.06, 50, rng=1),
        "SweepResult": lambda: P.sweep(_demo(), SMALL_GRID, executor="serial",
                                       progress=False),
        "Derivation": lambda: derive("eq9"),
        "Estimator": P.Binned,
        "LoopDensity": _loop_density, "EstimatorReport": _report, "ExactCase": _exact_case,
        "TanhMap": _tanh_map, "LinearGaussian": _ar1,
    }


@dataclass
class Entry:
    """One public callable: ``id`` is ``name`` or ``Class.method``."""

    id: str
    obj: object
    owner: str | None  # class name for a method entry


def public_entries() -> dict[str, Entry]:
    """Every public callable of :data:`PUBLIC_MODULES` and the public methods of classes."""
    out: dict[str, Entry] = {}
    for modname in PUBLIC_MODULES:
        mod = importlib.import_module(modname)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if not callable(obj) or inspect.ismodule(obj):
                continue
            out.setdefault(name, Entry(name, obj, None))
            if inspect.isclass(obj):
                for mname, member in inspect.getmembers(obj):
                    if mname.startswith("_") or not callable(member):
                        continue
                    # inherited builtins (an ndarray subclass's methods have __module__
                    # None) are not the package's callables
                    if not (getattr(member, "__module__", None) or "").startswith(
                            "predinfo_theory"):
                        continue
                    mid = f"{name}.{mname}"
                    out.setdefault(mid, Entry(mid, member, name))
    return out


def _doc_params(obj) -> dict[str, tuple[str, str]]:
    from numpydoc.docscrape import ClassDoc, FunctionDoc

    try:
        doc = ClassDoc(obj) if inspect.isclass(obj) else FunctionDoc(obj)
    except Exception:  # a docstring numpydoc cannot parse: no hints
        return {}
    table = {}
    for p in doc["Parameters"]:
        for name in p.name.replace("*", "").split(","):
            table[name.strip()] = (p.type, " ".join(p.desc))
    return table


def parameters(entry: Entry) -> dict[str, Kind | None]:
    """Each parameter of ``entry`` with its kind (None: could not be classified)."""
    try:
        sig = inspect.signature(entry.obj)
    except (TypeError, ValueError):
        return {}
    docs = _doc_params(entry.obj)
    out = {}
    for name, p in sig.parameters.items():
        if name in ("self", "cls") or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        if name.startswith("_"):
            continue
        override = KIND_OVERRIDES.get((entry.id, name))
        if override is not None:
            out[name] = override
            continue
        doc_type, doc_desc = docs.get(name, ("", ""))
        ann = p.annotation if p.annotation is not p.empty else ""
        ann = ann if isinstance(ann, str) else getattr(ann, "__name__", str(ann))
        has_default = p.default is not p.empty
        out[name] = classify(name, doc_type, doc_desc, ann,
                             p.default if has_default else None, has_default)
    return out


def resolve(entry_id: str, entries: dict[str, Entry], receivers: dict):
    """The bound callable of ``entry_id`` (instances built fresh by the receiver factory)."""
    entry = entries[entry_id]
    if entry.owner is None:
        return entry.obj
    method = entry_id.split(".", 1)[1]
    attr = inspect.getattr_static(entries[entry.owner].obj, method)
    if isinstance(attr, (classmethod, staticmethod)):
        return getattr(entries[entry.owner].obj, method)
    # default receiver: the class built with its defaults (every definition has them)
    factory = receivers.get(entry.owner, entries[entry.owner].obj)
    return getattr(factory(), method)
