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
# # 5. The learning rule (eqs 29-30, 34-35, A.4) and the exact gradient
#
# Ay et al. (2008), Section 5 and Appendix A.4.
#
# **Prerequisites.** Notebooks 1-4 (fixed points, the closed forms (25)-(26), the exact MI
# and its maximum, the arena); gradient ascent and the chain rule; pitchfork bifurcations;
# the idea of an adiabatic (slow-parameter) average.
#
# **Learning objectives.** After this unit you can
# 1. derive rule (30) from eq. (29) and the closed forms, and its stationary point
#    $c^* = 1.191$;
# 2. predict where the online rule ends up at a given noise (the zero of its mean drift)
#    and compare it with the MI maximum: the rule is near the maximum only for moderate
#    noise, and *not* at the paper's $\sigma = 0.06$;
# 3. keep apart the two "exact gradients" (the true-MI gradient and the total derivative
#    of closed form (26));
# 4. explain the embodied lesson: on the robot the rule stops at $c \approx 1.20$, where
#    the robot is deadlocked most of the time and explores almost nothing.
#
# **Class time.** 80 min (40 min derivation and end points, 40 min exercises).  Symbols
# and terms: the shared glossary `docs/glossary.md` (*Glossary and notation* in the docs).
#
# **Terminology.**
#
# - **Gradient ascent** (eq. 29): change the controller gain in the direction that
#   increases the MI, $\Delta c = \varepsilon_0\,\partial I(X_{t+1}; X_t)/\partial c$, with
#   a **learning rate** $\varepsilon_0 > 0$.
# - **Explicit rule** (eqs 30, 35): using the closed forms (25)-(26) with the fixed point
#   held fixed, the gradient becomes $\Delta c = \varepsilon(1 - 2c\,x\,g(cx))$, and online,
#   with the current sensor value $x_t$ and motor value $y_t = \tanh(c x_t)$,
#   $\Delta c = \varepsilon - 2\varepsilon\,c\,x_t y_t$.  All dependence on the MI itself is
#   absorbed into the **effective learning rate** $\varepsilon$ (eq. 34), which changes the
#   speed, not the direction.
# - **Anti-Hebbian**: the term $-2\varepsilon c\,x_t y_t$ weakens the connection when input
#   $x_t$ and output $y_t$ are correlated (a Hebbian rule would strengthen it).
# - **Stationary point**: where the rule stops on average.  With $x$ at its fixed point,
#   $1 = 2cx^2$ and $x = \tanh(cx)$, printed as $c = 1.191$.
# - **"Exact gradient" means two different things**, named apart in this course:
#   (a) the **true-MI gradient**, eq. (29) with the exact MI of the noisy loop (transfer
#   operator, notebook 3) instead of the closed forms: `exact_gradient_ascent` climbs
#   with it to the real MI maximum $c_I$;
#   (b) the **total derivative of closed form (26)**, which also differentiates the fixed
#   point $x^*(c)$ (the remark at the end of A.4): it is negative for every $c > 1$ and
#   drives $c$ to the bifurcation point.
# - **MI maximum** $c_I$ (`mi_maximum`): the report's "effective bifurcation point"
#   (1.058 at $\sigma = 0.06$), not the onset of bimodality (1.0018).

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from predinfo_theory import (
    arena,
    exact_gradient_ascent,
    exact_mutual_information,
    fixed_points,
    learn_arena,
    learn_map,
    learning_rule_fixed_point,
    mi_maximum,
    rule_adiabatic_point,
)
from predinfo_theory.display import show_derivation  # derive(paper_id), then display it

sp.init_printing(use_latex="mathjax")  # LaTeX rendered by the browser

# %% [markdown]
# ## Size of the run
#
# Learning is cheap on the one-channel map ($10^5$ steps for 12 chains in well under a
# second) and costly in the arena (physics per step), so the arena run is short.  The
# paper shows no learning curves; the values below are the notebook's own.  Longer runs
# (`N_LEARN = 10**6`, `N_ARENA = 200_000`) only tighten the averages.

# %%
EPS = 0.005  # effective learning rate of eq. (30)
N_LEARN = 100_000  # steps of the online rule on the map
SIGMAS = np.array([0.01, 0.03, 0.06, 0.1, 0.2])  # noise levels compared
C_STARTS = np.array([0.5, 0.8, 1.5, 2.5])  # initial gains of the traces
N_ARENA = 8_000  # learning steps of the robot
SEED = 5

