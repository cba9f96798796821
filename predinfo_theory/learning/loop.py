"""The learning rule on two channels: the loop ``x' = tanh(C x) + sigma xi`` and the robot.

Multichannel rule (derived in :mod:`predinfo_theory.derivations.multichannel`, ids
``eq35.multichannel.*``).  For the linearised loop ``dx' = J dx + xi``, ``J = diag(g'(Cx))
C`` at the fixed point x (held fixed, as App. A.4 does) and ``xi ~ N(0, sigma^2 1)``, the
stationary ``S = Sigma/sigma^2`` solves ``S = J S J^T + 1`` and ``I = 1/2 log2 det S``.
Exactly, ``dI/dJ = K = M J S / ln 2`` with ``M = J^T M J + S^{-1}``, and

    dI/dC_kl = g'(z_k) (K_kl - 2 d_k y_k x_l),   d_k = sum_j K_kj C_kj,  y = g(z), z = C x.

At diagonal ``C`` this is ``g'(z_k) kappa_k (delta_kl - 2 C_kk y_k x_l)`` with
``kappa_k = L_k/((1 - L_k^2) ln 2)``; absorbing the positive row factors into eps (as eq. 34
does) gives the ``"local"`` rule ``Delta C = eps (1 - 2 diag(C) y_t x_t^T)``: rule (35) on
the diagonal, anti-Hebbian decorrelation off it.  ``"lyapunov"`` uses the exact gradient
(any C) divided by ``tr(G' K)/2`` (= g' kappa of eq. 34 when C = c 1 and x_1 = x_2, so it
reduces to rule 35 per channel there); ``"diagonal"`` learns only C_11, C_22 by rule 35.

Measured behaviour (tests and ``paper_checks/checks/symbolic_learning.py``): "diagonal"
reaches c = 1.19105 per channel without noise; "local" keeps the off-diagonals near 0
with noise (decorrelation) but has no fixed point without noise (y_1 x_2 = 0 cannot hold
with both channels active) and its diagonal grows with eps (off-diagonal fluctuations);
"lyapunov" chases the stability edge of the linearisation (spectral radius of J -> 1,
often through rotation-like C), where the linearised MI diverges, as in 1-D (App. A.4).

The robot (:func:`~predinfo_theory.learning.robot.learn_arena`) is in :mod:`.robot`.

The ``"local"`` and ``"diagonal"`` rules run in the compiled kernel
:func:`predinfo_theory.simulate._rule_kernel.learn_loop_block` (numba, disk-cached).

May import: numpy, :mod:`predinfo_theory._progress`, :mod:`predinfo_theory._validation`,
:mod:`predinfo_theory._rng`,
:mod:`.common`, :mod:`predinfo_theory.simulate._rule_kernel` (inside :func:`learn_loop`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

from .._progress import progress_bar
from .._rng import chain_streams
from .._validation import as_finite_array, check_int, check_memory, check_positive
from .common import (
    BLOCK,
    MAX_RATE,
    LearningDiverged,
    _check_bounds,
    _infer_chains,
    _record_block,
    _schedule,
    block_steps,
)

__all__ = ["LoopLearningResult", "loop_mi_gradient", "learn_loop"]

RULES = ("local", "diagonal", "lyapunov")


def _lyapunov(J, Q):
    """Solve ``S = J S J^T + Q`` for stacks of 2x2 matrices (vectorised 4x4 solves).

    The one Lyapunov solver of the package: the linear loop's closed forms
    (:func:`predinfo_theory.coupled_loop.loop_gaussian_information`) use it too.
    """
    lead = J.shape[:-2]
    kron = np.einsum("...ij,...kl->...ikjl", J, J).reshape(*lead, 4, 4)
    A = np.eye(4) - kron
    return np.linalg.solve(A, Q.reshape(*lead, 4, 1)).reshape(*lead, 2, 2)


def loop_mi_gradient(C: ArrayLike, x: ArrayLike):
    """Linearised MI of the 2-channel loop and its gradient in C at fixed x (bits).

    Parameters
    ----------
    C : array_like, shape (..., 2, 2)
        Controller matrices.
    x : array_like, shape (..., 2)
        The point of linearisation (the fixed point), held fixed.

    Returns
    -------
    mi : ndarray, shape (...)
        ``1/2 log2 det S`` with ``S = J S J^T + 1``, ``J = diag(g'(Cx)) C``.
    grad : ndarray, shape (..., 2, 2)
        ``dI/dC`` (module docstring).
    K : ndarray, shape (..., 2, 2)
        ``dI/dJ = M J S / ln 2``.

    Raises
    ------
    ValueError
        C or x non-finite or of the wrong shape, stacks that do not broadcast, or a J
        whose spectral radius is >= 1 (no stationary state: the MI is undefined).

    Examples
    --------
    >>> mi, grad, _ = loop_mi_gradient(0.5 * np.eye(2), np.zeros(2))
    >>> bool(np.isclose(mi, -np.log2(1 - 0.25)))       # two channels of eq. 17
    True
    >>> bool(np.allclose(grad, np.eye(2) * 0.5 / (0.75 * np.log(2))))
    True
    """
    C = as_finite_array("C", C)
    x = as_finite_array("x", x)
    if C.shape[-2:] != (2, 2) or x.shape[-1:] != (2,):
        raise ValueError(f"C must have shape (..., 2, 2) and x (..., 2), got {C.shape} and "
                         f"{x.shape}")
    try:
        np.broadcast_shapes(C.shape[:-2], x.shape[:-1])
    except ValueError:
        raise ValueError(f"the stacks of C {C.shape} and x {x.shape} do not broadcast") from None
    gp = 1.0 - np.tanh(np.einsum("...ij,...j->...i", C, x)) ** 2
    rho = np.max(np.abs(np.linalg.eigvals(gp[..., :, None] * C)), axis=-1)
    if np.any(rho >= 1):  # no stationary state: S = J S J^T + 1 has no covariance solution
        i = np.unravel_index(int(np.argmax(rho >= 1)), np.shape(rho))
        at = f" at stack index {tuple(int(k) for k in i)}" if np.ndim(rho) else ""
        raise ValueError(
            "C has no stationary linearised loop at x: the spectral radius of "
            f"J = diag(g'(Cx)) C must be < 1, got {float(np.asarray(rho)[i]):.6g}{at} "
            f"(C of shape {C.shape})")
    return _mi_gradient(C, x)


def _mi_gradient(C, x):
    """:func:`loop_mi_gradient` without its checks, for the ``"lyapunov"`` rule's steps
    (kept as it was: past the stability edge it returns what the linear solves give)."""
    z = np.einsum("...ij,...j->...i", C, x)
    y = np.tanh(z)
    gp = 1.0 - y * y
    J = gp[..., :, None] * C
    eye = np.broadcast_to(np.eye(2), J.shape)
    S = _lyapunov(J, eye)
    M = _lyapunov(np.swapaxes(J, -1, -2), np.linalg.inv(S))
    K = M @ J @ S / math.log(2)
    d = np.sum(K * C, axis=-1)
    grad = gp[..., :, None] * (K - 2.0 * (d * y)[..., :, None] * x[..., None, :])
    det = np.linalg.det(S)
    ok = det > 0  # no stationary state (spectral radius >= 1): MI undefined
    mi = np.where(ok, 0.5 * np.log2(np.where(ok, det, 1.0)), np.nan)
    return mi, grad, K


@dataclasses.dataclass(frozen=True)
class LoopLearningResult:
    """Result of :func:`learn_loop`: ``t`` (n_recorded,), ``C_trace`` (n_recorded,
    n_chains, 2, 2), ``C_final`` and ``C_mean`` (n_chains, 2, 2; mean over the last
    ``average_last`` of the steps), ``x_final`` (n_chains, 2), ``settings``."""

    t: np.ndarray
    C_trace: np.ndarray
    C_final: np.ndarray
    C_mean: np.ndarray
    x_final: np.ndarray
    settings: dict

    def __repr__(self) -> str:
        C = np.asarray(self.C_mean)
        return (f"LoopLearningResult({np.asarray(self.t).size} records, {C.shape[0]} chains, "
                f"C_mean (chain mean) {np.round(C.mean(axis=0), 4).tolist()})")


def _per_chain_matrix(C0: ArrayLike, n_chains):
    C = as_finite_array("C0", C0)
    if C.shape == (2, 2):
        C = np.broadcast_to(C, (n_chains, 2, 2))
    if C.shape != (n_chains, 2, 2):
        raise ValueError(f"C0 must have shape (2, 2) or ({n_chains}, 2, 2), got {C.shape}")
    return C.copy()


def learn_loop(C0: ArrayLike, sigma: float, n_steps: int, *, eps, rule="local", n_chains=None,
               x0=None, decimate=None, average_last=0.5, rng=None, c_bounds=(-10.0, 10.0),
               progress=True):
    """Learn the 2x2 matrix C online on the loop ``x_{t+1} = tanh(C x_t) + sigma xi``.

    Parameters
    ----------
    C0 : array_like, shape (2, 2) or (n_chains, 2, 2)
    sigma : float
        Noise, >= 0 (independent per channel).
    n_steps : int >= 1
    eps : float > 0
    rule : {"local", "diagonal", "lyapunov"}
        See the module docstring; all three equal rule (35) per channel for diagonal C
        and equal channel states.
    n_chains : int, optional
        Default from ``C0`` (1 for a single matrix).
    x0 : array_like, shape (2,) or (n_chains, 2), optional
        Initial state; default uniform on ``[-1, 1]^2`` per chain from its state stream
        (the x_0 of :func:`predinfo_theory.simulate_loop` with the same ``rng``).
    decimate, average_last, rng, c_bounds
        As for :func:`predinfo_theory.learn_map` (bounds apply to every entry of C).
    progress : bool, default True
        tqdm progress bar over the steps, shown once the call has run a few seconds; the
        run can be interrupted (Ctrl-C) between blocks.

    Returns
    -------
    LoopLearningResult

    Raises
    ------
    ValueError
        Bad arguments.
    LearningDiverged
        (a RuntimeError, :mod:`predinfo_theory.exceptions`) if an entry of C leaves
        ``c_bounds``; it carries the trace so far.

    Examples
    --------
    >>> r = learn_loop(np.diag([1.5, 0.9]), 0.0, 20000, eps=0.01, rule="diagonal")
    >>> bool(np.allclose(np.diag(r.C_final[0]), 1.1910489389, atol=1e-8))
    True
    """
    if rule not in RULES:
        raise ValueError(f"rule must be one of {RULES}, got {rule!r}")
    if n_chains is None:
        n_chains = np.shape(C0)[0] if np.ndim(C0) == 3 else 1
    n_chains = _infer_chains(check_int("n_chains", n_chains, minimum=1))
    C = _per_chain_matrix(C0, n_chains)
    sigma = check_positive("sigma", sigma, allow_zero=True, maximum=MAX_RATE)
    eps = check_positive("eps", eps, maximum=MAX_RATE)
    n_steps = check_int("n_steps", n_steps, minimum=1)
    if not isinstance(progress, bool):
        raise ValueError(f"progress must be True or False, got {progress!r}")
    gens, state = chain_streams(rng, n_chains)
    if x0 is None:  # uniform on [-1, 1]^2, the same x_0 as simulate_loop for this rng
        x = np.stack([g.uniform(-1.0, 1.0, size=(1, 2))[0] for g in state])
    else:
        x = as_finite_array("x0", x0)
        if x.shape not in ((2,), (n_chains, 2)):
            raise ValueError(f"x0 must have shape (2,) or ({n_chains}, 2), got {x.shape}")
        x = np.broadcast_to(x, (n_chains, 2)).copy()
    decimate, average_last, avg_from = _schedule(n_steps, decimate, average_last)
    lo, hi = _check_bounds(c_bounds, C.ravel(), "C0")
    settings = dict(C0=C.copy(), sigma=sigma, eps=eps, rule=rule, x0=x.copy(),
                    n_steps=n_steps, decimate=decimate, average_last=average_last,
                    c_bounds=(lo, hi))
    bar = progress_bar(progress, n_steps, "learn_loop")
    try:
        if rule == "lyapunov":
            return _learn_loop_lyapunov(C, x, sigma, eps, n_steps, gens, decimate, avg_from,
                                        lo, hi, settings, bar)
        return _learn_loop_kernel(C, x, sigma, eps, rule, n_steps, n_chains, gens, decimate,
                                  avg_from, lo, hi, settings, bar)
    finally:
        bar.close()


def _learn_loop_kernel(C, x, sigma, eps, rule, n_steps, n_chains, gens, decimate, avg_from,
                       lo, hi, settings, bar):
    """The ``"local"`` and ``"diagonal"`` rules in the compiled kernel, block by block."""
    from ..simulate._rule_kernel import learn_loop_block  # numba loads on first use

    n_rec = n_steps // decimate + 1
    check_memory("n_steps / decimate * n_chains (the trace)", 32.0 * n_rec * n_chains,
                 alternative="a larger decimate or fewer chains per call")
    rec = np.empty((n_rec, n_chains, 2, 2))
    rec[0] = C
    sums, comp = np.zeros((4, n_chains)), np.zeros((4, n_chains))
    bad_step, bad_value = np.full(n_chains, -1, dtype=np.int64), np.zeros(n_chains)
    block = block_steps(2 * n_chains)
    noise = np.zeros((n_chains, 2 * min(block, n_steps)))
    done = 0
    while done < n_steps:
        nb = min(block, n_steps - done)
        if sigma > 0:
            for j, g in enumerate(gens):
                g.standard_normal(out=noise[j, :2 * nb])
        learn_loop_block(C, x, eps, sigma, rule == "diagonal", noise, done, nb, decimate,
                         avg_from, lo, hi, rec, sums, comp, bad_step, bad_value)
        if np.any(bad_step >= 0):
            steps = np.where(bad_step >= 0, bad_step, np.iinfo(np.int64).max)
            chain = int(np.argmin(steps))
            step = int(steps[chain])
            keep = step // decimate + 1
            raise _diverged(lo, hi, step, chain, float(bad_value[chain]), settings,
                            np.arange(keep) * decimate, rec[:keep].copy())
        done += nb
        bar.update(nb)
    C_mean = ((sums + comp) / (n_steps - avg_from)).T.reshape(n_chains, 2, 2)
    return LoopLearningResult(np.arange(n_rec) * decimate, rec, C.copy(), C_mean, x.copy(),
                              settings)


def _diverged(lo, hi, step, chain, value, settings, t, trace):
    return LearningDiverged(
        f"C left c_bounds [{lo}, {hi}] at step {step} in chain {chain} "
        f"(max |C| = {value!r}, eps = {settings['eps']!r}, sigma = {settings['sigma']!r}, "
        f"rule = {settings['rule']!r}, x0 = {settings['x0'][chain].tolist()}); eps may be "
        "too large", t=t, trace=trace, step=step, chain=chain, value=value)


def _learn_loop_lyapunov(C, x, sigma, eps, n_steps, gens, decimate, avg_from, lo, hi,
                         settings, bar):
    """The ``"lyapunov"`` rule, step by step in numpy: its exact gradient (4x4 solves per
    step, :func:`loop_mi_gradient`) costs far more than the loop step it drives."""
    n_chains = C.shape[0]
    rec_t, rec_C = [np.array([0])], [C[None].copy()]
    acc = np.zeros((n_chains, 2, 2))
    done = 0
    while done < n_steps:
        nb = min(BLOCK, n_steps - done)
        if sigma > 0:
            noise = sigma * np.stack([g.standard_normal((nb, 2)) for g in gens], axis=1)
        else:
            noise = np.zeros((nb, n_chains, 2))
        buf = np.empty((nb, n_chains, 2, 2))
        # a diverging gain overflows within the block; the check after it reports it
        with np.errstate(over="ignore", invalid="ignore"):
            for i in range(nb):
                y = np.tanh(np.einsum("nij,nj->ni", C, x))
                _, grad, K = _mi_gradient(C, x)
                nu = 0.5 * np.einsum("ni,nii->n", 1.0 - y * y, K)
                C = C + eps * (grad / nu[:, None, None])
                x = y + noise[i]
                buf[i] = C
                if not np.isfinite(C).all():
                    # the next gradient would fail on it: end the block here so the check
                    # below reports this step (the exact gradient is NaN past the edge)
                    nb, buf = i + 1, buf[:i + 1]
                    break
        bad = ~((buf >= lo) & (buf <= hi)).all(axis=(2, 3))
        steps, first = _record_block(buf, done, decimate, bad, rec_t, rec_C)
        if first is not None:
            row, chain = first
            raise _diverged(lo, hi, int(steps[row]), int(chain),
                            float(np.abs(buf[row, chain]).max()), settings,
                            np.concatenate(rec_t), np.concatenate(rec_C))
        for k in range(nb):  # in time order per chain: the same bits whatever n_chains
            if steps[k] > avg_from:
                acc += buf[k]
        done += nb
        bar.update(nb)
    return LoopLearningResult(np.concatenate(rec_t), np.concatenate(rec_C), C.copy(),
                              acc / (n_steps - avg_from), x.copy(), settings)
