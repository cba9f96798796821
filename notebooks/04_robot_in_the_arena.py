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
# simulator (ODE physics, Sec. 2 and ref. [18]); `predinfo_theory.arena` is a numpy
# re-implementation with lpzrobots' public parameters: the arena of Fig. 2 and Sec. 4.1
# (walls around a square floor, inner side 18, with 16 square obstacles) and a two-wheel
# robot.  Each robot starts at a random free position (Sec. 4.2: "at a random position"),
# drawn from its own random stream; `start="fixed"` starts it at $(-5, 5)$ instead.
#
# **Prerequisites.** Notebooks 1 and 3 (modes, mixing time, the extra bit of eq. 26);
# differential-drive kinematics (two wheels on one axle: equal rates drive straight,
# opposite rates turn on the spot); histogram (binned) entropies.
#
# **Learning objectives.** After this unit you can
# 1. run the closed loop of the paper's robot and read its wheel sensors;
# 2. measure the sensor MI, $H(X)$, $H(X_{t+1}\mid X_t)$ and the spatial entropy against the
#    gain $c$ (Fig. 3) and say where both peak;
# 3. tell apart what a *finite run* hides (the extra bit needs mode switches, i.e. a run
#    longer than the mixing time) from what the *body* does, by comparing with a model run
#    of the same length;
# 4. relate the binned (discrete) entropies of this notebook to the differential ones of
#    notebooks 2, 3 and 6.
#
# **Class time.** 75 min (25 min walkthrough, 50 min exercises; the default run takes
# about 30 s).  Symbols and terms: the shared glossary `docs/glossary.md` (*Glossary and
# notation* in the docs).
#
# **How this robot differs from the paper's.** The re-implementation is planar (no
# tumbling or tipping, no 3-D contact), always starts from the same pose, and its physics
# (servo lag, slip, collisions) is a simplified rigid body, not ODE.  Claims about the
# robot are therefore tested against this robot, and the report says which ones hold.
#
# **Terminology.**
#
# - **Blind robot**: its only sensors are the two **wheel counters** (wheel 1 = left =
#   index 0, wheel 2 = right = index 1, as everywhere in the course); $x_t$ is each wheel's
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
#   arena the robot explores.  **Distance**: path length of the body centre (a robot
#   spinning on the spot drives far and explores nothing).  **Contact**: the fraction of
#   steps touching a wall or an obstacle.  **Deadlock**: a *blocked* spell (in contact,
#   body still, a wheel turning) of at least 3 s; free rotation is not a deadlock.
# - **Entropies here are discrete** (30 bins of width $\Delta = 1/15$), not the
#   differential entropies of notebooks 2, 3 and 6: $H_\Delta \approx h - \log_2\Delta =
#   h + 3.91$ bit, so the noise entropy $h = -2.01$ bit appears as about $+2$ bit here.
#   MI is the same in both (the $\log_2\Delta$ cancels).

# %%
import dataclasses

import matplotlib.pyplot as plt
import numpy as np

from predinfo_theory import arena, exact_conditional_entropy
from predinfo_theory.arena import Arena, World
from predinfo_theory.plotting import draw_arena, draw_robot, draw_trajectory
from predinfo_theory.simulate import map_statistics
from predinfo_theory.transfer import binned_quantities

# %% [markdown]
# ## Size of the run
#
# One robot per gain, `N_STEPS = 25_000` steps (250 s of simulated time) keep the notebook
# near 15 s.  The paper ran 600 000 steps per gain (Figs 3-4) and up to $10^6$ (Sec. 4.2):
# set `N_STEPS = 600_000` and a finer `GAINS` grid to reproduce the figures (about 20
# minutes on one core).  `N_ROBOTS > 1` runs independent robots (own noise, same start);
# the figure and the table then show the mean over robots (and wheels), the trajectories
# robot 0.  Cells below look gains up by the *nearest* grid value, so any grid works.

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


def at(value, grid=GAINS):
    """Index of the grid value nearest to ``value`` (a changed grid never breaks a cell)."""
    return int(np.argmin(np.abs(np.asarray(grid) - value)))


t_s = np.arange(300) * r.dt * r.decimate
fig, axes = plt.subplots(3, 1, figsize=(9, 6), sharex=True)
for ax, c in zip(axes, (0.8, 1.075, 1.3), strict=True):
    ax.plot(t_s, r.sensors[:300, at(c), 0, 0], lw=0.8, label="wheel 1 (left)")
    ax.plot(t_s, r.sensors[:300, at(c), 0, 1], lw=0.8, label="wheel 2 (right)")
    ax.set(ylabel=f"c = {GAINS[at(c)]:g}", ylim=(-1.3, 1.3))
