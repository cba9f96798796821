"""``predinfo figure fig2|fig3|fig4 [--quick]``: run the checks of one figure only.

At the paper's size by default (``--quick``: reduced sizes; ``--full``: deprecated alias of
the default).  Exit 0, 1 if a row failed, 2 on an ``--out`` or file-system problem (one
line).  May import: the standard library and paper_checks' :mod:`.._cli_checks`,
:mod:`..report`, :mod:`..runner`.
"""

from __future__ import annotations

import sys
from pathlib import Path

FIGURES = ("fig2", "fig3", "fig4")


def register(sub) -> None:
    p = sub.add_parser("figure", help="compute and draw one of the paper's figures",
                       description="Run the checks that reproduce one figure of the paper "
                       "and write its PNG files (and the report rows) under --out.")
    p.add_argument("name", choices=FIGURES, help="which figure")
    size = p.add_mutually_exclusive_group()
    size.add_argument("--quick", action="store_true", help="reduced sizes (default: the "
                      "paper's size)")
    size.add_argument("--full", action="store_true",
                      help="deprecated: the paper's size is the default now")
    p.add_argument("--out", default="build/paper_checks", help="output directory")
    p.add_argument("--no-cache", action="store_true", help="recompute")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_figure)


def _cmd_figure(args) -> int:
    from .._cli_checks import check_report_dir, fs_error_line
    from ..report import render_table
    from ..runner import run_checks

    if args.full:
        print("predinfo figure: note: --full is deprecated; the paper's size is the "
              "default now (--quick for the reduced run)", file=sys.stderr)
    problem = check_report_dir(args.out)
    if problem:
        print(f"predinfo figure: error: {problem}", file=sys.stderr)
        return 2
    out = Path(args.out)
    try:
        rows = run_checks(mode="quick" if args.quick else "paper", only=[args.name],
                          out_dir=out, progress=not args.no_progress,
                          use_cache=not args.no_cache)
    except ValueError as exc:
        print(f"predinfo figure: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(fs_error_line("predinfo figure", exc), file=sys.stderr)
        return 2
    print(render_table(rows))
    pngs = sorted({a for r in rows for a in r.artefacts if a.endswith(".png")})
    for a in pngs:
        print(f"figure: {out / a}")
    return 1 if any(r.status.value == "failed" for r in rows) else 0
