"""Parameter sweeps over any :class:`concurrent.futures.Executor`, with a resumable store.

- :mod:`.driver`: :func:`sweep` itself (grid, seeds, store, progress);
- :mod:`.executors`: which executor, per-task seeds, submission;
- :mod:`.store`: one pickle per finished task, written atomically;
- :mod:`.result`: :class:`SweepResult` and :class:`SweepTaskWarning`;
- :mod:`.labelled`: the result as xarray / pandas objects (``SweepResult.to_xarray``, ...);
- :mod:`.tasks`: example tasks (:func:`demo_task`);
- :mod:`.spec`: an executor named by a text (``"dask://HOST:PORT"``, ``"threads:4"``, ...);
- :mod:`.files`: atomic writes that never replace a non-regular file.

Re-exports the public names only.  May import: numpy, tqdm, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`.
"""

from .driver import sweep
from .files import NotARegularFileError
from .result import SweepResult, SweepTaskWarning
from .spec import EXECUTOR_SPECS, executor_from_spec
from .tasks import demo_task

__all__ = ["EXECUTOR_SPECS", "NotARegularFileError", "SweepResult", "SweepTaskWarning",
           "demo_task", "executor_from_spec", "sweep"]
