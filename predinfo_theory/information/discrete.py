"""Plug-in estimator for discrete (integer or categorical) series: no binning.

For symbol sequences (a binarised sensor, the sign of a wheel rate, the mode of the
two-wheel robot) the plug-in estimate counts the observed states directly; this is what
pyinform computes and what infomeasure calls the ``"discrete"`` approach (with
``"miller_madow"`` for the bias-corrected variant).
"""

from __future__ import annotations

import numpy as np

from ._core import Estimator, _as_bool, _as_columns, _finite_check
from .plugin import plugin_local, plugin_value, row_codes

__all__ = ["Discrete"]


def as_labels(name: str, value) -> np.ndarray:
    """Integer or categorical samples (n,) or (n, d) -> int64 labels (n, d).

    Integers and bools are kept; floats must be integral (e.g. 0.0, 1.0); strings and
    other objects are categories, relabelled 0..m-1 per column in sorted order.
    """
    if isinstance(value, (str, bytes)) or value is None:
        raise ValueError(f"{name} must be an array of integer or categorical values of shape "
                         f"(n,) or (n, d), got {value!r}")
    arr = _as_columns(name, np.asarray(value))
    if arr.shape[0] < 2:
        raise ValueError(f"{name} must have at least 2 samples, got n = {arr.shape[0]}")
    kind = arr.dtype.kind
    if kind in "iub":
        return arr.astype(np.int64)
    if kind == "f":
        _finite_check(name, arr)
        frac = arr != np.round(arr)
        if np.any(frac):
            raise ValueError(f"{name} must hold integer or categorical values for Discrete, "
                             f"got {float(arr[frac].ravel()[0])!r} (use Binned or a continuous "
                             "estimator for real-valued data)")
        if np.max(np.abs(arr)) >= 2.0**53:
            raise ValueError(f"{name} must hold integers below 2**53, got {np.max(arr)!r}")
        return arr.astype(np.int64)
    if kind in "USO":
        try:
            cols = [np.unique(arr[:, j], return_inverse=True)[1].reshape(-1)
                    for j in range(arr.shape[1])]
        except TypeError:
            raise ValueError(f"{name} must hold comparable categories, got mixed types "
                             f"{sorted({type(v).__name__ for v in arr.ravel()})}") from None
        return np.column_stack(cols).astype(np.int64)
    raise ValueError(f"{name} must hold integer or categorical values, got dtype {arr.dtype}")


class Discrete(Estimator):
    """Plug-in estimator on integer or categorical samples, optionally Miller–Madow.

    No binning: each distinct value is its own symbol (for continuous data use
    :class:`Binned`, over the data range, or :meth:`Binned.paper`, the paper's [-1, 1]).

    Parameters
    ----------
    miller_madow : bool, default False
        Add (m_S − 1)/(2N) nats to every joint entropy H(S) (m_S occupied states), which
        removes the first-order bias of the plug-in entropy (Miller 1955).  Entropies and
        information values may then be slightly negative.

    Notes
    -----
    Every value is a signed sum of plug-in joint entropies H(S) = −Σ p̂ log p̂ over the
    observed joint states (see :mod:`predinfo_theory.information._core`); the local value
    of sample t is the same sum of −log p̂(s_t), so the mean of the locals is the estimate.
    A d-column block is one variable whose states are the observed rows.  No binning is
    done: non-integral floats raise ValueError (use :class:`Binned`).  Supports
    ``entropy``, ``cond_entropy``, ``mi`` and ``cmi``: H(X), H(X | Y), I(X; Y),
    I(X; Y | Z) and every time-series measure built on them (transfer entropy, active
    information storage, entropy rate, predictive information).  Same values as pyinform
    (0.2) and infomeasure's ``approach="discrete"`` on the same data (see the tests).

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([0, 1] * 50)
    >>> Discrete().estimate(x, x)                 # one fair bit shared
    1.0
    >>> Discrete().estimate(x, np.array(["a", "b"] * 50))   # categories are fine
    1.0
    """

    name = "discrete"
    kinds = ("entropy", "cond_entropy", "mi", "cmi")
    differential = False  # its entropies are of the discrete (binned) states

    def __init__(self, miller_madow=False):
        self.miller_madow = _as_bool("miller_madow", miller_madow)

    def _prepare(self, name, value) -> np.ndarray:
        return as_labels(name, value)

    def _local_query(self, kind, blocks) -> np.ndarray:
        return plugin_local(kind, blocks, self.miller_madow)

    def _value_query(self, kind, blocks) -> float:
        return plugin_value(kind, blocks, self.miller_madow)

    def _min_samples_blocks(self, kind, blocks) -> int:
        # 5 samples per possible joint state of the largest term (observed alphabets)
        states = 1
        for b in blocks:
            states *= row_codes(b)[1]
        return int(min(5 * states, 2**62))

    def entropy(self, x, *, base=2) -> float:
        """Plug-in entropy H(X) of samples x (n,) or (n, d) (rows are the states).

        Examples
        --------
        >>> Discrete().entropy([0, 1, 2, 3] * 5)
        2.0
        """
        return self.query("entropy", (self._prepare("x", x),), base=base, what="entropy")