# %% [markdown]
# ## The derivation (App. A.4)
#
# Chain rule: $\partial I/\partial c = (\partial I/\partial L)(\partial L/\partial c)$ with
# $\partial I/\partial L = L/((1-L^2)\ln 2)$ and, at fixed $x$,
# $\partial L/\partial c = (1 - 2z\,g(z))\,g'(z)$, $z = cx$.  The extra bit $\theta$ of
# eq. (26) is a constant and drops out of the gradient.

# %%
d_parts = {k: show_derivation(k) for k in ("eq29", "A.4.dI_dL", "A.4.dL_dc", "A.4.dI_dc")}

# %% [markdown]
# Absorbing the positive factor into $\varepsilon$ (eq. 34) gives rule (35), and replacing
# the fixed point by the current values gives rule (30).

# %%
d_rules = {k: show_derivation(k) for k in ("eq34", "eq35", "eq30", "eq30.anti_hebbian")}

# %% [markdown]
# **The stationary point.**  Learning stops where $1 = 2cxy = 2cx^2$ with $x = \tanh(cx)$.
# Substituting $c = 1/(2x^2)$ leaves one equation, $x = \tanh(1/(2x))$, with one root.

# %%
d_stat = show_derivation("eq30.stationary")
c_star, x_star = learning_rule_fixed_point()
print(f"c* = {c_star:.12f}, x* = {x_star:.12f}   (printed: c = 1.191)")


def at(value, grid=SIGMAS):
    """Index of the grid value nearest to ``value`` (a changed grid never breaks a cell)."""
    return int(np.argmin(np.abs(np.asarray(grid) - value)))

# %%
c_line = np.linspace(1.0001, 2.5, 300)
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.plot(c_line, [fixed_points(c)[-1] for c in c_line], label="fixed point $x = \\tanh(cx)$")
ax.plot(c_line, 1 / np.sqrt(2 * c_line), label="rule stops: $1 = 2cx^2$")
ax.plot(c_star, x_star, "ko", mfc="none")
ax.annotate(f"c = {c_star:.4f}", (c_star, x_star), (1.5, 0.35),
            arrowprops={"arrowstyle": "->"})
ax.set(xlabel="c", ylabel="x", title="stationary point of rule (30)")
ax.legend()
plt.tight_layout()

# %% [markdown]
# **Including the dependence of the fixed point on $c$** (the paper's remark at the end of
# A.4): the total derivative $dL/dc$ is negative for every $c > 1$, so the **total
# derivative of closed form (26)** (meaning (b) above, not the true-MI gradient) drives
# $c$ to the bifurcation point $c = 1$ from both sides, not to 1.191
# [report `A.4.total_derivative`: verified].

# %%
d_total = show_derivation("A.4.total_derivative")

# %% [markdown]
# ## The rule online: $c(t)$ traces
#
# `learn_map` runs rule (30) on the noisy map $x_{t+1} = \tanh(c_t x_t) + \sigma\xi$, many
# chains at once.  Without noise every start converges to $c^* = 1.191$; with the paper's
# noise ($\sigma = 0.06$) $c$ fluctuates around a slightly larger value.  (A start below
# the BP overshoots: while $x_t \approx 0$ the rule only adds $\varepsilon$ per step, and
# $x_t$ needs time to grow once $c > 1$.)

# %%
det = learn_map(C_STARTS, 0.0, N_LEARN, eps=EPS, decimate=10, rng=SEED)
noisy = learn_map(C_STARTS, 0.06, N_LEARN, eps=EPS, decimate=10, rng=SEED)
fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
for ax_, res, title in ((ax, det, "$\\sigma$ = 0"), (ax2, noisy, "$\\sigma$ = 0.06")):
    ax_.semilogx(np.maximum(res.t, 1), res.c_trace, lw=0.8)
    ax_.axhline(c_star, color="k", ls=":", label=f"c* = {c_star:.3f}")
    ax_.set(xlabel="step t", title=f"rule (30), $\\varepsilon$ = {EPS}, {title}")
    ax_.legend()
ax.set_ylabel("c(t)")
plt.tight_layout()

# %% [markdown]
# ## Where the rule ends up vs the exact MI maximum
#
# For each noise level: the time average of $c$ over the second half of a run of rule (30)
# (chains started below and above), the maximiser of the exact MI (`mi_maximum`), and
# the end point of gradient ascent on the exact MI (`exact_gradient_ascent`, eq. 29 with
# the true $I$: the true-MI gradient).  The rule's end point is also predicted without
# simulation: the zero of
# its mean drift $\langle 1 - 2c\,x\tanh(cx)\rangle$ under the exact stationary density
# (the rule is slow, so $x$ sees a nearly constant $c$).

