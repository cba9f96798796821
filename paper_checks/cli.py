"""The ``predinfo`` command line.

``predinfo check`` exits 0 when no row is ``failed`` and every status equals the committed
baseline (:mod:`paper_checks.baseline`), 1 otherwise (printing the differences), 2 on a
usage error, an ``--out`` problem (found before any work) or a file-system error.
"""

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
    p.add_argument("--baseline", default=None, metavar="FILE.tsv",
                   help="the committed findings to compare with (default: "
                   "paper_checks/baseline.tsv)")
    p.add_argument("--update-baseline", action="store_true",
                   help="write the statuses of this run into the baseline (the column of "
                   "this mode) instead of failing on differences; review with git diff")
    p.add_argument("--mutations", action="store_true",
                   help="instead of the report, plant the curated faults of "
                        "paper_checks.mutations and print the score (caught/planted)")
    p.set_defaults(func=_cmd_check)


def _cmd_mutations(args) -> int:
    from .mutations import run_suite, write_score

    suite = run_suite()
    print(suite.summary())
    print(f"\nscore: {write_score(suite, Path(args.out))}")
    return 0 if suite.caught == suite.planted else 1


def _cmd_check(args) -> int:
    if args.mutations:
        return _cmd_mutations(args)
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
    from . import baseline
    from .paths import BASELINE

    print(render_table(rows))
    print(f"\nreport: {Path(args.out) / 'report.md'}")
    mode = "full" if args.full else "fast"
    path = Path(args.baseline) if args.baseline else BASELINE
    complete = only is None
    failed = [r.id for r in rows if r.status.value == "failed"]
    if failed:
        print(f"failed rows (the library is inconsistent): {', '.join(failed)}")
    if args.update_baseline:
        n = baseline.update(rows, mode, complete=complete, path=path)
        print(f"baseline ({mode}): {n} entr{'y' if n == 1 else 'ies'} changed in {path}")
        return 1 if failed else 0
    diffs = baseline.compare(rows, mode, complete=complete, path=path)
    print(baseline.render_differences(diffs, mode, path=path))
    # a mode whose findings were never recorded (a column of '-') has nothing to differ
    # from: the run says so, and only failed rows make it exit 1
    return 1 if failed or (diffs and baseline.recorded(mode, path)) else 0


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
