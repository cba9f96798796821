"""Exact entropies and MI of the stationary noisy tanh map, over scalars or arrays of (c, sigma).

On the Nystrom solver of :mod:`.operator`: the differential entropy ``H(X)`` of the
stationary density (eq. 18), the conditional entropy ``H(X_{t+1} | X_t) = 1/2 log2(2 pi e
sigma^2)`` (eq. 19) and ``I(X_{t+1}; X_t) = H(X) - H(X_{t+1} | X_t)`` (eqs. 16, 21).  Each
takes c and sigma as scalars or arrays (broadcast like numpy) and returns an
:class:`~.result.ExactValue` (scalar in) or :class:`~.result.ExactArray` (array in) with the
grid-refinement error ``|H_n - H_{2n-1}|`` per value (computed when first read) and the
unit.  Public names are re-exported by :mod:`predinfo_theory.transfer`.

May import: numpy (typing), :mod:`predinfo_theory._units`, :mod:`predinfo_theory._validation`,
:mod:`.operator`, :mod:`.result`.
"""

from __future__ import annotations

import math

from numpy.typing import ArrayLike

from .._units import from_bits, unit_name
from .._validation import check_finite, warn_sigma_swapped
from .operator import MAX_NODES, _check_n, _check_sigma, _solve_tanh
from .result import ExactResult, ExactValue, broadcast

__all__ = ["exact_entropy", "exact_conditional_entropy", "exact_mutual_information"]

_LN2 = math.log(2)


def _noise_bits(sigma: float) -> float:
    # log2(sigma) + 1/2 log2(2 pi e): finite for every sigma > 0 (sigma^2 over- or
    # underflows near 1e308 and 5e-324)
    return math.log2(sigma) + 0.5 * math.log2(2 * math.pi * math.e)


def _entropy_nats(c: float, sigma: float, nodes):
    """(H in nats on the grid, a callable giving its refinement error in bits, nodes)."""
    c = abs(check_finite("c", c))
    sigma = _check_sigma(sigma)
    n = _check_n(nodes, c, sigma)
    h = _solve_tanh(c, sigma, n)[3]

    def error():
        if 2 * n - 1 > MAX_NODES:
            return math.nan
        return abs(_solve_tanh(c, sigma, 2 * n - 1)[3] - h) / _LN2

    return h, error, n


def _value(bits: float, error, n: int, base) -> ExactValue:
    return ExactValue(float(from_bits(bits, base)), lambda: float(from_bits(error(), base)), n,
                      unit_name(base))


def _entropy(c, sigma, *, base, nodes) -> ExactValue:
    h, error, n = _entropy_nats(c, sigma, nodes)
    return _value(h / _LN2, error, n, base)


def _mutual_information(c, sigma, *, base, nodes) -> ExactValue:
    h, error, n = _entropy_nats(c, sigma, nodes)
    sigma = float(sigma)
    # I = H(X) - 1/2 ln(2 pi e sigma^2), in nats first: the 0.3 arithmetic, bit for bit
    # (the grid has already refused a sigma whose square would underflow); the noise
    # term is exact, so the error is that of H
    i_nats = h - 0.5 * math.log(2 * math.pi * math.e * sigma * sigma)
    return _value(i_nats / _LN2, error, n, base)


def _conditional_entropy(c, sigma, *, base) -> ExactValue:
    check_finite("c", c)
    sigma = _check_sigma(sigma)
    return ExactValue(float(from_bits(_noise_bits(sigma), base)), 0.0, 0, unit_name(base))


def exact_entropy(c: ArrayLike, sigma: ArrayLike, *, base: float | str = 2,
                  nodes: int | None = None) -> ExactResult:
    """Differential entropy ``H(X)`` of the stationary density (eq. 18 for the tanh map).

    Parameters
    ----------
    c : float or array_like
        Gain (finite; the result depends on ``|c|``).
    sigma : float or array_like, > 0
        Noise standard deviation; broadcast against ``c`` like numpy.  A ``UserWarning``
        is issued for sigma > 1 (beyond the range of tanh: were c and sigma swapped?).
    base : float or str
        Logarithm base of the result: 2 (bits, default), ``math.e``, or a unit name
        ``"bits"``, ``"nats"``.
    nodes : int, optional
        Half-grid nodes (see :func:`stationary_density`); default :func:`auto_nodes`.

    Returns
    -------
    ExactValue or ExactArray
        ``H(X)`` in units of ``base``: a float (scalar inputs) or an array of the broadcast
        shape, with ``error`` (``|H_n - H_{2n-1}|``, ``nan`` beyond MAX_NODES), ``nodes``
        and ``unit``.

    Raises
    ------
    ValueError
        Non-finite or complex c, ``sigma <= 0``, shapes that do not broadcast, or a grid
        beyond MAX_NODES (the message names the resolvable range).

    Examples
    --------
    >>> import numpy as np
    >>> s = 0.1
    >>> bool(abs(exact_entropy(0.0, s) - 0.5 * np.log2(2 * np.pi * np.e * s * s)) < 1e-10)
    True
    >>> exact_entropy([0.0, 0.5], s).shape
    (2,)
    """
    warn_sigma_swapped(sigma, c)
    unit_name(base)
    return broadcast(lambda c, sigma: _entropy(c, sigma, base=base, nodes=nodes),
                     {"c": c, "sigma": sigma}, unit=unit_name(base))