# %%
runs = learn_map(np.repeat([0.8, 1.6], len(SIGMAS)), np.tile(SIGMAS, 2), N_LEARN,
                 eps=EPS, rng=SEED + 1)
c_rule = runs.c_mean.reshape(2, -1).mean(axis=0)  # average of the two starts per sigma
peaks = [mi_maximum(s) for s in SIGMAS]
ascents = [exact_gradient_ascent(1.3, s) for s in SIGMAS]
c_peak = np.array([p.c for p in peaks])

# the rule's eps -> 0 end point: where its mean drift (per unit eps) vanishes
c_zero = np.array([rule_adiabatic_point(s) for s in SIGMAS])

fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.2))
ax.plot(SIGMAS, c_rule, "o-", label="rule (30), time average")
ax.plot(SIGMAS, c_zero, "x", ms=9, label="zero of the mean drift")
ax.plot(SIGMAS, c_peak, "s-", label="exact MI maximum")
ax.plot(SIGMAS, [a.c_final for a in ascents], "k+", ms=12, label="exact gradient ascent")
ax.axhline(c_star, color="k", ls=":", lw=0.8, label="c* = 1.191")
ax.axhline(1.0, color="0.6", lw=0.8)
ax.set(xlabel="$\\sigma$", ylabel="c", title="end points")
ax.legend(fontsize=8)

c_mi = np.linspace(0.8, 1.6, 161)
for s, cr, p in zip(SIGMAS, c_rule, peaks, strict=True):
    line, = ax2.plot(c_mi, [exact_mutual_information(c, s) for c in c_mi], lw=1,
                     label=f"$\\sigma$ = {s}")
    ax2.plot(cr, exact_mutual_information(cr, s), "o", color=line.get_color())
    ax2.plot(p.c, p.mi, "s", color=line.get_color(), mfc="none")
ax2.set(xlabel="c", ylabel="exact MI [bit]",
        title="exact MI; o: where the rule ends, square: maximum")
ax2.legend(fontsize=8)
plt.tight_layout()

print(" sigma   rule    drift0  max     I(rule)  I(max)")
for k, s in enumerate(SIGMAS):
    print(f"{s:5.2f}  {c_rule[k]:.4f}  {c_zero[k]:.4f}  {c_peak[k]:.4f}  "
          f"{exact_mutual_information(c_rule[k], s):.3f}    {peaks[k].mi:.3f}")

# %% [markdown]
# The rule lands near $c^* = 1.191$ whatever the noise, while the MI maximum moves from
# just above $c = 1$ (small noise) to larger $c$ (large noise).  So the rule is close to
# the MI maximum only for fairly strong noise ($\sigma \gtrsim 0.16$), as the paper's
# caveat says ("appropriate for some moderate noise but not correct if the noise is
# small", Sec. 5: [report `sec5.vicinity.moderate`: reproduced],
# [report `sec5.small_noise`: reproduced]).
#
# **But at its own noise the paper claims the opposite of what we find.**  For
# $\sigma = 0.06$, the noise of its experiments, the paper argues that 1.191 "is in the
# region of the effective bifurcation point found in the experiments" and that the rule
# "drives c into the vicinity of the maximum mutual information".  It does not: the rule
# ends at $c \approx 1.197$, the MI maximum is at 1.058, and the rule's end point has
# lost about 0.7 bit, a third of the maximal MI [report `sec5.vicinity`: not-reproduced];
# the robot's MI maximum is at $1.057 \pm 0.006$, 0.13 from 1.191
# [report `sec5.bifurcation`: not-reproduced].  The miss at $\sigma = 0.06$ is a finding,
# not something the paper anticipated.  Gradient ascent on the exact MI (the true-MI
# gradient) finds the maximum at every noise level.
#
# ## The rule in the arena
#
# `learn_arena` runs the same rule in the robot (both wheels share one gain, the rule
# averaged over the wheels).  The gain settles near $c^*$ within a few thousand steps:
# on the robot too learning stops near 1.191 [report `sec5.arena.stationary`: reproduced].

# %%
robot = learn_arena(0.8, 0.06, N_ARENA, eps=0.002, rng=SEED, entropy_steps=0)
fig, ax = plt.subplots(figsize=(6, 3.5))
ax.plot(robot.t, robot.c_trace[:, 0])
ax.axhline(c_star, color="k", ls=":", label="c* = 1.191")
ax.set(xlabel="step", ylabel="c(t)", title="rule (30) in the arena robot")
ax.legend()
plt.tight_layout()
print(f"robot: c over the second half = {robot.c_mean[0]:.4f} +- {robot.c_std[0]:.4f}")

