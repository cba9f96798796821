"""Parameter sweeps over any :class:`concurrent.futures.Executor`, with a resumable store.

- :mod:`.driver`: :func:`sweep` itself (grid, seeds, store, progress);
- :mod:`.executors`: which executor, per-task seeds, submission;
- :mod:`.store`: one pickle per finished task, written atomically;
- :mod:`.result`: :class:`SweepResult` and :class:`SweepTaskWarning`;
- :mod:`.labelled`: the result as xarray / pandas objects (``SweepResult.to_xarray``, ...);
- :mod:`.tasks`: example tasks (:func:`demo_task`);
- :mod:`.spec`: an executor named by a text (``"dask://HOST:PORT"``, ``"threads:4"``, ...:
  :func:`.spec.executor_from_spec`);
- :mod:`.files`: atomic writes that never replace a non-regular file
  (:func:`.files.atomic_write`, :class:`.files.NotARegularFileError`).

Re-exports the public names only.  May import: numpy, tqdm, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`.
"""

from .driver import sweep
from .result import SweepResult, SweepTaskWarning
from .tasks import demo_task

__all__ = ["SweepResult", "SweepTaskWarning", "demo_task", "sweep"]
