"""Shared machinery of the estimators: input validation, the estimator protocol, units.

Every estimator (:class:`~predinfo_theory.information.Discrete`,
:class:`~predinfo_theory.information.Binned`, :class:`~predinfo_theory.information.Gaussian`,
:class:`~predinfo_theory.information.KSG`,
:class:`~predinfo_theory.information.KozachenkoLeonenko`) subclasses :class:`Estimator`.
Every measure of the package reduces to one of four *queries* on blocks of samples (each
block a validated (n, d) array, row t of every block belonging to the same sample):

=================  ==========  =================================================
kind               blocks      value as a signed sum of joint entropies
=================  ==========  =================================================
``entropy``        (a,)        H(a)
``cond_entropy``   (a, b)      H(a | b) = H(a, b) − H(b)
``mi``             (a, b)      I(a; b) = H(a) + H(b) − H(a, b)
``cmi``            (a, b, c)   I(a; b | c) = H(a, c) + H(b, c) − H(a, b, c) − H(c)
=================  ==========  =================================================

An estimator implements ``_local_query(kind, blocks)`` (local values in nats, shape (n,))
and lists the kinds it supports in ``kinds``; ``_prepare(name, value)`` turns raw data of
one variable into the arrays its kernels work on (floats by default, bin numbers for
Binned, labels for Discrete) and is applied to a whole series before delay embedding.
The public protocol a definition (or a user's own measure) uses is small: :meth:`~Estimator.prepare`
(or :meth:`~Estimator.pair`), :meth:`~Estimator.require` / :meth:`~Estimator.supports`, then
:meth:`~Estimator.query` / :meth:`~Estimator.local_query`, which convert to the requested
base and warn with :class:`ShortSeriesWarning` when there are too few samples to trust.
"""

from __future__ import annotations

import functools
import math
import os
import sys
import warnings

import numpy as np

from .._units import check_base, from_nats, unit_name
from .._validation import as_finite_array, check_int
from ..exceptions import ShortSeriesWarning

__all__ = ["Estimator", "ShortSeriesWarning", "as_samples", "as_pair", "unit_name",
           "delay_embed", "TERMS", "KINDS"]

LN2 = math.log(2)

#: kind -> [(sign, subset of block indices)]: the value is sum sign * H(joint of the subset)
TERMS: dict[str, list[tuple[int, tuple[int, ...]]]] = {
    "entropy": [(1, (0,))],
    "cond_entropy": [(1, (0, 1)), (-1, (1,))],
    "mi": [(1, (0,)), (1, (1,)), (-1, (0, 1))],
    "cmi": [(1, (0, 2)), (1, (1, 2)), (-1, (0, 1, 2)), (-1, (2,))],
}
KINDS = tuple(TERMS)
_N_BLOCKS = {"entropy": 1, "cond_entropy": 2, "mi": 2, "cmi": 3}


def _finite_check(name: str, arr: np.ndarray) -> None:
    # min/max propagate NaN and +-inf, so one reduction pair checks finiteness cheaply
    if arr.size and not (math.isfinite(arr.min()) and math.isfinite(arr.max())):
        bad = arr[~np.isfinite(arr)].ravel()[0]
        raise ValueError(f"{name} must be finite, got an array containing {bad}")


def _as_columns(name: str, arr: np.ndarray) -> np.ndarray:
    """``arr`` of shape (n,) or (n, d), d >= 1, as (n, d) (a view); other shapes raise."""
    if arr.ndim == 1:
        arr = arr[:, None]
    elif arr.ndim != 2:
        raise ValueError(f"{name} must have shape (n,) or (n, d), got shape {arr.shape}")
    if arr.shape[1] == 0:
        raise ValueError(f"{name} must have at least one dimension, got shape {arr.shape}")
    return arr


