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
# the surrounding text and *derives* it with sympy (integration, not restatement).  For
# those equations the "printed" side below is the library's **reconstruction**, not the
# paper's print, and agreement says the derivation matches the reconstruction
# ([report `eq17`: extraction]: the report claims nothing about the lost print).
#
# **Prerequisites.** Gaussian integrals and differential entropy; AR(1) processes and
# Markov chains; histograms and nearest-neighbour (kNN) estimators at the level of "what
# they count"; notebook 1 (the loop and its linearisation around $x^* = 0$).
#
# **Learning objectives.** After this unit you can
# 1. derive $I = -\tfrac12\log_2(1-c^2)$ (eq. 17) from the stationary and transition
#    densities, and say which printed line of A.2 is wrong and in which units it is right;
# 2. estimate the MI of a simulated channel with the Gaussian, binned and KSG estimators
#    and explain the sign and size of each one's error (discretisation vs finite-sample
#    bias, spread over seeds, correlated errors from shared noise);
# 3. show that the predictive information of a Markov chain does not grow with the block
#    lengths $k, l$, and that it does for a non-Markov control.
#
# **Class time.** 90 min (50 min derivation and estimators, 40 min exercises).  Symbols
# and terms: the shared glossary `docs/glossary.md` (*Glossary and notation* in the docs);
# entropies here are *differential* (bits, can be negative).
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
from IPython.display import display

from paper_checks import baseline
from predinfo_theory import (
    KSG,
    Binned,
    Gaussian,
    mi_gaussian,
    mutual_information,
    predictive_information,
)
from predinfo_theory.derivations import derive
from predinfo_theory.simulate import simulate_linear

sp.init_printing(use_latex="mathjax")  # LaTeX rendered by the browser

REPORT = {row: st["paper"] for row, st in baseline.load().items()}  # the report's statuses


def show(paper_id):
    """derive(paper_id) and display it, naming the compared side as the report does: the
    paper's printed form, or the library's reconstruction of an equation lost from the text
    (report status `extraction`).  (`display.show_derivation` always says "printed".)"""
    d = derive(paper_id)
    lost = REPORT.get(paper_id) == "extraction"
    side = "the reconstruction (equation lost from the text)" if lost else "the printed form"
    print(f"[{d.id}]  report: {REPORT.get(paper_id, '-')};  derived form agrees with {side}: "
          f"{d.agrees}")
    print("reconstruction:" if lost else "printed:")
    display(d.printed)
    print("derived:")
    display(d.derived)
    for name, value in d.steps.items():
        print(f"  step: {name}")
        display(value)
    if d.corrected is not None:
        print("corrected form:")
        display(d.corrected)
    print("note:", d.note)
    return d


def at(value, grid=None):
    """Index of the grid value nearest to ``value`` (a changed grid never breaks a cell)."""
    return int(np.argmin(np.abs(np.asarray(C_GRID if grid is None else grid) - value)))


# %% [markdown]
# ## Size of the run
#
# $n = 2\times10^5$ samples per gain: the Gaussian estimate then has a standard deviation
# over seeds of 0.001-0.009 bit (0.0063 at $c = 0.9$, 0.0093 at $c = 0.95$, growing with
# $c$); the 30-bin estimate has, besides its spread, a *discretisation bias* that reaches
# $-0.085$ bit at $c = 0.95$ (table below).  KSG is run on $2\times10^4$ samples (it costs
# $O(n \log n)$ with a larger constant).  Cells below look gains up by the nearest grid
# value (`at(0.95)`), so any grid works.  The paper's runs are $6\times10^5$ steps
# (Fig. 3); set `N_SAMPLES = 600_000`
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
# **Eq. (13)**, the stationary density ([report `eq13`: extraction], so the compared side
# is a reconstruction): sympy checks that $N(0, \sigma^2/(1-c^2))$ is left
# invariant by the transition kernel (eq. 14), i.e. $\int p(x'\mid x)\,p(x)\,dx = p(x')$.

# %%
d13 = show("eq13")

# %% [markdown]
# **Eq. (15)**, the joint density in the stationary state, and **eq. (16)**, the MI as a
# double integral ([report `eq15`: verified], [report `eq16`: verified]: these two are
# printed); evaluating it gives **eq. (17)** (lost from the text: reconstruction).
# (Inside the derivation the positive
# symbol $w$ stands for $1 - c^2$, which restricts to $0 < c < 1$.)

# %%
d15 = show("eq15")

# %%
d16 = show("eq16")

