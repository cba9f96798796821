"""Where paper_checks lives and writes: the repository root and the default output directory.

A leaf module (imports nothing from paper_checks), so that :mod:`paper_checks.registry`,
:mod:`paper_checks.cache` and :mod:`paper_checks.runner` can all use it without importing
each other.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["ROOT", "DEFAULT_OUT", "BASELINE"]

#: the repository root (the directory holding ``predinfo_theory/`` and ``paper_checks/``)
ROOT = Path(__file__).resolve().parent.parent

#: where ``predinfo check`` writes report.md, results.json, figures/ and cache/ by default
DEFAULT_OUT = Path("build/paper_checks")

#: the committed table of expected statuses (findings), see :mod:`paper_checks.baseline`
BASELINE = Path(__file__).resolve().parent / "baseline.tsv"
