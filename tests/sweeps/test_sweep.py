"""predinfo_theory.sweep (in predinfo_theory.sweeps): executors, store, failures, CLI."""

import concurrent.futures as cf
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import _sweep_tasks as T
import numpy as np
import pytest

from paper_checks.cli import main
from predinfo_theory.sweeps import SweepResult, SweepTaskWarning, demo_task, sweep

HERE = Path(__file__).resolve().parent
GRID = {"i": list(range(6)), "scale": [1.0, 2.0]}


def _same(a: SweepResult, b: SweepResult):
    """Bit-for-bit equality of two sweeps of the dict-valued task T.draw."""
    assert a.axes == b.axes and a.coords == b.coords and a.shape == b.shape
    for k in ("i", "u", "z"):
        np.testing.assert_array_equal(a.to_array(k), b.to_array(k))


@pytest.fixture(scope="module")
def serial():
    return sweep(T.draw, GRID, executor="serial", rng=11, progress=False)


# ------------------------------------------------------------------ layout & seeding

def test_serial_layout_and_seed_of_each_position(serial):
    assert serial.axes == ("i", "scale") and serial.shape == (6, 2)
    assert serial.coords == {"i": list(range(6)), "scale": [1.0, 2.0]}
    assert serial.n_computed == 12 and serial.n_loaded == 0 and serial.errors == {}
    assert serial.params(7) == serial.params((3, 1)) == {"i": 3, "scale": 2.0}
    # task k (C order) gets the k-th child of SeedSequence(11), independently of the others
    kids = np.random.SeedSequence(11).spawn(12)
    for k in (0, 5, 11):
        p = serial.params(k)
        assert serial.values.flat[k] == T.draw(**p, rng=np.random.default_rng(kids[k]))
    u = serial.to_array("u")
    np.testing.assert_array_equal(u[:, 1], 2 * np.array([serial.values[i, 1]["u"] / 2
                                                          for i in range(6)]))
    assert len(np.unique(u[:, 0])) == 6  # distinct streams per position
    st = serial.stack()
    assert sorted(st) == ["i", "u", "z"] and st["i"].shape == (6, 2)
    np.testing.assert_array_equal(st["i"][:, 0], np.arange(6.0))


def test_seed_forms_and_generator_spawning():
    g = {"c": [0.3, 0.6], "sigma": [1.0], "n_steps": [50]}
    a = sweep(demo_task, g, executor="serial", rng=5, progress=False).to_array()
    b = sweep(demo_task, g, executor="serial", rng=np.random.SeedSequence(5),
              progress=False).to_array()
    np.testing.assert_array_equal(a, b)
    gen = np.random.default_rng(5)
    c1 = sweep(demo_task, g, executor="serial", rng=gen, progress=False).to_array()
    c2 = sweep(demo_task, g, executor="serial", rng=gen, progress=False).to_array()
    assert not np.array_equal(c1, c2)  # one generator, two sweeps: independent streams
    c3 = sweep(demo_task, g, executor="serial", rng=np.random.default_rng(5),
               progress=False).to_array()
    np.testing.assert_array_equal(c1, c3)  # a freshly seeded generator reproduces


def test_demo_task_estimates_stationary_variance():
    # stationary variance sigma^2/(1-c^2) (eq. 13); the sample variance over n = 20000
    # steps has relative sd sqrt(2 (1+c^2) / ((1-c^2) n)) <= 2.5 % for c <= 0.8, so the
    # mean of 2 seeds is within 6 % (about 3.4 sd) of the truth.
    g = {"c": [0.0, 0.5, 0.8], "sigma": [0.5], "n_steps": [20000], "seed": [0, 1]}
    r = sweep(demo_task, g, executor="serial", rng=3, progress=False)
    assert r.axes[-1] == "seed"  # replicate axis, not passed to demo_task
    est = r.to_array().mean(axis=-1)[:, 0, 0]
    truth = 0.25 / (1 - np.array([0.0, 0.5, 0.8]) ** 2)
    np.testing.assert_allclose(est, truth, rtol=0.06)


# -------------------------------------------------------------- executors, bit for bit

def test_default_local_processes_bit_identical(serial):
    # the default: loky's reusable pool on all cores (started once, reused by later sweeps)
    _same(sweep(T.draw, GRID, rng=11, progress=False), serial)
    _same(sweep(T.draw, GRID, executor=2, rng=11, progress=False, max_pending=3), serial)


