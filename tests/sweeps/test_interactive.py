"""The default sweep executor runs tasks defined where users define them.

A task written in a notebook cell, at the interactive prompt or in a script without an
``if __name__ == "__main__":`` guard (a closure and a lambda included) runs on the default
local executor and gives bit-identical results to ``executor="serial"``; each situation
is run for real: a script in a subprocess, ``python -i`` fed on stdin (no tty), and a
notebook kernel through nbclient.  Also: a failing task still names its parameters, the
workers start once per Python process (the second sweep reuses them), and the default
executor matches a Dask cluster on an inline task.
"""

import os
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

import predinfo_theory as pt

ROOT = Path(__file__).resolve().parents[2]

# The same user code in all three situations: a closure over a local variable, a lambda,
# and a check against the serial run (exact equality: the same floats must come back).
USER_CODE = textwrap.dedent("""\
    import numpy as np
    import predinfo_theory as pt

    def make_task(offset):
        def task(c, rng):
            return offset + c * rng.standard_normal()
        return task

    closure = make_task(10.0)
    square = lambda c, rng: c * c + rng.random()
    grid = {"c": [1.0, 2.0, 3.0, 4.0]}
    res = pt.sweep(closure, grid, rng=1, progress=False)
    ref = pt.sweep(closure, grid, rng=1, progress=False, executor="serial")
    lam = pt.sweep(square, grid, rng=2, progress=False)
    lam_ref = pt.sweep(square, grid, rng=2, progress=False, executor="serial")
    assert not res.errors and not lam.errors, (res.errors, lam.errors)
    assert np.array_equal(res.to_array(), ref.to_array()), (res.to_array(), ref.to_array())
    assert np.array_equal(lam.to_array(), lam_ref.to_array())
    print("SWEEP-OK", res.to_array().tolist())
    """)


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get(
        "PYTHONPATH", ""), "MPLBACKEND": "Agg"}


def _expected() -> list:
    """The serial results of USER_CODE, computed here (the code also runs its checks)."""
    ns: dict = {"__name__": "user_code"}
    exec(USER_CODE, ns)
    return ns["ref"].to_array().tolist()


@pytest.mark.slow
def test_unguarded_script(tmp_path):
    script = tmp_path / "user_script.py"
    script.write_text(USER_CODE)          # no __main__ guard
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                       env=_env(), cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"SWEEP-OK {_expected()}" in r.stdout
    assert "Traceback" not in r.stderr and "leaked" not in r.stderr, r.stderr


@pytest.mark.slow
def test_interactive_prompt(tmp_path):
    # python -i reads statements from a non-tty stdin one by one, as typed at the prompt;
    # a blank line closes each block
    r = subprocess.run([sys.executable, "-i", "-q"], input=USER_CODE + "\n",
                       capture_output=True,
                       text=True, env=_env(), cwd=tmp_path, timeout=300)
    assert f"SWEEP-OK {_expected()}" in r.stdout, r.stdout + r.stderr
    assert "Traceback" not in r.stderr, r.stderr


@pytest.mark.slow
def test_notebook_kernel(tmp_path):
    import nbclient
    import nbformat

    cells = [nbformat.v4.new_code_cell(c) for c in USER_CODE.split("\n\n")]
    nb = nbformat.v4.new_notebook(cells=cells)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute(env=_env())
    out = "".join(o.get("text", "") for c in nb.cells for o in c.outputs)
    errors = [o for c in nb.cells for o in c.outputs if o.output_type == "error"]
    assert not errors, errors
    assert f"SWEEP-OK {_expected()}" in out


def test_failing_inline_task_names_its_parameters():
    def task(c, sigma, rng):
        if c == 2.0:
            raise ZeroDivisionError("planted")
        return c + sigma * rng.random()

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = pt.sweep(task, {"c": [1.0, 2.0], "sigma": [0.5]}, rng=3, progress=False)
    assert list(res.errors) == [(1, 0)]
    assert "c=2.0" in res.errors[(1, 0)] and "sigma=0.5" in res.errors[(1, 0)]
    assert "ZeroDivisionError: planted" in res.errors[(1, 0)]
    assert any("c=2.0" in str(w.message) for w in caught)
    assert np.isnan(res.to_array()[1, 0]) and np.isfinite(res.to_array()[0, 0])


def test_workers_start_once_per_process():
    def pid(i, rng):
        return os.getpid()

    from predinfo_theory.sweeps.executors import _local_pool, _n_cores

    grid = {"i": list(range(8))}
    first = set(pt.sweep(pid, grid, rng=0, progress=False).to_array().astype(int).ravel())
    pool = _local_pool(_n_cores())
    workers = set(pool._processes)
    second = set(pt.sweep(pid, grid, rng=0, progress=False).to_array().astype(int).ravel())
    assert os.getpid() not in first | second       # the tasks ran in worker processes
    assert _local_pool(_n_cores()) is pool         # the same pool ...
    assert first | second <= workers == set(pool._processes)  # ... and the same workers


@pytest.mark.slow
def test_inline_task_matches_dask():
    from dask import distributed

    offset = 0.25
    task = lambda c, rng: offset + c * rng.standard_normal(3)  # noqa: E731

    grid = {"c": [0.5, 1.0, 1.5]}
    local = pt.sweep(task, grid, rng=5, progress=False)
    serial = pt.sweep(task, grid, rng=5, progress=False, executor="serial")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        dask = pt.sweep(task, grid, rng=5, progress=False, executor=client)
    np.testing.assert_array_equal(local.to_array(), serial.to_array())
    np.testing.assert_array_equal(dask.to_array(), serial.to_array())
