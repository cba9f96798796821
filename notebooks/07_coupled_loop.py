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
# # 7. The two-wheel loop with a coupled controller (beyond the paper)
#
# Ay et al. (2008), eqs. (2), (7)-(8): the controller is a general $2\times 2$ matrix $C$,
# but every result of the paper is for $C = \mathrm{diag}(c, c)$ (eq. 3).  Here the loop
# $x_{t+1} = \tanh(C x_t) + \sigma\xi_{t+1}$ is solved exactly for any $C$.
#
# **Prerequisites.** Notebooks 1-3 and 6 (the one-channel map, its exact MI, transfer
# entropy); linear algebra of $2\times2$ matrices (rotations, symmetries of the square);
# Markov transition operators.
#
# **Learning objectives.** After this unit you can
# 1. reduce the diagonal loop to two one-channel maps and check it numerically;
# 2. compute the exact 2-D MI, the per-wheel MI and the transfer entropy of coupled
#    controllers, and say which of them the paper's robot measures;
# 3. answer "does coupling raise the MI?": it depends on *which* MI;
# 4. use exact values as ground truth for an estimator's convergence.
#
# **Class time.** 60 min (30 min walkthrough, 30 min exercises).  Symbols and terms: the
# shared glossary `docs/glossary.md` (*Glossary and notation* in the docs).  Wheel 1 =
# left = $x_1$ = index 0, wheel 2 = right = $x_2$ = index 1.
#
# **Terminology.**
#
# - **Transfer operator**: the map $p \mapsto \int K(x'|x)\,p(x)\,dx$ that moves a density
#   one step forward; its eigenvector with eigenvalue 1 is the **stationary density**.  For
#   the loop the kernel is a product of two 1-D Gaussians, so it is applied through two
#   $n \times n^2$ factors, never as an $n^2 \times n^2$ matrix.
# - **Symmetry projection**: reflections and quarter turns of the square that commute with
#   $C$ also commute with the loop; the solver works on densities invariant under them, so
#   modes related by a symmetry keep equal weight however rarely the loop switches.
# - **Per-wheel MI**: $I(X_{i,t+1}; X_{i,t})$, what one sensor of the robot measures.
# - **Transfer entropy** from wheel $j$ to wheel $i$ (one-step histories):
#   $T_{j\to i} = I(X_{i,t+1}; X_{j,t} \mid X_{i,t})$, the information wheel $j$'s present
#   adds about wheel $i$'s next value beyond wheel $i$'s own present.
# - **Grid-refinement error**: every exact value is computed on two grids; their
#   difference is reported with it.

# %%
import matplotlib.pyplot as plt
import numpy as np

from predinfo_theory import (
    KSG,
    exact_mutual_information,
    loop_mi_family,
    loop_mutual_information,
    loop_stationary_density,
    loop_transfer_entropy,
    loop_wheel_mutual_information,
    simulate_loop,
)

# %% [markdown]
# **Size cell.**  `SIGMA = 0.2` keeps each exact value well below a second; the paper's
# noise, 0.06, takes a few seconds per value (see `benchmarks/bench_coupled_loop.py`).
# `LENGTHS` are the simulated series lengths of the estimator section.

# %%
SIGMA = 0.2
LENGTHS = (1000, 4000, 16000, 64000)
SEEDS = range(3)

# %% [markdown]
# ## Diagonal C: two copies of the one-channel map
#
# For $C = \mathrm{diag}(c_1, c_2)$ the wheels are independent and every 2-D quantity is
# the sum (or the copy) of the one-channel exact values of notebook 3.

# %%
C_diag = np.diag([0.8, 1.3])
mi2 = loop_mutual_information(C_diag, SIGMA)
print(mi2)
print("sum of one-channel MIs:",
      exact_mutual_information(0.8, SIGMA) + exact_mutual_information(1.3, SIGMA))
print("T_2->1 at diagonal C:", loop_transfer_entropy(C_diag, SIGMA).value)

# %% [markdown]
# ## Coupled controllers: densities
#
# A one-way drive (wheel 2 feeds wheel 1), mutual excitation $[[c, d], [d, c]]$ and a
# rotation $[[c, d], [-d, c]]$.  The rotation turns the four modes of the diagonal loop
# into a ring.

# %%
controllers = {
    "one way [[0.6, 0.5], [0, 0.6]]": np.array([[0.6, 0.5], [0.0, 0.6]]),
    "mutual [[1.1, 0.3], [0.3, 1.1]]": np.array([[1.1, 0.3], [0.3, 1.1]]),
    "rotation [[1.2, 0.6], [-0.6, 1.2]]": np.array([[1.2, 0.6], [-0.6, 1.2]]),
}
fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, (name, C) in zip(axes, controllers.items(), strict=True):
    d = loop_stationary_density(C, SIGMA)
    ax.pcolormesh(d.nodes, d.nodes, d.values.T, shading="nearest")
    ax.set_title(f"{name}\nsymmetries: {len(d.symmetries)}", fontsize=9)
    ax.set_xlabel("x1")
    ax.set_ylabel("x2")
    ax.set_aspect("equal")