axes[0].legend(fontsize=8, loc="upper right")
axes[-1].set_xlabel("time [s]")
axes[0].set_title("sensor values $\\tilde x_t$ seen by the controller")
plt.tight_layout()

# %% [markdown]
# ## Mutual information and spatial entropy against $c$ (Fig. 3)
#
# The sensor MI (mean of the two wheels) rises towards the bifurcation region and falls
# beyond it; the spatial entropy peaks in the same region: **the robot explores most near
# where its sensor MI is largest** (the paper: both maxima at $c \approx 1.07$;
# [report `fig3.argmax`: reproduced]).  Whether the two maxima coincide "nearly exactly"
# the paper-size runs cannot decide: from random starts the MI peaks at 1.059 ± 0.006 and
# the spatial entropy at 1.072 ± 0.006, a difference that straddles the report's margin of
# 0.025 [report `fig3.coincidence`: inconclusive].
#
# Two model curves: the exact *infinite-run* 30-bin MI of the map (transfer operator,
# notebook 3), and a *model run of the same length* as the robot's (`map_statistics`,
# the map simulated for `N_STEPS` steps, as many chains as robot wheels, the same 30
# bins, the MI of each chain averaged like the robot's wheels).  Up to the MI maximum the
# robot follows the model run
# [report `fig3.agreement`: reproduced].  Above $c \approx 1.1$ both finite runs fall
# below the infinite-run limit: the extra bit of eq. (26) needs switches between the
# modes, and the model's mixing time grows from $1.6\times10^4$ steps at $c = 1.15$ to
# $8.3\times10^5$ at $c = 1.2$, longer than the run.  So the drop is mostly the run
# being shorter than the mixing time, which the model run of the same length shows too.
# The paper attributes the robot's faster drop to its mass and collisions stabilising the
# modes; on this robot the report cannot decide that explanation: at the paper's size the
# robot's MI drops at the same gain as the model run's (to within its uncertainty), and a
# four times heavier body moves this robot into another regime (its MI still rises at
# $c = 1.3$) instead of stabilising the modes it has, so the masses are not compared at
# matched regimes [report `sec4.3.faster_decay`: inconclusive],
# [report `sec4.3.mass_decay`: inconclusive], [report `sec4.3.mass_residence`: inconclusive].
# Exercise 1 asks you to test it.

