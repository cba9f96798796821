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
# # 1. The sensorimotor loop: fixed points and the bifurcation (eqs 1-10)
#
# Ay, Bertschinger, Der, Güttler, Olbrich, *Predictive information and explorative
# behavior of autonomous robots*, Eur. Phys. J. B 63 (2008), Section 2.
#
# **Prerequisites.** Fixed points and their stability for 1-D maps ($|f'(x^*)| < 1$);
# Taylor series; the pitchfork bifurcation; the idea of a differential-drive robot (two
# wheels on one axle).
#
# **Learning objectives.** After this unit you can
# 1. write the paper's controller and sensorimotor loop (eqs 1-8) and reduce the
#    two-wheel loop to two copies of $x \mapsto \tanh(cx)$;
# 2. find the fixed points of $x = \tanh(cx)$, decide their stability and draw the
#    pitchfork at $c = 1$;
# 3. quantify the error of the small-$u$ approximation (10) and spot the misprinted
#    intermediate line;
# 4. tell the deterministic bifurcation point from the *onset of bimodality* of the noisy
#    map, and map the four modes of the two-wheel loop onto robot behaviours.
#
# **Class time.** 60 min (30 min walkthrough, 30 min exercises).  Symbols and terms: the
# shared glossary `docs/glossary.md` (*Glossary and notation* in the docs).  Wheel 1 =
# left = $x_1$ = index 0, wheel 2 = right = $x_2$ = index 1.
#
# **Terminology.**
#
# - **Sensor values** $x_t \in \mathbb{R}^2$: the two wheel velocities measured by the
#   wheel counters at time step $t$.  **Motor values** $y_t$: the target velocities the
#   controller sends to the wheels.
# - **Controller** (eqs 1-3): a reactive map $y = K(x) = G(Cx)$ with
#   $G_i(z) = g(z_i) = \tanh z_i$ and the diagonal matrix $C = \mathrm{diag}(c, c)$: one
#   **gain** $c$ sets how strongly each wheel feeds back onto itself.
# - **Sensorimotor loop** (eqs 4-8): the next sensor value is what the controller asked for
#   plus a **model error** $\xi$ (slip, friction, collisions):
#   $x_{t+1} = \psi(x_t) + \xi_{t+1}$ with $\psi(x) = G(Cx) = \tanh(Cx)$.
# - **Fixed point** (FP, eq. 9): a state the noiseless loop maps to itself,
#   $x = \tanh(cx)$ for each channel.  It is **stable** if the **linear gain**
#   $L = c\,g'(cx^*)$ (the slope of the map there, eq. 24) satisfies $|L| < 1$.
# - **Bifurcation point** (BP): $c = 1$, where $x^* = 0$ loses stability and the two stable
#   fixed points $\pm u$ appear (a pitchfork).  For the robot: both wheels on the same
#   branch means straight motion (forward or backward), opposite branches a rotation on
#   the spot.
# - **Eq. (10)**: the small-$u$ approximation $x^* = \pm\sqrt{3(c-1)/c^3}$ from the cubic
#   Taylor polynomial $\tanh z \approx z - z^3/3$.
#
# Everything below is computed by `predinfo_theory`; the notebook only plots.

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from predinfo_theory import bimodal_onset, fixed_points, linear_gain, simulate_loop, simulate_map
from predinfo_theory.display import show_derivation  # derive(paper_id), then display it
from predinfo_theory.dynamics import eq10_error, eq10_fixed_point, is_stable

sp.init_printing(use_latex="mathjax")  # LaTeX rendered by the browser

# %% [markdown]
# ## Size of the run
#
# The values below keep the notebook under a few seconds.  The paper's pictures use the
# same model with noise $\sigma = 0.06$ (Sec. 4.3); nothing here needs longer runs, but
# `N_NOISY = 600_000` (the paper's run length, Fig. 3) gives smoother histograms.

# %%
SIGMA = 0.06  # noise amplitude of the paper (Sec. 4.3)
N_GAINS = 301  # gains in the bifurcation diagram
N_DET = 60  # steps of the deterministic trajectories
N_NOISY = 5_000  # steps of the noisy trajectories (paper: 600_000)
SEED = 2008

# %% [markdown]
# ## The fixed points of eq. (9) and their stability
#
# First the symbolic side: eq. (9) is the noiseless loop with $C = \mathrm{diag}(c, c)$,
# and its stability follows from the slope of the map.  At $x^* = u > 0$, writing
# $z = cu$, the gain is $L = 2z/\sinh 2z \in (0, 1)$: the two new fixed points are stable
# whenever they exist.