def test_dask_local_cluster_bit_identical(serial, tmp_path):
    import dask.distributed as distributed
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        _same(sweep(T.draw, GRID, executor=client.get_executor(), rng=11,
                    progress=False), serial)
        _same(sweep(T.draw, GRID, executor=client, rng=11, progress=False), serial)
        # the CLI connecting to a running scheduler
        out = tmp_path / "d.json"
        args = ["sweep", "--task", "demo", "--grid", "c=0.2,0.4", "--grid", "n_steps=100",
                "--seeds", "2", "--no-progress", "--out", str(out)]
        assert main([*args, "--executor", "dask", "--scheduler",
                     cluster.scheduler_address]) == 0
        ref = tmp_path / "s.json"
        assert main([*args[:-1], str(ref), "--executor", "serial"]) == 0
        assert json.loads(out.read_text())["values"] == json.loads(ref.read_text())["values"]


class ReversingExecutor(cf.Executor):
    """Runs the tasks on one thread in the REVERSE order of submission, once all are in."""

    def __init__(self, n):
        self.n, self.jobs, self.order = n, [], []
        self._all_in = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def submit(self, fn, *args):
        fut = cf.Future()
        self.jobs.append((fut, fn, args))
        if len(self.jobs) == self.n:
            self._all_in.set()
        return fut

    def _run(self):
        self._all_in.wait(10)
        for fut, fn, args in reversed(self.jobs):
            self.order.append(args[1]["i"])
            fut.set_result(fn(*args))


def test_order_of_completion_does_not_matter(serial):
    ex = ReversingExecutor(12)
    _same(sweep(T.draw, GRID, executor=ex, rng=11, progress=False), serial)
    assert ex.order == sorted(ex.order, reverse=True) and len(ex.order) == 12
    # real processes, tasks sleeping inversely to their index
    g = {"i": list(range(6)), "n": [6]}
    ref = sweep(T.slow_reverse, g, executor="serial", rng=2, progress=False).to_array()
    with cf.ThreadPoolExecutor(3) as pool:
        thr = sweep(T.slow_reverse, g, executor=pool, rng=2, progress=False).to_array()
    np.testing.assert_array_equal(thr, ref)


# ---------------------------------------------------------------- store and resuming

def test_resume_after_sigkill(tmp_path):
    store, marks = tmp_path / "store", tmp_path / "marks"
    marks.mkdir()
    grid = {"i": list(range(12)), "marker_dir": [str(marks)], "delay": [0.15]}
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import _sweep_tasks as T; "
            "from predinfo_theory.sweeps import sweep; "
            f"sweep(T.marked, {grid!r}, executor='serial', rng=4, store=sys.argv[2], "
            "progress=False)")
    proc = subprocess.Popen([sys.executable, "-c", code, str(HERE), str(store)])
    try:
        deadline = time.monotonic() + 30
        while len(list(store.glob("sweep-*/task-*.pkl"))) < 4:
            assert proc.poll() is None and time.monotonic() < deadline, "sweep did not start"
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == -signal.SIGKILL
    stored = sorted(int(p.name.split("-")[1]) for p in store.glob("sweep-*/task-*.pkl"))
    assert 4 <= len(stored) < 12
    (next(store.glob("sweep-*")) / ".tmp-stale.pkl").write_bytes(b"half a pickle")  # ignored
    first = {p.name for p in marks.iterdir()}
    res = sweep(T.marked, grid, executor="serial", rng=4, store=store, progress=False)
    assert (res.n_loaded, res.n_computed) == (len(stored), 12 - len(stored))
    mine = [p.name for p in marks.iterdir() if p.name not in first]
    assert sorted(int(n.split("-")[0]) for n in mine) == sorted(set(range(12)) - set(stored))
    assert all(n.split("-")[1] == str(os.getpid()) for n in mine)
    fresh = sweep(T.marked, {**grid, "delay": [0.0]}, executor="serial", rng=4,
                  progress=False)
    np.testing.assert_array_equal(res.to_array(), fresh.to_array())
    manifest = json.loads((res.store / "manifest.json").read_text())
    assert manifest["identity"]["fn"] == "_sweep_tasks.marked"
    again = sweep(T.marked, grid, executor="serial", rng=4, store=store, progress=False)
    assert (again.n_loaded, again.n_computed) == (12, 0)
    # another seed or grid is another sweep in the same store
    other = sweep(T.marked, {**grid, "delay": [0.0]}, executor="serial", rng=5,
                  store=store, progress=False)
    assert other.n_loaded == 0 and other.store != res.store