def _as_bool(name: str, value) -> bool:
    """A real bool (numpy.bool_ too) -> bool; anything else raises."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a bool, got {value!r}")
    return bool(value)


def as_samples(name: str, value) -> np.ndarray:
    """Validate samples: shape (n,) or (n, d) of finite numbers -> float array (n, d)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise ValueError(f"{name} must be a numeric array of shape (n,) or (n, d), got {value!r}")
    raw = np.asarray(value) if not isinstance(value, np.ndarray) else value
    if raw.dtype.kind == "c":  # never truncate to the real part
        raise ValueError(f"{name} must be real, got complex values (dtype {raw.dtype})")
    try:
        arr = np.asarray(raw, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {type(value).__name__}") from None
    arr = _as_columns(name, arr)
    _finite_check(name, arr)
    if arr.shape[0] < 2:
        raise ValueError(f"{name} must have at least 2 samples, got n = {arr.shape[0]}")
    return arr


def as_pair(x, y) -> tuple[np.ndarray, np.ndarray]:
    """Validate a pair of sample arrays with the same number of samples."""
    xa = as_samples("x", x)
    ya = as_samples("y", y)
    if xa.shape[0] != ya.shape[0]:
        raise ValueError("x and y must have the same number of samples, got "
                         f"{xa.shape[0]} and {ya.shape[0]}")
    return xa, ya


def delay_embed(series: np.ndarray, past: int, future: int) -> tuple[np.ndarray, np.ndarray]:
    """Past and future blocks of a (n, d) series.

    Row t (t = 0..n-past-future) of ``past_block`` is (x_t, ..., x_{t+past-1}) and of
    ``future_block`` is (x_{t+past}, ..., x_{t+past+future-1}), each flattened to
    (past*d,) and (future*d,): the pair (X_{s-k+1..s}, X_{s+1..s+l}) with s = t+past-1.

    Parameters
    ----------
    series : array_like of shape (n,) or (n, d)
        Finite real samples, time first (a 1-D series is one channel).
    past, future : int
        Block lengths k >= 1 and l >= 1, with k + l <= n.

    Raises
    ------
    ValueError
        Non-finite, complex or empty ``series``; ``past`` or ``future`` not an int >= 1;
        ``past + future > n``.
    """
    past = check_int("past", past, minimum=1)
    future = check_int("future", future, minimum=1)
    if not (isinstance(series, np.ndarray) and series.ndim == 2
            and series.dtype.kind in "iu"):  # integer (n, d) arrays: bin digits, kept as is
        series = as_samples("series", series)
    n, d = series.shape
    if past + future > n:
        raise ValueError(f"past + future must be <= the series length n = {n}, got "
                         f"past = {past}, future = {future}")
    m = n - past - future + 1
    pb = np.empty((m, past * d), dtype=series.dtype)
    fb = np.empty((m, future * d), dtype=series.dtype)
    for j in range(past):
        pb[:, j * d:(j + 1) * d] = series[j:j + m]
    for j in range(future):
        fb[:, j * d:(j + 1) * d] = series[past + j:past + j + m]
    return pb, fb


_HERE = os.path.dirname(os.path.abspath(__file__))


def _user_stacklevel() -> int:
    """stacklevel pointing at the first frame outside this package (for warnings.warn)."""
    level, frame = 1, sys._getframe(1)
    while frame is not None and os.path.dirname(os.path.abspath(frame.f_code.co_filename)) \
            == _HERE:
        level += 1
        frame = frame.f_back
    return level


class Estimator:
    """Base class of the estimators (how information is estimated).

    Subclasses set ``kinds`` (the queries they support, see the module docstring) and
    implement ``_local_query(kind, blocks)`` (nats, shape (n,)) and
    ``_min_samples_blocks(kind, blocks)``; they may override ``_value_query`` (default:
    the mean of the local values), ``_prepare`` (default: finite floats (n, d)) and
    ``_check_n`` (raise ValueError when n samples cannot work at all).

    An estimator holds its definition: its parameters (:meth:`params`, as its constructor
    takes them) are fixed once it is made (setting one raises AttributeError; a variant is
    :meth:`replace`), and two estimators are equal, and hash alike, when their types and
    parameters are.
    """

    name = "estimator"
    kinds: tuple[str, ...] = ("mi",)
    #: entropies are differential (continuous estimators) or of discrete states (plug-in)
    differential = True

    # -- an estimator holds its definition: its parameters are fixed once made -----------
    def __init_subclass__(cls, **kwargs):
        """Wrap a subclass's ``__init__`` so that the instance is frozen when it returns
        (an estimator's parameters are its definition: a changed ``k`` is another
        estimator, made by :meth:`replace`)."""
        super().__init_subclass__(**kwargs)
        init = cls.__dict__.get("__init__")
        if init is None:
            return

        @functools.wraps(init)
        def __init__(self, *args, **kw):
            depth = self.__dict__.get("_init_depth", 0)
            self.__dict__["_init_depth"] = depth + 1
            try:
                init(self, *args, **kw)
            finally:
                self.__dict__["_init_depth"] = depth
            if depth == 0:
                self.__dict__.pop("_init_depth", None)
                self.__dict__["_frozen"] = True

        cls.__init__ = __init__

    def __setattr__(self, name: str, value) -> None:
        if self.__dict__.get("_frozen") and not name.startswith("_"):
            raise AttributeError(
                f"{type(self).__name__}'s parameters are fixed once it is made (cannot set "
                f"{name!r}); make another estimator: est.replace({name}=...)")
        object.__setattr__(self, name, value)

    def __delattr__(self, name: str) -> None:
        if self.__dict__.get("_frozen") and not name.startswith("_"):
            raise AttributeError(f"{type(self).__name__}'s parameters are fixed once it is "
                                 f"made (cannot delete {name!r})")
        object.__delattr__(self, name)

    def params(self) -> dict:
        """The estimator's parameters (its definition), as its constructor takes them."""
        return {k: v for k, v in vars(self).items() if not k.startswith("_")}

    def replace(self, **changes):
        """A new estimator of this type with ``changes`` to :meth:`params` (validated by
        the constructor, like any other)."""
        unknown = sorted(set(changes) - set(self.params()))
        if unknown:
            raise ValueError(f"{type(self).__name__} has no parameter(s) {unknown}; its "
                             f"parameters are {sorted(self.params())}")
        return type(self)(**{**self.params(), **changes})

    # -- to implement ---------------------------------------------------------------
    def _local_query(self, kind: str, blocks) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def _min_samples_blocks(self, kind: str, blocks) -> int:  # pragma: no cover
        raise NotImplementedError

    def _check_n(self, n: int) -> None:
        """Raise ValueError if the estimator cannot work with n samples at all."""

    def _prepare(self, name: str, value) -> np.ndarray:
        """Raw samples of one variable -> the (n, d) array the kernels work on."""
        return as_samples(name, value)

    def _value_query(self, kind: str, blocks) -> float:
        return float(np.mean(self._local_query(kind, blocks)))

    # -- shared -----------------------------------------------------------------------
    def _check_blocks(self, kind, blocks) -> tuple[np.ndarray, ...]:
        """Validate a query's ``kind`` and its prepared ``blocks``: the right number of
        2-D real, finite arrays (n, d) of one length n (ValueError naming the argument)."""
        self._check_kind(kind)
        want = _N_BLOCKS[kind]
        if isinstance(blocks, (str, bytes, np.ndarray)) or not isinstance(blocks, (list, tuple)) \
                or len(blocks) != want:
            raise ValueError(f"blocks must be a list of {want} prepared arrays (n, d) for a "
                             f"{kind!r} query, got {type(blocks).__name__}")
        out = []
        for i, b in enumerate(blocks):
            raw = b if isinstance(b, np.ndarray) else None
            if raw is None or raw.dtype.kind not in "iuf":
                raw = as_finite_array(f"blocks[{i}]", b)  # refuses strings, complex, bool
            a = as_finite_array(f"blocks[{i}]", raw, dtype=raw.dtype, ndim=2, min_size=1)
            if a.shape[0] != out[0].shape[0] if out else False:
                raise ValueError(f"blocks must have equal lengths, got {a.shape[0]} rows in "
                                 f"blocks[{i}] and {out[0].shape[0]} in blocks[0]")
            out.append(a)
        return tuple(out)

    def _check_kind(self, kind: str) -> None:
        if not isinstance(kind, str) or kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        if kind not in self.kinds:
            what = {"entropy": "entropies", "cond_entropy": "conditional entropies",
                    "mi": "mutual information", "cmi": "conditional mutual information"}[kind]
            raise ValueError(f"estimator {self!r} does not estimate {what} (it supports "
                             f"{', '.join(self.kinds)}); see the estimator table in "
                             "predinfo_theory.information")

    def _convert(self, nats, base):
        return from_nats(nats, base)

    def _warn_if_short(self, value: float, n: int, need: int, what: str) -> None:
        if n < need:
            warnings.warn(ShortSeriesWarning(
                f"{what}: {n} samples are too few for {self!r} (wants >= {need}); "
                f"the estimate {value:.4g} is not to be trusted", value, n, need),
                stacklevel=_user_stacklevel())

    def _pair(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        xa = self._prepare("x", x)
        ya = self._prepare("y", y)
        if xa.shape[0] != ya.shape[0]:
            raise ValueError("x and y must have the same number of samples, got "
                             f"{xa.shape[0]} and {ya.shape[0]}")
        return xa, ya

    def query(self, kind: str, blocks, *, base=2, what: str | None = None) -> float:
        """Value of a query (see the module docstring) on prepared blocks, in ``base``.

        ``blocks`` must already be prepared (``_prepare``) and have equal lengths; the
        definitions (:class:`TransferEntropy`, ...) build them.  Warns with
        ShortSeriesWarning when the blocks are too short to trust.
        """
        check_base(base)
        if what is not None and (not isinstance(what, str) or not what):
            raise ValueError(f"what must be a string (the measure's name) or None, got "
                             f"{what!r}")
        blocks = self._check_blocks(kind, blocks)
        n = blocks[0].shape[0]
        self._check_n(n)
        value = float(self._convert(self._value_query(kind, blocks), base))
        self._warn_if_short(value, n, self._min_samples_blocks(kind, blocks), what or kind)
        return value

    def local_query(self, kind: str, blocks, *, base=2) -> np.ndarray:
        """Local values of a query on prepared blocks, shape (n,), in ``base``."""
        check_base(base)
        blocks = self._check_blocks(kind, blocks)
        self._check_n(blocks[0].shape[0])
        return np.asarray(self._convert(self._local_query(kind, blocks), base))

    # -- public -----------------------------------------------------------------------
    def prepare(self, name: str, value) -> np.ndarray:
        """One variable's raw samples as the (n, d) block this estimator's queries take
        (finite floats; bin numbers for Binned, labels for Discrete), errors naming
        ``name``.  The first verb of the protocol a definition uses: prepare the blocks,
        check the kind, then :meth:`query`."""
        if not isinstance(name, str) or not name:
            raise ValueError(f"name must be a non-empty string (the variable's name in "
                             f"errors), got {name!r}")
        return self._prepare(name, value)

    def pair(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """``(prepare("x", x), prepare("y", y))``, refused unless they have one length."""
        return self._pair(x, y)

    def supports(self, kind: str) -> bool:
        """Whether this estimator answers queries of ``kind``; ValueError unless ``kind`` is
        one of ``KINDS``."""
        if not isinstance(kind, str) or kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        return kind in self.kinds

    def require(self, kind: str) -> None:
        """Raise ValueError, naming what this estimator does estimate, unless it answers
        queries of ``kind``."""
        self._check_kind(kind)

    def estimate(self, x, y, *, base=2) -> float:
        """Estimate I(X; Y) from paired samples x (n,) or (n, dx) and y (n,) or (n, dy).

        Returns a float in units of ``base`` (bits by default); warns with
        ShortSeriesWarning (carrying the estimate) when n is too small to trust.
        """
        check_base(base)
        self._check_kind("mi")
        xa, ya = self._pair(x, y)
        return self.query("mi", (xa, ya), base=base, what="mutual information")

    def local(self, x, y, *, base=2) -> np.ndarray:
        """Local (pointwise) MI i(x_t; y_t), shape (n,), in units of base; mean = estimate."""
        check_base(base)
        self._check_kind("mi")
        xa, ya = self._pair(x, y)
        return self.local_query("mi", (xa, ya), base=base)

    def __repr__(self) -> str:
        params = ", ".join(f"{k}={v!r}" for k, v in self.params().items())
        return f"{type(self).__name__}({params})"

    def __eq__(self, other) -> bool:
        return type(self) is type(other) and self.params() == other.params()

    def __hash__(self) -> int:
        return hash((type(self).__name__, tuple(sorted(map(repr, self.params().items())))))
