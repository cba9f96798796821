"""Write the documentation page of the latest ``predinfo check`` report.

The page formats ``results.json`` (it computes nothing, like the report itself): which run
it shows (mode, complete or partial, when), the status legend
(:data:`paper_checks.registry.LEGEND`, the one place the statuses are defined), the summary, one
table row per check and the figures the checks wrote.

Where the report comes from: ``$PREDINFO_DOCS_REPORT`` (a directory holding
``results.json``) if set; else ``build/paper_checks/`` if a run already wrote it there
(``predinfo check`` or ``predinfo check --quick``); else the quick checks are run into
``build/paper_checks/`` with their cache, under a lock so that parallel callers run them
once.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import fcntl
import json
import os
import re
import shutil
import string
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = ROOT / "build" / "paper_checks"

#: what each kind of row is about (the registry's KINDS)
KIND_LEGEND = {
    "equation": "a numbered equation of the paper (or a line of an appendix derivation)",
    "claim": "a statement of the text, e.g. the 30 bins of Sec. 4.2 or the learning "
             "rule's vicinity to the MI maximum in Sec. 5",
    "figure": "a figure of the paper, reproduced by measurement",
    "extension": "beyond the paper: a check of something the paper does not state "
                 "(not counted among its items)",
}

_PUNCT = re.compile("([" + re.escape(string.punctuation) + "])")


def md(text) -> str:
    """Text as inert Markdown: one line, every ASCII punctuation backslash-escaped."""
    return _PUNCT.sub(r"\\\1", " ".join(str(text).split()))


def _rst_inline(text: str) -> str:
    """The registry's reST inline markup as Markdown (roles and ``literals`` -> `code`)."""
    text = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", text)
    return re.sub(r"``([^`]+)``", r"`\1`", text).replace("|", "\\|")


def status_legend() -> dict[str, str]:
    """``{status: meaning}`` from :data:`paper_checks.registry.LEGEND` (the one definition)."""
    from paper_checks.registry import LEGEND, Status

    return {s.value: LEGEND[s] for s in Status}


@contextlib.contextmanager
def _lock(path: Path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def locate() -> tuple[Path, str]:
    """The directory of the report to show, and how it was obtained."""
    env = os.environ.get("PREDINFO_DOCS_REPORT")
    if env:
        return Path(env), f"the report in `$PREDINFO_DOCS_REPORT` ({md(env)})"
    with _lock(DEFAULT / ".docs.lock"):
        if (DEFAULT / "results.json").exists():
            return DEFAULT, "the last run written to `build/paper_checks/`"
        from paper_checks.runner import run_checks

        run_checks(mode="quick", out_dir=DEFAULT, progress=False, use_cache=True)
    return DEFAULT, "the quick checks, run by the documentation build into `build/paper_checks/`"


def _legend_rows(legend: dict[str, str], counts: dict[str, int]) -> list[str]:
    out = ["| status | rows | meaning |", "|---|---|---|"]
    out += [f"| **{md(s)}** | {counts.get(s, 0)} | {_rst_inline(d)} |"
            for s, d in legend.items()]
    return out


def render(doc: dict, *, origin: str, when: str) -> str:
    from collections import Counter

    rows = doc["checks"]
    counts = Counter(r["status"] for r in rows)
    legend = status_legend()
    out = ["(report)=", "# The latest paper-check report", "",
           f"This page shows {origin}: mode **{md(doc['mode'])}**, "
           f"{'complete' if doc.get('complete', True) else '**partial** (interrupted run)'}"
           f", written {when}, {len(rows)} rows.  Regenerate it with `predinfo check` "
           "(at the paper's size) or `predinfo check --quick` (reduced runs) "
           "and rebuild the documentation.  How the rows are obtained: {ref}`checks`.",
           "", f"Paper: {md(doc.get('paper', ''))}; equation numbers: {{ref}}`paper`.", ""]
    skipped = doc.get("skipped_paper_checks", doc.get("skipped_full_checks"))
    if skipped:
        out += [f"Checks run only at the paper's size (not with `--quick`): "
                f"{md(', '.join(skipped))}.",
                ""]
    out += ["(status-legend)=", "## Status legend", ""]
    out += _legend_rows(legend, counts)
    out += ["", "Kinds of row:", ""]
    out += [f"- **{k}**: {md(v)}" for k, v in KIND_LEGEND.items()]
    out += ["", "## Rows", "",
            "| id | paper | kind | status | claim (as printed) | derived / measured | "
            "tolerance | source |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| " + " | ".join([
            f"`{r['id']}`", md(r["paper_ref"]), md(r["kind"]), f"**{md(r['status'])}**",
            md(r["claim"]), md(r["observed"]), md(r["tolerance"]), f"`{r['source']}`"])
            + " |")
    out += ["", "## Figures", ""]
    for r in rows:
        for a in r.get("artefacts", ()):
            if a.endswith(".png"):
                out += [f"### `{r['id']}` ({md(r['status'])})", "", md(r["message"]), "",
                        f"![{md(r['id'])}]({a})", ""]
    return "\n".join(out) + "\n"


def write(page_dir: Path) -> Path:
    """Write ``page_dir/index.md`` and copy the report's figures next to it."""
    src, origin = locate()
    results = src / "results.json"
    doc = json.loads(results.read_text())
    when = _dt.datetime.fromtimestamp(results.stat().st_mtime, _dt.timezone.utc)
    page_dir.mkdir(parents=True, exist_ok=True)
    figs = page_dir / "figures"
    if figs.exists():
        shutil.rmtree(figs)
    figs.mkdir()
    for r in doc["checks"]:
        for a in r.get("artefacts", ()):
            if a.endswith(".png") and (src / a).exists():
                (figs / Path(a).name).write_bytes((src / a).read_bytes())
    for r in doc["checks"]:  # a figure the run did not leave behind is not linked
        r["artefacts"] = [f"figures/{Path(a).name}" for a in r.get("artefacts", ())
                          if a.endswith(".png") and (figs / Path(a).name).exists()]
    text = render(doc, origin=origin, when=when.strftime("%Y-%m-%d %H:%M UTC"))
    page = page_dir / "index.md"
    if not page.exists() or page.read_text() != text:
        page.write_text(text)
    return page
