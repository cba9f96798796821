"""Numpy twins of the sympy derivations: the package's only ``lambdify`` site.

Each entry of :data:`SOURCES` names a derivation-module function that returns a sympy
expression, and the symbols that become the numeric function's positional arguments, in
that documented order.  :func:`numeric` lambdifies an entry once (``modules="numpy"``,
``cse=True``) and caches it; the public functions below validate their inputs and call it.
The tests evaluate every entry against an independent numpy route on drawn inputs.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from functools import cache

import numpy as np
from numpy.typing import ArrayLike

from ._units import from_bits
from ._validation import as_finite_array

__all__ = ["SOURCES", "numeric", "mi_gaussian", "mi_unimodal", "mi_bimodal"]

#: name -> (derivation module, function returning the expression, argument symbol names)
#: All information-valued expressions are in bits.
SOURCES: dict[str, tuple[str, str, tuple[str, ...]]] = {
    # eq. 17 (from the double integral of eq. 16): I(c) of the Gaussian channel, bits
    "eq17": ("gaussian", "mi_expr", ("c",)),
    # eq. 25: unimodal MI as a function of the linear gain L, bits
    "eq25": ("bimodal", "mi_unimodal_expr", ("L",)),
    # eq. 26: bimodal MI as a function of L, bits
    "eq26": ("bimodal", "mi_bimodal_expr", ("L",)),
    # -- further entries are added below this line, one per derived expression --
    # eq. 30: online rule Delta c = eps - 2 eps c x_t y_t (args eps, c, x_t, y_t)
    "eq30": ("learning_rule", "online_rule_expr", ("eps", "c", "x", "y")),
    # eq. 35: Delta c = eps - 2 eps c x g(cx) (x the fixed point, held fixed)
    "eq35": ("learning_rule", "rule_expr", ("eps", "c", "x")),
    # eq. 34: effective rate eps = eps0 e^{2 ln2 I~} (1 - g^2(cx))^2 c (printed form)
    "eq34": ("learning_rule", "eps_expr", ("eps0", "c", "x")),
    # App. A.4: dI/dc at fixed x, bits per unit c
    "A.4.dI_dc": ("learning_rule", "dI_dc_expr", ("c", "x")),
    # App. A.4: total dL/dc (including dx*/dc) on the stable branch, as a function of z = c x*
    "A.4.total_dL_dc": ("learning_rule", "total_dL_dc_expr", ("z",)),
    # eq. 25 written with log1p(-L^2): full precision for tiny L (excess I - 1 of eq. 26), bits
    "eq25_log1p": ("bimodal", "mi_unimodal_log1p_expr", ("L",)),
    # eq. 33 (series of eq. 26 near the BP, c = 1 + delta): I ~ -ln(delta)/(2 ln 2), bits
    "eq33": ("asymptotics", "near_bp_mi_expr", ("delta",)),
    # App. A.3 near the BP: L ~ 1 - 2 delta (fixed-point series)
    "eq33_gain": ("asymptotics", "near_bp_gain_expr", ("delta",)),
    # App. A.3 large c: L ~ 4 c e^{-2c} and I ~ 1 + 8 c^2 e^{-4c} / ln 2 (bits)
    "large_c_gain": ("asymptotics", "large_c_gain_expr", ("c",)),
    "large_c_mi": ("asymptotics", "large_c_mi_expr", ("c",)),
    "large_c_mi_excess": ("asymptotics", "large_c_excess_expr", ("c",)),  # I - 1 of the above
    # eq. 10 (series of eq. 9 to third order): small-u fixed point sqrt(3(c-1)/c^3)
    "eq10": ("loop", "eq10_expr", ("c",)),
}


@cache
def numeric(name: str) -> Callable[..., np.ndarray]:
    """The lambdified numpy function of ``SOURCES[name]`` (positional args in order)."""
    import sympy as sp

    from . import symbols

    if name not in SOURCES:
        raise ValueError(f"name must be one of {sorted(SOURCES)}, got {name!r}")
    module, func, argnames = SOURCES[name]
    mod = importlib.import_module(f".derivations.{module}", __package__)
    expr = getattr(mod, func)()
    args = [getattr(symbols, a) for a in argnames]
    extra = expr.free_symbols - set(args)
    if extra:
        raise ValueError(f"{name}: expression has free symbols {sorted(map(str, extra))}")
    return sp.lambdify(args, expr, modules="numpy", cse=True)


def _gain(name: str, value) -> np.ndarray:
    arr = as_finite_array(name, value)
    if np.any(np.abs(arr) >= 1):
        bad = arr[np.abs(arr) >= 1].ravel()[0]
        raise ValueError(f"{name} must satisfy |{name}| < 1, got {float(bad)!r}")
    return arr


def _mi(entry: str, name: str, gain, base: float):
    """``SOURCES[entry]`` (in bits) at the validated ``gain`` (|gain| < 1), in ``base``:
    a float for a scalar gain, else an array of the gain's shape."""
    arr = from_bits(np.asarray(numeric(entry)(_gain(name, gain)), dtype=float), base)
    return arr.item() if arr.ndim == 0 else arr


