"""Parameter sweeps over any :class:`concurrent.futures.Executor`, with a resumable store.

``sweep(fn, {"c": [...], "sigma": [...], "seed": range(4)})`` maps ``fn(**params,
rng=child)`` over the Cartesian product of the grid on local processes, threads, a Dask
cluster (``dask.distributed.Client(...).get_executor()``) or in-process
(``executor="serial"``).  Task ``k`` (its flat C-order grid position) always receives the
random stream of ``SeedSequence(entropy=root.entropy, spawn_key=root.spawn_key + (k,))``,
the ``k``-th child of the root seed, so results are bit-identical whatever the executor,
the number of workers or the order in which tasks finish.

With ``store=DIR`` every finished task is pickled at once and atomically (temporary file
then :func:`os.replace`) under ``DIR/sweep-<id>/``, where ``<id>`` hashes the sweep's
identity (``fn``'s qualified name, for a lambda or closure also a digest of its code and
closure values, the root seed and the grid; ``manifest.json`` records it).  An interrupted
or killed sweep resumes without recomputing finished tasks.  Failed tasks are reported
with their parameters (``SweepResult.errors`` and a :class:`SweepTaskWarning`), never
stored, and retried by a rerun.

By concept: :mod:`.result` (:class:`~.result.SweepResult`, :class:`~.result.SweepTaskWarning`),
:mod:`.store` (the store) and :mod:`.executors` (executors, per-task seeds, submission).

May import: numpy, :mod:`predinfo_theory._progress` (tqdm), :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`,
:mod:`.executors`, :mod:`.result`, :mod:`.store`.
"""

from __future__ import annotations

import concurrent.futures as cf
import inspect
import os
import warnings
from collections.abc import Mapping

import numpy as np

from .._rng import root_seed, task_seed
from .._validation import check_int
from .executors import _check_executor, _check_picklable, _drive, _resolve_executor, _run_task
from .result import SweepResult, SweepTaskWarning
from .store import _Store, fn_fingerprint

__all__ = ["sweep"]


# --------------------------------------------------------------------------- helpers

def _normalise_grid(grid) -> tuple[tuple, dict]:
    if not isinstance(grid, Mapping):
        raise ValueError(f"grid must be a mapping of parameter names to value lists, "
                         f"got {type(grid).__name__}")
    if not grid:
        raise ValueError("grid must name at least one parameter, got an empty mapping")
    coords = {}
    for name, vals in grid.items():
        if not isinstance(name, str):
            raise ValueError(f"grid parameter names must be str, got {name!r}")
        if name == "rng":
            raise ValueError("grid must not contain a parameter named 'rng' (sweep passes "
                             "each task its own rng)")
        if isinstance(vals, (str, bytes)) or not hasattr(vals, "__iter__"):
            raise ValueError(f"grid[{name!r}] must be a list of values, got {vals!r}")
        vals = [v.item() if isinstance(v, np.generic) else v for v in vals]
        if not vals:
            raise ValueError(f"grid[{name!r}] must not be empty")
        seen = set()  # linear in the axis length (a list scan was quadratic)
        for v in vals:
            r = repr(v)
            if r in seen:
                raise ValueError(f"grid[{name!r}] has the duplicate value {r}")
            seen.add(r)
        coords[name] = vals
    return tuple(coords), coords


def _check_store(store):
    """The store directory as a Path; refused before any work if it cannot be one."""
    from pathlib import Path

    if isinstance(store, bool) or not isinstance(store, (str, os.PathLike)) or store == "":
        raise ValueError(f"store must be a directory path or None, got {store!r}")
    path = Path(store)
    if path.exists() and not path.is_dir():
        raise ValueError(f"store {str(path)!r} exists and is not a directory")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"store {str(path)!r}: {str(parent)!r} is not a directory")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise ValueError(f"store {str(path)!r}: cannot create it in {str(parent)!r} "
                                 "(not writable)")
            break
    return path


def _fn_name(fn) -> str:
    inner = getattr(fn, "func", fn)  # functools.partial
    name = (f"{getattr(inner, '__module__', '?')}."
            f"{getattr(inner, '__qualname__', type(inner).__qualname__)}")
    return name if inner is fn else f"partial({name}, {fn.args!r}, {fn.keywords!r})"