# %%
d17 = show("eq17")

# %% [markdown]
# **Eqs (18)-(22)**: the entropies.  $H(X) = \tfrac12\log_2(2\pi e\,\sigma^2/(1-c^2))$,
# $H(X_{t+1}\mid X_t) = \tfrac12\log_2(2\pi e\,\sigma^2)$ (the noise entropy), and the
# "general expression" (22) $I = 2H(X) - H(X_{t+1},X_t)$ gives eq. (17) again.  All four
# are lost from the text ([report `eq18`: extraction], [report `eq22`: extraction]): the
# derivations agree with the library's reconstructions.

# %%
d_entropies = {k: show(k) for k in ("eq18", "eq19", "eq20", "eq22")}

# %% [markdown]
# **Appendix A.2** computes the joint entropy by hand.  The derivation confirms the
# quadratic-form integral $=1$ but finds the printed
# $H(X,S) = \log_2(2\pi\sigma^2) - \tfrac12\log_2(1-c^2) + 1$ wrong in bits: the last term
# is $\log_2 e$ (the "$+1$" is right only in nats) [report `A.2.joint_entropy`: erratum].
# The final MI of A.2 is right [report `A.2.mi`: verified]; whether the slip *cancels*
# depends on a line we cannot read: the start of A.2, with $H(X)$, is lost
# [report `A.2`: extraction].  If $H(X)$ was also written in nats the "+1" cancels; with
# $H(X)$ in bits and the printed $H(X,S)$ the MI would be off by $\log_2 e - 1 = 0.44$ bit
# (Exercise 4).  So: an erratum of an intermediate line, with a correct end result.

# %%
d_joint = show("A.2.joint_entropy")

# %%
d_a2mi = show("A.2.mi")

# %% [markdown]
# **Appendix A.1**: for the AR(1) chain the autocovariance is
# $\gamma(k) = c^k \sigma^2/(1-c^2)$, and the Gaussian predictive information of a
# $k$-block past and an $l$-block future is
# $\tfrac12\log_2(\det S_\text{past}\det S_\text{future}/\det S_\text{joint})$.  The ratio is
# exactly $1/(1-c^2)$ for every $k, l \le 3$: the full predictive information is the
# one-step MI [report `A.1`: verified].

# %%
d_a1 = show("A.1")

# %%
d_a1s = show("A.1.symbolic")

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
# sd over seeds of the Gaussian estimate (delta method, Bartlett: sd(rho) ~ sqrt((1-c^2)/n)):
sd_gauss = C_GRID / (np.sqrt(1 - C_GRID**2) * np.sqrt(N_SAMPLES) * np.log(2))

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
# **All estimates at all gains are driven by the same noise sequence** (common random
# numbers: `simulate_linear` draws one stream for the whole grid), so their errors are
# correlated from gain to gain: the nine KSG points lie on one side of the curve here,
# although KSG is unbiased over seeds (Exercise 3 averages over seeds).
#
# The Gaussian estimator is essentially exact here (the data are Gaussian).  The binned
# plug-in estimator **underestimates** for strong coupling: with 30 bins over the data
# range the bin width becomes comparable with the conditional spread $\sigma$, and
# coarse-graining destroys information (data processing inequality).  Finer bins remove
# that bias but add the opposite, finite-sample bias $\approx (m-1)^2/(2N\ln 2)$ bits for
# $m$ occupied bins per axis; the Miller-Madow correction removes most of the latter.

# %%
x95 = X[:, at(0.95)]
bins_list = [10, 20, 30, 60, 120]
plain = [mutual_information(x95[1:], x95[:-1], Binned(b)) for b in bins_list]
mm = [mutual_information(x95[1:], x95[:-1], Binned(b, miller_madow=True)) for b in bins_list]
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.semilogx(bins_list, plain, "o-", label="plug-in")
ax.semilogx(bins_list, mm, "s-", label="Miller-Madow")
ax.axhline(mi_gaussian(C_GRID[at(0.95)]), color="k", label="eq. (17)")
ax.set(xlabel="bins per axis", ylabel="MI [bit]", title=f"binned MI at c = {C_GRID[at(0.95)]:g}")
ax.legend()
plt.tight_layout()

# %% [markdown]
# **Eq. (16) as an expectation**: the MI is the average of the *local* (pointwise) MI
# $\log_2 p(x_{t+1}\mid x_t)/p(x_{t+1})$ over the stationary joint density.  The local
# values scatter widely (some are negative); their mean is the MI.