#: The docstring sections of the contract :func:`_mi` implements, shared by the functions
#: below (``{gain}``: the name of their argument); :func:`_contract` fills them in.
_CONTRACT = """\
base : float, default 2
        Logarithm base of the result (2: bits, e: nats).

    Returns
    -------
    float or ndarray
        The MI in units of ``base``: a float for a scalar ``{gain}``, else an array of
        its shape.

    Raises
    ------
    ValueError
        If ``{gain}`` is not finite or ``|{gain}| >= 1``."""


def _contract(gain: str):
    """Decorator: the docstring's line ``{contract}`` becomes :data:`_CONTRACT` for the
    argument ``gain`` (so ``help()`` shows the whole numpydoc text)."""

    def fill(fn):
        if fn.__doc__:  # None under python -OO
            fn.__doc__ = fn.__doc__.replace("{contract}", _CONTRACT.format(gain=gain))
        return fn

    return fill


@_contract("c")
def mi_gaussian(c: ArrayLike, *, base: float = 2) -> float | np.ndarray:
    """One-step MI of the linear Gaussian channel x' = c x + N(0, sigma^2), eq. (17).

    ``I(X_{t+1}; X_t) = -1/2 log(1 - c^2)``, independent of sigma.

    Parameters
    ----------
    c : float or array_like
        Gain, ``|c| < 1`` (the channel has no stationary state otherwise).
    {contract}

    References
    ----------
    Ay et al. (2008), eqs. (16)-(17) and App. A.2.

    Examples
    --------
    >>> bool(abs(mi_gaussian(0.5) - (-0.5 * np.log2(0.75))) < 1e-12)
    True
    """
    return _mi("eq17", "c", c, base)


@_contract("L")
def mi_unimodal(L: ArrayLike, *, base: float = 2) -> float | np.ndarray:
    """Unimodal MI ``-1/2 log(1 - L^2)`` of the linearised channel, eq. (25).

    Parameters
    ----------
    L : float or array_like
        Linear gain ``L = c g'(c x*)`` at the stable fixed point, ``|L| < 1``.
    {contract}

    References
    ----------
    Ay et al. (2008), eq. (25).

    Examples
    --------
    >>> bool(abs(mi_unimodal(0.5) - (-0.5 * np.log2(1 - 0.25))) < 1e-12)
    True
    """
    return _mi("eq25", "L", L, base)


@_contract("L")
def mi_bimodal(L: ArrayLike, *, base: float = 2) -> float | np.ndarray:
    """Bimodal MI ``1 - 1/2 log2(1 - L^2)`` (two equal, well-separated modes), eq. (26).

    The leading 1 is one bit (which of the two modes the state is in); in units of
    ``base`` it is ``log(2) / log(base)``.

    Parameters
    ----------
    L : float or array_like
        Linear gain at either of the two stable fixed points, ``|L| < 1``.
    {contract}

    References
    ----------
    Ay et al. (2008), eq. (26) and App. A.3.

    Examples
    --------
    >>> bool(abs(mi_bimodal(0.0) - 1.0) < 1e-12)
    True
    """
    return _mi("eq26", "L", L, base)
