"""``predinfo sweep``: run a named task over a parameter grid, locally or on Dask.

Example::

    predinfo sweep --task map_mi --grid c=0.5:1.5:11 --grid sigma=0.06 --seeds 4 \\
        --executor local --workers 2 --store build/sweeps --out build/map_mi.json

``--grid NAME=SPEC`` (repeatable): ``a:b:n`` is ``n`` evenly spaced values from ``a`` to
``b`` (both included), ``v1,v2,...`` a list, ``v`` one value; values are ints, floats or
strings.  ``--seeds N`` adds a replicate axis ``seed = 0..N-1``.  The tasks are
module-level functions below, so that process and Dask workers can unpickle them.  The
``--out`` file is written atomically and never over a path that is not a regular file.

May import: the standard library, numpy, predinfo_theory (:mod:`predinfo_theory.sweeps`)
and paper_checks' :mod:`.._cli_checks`, :mod:`..cache`.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def task_map_mi(c, sigma=0.06, n_steps=100_000, bins=30, burn_in=1000, restart_every=None,
                rng=None) -> float:
    """Binned one-step MI I(X_{t+1}; X_t) in bits of the simulated tanh map (eqs 6-8, 16).

    ``n_steps`` steps of x_{t+1} = tanh(c x_t) + sigma xi after ``burn_in``, 30 bins on
    [-1, 1] with clamping by default (the paper's Fig. 3 measurement).
    """
    import predinfo_theory as pt

    x = pt.simulate_map(c, sigma, n_steps, burn_in=burn_in, restart_every=restart_every,
                        rng=rng)
    est = pt.StreamingBinnedMI(bins=bins, value_range=(-1.0, 1.0)).update(x.reshape(n_steps, -1))
    return float(est.estimate().ravel()[0])


def task_exact_mi(c, sigma=0.06, rng=None) -> float:
    """Exact stationary I(X_{t+1}; X_t) in bits (transfer operator); ``rng`` is unused."""
    import predinfo_theory as pt

    return float(pt.exact_mutual_information(c, sigma))


def task_demo(c, sigma=1.0, n_steps=1000, rng=None) -> float:
    """Sample variance of the linear channel x_{t+1} = c x_t + xi (compare sigma²/(1-c²))."""
    from predinfo_theory.sweeps import demo_task

    return demo_task(c, sigma, n_steps, rng=rng)


TASKS = {"map_mi": task_map_mi, "exact_mi": task_exact_mi, "demo": task_demo}


def register(sub) -> None:
    lines = [f"  {name}: {fn.__doc__.splitlines()[0]}" for name, fn in TASKS.items()]
    p = sub.add_parser(
        "sweep", help="run a named task over a parameter grid (local processes or Dask)",
        description="Map a named task over the Cartesian product of --grid axes, with a "
        "deterministic random stream per grid position, and write coords and values as "
        "JSON.  Tasks:\n" + "\n".join(lines),
        epilog="Example: predinfo sweep --task map_mi --grid c=0.5:1.5:11 --grid "
        "sigma=0.06 --seeds 4 --store build/sweeps --out build/map_mi.json",
        formatter_class=_raw())
    p.add_argument("--task", required=True, choices=sorted(TASKS), help="what to compute")
    p.add_argument("--grid", action="append", default=[], metavar="NAME=SPEC",
                   help="an axis: a:b:n (n points from a to b), v1,v2,... or v; repeatable")
    p.add_argument("--seeds", type=int, default=None, metavar="N",
                   help="add a replicate axis seed=0..N-1")
    p.add_argument("--executor", default="local", metavar="SPEC",
                   help="local processes (default), serial (in-process), N processes, "
                   "threads[:N], dask (a LocalCluster) or dask://HOST:PORT (a running "
                   "scheduler)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler address (tcp://...); default: start a LocalCluster")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local processes (default: all cores) or LocalCluster workers (default: 2)")
    p.add_argument("--store", default=None, metavar="DIR",
                   help="resumable store: finished tasks are kept, a rerun resumes")
    p.add_argument("--out", default=None, metavar="FILE.json", help="write the results here")
    p.add_argument("--root-seed", type=_seed_type(), default=20080329,
                   help="root seed of the sweep, an integer in [0, 2**63 - 1]")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_sweep)


def _seed_type():
    from .._cli_checks import seed_type

    return seed_type


def _raw():
    import argparse

    return argparse.RawDescriptionHelpFormatter


def _value(text: str):
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def parse_axis(spec: str) -> tuple[str, list]:
    """``"c=0.5:1.5:11"`` -> ``("c", [0.5, 0.6, ..., 1.5])``; ValueError on a bad spec."""
    import numpy as np

    name, eq, body = spec.partition("=")
    name = name.strip()
    if not eq or not name.isidentifier() or not body.strip():
        raise ValueError(f"--grid must look like NAME=a:b:n, NAME=v1,v2 or NAME=v, got {spec!r}")
    if ":" in body:
        parts = body.split(":")
        if len(parts) != 3:
            raise ValueError(f"--grid range must be a:b:n, got {spec!r}")
        a, b, n = (_value(s.strip()) for s in parts)
        if not all(isinstance(v, (int, float)) for v in (a, b)) or not isinstance(n, int) \
                or n < 1 or not all(np.isfinite([a, b])):
            raise ValueError(f"--grid range a:b:n needs finite numbers a, b and an int "
                             f"n >= 1, got {spec!r}")
        vals = np.linspace(a, b, n).tolist() if n > 1 else [a]
        if isinstance(a, int) and isinstance(b, int) and all(float(v).is_integer()
                                                              for v in vals):
            vals = [int(v) for v in vals]
        return name, vals
    return name, [_value(s.strip()) for s in body.split(",")]


def _fmt(v) -> str:
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def render(result, max_rows: int = 40) -> str:
    """A short text table: one row per task, parameters then values."""
    try:
        cols = {k: a.reshape(-1, *a.shape[result.values.ndim:])
                for k, a in result.stack().items()}
    except ValueError:
        cols = {"value": [repr(v) for v in result.values.flat]}
    head = [*result.axes, *cols]
    rows = []
    for flat in range(result.values.size):
        p = result.params(flat)
        vals = []
        for c in cols.values():
            v = c[flat]
            vals.append(_fmt(float(v)) if getattr(v, "ndim", 1) == 0 else str(v))
        rows.append([_fmt(p[a]) for a in result.axes] + vals)
    shown = rows[:max_rows]
    widths = [max(len(h), *(len(r[i]) for r in shown)) for i, h in enumerate(head)]
    lines = ["  ".join(h.rjust(w) for h, w in zip(head, widths, strict=True))]
    lines += ["  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in shown]
    if len(rows) > max_rows:
        lines.append(f"... {len(rows) - max_rows} more rows (see --out)")
    return "\n".join(lines)


def _cmd_sweep(args) -> int:
    from predinfo_theory.sweeps import sweep

    from .._cli_checks import check_out_dir, check_out_file, fs_error_line
    from ..cache import atomic_write_bytes

    try:
        grid = dict(parse_axis(s) for s in args.grid)
        if len(grid) != len(args.grid):
            raise ValueError("--grid names an axis twice")
        if args.seeds is not None:
            if args.seeds < 1 or "seed" in grid:
                raise ValueError(f"--seeds must be >= 1 and not repeat a 'seed' axis, "
                                 f"got {args.seeds}")
            grid["seed"] = list(range(args.seeds))
        if args.workers is not None and args.workers < 1:
            raise ValueError(f"--workers must be >= 1, got {args.workers}")
        if args.scheduler and args.executor != "dask":
            raise ValueError(f"--scheduler needs --executor dask, got --executor "
                             f"{args.executor!r}")
        problem = (check_out_file(args.out) if args.out is not None else None) or (
            check_out_dir(args.store, option="--store") if args.store is not None else None)
        if problem:  # found before any task runs
            raise ValueError(problem)
        with _executor(args) as ex:
            result = sweep(TASKS[args.task], grid, executor=ex, rng=args.root_seed,
                           store=args.store, progress=not args.no_progress)
    except ValueError as exc:
        print(f"predinfo sweep: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # file-system errors: exit 2 (1 means "a task failed")
        print(fs_error_line("predinfo sweep", exc), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        kept = f"; finished tasks are kept in {args.store}" if args.store else ""
        print(f"predinfo sweep: interrupted{kept}", file=sys.stderr)
        return 130
    print(render(result))
    print(f"\n{result.values.size} tasks: {result.n_computed} computed, "
          f"{result.n_loaded} from the store, {len(result.errors)} failed")
    for err in result.errors.values():
        print(err.splitlines()[0], file=sys.stderr)
    if args.out:
        doc = {"task": args.task, "root_seed": args.root_seed, **result.to_dict()}
        try:
            atomic_write_bytes(Path(args.out), json.dumps(doc, indent=1).encode())
        except OSError as exc:
            print(fs_error_line("predinfo sweep", exc), file=sys.stderr)
            return 2
        print(f"results: {args.out}")
    return 1 if result.errors else 0


def _executor(args):
    """Context manager: the executor argument of ``sweep`` for the chosen --executor
    (:func:`predinfo_theory.sweeps.spec.executor_from_spec`; ``dask --scheduler ADDRESS`` is
    ``dask://ADDRESS``)."""
    from predinfo_theory.sweeps.spec import executor_from_spec

    spec = args.executor
    if spec == "dask" and args.scheduler:
        spec = args.scheduler if "://" in args.scheduler else f"tcp://{args.scheduler}"
    return executor_from_spec(spec, workers=args.workers)
