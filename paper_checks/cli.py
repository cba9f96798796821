"""The ``predinfo`` command line.

``predinfo check`` judges at the paper's size (``--quick``: reduced sizes; ``--full`` is a
deprecated alias of the default) and exits 0 when no row is ``failed`` and every status
equals the committed baseline column of its mode (:mod:`paper_checks.baseline`), 1
otherwise (printing the differences), 2 on a usage error, an ``--out``, ``--only``,
``--baseline`` or ``--executor`` problem (found before any work) or a file-system error,
always as one line.

May import: the standard library, :mod:`predinfo_theory.sweeps.spec` and paper_checks'
:mod:`._cli_checks`, :mod:`.baseline`, :mod:`.paths`, :mod:`.report`, :mod:`.runner`,
:mod:`.mutations`, :mod:`.commands`.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path

from ._cli_checks import (
    check_baseline,
    check_report_dir,
    fs_error_line,
    parse_only,
    seed_type,
)


def _add_check(sub):
    from predinfo_theory.sweeps.spec import EXECUTOR_SPECS

    p = sub.add_parser("check", help="run the paper checks and write the report",
                       description="Run the paper checks at the paper's size (--quick: "
                       "reduced sizes), print a table and write report.md, results.json "
                       "and figures/.")
    size = p.add_mutually_exclusive_group()
    size.add_argument("--quick", action="store_true",
                      help="reduced sizes (a few minutes; what tests and the planted faults "
                      "use); default: the paper's size (600 000-step runs, every gain and "
                      "robot)")
    size.add_argument("--full", action="store_true",
                      help="deprecated: the paper's size is the default now")
    p.add_argument("--only", default=None,
                   help="comma-separated ids or prefixes, e.g. eq10,A.3")
    p.add_argument("--out", default="build/paper_checks", help="output directory")
    p.add_argument("--no-cache", action="store_true", help="recompute every check")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--seed", type=seed_type, default=20080329,
                   help="root seed of every check, an integer in [0, 2**63 - 1]")
    p.add_argument("--executor", default=None, metavar="SPEC",
                   help=f"where the checks' sweeps run: {EXECUTOR_SPECS}; default: local "
                   "processes at paper size, in-process with --quick (same numbers on "
                   "every executor)")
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


def _error(text: str) -> int:
    print(f"predinfo check: error: {text}", file=sys.stderr)
    return 2


def _cmd_check(args) -> int:
    if args.full:
        print("predinfo check: note: --full is deprecated; the paper's size is the default "
              "now (--quick for the reduced run)", file=sys.stderr)
    problem = check_report_dir(args.out)
    if problem:
        return _error(problem)
    if args.mutations:
        return _cmd_mutations(args)
    from . import baseline
    from .paths import BASELINE
    from .report import render_table
    from .runner import run_checks

    mode = "quick" if args.quick else "paper"
    try:
        only = parse_only(args.only)
        path = Path(args.baseline) if args.baseline is not None else BASELINE
        problem = check_baseline(path, update=args.update_baseline)
        if problem:
            return _error(problem)
        baseline.load(path)  # a malformed table is found before any work
        from predinfo_theory.sweeps.spec import executor_from_spec

        with contextlib.ExitStack() as stack:
            executor = (stack.enter_context(executor_from_spec(args.executor))
                        if args.executor is not None else None)
            rows = run_checks(mode=mode, only=only, out_dir=Path(args.out),
                              progress=not args.no_progress, use_cache=not args.no_cache,
                              seed=args.seed, executor=executor)
    except ValueError as exc:
        return _error(str(exc))
    except OSError as exc:  # a file-system error is exit 2; 1 means "a check failed"
        print(fs_error_line("predinfo check", exc), file=sys.stderr)
        return 2
    print(render_table(rows))
    from .registry import REGISTRY, unavailable
    from .runner import _matches

    for cid, why in sorted(unavailable([s for s in REGISTRY if _matches(s.id, only)
                                              and (mode == "paper" or s.cost == "quick")]).items()):
        print(f"{cid}: {why}")
    print(f"\nreport: {Path(args.out) / 'report.md'}")
    complete = only is None
    failed = [r.id for r in rows if r.status.value == "failed"]
    if failed:
        print(f"failed rows (the library is inconsistent): {', '.join(failed)}")
    try:
        if args.update_baseline:
            n = baseline.update(rows, mode, complete=complete, path=path)
            print(f"baseline ({mode}): {n} entr{'y' if n == 1 else 'ies'} changed in {path}")
            return 1 if failed else 0
        diffs = baseline.compare(rows, mode, complete=complete, path=path)
        print(baseline.render_differences(diffs, mode, path=path))
        # a mode whose findings were never recorded (a column of '-') has nothing to
        # differ from: the run says so, and only failed rows make it exit 1
        return 1 if failed or (diffs and baseline.recorded(mode, path)) else 0
    except ValueError as exc:
        return _error(str(exc))
    except OSError as exc:
        print(fs_error_line("predinfo check", exc), file=sys.stderr)
        return 2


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
