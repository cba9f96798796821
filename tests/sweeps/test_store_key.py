"""The sweep store's key: which function a store directory belongs to.

A module-level function is named by ``module.qualname`` (its directory is the one it had
before lambdas were told apart, pinned below); a lambda or closure also by a digest of
its code and closure values, so two of them never share a directory and the same one
finds its directory again in a new process.
"""

from __future__ import annotations

import functools
import json
import os
import subprocess
import sys
from pathlib import Path

import _sweep_tasks as T

from predinfo_theory import sweep
from predinfo_theory.sweeps import demo_task

HERE = Path(__file__).resolve().parent
GRID = {"c": [0.5, 2.0]}


def _run(fn, store, grid=GRID):
    return sweep(fn, grid, executor="serial", rng=1, store=store, progress=False)


def test_two_lambdas_with_the_same_grid_and_seed_get_two_stores(tmp_path):
    # regression: both were keyed '<module>.<lambda>' and the second loaded the first's
    double, square = (lambda c, rng=None: 2 * c), (lambda c, rng=None: c * c)
    a, b = _run(double, tmp_path), _run(square, tmp_path)
    assert a.store != b.store and b.n_loaded == 0
    assert b.to_array().tolist() == [0.25, 4.0]
    assert _run(double, tmp_path).n_loaded == 2  # each still finds its own


def _scaled(k):
    return lambda c, rng=None: k * c


def _offset(*, d=0.0):
    def task(c, rng=None):
        return c + d
    return task


def test_closures_are_told_apart_by_their_values_and_defaults(tmp_path):
    one, two = _run(_scaled(1.0), tmp_path), _run(_scaled(3.0), tmp_path)
    assert one.store != two.store and two.to_array().tolist() == [1.5, 6.0]
    assert _run(_scaled(3.0), tmp_path).store == two.store  # another object, same function
    assert _run(_offset(d=1.0), tmp_path).store != _run(_offset(d=2.0), tmp_path).store
    bound = [_run(functools.partial(_scaled(k), rng=None), tmp_path).store for k in (1.0, 2.0)]
    assert bound[0] != bound[1]


def test_a_module_level_function_keeps_its_store_directory(tmp_path):
    # the directory names these sweeps had before lambdas got a code digest
    res = sweep(demo_task, {"c": [0.1, 0.2], "sigma": [1.0], "n_steps": [20]},
                executor="serial", rng=1, store=tmp_path, progress=False)
    assert res.store.name == "sweep-4b5b9a90004bc204"
    assert "code" not in json.loads((res.store / "manifest.json").read_text())["identity"]
    draw = dict(executor="serial", rng=3, store=tmp_path, progress=False)
    assert sweep(T.draw, {"i": [0, 1]}, **draw).store.name == "sweep-6b0d4e31862dc4ab"
    part = sweep(functools.partial(T.draw, scale=2.0), {"i": [0, 1]}, **draw)
    assert part.store.name == "sweep-d7534d67642c8f6e"


SCRIPT = """
import sys
from predinfo_theory import sweep
labels = {"a", "b", "c"}                       # str hashes differ per process
def make(k, names=frozenset({"x", "y", "z"})):
    return lambda c, rng=None: k * c + len(labels & names) + (str(c) in {"0.5", "7.0"})
res = sweep(make(2.0), {"c": [0.5, 2.0]}, executor="serial", rng=1, store=sys.argv[1],
            progress=False)
print(res.store.name, res.n_loaded, res.to_array().tolist())
"""


def test_the_same_lambda_finds_its_store_in_a_new_process(tmp_path):
    def run(hash_seed):
        env = {**os.environ, "PYTHONHASHSEED": str(hash_seed)}
        out = subprocess.run([sys.executable, "-c", SCRIPT, str(tmp_path)], env=env,
                             capture_output=True, text=True, timeout=120, check=True)
        return out.stdout.split(maxsplit=2)

    first, second = run(1), run(2)
    assert first[0] == second[0] and (first[1], second[1]) == ("0", "2")
    assert first[2] == second[2] == "[2.0, 4.0]\n"
