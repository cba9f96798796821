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
# # 3. Beyond the bifurcation (eqs 23-28, 33, A.3)
#
# Ay et al. (2008), Section 3.3, Section 4.3 (the model curves of Fig. 3) and
# Appendix A.3.
#
# **Prerequisites.** Notebooks 1-2 (fixed points, the Gaussian channel and eq. 17);
# Markov chains and their transfer operators (stationary density, second eigenvalue);
# mixtures of Gaussians and their entropy; the pitchfork bifurcation.
#
# **Learning objectives.** After this unit you can
# 1. linearise the loop around a fixed point and derive the unimodal and bimodal closed
#    forms (25)-(26), including the extra bit;
# 2. compute the exact stationary density and MI with the transfer operator and locate
#    the MI maximum $c_I$, as distinct from the onset of bimodality $c_b$;
# 3. judge the mean field (27)-(28) and the asymptotics of A.3;
# 4. predict from the mixing time whether a finite run sees the extra bit, and how
#    random restarts recover it.
#
# **Class time.** 90 min (50 min walkthrough, 40 min exercises).  Symbols and terms: the
# shared glossary `docs/glossary.md` (*Glossary and notation* in the docs); entropies are
# differential, the Fig. 3 curves are 30-bin (discrete) MI.
#
# **Terminology.**
#
# - **Linearisation** (eqs 23-24): around a stable fixed point $x^*$ of notebook 1 the
#   noisy loop is approximately the Gaussian channel of notebook 2,
#   $\delta x_{t+1} = L\,\delta x_t + \xi$, with **linear gain** $L = c\,g'(cx^*)$.
# - **Unimodal / bimodal**: the stationary density has one peak (at 0, below the
#   bifurcation point, BP) or two (at $\pm u$ above it).  Each peak is a **mode**
#   (a behaviour of the robot: straight motion forward or backward).
# - **Eq. (25)**: unimodal MI $-\tfrac12\log_2(1-L^2)$, $L = c$.  **Eq. (26)**: bimodal MI
#   $1 - \tfrac12\log_2(1-L^2)$: the **extra bit** is the knowledge of which of the two
#   equally likely modes the process is in (it persists from one step to the next).
# - **Mean field** (eqs 27-28): replace the nonlinearity $\tanh(cx) = \gamma(cx)\,cx$ by
#   its average, $x_{t+1} = c_\text{eff}\,x_t + \xi$ with $c_\text{eff} = c\langle\gamma(cx)
#   \rangle < c$ made self-consistent with eq. (13); then
#   $I \approx -\tfrac12\log_2(1-c_\text{eff}^2)$.
# - **Transfer operator**: the map $p \mapsto \int K(x'\mid x)\,p(x)\,dx$ with the Gaussian
#   kernel of the noisy loop.  Its fixed point is the exact **stationary density**, whose
#   entropy gives the exact MI (no sampling): `exact_mutual_information`.
# - **Mixing time**: $1/(1-\lambda_2)$, $\lambda_2$ the second eigenvalue of the transfer
#   operator: how many steps it takes to forget which mode the process is in.
# - **Random restarts** (Sec. 4.3): re-drawing the state at regular intervals so that a
#   finite run visits both modes.
# - **Onset of bimodality** $c_b$ (`bimodal_onset`): where the *noisy* system's stationary
#   density gets two peaks (1.0018 at $\sigma = 0.06$), above $c = 1$.  Not to be confused
#   with the **MI maximum** $c_I$ (`mi_maximum`, 1.058 at $\sigma = 0.06$), which the
#   report calls the "effective bifurcation point"; this course names the two apart.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from predinfo_theory import (
    bimodal_onset,
    effective_gain,
    exact_mutual_information,
    linear_gain,
    mi_bimodal,
    mi_maximum,
    mi_meanfield,
    mi_unimodal,
    mixing_time,
    stationary_density,
)
from predinfo_theory.closed_form import numeric
from predinfo_theory.derivations import derive
from predinfo_theory.display import show_derivation  # derive(paper_id), then display it
from predinfo_theory.simulate import map_statistics
from predinfo_theory.transfer import binned_quantities

sp.init_printing(use_latex="mathjax")  # LaTeX rendered by the browser

# %% [markdown]
# ## Size of the run
#
# The simulated curves use `N_STEPS = 100_000` steps per gain (all gains in one
# vectorised call, once without and once with random restarts).  The paper's model curves
# (Fig. 3) use 600 000 steps: set `N_STEPS = 600_000` (about 6x slower); the drop of the
# curve without restarts then moves from $c \approx 1.16$ to $c \approx 1.18$, close to
# the paper's $c \approx 1.2$.  The exact curves cost milliseconds per gain and need no size.

