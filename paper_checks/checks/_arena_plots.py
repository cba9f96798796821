"""The figure of the embodied experiment's gain sweep (Fig. 3), drawn for ``fig3.experiment``.

Only plotting: the numbers are the sweep's (:mod:`paper_checks.checks._arena_sweep`), the
rows judging them are in :mod:`paper_checks.checks.arena_figures`.  May import: numpy,
:mod:`paper_checks.plotting`, :mod:`paper_checks.checks._arena_sweep` and
:mod:`predinfo_theory.paper`.
"""

from __future__ import annotations

from paper_checks.checks import _arena_sweep as S
from paper_checks.plotting import pyplot, savefig
from predinfo_theory import paper

__all__ = ["plot_fig3"]

N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2


def plot_fig3(path, d, exact, size_text):
    """Fig. 3 of the sweep ``d``: MI of both wheels against the map simulation and the exact
    model (``exact``: :func:`._arena_sweep.exact_curves`), the entropies, the spatial entropy
    and the deadlock fraction, written to ``path``."""
    plt = pyplot()
    gains = d["gains"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 10), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 2]})
    ax = axes[0]
    for ch, (lab, col) in enumerate((("left wheel", "C0"), ("right wheel", "C1"))):
        m = d["mi"][..., ch]
        ax.errorbar(gains + (ch - 0.5) * 0.004, m.mean(1), yerr=m.std(1), fmt="o-", ms=3,
                    color=col, capsize=2, lw=1, label=f"MI - experiment, {lab}")
    ax.plot(gains, d["model_mi"].mean(1), "s--", ms=3, color="C2", lw=1,
            label="MI - theory (map simulation, same run length)")
    ax.plot(exact["c"], exact["mi_bin"], "k--", lw=1, label=f"exact model, {N_BINS}-bin limit")
    ax.plot(exact["c"], exact["mi"], "k:", lw=1, label="exact model, differential MI")
    ax.axvline(S.C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("I(X_{t+1}; X_t) [bit]")
    ax.legend(fontsize=7)
    ax.set_title(f"Fig. 3, arena experiment: sigma = {S.SIGMA}, {size_text.split(' (')[0]}",
                 fontsize=9)
    ax = axes[1]
    for key, lab, col in (("h", "H(X)", "C3"), ("hc", "H(X_{t+1}|X_t)", "C4")):
        m = d[key].mean(-1)
        ax.errorbar(gains, m.mean(1), yerr=m.std(1), fmt="o-", ms=3, color=col, lw=1,
                    capsize=2, label=f"{lab} - experiment")
        ax.plot(gains, d[f"model_{key}"].mean(1), "s--", ms=3, color=col, lw=0.8,
                label=f"{lab} - map simulation")
    ax.set_ylabel("binned entropy [bit]")
    ax.legend(fontsize=7)
    ax = axes[2]
    s = d["spatial"]
    ax.errorbar(gains, s.mean(1), yerr=s.std(1), fmt="o-", ms=3, color="C5", lw=1,
                capsize=2, label="spatial entropy (10 x 10 cells)")
    ax.axvline(S.C_PAPER, color="r", lw=0.8, ls=":")
    ax.set_ylabel("spatial entropy [bit]")
    ax.set_xlabel("c")
    ax.legend(fontsize=7, loc="upper left")
    ax2 = ax.twinx()
    ax2.plot(gains, d["deadlock"].mean(1), "x:", color="0.4", lw=1)
    ax2.set_ylim(0, 1)
    ax2.set_ylabel("fraction of time deadlocked (x)", color="0.4")
    savefig(fig, path)