def test_failure_reported_with_params_and_retried(tmp_path):
    flag = tmp_path / "fail"
    flag.touch()
    grid = {"i": list(range(5)), "flag": [str(flag)], "at": [3]}
    with pytest.warns(SweepTaskWarning, match=r"\(3, 0, 0\).*i=3.*ValueError: boom at i=3"):
        with cf.ThreadPoolExecutor(2) as pool:
            r = sweep(T.flaky, grid, executor=pool, rng=1, store=tmp_path / "s",
                      progress=False)
    assert list(r.errors) == [(3, 0, 0)]
    assert "i=3" in r.errors[(3, 0, 0)] and "Traceback" in r.errors[(3, 0, 0)]
    assert r.values[3, 0, 0] is None and np.isnan(r.to_array()[3, 0, 0])
    assert np.isfinite(np.delete(r.to_array().ravel(), 3)).all()
    assert len(list(r.store.glob("task-*.pkl"))) == 4  # the failure is not stored
    json.dumps(r.to_dict())  # JSON-ready, NaN -> null
    assert r.to_dict()["values"]["value"][3] == [[None]]
    flag.unlink()
    r2 = sweep(T.flaky, grid, executor="serial", rng=1, store=tmp_path / "s", progress=False)
    assert (r2.n_loaded, r2.n_computed, r2.errors) == (4, 1, {})
    ref = sweep(T.flaky, grid, executor="serial", rng=1, progress=False)
    np.testing.assert_array_equal(r2.to_array(), ref.to_array())


@pytest.mark.parametrize("executor", ["serial", 2])
def test_keyboard_interrupt_keeps_finished_tasks(tmp_path, executor):
    flag = tmp_path / "stop"
    flag.touch()
    grid = {"i": list(range(6)), "flag": [str(flag)], "at": [3]}
    with pytest.raises(KeyboardInterrupt):
        sweep(T.interrupting, grid, executor=executor, rng=0, store=tmp_path, progress=False,
              max_pending=2)
    n_kept = len(list(tmp_path.glob("sweep-*/task-*.pkl")))
    assert 1 <= n_kept <= 5 if executor == 2 else n_kept == 3
    flag.unlink()
    r = sweep(T.interrupting, grid, executor="serial", rng=0, store=tmp_path, progress=False)
    assert (r.n_loaded, r.n_computed) == (n_kept, 6 - n_kept)


def test_unreadable_store_file_is_recomputed(tmp_path):
    g = {"c": [0.1, 0.2], "sigma": [1.0], "n_steps": [20]}
    r = sweep(demo_task, g, executor="serial", rng=1, store=tmp_path, progress=False)
    victim = sorted(r.store.glob("task-*.pkl"))[0]
    victim.write_bytes(b"not a pickle")
    with pytest.warns(SweepTaskWarning, match="unreadable"):
        r2 = sweep(demo_task, g, executor="serial", rng=1, store=tmp_path, progress=False)
    assert (r2.n_loaded, r2.n_computed) == (1, 1)
    np.testing.assert_array_equal(r.to_array(), r2.to_array())
    from predinfo_theory.sweeps.store import _decode

    assert _decode(victim.read_bytes())["params"] == {"c": 0.1, "sigma": 1.0, "n_steps": 20}


def test_store_without_seed_warns(tmp_path):
    with pytest.warns(SweepTaskWarning, match="impossible to resume"):
        sweep(demo_task, {"c": [0.5], "sigma": [1.0]}, executor="serial", store=tmp_path,
              progress=False)


# ----------------------------------------------------------------------- bad inputs

@pytest.mark.parametrize("grid, match", [
    ([("c", [1])], "grid must be a mapping"),
    ({}, "empty mapping"),
    ({"c": []}, r"grid\['c'\] must not be empty"),
    ({"c": [1], "rng": [0]}, "named 'rng'"),
    ({"c": 0.5}, r"grid\['c'\] must be a list"),
    ({"c": "abc"}, r"grid\['c'\] must be a list"),
    ({"c": [0.5, 0.5]}, "duplicate value 0.5"),
    ({1: [0.5]}, "names must be str"),
    ({"c": [0.5], "bogus": [1]}, "bogus"),
    ({"sigma": [1.0]}, "missing a required argument: 'c'"),
])
def test_bad_grid(grid, match):
    with pytest.raises(ValueError, match=match):
        sweep(demo_task, grid, executor="serial", progress=False)


@pytest.mark.parametrize("kw, match", [
    ({"executor": "threads"}, "executor must be"),
    ({"executor": 0}, "executor .* must be >= 1"),
    ({"rng": -1}, "rng must be"),
    ({"rng": 1.5}, "rng must be"),
    ({"rng": True}, "rng must be"),
    ({"max_pending": 0}, "max_pending must be >= 1"),
    ({"progress": "yes"}, "progress must be"),
])
def test_bad_options(kw, match):
    with pytest.raises(ValueError, match=match):
        sweep(demo_task, {"c": [0.5], "sigma": [1.0]}, **{"progress": False, **kw})


