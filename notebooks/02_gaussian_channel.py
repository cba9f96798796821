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
# # 2. Predictive information of the Gaussian channel (eqs 11-22, A.1, A.2)
#
# Ay et al. (2008), Section 3 and Appendix A.1-A.2.  Equations 11-14 and 17-22 are lost
# in the extracted text; `predinfo_theory.derivations.gaussian` reconstructs each one from
# the surrounding text and *derives* it with sympy (integration, not restatement).
#
# **Terminology.**
#
# - **Linear Gaussian channel** (eq. 11): $x_{t+1} = c\,x_t + \xi_{t+1}$ with white
#   Gaussian noise $\xi \sim N(0, \sigma^2)$ (eq. 12) and $|c| < 1$: the linearisation of
#   the loop of notebook 1 around $x^* = 0$.  It is an AR(1) process.
# - **Stationary density** (eq. 13): $p(x) = N(0, \sigma^2/(1-c^2))$, the distribution
#   that the dynamics leaves invariant.  **Transition density** (eq. 14):
#   $p(x_{t+1}\mid x_t) = N(c\,x_t, \sigma^2)$.  **Joint density** (eq. 15): their product.
# - **Mutual information** (MI, eq. 16): $I(X_{t+1}; X_t) =
#   \langle \log_2 p(x_{t+1}\mid x_t) / p(x_{t+1}) \rangle$, in **bits**: how much knowing
#   the present reduces the uncertainty about the next value.
# - **Differential entropy** $H(X) = -\int p \log_2 p$, **conditional entropy**
#   $H(X_{t+1}\mid X_t)$, **joint entropy** $H(X_{t+1}, X_t)$ (eqs 18-22); in the
#   stationary state $I = 2H(X) - H(X_{t+1}, X_t)$ (eq. 22).
# - **Predictive information** (Sec. 1, App. A.1): the MI between a block of $k$ past
#   values and $l$ future values.  For a **Markov** process (the future depends on the past
#   only through the present) it equals the one-step MI, whatever $k$ and $l$.
# - **Estimators** (how an MI is measured from a finite series): `Binned` (plug-in
#   histogram, the paper's method with 30 bins, Sec. 4.2), `Gaussian` (from the sample
#   covariance; exact for Gaussian data), `KSG` (Kraskov-Stögbauer-Grassberger nearest
#   neighbours).
#
# The result used throughout the paper is eq. (17): $I = -\tfrac12\log_2(1 - c^2)$.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from predinfo_theory import (
    KSG,
    Binned,
    Gaussian,
    mi_gaussian,
    mutual_information,
    predictive_information,
)
from predinfo_theory.display import show_derivation  # derive(paper_id), then display it
from predinfo_theory.simulate import simulate_linear

sp.init_printing(use_latex="mathjax")  # LaTeX rendered by the browser

# %% [markdown]
# ## Size of the run
#
# $n = 2\times10^5$ samples per gain make the Gaussian and binned estimates accurate to
# about 0.005 bit; KSG is run on $2\times10^4$ samples (it costs $O(n \log n)$ with a larger
# constant).  The paper's runs are $6\times10^5$ steps (Fig. 3); set `N_SAMPLES = 600_000`
# to match (about 3x slower).

# %%
SIGMA = 1.0  # the MI of the linear channel does not depend on sigma (scale invariance)
N_SAMPLES = 200_000
N_KSG = 20_000
C_GRID = np.array([0.1, 0.3, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95])
SEED = 11

# %% [markdown]
# ## The derivation, step by step
#
# **Eq. (13)**, the stationary density: sympy checks that $N(0, \sigma^2/(1-c^2))$ is left
# invariant by the transition kernel (eq. 14), i.e. $\int p(x'\mid x)\,p(x)\,dx = p(x')$.

# %%
d13 = show_derivation("eq13")

# %% [markdown]
# **Eq. (15)**, the joint density in the stationary state, and **eq. (16)**, the MI as a
# double integral; evaluating it gives **eq. (17)**.  (Inside the derivation the positive
# symbol $w$ stands for $1 - c^2$, which restricts to $0 < c < 1$.)

# %%
d15 = show_derivation("eq15")

# %%
d16 = show_derivation("eq16")

# %%
d17 = show_derivation("eq17")

# %% [markdown]
# **Eqs (18)-(22)**: the entropies.  $H(X) = \tfrac12\log_2(2\pi e\,\sigma^2/(1-c^2))$,
# $H(X_{t+1}\mid X_t) = \tfrac12\log_2(2\pi e\,\sigma^2)$ (the noise entropy), and the
# "general expression" (22) $I = 2H(X) - H(X_{t+1},X_t)$ gives eq. (17) again.

# %%
d_entropies = {k: show_derivation(k) for k in ("eq18", "eq19", "eq20", "eq22")}