# %%
x8 = X[:, at(0.8)]
local = Gaussian().local(x8[1:], x8[:-1])
fig, ax = plt.subplots(figsize=(5.5, 3.5))
ax.hist(local, bins=200, density=True)
ax.axvline(local.mean(), color="k", label=f"mean = {local.mean():.4f} bit")
ax.set(xlabel="local MI [bit]", title=f"c = {C_GRID[at(0.8)]:g}: pointwise MI (eq. 16)",
       xlim=(-4, 3))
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
ax.plot(labels, list(pi_markov.values()), "o-", label=f"AR(1), c = {C_GRID[at(0.8)]:g} (Markov)")
ax.plot(labels, list(pi_sum.values()), "s-", label="sum of two AR(1) (not Markov)")
ax.axhline(mi_gaussian(C_GRID[at(0.8)]), color="k", lw=0.8, ls=":", label="eq. (17)")
ax.set(ylabel="I(past$_k$; future$_l$)  [bit]", title="predictive information (App. A.1)")
ax.legend(fontsize=8)
plt.tight_layout()

# %% [markdown]
# ## Checks against analytic truth
#
# Tolerances: the standard deviation over seeds of the Gaussian MI estimate from $n$
# correlated samples is $\mathrm{sd} \approx c/(\sqrt{1-c^2}\,\sqrt n\,\ln 2)$ bit (delta
# method: $\mathrm{sd}(\hat\rho) \approx \sqrt{(1-\rho^2)/n}$ times $dI/d\rho$): 0.0066 at
# $c = 0.9$ and 0.0098 at 0.95 for $n = 2\times10^5$, as measured over independent seeds
# (0.0063 and 0.0093).  The estimate is held to 4 of these standard deviations (plus
# $10^{-3}$), which scales with `N_SAMPLES` (a fixed 0.02 bit would be only ~2 sigma at
# $c = 0.95$ and fail for a few percent of seeds).  The 30-bin plug-in estimate is held to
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

assert np.all(np.abs(est["Gaussian"] - truth) < 4 * sd_gauss + 1e-3), est["Gaussian"] - truth
weak = C_GRID <= 0.8
assert np.all(np.abs(est["Binned(30)"][weak] - truth[weak]) < 0.02)
assert np.all(est["Binned(30)"][~weak] < truth[~weak])  # coarse bins lose information
ksg_sd = np.interp(C_GRID, [0.5, 0.8, 0.9, 0.95], [0.0065, 0.009, 0.017, 0.034])
assert np.all(np.abs(est["KSG(k=4)"] - truth) < 4 * ksg_sd), est["KSG(k=4)"] - truth

var_theory = SIGMA**2 / (1 - C_GRID**2)  # eq. (13); relative sd of the sample variance
assert np.all(np.abs(X.var(axis=0) / var_theory - 1) < 0.05)  # ~ sqrt(2(1+c^2)/(n(1-c^2)))

assert abs(local.mean() - est["Gaussian"][at(0.8)]) < 1e-9
for kl, v in pi_markov.items():
    assert abs(v - mi_gaussian(C_GRID[at(0.8)])) < 0.02, (kl, v)
assert pi_sum[(5, 5)] > pi_sum[(1, 1)] + 0.05
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (bins × sample size)
# At $c \approx 0.9$ estimate the binned MI with 10, 30 and 120 bins from the first
# $10^4$ and from all `N_SAMPLES` values.  Which bias dominates where?  Predict the sign
# of each error before you run it.
#
# ### Exercise 2 (the Theiler window)
# KSG counts neighbours in the joint space of $(x_{t+1}, x_t)$; for a strongly correlated
# series, points close in time are close in space too.  Compare `KSG(4)` with
# `KSG(4, theiler=50)` at $c \approx 0.95$ on $10^4$ samples.  Does excluding temporal
# neighbours change the estimate here, and why is the effect small for a pair
# $(x_{t+1}, x_t)$ of a fast-mixing AR(1)?
#
# ### Exercise 3 (shared noise vs seeds)
# Repeat the KSG estimate at $c \approx 0.8$ for four independent seeds (own
# `simulate_linear` call each, $5\times10^3$ samples).  Is the mean within three standard
# errors of eq. (17)?  Why did the figure above show all KSG points on one side?
#
# ### Exercise 4 (the "+1" of A.2 in bits and in nats)
# Evaluate $2H(X) - H(X,S)$ at $c = 0.5$, $\sigma = 1$ (i) with both entropies in nats and
# the printed "+1", (ii) with $H(X)$ in bits and the printed $H(X,S)$, (iii) with the
# corrected $H(X,S)$ (last term $\log_2 e$).  Which combinations give eq. (17)?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: binned MI, bins x sample size, at c ~ 0.9
x9 = X[:, at(0.9)]
t9 = mi_gaussian(C_GRID[at(0.9)])
table = {(b, n): mutual_information(x9[1:n], x9[: n - 1], Binned(b))
         for b in (10, 30, 120) for n in (10_000, N_SAMPLES)}
