"""The committed findings: the expected status of every row of the report, per mode.

``paper_checks/baseline.tsv`` has one line per row id: ``id <TAB> quick <TAB> paper``, the
status expected with ``predinfo check --quick`` and at paper size (``predinfo check``; ``-``
where the row does not run in that mode).  ``predinfo check`` compares every row it ran
with it and exits non-zero on any difference, so that changing a finding is a reviewed edit
of that table: edit the file by hand, or run ``predinfo check --update-baseline``
(``--quick`` for the quick column) and review ``git diff paper_checks/baseline.tsv``.
A file with the old header (``fast``, ``full``) is still read.

May import: the standard library, :mod:`paper_checks.paths`, :mod:`paper_checks.cache`,
:mod:`paper_checks.registry`, :mod:`paper_checks.runner` (``sort_key``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from pathlib import Path

from .paths import BASELINE

__all__ = ["Difference", "load", "recorded", "compare", "update", "render_differences"]

#: the columns, in file order (the old names ``fast``, ``full`` are read as these)
MODES = ("quick", "paper")
HEADER = "# id\tquick\tpaper  (expected status per mode; '-': not run in that mode)"


def _mode(mode: str) -> str:
    from .registry import mode_of

    return mode_of(mode)


@dataclasses.dataclass(frozen=True)
class Difference:
    """A row whose status is not the committed one (``None``: no row / no entry)."""

    id: str
    expected: str | None
    got: str | None

    def __str__(self) -> str:
        if self.expected is None:
            return f"{self.id}: new row ({self.got}), not in the baseline"
        if self.got is None:
            return f"{self.id}: expected {self.expected}, but no such row ran"
        return f"{self.id}: expected {self.expected}, got {self.got}"


def _unavailable_ids() -> set[str]:
    """Ids of the registered checks whose optional dependencies do not import here."""
    from .registry import unavailable

    return set(unavailable())


def load(path: Path | str = BASELINE) -> dict[str, dict[str, str]]:
    """``{id: {"quick": status or "-", "paper": status or "-"}}`` from the table at
    ``path`` (empty if the file does not exist).

    Raises
    ------
    ValueError
        If ``path`` is not a regular file or not a baseline table (naming the line).
    """
    path = Path(path)
    out: dict[str, dict[str, str]] = {}
    if not path.exists():
        return out
    if not path.is_file():
        raise ValueError(f"baseline {str(path)!r} is not a regular file")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ValueError(f"baseline {str(path)!r} is not UTF-8 text") from None
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split("\t")
        if len(parts) != 3:
            raise ValueError(f"baseline {path}:{n}: expected 'id<TAB>quick<TAB>paper', "
                             f"got {line!r}")
        out[parts[0]] = dict(zip(MODES, (p.strip() for p in parts[1:]), strict=True))
    return out


def recorded(mode: str, path: Path | str = BASELINE) -> bool:
    """Whether the baseline holds any status for ``mode`` (a column of only ``-`` does not)."""
    mode = _mode(mode)
    return any(e.get(mode, "-") != "-" for e in load(path).values())


def compare(rows: Iterable, mode: str, *, complete: bool,
            path: Path | str = BASELINE) -> list[Difference]:
    """The differences between the statuses of ``rows`` (CheckResults run in ``mode``) and
    the baseline.  With ``complete`` (every check of the mode ran, no ``--only``), an entry
    expected in this mode but absent from ``rows`` is a difference too, unless its check
    was skipped for a missing optional dependency (``requires``)."""
    mode = _mode(mode)
    base = load(path)
    diffs, seen = [], set()
    for r in rows:
        seen.add(r.id)
        want = base.get(r.id, {}).get(mode)
        got = r.status.value
        if want in (None, "-"):
            diffs.append(Difference(r.id, None, got))
        elif want != got:
            diffs.append(Difference(r.id, want, got))
    if complete:
        absent = _unavailable_ids()  # not run for a missing optional dependency
        diffs += [Difference(i, e[mode], None) for i, e in base.items()
                  if e[mode] != "-" and i not in seen and i not in absent]
    return diffs


def update(rows: Iterable, mode: str, *, complete: bool, path: Path | str = BASELINE) -> int:
    """Write the statuses of ``rows`` into the ``mode`` column of the baseline; with
    ``complete``, entries of that mode that did not run become ``-`` (and rows in neither
    mode are dropped).  Returns the number of entries changed."""
    mode = _mode(mode)
    base = load(path)
    before = {k: dict(v) for k, v in base.items()}
    ran = {r.id: r.status.value for r in rows}
    for i, st in ran.items():
        base.setdefault(i, {"quick": "-", "paper": "-"})[mode] = st
    if complete:
        absent = _unavailable_ids()  # a missing optional dependency keeps its entry
        for i, e in base.items():
            if i not in ran and i not in absent:
                e[mode] = "-"
        base = {i: e for i, e in base.items() if any(v != "-" for v in e.values())}
    from .runner import sort_key

    lines = [HEADER] + [f"{i}\t{e['quick']}\t{e['paper']}"
                        for i, e in sorted(base.items(), key=lambda kv: sort_key(kv[0]))]
    from .cache import atomic_write_bytes

    atomic_write_bytes(Path(path), ("\n".join(lines) + "\n").encode())
    keys = set(before) | set(base)
    return sum(before.get(k) != base.get(k) for k in keys)


def render_differences(diffs: list[Difference], mode: str, *,
                       path: Path | str = BASELINE) -> str:
    """Text for the terminal: one line per difference, and how to accept them."""
    mode = _mode(mode)
    flag = " --quick" if mode == "quick" else ""
    if not diffs:
        return f"baseline ({mode}): every status as committed"
    if not recorded(mode, path):
        return (f"baseline ({mode}): no {mode}-mode findings recorded in {Path(path).name} "
                f"yet ({len(diffs)} rows unreviewed); record them with predinfo check{flag} "
                "--update-baseline and review the diff")
    lines = [f"baseline ({mode}): {len(diffs)} status(es) differ from "
             f"{Path(path).name}:"]
    lines += [f"  {d}" for d in diffs]
    lines.append(f"  (a changed finding is a reviewed edit: predinfo check{flag} "
                 "--update-baseline, then git diff)")
    return "\n".join(lines)