def exact_conditional_entropy(c: ArrayLike, sigma: ArrayLike, *,
                              base: float | str = 2) -> ExactResult:
    """``H(X_{t+1} | X_t) = 1/2 log2(2 pi e sigma^2)`` (eq. 19; independent of c).

    Parameters
    ----------
    c : float or array_like
        Gain (finite; validated and broadcast, the value does not depend on it).
    sigma : float or array_like, > 0
        Noise standard deviation (``UserWarning`` for sigma > 1, see :func:`exact_entropy`).
    base : float or str
        Logarithm base or unit name (``"bits"``, ``"nats"``).

    Returns
    -------
    ExactValue or ExactArray
        Exact (``error`` 0), in units of ``base``.

    Examples
    --------
    >>> import numpy as np
    >>> round(exact_conditional_entropy(1.0, 1 / np.sqrt(2 * np.pi * np.e)), 12)
    0.0
    """
    warn_sigma_swapped(sigma, c)
    unit_name(base)
    return broadcast(lambda c, sigma: _conditional_entropy(c, sigma, base=base),
                     {"c": c, "sigma": sigma}, unit=unit_name(base))


def exact_mutual_information(c: ArrayLike, sigma: ArrayLike, *, base: float | str = 2,
                             nodes: int | None = None) -> ExactResult:
    """Exact ``I(X_{t+1}; X_t)`` of the stationary noisy tanh map (eqs. 16, 21).

    ``I = H(X) - 1/2 log2(2 pi e sigma^2)``; compare eq. 25 (``-1/2 log2(1 - c^2)``, small
    sigma, c < 1) and eq. 26 (``1 - 1/2 log2(1 - L^2)``, c well above 1).

    Parameters
    ----------
    c : float or array_like
        Gain (finite; the result depends on ``|c|``).
    sigma : float or array_like, > 0
        Noise standard deviation, broadcast against ``c`` like numpy (a curve over c:
        ``exact_mutual_information(np.linspace(0.5, 2, 61), 0.06)``).  A ``UserWarning``
        is issued for sigma > 1 (beyond the range of tanh: were c and sigma swapped?).
    base : float or str
        Logarithm base of the result: 2 (bits, default), ``math.e`` or the unit names
        ``"bits"``, ``"nats"``.
    nodes : int, optional
        Half-grid nodes (see :func:`stationary_density`); default :func:`auto_nodes`.

    Returns
    -------
    ExactValue or ExactArray
        Mutual information in units of ``base``: a ``float`` subclass for scalar inputs,
        an ``ndarray`` subclass of the broadcast shape for array inputs; both carry
        ``error`` (grid refinement ``|I_n - I_{2n-1}|``, computed when first read),
        ``nodes`` and ``unit``, and do arithmetic as a float / ndarray.

    Raises
    ------
    ValueError
        Non-finite or complex c, ``sigma <= 0``, shapes that do not broadcast, or a grid
        beyond MAX_NODES (the message names the resolvable range).

    Examples
    --------
    >>> import numpy as np
    >>> round(exact_mutual_information(0.5, 0.003), 5)   # eq. 25: -0.5 log2(0.75) = 0.20752
    0.20752
    >>> round(exact_mutual_information(0.0, 0.3), 12)
    0.0
    >>> i = exact_mutual_information(np.linspace(0.5, 2, 61), 0.06)
    >>> i.shape, i.unit, bool(np.all(i.error < 1e-9))
    ((61,), 'bit', True)
    """
    warn_sigma_swapped(sigma, c)
    unit_name(base)
    return broadcast(lambda c, sigma: _mutual_information(c, sigma, base=base, nodes=nodes),
                     {"c": c, "sigma": sigma}, unit=unit_name(base))