# %% [markdown]
# **The embodied lesson.**  Where does the learned gain put the robot?  The paper's
# claim is that the rule drives the robot into the working regime of the experiments,
# where it explores best.  It does not [report `sec5.arena`: not-reproduced]: the quick
# report's sweep (3 robots per gain, 12 000 steps, random starts) finds the spatial-entropy
# maximum at $c = 1.074$, while at the learned $c \approx 1.20$ the spatial entropy is 7 %
# of that maximum and **the robot is deadlocked 95 % of the time** (pushing against a wall
# or an obstacle with its wheels turning; 45 % at $c = 1.15$).  At the paper's size (5
# robots, 600 000 steps) the maximum is at $c = 1.072$ and the learned gain keeps 23 % of
# it, deadlocked 23 % of the time (41 % at 1.15): the deadlock fraction depends strongly on
# the run length, the verdict does not.  The rule maximises the MI of a *model* that has no
# walls; the body in its arena turns the same gain into a stuck robot.  Below: three
# robots at the learned gain and at the MI maximum, run with fixed gains for as many steps
# (a short run deadlocks less than the quick report's sweep: the robot first has to drive
# into a wall; the spatial entropy already tells the story).

# %%
c_learned = float(robot.c_mean[0])
c_i = mi_maximum(0.06).c
fixed = arena.run(np.array([c_learned, c_i]), 0.06, N_ARENA, n_chains=3, rng=SEED,
                  record_poses=False, progress=False)
dead_fixed = fixed.deadlock_fraction().mean(axis=1)
space_fixed = fixed.spatial_entropy(cells=10).mean(axis=1)
for k, (name, c) in enumerate((("learned", c_learned), ("MI maximum", c_i))):
    print(f"{name:10s} c = {c:.3f}: deadlocked {100 * dead_fixed[k]:.0f} % of the time, "
          f"spatial entropy {space_fixed[k]:.2f} bit, contact "
          f"{fixed.contact_fraction()[k].mean():.2f}  (3 robots, {N_ARENA} steps)")

# %% [markdown]
# ## Checks against analytic truth
#
# - Every step of A.4 and rules (29), (30), (34), (35) agree with their derivations; the
#   stationary point is $c^* = 1.19104893894542$ (printed 1.191), and $(c^*, x^*)$ satisfy
#   both equations to $10^{-15}$.
# - Noiseless rule: every start converges to $c^*$ to $10^{-6}$ (the relaxation time is
#   of order $1/\varepsilon = 200$ steps, and the run is $N\varepsilon = 500$ times longer).
# - Noisy rule: the time average of $c$ agrees with the zero of the mean drift to 0.01
#   (fluctuations of $c$ have standard deviation $\le 0.05$ and correlation time
#   $\sim 1/\varepsilon = 200$ steps, so over $5\times10^4$ steps the standard error is
#   $\lesssim 0.004$; the adiabatic approximation adds $O(\varepsilon)$), and tends to
#   $c^*$ for $\sigma \to 0$ (within 0.002 at $\sigma = 0.01$).
# - Exact gradient ascent converges to the maximiser of `mi_maximum` to $10^{-5}$, the
#   maximiser tends to the bifurcation point ($< 1.02$ at $\sigma = 0.01$) and grows with
#   $\sigma$.
# - The rule overshoots the maximum for $\sigma \le 0.1$; at $\sigma = 0.06$ the exact MI
#   where it lands is below 75 % of the maximum.
# - In the arena the learned gain ends within 0.05 of $c^*$; run with fixed gains, the
#   robots at the learned gain are deadlocked more and explore less than at the MI
#   maximum.

# %%
for d in (*d_parts.values(), *d_rules.values(), d_stat, d_total):
    assert d.agrees, d.id
assert round(c_star, 3) == 1.191 and abs(c_star - 1.19104893894542) < 1e-12
assert abs(2 * c_star * x_star**2 - 1) < 1e-15 and abs(np.tanh(c_star * x_star) - x_star) < 1e-15

assert np.all(np.abs(det.c_final - c_star) < 1e-6), det.c_final
assert np.all(np.abs(c_rule - c_zero) < 0.01), c_rule - c_zero
assert abs(c_rule[0] - c_star) < 0.002

for a, p in zip(ascents, peaks, strict=True):
    assert a.converged and abs(a.c_final - p.c) < 1e-5, (a.c_final, p.c)
assert c_peak[0] < 1.02 and np.all(np.diff(c_peak) > 0)

over = SIGMAS <= 0.1
assert np.all(c_rule[over] > c_peak[over])
k06 = at(0.06)
s06 = SIGMAS[k06]
assert exact_mutual_information(c_rule[k06], s06) < 0.75 * peaks[k06].mi