# %%
d9 = show_derivation("eq9")

# %%
d9s = show_derivation("eq9.stability")

# %% [markdown]
# Numerically, `fixed_points(c)` returns all real roots of $x = \tanh(cx)$ (bracketing
# root finding, full precision even just above $c = 1$) and `linear_gain(c)` the slope
# $L$ at the stable one.  The **bifurcation diagram** plots the fixed points against $c$:
# solid where stable, dashed where unstable.

# %%
c_grid = np.linspace(0.0, 2.5, N_GAINS)
upper = np.array([fixed_points(c)[-1] for c in c_grid])
above = c_grid > 1
branch = c_grid >= 1  # the branches +-u start at u(1) = 0
c_eq10 = c_grid[c_grid >= 1]

fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4))
ax.plot(c_grid[~above], upper[~above], "k", label="stable FP")
ax.plot(c_grid[branch], upper[branch], "k")
ax.plot(c_grid[branch], -upper[branch], "k")
ax.plot(c_grid[above], 0 * c_grid[above], "k--", label="unstable FP $x^*=0$")
ax.plot(c_eq10, eq10_fixed_point(c_eq10), "C1", label="eq. (10) $\\sqrt{3(c-1)/c^3}$")
ax.plot(c_eq10, -eq10_fixed_point(c_eq10), "C1")
ax.axvline(1, color="0.7", lw=0.8)
ax.set(xlabel="gain $c$", ylabel="fixed point $x^*$", title="bifurcation diagram (eq. 9)")
ax.legend(loc="lower left", fontsize=8)

ax2.plot(c_grid, linear_gain(c_grid), "C0")
ax2.axhline(1, color="0.7", lw=0.8)
ax2.set(xlabel="gain $c$", ylabel="$L = c\\,g'(cx^*)$",
        title="linear gain at the stable FP (eq. 24)")
plt.tight_layout()

# %% [markdown]
# The linear gain rises to 1 at the bifurcation point and falls again above it: the loop
# is *slowest* (most "critical") at $c = 1$.  This is the mechanism behind the MI maximum
# of the later notebooks.
#
# ## Eq. (10): the small-$u$ approximation and its error
#
# The paper truncates $\tanh z \approx z - z^3/3$ and solves the cubic.  The derivation
# confirms the printed solution (eq. 10) but finds the intermediate equation printed as
# $x = cx - (cx/3)^3$, which would give $\sqrt{27(c-1)/c^3}$: the likely reading is
# $x = cx - (cx)^3/3$, a flattened superscript (an **extraction** artefact, not a
# claim about the paper).

# %%
d10 = show_derivation("eq10")

# %%
d_int = show_derivation("eq10.intermediate")

# %% [markdown]
# How good is eq. (10)?  Expanding the exact root in $\delta = c - 1$ gives
# $u = \sqrt{3\delta}\,(1 - \tfrac{9}{10}\delta + \dots)$ while eq. (10) is
# $\sqrt{3\delta}\,(1 - \tfrac{3}{2}\delta + \dots)$, so the relative error is
# $-\tfrac{3}{5}\delta + O(\delta^2)$: eq. (10) is a good approximation only close to the
# bifurcation point (about 6 % at $c = 1.1$, 22 % at $c = 1.5$).

# %%
d_err = show_derivation("eq10.error")

# %%
deltas = np.logspace(-4, 0.3, 60)
err = eq10_error(1 + deltas)
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.loglog(deltas, err.rel_error, "C0", label="|eq. 10 - exact| / exact")
ax.loglog(deltas, 0.6 * deltas, "k:", label="leading order $3\\delta/5$")
ax.set(xlabel="$\\delta = c - 1$", ylabel="relative error", title="error of eq. (10)")
ax.legend()
plt.tight_layout()

# %% [markdown]
# ## Trajectories
#
# **Deterministic** ($\sigma = 0$): from any start $x_0 \neq 0$ the map $x \mapsto
# \tanh(cx)$ converges to $0$ for $c < 1$ and to $\pm u$ (the sign of $x_0$) for $c > 1$.
# Convergence is geometric with ratio $L$, so it is slow near $c = 1$ (critical slowing
# down).

# %%
gains = np.array([0.8, 1.0, 1.075, 1.15, 1.5])
x_det = simulate_map(gains, 0.0, N_DET, x0=0.9)[:, :, 0]  # shape (N_DET, n_gains)

fig, ax = plt.subplots(figsize=(6, 4))
for k, c in enumerate(gains):
    ax.plot(x_det[:, k], label=f"c = {c}")
