"""The arena's paper checks: registration, the argmax estimate, and Fig. 2 end to end."""

import numpy as np
import pytest

from paper_checks.registry import REGISTRY, CheckContext, Status
from paper_checks.runner import load_checks, run_one


@pytest.fixture(scope="module")
def specs():
    load_checks()
    return {s.id: s for s in REGISTRY if s.source.endswith("arena_figures.py")}


def test_registers_exactly_the_arena_ids(specs):
    assert set(specs) == {"fig2.arena", "fig3.experiment", "fig3.argmax", "fig3.coincidence",
                          "fig3.agreement", "fig3.entropies", "fig4.trajectories"}
    figures = {"fig2.arena", "fig3.experiment", "fig4.trajectories"}
    assert {s.kind for i, s in specs.items() if i in figures} == {"figure"}
    # fig3.entropies: the paper states nothing about these curves (issue 19): an extension
    assert {s.kind for i, s in specs.items() if i not in figures | {"fig3.entropies"}} == {
        "claim"}
    assert specs["fig3.entropies"].kind == "extension"
    assert {s.cost for s in specs.values()} == {"quick"}


def test_argmax_refinement_finds_a_parabola_vertex():
    from paper_checks.checks._arena_sweep import argmax_with_spread as _argmax_with_spread
    from paper_checks.checks._common import argmax_refined as _argmax

    x = np.array([0.9, 1.0, 1.05, 1.075, 1.1, 1.2])  # non-uniform grid
    y = -(x - 1.063) ** 2
    assert _argmax(x, y) == pytest.approx(1.063, abs=1e-12)
    assert _argmax(x, x) == 1.2  # an end point stays
    per_robot = np.stack([-(x - m) ** 2 for m in (1.05, 1.06, 1.07)], axis=1)
    best, u, each = _argmax_with_spread(x, per_robot, np.random.default_rng(0))
    assert best == pytest.approx(1.06, abs=1e-12)
    assert each == pytest.approx([1.05, 1.06, 1.07], abs=1e-12)
    assert 0.025 / 4 - 1e-12 <= u < 0.02  # bootstrap sd of a 3-robot mean, floor spacing / 4


def test_fig2_runs(specs, tmp_path):
    r = run_one(specs["fig2.arena"], CheckContext(out_dir=tmp_path, progress=False))
    assert r.status == Status.DEFINITION, r.message
    assert (tmp_path / r.artefacts[0]).stat().st_size > 10_000