# %%
SIGMA = 0.06  # noise of the paper (Sec. 4.3)
N_STEPS = 100_000  # steps per gain of the simulated curves (paper: 600_000)
RESTART_EVERY = 1_000  # steps between random restarts
C_SIM = np.linspace(0.5, 2.0, 31) + 0.0125  # gains of the simulated curves (avoid c = 1)
C_EXACT = np.linspace(0.3, 2.5, 221) + 0.005  # gains of the exact curves
SEED = 33

# %% [markdown]
# ## Linearisation and the two closed forms (eqs 23-26)
#
# Eq. (24) gives $L = c\,(1 - \tanh^2(cx^*))$.  Shifting $x \to x - x^*$ does not change the
# MI, so the unimodal case is eq. (17) with $c \to L$ (eq. 25).

# %%
d24 = show_derivation("eq24")

# %%
d25 = show_derivation("eq25")

# %% [markdown]
# Above the BP, Appendix A.3 approximates the stationary density by two Gaussians of
# equal weight and negligible overlap, $p = \tfrac12(p_+ + p_-)$.  Then
# $H(X) = 1 + H(p_+)$ (one bit for the choice of the mode) while the joint entropy gains
# the same bit only once (the mode persists), so $I = 2H(X) - H(X_{t+1},X_t)$ gains exactly
# one bit: eq. (26).

# %%
d_mix = show_derivation("A.3.mixture_entropy")

# %%
d26 = show_derivation("eq26")

# %% [markdown]
# Two intermediate lines of A.3 are misprinted (a sign of the integral and a
# $\tfrac12$ for $\tfrac12\log_2 e$); eq. (26) itself is right.

# %%
d_l2, d_l3 = derive("A.3.line2"), derive("A.3.line3")
for d in (d_l2, d_l3):
    print(f"[{d.id}] agrees: {d.agrees}\n  {d.note}\n")

# %% [markdown]
# ## The stationary density: one mode, then two
#
# `stationary_density(c, sigma)` solves the transfer-operator equation on a fine grid
# (Nyström method, spectrally accurate).  With $\sigma = 0.06$ the density turns bimodal
# (its curvature at 0 changes sign) just above $c = 1$: `bimodal_onset`.

# %%
onset = bimodal_onset(SIGMA)
fig, ax = plt.subplots(figsize=(6.5, 4))
for c in (0.8, 1.0, 1.05, 1.15, 1.5):
    dens = stationary_density(c, SIGMA)
    ax.plot(dens.nodes, dens.values, label=f"c = {c}")
ax.set(xlabel="x", ylabel="p(x)", xlim=(-1.3, 1.3),
       title=f"stationary density, $\\sigma$ = {SIGMA} (bimodal from c = {onset:.4f})")
ax.legend()
plt.tight_layout()

# %% [markdown]
# ## The exact MI against eqs (25), (26) and (28)
#
# The exact MI (transfer operator, eq. 21 with the exact stationary entropy) follows
# eq. (25) below the BP and eq. (26) well above it: **the extra bit is there**.  Near the
# BP both closed forms diverge ($L \to 1$) while the exact MI stays finite and has a sharp
# maximum just above $c = 1$ (`mi_maximum`; compare the paper's $c \approx 1.07$).
# The mean field (eq. 28) follows the exact curve only well below the BP: near it, it
# overshoots (+0.33 bit, +18 %, at $c = 1$; the report's `eq28.validity`), and, being
# unimodal by construction, it has no maximum and keeps growing above it.

# %%
exact = np.array([exact_mutual_information(c, SIGMA) for c in C_EXACT])
L_exact = linear_gain(C_EXACT)
uni, bi = C_EXACT < 1, C_EXACT > 1
c_eff = effective_gain(C_EXACT, SIGMA)
mf = mi_meanfield(C_EXACT, SIGMA)
peak = mi_maximum(SIGMA)

fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.2))
ax.plot(C_EXACT, exact, "k", lw=2, label="exact (transfer operator)")
ax.plot(C_EXACT[uni], mi_unimodal(L_exact[uni]), "C0--", label="eq. (25)")
ax.plot(C_EXACT[bi], mi_bimodal(L_exact[bi]), "C3--", label="eq. (26) = eq. (25) + 1 bit")
ax.plot(C_EXACT[bi], mi_unimodal(L_exact[bi]), "C0:", label="eq. (25) above the BP")
ax.plot(C_EXACT, mf, "C2-.", label="mean field, eq. (28)")
ax.plot(peak.c, peak.mi, "ko", mfc="none")
ax.annotate(f"max at c = {peak.c:.3f}", (peak.c, peak.mi), (1.3, 2.6), fontsize=8,
            arrowprops={"arrowstyle": "->"})
