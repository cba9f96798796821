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
# # 4. The robot in the arena (Sec. 4, Figs 2-4)
#
# Ay et al. (2008), Section 4: the embodied experiment.  The paper used the lpzrobots
# simulator (ODE physics); `predinfo_theory.arena` is a numpy re-implementation with the
# public lpzrobots parameters (see `paper/NOTES.md`): a square arena of inner side 18 with
# 16 square obstacles, and a two-wheel robot that starts at $(-5, 5)$.
#
# **Terminology.**
#
# - **Blind robot**: its only sensors are the two **wheel counters**; $x_t$ is each wheel's
#   angular rate divided by the top rate (so $|x| \lesssim 1$).  It feels walls and
#   obstacles only through what collisions do to its wheels.
# - **Closed loop** (eqs 1-8): every step the controller sees the sensor values plus white
#   sensor noise, $\tilde x_t = x_t + \sigma\xi_t$ ($\sigma = 0.06$), and sets the target rates
#   $y_t = \tanh(c\,\tilde x_t)$ of both wheel servos; the physics advances by
#   $dt = 0.01$ s.  If the wheels followed the targets exactly this would be the model of
#   notebooks 1-3, $\tilde x_{t+1} = \tanh(c\,\tilde x_t) + \sigma\xi_{t+1}$; inertia, slip and
#   collisions make the difference.
# - **Modes** (Sec. 2.4): both wheels on the same branch $\pm u$ is straight motion, opposite
#   branches a rotation on the spot.
# - **Sensor MI** (Sec. 4.2): the one-step MI $I(X_{t+1}; X_t)$ of each wheel's series,
#   estimated with 30 bins on $[-1, 1]$ (values outside clamped to the edge bins), together
#   with $H(X)$ and $H(X_{t+1}\mid X_t)$, the quantities of Fig. 3.
# - **Spatial entropy** (Sec. 4.3): the Shannon entropy of the visited cells of a
#   $10\times10$ grid over the floor (at most $\log_2 100 = 6.64$ bits): how much of the
#   arena the robot explores.

# %%
import matplotlib.pyplot as plt
import numpy as np

from paper_checks.plotting import draw_arena, draw_robot, draw_trajectory
from predinfo_theory import arena
from predinfo_theory.arena import Arena, World
from predinfo_theory.transfer import binned_quantities

# %% [markdown]
# ## Size of the run
#
# One robot per gain, `N_STEPS = 25_000` steps (250 s of simulated time) keep the notebook
# near 15 s.  The paper ran 600 000 steps per gain (Figs 3-4) and up to $10^6$ (Sec. 4.2):
# set `N_STEPS = 600_000` and a finer `GAINS` grid to reproduce the figures (about 20
# minutes on one core); `N_ROBOTS > 1` averages independent runs.

# %%
SIGMA = 0.06  # sensor noise (Sec. 4.3)
N_STEPS = 25_000  # steps per gain (paper: 600_000)
N_ROBOTS = 1
GAINS = np.array([0.8, 0.9, 1.0, 1.05, 1.075, 1.1, 1.15, 1.3])
SEED = 4

# %% [markdown]
# ## The arena (Fig. 2)

# %%
a = Arena.paper()
world = World(a, heading=0.0)
fig, ax = plt.subplots(figsize=(5, 5))
draw_arena(ax, a)
draw_robot(ax, world)
ax.set_title("the arena at the start (Fig. 2)")
plt.tight_layout()
print(a)
print(world.params.describe())

# %% [markdown]
# ## A short run: what the robot feels
#
# All gains run in one vectorised call (each robot has the same start and noise at every
# gain: common random numbers).  First the first 3 s of the wheel sensors at three gains:
# around 0 for $c = 0.8$, switching between the branches near $c \approx 1.07$, locked in a
# mode at $c = 1.3$; collisions show up as sudden drops of a wheel rate.

# %%
r = arena.run(GAINS, SIGMA, N_STEPS, n_chains=N_ROBOTS, rng=SEED)
gi = {c: k for k, c in enumerate(GAINS)}
t_s = np.arange(300) * r.dt * r.decimate
fig, axes = plt.subplots(3, 1, figsize=(9, 6), sharex=True)
for ax, c in zip(axes, (0.8, 1.075, 1.3), strict=True):
    ax.plot(t_s, r.sensors[:300, gi[c], 0, 0], lw=0.8, label="left wheel")
    ax.plot(t_s, r.sensors[:300, gi[c], 0, 1], lw=0.8, label="right wheel")
    ax.set(ylabel=f"c = {c}", ylim=(-1.3, 1.3))
axes[0].legend(fontsize=8, loc="upper right")
axes[-1].set_xlabel("time [s]")
axes[0].set_title("sensor values $\\tilde x_t$ seen by the controller")
plt.tight_layout()

# %% [markdown]
# ## Mutual information and spatial entropy against $c$ (Fig. 3)
#
# The sensor MI (mean of the two wheels) rises towards the bifurcation region and falls
# beyond it; the spatial entropy peaks in the same region: **the robot explores most where
# its sensor MI is largest** (the paper: both maxima at $c \approx 1.07$).  For comparison:
# the exact infinite-run 30-bin MI of the model (transfer operator, notebook 3).  Below
# the bifurcation point the robot follows the model; above it the robot's modes are
# stabilised by its mass and by collisions, and a finite run does not see the extra bit.

