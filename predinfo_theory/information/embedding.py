"""Time-series embedding with trials (ensembles): the sample blocks of information dynamics.

Array convention (time first)
-----------------------------
One trial: an array of shape (n_steps,) or (n_steps, dim).  Several trials of the same
process (an ensemble: independent runs, robots, initial conditions), with
``trials=True``: an array of shape (n_steps, n_trials) or (n_steps, n_trials, dim), or a
list/tuple of arrays of shape (n_i,) or (n_i, dim) (lengths may differ).

Each trial is embedded on its own and the rows of all trials are pooled into one sample
set: no embedding vector spans a trial boundary (as pyinform's 2-D "initial conditions"
and JIDT's ``addObservations`` per trial).  The estimator's ``_prepare`` sees the whole
ensemble of a variable at once (Binned bins all trials on a common range; Discrete
labels all trials with a common alphabet).

Nearest-neighbour estimators treat the pooled rows as one sample set (neighbours may come
from other trials: they are samples of the same law); their Theiler window acts on the
pooled row order, so near a trial boundary it also excludes a few rows of the next trial
(conservative).

Embedding of a variable at sample time t: offsets o_1 < ... < o_m, the block is
(x_{t+o_1}, ..., x_{t+o_m}) flattened to m·dim columns (earliest first).
"""

from __future__ import annotations

import numpy as np

from ._core import _as_bool

__all__ = ["as_trials", "embed_trials", "history_offsets"]


def history_offsets(length: int, tau: int, end: int = 0) -> list[int]:
    """Offsets of a history of ``length`` values ``tau`` apart ending at ``end``."""
    return [end - (length - 1 - j) * tau for j in range(length)]


def as_trials(name: str, value, trials: bool, estimator) -> list[np.ndarray]:
    """Prepared (n_i, d) arrays, one per trial, of one variable (see the module docstring)."""
    if not _as_bool("trials", trials):
        return [estimator.prepare(name, value)]
    if isinstance(value, (list, tuple)):
        parts = [np.asarray(v) for v in value]
        if not parts:
            raise ValueError(f"{name} must hold at least one trial, got an empty list")
        for i, p in enumerate(parts):
            if p.ndim not in (1, 2) or p.shape[0] == 0:
                raise ValueError(f"{name}[{i}] must be a trial of shape (n_i,) or (n_i, dim), "
                                 f"got shape {p.shape}")
        dims = {1 if p.ndim == 1 else p.shape[1] for p in parts}
        if len(dims) != 1:
            raise ValueError(f"{name} trials must share dim, got dims {sorted(dims)}")
    else:
        arr = np.asarray(value)
        if arr.ndim not in (2, 3):
            raise ValueError(f"{name} with trials=True must have shape (n_steps, n_trials) or "
                             f"(n_steps, n_trials, dim), got shape {arr.shape}")
        parts = [arr[:, i] for i in range(arr.shape[1])]
        if not parts:
            raise ValueError(f"{name} must hold at least one trial, got shape {arr.shape}")
    lengths = [p.shape[0] for p in parts]
    whole = estimator.prepare(name, np.concatenate(parts, axis=0))
    return np.split(whole, np.cumsum(lengths)[:-1])


def embed_trials(variables: dict[str, list[np.ndarray]],
                 spec: list[tuple[str, list[int]]]) -> list[np.ndarray]:
    """Blocks (one per spec entry) of the pooled embedded rows of all trials.

    ``variables`` maps a name to its prepared trials (the same number of trials and the
    same trial lengths for every name); ``spec`` lists (name, offsets) per block.
    """
    names = list(variables)
    n_trials = len(variables[names[0]])
    for nm in names[1:]:
        if len(variables[nm]) != n_trials:
            raise ValueError(f"{nm} must have the same number of trials as {names[0]}, got "
                             f"{len(variables[nm])} and {n_trials}")
    lo = min(min(off) for _, off in spec)
    hi = max(max(off) for _, off in spec)
    span = hi - lo
    blocks: list[list[np.ndarray]] = [[] for _ in spec]
    for t in range(n_trials):
        n = variables[names[0]][t].shape[0]
        for nm in names[1:]:
            if variables[nm][t].shape[0] != n:
                raise ValueError(f"{nm} and {names[0]} must have the same length in every "
                                 f"trial, got {variables[nm][t].shape[0]} and {n} in trial {t}")
        m = n - span
        if m < 1:
            where = f" (trial {t})" if n_trials > 1 else ""
            raise ValueError(f"series must have more than {span} steps for this embedding "
                             f"(the histories k, l and the lags tau, lag span {span + 1} "
                             f"steps), got {n}{where}")
        for b, (nm, offs) in enumerate(spec):
            s = variables[nm][t]
            start = -lo
            blocks[b].append(np.hstack([s[start + o:start + o + m] for o in offs]))
    out = [np.concatenate(parts, axis=0) for parts in blocks]
    if out[0].shape[0] < 2:
        raise ValueError(f"series must give at least 2 embedded samples, got "
                         f"{out[0].shape[0]} (history and lags span {span + 1} steps)")
    return out