ax.set(xlabel="t", ylabel="$x_t$", title="deterministic loop, $x_0 = 0.9$")
ax.legend(fontsize=8)
plt.tight_layout()

# %% [markdown]
# **Noisy** ($\sigma = 0.06$, eq. 8): below the BP the state fluctuates around 0; just
# above it the two fixed points are so close that noise switches between them all the
# time; further above, switches become rare (the run stays in one **mode** for a long
# time).  The same gains as the paper's Fig. 4 (0.8, 1.0, 1.075, 1.15) plus 1.5.

# %%
x_noisy = simulate_map(gains, SIGMA, N_NOISY, rng=SEED)[:, :, 0]

fig, axes = plt.subplots(len(gains), 1, figsize=(9, 8), sharex=True)
for k, (ax, c) in enumerate(zip(axes, gains, strict=True)):
    ax.plot(x_noisy[:, k], lw=0.4)
    if c > 1:
        ax.axhline(fixed_points(c)[-1], color="k", lw=0.6, ls=":")
        ax.axhline(fixed_points(c)[0], color="k", lw=0.6, ls=":")
    ax.set(ylabel=f"c = {c}", ylim=(-1.2, 1.2))
axes[-1].set_xlabel("t")
axes[0].set_title(f"noisy loop, $\\sigma$ = {SIGMA} (dotted: stable FPs $\\pm u$)")
plt.tight_layout()

# %% [markdown]
# **Noisy bifurcation diagram**: the stationary samples of the noisy map over a grid of
# gains (all gains share the same noise: common random numbers).  Bimodality becomes
# visible only somewhat above $c = 1$: the **onset of bimodality** of the noisy map
# (`bimodal_onset`, $c_b = 1.0018$ at $\sigma = 0.06$) lies above the deterministic
# bifurcation point.  (The report's "effective bifurcation point" is a different gain,
# the MI maximum $c_I \approx 1.058$ of notebook 3; see the glossary.)

# %%
c_cloud = np.linspace(0.5, 2.0, 61)
cloud = simulate_map(c_cloud, SIGMA, 400, burn_in=100, n_chains=4, rng=SEED + 1)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(np.broadcast_to(c_cloud[None, :, None], cloud.shape).ravel(), cloud.ravel(), ",",
        color="C0", alpha=0.3)
ax.plot(c_grid[c_grid >= 0.5], upper[c_grid >= 0.5], "k", lw=1)
ax.plot(c_grid[branch], -upper[branch], "k", lw=1)
ax.set(xlabel="gain $c$", ylabel="$x_t$", title="noisy bifurcation diagram",
       xlim=(0.5, 2.0))
plt.tight_layout()

# %% [markdown]
# ## The two-wheel loop (eqs 2-8)
#
# With $C = \mathrm{diag}(c, c)$ the two channels are independent copies of eq. (9).  For
# $c > 1$ the plane of wheel velocities has four stable states $(\pm u, \pm u)$: same signs
# are straight motion (forward / backward), opposite signs a rotation on the spot.  Noise
# switches between these modes.

# %%
x_loop = simulate_loop(np.diag([1.2, 1.2]), SIGMA, N_NOISY, rng=SEED + 2)[:, 0, :]
u12 = fixed_points(1.2)[-1]
fig, ax = plt.subplots(figsize=(4.5, 4.5))
ax.plot(x_loop[:, 0], x_loop[:, 1], ",", alpha=0.4)
ax.plot([u12, -u12, u12, -u12], [u12, -u12, -u12, u12], "k+", ms=12)
ax.set(xlabel="$x_1$ (left wheel)", ylabel="$x_2$ (right wheel)",
       title="two channels, c = 1.2: four modes", aspect="equal")
plt.tight_layout()

# %% [markdown]
# ## Checks against analytic truth
#
# - Every fixed point satisfies eq. (9) to $10^{-12}$ (root finding at full precision),
#   $x^* = 0$ is stable exactly for $c < 1$ and $\pm u$ are stable for every $c > 1$.
# - The relative error of eq. (10) is $\tfrac35\delta\,(1 + O(\delta))$: the next term of the
#   derived series is $\tfrac37\delta^2$, so $|\mathrm{err}/(0.6\delta) - 1| \le 2\delta$
#   for small $\delta$.
# - The printed eq. (10) agrees with the derivation; its intermediate line does not.
# - The deterministic run converges to $u$ (ratio $L(1.5) \approx 0.56$ per step, so
#   60 steps shrink the initial distance below $10^{-12}$).
# - In the noisy run at $c = 1.5$ the chain stays in one mode around $\pm u$: the time
#   average of $|x_t|$ is within 0.01 of $u$ (the mode's standard deviation is
#   $\sigma/\sqrt{1-L^2} \approx 0.07$, standard error over 5000 correlated steps
#   $\approx 0.002$, curvature bias $\approx 10^{-3}$).

