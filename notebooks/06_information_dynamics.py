# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 6. The robot through the lenses of information dynamics
#
# The paper measures one number per sensor channel, the one-step MI $I(X_{t+1}; X_t)$
# (Sec. 4.2, Fig. 3), because for its model — the map $x_{t+1} = \tanh(c\,x_t) + \sigma\xi$,
# one per wheel, $C = c\,I$ (eq. 3) — that number *is* the predictive information
# (Appendix A.1).  The robot of notebook 4 is not that map: its wheels have inertia, slip
# and collide, and the body couples them.  Here we ask what the measures of information
# dynamics see in its sensor streams, and compare with the exact values of the model.
#
# **Terminology.**
#
# - **Predictive information** $\mathrm{PI}(k, l) = I(X_{t-k+1..t}; X_{t+1..t+l})$ (Sec. 2):
#   what $k$ past values tell about $l$ future ones.  For a Markov chain of order 1 every
#   $(k, l)$ gives the one-step MI (data processing, A.1); growth with $k, l$ is memory
#   beyond one step.
# - **Active information storage** $A(k) = I(X^{(k)}_t; X_{t+1})$ and **entropy rate**
#   $h(k) = H(X_{t+1} \mid X^{(k)}_t)$: $A(k) + h(k) = H(X)$.  For the map
#   $h(k) = \tfrac12 \log_2(2\pi e\sigma^2)$ for every $k$ (eq. 19).
# - **Transfer entropy** $T_{L\to R} = I(L^{(l)}_t; R_{t+1} \mid R^{(k)}_t)$ (Schreiber 2000):
#   what the left wheel's past adds to the right wheel's own past about its next value.
#   In the model the two channels are independent ($C$ diagonal), so $T = 0$ exactly.
# - **Estimators** (`predinfo_theory.information`): KSG nearest neighbours for MI, PI and
#   (Frenzel–Pompe) TE, Kozachenko–Leonenko for the differential entropy rate, Gaussian
#   (covariance) for long embeddings; permutation tests for significance.
# - **Exact model values** come from the transfer operator (notebook 3); the same values
#   are exact cases of the public test kit `predinfo_theory.testing` (`TanhMap`,
#   `check_estimator`) for testing estimators.

# %%
import matplotlib.pyplot as plt
import numpy as np

from predinfo_theory import (
    arena,
    exact_conditional_entropy,
    exact_mutual_information,
    mixing_time,
    simulate_loop,
)
from predinfo_theory.information import (
    KSG,
    EntropyRate,
    Gaussian,
    KozachenkoLeonenko,
    PredictiveInformation,
    TransferEntropy,
)

# %% [markdown]
# ## Size
#
# Four gains (below, at and above the bifurcation), one robot each, `N_STEPS = 10_000`
# steps of which the first `BURN = 1_000` are dropped: about 30 s in all.  More steps
# (`N_STEPS = 100_000`) shrink the estimators' spread by $\sqrt{10}$.

# %%
SIGMA = 0.06
GAINS = np.array([0.8, 1.0, 1.075, 1.2])
N_STEPS, BURN = 10_000, 1_000
SEED = 4
LENGTHS = (1, 2, 3)  # past = future lengths of the KSG predictive information
LONG = (1, 2, 4, 8)  # ... of the Gaussian one (cheap in high dimension)

# %% [markdown]
# ## The robot and its model, side by side
#
# The robot runs in the paper's arena (all gains in one vectorised call).  As a control,
# the model's two-channel loop $x_{t+1} = \tanh(C x_t) + \sigma\xi$ with $C = c I$ runs
# for as many steps: what the estimators report on it is what a perfectly Markov, uncoupled
# process of the same length gives.

# %%
r = arena.run(GAINS, SIGMA, N_STEPS, n_chains=1, rng=SEED, decimate=1, record_poses=False,
              progress=False)
robot = {c: r.sensors[BURN:, k, 0, :] for k, c in enumerate(GAINS)}  # (n, 2) per gain
model = {c: simulate_loop(c * np.eye(2), SIGMA, N_STEPS - BURN, n_chains=1, burn_in=BURN,
                          rng=SEED)[:, 0, :] for c in GAINS}
exact_pi = {c: exact_mutual_information(c, SIGMA) for c in GAINS}
exact_h = exact_conditional_entropy(1.0, SIGMA)  # independent of c (eq. 19)
for c in GAINS:
    print(f"c = {c:5.3f}: exact PI(k, l) = A(k) = {exact_pi[c]:.3f} bit for every k, l; "
          f"h(k) = {exact_h:.3f} bit; T = 0; model mixing time "
          f"{mixing_time(c, SIGMA):.3g} steps")

# %% [markdown]
# ## Transfer entropy between the wheels
#
# KSG (Frenzel–Pompe, $k = 4$), $k = l = 1$, both directions, with a permutation test
# of the Gaussian estimate (99 shuffles of the source history).

