"""The ``predinfo`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ._cli_checks import check_out_dir, fs_error_line, seed_type


def _add_check(sub):
    p = sub.add_parser("check", help="run the paper checks and write the report",
                       description="Run the paper checks (fast ones by default), print a "
                       "table and write report.md, results.json and figures/.")
    p.add_argument("--full", action="store_true", help="also run the paper-sized checks")
    p.add_argument("--only", default="", help="comma-separated ids or prefixes, e.g. eq10,A.3")
    p.add_argument("--out", default="build/paper_checks", help="output directory")
    p.add_argument("--no-cache", action="store_true", help="recompute every check")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--seed", type=seed_type, default=20080329,
                   help="root seed of every check, an integer in [0, 2**63 - 1]")
    p.set_defaults(func=_cmd_check)


def _cmd_check(args) -> int:
    from .report import render_table
    from .runner import run_checks

    only = [s for s in args.only.split(",") if s.strip()] or None
    problem = check_out_dir(args.out)
    if problem:
        print(f"predinfo check: error: {problem}", file=sys.stderr)
        return 2
    try:
        rows = run_checks(full=args.full, only=only, out_dir=Path(args.out),
                          progress=not args.no_progress, use_cache=not args.no_cache,
                          seed=args.seed)
    except ValueError as exc:
        print(f"predinfo check: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # a file-system error is exit 2; 1 means "a check failed"
        print(fs_error_line("predinfo check", exc), file=sys.stderr)
        return 2
    print(render_table(rows))
    print(f"\nreport: {Path(args.out) / 'report.md'}")
    return 1 if any(r.status.value == "failed" for r in rows) else 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="predinfo",
        description="Verified mathematics of Ay et al. (2008), predictive information "
        "and explorative behavior of autonomous robots.")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_check(sub)
    for register in _extra_commands():
        register(sub)
    return parser


def _extra_commands():
    """``register(subparsers)`` of every module in :mod:`paper_checks.commands`."""
    import importlib
    import pkgutil

    from . import commands

    for mod in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if not mod.name.startswith("_"):
            yield importlib.import_module(f"{commands.__name__}.{mod.name}").register


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
