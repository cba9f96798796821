"""``predinfo figure fig2|fig3|fig4 [--full]``: run the checks of one figure only."""

from __future__ import annotations

from pathlib import Path

FIGURES = ("fig2", "fig3", "fig4")


def register(sub) -> None:
    p = sub.add_parser("figure", help="compute and draw one of the paper's figures",
                       description="Run the checks that reproduce one figure of the paper "
                       "and write its PNG files (and the report rows) under --out.")
    p.add_argument("name", choices=FIGURES, help="which figure")
    p.add_argument("--full", action="store_true", help="paper-sized runs (slow)")
    p.add_argument("--out", default="build/paper_checks", help="output directory")
    p.add_argument("--no-cache", action="store_true", help="recompute")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_figure)


def _cmd_figure(args) -> int:
    from ..report import render_table
    from ..runner import run_checks

    out = Path(args.out)
    rows = run_checks(full=args.full, only=[args.name], out_dir=out,
                      progress=not args.no_progress, use_cache=not args.no_cache)
    print(render_table(rows))
    pngs = sorted({a for r in rows for a in r.artefacts if a.endswith(".png")})
    for a in pngs:
        print(f"figure: {out / a}")
    return 1 if any(r.status.value == "failed" for r in rows) else 0
