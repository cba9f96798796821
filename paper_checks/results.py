"""Read the report's ``results.json`` back: as rows, or as one labelled table.

``predinfo check`` writes ``results.json`` (``{"checks": [{id, paper_ref, kind, cost,
status, claim, observed, tolerance, message, artefacts, source, values, seconds}, ...]}``).
:func:`load_results` turns it into a :class:`pandas.DataFrame` with one row per check
(pandas is imported only when it is called: ``pip install "predinfo_theory[pandas]"``).

May import: the standard library, pandas (inside :func:`load_results`),
:mod:`paper_checks.registry`.
"""

from __future__ import annotations

import json
from pathlib import Path

from .registry import CheckResult

__all__ = ["load_results", "read_rows"]

DEFAULT = Path("build/paper_checks/results.json")


def read_rows(path: str | Path = DEFAULT) -> list[CheckResult]:
    """The rows of a ``results.json`` file as :class:`~paper_checks.CheckResult` objects.

    Parameters
    ----------
    path : str or Path, optional
        The file, or the report directory holding it (default
        ``build/paper_checks/results.json``).

    Returns
    -------
    list of CheckResult
        In the file's order (paper order).
    """
    return [CheckResult.from_json(d) for d in _load(path)["checks"]]


def load_results(path: str | Path = DEFAULT):
    """The checks of a ``results.json`` file as a pandas DataFrame, one row per check.

    Parameters
    ----------
    path : str or Path, optional
        As for :func:`read_rows`: the file or its report directory.

    Returns
    -------
    pandas.DataFrame
        Indexed by check ``id``; columns ``paper_ref``, ``kind``, ``cost``, ``status``
        (a categorical in the order of :class:`~paper_checks.Status`), ``claim``,
        ``observed``, ``tolerance``, ``message``, ``artefacts`` (list), ``source``,
        ``seconds`` and ``values`` (dict of the check's key numbers).  The run's mode
        (``"paper"`` or ``"quick"``), completeness and wall time (``"wall_seconds"``) are in
        ``df.attrs``.

    Raises
    ------
    ValueError
        If ``path`` holds no ``checks`` list.

    Examples
    --------
    >>> df = load_results("build/paper_checks")              # doctest: +SKIP
    >>> df.status.value_counts()                             # doctest: +SKIP
    >>> df[df.status == "erratum"][["claim", "observed"]]    # doctest: +SKIP
    """
    import pandas as pd

    from .registry import Status

    doc = _load(path)
    df = pd.DataFrame.from_records(doc["checks"])
    if df.empty:
        df = pd.DataFrame(columns=["id", "status"])
    df["status"] = pd.Categorical(df["status"], categories=[s.value for s in Status])
    df = df.set_index("id")
    df.attrs.update({k: doc[k] for k in ("mode", "complete", "paper", "wall_seconds")
                     if k in doc})
    return df


def _load(path: str | Path) -> dict:
    path = Path(path)
    if path.is_dir():
        path = path / "results.json"
    doc = json.loads(path.read_text())
    if not isinstance(doc, dict) or not isinstance(doc.get("checks"), list):
        raise ValueError(f"path must be a results.json with a 'checks' list, got {str(path)!r}")
    return doc
