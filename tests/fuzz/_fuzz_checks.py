"""What a *sensible* result is, beyond finiteness, for the entries where it can be said.

Each check gets the call's keyword arguments, its result and the bound callable and
returns True when the result is possible.  The bounds are information-theoretic facts:
a plug-in or nearest-neighbour MI of ``n`` samples cannot exceed ``log2 n`` bits (up to
estimator bias, allowed 1 bit), MI of a constant series is 0, an entropy of ``K``
equally filled bins is ``log2 K`` and no histogram entropy exceeds ``log2 K``.
"""

from __future__ import annotations

import math

import numpy as np


def _n_samples(kwargs) -> int:
    for key in ("x", "series"):
        if key in kwargs:
            try:
                return max(len(np.asarray(kwargs[key], dtype=float)), 2)
            except (TypeError, ValueError):
                return 2
    return 2


def _constant(kwargs) -> bool:
    for key in ("x", "y", "series"):
        a = kwargs.get(key)
        if a is not None:
            a = np.asarray(a)
            if a.dtype.kind in "iufb" and a.size > 1 and np.all(a == a.flat[0]):
                return True
    return False


def _linear_relation(kwargs) -> bool:
    """x and y exactly linearly related (the Gaussian MI is then exactly +inf)."""
    try:
        z = np.column_stack([np.asarray(kwargs["x"], float), np.asarray(kwargs["y"], float)])
    except (KeyError, TypeError, ValueError):
        return False
    z = z - z.mean(axis=0)
    return bool(np.linalg.matrix_rank(z, tol=1e-9 * max(np.abs(z).max(), 1e-300)) < z.shape[1])


def mi_value(kwargs, result, fn) -> bool:
    """An MI estimate in bits: within [-1, log2 n + 1]; 0 (to 1e-6) for constant data;
    +inf only for an exact linear relation (the Gaussian estimator's exact answer)."""
    r = float(getattr(result, "estimate", result))
    if r == math.inf:
        return _linear_relation(kwargs)
    if _constant(kwargs):
        return abs(r) <= 1e-6
    return -1.0 <= r <= math.log2(_n_samples(kwargs)) + 1.0


def entropy_counts(kwargs, result, fn) -> bool:
    """0 <= H <= log2 K; equal positive counts give exactly log2 K (plug-in)."""
    counts = np.asarray(kwargs["counts"], dtype=float)
    h = np.asarray(result, dtype=float)
    k = counts.shape[-1] if counts.ndim else 1
    if kwargs.get("base", 2) != 2:
        return bool(np.all(np.isfinite(h)))
    ok = bool(np.all(h >= -1e-12))
    if not kwargs.get("miller_madow", False):
        ok &= bool(np.all(h <= math.log2(max(k, 1)) + 1e-9))
        if counts.ndim == 1 and counts.size > 0 and np.all(counts == counts[0]) and counts[0] > 0:
            ok &= abs(float(h) - math.log2(k)) < 1e-9
    return ok


def mi_counts(kwargs, result, fn) -> bool:
    """0 <= I <= min(log2 rows, log2 cols) for a plug-in MI of a joint histogram."""
    joint = np.asarray(kwargs["joint"], dtype=float)
    if kwargs.get("base", 2) != 2 or kwargs.get("miller_madow", False) or joint.ndim != 2:
        return True
    r = float(result)
    return -1e-12 <= r <= math.log2(max(min(joint.shape), 1)) + 1e-9


def cell_index(kwargs, result, fn) -> bool:
    """A cell index lies in [0, cells**2)."""
    bins = kwargs.get("cells", 10)
    idx = np.asarray(result)
    return idx.dtype.kind in "iu" and bool(np.all((idx >= 0) & (idx < bins * bins)))


def robot_params(kwargs, result, fn) -> bool:
    """Accepted robot parameters must drive a robot whose state stays finite."""
    from predinfo_theory import arena

    world = arena.World(params=result, rng=1)
    for _ in range(20):
        world.step(np.full((1, 2), 0.8))
    return bool(np.all(np.isfinite(world.pose)))


def world_state(kwargs, result, fn) -> bool:
    """After a step the robot's pose is finite."""
    return bool(np.all(np.isfinite(fn.__self__.pose)))


def probability(kwargs, result, fn) -> bool:
    """A permutation test's p-value is in (0, 1]."""
    return 0 < result.p_value <= 1 and mi_value(kwargs, result, fn)


def rule_rows(kwargs, result, fn) -> bool:
    """Every row of loop_rule_endpoints is finite, or says why not in ``failure``."""
    import math as _m

    return all(row["failure"] or (np.all(np.isfinite(row["C_end"]))
                                  and _m.isfinite(row["mi_end"])) for row in result)


#: entries whose check alone decides (their rows may hold documented NaN)
CHECK_DECIDES = {"loop_rule_endpoints"}

#: entries whose result may be +inf when their check says it is exact
INF_EXACT = {"mutual_information", "MutualInformation.estimate", "Gaussian.estimate"}

CHECKS = {
    "mutual_information": mi_value,
    "predictive_information": mi_value,
    "MutualInformation.estimate": mi_value,
    "PredictiveInformation.estimate": mi_value,
    "Binned.estimate": mi_value,
    "KSG.estimate": mi_value,
    "Gaussian.estimate": mi_value,
    "permutation_test": probability,
    "entropy_from_counts": entropy_counts,
    "mi_from_counts": mi_counts,
    "Arena.cell_index": cell_index,
    "RobotParams": robot_params,
    "World.step": world_state,
    "World.reference_step": world_state,
    "loop_rule_endpoints": rule_rows,
}