# %% [markdown]
# **Appendix A.2** computes the joint entropy by hand.  The derivation confirms the
# quadratic-form integral $=1$ but finds the printed
# $H(X,S) = \log_2(2\pi\sigma^2) - \tfrac12\log_2(1-c^2) + 1$ wrong in bits: the last term
# is $\log_2 e$ (the "$+1$" is right only in nats).  The final MI of A.2 is nevertheless
# right, because the same slip cancels against $H(X)$: an **erratum** of an intermediate
# line.

# %%
d_joint = show_derivation("A.2.joint_entropy")

# %%
d_a2mi = show_derivation("A.2.mi")

# %% [markdown]
# **Appendix A.1**: for the AR(1) chain the autocovariance is
# $\gamma(k) = c^k \sigma^2/(1-c^2)$, and the Gaussian predictive information of a
# $k$-block past and an $l$-block future is
# $\tfrac12\log_2(\det S_\text{past}\det S_\text{future}/\det S_\text{joint})$.  The ratio is
# exactly $1/(1-c^2)$ for every $k, l \le 3$: the full predictive information is the
# one-step MI.

# %%
d_a1 = show_derivation("A.1")

# %%
d_a1s = show_derivation("A.1.symbolic")

# %% [markdown]
# ## The closed form and the simulation
#
# `mi_gaussian(c)` is the numpy twin of the sympy result of eq. (17) (lambdified once in
# `predinfo_theory.closed_form`).  We simulate the channel for a grid of gains (one call,
# all gains at once, started in the stationary density) and estimate the one-step MI
# with the three estimators.

# %%
X = simulate_linear(C_GRID, SIGMA, N_SAMPLES, rng=SEED)[:, :, 0]  # (N_SAMPLES, n_gains)
estimators = {"Gaussian": Gaussian(), "Binned(30)": Binned(30), "KSG(k=4)": KSG(4)}
est = {name: np.empty(len(C_GRID)) for name in estimators}
for j in range(len(C_GRID)):
    x = X[:, j]
    for name, e in estimators.items():
        n = N_KSG if name.startswith("KSG") else N_SAMPLES
        est[name][j] = mutual_information(x[1:n], x[: n - 1], e)
truth = mi_gaussian(C_GRID)

c_fine = np.linspace(0, 0.97, 200)
fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4))
ax.plot(c_fine, mi_gaussian(c_fine), "k", label="eq. (17)  $-\\frac{1}{2}\\log_2(1-c^2)$")
for (name, v), m in zip(est.items(), "os^", strict=True):
    ax.plot(C_GRID, v, m, mfc="none", label=name)
ax.set(xlabel="c", ylabel="I(X$_{t+1}$; X$_t$)  [bit]", title="Gaussian channel: MI")
ax.legend(fontsize=8)
for (name, v), m in zip(est.items(), "os^", strict=True):
    ax2.plot(C_GRID, v - truth, m + "-", mfc="none", label=name)
ax2.axhline(0, color="k", lw=0.8)
ax2.set(xlabel="c", ylabel="estimate - eq. (17)  [bit]", title="estimator error")
ax2.legend(fontsize=8)
plt.tight_layout()
print("c      eq17    " + "  ".join(f"{k:>10}" for k in est))
for j, c in enumerate(C_GRID):
    print(f"{c:4.2f}  {truth[j]:.4f}  " + "  ".join(f"{est[k][j]:10.4f}" for k in est))

# %% [markdown]
# The Gaussian estimator is essentially exact here (the data are Gaussian).  The binned
# plug-in estimator **underestimates** for strong coupling: with 30 bins over the data
# range the bin width becomes comparable with the conditional spread $\sigma$, and
# coarse-graining destroys information (data processing inequality).  Finer bins remove
# that bias but add the opposite, finite-sample bias $\approx (m-1)^2/(2N\ln 2)$ bits for
# $m$ occupied bins per axis; the Miller-Madow correction removes most of the latter.

# %%
x95 = X[:, list(C_GRID).index(0.95)]
bins_list = [10, 20, 30, 60, 120]
plain = [mutual_information(x95[1:], x95[:-1], Binned(b)) for b in bins_list]
mm = [mutual_information(x95[1:], x95[:-1], Binned(b, miller_madow=True)) for b in bins_list]
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.semilogx(bins_list, plain, "o-", label="plug-in")
ax.semilogx(bins_list, mm, "s-", label="Miller-Madow")
ax.axhline(mi_gaussian(0.95), color="k", label="eq. (17)")
ax.set(xlabel="bins per axis", ylabel="MI [bit]", title="binned MI at c = 0.95")
ax.legend()
plt.tight_layout()

# %% [markdown]
# **Eq. (16) as an expectation**: the MI is the average of the *local* (pointwise) MI
# $\log_2 p(x_{t+1}\mid x_t)/p(x_{t+1})$ over the stationary joint density.  The local
# values scatter widely (some are negative); their mean is the MI.

