"""Format check results as a table for the terminal and as ``report.md``.

Nothing here computes: every number shown comes from exactly one CheckResult, and every
row names its source file.

May import: the standard library, :mod:`paper_checks.registry`.
"""

from __future__ import annotations

from collections import Counter

from .registry import LEGEND, CheckResult, Status

ORDER = [s.value for s in Status]


def summary(rows: list[CheckResult]) -> dict[str, int]:
    """Rows per status (every status its own count: ``definition`` and ``extraction`` are
    not ``verified``), in the order of :class:`Status`, zero counts left out."""
    c = Counter(r.status.value for r in rows)
    return {s: c[s] for s in ORDER if c[s]}


def split_summary(rows: list[CheckResult]) -> tuple[dict[str, int], dict[str, int]]:
    """:func:`summary` of the paper's rows and of the ``extension`` rows, apart."""
    paper = [r for r in rows if r.kind != "extension"]
    ext = [r for r in rows if r.kind == "extension"]
    return summary(paper), summary(ext)


def _counts(s: dict[str, int], bold: bool = False) -> str:
    b = "**" if bold else ""
    return ", ".join(f"{k} {b}{v}{b}" for k, v in s.items()) or "none"


def summary_line(rows: list[CheckResult], bold: bool = False) -> str:
    """``paper's items (N rows): ...; extensions (M rows): ...``."""
    paper, ext = split_summary(rows)
    text = f"paper's items ({sum(paper.values())} rows): {_counts(paper, bold)}"
    if ext:
        text += f"; extensions beyond the paper ({sum(ext.values())} rows): {_counts(ext, bold)}"
    return text


def legend_markdown() -> list[str]:
    """The status legend as markdown lines (also pasted into the README)."""
    out = ["| status | meaning |", "|---|---|"]
    out += [f"| `{s.value}` | {text} |" for s, text in LEGEND.items()]
    return out


def _cell(text: str, width: int | None = None) -> str:
    t = " ".join(str(text).split()).replace("|", "\\|")
    if width and len(t) > width:
        t = t[: width - 1] + "…"
    return t


def render_table(rows: list[CheckResult], width: int = 60) -> str:
    """A plain-text table for the terminal."""
    w_id = max([len(r.id) for r in rows] + [2])
    w_st = max([len(r.status.value) for r in rows] + [6])
    lines = [f"{'id':<{w_id}}  {'status':<{w_st}}  observed", "-" * (w_id + w_st + 14)]
    for r in rows:
        obs = r.observed or r.message
        lines.append(f"{r.id:<{w_id}}  {r.status.value:<{w_st}}  {_cell(obs, width)}")
    lines.append("")
    lines.append("summary: " + summary_line(rows))
    return "\n".join(lines)


#: how the report's header names each mode
MODE_TEXT = {"paper": "paper size (`predinfo check`: the paper's 600 000-step runs, every "
                      "gain and robot)",
             "quick": "quick (`predinfo check --quick`: reduced sizes; the verdicts of the "
                      "paper size are those of `predinfo check`)"}


def _duration(seconds: float) -> str:
    m, s = divmod(int(round(seconds)), 60)
    return f"{m} min {s:02d} s" if m else f"{seconds:.1f} s"


def render_markdown(rows: list[CheckResult], *, mode: str | None = None,
                    partial: bool = False, skipped: list[str] | None = None,
                    mutations: dict | None = None, seconds: float | None = None,
                    full: bool | None = None, unavailable: dict | None = None) -> str:
    """The report for people: summary, one table row per check, then details.

    ``mode`` is ``"paper"`` or ``"quick"`` (``full``: its old boolean form);
    ``seconds`` the run's wall time, shown in the header; ``mutations`` the score of the
    planted-fault suite (``{"caught", "planted", "missed"}``, from ``predinfo check
    --mutations``), shown under the summary when given; ``unavailable`` ``{id: reason}``
    the checks not run for a missing optional dependency.
    """
    from .registry import mode_of

    mode = mode_of(mode) if mode is not None else ("quick" if full is False else "paper")
    out = ["# Paper checks: Ay et al. (2008), Eur. Phys. J. B 63, 329", ""]
    if partial:
        out += ["> **Partial report**: the run is still going or was interrupted.", ""]
    took = "" if seconds is None else (
        f" Wall time of this run: **{_duration(seconds)}**"
        f"{' so far' if partial else ''} (rows from the cache count their first run's "
        "seconds below, not this time).")
    out.append(f"Mode: **{MODE_TEXT[mode]}**.{took} Rows of the "
               + summary_line(rows, bold=True) + ".")
    out += ["", "Statuses: every status but `failed` is a finding about the paper; `failed` "
            "means the library contradicts itself. Rows of kind `extension` go beyond the "
            "paper and are counted apart.", ""]
    if mutations is not None:
        missed = mutations.get("missed") or []
        out += [f"Planted faults (`predinfo check --mutations`): **{mutations['caught']}/"
                f"{mutations['planted']} caught**"
                + (f"; missed: {', '.join(missed)}." if missed else "."), ""]
    out += legend_markdown()
    if skipped:
        out += ["", f"Checks run only at paper size (not with `--quick`): "
                f"{', '.join(skipped)}."]
    if unavailable:
        out += ["", "Checks not run here (an optional dependency is missing): "
                + "; ".join(f"`{k}` ({v})" for k, v in sorted(unavailable.items())) + "."]
    out += ["", "| id | paper | kind | status | claim (as printed) | derived / measured | "
            "tolerance | source |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| " + " | ".join([
            f"`{r.id}`", _cell(r.paper_ref), r.kind, f"**{r.status.value}**",
            _cell(r.claim, 160), _cell(r.observed, 200), _cell(r.tolerance, 80),
            f"`{r.source}`"]) + " |")
    out += ["", "## Details", ""]
    for r in rows:
        out.append(f"### `{r.id}` — {r.status.value}")
        out.append("")
        out.append(f"*{r.paper_ref}* · {r.kind} · {r.cost} · `{r.source}` · {r.seconds:.2f} s")
        out.append("")
        if r.claim:
            out.append(f"- **Printed:** {_cell(r.claim)}")
        if r.observed:
            out.append(f"- **Derived / measured:** {_cell(r.observed)}")
        if r.tolerance:
            out.append(f"- **Tolerance / validity:** {_cell(r.tolerance)}")
        if r.message:
            if r.status is Status.FAILED:
                out += ["", "```", r.message.rstrip(), "```"]
            else:
                out.append(f"- {r.message.strip()}")
        for a in r.artefacts:
            if a.endswith(".png"):
                out += ["", f"![{r.id}]({a})"]
            else:
                out.append(f"- artefact: `{a}`")
        out.append("")
    return "\n".join(out)
