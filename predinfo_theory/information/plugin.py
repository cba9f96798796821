"""Plug-in (maximum-likelihood) kernels on integer labels, shared by Discrete and Binned.

A block of labels is an int array (n, d) (bin numbers, symbols); its rows are the states
of the variable.  Each query (:data:`~predinfo_theory.information._core.TERMS`) is a signed
sum of plug-in joint entropies; the local value of sample t is the same signed sum of
−log p̂(state of sample t) (p̂ the relative frequency), so the mean of the local values is
the estimate exactly.  The Miller–Madow correction adds (m_S − 1)/(2N) nats to each joint
entropy H(S), m_S the number of occupied states (Miller 1955), as a constant shift of the
local values.

These are the conventions of pyinform (plug-in, natural pooling of trials into one
histogram) and of infomeasure's ``"discrete"`` / ``"miller_madow"`` approaches.
"""

from __future__ import annotations

import numpy as np

from ._core import TERMS

__all__ = ["row_codes", "plugin_local", "plugin_value"]


def _compact(labels: np.ndarray) -> tuple[np.ndarray, int]:
    """Relabel to 0..m-1 (m distinct values)."""
    uniq, inv = np.unique(labels, return_inverse=True)
    return inv.reshape(-1).astype(np.int64), int(uniq.size)


def row_codes(a: np.ndarray) -> tuple[np.ndarray, int]:
    """One label 0..m-1 per row of an int array (n, d): (codes (n,), m distinct rows)."""
    lab, m = _compact(a[:, 0])
    for j in range(1, a.shape[1]):  # relabel after every column: no int64 overflow
        nxt, mj = _compact(a[:, j])
        lab, m = _compact(lab * mj + nxt)
    return lab, m


def _joint(codes: list[tuple[np.ndarray, int]], subset) -> tuple[np.ndarray, int]:
    lab, m = codes[subset[0]]
    for i in subset[1:]:
        c, mi = codes[i]
        lab, m = _compact(lab * mi + c)
    return lab, m


def _log_ratios(kind: str, blocks):
    """(joint labels (n,), log ratio per joint state (m,), joint counts (m,), MM shift).

    The local value of a sample in joint state s is Σ_S −sign_S log(n_S(s)/N)
    = log(N^{Σ sign} Π_S n_S(s)^{−sign}); the product is formed in floating point from
    integer counts (exact while the products stay below 2**53, else to a relative 1e-16) and
    logged once, so that e.g. the MI of two copies of a fair bit is exactly one bit.
    """
    codes = [row_codes(b) for b in blocks]
    n = blocks[0].shape[0]
    full, m = _joint(codes, tuple(range(len(blocks))))
    first = np.zeros(m, dtype=np.int64)
    first[full[::-1]] = np.arange(n)[::-1]  # a representative sample of each joint state
    joint_cnt = np.bincount(full, minlength=m)
    num = np.ones(m)
    den = np.ones(m)
    shift = 0.0
    for sign, subset in TERMS[kind]:
        lab, mm = _joint(codes, subset)
        cnt = np.bincount(lab, minlength=mm)
        c = cnt[lab[first]].astype(float)
        if sign > 0:
            den *= c
            num *= n
        else:
            num *= c
            den *= n
        shift += sign * (np.count_nonzero(cnt) - 1) / (2.0 * n)
    return full, np.log(num / den), joint_cnt, shift


def plugin_local(kind: str, blocks, miller_madow: bool = False) -> np.ndarray:
    """Local values (nats, shape (n,)) of a query on label blocks."""
    full, logr, _, shift = _log_ratios(kind, blocks)
    return logr[full] + (shift if miller_madow else 0.0)


def plugin_value(kind: str, blocks, miller_madow: bool = False) -> float:
    """Plug-in value (nats) of a query on label blocks: Σ_s p̂(s) log ratio(s)."""
    _, logr, cnt, shift = _log_ratios(kind, blocks)
    total = float(np.dot(cnt, logr)) / cnt.sum()
    if miller_madow:
        return total + shift
    if kind in ("mi", "cmi") or kind == "entropy":
        total = max(total, 0.0)  # >= 0 for plug-in estimates: clip the round-off only
    return total