# %%
mi = r.mutual_information().mean(axis=(1, 2))  # (gains,) mean over robots and wheels
h = r.entropy().mean(axis=(1, 2))
hc = r.conditional_entropy().mean(axis=(1, 2))
h_space = r.spatial_entropy(cells=10).mean(axis=1)
dist, contact = r.distance().mean(axis=1), r.contact_fraction().mean(axis=1)
dead = r.deadlock_fraction().mean(axis=1)
model = np.array([binned_quantities(c, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi for c in GAINS])
model_run = map_statistics(GAINS, SIGMA, N_STEPS, n_chains=2 * N_ROBOTS, rng=SEED,
                           progress=False).mi_chains.mean(axis=-1)  # same length and bins

fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(GAINS, mi, "o-", label="MI - robot")
ax.plot(GAINS, model, "k--", label="MI - model, exact 30-bin limit (infinite run)")
ax.plot(GAINS, model_run, "kx-", lw=0.8, label=f"MI - model run of {N_STEPS} steps")
ax.plot(GAINS, h, "s:", label="H(X) - robot")
ax.plot(GAINS, hc, "^:", label="H(X$_{t+1}$|X$_t$) - robot")
ax.set(xlabel="c", ylabel="[bit]", title=f"Fig. 3 (short runs: {N_STEPS} steps)")
ax2 = ax.twinx()
ax2.plot(GAINS, h_space, "D-", color="C4", label="spatial entropy (10 x 10)")
ax2.set_ylabel("spatial entropy [bit]", color="C4")
ax.legend(loc="upper left", fontsize=7)
ax2.legend(loc="upper right", fontsize=7)
plt.tight_layout()
print(" c      MI   model(inf) model(run)  H(X)  H(X'|X)  spatial  distance[m]  contact  deadlock")
for k, c in enumerate(GAINS):
    print(f"{c:5.3f}  {mi[k]:.3f}   {model[k]:.3f}      {model_run[k]:.3f}     {h[k]:.3f}  "
          f"{hc[k]:.3f}   {h_space[k]:.2f}    {dist[k]:7.1f}     {contact[k]:.2f}     "
          f"{dead[k]:.2f}")

# %% [markdown]
# Reading the table: `distance` is the path length and `contact` the fraction of steps
# touching something.  At large $c$ the two wheels lock on opposite branches and the
# robot **spins on the spot**: it drives a long way (hundreds of metres) with almost zero
# spatial entropy and no contact.  That is a stable mode, not a deadlock (`deadlock` is 0
# unless it is pushing against a wall or an obstacle).

# %% [markdown]
# ## Trajectories (Fig. 4)
#
# The body centre over the whole run, for the gains of Fig. 4.  At $c = 0.8$ the robot
# fluctuates near its start; around $c = 1.0$-$1.075$ it travels and bounces off the
# obstacles ("controlled bouncing strategy", Sec. 4.3); at $c = 1.15$ it gets stuck in
# a mode for long stretches.  The paper's Fig. 4 caption calls the $c = 1.15$ run "caught
# two times in a deadlock"; here "deadlock" is kept for pushing against an obstacle with
# the body still (the `deadlock` column), while rotating freely on the spot is a mode
# [report `fig4.trajectories`: reproduced].  Robot 0 is drawn.

# %%
fig, axes = plt.subplots(1, 4, figsize=(16, 4.4))
for ax, c in zip(axes, (0.8, 1.0, 1.075, 1.15), strict=True):
    draw_trajectory(ax, a, r.poses[:, at(c), 0, :2], lw=0.5,
                    title=f"c = {GAINS[at(c)]:g}: spatial entropy "
                          f"{r.spatial_entropy(cells=10)[at(c), 0]:.2f} bit")
plt.tight_layout()

# %% [markdown]
# ## Checks
#
# The arena is not analytically solvable, so the checks compare with what is known:
#
# - The layout is that of Fig. 2 (Sec. 4.1): inner side 18, 16 boxes of side 1.5, the
#   fixed start $(-5, 5)$ (`start="fixed"`); the robot never leaves the floor and never
#   sinks more than 5 cm into a wall or obstacle.
# - Below the bifurcation point ($c = 0.8$, linear regime) the wheels follow their targets
#   and the robot's sensor MI matches the model's exact 30-bin limit to 0.1 bit (servo lag
#   and wheel slip make the difference; the finite-sample bias of 25 000 pairs is
#   $< 0.01$ bit).  The model run of the same length agrees with the infinite-run limit
#   there to 0.05 bit.
# - The maxima of the sensor MI and of the spatial entropy both lie in the bifurcation
#   region $1.0 \le c \le 1.15$ (the paper: $c \approx 1.07$), above $c = 0.8$ and
#   $c = 1.3$ by a clear margin.
# - At $c = 1.3$ the robot stays in one mode for the whole run, and its MI is one bit
#   (to 0.1) below the model's limit: the extra bit of eq. (26) is not seen in a finite
#   run (Sec. 4.2; the model's mixing time there is $\sim 10^{10}$ steps), and so is the
#   model run of the same length (within 0.15 bit of the robot).
# - Entropies are bounded: $0 \le I \le H(X) \le \log_2 30$, spatial entropy
#   $\le \log_2 100$.

# %%
assert a.boxes.shape == (16, 4) and a.half_width == a.half_height == 9.0
assert np.allclose(a.boxes[:, 2:], 0.75) and a.start == (-5.0, 5.0)
assert np.all(np.abs(r.poses[..., :2]) < 9.0)
assert np.all(r.max_penetration() < 0.05)

lo, hi = at(0.8), at(1.3)
assert abs(mi[lo] - model[lo]) < 0.1, (mi[lo], model[lo])
assert abs(model_run[lo] - model[lo]) < 0.05, (model_run[lo], model[lo])
k_mi, k_sp = int(np.argmax(mi)), int(np.argmax(h_space))
assert 1.0 <= GAINS[k_mi] <= 1.15 and 1.0 <= GAINS[k_sp] <= 1.15, (GAINS[k_mi], GAINS[k_sp])
assert mi[k_mi] > max(mi[lo], mi[hi]) + 0.5
assert h_space[k_sp] > max(h_space[lo], h_space[hi]) + 1.0
assert abs(model[hi] - mi[hi] - 1.0) < 0.1
assert abs(model_run[hi] - mi[hi]) < 0.15, (model_run[hi], mi[hi])

all_mi, all_h = r.mutual_information(), r.entropy()
assert np.all((all_mi >= 0) & (all_mi <= all_h + 1e-9) & (all_h <= np.log2(30) + 1e-9))
assert np.all(r.spatial_entropy() <= np.log2(100) + 1e-9)
print("all checks passed")

# %% [markdown]
# ## A second engine: the same robot in MuJoCo (3-D)
#
# Everything above is one model of the robot: a 2-D rigid body with Coulomb friction.  The
# paper's simulator (lpzrobots) is 3-D rigid-body physics, so the library builds the same
# robot, arena, servo and controller in MuJoCo as well
# (`predinfo_theory.arena.mujoco.run_mujoco`, same signature and the same `ArenaRun`
# result; the optional `[mujoco]` extra).  Below the peak the wheels follow their targets
# in both engines; at the MI peak MuJoCo's robot also peaks near the paper's gain
# [report `fig3.mujoco.argmax`: reproduced], but its walls are soft and frictionless
# enough that it slides off where the 2-D robot is pinned: at $c = 1.15$ it is almost
# never deadlocked, so Fig. 4's third panel is not what MuJoCo shows
# [report `fig4.mujoco.trajectories`: not-reproduced].  A physics claim that depends on
# the engine is a claim about the model, not only about the robot.

# %%
try:
    from predinfo_theory.arena.mujoco import run_mujoco
except ImportError as exc:  # the extra is optional: pip install "predinfo_theory[mujoco]"
    print("MuJoCo is not installed:", exc)
else:
    two = {"numpy 2-D": arena.run, "MuJoCo 3-D": run_mujoco}
    gains3 = [0.8, 1.075, 1.15]
    print(f"{'engine':>11} {'c':>6} {'MI [bit]':>9} {'spatial H':>10} {'contact':>8} "
          f"{'deadlock':>9}")
    for name, engine in two.items():
        rr = engine(gains3, SIGMA, 3000, n_chains=1, rng=SEED, progress=False)
        for k, c in enumerate(gains3):
            print(f"{name:>11} {c:>6g} {rr.mutual_information()[k, 0].mean():>9.2f} "
                  f"{rr.spatial_entropy(cells=10)[k, 0]:>10.2f} "
                  f"{rr.contact_fraction()[k, 0]:>8.2f} {rr.deadlock_fraction()[k, 0]:>9.2f}")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (the mass hypothesis)
# The paper explains the robot's faster MI drop above $c \approx 1.1$ by its mass (and
# collisions) stabilising the modes.  Make the body four times heavier
# (`dataclasses.replace(World(a).params, body_mass=...)`, passed as `params=` to
# `arena.run`) and compare the sensor MI of the light and the heavy robot at
# $c = 1.15$ with the model run of the same length.  Does the heavier robot lose the extra
# bit sooner?  (The report's rows `sec4.3.mass_decay` and `sec4.3.mass_residence` do this
# on longer runs and more robots.)
#
# ### Exercise 2 (run length and exploration)
# Compute the spatial entropy of the first quarter of the run at $c \approx 1.075$ from
# `r.poses` (a $10\times10$ histogram of the positions over the floor $[-9, 9]^2$) and
# compare it with the whole run.  Why must a short run underestimate how much the robot
# explores, and why is the effect weak at $c = 0.8$?
#
# ### Exercise 3 (discrete vs differential entropy)
# For the model at $c = 0.8$ compare the binned conditional entropy of a long model run
# (`map_statistics(...).conditional_entropy`) with the differential one,
# `exact_conditional_entropy(0.8, SIGMA)` $= \tfrac12\log_2(2\pi e\sigma^2)$.  Check
# the bridge $H_\Delta \approx h - \log_2\Delta$ with $\Delta = 2/30$.
#
# ### Exercise 4 (one run is not an average)
# Six model runs of `N_STEPS` steps (`map_statistics(..., n_chains=6).mi_chains`) at
# $c = 0.8$ and $c = 1.15$: compare the spread of their MI.  Why is it so much larger at
# 1.15?  What does it mean for a figure drawn from one robot?  (For the robot itself, set
# `N_ROBOTS = 3`: at $c = 1.15$ one seed gave 1.555 bit for robot 0 and 1.166 bit averaged
# over three.)

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: a four times heavier body at c = 1.15 (the light robot is robot 0 above)
base_params = World(a).params
heavy_params = dataclasses.replace(base_params, body_mass=4 * base_params.body_mass)
c_ex = GAINS[at(1.15)]
heavy = arena.run(np.array([c_ex]), SIGMA, N_STEPS, rng=SEED, params=heavy_params,
                  record_poses=False, progress=False)
mi_light = float(r.mutual_information()[at(1.15), 0].mean())
mi_heavy = float(heavy.mutual_information()[0, 0].mean())
limit_ex = binned_quantities(c_ex, SIGMA, bins=30, value_range=(-1.0, 1.0)).mi
print(f"c = {c_ex:g}: MI light robot {mi_light:.3f}, heavy robot {mi_heavy:.3f}, model run "
      f"{model_run[at(1.15)]:.3f}, infinite-run limit {limit_ex:.3f} bit")
# Answer: the light robot and the model run lie below the infinite-run limit: the run is
# not much longer than the mixing time (1.6e4 steps), so how many mode switches it holds
# is luck.  The heavy robot is not lower; with this seed it is *higher*, even above the
# map's limit: a heavier body no longer follows the map (its wheels lag behind their
# targets, so successive sensor values are more alike), which is not "mass stabilising
# the modes".  One robot per mass proves little; on more robots and longer runs the
# report cannot decide it either (sec4.3.mass_decay, sec4.3.mass_residence inconclusive:
# the heavy robot is in another regime, not the light robot's with more stable modes).
assert model_run[at(1.15)] < limit_ex and mi_light < limit_ex
assert mi_heavy > mi_light - 0.5  # the heavier robot does not lose the extra bit sooner here
assert 0 <= mi_heavy <= np.log2(30)

# %%
# Exercise 2: spatial entropy of a quarter of the run vs the whole run
def floor_entropy(xy, cells=10):
    counts, _, _ = np.histogram2d(xy[:, 0], xy[:, 1], bins=cells, range=[[-9, 9], [-9, 9]])
    p = counts.ravel() / counts.sum()
    p = p[p > 0]
    return float(-(p * np.log2(p)).sum())


for c in (0.8, 1.075):
    xy = r.poses[:, at(c), 0, :2]
    quarter, whole = floor_entropy(xy[: len(xy) // 4]), floor_entropy(xy)
    print(f"c = {GAINS[at(c)]:g}: spatial entropy, first quarter {quarter:.2f} bit, "
          f"whole run {whole:.2f} bit (library: {r.spatial_entropy(cells=10)[at(c), 0]:.2f})")
# Answer: a short run has visited fewer cells, and the plug-in entropy of visits only sees
# cells already visited; at c = 0.8 the robot stays near its start, so the first quarter
# already contains almost everything it will ever visit.
xy = r.poses[:, at(1.075), 0, :2]
assert floor_entropy(xy) >= floor_entropy(xy[: len(xy) // 4]) - 0.1
assert abs(floor_entropy(xy) - r.spatial_entropy(cells=10)[at(1.075), 0]) < 0.3

# %%
# Exercise 3: the bridge between binned and differential entropy
long_run = map_statistics(0.8, SIGMA, 200_000, n_chains=2, rng=SEED, progress=False)
h_diff = exact_conditional_entropy(0.8, SIGMA)
delta = 2 / 30
print(f"binned H(X'|X) = {float(long_run.conditional_entropy):.3f} bit, differential h = "
      f"{h_diff:.3f} bit, h - log2(Delta) = {h_diff - np.log2(delta):.3f} bit")
# Answer: -2.01 + 3.91 = 1.90 bit; the binned value is a little higher (bins of width
# 0.067 are only about one sigma wide, so the bridge is approximate).
assert abs(float(long_run.conditional_entropy) - (h_diff - np.log2(delta))) < 0.25

# %%
# Exercise 4: six model runs of N_STEPS steps at c = 0.8 and 1.15
six = map_statistics(np.array([0.8, 1.15]), SIGMA, N_STEPS, n_chains=6, rng=SEED + 1,
                     progress=False).mi_chains  # (2 gains, 6 runs)
print("MI per run:", six.round(3).tolist())
# Answer: at 1.15 each run's MI depends on how many mode switches it happened to contain
# (about one per mixing time, 1.6e4 steps), so runs differ by tenths of a bit; at 0.8 the
# process mixes within a few steps (`mixing_time(0.8, 0.06)` ~ 5) and every run gives
# the same MI.  A figure from one
# robot shows one draw of that spread.
spread = six.max(axis=1) - six.min(axis=1)
assert spread[1] > 3 * spread[0], spread
