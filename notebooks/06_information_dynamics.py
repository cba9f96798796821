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
# **Prerequisites.** Notebooks 2-4 (predictive information of a Markov chain, the exact
# MI, the arena robot); conditional mutual information; kNN (KSG,
# Kozachenko-Leonenko) estimators; permutation tests.
#
# **Learning objectives.** After this unit you can
# 1. measure transfer entropy, predictive information, active storage and entropy rate
#    of the robot's wheel sensors and compare them with the model's exact values;
# 2. test for memory beyond one step with the conditional MI
#    $I(X_{t+1}; X_{t-1}\mid X_t)$ and a permutation null, and state the result as
#    what the test can and cannot detect at this run length;
# 3. explain why a Gaussian (covariance) estimate misreads a bimodal process.
#
# **Class time.** 70 min (35 min walkthrough, 35 min exercises).  Symbols and terms: the
# shared glossary `docs/glossary.md` (*Glossary and notation* in the docs); entropies here
# are *differential*.  Wheel 1 = left = index 0, wheel 2 = right = index 1; $k$ is the
# past (for TE: target-history) length, $l$ the future (for TE: source-history) length.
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
    ConditionalMutualInformation,
    EntropyRate,
    Gaussian,
    KozachenkoLeonenko,
    PredictiveInformation,
    TransferEntropy,
)
from predinfo_theory.simulate import simulate_linear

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
N_PERM = 19  # permutations of the Markov test (p >= 1/20)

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
#   $k = 1$ to $k = 8$ and $h(2) \approx h(1) \approx \tfrac12\log_2(2\pi e\sigma^2)$.
#   That is *linear* evidence only (a covariance cannot see nonlinear memory), so it
#   cannot settle the paper's remark that "the physical [system] is non-Markovian"
#   (Sec. 6).  The direct test follows.
# - **Below and at the bifurcation** ($c \le 1.075$) the robot's PI (KSG) is the model's
#   exact value to $\lesssim 0.1$ bit.  The Gaussian estimate overshoots by 0.4 bit at
#   $c = 1.075$, where the stationary density is already bimodal: the MI of a covariance
#   is not the MI of a non-Gaussian law (the test kit's bimodal cases catch exactly this).
#   **Above** ($c = 1.2$) the robot stays in one mode during
#   the run and its PI is about one bit below the exact value: the extra bit of eq. (26)
#   needs mode switches, which a run shorter than the mixing time does not see (notebook 3).

# %% [markdown]
# ## A direct Markov test: $I(X_{t+1}; X_{t-1} \mid X_t)$
#
# For a first-order Markov chain the value two steps back adds nothing once the present is
# known: $I(X_{t+1}; X_{t-1}\mid X_t) = 0$.  KSG estimates this conditional MI (left
# wheel); a permutation null (`ConditionalMutualInformation.significance`, rows of
# $X_{t-1}$ permuted, `N_PERM` shuffles) shows what "zero" looks like for this estimator
# at this length.  The model run (Markov by construction) is the control.

# %%
cmi = ConditionalMutualInformation()
markov = {}
for c in GAINS:
    for who, s_ in (("robot", robot[c]), ("model", model[c])):
        x = s_[:, 0]
        markov[who, c] = cmi.significance(x[2:], x[:-2], x[1:-1], KSG(4), N_PERM, rng=SEED)
    res = markov["robot", c]
    print(f"c = {c:5.3f}: robot I(X_t+1; X_t-1 | X_t) = {res.estimate:+.4f} bit (p = "
          f"{res.p_value:.2f}, null 95 % {np.quantile(res.null_distribution, 0.95):+.4f});"
          f"  model {markov['model', c].estimate:+.4f} (p = {markov['model', c].p_value:.2f})")

# %% [markdown]
# - **Memory** beyond one step is **not detectable at this resolution**: at every gain
#   the robot's $I(X_{t+1}; X_{t-1}\mid X_t)$ is within about 0.03 bit of zero, like the
#   Markov model run; where it falls at the edge of the permutation null (a $p$ of 0.05
#   is the smallest 19 shuffles can give, and four gains are tested) the excess over the
#   null is a hundredth of a bit, compared with 0.3 bit for the non-Markov control of
#   Exercise 1.  With $9\,000$ samples
#   and KSG this rules out memory of more than a few hundredths of a bit two steps back; it
#   does not show that the robot is Markov (longer runs, longer pasts and other
#   resolutions could find memory, and the paper's remark is about the physical system as
#   a whole).  The paper's one-step measurement is therefore not contradicted at this
#   resolution (for the Markov model, PI = one-step MI holds by construction:
#   [report `A.1.simulation`: verified]).