assert abs(robot.c_mean[0] - c_star) < 0.05
assert dead_fixed[0] > dead_fixed[1] and space_fixed[0] < space_fixed[1], (dead_fixed,
                                                                            space_fixed)
print("all checks passed")

# %% [markdown]
# ## Exercises
#
# ### Exercise 1 (the learning rate only sets the speed)
# Run rule (30) at $\sigma = 0.06$ with $\varepsilon = 0.01$ and $\varepsilon = 0.0025$
# from $c_0 = 0.8$ and $1.6$.  Compare the time averages of $c$ and the times to get
# within 0.02 of the end point.  How does the time scale with $\varepsilon$?
# ([report `sec5.eps_speed`: reproduced].)
#
# ### Exercise 2 (predict before you run)
# For $\sigma = 0.15$, first *predict* where the rule ends up with `rule_adiabatic_point`,
# then run it and compare.  At which noise level does the rule's end point meet the MI
# maximum (scan `rule_adiabatic_point(s) - mi_maximum(s).c`)?
#
# ### Exercise 3 (the two exact gradients)
# At $c = 1.03$ and $\sigma = 0.06$ compute (a) the true-MI gradient (finite difference
# of `exact_mutual_information`) and (b) the total derivative of closed form (26),
# $1 - \tfrac12\log_2(1 - L^2)$ with $L = c\,(1 - \tanh^2(c\,x^*(c)))$ and $x^*(c)$ the
# positive fixed point (`fixed_points(c)[-1]`).  Do they agree in sign?  Where does each
# one lead gradient ascent?

# %% [markdown]
# ## Teacher's key
#
# Each answer is computed and checked; the cells run with the notebook.

# %%
# Exercise 1: two learning rates
runs_eps = {e: learn_map(np.array([0.8, 1.6]), 0.06, N_LEARN, eps=e, decimate=10,
                         rng=SEED + 2) for e in (0.01, 0.0025)}
for e, res in runs_eps.items():
    end = res.c_mean.mean()
    near = np.abs(res.c_trace - end) < 0.02
    t_reach = max(res.t[np.argmax(near[:, j])] for j in range(near.shape[1]))
    print(f"eps = {e}: <c> = {end:.4f}, reached within 0.02 after {t_reach} steps "
          f"(eps * t = {e * t_reach:.2f})")
# Answer: the same end point (to the fluctuations); the time to get there scales as
# 1/eps (eps * t roughly constant), as the paper says: eps sets the speed only.
ends = [res.c_mean.mean() for res in runs_eps.values()]
assert abs(ends[0] - ends[1]) < 0.01, ends

# %%
# Exercise 2: predict, then run, at sigma = 0.15
pred = rule_adiabatic_point(0.15)
run15 = learn_map(np.array([0.8, 1.6]), 0.15, N_LEARN, eps=EPS, rng=SEED + 3)
print(f"sigma = 0.15: predicted {pred:.4f}, rule {run15.c_mean.mean():.4f}, MI maximum "
      f"{mi_maximum(0.15).c:.4f}")
gaps = {s: rule_adiabatic_point(s) - mi_maximum(s).c for s in (0.1, 0.15, 0.2)}
print("rule end point - MI maximum:", {s: round(g, 3) for s, g in gaps.items()})
# Answer: the prediction holds to the fluctuations; the gap closes between sigma = 0.15
# and 0.2 (the report interpolates 0.16): only there is the rule "near the maximum".
assert abs(run15.c_mean.mean() - pred) < 0.01
assert gaps[0.1] > 0.05 and abs(gaps[0.2]) < 0.05

# %%
# Exercise 3: the two exact gradients at c = 1.03
def closed_form_26(c):
    u = fixed_points(c)[-1]
    lin = c * (1 - np.tanh(c * u) ** 2)
    return 1 - 0.5 * np.log2(1 - lin**2)


dc = 1e-4
g_true = (exact_mutual_information(1.03 + dc, 0.06)
          - exact_mutual_information(1.03 - dc, 0.06)) / (2 * dc)
g_26 = (closed_form_26(1.03 + dc) - closed_form_26(1.03 - dc)) / (2 * dc)
print(f"c = 1.03: true-MI gradient {g_true:+.3f} bit, total derivative of (26) "
      f"{g_26:+.3f} bit per unit c")
# Answer: opposite signs.  The true-MI gradient points up towards the MI maximum
# (1.058); the total derivative of (26) points down to the bifurcation point c = 1,
# where (26) diverges only in the noiseless limit the closed form assumes.
assert g_true > 0 > g_26

