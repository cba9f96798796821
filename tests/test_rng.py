"""The one randomness module (predinfo_theory._rng): streams and their invariants."""

import numpy as np
import pytest

from predinfo_theory import _rng
from predinfo_theory.arena import run
from predinfo_theory.learning import learn_arena


def test_as_rng_is_deterministic():
    a = _rng.as_rng(3).normal(size=4)
    b = _rng.as_rng(np.random.SeedSequence(3)).normal(size=4)
    assert np.array_equal(a, b)
    with pytest.raises(ValueError, match="rng"):
        _rng.as_rng("seed")
    with pytest.raises(ValueError, match="rng"):
        _rng.as_rng(True)


def test_chain_seeds_do_not_depend_on_the_number_of_chains():
    a = [_rng.generator(s).normal() for s in _rng.chain_seeds(5, 2)]
    b = [_rng.generator(s).normal() for s in _rng.chain_seeds(5, 7)]
    assert a == b[:2]


def test_task_seed_is_the_kth_child_of_the_root():
    root = _rng.root_seed(11)
    kids = root.spawn(4)
    assert [_rng.task_seed(_rng.root_seed(11), k).generate_state(2).tolist()
            for k in range(4)] == [k.generate_state(2).tolist() for k in kids]


def test_root_seed_of_a_generator_reads_only_public_attributes():
    g = np.random.default_rng(4)
    a, b = _rng.root_seed(g), _rng.root_seed(g)
    assert a.spawn_key != b.spawn_key  # two sweeps from one generator are independent
    with pytest.raises(ValueError, match="rng"):
        _rng.root_seed(1.5)


def test_package_reads_no_private_numpy_attribute():
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent / "predinfo_theory"
    bad = [p.name for p in root.rglob("*.py") if "._seed_seq" in p.read_text()]
    assert not bad


@pytest.mark.parametrize("n_chains", [1, 3])
def test_same_rng_same_robot_headings_in_run_and_learn_arena(n_chains):
    # learn_arena starts robot i with the heading drawn first from robot_streams(rng)[i] ...
    le = learn_arena(1.0, 0.06, 5, eps=1e-12, n_chains=n_chains, rng=9, entropy_steps=0,
                     decimate=1)
    heads = [g.uniform(-np.pi, np.pi) for g in _rng.robot_streams(9, n_chains)]
    assert np.array_equal(le.poses[0, :, 2], heads)
    # ... and arena.run draws the same heading and then the same noise: after 5 steps at
    # c = 1 the poses agree (the learned gain moves by <= 5e-12 in 5 steps, so the
    # difference is far below 1e-9)
    r = run(1.0, 0.06, 5, n_chains=n_chains, rng=9, progress=False)
    np.testing.assert_allclose(le.poses[1:], r.poses, rtol=0, atol=1e-9)


def test_rng_is_keyword_only_in_every_public_function():
    import inspect

    import predinfo_theory as pt
    from predinfo_theory import coupled_loop

    seen = []
    for mod in (pt, pt.arena, pt.information, pt.learning, pt.simulate, pt.sweeps, pt.testing,
                pt.transfer, coupled_loop):
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            # public functions, and the public methods (and constructors) of public classes
            members = [(name, obj)] if inspect.isfunction(obj) else [
                (f"{name}.{m}", f) for m, f in inspect.getmembers(obj, inspect.isfunction)
                if not m.startswith("_") or m == "__init__"] if inspect.isclass(obj) else []
            for label, fn in members:
                if "rng" in inspect.signature(fn).parameters:
                    kind = inspect.signature(fn).parameters["rng"].kind
                    assert kind is inspect.Parameter.KEYWORD_ONLY, f"{mod.__name__}.{label}"
                    seen.append(label)
    assert {"permutation_test", "simulate_map", "learn_arena", "run", "sweep",
            "check_estimator", "Binned.shuffle_bias", "MutualInformation.significance",
            "World.__init__"} <= set(seen)