# %%
for c in GAINS:
    for name in ("L->R", "R->L"):
        assert abs(te["robot", c, name]) < 0.05, (c, name, te["robot", c, name])
        assert abs(te["model", c, name]) < 0.05, (c, name, te["model", c, name])
    assert pi_gauss[c][-1] - pi_gauss[c][0] < 0.05, (c, pi_gauss[c])
    assert abs(h_rate[c][0] - exact_h) < 0.1, (c, h_rate[c])
    for who in ("robot", "model"):  # no memory two steps back detectable (KSG, 9000 samples)
        assert abs(markov[who, c].estimate) < 0.04, (who, c, markov[who, c].estimate)
def near(value):
    """The grid gain nearest to ``value`` (dict keys are grid values; any grid works)."""
    return GAINS[int(np.argmin(np.abs(GAINS - value)))]


for c in map(near, (0.8, 1.0, 1.075)):
    assert abs(pi_ksg[c][0] - exact_pi[c]) < 0.1, (c, pi_ksg[c][0], exact_pi[c])
for c in map(near, (0.8, 1.0)):  # the model run mixes (mixing time < 100 steps): KSG exact
    assert abs(pi_model[c] - exact_pi[c]) < 0.1, (c, pi_model[c], exact_pi[c])
c_hi = near(1.2)
assert abs(exact_pi[c_hi] - pi_ksg[c_hi][0] - 1.0) < 0.15, (exact_pi[c_hi], pi_ksg[c_hi][0])
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (the Markov test can see memory)
# Apply the same test to a process that is *not* Markov: the sum of two independent
# AR(1) channels ($c = 0.9$ and $c = -0.6$, `predinfo_theory.simulate.simulate_linear`,
# as in notebook 2), 9 000 samples.  Is $I(X_{t+1}; X_{t-1}\mid X_t)$ outside the
# permutation null?  What does that tell you about the test's power on the robot?
#
# ### Exercise 2 (resolution depends on the run length)
# Repeat the robot's test at $c \approx 1.0$ on only the first 2 000 samples.  How does
# the 95 % quantile of the null change?  What is the smallest memory you could detect?
#
# ### Exercise 3 (a covariance misreads a bimodal law)
# At $c \approx 1.075$ compare the Gaussian estimate PI(1, 1) of the robot with KSG's and
# with the exact value.  Why does the Gaussian estimator overshoot where the stationary
# density is bimodal, and why does it not at $c = 0.8$?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: the Markov test on a non-Markov control
pair = simulate_linear(np.array([0.9, -0.6]), 1.0, N_STEPS - BURN, rng=SEED)[:, :, 0]
y = pair.sum(axis=1)
ctrl = cmi.significance(y[2:], y[:-2], y[1:-1], KSG(4), N_PERM, rng=SEED)
print(f"sum of two AR(1): I(Y_t+1; Y_t-1 | Y_t) = {ctrl.estimate:.4f} bit, p = "
      f"{ctrl.p_value:.2f}, null max {ctrl.null_distribution.max():+.4f}")
# Answer: clearly outside the null (a tenth of a bit or more, p at its minimum 1/20): the
# test has the power to see memory of this size at this length, so the robot's memory
# two steps back, if any, is much smaller.
assert ctrl.estimate > ctrl.null_distribution.max() + 0.02 and ctrl.p_value <= 0.05

# %%
# Exercise 2: the same test on 2 000 samples
x_short = robot[near(1.0)][:2000, 0]
short = cmi.significance(x_short[2:], x_short[:-2], x_short[1:-1], KSG(4), N_PERM, rng=SEED)
q_short = np.quantile(short.null_distribution, 0.95)
q_long = np.quantile(markov["robot", near(1.0)].null_distribution, 0.95)
print(f"95 % null quantile: 2000 samples {q_short:+.4f}, {len(robot[near(1.0)])} samples "
      f"{q_long:+.4f} bit; estimate on 2000 samples {short.estimate:+.4f}")
# Answer: the null is at least as wide on fewer samples (KSG's spread grows as n falls),
# so the smallest detectable memory grows: "not detectable" is always "at this
# resolution" (here about 0.015-0.02 bit).
assert np.ptp(short.null_distribution) > np.ptp(markov["robot", near(1.0)].null_distribution)

# %%
# Exercise 3: Gaussian vs KSG where the density is bimodal
c_b, c_l = near(1.075), near(0.8)
print(f"c = {c_b:g}: Gaussian PI(1,1) {pi_gauss[c_b][0]:.3f}, KSG {pi_ksg[c_b][0]:.3f}, exact "
      f"{exact_pi[c_b]:.3f} bit;  c = {c_l:g}: Gaussian {pi_gauss[c_l][0]:.3f}, exact "
      f"{exact_pi[c_l]:.3f}")
# Answer: the Gaussian estimator computes -1/2 log2(1 - rho^2) from the correlation; a
# bimodal process switching rarely between +-u has a correlation near 1 (the mode
# persists), which the formula turns into a large MI, while the true MI counts the mode
# as one extra bit at most.  At c = 0.8 the law is nearly Gaussian and both agree.
assert pi_gauss[c_b][0] - exact_pi[c_b] > 0.2
assert abs(pi_gauss[c_l][0] - exact_pi[c_l]) < 0.1

