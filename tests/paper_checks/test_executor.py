"""``predinfo check --executor``: the checks' sweeps run on any executor with the same
numbers (issue 18, item 5), tested on a real ``dask.distributed.LocalCluster``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from paper_checks.cli import main
from paper_checks.registry import CheckContext


def _run(out, *extra):
    code = main(["check", "--quick", "--only", "fig3.model", "--out", str(out),
                 "--no-progress", "--no-cache", *extra])
    assert code == 0
    doc = json.loads((out / "results.json").read_text())
    arrays = {}
    for path in sorted((out / "cache").glob("fig3.model-*.npz")):
        with np.load(path) as z:
            arrays.update({k: z[k] for k in z.files if k != "__manifest__"})
    return {r["id"]: r for r in doc["checks"]}, arrays


def _same(a, b):
    rows_a, arr_a = a
    rows_b, arr_b = b
    assert rows_a.keys() == rows_b.keys()
    for k in rows_a:  # every number of results.json, to the last bit (JSON floats are exact)
        assert rows_a[k]["values"] == rows_b[k]["values"], k
        assert rows_a[k]["status"] == rows_b[k]["status"], k
    assert arr_a.keys() == arr_b.keys() and arr_a
    for k in arr_a:
        assert np.array_equal(arr_a[k], arr_b[k]) and arr_a[k].tobytes() == arr_b[k].tobytes()


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    return _run(tmp_path_factory.mktemp("serial"), "--executor", "serial")


@pytest.mark.slow
def test_dask_cluster_gives_the_serial_numbers(serial, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        address = cluster.scheduler_address  # tcp://127.0.0.1:PORT
        got = _run(tmp_path, "--executor", "dask://" + address.split("://", 1)[1])
    _same(serial, got)


def test_the_context_hands_the_executor_to_the_sweeps(tmp_path):
    assert CheckContext(out_dir=tmp_path).sweep_executor() is None  # local pool
    assert CheckContext(out_dir=tmp_path, mode="quick").sweep_executor() == "serial"
    ex = object()
    assert CheckContext(out_dir=tmp_path, mode="quick", executor=ex).sweep_executor() is ex
    assert CheckContext(out_dir=tmp_path, use_cache=False).sweep_store("x") is None


def test_executor_specs():
    from concurrent.futures import ThreadPoolExecutor

    from predinfo_theory.sweeps.spec import executor_from_spec

    for spec, want in (("serial", "serial"), ("local", "local"), ("3", 3)):
        with executor_from_spec(spec) as ex:
            assert ex == want
    with executor_from_spec("local", workers=2) as ex:
        assert ex == 2
    with executor_from_spec("threads:2") as ex:
        assert isinstance(ex, ThreadPoolExecutor) and ex._max_workers == 2
    for bad in ("", "bogus", "threads:x", "0", "dask:/x"):
        with pytest.raises(ValueError, match="executor"), executor_from_spec(bad):
            pass
    with pytest.raises(ValueError, match="workers"), executor_from_spec("local", workers=0):
        pass
