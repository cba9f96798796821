"""The mean field of eqs. (27)-(28) against the exact MI of the noisy tanh map (split from
:mod:`paper_checks.checks.numerics_exact` along the seam between the printed closed forms
(25), (26), (33) and the self-consistent mean field with its stated range).

The exact MI comes from :mod:`predinfo_theory.transfer` (through
:mod:`paper_checks.checks.numerics_exact`), the mean field from
:mod:`predinfo_theory.meanfield`; the library's c_eff is checked against an independent
Gauss-Hermite quadrature of the self-consistency (:mod:`paper_checks.checks._routes`).
May import: numpy, :mod:`predinfo_theory`, :mod:`paper_checks`.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.checks._common import largest_below
from paper_checks.checks._routes import c_eff_quadrature as _c_eff_quadrature
from paper_checks.checks.numerics_exact import _eq25, _eq26, _exact
from paper_checks.plotting import pyplot, savefig
from paper_checks.records import Record, measured
from predinfo_theory import paper

SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3
N_BINS = paper.value("n_bins")  # the MI's bins, Sec. 4.2


def _figure(ctx, curves):
    plt = pyplot()
    path, rel = ctx.figure_path("numerics_exact_mi.png")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, (s, cur) in zip(axes, curves.items(), strict=True):
        c = cur["c"]
        ax.plot(c, cur["exact"], "k-", lw=2, label="exact (transfer operator)")
        below, above = c < 1, c > 1
        ax.plot(c[below], _eq25(c[below]), "b--", label="eq. 25")
        ax.plot(c[above], _eq26(c[above]), "r--", label="eq. 26")
        ax.plot(c, cur["meanfield"], "g:", lw=2, label="eq. 28 (mean field)")
        if "binned" in cur:
            ax.plot(c, cur["binned"], "m-.", label=f"{N_BINS} bins, infinite run")
        ax.set_title(f"sigma = {s}")
        ax.set_xlabel("c")
        ax.set_ylim(0, 5)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("I(X_{t+1}; X_t) [bit]")
    savefig(fig, path)
    return rel


MF_SIGMAS = (0.02, SIGMA, 0.1, 0.2)


def _round(x, digits=4):
    return None if x is None else round(x, digits)

MF_TOL = 0.1  # bit: the tolerance of "approximately"


def _meanfield(ctx):
    from predinfo_theory import effective_gain, mi_meanfield

    key = (ctx.seed, ctx.full, str(ctx.out_dir))
    if key in _MF_MEMO:
        return _MF_MEMO[key]
    cs = np.linspace(0.5, 1.5, 101)
    stats, curves = {}, {}
    for s in MF_SIGMAS:
        ex, mf = _exact(cs, s), np.asarray(mi_meanfield(cs, s))
        err = mf - ex
        stats[s] = {"max_err": float(np.max(np.abs(err))),
                    "max_err_c_le_0.9": float(np.max(np.abs(err[cs <= 0.9]))),
                    "err_at_c1": float(err[np.argmin(np.abs(cs - 1.0))]),
                    "err_at_c1.05": float(err[np.argmin(np.abs(cs - 1.05))]),
                    "err_at_c1.1": float(err[np.argmin(np.abs(cs - 1.1))]),
                    "c_within_0.1bit": _round(largest_below(cs, err, MF_TOL))}
        curves[s] = {"c": cs, "exact": ex, "meanfield": mf}
    probe = [(c, s) for s in MF_SIGMAS for c in (0.6, 0.9, 1.0, 1.1, 1.3)]
    route = max(abs(float(effective_gain(c, s)) - _c_eff_quadrature(c, s)) for c, s in probe)
    _MF_MEMO.clear()
    _MF_MEMO[key] = stats, curves, cs, route
    return _MF_MEMO[key]


_MF_MEMO: dict = {}


def _num(x):
    return math.nan if x is None else x


@check("eq28.meanfield_error", paper_ref="Eqs. (27)-(28), Sec. 3.3", kind="equation",
       cost="fast", title="mean-field MI -1/2 log2(1 - c_eff^2) vs the exact MI")
def eq28_meanfield_error(ctx):
    from predinfo_theory.transfer import binned_quantities

    stats, curves, cs, route = _meanfield(ctx)
    curves = {s: dict(curves[s]) for s in (0.02, SIGMA)}
    curves[SIGMA]["binned"] = np.array([binned_quantities(c, SIGMA).mi for c in cs])
    rel = _figure(ctx, curves)
    judged = (0.02, SIGMA, 0.1)  # the approximation is claimed at sigma <= 0.1
    records = []
    for s, v in stats.items():
        R = functools.partial(Record, group=f"sigma={s}", unit=" bit", fmt="+.3f")
        records += [
            R("max |err| for c <= 0.9", v["max_err_c_le_0.9"],
              *(("<", MF_TOL) if s in judged else (None, None)), fmt=".3g",
              key=f"max_err_c_le_0.9_s{s}"),
            R("err(c=1)", v["err_at_c1"], key=f"err_at_c1_s{s}"),
            R("err(c=1.1)", v["err_at_c1.1"], key=f"err_at_c1.1_s{s}"),
            R(f"within {MF_TOL} bit up to c", _num(v["c_within_0.1bit"]), unit="", fmt="g",
              key=f"c_within_0.1bit_s{s}"),
            R("max |err| on [0.5, 1.5]", v["max_err"], fmt=".3g", key=f"max_err_s{s}")]
    routes = [Record("c_eff of meanfield vs Gauss-Hermite quadrature of eqs 27/13, max |dc|",
                     route, "<", 1e-6, fmt=".1e", key="route_max_dc")]
    c_ok = {s: v["c_within_0.1bit"] for s, v in stats.items()}
    return measured(
        records, met=Status.APPROXIMATION, unmet=Status.NOT_REPRODUCED, consistency=routes,
        claim="I ~ -1/2 log2(1 - c_eff^2), c_eff = c <gamma(cx)> made self-consistent with "
              "the density of eq. (13) at c_eff",
        preface="err = mean-field MI - exact MI",
        tolerance=f"approximation: within {MF_TOL} bit for c <= 0.9 at sigma <= 0.1; the "
                  "library's c_eff against an independent quadrature of the self-consistency "
                  "to 1e-6 (else failed)",
        message=(f"Valid to {MF_TOL} bit up to c = "
                 + ", ".join(f"{c_ok[s]} (sigma={s})" for s in MF_SIGMAS)
                 + "; the paper's range 'even for c >~ 1' is judged in eq28.validity."),
        artefacts=(rel,),
        values={"by_sigma": {str(k): v for k, v in stats.items()}},
    )


@check("eq28.validity", paper_ref="Sec. 3.3, after Eq. (28)", kind="claim", cost="fast",
       title="the stated range of the mean field: 'valid approximately even for c >~ 1'")
def eq28_validity(ctx):
    stats, curves, cs, _ = _meanfield(ctx)
    v = stats[SIGMA]
    errs = {1.0: v["err_at_c1"], 1.05: v["err_at_c1.05"]}
    ex, mf = curves[SIGMA]["exact"], curves[SIGMA]["meanfield"]
    at = {c: int(np.argmin(np.abs(cs - c))) for c in (1.0, 1.05, 1.1)}  # relative errors
    rel = {c: float((mf - ex)[k] / ex[k]) for c, k in at.items()}
    mf_monotone = bool(np.all(np.diff(mf) > 0))
    R = functools.partial(Record, group=f"sigma = {SIGMA} (the paper's)")
    records = [R(f"err(c={c:g})", e, "in", (-MF_TOL, MF_TOL), unit=" bit",
                 fmt="+.3f", key=f"err_c{c:g}") for c, e in errs.items()]
    records += [R(f"relative error at c = {c:g}", 100 * r, unit=" %", fmt="+.0f",
                  key=f"rel_err_c{c:g}") for c, r in rel.items()]
    records += [R(f"mean-field MI rising monotonically on [{cs[0]:g}, {cs[-1]:g}] (no "
                  "maximum)", mf_monotone, key="meanfield_monotone"),
                R(f"within {MF_TOL} bit up to c", _num(v["c_within_0.1bit"]), fmt="g",
                  key="c_within_0.1bit_paper_sigma")]
    for s, w in stats.items():
        if s != SIGMA:
            R = functools.partial(Record, group=f"other noise, sigma={s}", unit=" bit",
                                  fmt="+.3f")
            records += [R("err(c=1)", w["err_at_c1"], key=f"err_c1_s{s}"),
                        R("err(c=1.05)", w["err_at_c1.05"], key=f"err_c1.05_s{s}")]
    return measured(
        records, met=Status.REPRODUCED, unmet=Status.NOT_REPRODUCED,
        claim="the mean-field MI (28) is valid approximately even for c >~ 1",
        preface="err = mean-field MI - exact MI",
        tolerance=f"|error| <= {MF_TOL} bit (the approximation row's tolerance) at c = 1 and "
                  f"1.05 for sigma = {SIGMA}",
        message="0.1 bit absolute is stricter than the paper's 'crude approximation' (Sec. "
                "3.3); under any reading the mean-field curve has no maximum where the exact "
                "MI has one.",
        values={"err_sigma0.06": {str(k): e for k, e in errs.items()},
                "rel_err_sigma0.06": {str(k): e for k, e in rel.items()},
                "c_within_0.1bit": {str(s): w["c_within_0.1bit"] for s, w in stats.items()}})
