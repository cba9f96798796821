"""paper_checks: one check per item of Ay et al. (2008), a runner and the report.

``predinfo check`` (or ``python -m paper_checks``) judges every item at the paper's size
(``--quick``: reduced runs), prints a table and writes ``build/paper_checks/report.md``,
``results.json`` and ``figures/``.
"""

from .registry import REGISTRY, CheckContext, CheckResult, Outcome, Status, check
from .results import load_results, read_rows

__all__ = [
    "REGISTRY", "CheckContext", "CheckResult", "Outcome", "Status", "check", "load_results",
    "read_rows",
]