# %%
mi = r.mutual_information()[:, 0, :].mean(axis=-1)  # (gains,) mean over the wheels
h = r.entropy()[:, 0, :].mean(axis=-1)
hc = r.conditional_entropy()[:, 0, :].mean(axis=-1)
h_space = r.spatial_entropy(cells=10)[:, 0]
model = np.array([binned_quantities(c, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi for c in GAINS])

fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(GAINS, mi, "o-", label="MI - robot")
ax.plot(GAINS, model, "k--", label="MI - model, exact 30-bin limit")
ax.plot(GAINS, h, "s:", label="H(X) - robot")
ax.plot(GAINS, hc, "^:", label="H(X$_{t+1}$|X$_t$) - robot")
ax.set(xlabel="c", ylabel="[bit]", title=f"Fig. 3 (short runs: {N_STEPS} steps)")
ax2 = ax.twinx()
ax2.plot(GAINS, h_space, "D-", color="C4", label="spatial entropy (10 x 10)")
ax2.set_ylabel("spatial entropy [bit]", color="C4")
ax.legend(loc="upper left", fontsize=7)
ax2.legend(loc="upper right", fontsize=7)
plt.tight_layout()
print(" c      MI    model   H(X)  H(X'|X)  spatial  distance  contact")
for k, c in enumerate(GAINS):
    print(f"{c:5.3f}  {mi[k]:.3f}  {model[k]:.3f}  {h[k]:.3f}  {hc[k]:.3f}   "
          f"{h_space[k]:.2f}    {r.distance()[k, 0]:6.1f}    {r.contact_fraction()[k, 0]:.2f}")

# %% [markdown]
# ## Trajectories (Fig. 4)
#
# The body centre over the whole run, for the gains of Fig. 4.  At $c = 0.8$ the robot
# fluctuates near its start; around $c = 1.0$-$1.075$ it travels and bounces off the
# obstacles ("controlled bouncing strategy", Sec. 4.3); at $c = 1.15$ it gets stuck in
# a mode, e.g. rotating or pushing against an obstacle (the paper's "deadlock").

# %%
fig, axes = plt.subplots(1, 4, figsize=(16, 4.4))
for ax, c in zip(axes, (0.8, 1.0, 1.075, 1.15), strict=True):
    draw_trajectory(ax, a, r.poses[:, gi[c], 0, :2], lw=0.5,
                    title=f"c = {c}: spatial entropy {h_space[gi[c]]:.2f} bit")
plt.tight_layout()

# %% [markdown]
# ## Checks
#
# The arena is not analytically solvable, so the checks compare with what is known:
#
# - The layout is the paper's (NOTES.md): inner side 18, 16 boxes of side 1.5, start
#   $(-5, 5)$; the robot never leaves the floor and never sinks more than 5 cm into a wall
#   or obstacle.
# - Below the bifurcation point ($c = 0.8$, linear regime) the wheels follow their targets
#   and the robot's sensor MI matches the model's exact 30-bin limit to 0.1 bit (servo lag
#   and wheel slip make the difference; the finite-sample bias of 25 000 pairs is
#   $< 0.01$ bit).
# - The maxima of the sensor MI and of the spatial entropy both lie in the bifurcation
#   region $1.0 \le c \le 1.15$ (the paper: $c \approx 1.07$), above $c = 0.8$ and
#   $c = 1.3$ by a clear margin.
# - At $c = 1.3$ the robot stays in one mode for the whole run, and its MI is one bit
#   (to 0.1) below the model's limit: the extra bit of eq. (26) is not seen in a finite
#   run (Sec. 4.2; the model's mixing time there is $\sim 10^{10}$ steps).
# - Entropies are bounded: $0 \le I \le H(X) \le \log_2 30$, spatial entropy
#   $\le \log_2 100$.

# %%
assert a.boxes.shape == (16, 4) and a.half_width == a.half_height == 9.0
assert np.allclose(a.boxes[:, 2:], 0.75) and a.start == (-5.0, 5.0)
assert np.all(np.abs(r.poses[..., :2]) < 9.0)
assert np.all(r.max_penetration() < 0.05)

assert abs(mi[gi[0.8]] - model[gi[0.8]]) < 0.1, (mi[gi[0.8]], model[gi[0.8]])
k_mi, k_sp = int(np.argmax(mi)), int(np.argmax(h_space))
assert 1.0 <= GAINS[k_mi] <= 1.15 and 1.0 <= GAINS[k_sp] <= 1.15, (GAINS[k_mi], GAINS[k_sp])
assert mi[k_mi] > max(mi[gi[0.8]], mi[gi[1.3]]) + 0.5
assert h_space[k_sp] > max(h_space[gi[0.8]], h_space[gi[1.3]]) + 1.0
assert abs(model[gi[1.3]] - mi[gi[1.3]] - 1.0) < 0.1

all_mi, all_h = r.mutual_information(), r.entropy()
assert np.all((all_mi >= 0) & (all_mi <= all_h + 1e-9) & (all_h <= np.log2(30) + 1e-9))
assert np.all(r.spatial_entropy() <= np.log2(100) + 1e-9)
print("all checks passed")
