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
identity (``fn``'s qualified name, the root seed and the grid; ``manifest.json`` records
it).  An interrupted or killed sweep resumes without recomputing finished tasks.  Failed
tasks are reported with their parameters (``SweepResult.errors`` and a
:class:`SweepTaskWarning`), never stored, and retried by a rerun.
"""

from __future__ import annotations

import concurrent.futures as cf
import hashlib
import inspect
import json
import multiprocessing
import os
import pickle
import tempfile
import traceback
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._validation import check_finite, check_int, check_positive

__all__ = ["sweep", "SweepResult", "SweepTaskWarning", "demo_task"]


class SweepTaskWarning(UserWarning):
    """A sweep task raised; the message names its parameters. The other tasks go on."""


def demo_task(c, sigma, n_steps=1000, rng=None) -> float:
    r"""Sample variance of a simulated linear channel :math:`x_{t+1} = c x_t + \xi_{t+1}`.

    A small, real sweep task (the linearised channel of eqs 11-14, lost in the text):
    ``n_steps`` steps of the AR(1) process with Gaussian noise :math:`\xi \sim N(0,
    \sigma^2)`, started in its stationary law when :math:`|c| < 1`, else at 0.

    Parameters
    ----------
    c : float
        Gain, finite.  For :math:`|c| < 1` the process is stationary.
    sigma : float
        Noise standard deviation, ``> 0``.
    n_steps : int, default 1000
        Length of the run, ``>= 2``.
    rng : None, int, SeedSequence or Generator
        Randomness (a sweep passes each task its own child generator).

    Returns
    -------
    float
        The sample variance of the run; for :math:`|c| < 1` it estimates the stationary
        variance :math:`\sigma^2 / (1 - c^2)` (eq. 13).

    Examples
    --------
    >>> v = demo_task(0.5, 1.0, n_steps=20000, rng=1)
    >>> abs(v / (1 / (1 - 0.5**2)) - 1) < 0.07   # relative sd ~ 1.3 % at this length
    True
    """
    c = check_finite("c", c)
    sigma = check_positive("sigma", sigma)
    n_steps = check_int("n_steps", n_steps, minimum=2)
    gen = np.random.default_rng(rng)
    noise = (sigma * gen.standard_normal(n_steps)).tolist()
    x = noise[0] / np.sqrt(1 - c * c) if abs(c) < 1 else 0.0
    xs = [0.0] * n_steps
    for t in range(n_steps):
        x = c * x + noise[t]
        xs[t] = x
    return float(np.var(xs))


@dataclass
class SweepResult:
    """Results of :func:`sweep`, laid out on the grid.

    Attributes
    ----------
    axes : tuple of str
        Parameter names, in grid order.
    coords : dict
        ``name -> list of values`` of every axis.
    values : numpy.ndarray of object, shape ``(len(v1), len(v2), ...)``
        Task results; ``None`` where a task failed.
    errors : dict
        Multi-index -> formatted exception (parameters, message, traceback).
    n_computed, n_loaded : int
        Tasks run by this call, and tasks read back from the store.
    store : pathlib.Path or None
        The directory holding this sweep's task files.
    """

    axes: tuple
    coords: dict
    values: np.ndarray
    errors: dict = field(default_factory=dict)
    n_computed: int = 0
    n_loaded: int = 0
    store: Path | None = None

    @property
    def shape(self) -> tuple:
        return self.values.shape

    def params(self, index) -> dict:
        """Parameters of a task, given its multi-index (tuple) or flat position (int)."""
        if isinstance(index, (int, np.integer)) and not isinstance(index, bool):
            if not 0 <= index < self.values.size:
                raise ValueError(f"index must be in [0, {self.values.size}), got {index!r}")
            index = np.unravel_index(int(index), self.shape)
        index = tuple(int(i) for i in index)
        if len(index) != len(self.axes) or not all(0 <= i < n for i, n in
                                                   zip(index, self.shape, strict=True)):
            raise ValueError(f"index must be a position in a grid of shape {self.shape}, "
                             f"got {index!r}")
        return {a: self.coords[a][i] for a, i in zip(self.axes, index, strict=True)}

    def to_array(self, key=None) -> np.ndarray:
        """Float array of shape ``grid shape + result shape`` (NaN where a task failed).

        Results must be numbers or equal-shaped arrays; for dict results, ``key`` picks
        the entry.  Raises ValueError otherwise.
        """
        arrays, inner = [], None
        for pos, v in enumerate(self.values.flat):
            if v is None:
                arrays.append(None)
                continue
            if isinstance(v, Mapping):
                if key is None or key not in v:
                    raise ValueError(f"results are dicts with keys {sorted(v)}; "
                                     f"pass key= one of them, got key={key!r}")
                v = v[key]
            elif key is not None:
                raise ValueError(f"key={key!r} given but result {pos} is not a dict")
            try:
                a = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                raise ValueError(f"result {pos} is not numeric: {v!r}") from None
            if inner is not None and a.shape != inner:
                raise ValueError(f"results have shapes {inner} and {a.shape}")
            inner = a.shape
            arrays.append(a)
        inner = () if inner is None else inner
        out = np.full(self.shape + inner, np.nan)
        flat = out.reshape((-1, *inner))
        for pos, a in enumerate(arrays):
            if a is not None:
                flat[pos] = a
        return out

    def stack(self) -> dict:
        """``{key: float array}`` for dict results, ``{"value": array}`` for numbers."""
        first = next((v for v in self.values.flat if v is not None), None)
        if isinstance(first, Mapping):
            return {k: self.to_array(k) for k in first}
        return {"value": self.to_array()}

    def to_dict(self) -> dict:
        """JSON-ready summary: axes, coords, stacked values (NaN -> None), errors."""
        def clean(x):
            if isinstance(x, list):
                return [clean(y) for y in x]
            return None if isinstance(x, float) and not np.isfinite(x) else x
        try:
            values = {k: clean(a.tolist()) for k, a in self.stack().items()}
        except ValueError:
            values = {"repr": [repr(v) for v in self.values.flat]}
        coords = {a: [v if isinstance(v, (int, float, str, bool)) else repr(v) for v in vs]
                  for a, vs in self.coords.items()}
        return {"axes": list(self.axes), "shape": list(self.shape), "coords": coords,
                "values": values, "n_computed": self.n_computed, "n_loaded": self.n_loaded,
                "errors": {",".join(map(str, k)): e for k, e in self.errors.items()}}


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
        reprs = [repr(v) for v in vals]
        dup = next((r for i, r in enumerate(reprs) if r in reprs[:i]), None)
        if dup is not None:
            raise ValueError(f"grid[{name!r}] has the duplicate value {dup}")
        coords[name] = vals
    return tuple(coords), coords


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


def _root_seed(rng) -> np.random.SeedSequence:
    if isinstance(rng, np.random.SeedSequence):
        return rng
    if isinstance(rng, (np.random.Generator, np.random.BitGenerator)):
        bg = rng.bit_generator if isinstance(rng, np.random.Generator) else rng
        seq = getattr(bg, "seed_seq", None) or bg._seed_seq
        if not isinstance(seq, np.random.SeedSequence):
            raise ValueError(f"rng's bit generator has no SeedSequence, got {rng!r}")
        return seq.spawn(1)[0]
    bad = ValueError(f"rng must be None, an int >= 0, a SeedSequence or a Generator, "
                     f"got {rng!r}")
    if isinstance(rng, (bool, float, str, bytes)):
        raise bad
    try:
        return np.random.SeedSequence(rng)
    except (TypeError, ValueError):
        raise bad from None


def _task_seed(root: np.random.SeedSequence, flat: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(entropy=root.entropy, spawn_key=(*root.spawn_key, flat),
                                  pool_size=root.pool_size)


def _run_task(fn, params, seed):
    """Worker side: call ``fn(**params, rng=default_rng(seed))``; capture an Exception."""
    try:
        return True, fn(**params, rng=np.random.default_rng(seed))
    except Exception as exc:
        head = "".join(traceback.format_exception_only(type(exc), exc)).strip()
        return False, (head, traceback.format_exc())


def _show(params) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in params.items())


def _atomic_pickle(path: Path, obj) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".pkl")
    try:
        with os.fdopen(fd, "wb") as fh:
            pickle.dump(obj, fh, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class _Store:
    """One directory per sweep identity; one pickle per finished task."""

    def __init__(self, root, identity: dict):
        blob = json.dumps(identity, sort_keys=True).encode()
        self.dir = Path(root) / f"sweep-{hashlib.sha256(blob).hexdigest()[:16]}"
        self.dir.mkdir(parents=True, exist_ok=True)
        manifest = self.dir / "manifest.json"
        if manifest.exists():
            if json.loads(manifest.read_text()).get("identity") != identity:
                raise ValueError(f"store {self.dir} holds a different sweep (manifest "
                                 f"mismatch); use another store directory")
        else:
            fd, tmp = tempfile.mkstemp(dir=self.dir, prefix=".tmp-", suffix=".json")
            with os.fdopen(fd, "w") as fh:
                json.dump({"identity": identity, "format": "one pickle per task: "
                           "{'index', 'params', 'result'}"}, fh, indent=1)
            os.replace(tmp, manifest)

    def _path(self, flat: int, params: dict) -> Path:
        h = hashlib.sha256(repr(sorted(params.items())).encode()).hexdigest()[:10]
        return self.dir / f"task-{flat:07d}-{h}.pkl"

    def load(self, params_of) -> dict:
        done = {}
        for path in sorted(self.dir.glob("task-*.pkl")):
            try:
                with path.open("rb") as fh:
                    rec = pickle.load(fh)
                flat = rec["index"]
                ok = repr(rec["params"]) == repr(params_of(flat))
            except Exception as exc:  # unreadable file: recompute that task
                warnings.warn(f"sweep store: ignoring unreadable {path.name}: {exc}",
                              SweepTaskWarning, stacklevel=3)
                continue
            if ok:
                done[flat] = rec["result"]
        return done

    def save(self, flat: int, params: dict, result) -> None:
        _atomic_pickle(self._path(flat, params),
                       {"index": flat, "params": params, "result": result})


def _n_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _is_int(x) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, bool)


def _check_executor(executor) -> None:
    if executor in (None, "serial", "local", "processes") or isinstance(executor, cf.Executor) \
            or callable(getattr(executor, "get_executor", None)):
        return
    if _is_int(executor):
        if executor < 1:
            raise ValueError(f"executor (a number of processes) must be >= 1, got {executor}")
        return
    raise ValueError(f"executor must be None, 'serial', 'local', a number of processes, a "
                     f"concurrent.futures.Executor or a dask Client, got {executor!r}")


def _resolve_executor(executor, n_todo):
    """Return ``(executor, or None for in-process; owned by sweep?)``."""
    if executor == "serial":
        return None, False
    if isinstance(executor, cf.Executor):
        return executor, False
    if callable(getattr(executor, "get_executor", None)):  # a dask.distributed.Client
        return executor.get_executor(), False
    n = int(executor) if _is_int(executor) else _n_cores()
    return cf.ProcessPoolExecutor(max_workers=min(n, n_todo),
                                  mp_context=multiprocessing.get_context("spawn")), True


# ----------------------------------------------------------------------------- sweep

def sweep(fn, grid, *, executor=None, rng=None, store=None, progress=True,
          max_pending=None) -> SweepResult:
    """Map ``fn(**params, rng=child_rng)`` over the Cartesian product of ``grid``.

    Parameters
    ----------
    fn : callable
        Task, called as ``fn(**params, rng=generator)``.  For process pools and Dask it
        must be picklable: a module-level function of an importable module (installed on
        the workers for a remote cluster), not a lambda or a closure.
    grid : mapping of str to non-empty sequences
        Axes of the grid, e.g. ``{"c": [0.9, 1.0], "sigma": [0.06], "seed": range(4)}``;
        tasks run over the Cartesian product in C order (last axis fastest).  Numpy
        scalars are turned into Python ones.  ``rng`` is not allowed as a name.  An axis
        named ``seed`` is a replicate axis: it is passed to ``fn`` only if ``fn`` accepts
        a ``seed`` argument (each grid position has its own stream anyway).
    executor : None, "serial", "local", int, Executor or dask Client, default None
        ``None``/``"local"``: a ``ProcessPoolExecutor`` on all cores (``int``: that many
        processes), created and shut down by ``sweep``; it uses the ``"spawn"`` start
        method, safe with threads (tqdm, dask) and the same on every OS, at the cost of
        ~1 s of worker start-up.  ``"serial"`` runs in-process.  Any other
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
    With the ``"spawn"`` start method workers re-import the caller's ``__main__``: a
    script using the default executor needs the ``if __name__ == "__main__":`` guard.
    The store keeps one pickle per finished task, ``task-<k>-<hash of params>.pkl``
    holding ``{"index", "params", "result"}``, written by the calling process as results
    arrive (so a remote cluster needs no shared disk); a killed sweep loses at most the
    tasks in flight.  Files are replaced atomically but not fsynced (a power cut may lose
    recent tasks, never corrupt the others; an unreadable file is recomputed with a
    warning).

    Examples
    --------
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
    root = _root_seed(rng)
    _check_executor(executor)
    if max_pending is not None:
        max_pending = check_int("max_pending", max_pending, minimum=1)
    if not isinstance(progress, bool):
        raise ValueError(f"progress must be True or False, got {progress!r}")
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
        identity = {"fn": _fn_name(fn), "entropy": str(root.entropy),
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

    from tqdm.auto import tqdm

    bar = tqdm(total=n_tasks, initial=len(done), disable=not progress, unit="task",
               desc=f"sweep {getattr(fn, '__name__', 'fn')}")
    ex, owned = (None, False) if not todo else _resolve_executor(executor, len(todo))
    try:
        if ex is None:
            for flat in todo:
                finish(flat, *_run_task(fn, call_params(flat), _task_seed(root, flat)))
                bar.update()
        else:
            if isinstance(ex, cf.ProcessPoolExecutor):
                try:
                    pickle.dumps(fn)
                except Exception as exc:
                    raise ValueError(f"fn must be picklable (a module-level function) for "
                                     f"a process pool, got {fn!r}: {exc}") from None
            _drive(ex, todo, fn, call_params, root, finish, bar, max_pending)
    except BaseException:
        if owned:
            ex.shutdown(wait=False, cancel_futures=True)
            owned = False
        raise
    finally:
        bar.close()
        if owned:
            ex.shutdown(wait=True)
    return result


def _drive(ex, todo, fn, call_params, root, finish, bar, max_pending) -> None:
    """Submit with at most ``max_pending`` in flight; hand results over as they finish."""
    queue = iter(todo)
    pending = {}
    try:
        while True:
            while max_pending is None or len(pending) < max_pending:
                flat = next(queue, None)
                if flat is None:
                    break
                fut = ex.submit(_run_task, fn, call_params(flat), _task_seed(root, flat))
                pending[fut] = flat
            if not pending:
                return
            finished, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in finished:
                flat = pending.pop(fut)
                exc = fut.exception()
                if exc is None:
                    finish(flat, *fut.result())
                elif isinstance(exc, Exception) and not isinstance(exc, cf.BrokenExecutor):
                    head = "".join(traceback.format_exception_only(type(exc), exc)).strip()
                    finish(flat, False, (head, ""))  # e.g. the result did not unpickle
                else:
                    raise exc
                bar.update()
    finally:
        for fut in pending:
            fut.cancel()