def test_bad_fn():
    with pytest.raises(ValueError, match="fn must be callable"):
        sweep(3, {"c": [1]})
    # the local pool sends tasks with cloudpickle: a lambda runs, a lock does not travel
    assert sweep(lambda c, rng: 3 * c, {"c": [1, 2]}, executor=1,
                 progress=False).to_array().tolist() == [3.0, 6.0]
    lock = threading.Lock()
    with pytest.raises(ValueError, match="fn must be serialisable by cloudpickle"):
        sweep(lambda c, rng: lock and c, {"c": [1]}, executor=1, progress=False)
    # a plain ProcessPoolExecutor pickles by reference: no lambdas
    with cf.ProcessPoolExecutor(1) as ex, pytest.raises(ValueError, match="picklable"):
        sweep(lambda c, rng: c, {"c": [1]}, executor=ex, progress=False)
    # in-process, a lambda is fine
    assert sweep(lambda c, rng: 2 * c, {"c": [1, 2]}, executor="serial",
                 progress=False).to_array().tolist() == [2.0, 4.0]


def test_result_accessors_reject_bad_use(serial):
    with pytest.raises(ValueError, match="pass key="):
        serial.to_array()
    with pytest.raises(ValueError, match="index must be"):
        serial.params(12)
    with pytest.raises(ValueError, match="index must be"):
        serial.params((6, 0))


# ------------------------------------------------------------------------------ CLI

def test_cli_sweep_serial(tmp_path, capsys):
    out = tmp_path / "r.json"
    argv = ["sweep", "--task", "demo", "--grid", "c=0.2:0.8:3", "--grid", "sigma=0.5",
            "--grid", "n_steps=200", "--seeds", "2", "--executor", "serial", "--no-progress",
            "--out", str(out), "--store", str(tmp_path / "st")]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "6 tasks: 6 computed, 0 from the store, 0 failed" in text
    assert text.splitlines()[0].split() == ["c", "sigma", "n_steps", "seed", "value"]
    doc = json.loads(out.read_text())
    assert doc["axes"] == ["c", "sigma", "n_steps", "seed"] and doc["shape"] == [3, 1, 1, 2]
    assert doc["coords"]["c"] == pytest.approx([0.2, 0.5, 0.8])
    from paper_checks.commands.sweep import TASKS
    api = sweep(TASKS["demo"], {"c": [0.2, 0.5, 0.8], "sigma": [0.5], "n_steps": [200],
                                "seed": [0, 1]}, executor="serial", rng=20080329,
                progress=False)
    assert doc["values"]["value"] == api.to_array().tolist()
    assert main(argv) == 0  # resumed from the store
    assert "0 computed, 6 from the store" in capsys.readouterr().out


@pytest.mark.parametrize("argv, match", [
    (["--grid", "c"], "--grid must look like"),
    (["--grid", "c=1:2"], "a:b:n"),
    (["--grid", "c=1:2:0"], "int n >= 1"),
    (["--grid", "c=1", "--grid", "c=2"], "twice"),
    (["--grid", "c=1", "--grid", "bogus=2"], "bogus"),
    (["--grid", "c=1", "--seeds", "0"], "--seeds"),
    (["--grid", "c=1", "--scheduler", "tcp://x:1"], "needs --executor dask"),
])
def test_cli_bad_input(argv, match, capsys):
    assert main(["sweep", "--task", "demo", "--executor", "serial", *argv]) == 2
    assert match in capsys.readouterr().err


def test_cli_help_and_parse_axis(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["sweep", "--help"])
    assert exc.value.code == 0 and "map_mi" in capsys.readouterr().out
    from paper_checks.commands.sweep import parse_axis
    assert parse_axis("n=10:30:3") == ("n", [10, 20, 30])
    assert parse_axis("est=binned,ksg") == ("est", ["binned", "ksg"])
    assert parse_axis("c=0.5:1.5:11")[1][1] == pytest.approx(0.6)


@pytest.mark.parametrize("task, grid", [
    ("map_mi", ["c=0.5", "sigma=0.3", "n_steps=4000", "bins=10"]),
    ("exact_mi", ["c=0.5", "sigma=0.3"]),
])
def test_cli_paper_tasks(task, grid, tmp_path):
    out = tmp_path / "t.json"
    argv = ["sweep", "--task", task, "--executor", "serial", "--no-progress", "--out",
            str(out)]
    assert main([*argv, *[a for g in grid for a in ("--grid", g)]]) == 0
    v = float(np.ravel(json.loads(out.read_text())["values"]["value"])[0])
    # the linear channel's I = -1/2 log2(1 - c^2) = 0.2075 bits at c = 0.5 bounds the tanh
    # map's MI from above (tanh shrinks the gain; at amplitude ~0.35 by only a few %); the
    # 10-bin plug-in estimate at n = 4000 is off by < 0.02 bits (bias (B-1)^2/(2n ln 2)
    # = 0.015 up, coarse bins down)
    assert 0.16 < v < 0.2075 + 0.02
