"""Fault injection: damaged caches heal, ``--out`` and ``--seed`` problems exit 2 (issue 11)."""

from __future__ import annotations

import json
import types
import warnings

import numpy as np
import pytest

from paper_checks import runner
from paper_checks.cache import CacheWarning, cached
from paper_checks.cli import main


def _stable(text):
    """A row without its run time (the only field that differs between two runs)."""
    doc = json.loads(text)
    doc.pop("seconds", None)
    return doc


def _rows(out):
    return sorted((out / "cache" / "rows").glob("eq1-*.json"))


@pytest.mark.parametrize("damage", [b"", b"{\"id\": \"eq1\", \"status\"", b"[1, 2]",
                                    b"{\"status\": \"no-such-status\"}", b"\xff\xfe\x00"])
def test_damaged_row_file_is_moved_aside_and_recomputed(tmp_path, damage):
    runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)
    (row,) = _rows(tmp_path)
    good = _stable(row.read_text())
    row.write_bytes(damage)
    with pytest.warns(CacheWarning, match=row.name) as record:
        rows = runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)
    assert len([w for w in record if w.category is CacheWarning]) == 1
    assert {r.id for r in rows if r.id == "eq1"} == {"eq1"}
    assert row.with_name(row.name + ".corrupt").read_bytes() == damage
    assert _stable(row.read_text()) == good  # recomputed and stored again
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)   # healed: no second warning
        runner.run_checks(only=["eq1"], out_dir=tmp_path, progress=False)


def _ctx(tmp_path):
    return types.SimpleNamespace(cache_dir=tmp_path, use_cache=True)


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty"])
def test_damaged_npz_is_moved_aside_and_recomputed(tmp_path, damage):
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(5.0)}

    cached(_ctx(tmp_path), "demo", compute, a=1)
    (path,) = tmp_path.glob("demo-*.npz")
    data = path.read_bytes()
    path.write_bytes({"truncate": data[: len(data) // 2], "garbage": b"PK\x03\x04junk",
                      "empty": b""}[damage])
    with pytest.warns(CacheWarning, match=path.name):
        out = cached(_ctx(tmp_path), "demo", compute, a=1)
    assert len(calls) == 2 and np.array_equal(out["x"], np.arange(5.0))
    assert path.with_name(path.name + ".corrupt").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        again = cached(_ctx(tmp_path), "demo", compute, a=1)
    assert len(calls) == 2 and np.array_equal(again["x"], out["x"])  # healed entry is read


def _one_line_error(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_out_pointing_at_a_file_exits_2_before_any_work(tmp_path, capsys, monkeypatch):
    target = tmp_path / "report.txt"
    target.write_text("not a directory")
    monkeypatch.setattr(runner, "run_checks", lambda **kw: pytest.fail("work started"))
    assert main(["check", "--quick", "--only", "eq1", "--out", str(target), "--no-progress"]) == 2
    assert "not a directory" in _one_line_error(capsys)


def test_out_below_a_file_exits_2(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path / "f" / "sub"),
                 "--no-progress"]) == 2
    assert "--out" in _one_line_error(capsys)


def test_file_system_error_during_the_run_exits_2(tmp_path, capsys, monkeypatch):
    def full_disk(path, data):
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(runner, "atomic_write_bytes", full_disk)
    assert main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path), "--no-progress"]) == 2
    line = _one_line_error(capsys)
    assert "No space left on device" in line and str(tmp_path) in line


@pytest.mark.parametrize("seed", ["-1", "1.5", "x", str(2**64)])
def test_bad_seed_is_refused(tmp_path, capsys, seed):
    with pytest.raises(SystemExit) as exc:
        main(["check", "--quick", "--only", "eq1", "--out", str(tmp_path), "--seed", seed])
    assert exc.value.code == 2
    assert "--seed" in capsys.readouterr().err


def test_sweep_out_directory_exits_2_before_any_task(tmp_path, capsys, monkeypatch):
    import predinfo_theory.sweeps as sweeps

    monkeypatch.setattr(sweeps, "sweep", lambda *a, **k: pytest.fail("work started"))
    code = main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--out", str(tmp_path)])
    assert code == 2
    assert "is a directory" in _one_line_error(capsys)


def test_sweep_store_on_a_file_exits_2_before_any_task(tmp_path, capsys, monkeypatch):
    import predinfo_theory.sweeps as sweeps

    (tmp_path / "f").write_text("x")
    monkeypatch.setattr(sweeps, "sweep", lambda *a, **k: pytest.fail("work started"))
    code = main(["sweep", "--task", "demo", "--grid", "c=0.5", "--executor", "serial",
                 "--no-progress", "--store", str(tmp_path / "f")])
    assert code == 2
    assert "--store" in _one_line_error(capsys)