fig.tight_layout()

# %%
for name, C in controllers.items():
    print(f"{name:38s} I = {loop_mutual_information(C, SIGMA).value:.4f}  "
          f"wheel I = {loop_wheel_mutual_information(C, SIGMA, 1).value:.4f}  "
          f"T_2->1 = {loop_transfer_entropy(C, SIGMA, 2, 1).value:.4f}  "
          f"T_1->2 = {loop_transfer_entropy(C, SIGMA, 1, 2).value:.4f} bit")

# %% [markdown]
# ## Does coupling raise the MI?
#
# The total MI over the antisymmetric (rotation) family $[[c, d], [-d, c]]$ at this noise,
# against the diagonal optimum ($d = 0$), and the per-wheel MI, which is what the paper's
# robot measures (one wheel counter at a time).  The report row answers the same question
# at $\sigma = 0.25$ in its fast mode [report `eq8.coupled.mi_maximum`: verified]: the
# symmetric coupling never beats the diagonal optimum, the rotation raises the total MI
# by 0.18 bit with its maximum at the edge of the scanned range, and the per-wheel MI is
# largest at $d = 0$ in both families (its other noise levels are in the paper-size run,
# `predinfo check`).

# %%
fam = loop_mi_family("antisymmetric", np.linspace(0.8, 1.6, 5), np.linspace(0.0, 1.0, 5),
                     SIGMA)
fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
for k, key in enumerate(("mi", "wheel_mi")):
    im = ax[k].pcolormesh(fam["d"], fam["c"], fam[key], shading="nearest")
    fig.colorbar(im, ax=ax[k], label="bit")
    ax[k].set_xlabel("d (rotation)")
    ax[k].set_ylabel("c")
    ax[k].set_title("I(X_{t+1}; X_t)" if key == "mi" else "per-wheel I")
fig.tight_layout()
print("best total on the scan:", fam["mi"].max(), " at d = 0:", fam["mi"][:, 0].max())
print("best per-wheel MI on the scan:", fam["wheel_mi"].max(), " at d = 0:",
      fam["wheel_mi"][:, 0].max())
i_best, j_best = np.unravel_index(np.argmax(fam["mi"]), fam["mi"].shape)
print(f"total MI maximum at c = {fam['c'][i_best]:g}, d = {fam['d'][j_best]:g}"
      f"{' (edge of the scan)' if j_best == len(fam['d']) - 1 else ''}")

# %% [markdown]
# **The answer: yes for the 2-D MI, no for the per-wheel MI.**  Rotation raises the MI of
# the pair $(X_{1}, X_{2})$ all the way to the edge of the scan (the ring of states
# makes the next 2-D state more predictable), while the per-wheel MI falls as soon as
# $d > 0$: part of what each wheel's next value depends on is now the *other* wheel, which
# a single wheel counter does not see.  Since the paper measures the MI per wheel
# (Sec. 4.2), coupling would lower the quantity its robot maximises.  Exercise 1 widens
# the scan to look for the true maximum.

# %% [markdown]
# ## Ground truth for estimators: KSG transfer entropy converges to the exact value
#
# The transfer entropy of the one-way loop from simulated series, by the chain rule
# $T_{2\to 1} = I(X_1'; (X_1, X_2)) - I(X_1'; X_1)$ with two KSG estimates (k = 4), for
# growing series length, against the exact value.

# %%
C = controllers["one way [[0.6, 0.5], [0, 0.6]]"]
te_exact = loop_transfer_entropy(C, SIGMA, 2, 1)
ksg = KSG(k=4)
est = np.empty((len(LENGTHS), len(SEEDS)))
for i, n in enumerate(LENGTHS):
    for j, seed in enumerate(SEEDS):
        x = simulate_loop(C, SIGMA, n + 1, burn_in=500, rng=seed)[:, 0, :]
        est[i, j] = ksg.estimate(x[1:, :1], x[:-1]) - ksg.estimate(x[1:, 0], x[:-1, 0])
err = np.abs(est - te_exact.value).mean(axis=1)
fig, ax = plt.subplots(figsize=(5, 3.5))
ax.loglog(LENGTHS, err, "o-", label="mean |KSG - exact|")
ax.loglog(LENGTHS, err[0] * np.sqrt(LENGTHS[0] / np.array(LENGTHS)), "k:", label="n^-1/2")
ax.set_xlabel("series length n")
ax.set_ylabel("bit")
ax.legend()
print(te_exact, "\nKSG estimates (rows: n):\n", est.round(4))