# %%
for c in np.linspace(0.0, 3.0, 31):
    fp = fixed_points(c)
    assert np.all(np.abs(np.tanh(c * fp) - fp) <= 1e-12), c
    assert len(fp) == (3 if c > 1 else 1)
    if c > 1:
        assert not is_stable(c, 0.0) and np.all(is_stable(c, fp[[0, 2]]))
    elif c < 1:
        assert is_stable(c, 0.0)
assert np.all(np.abs(linear_gain(c_grid[above])) < 1)

small = np.array([1e-4, 1e-3, 1e-2])
rel = eq10_error(1 + small).rel_error
assert np.all(np.abs(rel / (0.6 * small) - 1) <= 2 * small), rel

assert d9.agrees and d9s.agrees
assert d10.agrees and d_err.agrees
assert d_int.agrees and not d_int.erratum  # extraction: (cx/3)3 is read as (cx)^3/3

u15 = fixed_points(1.5)[-1]
k15, k08 = int(np.argmin(np.abs(gains - 1.5))), int(np.argmin(np.abs(gains - 0.8)))
assert abs(x_det[-1, k15] - u15) < 1e-12
assert abs(x_det[-1, k08]) < 1e-5  # 0.8^60 * 0.9 ~ 1.4e-6
assert abs(np.abs(x_noisy[1000:, k15]).mean() - u15) < 0.01
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (the error of eq. 10)
# Compute the relative error of the small-$u$ fixed point (10) at $c = 1.01$, $1.05$ and
# $1.2$ (`eq10_error`) and compare with the leading-order prediction $3(c-1)/5$
# [report `eq10.error`: approximation].  Up to which $c$ is eq. (10) good to 5 %?
#
# ### Exercise 2 (stability of the new fixed points)
# Check numerically that the linear gain at $x^* = u$ equals $2z/\sinh 2z$ with $z = cu$
# for $c = 1.2, 1.5, 2$, and that it lies in $(0, 1)$ [report `eq9.stability`: verified].
#
# ### Exercise 3 (noise shifts the onset of bimodality)
# Compute `bimodal_onset(sigma)` for $\sigma = 0.03, 0.06, 0.12$.  How does the onset move
# with the noise?  Why can a noisy map be unimodal at $c = 1.001$ although the
# deterministic map already has two stable fixed points?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: relative error of eq. (10)
for c in (1.01, 1.05, 1.2):
    e = eq10_error(c)
    print(f"c = {c}: relative error {e.rel_error:.4f}, 3(c-1)/5 = {3 * (c - 1) / 5:.4f}")
c_scan = np.linspace(1.001, 1.3, 300)
rel = np.array([eq10_error(c).rel_error for c in c_scan])
c_5pc = c_scan[np.argmax(rel > 0.05)]
print(f"eq. (10) is good to 5 % up to c = {c_5pc:.3f}")
# Answer: the error grows like 3(c-1)/5 near c = 1 (0.6 % at c = 1.01); 5 % is reached
# near c = 1.08, so eq. (10) is a statement about the immediate vicinity of the BP.
assert abs(eq10_error(1.01).rel_error / (3 * 0.01 / 5) - 1) < 0.05
assert 1.05 < c_5pc < 1.12

# %%
# Exercise 2: L = 2z / sinh(2z) at the fixed point u
for c in (1.2, 1.5, 2.0):
    u = fixed_points(c)[-1]
    z = c * u
    print(f"c = {c}: linear_gain {linear_gain(c):.6f}, 2z/sinh(2z) {2 * z / np.sinh(2 * z):.6f}")
    # Answer: identical, and in (0, 1): the new fixed points are stable whenever they exist.
    assert abs(linear_gain(c) - 2 * z / np.sinh(2 * z)) < 1e-12 and 0 < linear_gain(c) < 1

# %%
# Exercise 3: the onset of bimodality against the noise
onsets = {s: bimodal_onset(s) for s in (0.03, 0.06, 0.12)}
print({s: round(v, 5) for s, v in onsets.items()})
# Answer: the onset moves up with the noise (1.0005, 1.0018, 1.0074): just above c = 1
# the two fixed points +-u are closer together than the noise spreads the state, so the
# stationary density still has one peak.
vals = list(onsets.values())
assert all(v > 1 for v in vals) and vals[0] < vals[1] < vals[2]

