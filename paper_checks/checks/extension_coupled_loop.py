"""Beyond the paper: exact numerics of the two-wheel loop with a coupled 2x2 controller.

The paper's controller (eqs. 2, 7, 8) is a general 2x2 C, but its results are for
``C = diag(c, c)``.  These rows (kind ``extension``, filed under eq. 8, the loop
``x' = G(C x) + xi``) check the 2-D transfer-operator numerics of
:mod:`predinfo_theory.coupled_loop` against the one-channel code and the linear-Gaussian
closed forms, locate the MI maximum over the symmetric and antisymmetric families of C,
judge where the online multichannel rules of ``learn_loop`` end relative to it, and give
an estimator ground truth (KSG transfer entropy on a simulated coupled loop).

``--quick`` uses sigma = 0.25 and small scans; the paper-size run sigma = 0.06, 0.1, 0.2
(cached).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from paper_checks import Status, check
from paper_checks.records import Record, failing, measured, tolerance_text
from predinfo_theory import paper
from predinfo_theory.coupled_loop import (
    loop_controller,
    loop_gaussian_information,
    loop_gradient_ascent,
    loop_ground_truth,
    loop_mi_family,
    loop_mi_maximum,
    loop_mixing_time,
    loop_mutual_information,
    loop_rule_endpoints,
    loop_transfer_entropy,
    loop_wheel_mutual_information,
)

# the paper's printed numbers, from its table (predinfo_theory.paper: value, line, quote)
SIGMA = paper.value("sigma")  # sensor noise sigma = 0.06, Sec. 4.3

_REF = "Eqs. (2), (7)-(8) with a general C; Sec. 5, App. A.4 (beyond the paper)"
_FAMILIES = ("symmetric", "antisymmetric")
_STARTS = np.array([[[0.8, 0.0], [0.0, 0.8]], [[1.0, 0.3], [0.3, 1.0]],
                    [[1.0, 0.3], [-0.3, 1.0]], [[1.3, 0.2], [0.0, 0.9]]])


def _sigmas(ctx):
    return (SIGMA, 0.1, 0.2) if ctx.full else (0.25,)


@check("eq8.coupled.diagonal_identity", paper_ref=_REF, kind="extension",
       title="2-D loop at diagonal C = two one-channel maps (MI, per-wheel MI, TE, mixing)")
def diagonal_identity(ctx):
    from predinfo_theory import exact_mutual_information, mixing_time

    sigma = 0.1 if ctx.full else 0.2
    cases = [(0.6, 0.9), (0.8, 1.3), (1.2, 1.2)]
    err = {"mi": 0.0, "wheel": 0.0, "te": 0.0, "mixing_rel": 0.0, "grid": 0.0}
    for c1, c2 in cases:
        C = np.diag([c1, c2])
        i1, i2 = exact_mutual_information(c1, sigma), exact_mutual_information(c2, sigma)
        mi = loop_mutual_information(C, sigma)
        err["mi"] = max(err["mi"], abs(mi.value - i1 - i2))
        err["grid"] = max(err["grid"], mi.error)
        for w, ref in ((1, i1), (2, i2)):
            err["wheel"] = max(err["wheel"],
                               abs(loop_wheel_mutual_information(C, sigma, w).value - ref))
        for s, t in ((1, 2), (2, 1)):
            err["te"] = max(err["te"], abs(loop_transfer_entropy(C, sigma, s, t).value))
        if c2 < 1.2:
            ref = max(mixing_time(c1, sigma), mixing_time(c2, sigma))
            err["mixing_rel"] = max(err["mixing_rel"],
                                    abs(loop_mixing_time(C, sigma).value / ref - 1))
    R = functools.partial(Record, fmt=".1e")
    values_basis = "identity to round-off (values)"
    records = [
        R("max |2-D MI - sum|", err["mi"], "<", 1e-8, unit=" bit", basis=values_basis,
          key="mi"),
        R("max |wheel - 1-D|", err["wheel"], "<", 1e-8, unit=" bit", basis=values_basis,
          key="wheel"),
        R("max |TE|", err["te"], "<", 1e-8, unit=" bit", basis=values_basis, key="te"),
        R("max relative mixing-time error", err["mixing_rel"], "<", 1e-6,
          basis="identity to the eigensolver's accuracy (mixing time, relative)",
          key="mixing_rel"),
        R("largest 2-D refinement error", err["grid"], unit=" bit", key="grid"),
    ]
    return measured(
        records, met=Status.VERIFIED,
        claim="for C = diag(c1, c2) the loop is two independent one-channel maps: 2-D MI = "
              "I(c1) + I(c2), per-wheel MI = I(c_i), transfer entropy 0, mixing time = the "
              "slower channel's (library identity)",
        preface=f"sigma = {sigma}, (c1, c2) in {cases}",
        message="Product structure: the 2-D grid, operator and Krylov solver reproduce the "
                "1-D Nystrom numerics, including the bimodal (1.3) and four-modal (1.2, 1.2) "
                "regimes through the symmetry projection.")


@check("eq8.coupled.linear_limit", paper_ref=_REF, kind="extension",
       title="small-gain coupled loop vs the linear-Gaussian log-determinants")
def linear_limit(ctx):
    C = np.array([[0.3, 0.2], [-0.1, 0.25]])
    g = loop_gaussian_information(C)
    exact_g = np.array([g["mi"], g["wheel_mi"][0], g["te"]["2->1"], g["te"]["1->2"]])

    def errs(s):
        return np.array([loop_mutual_information(C, s).value,
                         loop_wheel_mutual_information(C, s, 1).value,
                         loop_transfer_entropy(C, s, 2, 1).value,
                         loop_transfer_entropy(C, s, 1, 2).value]) - exact_g

    e1, e2 = errs(0.1), errs(0.05)
    ratio = e1 / e2
    records = []
    for q, key, e, r in zip(("MI", "wheel-1 MI", "T_2->1", "T_1->2"),
                            ("mi", "wheel_mi_1", "te_2->1", "te_1->2"), e1, ratio, strict=True):
        R = functools.partial(Record, group=q)
        # |ratio - 4| < 0.5 is 3.5 < ratio < 4.5 (ratio - 4 is exact near 4)
        records += [R("exact - Gaussian at sigma = 0.1", float(e), "abs<", 1e-3, unit=" bit",
                      basis="small-gain error at sigma = 0.1", key=f"error_{key}",
                      fmt="+.2e"),
                    R("error ratio sigma 0.1 / 0.05 - 4", float(r - 4), "abs<", 0.5,
                      basis="O(sigma^2): the error ratio sigma = 0.1 / 0.05 is 4, "
                            "open interval (3.5, 4.5)",
                      key=f"ratio_minus_4_{key}", fmt="+.3f")]
    return measured(
        records, met=Status.VERIFIED,
        claim="for small gains tanh(Cx) ~ Cx: MI = 1/2 log2 det(S), S = C S C^T + 1; per-wheel "
              "MI and transfer entropies from S (log-determinants)",
        preface=f"C = {C.tolist()}, exact 2-D numerics - linear-Gaussian closed form",
        message="The nonlinearity -(Cx)^3/3 perturbs the drift by a relative O(sigma^2); the "
                "exact values approach the closed forms at that rate.",
        values={"errors_sigma_0.1": e1, "ratio": ratio, "gaussian": exact_g})


def _maximum_data(ctx, sigma):
    n_scan = (7, 7) if ctx.full and sigma > SIGMA else (5, 5)

    def compute():
        out = {}
        for fam in _FAMILIES:
            cr, dr = _ranges(ctx, fam)
            scan = loop_mi_family(fam, np.linspace(*cr, n_scan[0]),
                                  np.linspace(*dr, n_scan[1]), sigma)
            out[f"{fam}_c"], out[f"{fam}_d"] = scan["c"], scan["d"]
            out[f"{fam}_mi"], out[f"{fam}_wheel"] = scan["mi"], scan["wheel_mi"]
            for q in ("mi", "wheel"):
                m = loop_mi_maximum(sigma, family=fam, quantity=q, c_range=cr, d_range=dr,
                                    n_scan=n_scan, xatol=1e-3)
                out[f"{fam}_{q}_max"] = np.array([m.c, m.d, m.mi, m.mi_total, m.wheel_mi,
                                                  m.error])
        return out

    return ctx.cached("eq8.coupled.maximum", compute, sigma=sigma, n_scan=n_scan,
                      ranges=[_ranges(ctx, f) for f in _FAMILIES])


def _ranges(ctx, family):
    """Scan ranges of (c, d): the rotations' MI keeps rising to d ~ 1.5 (measured at sigma =
    0.2), so the paper-size run scans them further."""
    if family == "antisymmetric" and ctx.full:
        return (0.6, 2.2), (0.0, 2.0)
    return (0.6, 1.8), (0.0, 1.2)


def _figure(ctx, data):
    from paper_checks.plotting import pyplot, savefig

    plt = pyplot()
    path, rel = ctx.figure_path("extension_coupled_loop_mi.png")
    sigmas = sorted(data)
    fig, axes = plt.subplots(len(sigmas), 4, figsize=(15, 3.4 * len(sigmas)), squeeze=False)
    for row, s in zip(axes, sigmas, strict=True):
        d = data[s]
        for k, (fam, q) in enumerate([(f, q) for f in _FAMILIES for q in ("mi", "wheel")]):
            ax = row[k]
            z = d[f"{fam}_{'mi' if q == 'mi' else 'wheel'}"]
            im = ax.pcolormesh(d[f"{fam}_d"], d[f"{fam}_c"], z, shading="nearest")
            fig.colorbar(im, ax=ax, label="bit")
            c, dd = d[f"{fam}_{q}_max"][:2]
            ax.plot([dd], [c], "r*", ms=12)
            what = "I(X';X)" if q == "mi" else "wheel I"
            ax.set_title(f"sigma={s}: {fam}, {what}", fontsize=9)
            ax.set_xlabel("d (coupling)")
            ax.set_ylabel("c")
    savefig(fig, path, dpi=100)
    return rel


@check("eq8.coupled.mi_maximum", paper_ref=_REF, kind="extension",
       title="maximum of the exact MI over [[c, d], [d, c]] and [[c, d], [-d, c]]")
def mi_maximum_families(ctx):
    from predinfo_theory import mi_maximum

    data = {s: _maximum_data(ctx, s) for s in _sigmas(ctx)}
    records, vals = [], {}
    for s, d in data.items():
        diag = mi_maximum(s, c_range=(0.5, 2.5))
        vals[str(s)] = {"diagonal_c": diag.c, "diagonal_total": 2 * diag.mi,
                        "diagonal_wheel": diag.mi}
        R = functools.partial(Record, group=f"sigma={s}, diagonal optimum", fmt=".4f")
        records += [R("c*", diag.c, key=f"{s}.diagonal_c"),
                    R("total", 2 * diag.mi, unit=" bit", key=f"{s}.diagonal_total"),
                    R("wheel", diag.mi, unit=" bit", key=f"{s}.diagonal_wheel")]
        for fam in _FAMILIES:
            c, dd, _, tot, _, err = d[f"{fam}_mi_max"]
            wc, wd, wv, _, _, _ = d[f"{fam}_wheel_max"]
            (_, c_hi), (_, d_hi) = _ranges(ctx, fam)
            at_edge = c >= c_hi - 1e-3 or dd >= d_hi - 1e-3
            edge = " (on the search box's edge: a LOWER BOUND of the family's maximum)" \
                if at_edge else ""
            R = functools.partial(Record, group=f"sigma={s}, {fam}", fmt=".3f")
            k = f"{s}.{fam}"
            records += [
                R(f"total max{edge}", tot, unit=" bit", fmt=".4f", key=f"{k}.total_max"),
                R("at c", c, key=f"{k}.c"), R("d", dd, key=f"{k}.d"),
                R("total max - diagonal", tot - 2 * diag.mi, unit=" bit", fmt="+.4f",
                  key=f"{k}.total_vs_diagonal"),
                R("wheel max", wv, unit=" bit", fmt=".4f", key=f"{k}.wheel_max"),
                R("at c", wc, key=f"{k}.wheel_c"), R("d", wd, key=f"{k}.wheel_d"),
                R("wheel max - diagonal", wv - diag.mi, unit=" bit", fmt="+.4f",
                  key=f"{k}.wheel_vs_diagonal"),
                R("refinement error of the total MI at the maximiser", err, "<", 1e-6,
                  unit=" bit", fmt=".1e", basis="refinement error of the total MI at each "
                                                "maximiser", key=f"{k}.grid_error")]
            vals[str(s)][fam] = {"total_max": tot, "c": c, "d": dd, "grid_error": err,
                                 "lower_bound": bool(at_edge),
                                 "wheel_max": wv, "wheel_c": wc, "wheel_d": wd}
    rel = _figure(ctx, data)
    return measured(
        records, met=Status.VERIFIED,
        claim="(beyond the paper) does coupling the wheels raise the exact MI above the "
              "diagonal optimum C = c* 1?",
        tolerance=f"maximum located by a 7x7 (5x5 for sigma = {SIGMA} and in fast mode) scan of "
                  "c in [0.6, 1.8], d in [0, 1.2] (antisymmetric at paper size: c in [0.6, 2.2],"
                  " d in [0, 2]) and Nelder-Mead (xatol 1e-3, on the scan "
                  "grids, errors <= 2e-5 bit); " + tolerance_text(records),
        message="A maximum on the search box's edge is reported as a lower bound, not as the "
                "family's maximum. Total = I(X_{t+1}; X_t) of the 2-D process, wheel = "
                "I(X_{1,t+1}; X_{1,t}) (both wheels alike in these families). Values at the "
                "maximisers come from the default grids with refinement.",
        artefacts=(rel,), values=vals)


def _rules_data(ctx, sigma, C_star, mi_star):
    n_steps = 40000 if ctx.full else 10000
    starts = _STARTS if ctx.full else _STARTS[:3]

    def compute():
        out = {}
        for rule in ("local", "diagonal", "lyapunov"):
            st = starts if (ctx.full or rule != "lyapunov") else starts[:1]
            ns = n_steps if rule != "lyapunov" else n_steps // 2
            rows = loop_rule_endpoints(sigma, st, C_star=C_star, mi_star=mi_star,
                                       rules=(rule,), n_steps=ns, eps=2e-3,
                                       rng=ctx.rng(f"eq8.coupled.rules.{rule}.{sigma}"))
            out[f"{rule}_C_end"] = np.array([r["C_end"] for r in rows])
            out[f"{rule}_mi_end"] = np.array([r["mi_end"] for r in rows])
            out[f"{rule}_gap"] = np.array([r["gap_C"] for r in rows])
            out[f"{rule}_lost"] = np.array([r["mi_lost"] for r in rows])
            out[f"{rule}_failed"] = np.array([bool(r["failure"]) for r in rows])
        return out

    return ctx.cached("eq8.coupled.rules", compute, sigma=sigma, n_steps=n_steps,
                      C_star=np.asarray(C_star).tolist(), n_starts=len(starts))


def _ascent(ctx, sigma):
    starts = _STARTS[1:3] if ctx.full else _STARTS[2:3]

    def compute():
        res = [loop_gradient_ascent(C0, sigma, max_iter=30 if ctx.full else 8)
               for C0 in starts]
        return {"C": np.array([r.C_final for r in res]),
                "mi": np.array([r.mi_final for r in res]),
                "at_bound": np.array([r.settings["at_bound"] for r in res])}

    return ctx.cached("eq8.coupled.ascent", compute, sigma=sigma, n=len(starts))


@check("eq8.coupled.rules", paper_ref=_REF, kind="extension",
       title="where the multichannel rules end relative to the exact 2-D MI maximum")
def rules_vs_maximum(ctx):
    sigma = 0.1 if ctx.full else 0.25
    asc = _ascent(ctx, sigma)
    fam = _maximum_data(ctx, sigma)
    cands = [(float(m), C) for m, C in zip(asc["mi"], asc["C"], strict=True)]
    for f in _FAMILIES:
        c, d, _, tot, _, _ = fam[f"{f}_mi_max"]
        cands.append((float(tot), loop_controller(f, c, d)))
    mi_star, C_star = max(cands, key=lambda t: t[0])
    box = (np.abs(np.asarray(C_star)) >= 1.5 - 1e-3).any() or any(
        (fam[f"{f}_mi_max"][0] >= _ranges(ctx, f)[0][1] - 1e-3
         or fam[f"{f}_mi_max"][1] >= _ranges(ctx, f)[1][1] - 1e-3) for f in _FAMILIES)
    from predinfo_theory import mi_maximum

    diag = mi_maximum(sigma, c_range=(0.5, 2.5))
    data = _rules_data(ctx, sigma, C_star, mi_star)
    records, vals = [], {}
    for rule in ("local", "diagonal", "lyapunov"):
        failed = data[f"{rule}_failed"]
        lost, gap = data[f"{rule}_lost"], data[f"{rule}_gap"]
        good = ~failed
        med_lost = float(np.median(lost[good])) if good.any() else math.nan
        med_gap = float(np.median(gap[good])) if good.any() else math.nan
        c_med = (np.round(np.median(data[f"{rule}_C_end"][good], axis=0), 3).tolist()
                 if good.any() else None)
        R = functools.partial(Record, group=f"{rule} (median end C {c_med})", fmt=".3f")
        rec = [R(f"runs failed of {failed.size}", int(failed.sum()), "<=", 0, fmt="d",
                 basis="no run fails (C diverged or NaN, or beyond what the grid resolves)",
                 key=f"{rule}.n_failed"),
               R("median end MI - diagonal optimum",
                 (mi_star - med_lost) - 2 * diag.mi, unit=" bit", fmt="+.3f",
                 key=f"{rule}.vs_diagonal"),
               R("MI lost median", med_lost, unit=" bit", key=f"{rule}.median_mi_lost"),
               R("MI lost max", float(np.max(lost[good])) if good.any() else math.nan, "<=",
                 0.05, unit=" bit", key=f"{rule}.max_mi_lost",
                 basis="a rule climbs if every run from the starts ends (mean C over the "
                       "last half) with MI lost"),
               R("gap in C median", med_gap, key=f"{rule}.median_gap_C")]
        records += rec
        vals[rule] = {"mi_lost": lost, "gap_C": gap, "failed": failed,
                      "climbs": not failing(rec), "C_end": data[f"{rule}_C_end"]}
    return measured(
        records, met=Status.VERIFIED, unmet=Status.NOT_REPRODUCED,
        claim="(Sec. 5 carried to two channels) the online rules climb the exact MI of the "
              "loop: learn_loop with 'local', 'diagonal', 'lyapunov' ends near its maximum",
        preface=f"sigma = {sigma}; exact maximum {mi_star:.4f} bit at C* = "
                f"{np.round(C_star, 3).tolist()} (best of exact gradient ascents "
                f"{np.round(asc['mi'], 4).tolist()} (at the |C_ij| <= 1.5 box: "
                f"{asc['at_bound'].tolist()}) and the family maxima); diagonal optimum "
                f"c* = {diag.c:.4f}, {2 * diag.mi:.4f} bit",
        tolerance=tolerance_text(records) + "; gap in C is the Frobenius distance modulo "
                                            "the symmetries of the MI",
        message=("The reference maximum touches a search box's edge, so it is a LOWER BOUND of "
                 "the maximum and 'MI lost' a lower bound of the loss. " if box else
                 "The reference maximum is interior to every search box. ")
        + "not-reproduced here is a finding about the rules (their fixed points are not the "
          "exact maximiser of the nonlinear loop), not a library failure.",
        values={"sigma": sigma, "mi_star": mi_star, "C_star": C_star, "rules": vals,
                "reference_is_lower_bound": bool(box)})


@check("eq8.coupled.estimator_ground_truth", paper_ref=_REF, kind="extension",
       title="KSG transfer entropy and per-wheel MI on a simulated coupled loop vs exact")
def estimator_ground_truth(ctx):
    from predinfo_theory import KSG, simulate_loop

    sigma = 0.2
    truth = {c["quantity"]: c["value"] for c in loop_ground_truth(sigma, names=["one_way"])}
    C = np.array([[0.6, 0.5], [0.0, 0.6]])
    lengths = (2000, 10000, 50000) if ctx.full else (2000, 20000)
    k = KSG(k=4)
    rows, records = [], []
    for n in lengths:
        x = simulate_loop(C, sigma, n + 1, burn_in=500, rng=ctx.rng(f"gt{n}"))[:, 0, :]
        mi = k.estimate(x[1:, 0], x[:-1, 0])
        te = k.estimate(x[1:, :1], x[:-1]) - mi
        rows.append((n, mi - truth["wheel_mi_1"], te - truth["te_2->1"]))
        # judged at the longest run only; the shorter ones show the convergence
        judged = dict(criterion="abs<", limit=0.02) if n == lengths[-1] else {}
        R = functools.partial(Record, group=f"n={n}", unit=" bit", fmt="+.4f",
                              basis="longest run (KSG sd ~0.005 bit there)", **judged)
        records += [R("wheel MI error", float(rows[-1][1]), key=f"wheel_mi_error_n{n}"),
                    R("T_2->1 error", float(rows[-1][2]), key=f"te_error_n{n}")]
    return measured(
        records, met=Status.VERIFIED,
        claim="exact per-wheel MI and transfer entropy are ground truth for estimators: KSG "
              "estimates from simulate_loop converge to them",
        preface=f"C = {C.tolist()}, sigma = {sigma}: exact wheel MI "
                f"{truth['wheel_mi_1']:.4f}, T_2->1 {truth['te_2->1']:.4f} bit; KSG (k=4, "
                "chain rule for T) errors",
        message="Cases from predinfo_theory.coupled_loop.loop_ground_truth.",
        values={"truth": truth, "errors": rows})