def test_sweep_bad_root_seed_is_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["sweep", "--task", "demo", "--grid", "c=0.5", "--root-seed", "-1"])
    assert exc.value.code == 2 and "--root-seed" in capsys.readouterr().err


# --- caches that parse but lie (issue 22, item 10) -------------------------------------

def _edit_npz(path, edit, keep_manifest):
    """Rewrite the archive at ``path`` as a valid .npz with ``edit`` applied to its arrays
    (and the manifest member kept as it was, or dropped as numpy's own tools would)."""
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    manifest = arrays.pop("__manifest__")
    arrays = edit(arrays)
    if keep_manifest:
        arrays["__manifest__"] = manifest
    np.savez(path, **arrays)
    assert path.exists()


_EDITS = {
    "renamed key": lambda a: {("y" if k == "x" else k): v for k, v in a.items()},
    "dropped key": lambda a: {k: v for k, v in a.items() if k != "z"},
    "reshaped": lambda a: {**a, "x": a["x"].reshape(2, 3)},
    "truncated array": lambda a: {**a, "x": a["x"][:4]},
    "non-finite": lambda a: {**a, "x": np.where(np.arange(6) == 2, np.nan, a["x"])},
    "changed value": lambda a: {**a, "x": a["x"] + 1.0},
    "other dtype": lambda a: {**a, "x": a["x"].astype(np.float32)},
}


@pytest.mark.parametrize("keep_manifest", [True, False])
@pytest.mark.parametrize("edit", sorted(_EDITS))
def test_npz_that_parses_but_lies_is_healed(tmp_path, edit, keep_manifest):
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(6.0), "z": np.ones(2)}

    ctx = _ctx(tmp_path)
    cached(ctx, "demo", compute, a=1)
    (path,) = tmp_path.glob("demo-*.npz")
    _edit_npz(path, _EDITS[edit], keep_manifest)
    with pytest.warns(CacheWarning, match=path.name):
        out = cached(ctx, "demo", compute, a=1)
    assert len(calls) == 2 and np.array_equal(out["x"], np.arange(6.0))
    assert path.with_name(path.name + ".corrupt").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        cached(ctx, "demo", compute, a=1)  # healed: read without a warning
    assert len(calls) == 2


def test_an_entry_not_of_the_expected_shapes_is_healed(tmp_path):
    """A caller's ``expect`` is checked on every hit (a stale entry of another size)."""
    ctx = _ctx(tmp_path)
    cached(ctx, "demo", lambda: {"mi": np.zeros((3, 2))}, a=1)
    with pytest.warns(CacheWarning, match="expected"):
        out = cached(ctx, "demo", lambda: {"mi": np.zeros((4, 2))}, a=1,
                     expect={"mi": (4, None)})
    assert out["mi"].shape == (4, 2)
    with pytest.raises(TypeError, match="expected"):  # a compute that breaks its promise
        cached(ctx, "other", lambda: {"mi": np.zeros(3)}, expect={"mi": (3, 1)})


def test_a_non_finite_value_written_as_such_is_kept(tmp_path):
    ctx = _ctx(tmp_path)  # and a 0-d array (the arena sweep's ``decimate``) stays 0-d
    cached(ctx, "demo", lambda: {"tau": np.array([1.0, np.inf]), "d": np.array(5)})
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheWarning)
        out = cached(ctx, "demo", lambda: pytest.fail("recomputed"))
    assert np.isinf(out["tau"][1]) and out["d"].shape == ()


@pytest.mark.slow
def test_fig3_model_heals_an_edited_cache_entry(tmp_path):
    """The regression of issue 22 item 10: an .npz of fig3.model with a reshaped array
    made the row fail on every rerun; now the entry is healed and the row is as before."""
    from paper_checks.checks import numerics_fig3_model as model

    def run():
        model._MEMO.clear()
        (row,) = [r for r in runner.run_checks(mode="quick", only=["fig3.model"],
                                               out_dir=tmp_path, progress=False)
                  if r.id == "fig3.model"]
        return row

    first = run()
    (path,) = (tmp_path / "cache").glob("fig3.model-*.npz")
    _edit_npz(path, lambda a: {**a, "mi_plain": a["mi_plain"].reshape(-1)[:-1]},
              keep_manifest=True)
    for rows in (tmp_path / "cache" / "rows").glob("fig3.model-*.json"):
        rows.unlink()  # the row is recomputed from the (edited) arrays
    with pytest.warns(CacheWarning, match=path.name):
        again = run()
    assert again.status == first.status and again.status.value != "failed"
    assert again.values == first.values