for (b, n), v in table.items():
    print(f"bins {b:4d}, n {n:7d}: {v:.4f} bit (error {v - t9:+.4f})")
# Answer: coarse bins (10) lose information whatever n (discretisation bias, negative);
# fine bins (120) on few samples overestimate (finite-sample bias ~ (m-1)^2/(2 n ln 2),
# positive); with many samples fine bins come closest.
assert table[10, N_SAMPLES] < t9 and table[10, 10_000] < t9 + 0.02
assert table[120, 10_000] > table[120, N_SAMPLES]  # the finite-sample bias shrinks with n
assert abs(table[120, N_SAMPLES] - t9) < abs(table[10, N_SAMPLES] - t9)

# %%
# Exercise 2: KSG with and without a Theiler window at c ~ 0.95
x_95 = X[:10_000, at(0.95)]
plain_ksg = mutual_information(x_95[1:], x_95[:-1], KSG(4))
theiler_ksg = mutual_information(x_95[1:], x_95[:-1], KSG(4, theiler=50))
print(f"KSG {plain_ksg:.4f}, with Theiler window 50: {theiler_ksg:.4f}, eq. (17) "
      f"{mi_gaussian(C_GRID[at(0.95)]):.4f} bit")
# Answer: the two differ by about KSG's own spread at this c (0.03 bit): no systematic
# effect for this 2-D pair, whose points move by about sigma per step, so spatial
# neighbours are rarely temporal ones; the window matters for long embeddings of slow
# processes (notebook 6).
assert abs(plain_ksg - theiler_ksg) < 0.05

# %%
# Exercise 3: KSG over four independent seeds at c ~ 0.8
c8 = C_GRID[at(0.8)]
ksg_seeds = np.array([mutual_information(x[1:], x[:-1], KSG(4)) for x in
                      (simulate_linear(np.array([c8]), SIGMA, 5_000, rng=100 + s)[:, 0, 0]
                       for s in range(4))])
se = ksg_seeds.std(ddof=1) / np.sqrt(len(ksg_seeds))
print(f"KSG over seeds: {ksg_seeds.round(4)}, mean {ksg_seeds.mean():.4f} +- {se:.4f}; "
      f"eq. (17) {mi_gaussian(c8):.4f} bit")
# Answer: over seeds KSG scatters on both sides of the truth; in the figure one noise
# sequence drives every gain, so all nine points share the same error sign.
assert abs(ksg_seeds.mean() - mi_gaussian(c8)) < 3 * se + 0.01

# %%
# Exercise 4: the "+1" of A.2
c_, s_ = 0.5, 1.0
HX_nats = 0.5 * np.log(2 * np.pi * np.e * s_**2 / (1 - c_**2))
HXS_nats_printed = np.log(2 * np.pi * s_**2) - 0.5 * np.log(1 - c_**2) + 1
HX_bits = HX_nats / np.log(2)
HXS_bits_printed = np.log2(2 * np.pi * s_**2) - 0.5 * np.log2(1 - c_**2) + 1
HXS_bits_corrected = HXS_bits_printed - 1 + np.log2(np.e)
i_nats = (2 * HX_nats - HXS_nats_printed) / np.log(2)  # converted to bits
i_mixed = 2 * HX_bits - HXS_bits_printed
i_corr = 2 * HX_bits - HXS_bits_corrected
print(f"(i) nats: {i_nats:.4f}, (ii) bits with the printed +1: {i_mixed:.4f}, "
      f"(iii) corrected: {i_corr:.4f}; eq. (17): {mi_gaussian(c_):.4f} bit")
# Answer: (i) and (iii) give eq. (17); (ii) is off by log2(e) - 1 = 0.4427 bit.
assert abs(i_nats - mi_gaussian(c_)) < 1e-12 and abs(i_corr - mi_gaussian(c_)) < 1e-12
assert abs(i_mixed - mi_gaussian(c_) - (np.log2(np.e) - 1)) < 1e-12
