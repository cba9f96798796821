"""Registry of exact cases: a process, a measure, its exact value and a sampler.

An :class:`ExactCase` pairs a process (anything with ``simulate(n_steps, *, rng)`` returning
``{variable: series}`` and ``exact(definition, base=...)``) with a definition of
:mod:`predinfo_theory.information` (its ``embedding_spec`` says which blocks of which
variables are compared).  :func:`register_exact_case` adds a case (other packages add
theirs, e.g. exact two-channel transfer entropy of the coupled loop); :func:`exact_cases`
lists them, filtered by query kind, measure or tag.  The built-in cases (registered on
first use) are the paper's map in three regimes and linear Gaussian processes with
closed forms.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .._rng import as_rng
from .._units import from_bits
from .._validation import check_flag, check_int, check_memory
from ..information.embedding import embed_trials
from .processes import LinearGaussian, TanhMap, ar_process, embedding_of

__all__ = ["ExactCase", "register_exact_case", "exact_cases", "get_exact_case"]


@dataclass(frozen=True, eq=False)
class ExactCase:
    """A process, a definition and the exact value of the definition on the process.

    Attributes
    ----------
    name : str
        Unique name, e.g. ``"tanh-map/bimodal/pi(2,2)"``.
    process : object
        ``simulate(n_steps, *, rng) -> {variable: (n_steps[, d])}``, ``exact(definition, *,
        base)``.
    definition : object
        A definition with ``embedding_spec()`` (PredictiveInformation,
        ActiveInformationStorage, EntropyRate, TransferEntropy) or Entropy.
    tags : tuple of str
        Free labels for filtering ("map", "gaussian", "unimodal", "bimodal", ...).

    Examples
    --------
    A new exact case (here: transfer entropy of a coupled linear Gaussian pair; an
    extension registers its own with :func:`register_exact_case`), used directly:

    >>> from predinfo_theory.information import Gaussian, TransferEntropy
    >>> from predinfo_theory.testing import LinearGaussian, check_estimator
    >>> proc = LinearGaussian([[0.5, 0.0], [0.4, 0.3]], np.eye(2),
    ...                       {"source": [0], "target": [1]})
    >>> case = ExactCase("my/te", proc, TransferEntropy(1, 1))
    >>> round(case.exact_bits, 4)
    0.1328
    >>> check_estimator(Gaussian(), case, lengths=(500, 2000), n_repeats=2).passed
    True
    """

    name: str
    process: object
    definition: object
    tags: tuple[str, ...] = field(default=())

    def __post_init__(self):
        """Validate at construction: a non-empty name, a process with ``simulate`` and
        ``exact``, a definition with an embedding, string tags (ValueError naming each)."""
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"name must be a non-empty string, got {self.name!r}")
        for method in ("simulate", "exact"):
            if not callable(getattr(self.process, method, None)):
                raise ValueError(f"process must have a {method}() method, got "
                                 f"{self.process!r}")
        embedding_of(self.definition)   # ValueError naming definition
        tags = self.tags
        if not isinstance(tags, (tuple, list)) or not all(isinstance(t, str) for t in tags):
            raise ValueError(f"tags must be a tuple of strings, got {self.tags!r}")
        object.__setattr__(self, "tags", tuple(tags))

    @property
    def kind(self) -> str:
        """The query ("entropy", "cond_entropy", "mi", "cmi")."""
        return embedding_of(self.definition)[0]

    @property
    def measure(self) -> str:
        return type(self.definition).__name__

    @cached_property
    def exact_bits(self) -> float:
        """The exact value in bits (computed once)."""
        return float(self.process.exact(self.definition, base=2))

    @cached_property
    def dims(self) -> tuple[int, ...]:
        """Width of each block of the query (from a tiny sample)."""
        return tuple(b.shape[1] for b in self.sample(2, rng=0))

    def exact(self, base=2) -> float:
        """The exact value in units of ``base``."""
        return float(from_bits(self.exact_bits, base))

    def sample(self, n: int, *, rng=None) -> list[np.ndarray]:
        """Exactly ``n`` embedded samples: the blocks of the query (float arrays (n, d))."""
        n = check_int("n", n, minimum=2)
        _, spec = embedding_of(self.definition)
        lo = min(min(o) for _, o in spec)
        hi = max(max(o) for _, o in spec)
        width = sum(len(o) for _, o in spec)
        check_memory(f"n={n} samples", 16.0 * (n + hi - lo) * (width + 1),
                     alternative="a smaller n")
        series = self.process.simulate(n + hi - lo, rng=as_rng(rng))
        parts = {k: [np.asarray(v, dtype=float).reshape(len(v), -1)] for k, v in series.items()}
        return embed_trials(parts, spec)


_REGISTRY: dict[str, ExactCase] = {}
_BUILTINS_DONE = False


def register_exact_case(case: ExactCase, *, replace: bool = False) -> ExactCase:
    """Add a case to the registry (ValueError on a duplicate name unless ``replace``)."""
    if not isinstance(case, ExactCase):
        raise ValueError(f"case must be an ExactCase, got {type(case).__name__}")
    replace = check_flag("replace", replace)
    _builtins()
    if case.name in _REGISTRY and not replace:
        raise ValueError(f"case name must be new, got {case.name!r} (already registered)")
    _REGISTRY[case.name] = case
    return case


def get_exact_case(name: str) -> ExactCase:
    """The registered case of that name (ValueError naming ``name`` otherwise)."""
    _builtins()
    if not isinstance(name, str) or name not in _REGISTRY:
        raise ValueError(f"name must be a registered case, got {name!r}; known: "
                         f"{sorted(_REGISTRY)}")
    return _REGISTRY[name]


def exact_cases(*, kind=None, measure=None, tags=(), max_dim=None) -> tuple[ExactCase, ...]:
    """Registered cases, optionally only those of a query kind / measure (class name) /
    with all the tags / whose blocks are at most ``max_dim`` wide."""
    _builtins()
    kinds = ("entropy", "cond_entropy", "mi", "cmi")
    if kind is not None and (not isinstance(kind, str) or kind not in kinds):
        raise ValueError(f"kind must be None or one of {kinds}, got {kind!r}")
    if measure is not None and (not isinstance(measure, str) or not measure):
        raise ValueError(f"measure must be None or a definition's class name, got {measure!r}")
    if isinstance(tags, str):
        tags = (tags,)
    elif not isinstance(tags, (tuple, list)) or not all(isinstance(t, str) for t in tags):
        raise ValueError(f"tags must be a string or a tuple of strings, got {tags!r}")
    tags = tuple(tags)
    if max_dim is not None:
        max_dim = check_int("max_dim", max_dim, minimum=1)
    out = []
    for case in _REGISTRY.values():
        if kind is not None and case.kind != kind:
            continue
        if measure is not None and case.measure != measure:
            continue
        if not set(tags) <= set(case.tags):
            continue
        if max_dim is not None and max(case.dims) > max_dim:
            continue
        out.append(case)
    return tuple(out)


#: the map's regimes with short mixing times (so finite samples see the stationary law)
MAP_REGIMES = {"unimodal": (0.5, 0.3), "near-bifurcation": (1.05, 0.25), "bimodal": (1.5, 0.3)}


def _builtins() -> None:
    global _BUILTINS_DONE
    if _BUILTINS_DONE:
        return
    _BUILTINS_DONE = True
    from ..information import (
        ActiveInformationStorage,
        Entropy,
        EntropyRate,
        PredictiveInformation,
        TransferEntropy,
    )

    for regime, (c, s) in MAP_REGIMES.items():
        proc = TanhMap(c, s)
        base = f"tanh-map/{regime}"
        for tag, d in [("mi", PredictiveInformation(1, 1)),
                       ("pi(2,2)", PredictiveInformation(2, 2)),
                       ("ais(3)", ActiveInformationStorage(3)),
                       ("entropy-rate(2)", EntropyRate(2)), ("entropy", Entropy())]:
            _REGISTRY[f"{base}/{tag}"] = ExactCase(f"{base}/{tag}", proc, d,
                                                   ("map", regime, tag.split("(")[0]))
    ar1 = ar_process([0.8])
    ar2 = ar_process([0.5, 0.3])
    gauss = [("ar1(0.8)/mi", ar1, PredictiveInformation(1, 1)),
             ("ar2(0.5,0.3)/pi(1,1)", ar2, PredictiveInformation(1, 1)),
             ("ar2(0.5,0.3)/pi(2,2)", ar2, PredictiveInformation(2, 2)),
             ("ar2(0.5,0.3)/ais(2)", ar2, ActiveInformationStorage(2)),
             ("ar2(0.5,0.3)/entropy-rate(2)", ar2, EntropyRate(2))]
    # x drives y: x' = 0.6 x + ξ, y' = 0.5 y + 0.6 x + η: transfer entropy x -> y and y -> x
    var1 = LinearGaussian([[0.6, 0.0], [0.6, 0.5]], np.eye(2),
                          {"source": [0], "target": [1]})
    var1_rev = LinearGaussian([[0.6, 0.0], [0.6, 0.5]], np.eye(2),
                              {"source": [1], "target": [0]})
    gauss += [("var1/te(1,1)", var1, TransferEntropy(1, 1)),
              ("var1/te(2,2)", var1, TransferEntropy(2, 2)),
              ("var1/te(1,1)-reverse", var1_rev, TransferEntropy(1, 1))]
    for name, proc, d in gauss:
        kind = embedding_of(d)[0]
        _REGISTRY[f"gaussian/{name}"] = ExactCase(f"gaussian/{name}", proc, d,
                                                  ("gaussian", kind))
    # the coupled loop's exact transfer entropies (nonlinear, non-Gaussian; values computed
    # on first use by the 2-D transfer operator of predinfo_theory.coupled_loop)
    from ..coupled_loop.cases import builtin_cases

    for name, proc, d, tags in builtin_cases():
        _REGISTRY[name] = ExactCase(name, proc, d, tags)