# %%
te = {}
for c in GAINS:
    for src, name in ((0, "L->R"), (1, "R->L")):
        for who, s in (("robot", robot[c]), ("model", model[c])):
            te[who, c, name] = TransferEntropy(1, 1).estimate(s[:, src], s[:, 1 - src],
                                                              KSG(4))
    sig = TransferEntropy(1, 1).significance(robot[c][:, 0], robot[c][:, 1], Gaussian(),
                                             99, rng=SEED)
    print(f"c = {c:5.3f}  robot T(L->R) = {te['robot', c, 'L->R']:+.4f}  "
          f"T(R->L) = {te['robot', c, 'R->L']:+.4f}  | model {te['model', c, 'L->R']:+.4f} "
          f"{te['model', c, 'R->L']:+.4f} (exact 0)  | Gaussian p = {sig.p_value:.2f}")

# %% [markdown]
# ## Predictive information for growing past and future
#
# Left wheel.  Dashed: the model's exact value, the same for every length (A.1).  KSG
# estimates drop slowly with the length (KSG is biased downwards in high dimension: $2k$
# dimensions here); the Gaussian estimate sees only linear memory but has no such bias.

# %%
pi_ksg = {c: [PredictiveInformation(k, k).estimate(robot[c][:, 0], KSG(4)) for k in LENGTHS]
          for c in GAINS}
pi_gauss = {c: [PredictiveInformation(k, k).estimate(robot[c][:, 0], Gaussian())
                for k in LONG] for c in GAINS}
pi_model = {c: PredictiveInformation(1, 1).estimate(model[c][:, 0], KSG(4)) for c in GAINS}
h_rate = {c: [EntropyRate(k).estimate(robot[c][:, 0], KozachenkoLeonenko(4)) for k in (1, 2)]
          for c in GAINS}

fig, axes = plt.subplots(1, len(GAINS), figsize=(15, 3.8), sharey=False)
for ax, c in zip(axes, GAINS, strict=True):
    ax.plot(LENGTHS, pi_ksg[c], "o-", label="robot, KSG")
    ax.plot(LONG, pi_gauss[c], "s:", label="robot, Gaussian")
    ax.axhline(exact_pi[c], color="k", ls="--", label="model, exact")
    ax.plot([1], [pi_model[c]], "k^", label="model run, KSG")
    ax.set(title=f"c = {c}", xlabel="past = future length k", xscale="log")
axes[0].set_ylabel("PI(k, k) [bit]")
axes[0].legend(fontsize=7)
plt.tight_layout()
print(" c      KSG PI(k,k) k=1,2,3        Gaussian PI k=1,2,4,8          exact   h(1), h(2)")
for c in GAINS:
    print(f"{c:5.3f}  {np.round(pi_ksg[c], 3)}  {np.round(pi_gauss[c], 3)}  "
          f"{exact_pi[c]:.3f}  {np.round(h_rate[c], 3)} (exact {exact_h:.3f})")

# %% [markdown]
# ## What the lenses show
#
# - **Transfer entropy** between the wheels is zero within the estimators' spread
#   ($|T| \lesssim 0.03$ bit, like the uncoupled model run): at these gains the body does
#   not make one wheel's past informative about the other's next value beyond its own
#   past.
# - **Memory**: the Gaussian predictive information grows by less than 0.05 bit from
#   $k = 1$ to $k = 8$ and $h(2) \approx h(1) \approx \tfrac12\log_2(2\pi e\sigma^2)$: at
#   $dt = 0.01$ the servos follow their targets within a step, and the noisy sensor process
#   is first-order Markov to this resolution — the paper's one-step reduction holds for
#   the robot too, rather than the loop carrying much memory beyond it.
# - **Below and at the bifurcation** ($c \le 1.075$) the robot's PI (KSG) is the model's
#   exact value to $\lesssim 0.1$ bit.  The Gaussian estimate overshoots by 0.4 bit at
#   $c = 1.075$, where the stationary density is already bimodal: the MI of a covariance
#   is not the MI of a non-Gaussian law (the test kit's bimodal cases catch exactly this).
#   **Above** ($c = 1.2$) the robot stays in one mode during
#   the run and its PI is about one bit below the exact value: the extra bit of eq. (26)
#   needs mode switches, which a run shorter than the mixing time does not see (notebook 3).

# %%
for c in GAINS:
    for name in ("L->R", "R->L"):
        assert abs(te["robot", c, name]) < 0.05, (c, name, te["robot", c, name])
        assert abs(te["model", c, name]) < 0.05, (c, name, te["model", c, name])
    assert pi_gauss[c][-1] - pi_gauss[c][0] < 0.05, (c, pi_gauss[c])
    assert abs(h_rate[c][0] - exact_h) < 0.1, (c, h_rate[c])
for c in (0.8, 1.0, 1.075):
    assert abs(pi_ksg[c][0] - exact_pi[c]) < 0.1, (c, pi_ksg[c][0], exact_pi[c])
for c in (0.8, 1.0):  # the model run mixes (mixing time < 100 steps): KSG finds the exact MI
    assert abs(pi_model[c] - exact_pi[c]) < 0.1, (c, pi_model[c], exact_pi[c])
assert abs(exact_pi[1.2] - pi_ksg[1.2][0] - 1.0) < 0.15, (exact_pi[1.2], pi_ksg[1.2][0])
print("all checks passed")