# %%
x8 = X[:, list(C_GRID).index(0.8)]
local = Gaussian().local(x8[1:], x8[:-1])
fig, ax = plt.subplots(figsize=(5.5, 3.5))
ax.hist(local, bins=200, density=True)
ax.axvline(local.mean(), color="k", label=f"mean = {local.mean():.4f} bit")
ax.set(xlabel="local MI [bit]", title="c = 0.8: pointwise MI (eq. 16)", xlim=(-4, 3))
ax.legend()
plt.tight_layout()

# %% [markdown]
# ## Appendix A.1 by simulation: past and future blocks
#
# For the Markov chain the Gaussian estimate of $I(\text{past}_k; \text{future}_l)$ does not
# grow with $k$ or $l$.  As a **control**, the sum of two independent AR(1) channels
# ($c = 0.9$ and $c = -0.6$) is *not* Markov (it is an ARMA(2,1) process): its predictive
# information grows with the block lengths.

# %%
blocks = [(1, 1), (1, 2), (2, 1), (2, 2), (3, 3), (5, 5)]
pi_markov = {kl: predictive_information(x8, *kl, "gaussian") for kl in blocks}
pair = simulate_linear(np.array([0.9, -0.6]), SIGMA, N_SAMPLES, rng=SEED + 1)[:, :, 0]
y_sum = pair.sum(axis=1)  # not Markov: the two hidden components are mixed
pi_sum = {kl: predictive_information(y_sum, *kl, "gaussian") for kl in blocks}

fig, ax = plt.subplots(figsize=(6, 4))
labels = [f"k={k}, l={l}" for k, l in blocks]
ax.plot(labels, list(pi_markov.values()), "o-", label="AR(1), c = 0.8 (Markov)")
ax.plot(labels, list(pi_sum.values()), "s-", label="sum of two AR(1) (not Markov)")
ax.axhline(mi_gaussian(0.8), color="k", lw=0.8, ls=":", label="eq. (17) at c = 0.8")
ax.set(ylabel="I(past$_k$; future$_l$)  [bit]", title="predictive information (App. A.1)")
ax.legend(fontsize=8)
plt.tight_layout()

# %% [markdown]
# ## Checks against analytic truth
#
# Tolerances: with $n = 2\times10^5$ correlated samples the standard deviation of the
# Gaussian MI estimate is $\lesssim 0.005$ bit for $c \le 0.95$ (delta method:
# $\mathrm{sd}(\hat\rho) \approx (1-\rho^2)\sqrt{(1+\rho^2)/(n(1-\rho^2))}$ times
# $dI/d\rho$), so 0.02 bit is a 4-sigma bound.  The 30-bin plug-in estimate is held to
# 0.02 bit only for $c \le 0.8$, where its discretisation bias is below 0.015 bit
# (measured above).  KSG on $2\times10^4$ samples is unbiased here but noisy, the more so
# the stronger the correlation (fewer effectively independent samples): over 8 seeds its
# standard deviation was 0.0065, 0.009, 0.017, 0.034 bit at $c$ = 0.5, 0.8, 0.9, 0.95, and
# it is held to 4 of these standard deviations.  The Markov block estimates agree with the
# one-step MI to 0.02 bit; the non-Markov control must grow by more than 0.05 bit from
# $(1,1)$ to $(5,5)$.

# %%
for d in (d13, d15, d16, d17, *d_entropies.values(), d_a2mi, d_a1, d_a1s):
    assert d.agrees, d.id
assert not d_joint.agrees and d_joint.corrected is not None  # the "+1" of A.2 (bits)
assert abs(mi_gaussian(0.8) - (-0.5 * np.log2(1 - 0.64))) < 1e-14

assert np.all(np.abs(est["Gaussian"] - truth) < 0.02), est["Gaussian"] - truth
weak = C_GRID <= 0.8
assert np.all(np.abs(est["Binned(30)"][weak] - truth[weak]) < 0.02)
assert np.all(est["Binned(30)"][~weak] < truth[~weak])  # coarse bins lose information
ksg_sd = np.interp(C_GRID, [0.5, 0.8, 0.9, 0.95], [0.0065, 0.009, 0.017, 0.034])
assert np.all(np.abs(est["KSG(k=4)"] - truth) < 4 * ksg_sd), est["KSG(k=4)"] - truth

var_theory = SIGMA**2 / (1 - C_GRID**2)  # eq. (13); relative sd of the sample variance
assert np.all(np.abs(X.var(axis=0) / var_theory - 1) < 0.05)  # ~ sqrt(2(1+c^2)/(n(1-c^2)))

assert abs(local.mean() - est["Gaussian"][list(C_GRID).index(0.8)]) < 1e-9
for kl, v in pi_markov.items():
    assert abs(v - mi_gaussian(0.8)) < 0.02, (kl, v)
assert pi_sum[(5, 5)] > pi_sum[(1, 1)] + 0.05
print("all checks passed")