ax.set(xlabel="c", ylabel="I(X$_{t+1}$; X$_t$)  [bit]", ylim=(0, 3.5),
       title=f"one-step MI, $\\sigma$ = {SIGMA}")
ax.legend(fontsize=7)

for s in (0.01, 0.03, 0.06, 0.15):
    ax2.plot(C_EXACT, [exact_mutual_information(c, s) for c in C_EXACT], label=f"exact, "
             f"$\\sigma$ = {s}")
ax2.plot(C_EXACT[uni], mi_unimodal(L_exact[uni]), "k--", lw=0.8, label="eqs (25), (26)")
ax2.plot(C_EXACT[bi], mi_bimodal(L_exact[bi]), "k--", lw=0.8)
ax2.set(xlabel="c", ylabel="[bit]", ylim=(0, 3.5),
        title="smaller noise: closer to the closed forms")
ax2.legend(fontsize=7)
plt.tight_layout()

# %% [markdown]
# ## The mean field (eqs 27-28)
#
# $\gamma(z) = \tanh(z)/z$ is even, positive and below 1, so $c_\text{eff} < c$ (eq. 27); the
# self-consistent solution is unique and stays below 1 for every $c$.  That is why the
# mean-field MI "extends smoothly beyond $c = 1$" (Sec. 3.3), and also why it cannot see
# the bimodal regime.

# %%
d27, d28 = show_derivation("eq27"), show_derivation("eq28")

# %%
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.plot(C_EXACT, c_eff, label="$c_{eff}$ (eq. 27), $\\sigma$ = 0.06")
ax.plot(C_EXACT, np.minimum(C_EXACT, 1), "k:", label="min(c, 1)")
ax.set(xlabel="c", ylabel="$c_{eff}$", title="self-consistent mean-field gain")
ax.legend()
plt.tight_layout()

# %% [markdown]
# ## Asymptotics of A.3: eq. (33) and large $c$
#
# Near the BP, $c = 1 + \delta$: $L = 1 - 2\delta + O(\delta^2)$ and
# $I = -\ln\delta/(2\ln 2) + O(\delta)$ (eq. 33).  For large $c$: $L \approx 4c\,e^{-2c}$
# and $I \approx 1 + 8c^2 e^{-4c}/\ln 2$, exponentially close to the extra bit.  Both are
# numpy twins of sympy series (`closed_form.numeric`).

# %%
eq33 = numeric("eq33")
large_mi = numeric("large_c_mi")
deltas = np.logspace(-5, -0.5, 50)
c_large = np.linspace(1.5, 5, 50)
fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4))
ax.semilogx(deltas, mi_bimodal(linear_gain(1 + deltas)), "k", label="eq. (26)")
ax.semilogx(deltas, eq33(deltas), "C1--", label="eq. (33)")
ax.set(xlabel="$\\delta = c - 1$", ylabel="[bit]", title="near the BP")
ax.legend()
ax2.semilogy(c_large, mi_bimodal(linear_gain(c_large)) - 1, "k", label="eq. (26) - 1")
ax2.semilogy(c_large, large_mi(c_large) - 1, "C1--", label="$8c^2e^{-4c}/\\ln 2$")
ax2.set(xlabel="c", ylabel="I - 1  [bit]", title="large c")
ax2.legend()
plt.tight_layout()

# %% [markdown]
# ## Why finite runs lose the extra bit
#
# The paper measured the MI with 30 bins on $[-1, 1]$ from runs of fixed length.  A run
# sees the extra bit only if it switches between the modes many times, i.e. if it is much
# longer than the **mixing time**.  Above the BP the mixing time grows like the Kramers
# escape time, exponentially in the barrier over $\sigma^2$: from about 100 steps at
# $c = 1.05$ (`mixing_time(1.05, 0.06)`) to $10^6$ near $c = 1.2$ and astronomically beyond.
#
# We compare three things per gain: the simulated 30-bin MI of one run of `N_STEPS`
# steps, the same with random restarts every `RESTART_EVERY` steps, and the *exact*
# infinite-run limit of the 30-bin estimate (`binned_quantities`, from the transfer
# operator: binning loses the information finer than a bin, so it lies below the exact
# MI).

