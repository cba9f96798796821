"""The one progress bar of the long calls (``map_statistics``, ``arena.run``, ``learn_map``,
``learn_arena``, ``sweep``): a tqdm bar on stderr that appears only once a call has run for
:data:`DELAY` seconds, so short calls stay silent; ``progress=False`` turns it off.

May import: tqdm (imported on first use), ipywidgets (only to test whether it is installed).
"""

from __future__ import annotations

#: seconds a call runs before its bar appears
DELAY = 3.0


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def close(self) -> None:
        pass


def progress_bar(progress: bool, total: int, desc: str, *, unit: str = "step",
                 delay: float = DELAY):
    """A tqdm bar over ``total`` units (shown after ``delay`` s) or a do-nothing bar.

    ``progress`` must be a bool (``ValueError`` otherwise).
    """
    if not isinstance(progress, bool):
        raise ValueError(f"progress must be True or False, got {progress!r}")
    if not progress:
        return _NoBar()
    return _tqdm()(total=total, desc=desc, unit=unit, leave=False, delay=delay)


def _tqdm():
    """tqdm's notebook bar where ipywidgets can draw it, else the text bar (tqdm.auto
    without ipywidgets warns ``TqdmWarning: IProgress not found`` in every notebook)."""
    try:
        import ipywidgets  # noqa: F401
    except ImportError:
        from tqdm.std import tqdm
    else:
        from tqdm.auto import tqdm
    return tqdm
