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
# The total MI over the antisymmetric family at this noise, against the diagonal optimum
# (d = 0).  The report row `eq8.coupled.mi_maximum` gives the maxima for sigma = 0.06, 0.1
# and 0.2 (`python -m paper_checks --full --only eq8.coupled`).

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
print("all checks passed")