# %%
tmix = np.array([mixing_time(c, SIGMA) for c in C_EXACT])
binned_limit = np.array([binned_quantities(c, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi
                         for c in C_SIM])
run = map_statistics(C_SIM, SIGMA, N_STEPS, rng=SEED)
run_rs = map_statistics(C_SIM, SIGMA, N_STEPS, restart_every=RESTART_EVERY, rng=SEED)

fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.2))
ax.plot(C_EXACT, exact, "k", lw=1, label="exact MI")
ax.plot(C_SIM, binned_limit, "k--", label="exact 30-bin limit")
ax.plot(C_SIM, run.mi, "o", mfc="none", label=f"simulated, {N_STEPS} steps")
ax.plot(C_SIM, run_rs.mi, "s", mfc="none", label=f"with restarts every {RESTART_EVERY}")
ax.set(xlabel="c", ylabel="[bit]", title="theory curves of Fig. 3", ylim=(0, 2.6))
ax.legend(fontsize=8)

ax2.semilogy(C_EXACT, tmix, "k", label="mixing time $1/(1-\\lambda_2)$")
ax2.axhline(N_STEPS, color="C0", ls="--", label=f"this run: {N_STEPS} steps")
ax2.axhline(600_000, color="C1", ls=":", label="paper: 600 000 steps")
ax2.set(xlabel="c", ylabel="steps", ylim=(1, 1e12), title="mode switching vs run length")
ax2.legend(fontsize=8)
plt.tight_layout()

# %% [markdown]
# Where the mixing time passes the run length the simulated curve drops by one bit onto
# the unimodal value of a single mode; random restarts bring the bit back (the paper's
# "MI - theory with random restarts"; [report `eq26.restarts`: reproduced], and the extra
# bit of eq. (26) as an approximation of the exact MI: [report `eq26.extra_bit`:
# approximation]).  The convergence of the running estimate shows why
# the paper needed $10^5$-$10^6$ steps near the maximum.

# %%
fig, ax = plt.subplots(figsize=(6, 4))
for c in (0.8125, 1.0625, 1.1125, 1.2125):
    k = int(np.argmin(np.abs(C_SIM - c)))
    ax.semilogx(run.history_n, run.history_mi[:, k], label=f"c = {C_SIM[k]:.4f}")
    ax.axhline(binned_limit[k], color=ax.lines[-1].get_color(), ls=":", lw=0.8)
ax.set(xlabel="pairs counted", ylabel="running 30-bin MI [bit]",
       title="convergence of the estimate (dotted: its limit)")
ax.legend(fontsize=8)
plt.tight_layout()

# %% [markdown]
# ## Checks against analytic truth
#
# - The derivations of eqs (24)-(28) and A.3's mixture entropy agree with the printed
#   forms; A.3's second and third lines do not (corrected forms verified:
#   [report `A.3.line2`: erratum], [report `A.3.line3`: erratum]).
# - The exact MI at $\sigma = 0.06$ follows eq. (25) to 0.01 bit for $c \le 0.7$ and
#   eq. (26) to 0.01 bit for $c \ge 1.5$ (measured nonlinearity and overlap corrections
#   $\le 0.008$ bit there); at $\sigma = 0.01$ and $c = 2$ the extra bit is exact to
#   $10^{-3}$ bit.  The maximum lies just above the BP, between 1 and 1.15.
# - Mean field: $c_\text{eff} < \min(c, 1)$ everywhere.
# - Eq. (33): $|I_{26}(1+\delta) - I_{33}(\delta)| \le 2\delta$ for $\delta \le 10^{-2}$
#   (the $O(\delta)$ remainder, measured coefficient 1.6).
# - Finite runs: where the mixing time is below `N_STEPS`/100 the run switches modes at
#   least 100 times and the simulated 30-bin MI is within 0.03 bit of its exact limit
#   (plug-in bias about $(m-1)^2/(2N\ln 2) < 3\times10^{-3}$ bit for $m \le 30$ occupied
#   bins, plus sampling noise $\lesssim 0.01$); where the mixing time exceeds 100 `N_STEPS`
#   the run stays in one mode and falls short of the limit by one bit, the entropy of the
#   mode label (between 0.95 and 1.05 bit); with restarts it is back within 0.03 bit of
#   the limit (one uninformative jump in `RESTART_EVERY` pairs, and about
#   `N_STEPS`/`RESTART_EVERY` = 100 restarts, which fix the mode balance to $\pm 5\%$,
#   i.e. $H(\text{mode}) \ge 0.99$ bit).

# %%
for d in (d24, d25, d26, d_mix, d27, d28):
    assert d.agrees, d.id
for d in (d_l2, d_l3):
    assert not d.agrees and d.corrected is not None, d.id

