"""Independent route: long simulate_loop runs with KSG estimates converge to the exact values.

The exact per-wheel MI and transfer entropy come from the transfer operator; the estimates
from simulated series of the same loop, with the chain rule for the transfer entropy,
``T_{2->1} = I(X_1'; (X_1, X_2)) - I(X_1'; X_1)`` (two KSG estimates).
"""

import numpy as np
import pytest

from predinfo_theory import KSG, simulate_loop
from predinfo_theory.coupled_loop import loop_ground_truth

C_ONE_WAY = np.array([[0.6, 0.5], [0.0, 0.6]])
SIGMA = 0.2


def _estimates(n, seed):
    x = simulate_loop(C_ONE_WAY, SIGMA, n + 1, burn_in=500, rng=seed)[:, 0, :]
    nxt, now = x[1:, 0], x[:-1]
    k = KSG(k=4)
    mi = k.estimate(nxt, now[:, 0])
    return np.array([mi, k.estimate(nxt[:, None], now) - mi])


@pytest.mark.slow
def test_ksg_estimates_converge_to_the_exact_wheel_mi_and_transfer_entropy():
    truth = {c["quantity"]: c["value"] for c in loop_ground_truth(SIGMA, names=["one_way"])}
    exact = np.array([truth["wheel_mi_1"], truth["te_2->1"]])
    errs = {n: np.array([_estimates(n, seed) - exact for seed in range(4)])
            for n in (2000, 40000)}
    mae = {n: np.mean(np.abs(e), axis=0) for n, e in errs.items()}
    # KSG's error at n samples ~ n^-1/2 (sd ~0.02 bit at 2000, measured); 20x more samples:
    # the mean absolute error over 4 seeds must shrink, and at 40000 be below 0.015 bit
    # (~3 sd of one estimate there, with the Markov-chain correlation of the samples)
    assert np.all(mae[40000] < mae[2000]), mae
    assert np.all(mae[40000] < 0.015), mae