def _check_fn(fn, axes) -> frozenset:
    """Validate ``fn`` against the grid; return the axes not to pass (a ``seed`` axis)."""
    if not callable(fn):
        raise ValueError(f"fn must be callable, got {fn!r}")
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return frozenset()
    for drop in (frozenset(), frozenset({"seed"} & set(axes))):
        try:
            sig.bind(**dict.fromkeys(set(axes) - drop), rng=None)
            return drop
        except TypeError as exc:
            err = exc
    raise ValueError(f"fn {_fn_name(fn)}{sig} cannot be called as fn(**params, rng=...) "
                     f"with the grid's parameters {list(axes)}: {err}")


def _show(params) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in params.items())


# ----------------------------------------------------------------------------- sweep

def sweep(fn, grid, *, executor=None, rng=None, store=None, progress=True,
          max_pending=None) -> SweepResult:
    """Map ``fn(**params, rng=child_rng)`` over the Cartesian product of ``grid``.

    Parameters
    ----------
    fn : callable
        Task, called as ``fn(**params, rng=generator)``.  On the default local pool and
        on Dask it is sent with cloudpickle, so a function defined in a notebook cell, at
        the prompt or in a script (a closure or a lambda too) works; a plain
        ``ProcessPoolExecutor`` needs a picklable, module-level function.  On a remote
        cluster the modules ``fn`` imports must be installed on the workers.
    grid : mapping of str to non-empty sequences
        Axes of the grid, e.g. ``{"c": [0.9, 1.0], "sigma": [0.06], "seed": range(4)}``;
        tasks run over the Cartesian product in C order (last axis fastest).  Numpy
        scalars are turned into Python ones.  ``rng`` is not allowed as a name.  An axis
        named ``seed`` is a replicate axis: it is passed to ``fn`` only if ``fn`` accepts
        a ``seed`` argument (each grid position has its own stream anyway).
    executor : None, "serial", "local", int, Executor or dask Client, default None
        ``None``/``"local"``: loky's reusable process pool on all cores (``int``: that
        many processes); its workers start on the first sweep of the Python process
        (about a second) and every later sweep reuses them.  Workers are started fresh
        (not forked), safe next to threads (tqdm, dask) and the same on every OS; they
        exit with the interpreter.  ``"serial"`` runs in-process.  Any other
        ``concurrent.futures.Executor`` (threads, ``Client.get_executor()``) is used as
        given and not shut down; a ``dask.distributed.Client`` is turned into its executor.
    rng : None, int, SeedSequence, Generator or BitGenerator
        Root seed.  An int or ``None`` gives ``SeedSequence(rng)``; a SeedSequence is used
        as is; a Generator (or BitGenerator) contributes a new child of its seed sequence
        (as ``Generator.spawn(1)``), so two sweeps given one generator get independent
        streams and a freshly seeded ``default_rng(s)`` reproduces the sweep.  Task ``k`` gets
        ``default_rng(SeedSequence(entropy=root.entropy, spawn_key=root.spawn_key + (k,)))``.
        ``None`` draws fresh entropy, so a stored sweep cannot be resumed: pass a seed.
    store : path-like or None
        Directory of the resumable store (created if needed).
    progress : bool, default True
        Show a tqdm progress bar (on stderr).
    max_pending : int or None
        At most this many tasks in flight at once (bounds memory for huge grids);
        ``None`` submits every task at once.

    Returns
    -------
    SweepResult
        Values on the grid, the grid's axes and coords, the errors of failed tasks.

    Raises
    ------
    ValueError
        For a bad grid (not a mapping, empty, an empty value list, duplicate values, a
        parameter named ``rng``), a non-callable ``fn`` or one whose signature does not
        accept the grid's parameters, a bad ``executor``, ``rng`` or ``max_pending``, an
        unpicklable ``fn`` for a process pool.
    KeyboardInterrupt
        Re-raised after pending tasks are cancelled and an owned pool is shut down;
        finished tasks stay in the store.

    Notes
    -----
    The local pool's workers never re-import the caller's ``__main__`` (tasks travel by
    cloudpickle), so a script needs no ``if __name__ == "__main__":`` guard.  An
    interrupted sweep (``KeyboardInterrupt``) kills the pool's workers; the next sweep
    starts new ones.
    The store keeps one pickle per finished task, ``task-<k>-<hash of params>.pkl``
    holding ``{"index", "params", "result"}``, written by the calling process as results
    arrive (so a remote cluster needs no shared disk); a killed sweep loses at most the
    tasks in flight.  Files are replaced atomically but not fsynced (a power cut may lose
    recent tasks, never corrupt the others; an unreadable file is recomputed with a
    warning).

    Examples
    --------
    >>> from predinfo_theory.sweeps import demo_task
    >>> res = sweep(demo_task, {"c": [0.0, 0.5], "sigma": [1.0], "n_steps": [100]},
    ...             executor="serial", rng=7, progress=False)
    >>> res.axes, res.shape
    (('c', 'sigma', 'n_steps'), (2, 1, 1))
    >>> res.values[1, 0, 0] == demo_task(0.5, 1.0, 100, rng=np.random.default_rng(
    ...     np.random.SeedSequence(7).spawn(2)[1]))
    True
    """
    axes, coords = _normalise_grid(grid)
    drop = _check_fn(fn, axes)
    root = root_seed(rng)
    _check_executor(executor)
    if max_pending is not None:
        max_pending = check_int("max_pending", max_pending, minimum=1)
    if not isinstance(progress, bool):
        raise ValueError(f"progress must be True or False, got {progress!r}")
    if store is not None:
        store = _check_store(store)
    shape = tuple(len(coords[a]) for a in axes)
    n_tasks = int(np.prod(shape))

    def params_of(flat):
        idx = np.unravel_index(flat, shape)
        return {a: coords[a][int(i)] for a, i in zip(axes, idx, strict=True)}

    def call_params(flat):
        return {k: v for k, v in params_of(flat).items() if k not in drop}

    values = np.empty(shape, dtype=object)
    result = SweepResult(axes=axes, coords=coords, values=values)
    done = {}
    st = None
    if store is not None:
        if rng is None:
            warnings.warn("sweep(store=..., rng=None): fresh entropy makes this sweep "
                          "impossible to resume; pass an int seed", SweepTaskWarning,
                          stacklevel=2)
        identity = {"fn": _fn_name(fn), **fn_fingerprint(fn), "entropy": str(root.entropy),
                    "spawn_key": list(root.spawn_key), "pool_size": root.pool_size,
                    "axes": list(axes), "coords": [[repr(v) for v in coords[a]] for a in axes]}
        st = _Store(store, identity)
        result.store = st.dir
        done = st.load(params_of)
    for flat, val in done.items():
        values.flat[flat] = val
    result.n_loaded = len(done)
    todo = [k for k in range(n_tasks) if k not in done]

    def finish(flat, ok, out):
        result.n_computed += 1
        params = params_of(flat)
        if ok:
            values.flat[flat] = out
            if st is not None:
                st.save(flat, params, out)
            return
        head, tb = out
        idx = tuple(int(i) for i in np.unravel_index(flat, shape))
        result.errors[idx] = f"task {idx} ({_show(params)}) failed: {head}\n{tb}"
        warnings.warn(f"sweep task {idx} ({_show(params)}) failed: {head}",
                      SweepTaskWarning, stacklevel=3)

    from .._progress import _tqdm

    bar = _tqdm()(total=n_tasks, initial=len(done), disable=not progress, unit="task",
               desc=f"sweep {getattr(fn, '__name__', 'fn')}")
    ex, owned = (None, False) if not todo else _resolve_executor(executor, len(todo))
    try:
        if ex is None:
            for flat in todo:
                finish(flat, *_run_task(fn, call_params(flat), task_seed(root, flat)))
                bar.update()
        else:
            if owned or isinstance(ex, cf.ProcessPoolExecutor):
                _check_picklable(fn, by_value=owned)
            _drive(ex, todo, fn, call_params, root, finish, bar, max_pending)
    except BaseException:
        if owned:  # interrupted: stop the running tasks too (the next sweep starts anew)
            ex.shutdown(wait=False, kill_workers=True)
        raise
    finally:
        bar.close()
    return result