# %% [markdown]
# ## Checks

# %%
i_sum = exact_mutual_information(0.8, SIGMA) + exact_mutual_information(1.3, SIGMA)
assert abs(mi2.value - i_sum) < 1e-9 and mi2.error < 1e-9
assert abs(loop_transfer_entropy(C_diag, SIGMA).value) < 1e-9
assert abs(loop_transfer_entropy(C, SIGMA, 1, 2).value) < 1e-10   # nothing flows 1 -> 2
assert te_exact.value > 0.1 and te_exact.error < 1e-9
# KSG's error shrinks with n (the longest run is within 0.02 bit, ~4 sd there)
assert err[-1] < err[0] and err[-1] < 0.02, err
# coupling: the rotation raises the total MI above the diagonal optimum, not the wheel MI
assert fam["mi"].max() > fam["mi"][:, 0].max() + 0.01
assert fam["wheel_mi"][:, 0].max() >= fam["wheel_mi"].max() - 1e-6
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (where is the true maximum?)
# The total MI of the rotation family peaked at the edge of the scan.  Widen the range
# (`c` up to 2.2, `d` up to 2) on a coarse grid and locate the maximum again.  Is it
# inside the new range?  Does the per-wheel MI maximum move?
#
# ### Exercise 2 (the diagonal identity)
# For $C = \mathrm{diag}(1.1, 0.5)$ check that the 2-D MI is the sum of the two
# one-channel exact MIs and that both transfer entropies vanish.
#
# ### Exercise 3 (symmetry of transfer entropy)
# For the mutual controller $[[1.1, 0.3], [0.3, 1.1]]$, predict from the swap symmetry
# $x_1 \leftrightarrow x_2$ how $T_{1\to2}$ and $T_{2\to1}$ compare, then compute them.
# For the one-way controller, why is $T_{1\to2} = 0$ exactly?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: a wider, coarse scan of the rotation family
wide = loop_mi_family("antisymmetric", np.linspace(1.0, 2.2, 4), np.linspace(0.0, 2.0, 5),
                      SIGMA)
iw, jw = np.unravel_index(np.argmax(wide["mi"]), wide["mi"].shape)
print(f"wide scan: total MI maximum {wide['mi'].max():.4f} bit at c = {wide['c'][iw]:g}, "
      f"d = {wide['d'][jw]:g}; per-wheel maximum at d = "
      f"{wide['d'][np.unravel_index(np.argmax(wide['wheel_mi']), wide['mi'].shape)[1]]:g}")
# Answer: the total MI keeps growing with the rotation beyond the first scan; on the
# wide grid its maximum is again at the largest d scanned (d = 2 at sigma = 0.2), so the
# "maximum" of a finite scan is its edge, not a maximum of the family: widen further
# (cost grows with c and d) before naming one.  The per-wheel maximum stays at d = 0.
assert wide["mi"].max() >= fam["mi"].max() - 1e-6
assert wide["d"][jw] > 0
assert wide["wheel_mi"][:, 0].max() >= wide["wheel_mi"].max() - 1e-6

# %%
# Exercise 2: the diagonal identity for diag(1.1, 0.5)
C2 = np.diag([1.1, 0.5])
i2 = loop_mutual_information(C2, SIGMA).value
i_parts = exact_mutual_information(1.1, SIGMA) + exact_mutual_information(0.5, SIGMA)
t21, t12 = (loop_transfer_entropy(C2, SIGMA, 2, 1).value,
            loop_transfer_entropy(C2, SIGMA, 1, 2).value)
print(f"2-D MI {i2:.6f}, sum of one-channel MIs {i_parts:.6f}; T_2->1 {t21:.2e}, "
      f"T_1->2 {t12:.2e}")
# Answer: independent channels: the 2-D MI is the sum, and nothing flows either way.
assert abs(i2 - i_parts) < 1e-8 and abs(t21) < 1e-9 and abs(t12) < 1e-9

# %%
# Exercise 3: transfer entropy of the mutual controller
Cm = controllers["mutual [[1.1, 0.3], [0.3, 1.1]]"]
tm12 = loop_transfer_entropy(Cm, SIGMA, 1, 2).value
tm21 = loop_transfer_entropy(Cm, SIGMA, 2, 1).value
print(f"mutual: T_1->2 = {tm12:.5f}, T_2->1 = {tm21:.5f} bit")
# Answer: swapping the wheels maps the loop onto itself, so T_1->2 = T_2->1 (and > 0:
# each wheel's present adds to the other's prediction).  In the one-way loop wheel 2's
# update tanh(0.6 x_2) + noise does not contain x_1 at all, so T_1->2 = 0 exactly.
assert abs(tm12 - tm21) < 1e-6 and tm12 > 1e-3

