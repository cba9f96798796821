"""Parameter sweeps over any :class:`concurrent.futures.Executor`, with a resumable store.

- :mod:`.driver`: :func:`sweep` itself (grid, seeds, store, progress);
- :mod:`.executors`: which executor, per-task seeds, submission;
- :mod:`.store`: one pickle per finished task, written atomically;
- :mod:`.result`: :class:`SweepResult` and :class:`SweepTaskWarning`;
- :mod:`.tasks`: example tasks (:func:`demo_task`).

Re-exports the public names only.  May import: numpy, tqdm, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`.
"""

from .driver import sweep
from .result import SweepResult, SweepTaskWarning
from .tasks import demo_task

__all__ = ["SweepResult", "SweepTaskWarning", "demo_task", "sweep"]