low, high = C_EXACT <= 0.7, C_EXACT >= 1.5
assert np.all(np.abs(exact[low] - mi_unimodal(L_exact[low])) < 0.01)
assert np.all(np.abs(exact[high] - mi_bimodal(L_exact[high])) < 0.01)
extra = exact_mutual_information(2.0, 0.01) - mi_unimodal(linear_gain(2.0))
assert abs(extra - 1.0) < 1e-3, extra
assert 1.0 < peak.c < 1.15 and peak.mi > exact.max() - 1e-9
assert 1.0 < onset < 1.1

assert np.all(c_eff < np.minimum(C_EXACT, 1.0))

small = np.array([1e-4, 1e-3, 1e-2])
assert np.all(np.abs(mi_bimodal(linear_gain(1 + small)) - eq33(small)) <= 2 * small)

tmix_sim = np.array([mixing_time(c, SIGMA) for c in C_SIM])
mixed, stuck = tmix_sim < N_STEPS / 100, tmix_sim > 100 * N_STEPS
assert mixed.sum() >= 5 and stuck.sum() >= 5
assert np.all(np.abs(run.mi[mixed] - binned_limit[mixed]) < 0.03)
lost = binned_limit[stuck] - run.mi[stuck]
assert np.all((lost > 0.95) & (lost < 1.05)), lost
assert np.all(np.abs(run_rs.mi[stuck] - binned_limit[stuck]) < 0.03)
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (will the paper's run see the extra bit?)
# Before running anything, use `mixing_time` to decide for $c = 1.1, 1.15, 1.2, 1.3$
# whether a run of 600 000 steps (the paper's) switches modes often enough (say, more
# than 10 times).  Which of these gains does the paper's "MI - theory" curve without
# restarts see with the extra bit?
#
# ### Exercise 2 (two gains called "effective bifurcation point")
# Compute the onset of bimodality $c_b$ and the MI maximum $c_I$ at $\sigma = 0.06$ and
# $\sigma = 0.2$.  Which one does the learning rule of notebook 5 aim at, and which one is
# visible in a histogram?
#
# ### Exercise 3 (how often to restart)
# At $c = 1.3$ run `map_statistics` for 100 000 steps with restarts every 100 and every
# 5 000 steps.  Compare both with the exact 30-bin limit.  What do too frequent and too
# rare restarts cost?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: mode switches in 600 000 steps
switches = {c: 600_000 / mixing_time(c, SIGMA) for c in (1.1, 1.15, 1.2, 1.3)}
print({c: f"{n:.3g}" for c, n in switches.items()})
# Answer: c = 1.1 and 1.15 mix (about 800 and 37 switches); at 1.2 the mixing time
# (8.3e5 steps) exceeds the run, so it sees at most one switch; at 1.3 none (~1e10 steps).
assert switches[1.1] > 10 and switches[1.15] > 10 and switches[1.2] < 1 and switches[1.3] < 1e-3

# %%
# Exercise 2: onset of bimodality vs MI maximum
for s_ in (0.06, 0.2):
    print(f"sigma = {s_}: onset of bimodality {bimodal_onset(s_):.4f}, MI maximum "
          f"{mi_maximum(s_).c:.4f}")
# Answer: the onset is barely above 1 (a histogram shows two peaks from there on); the MI
# maximum is further up and moves more with the noise.  The rule of notebook 5 would need
# to reach the MI maximum, and at sigma = 0.06 it does not.
assert bimodal_onset(0.06) < mi_maximum(0.06).c and bimodal_onset(0.2) < mi_maximum(0.2).c

# %%
# Exercise 3: restart intervals at c = 1.3
lim13 = binned_quantities(1.3, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi
rs = {k: float(map_statistics(1.3, SIGMA, 100_000, restart_every=k, rng=SEED).mi)
      for k in (100, 5_000)}
print(f"exact 30-bin limit {lim13:.3f}; restarts every 100: {rs[100]:.3f}, every 5000: "
      f"{rs[5_000]:.3f} bit")
# Answer: with restarts every 100 steps a large part of the run is the transient from each
# restart state into a mode, a predictable relaxation that is not the stationary process:
# the MI is biased (here upwards, by about 0.15 bit).  Restarts every 5 000 steps leave
# the stationary dynamics alone and still draw the mode 20 times: within 0.1 bit of the
# limit.  The paper's choice must be much longer than the relaxation time and much
# shorter than the mixing time.
assert abs(rs[5_000] - lim13) < 0.1 and abs(rs[100] - lim13) > abs(rs[5_000] - lim13)

