"""The printed forms of the paper, transcribed once from the extracted text: what a reader audits.

Every formula a check compares with "the paper" comes from :data:`TABLE`, never from a
derivation's own expressions.  An entry holds the line of
``/work/shared/paper/ay2008_predictive_information.txt`` where the quoted text starts, the
raw text exactly as extracted (consecutive lines joined by ``\\n``; a test checks that the
file has it there), our reading of it as a sympy string (parsed by :func:`parse` with the
symbols of :mod:`predinfo_theory.symbols`), and its kind:

``printed``
    the formula is printed there; the reading restores the flattened layout (``c2`` is
    c^2, ``xt+1`` is x_{t+1}, fraction bars are lost) and nothing else.
``reconstruction``
    the equation is lost or garbled in the extracted text (NOTES.md: eqs 11-14, 17-24,
    31-32; the intermediate of eq. 10): the raw text is the *evidence* for the reading,
    and ``note`` says why the reading is the likely one.  A row built on it claims nothing
    about the paper.
``prose``
    a printed sentence (a claim in words); the reading, if any, is its formula.

Import cost: sympy and :mod:`predinfo_theory.symbols` only.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

from predinfo_theory import symbols as S

__all__ = ["Transcription", "TABLE", "USES", "PAPER", "parse", "printed_for", "derive",
           "check_lines"]

PAPER = Path("/work/shared/paper/ay2008_predictive_information.txt")
KINDS = ("printed", "reconstruction", "prose")


@dataclasses.dataclass(frozen=True)
class Transcription:
    """One quoted passage of the paper and our reading of it (see the module notes)."""

    key: str
    line: int
    raw: str
    reading: str | None
    kind: str = "printed"
    note: str = ""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")

    @property
    def lines(self) -> tuple[int, int]:
        """First and last line of the quoted text in the paper file."""
        return self.line, self.line + self.raw.count("\n")

    def expr(self):
        """The parsed reading (a sympy object), or the raw text if there is no reading."""
        return parse(self.key) if self.reading is not None else self.raw


def _t(key, line, raw, reading=None, kind="printed", note=""):
    return Transcription(key, line, raw, reading, kind, note)


#: names a reading may use; each is the object of predinfo_theory.symbols
LOCALS = {
    "c": S.c, "sigma": S.sigma, "x": S.x, "x1": S.x1, "s": S.s, "y": S.y, "z": S.z,
    "xi": S.xi, "L": S.L, "u": S.u, "delta": S.delta, "epsilon": S.eps,
    "epsilon0": S.eps0, "c_eff": S.c_eff, "v": S.var, "x_1": S.x_1, "x_2": S.x_2,
    "C11": S.C11, "C12": S.C12, "C21": S.C21, "C22": S.C22, "x_star": S.xstar,
    "delta_x": S.dx, "theta": S.theta, "Itilde": S.Itilde, "J": S.J,
    "g": S.g_f, "F": S.F_f, "K": S.K_f,
}

_LOG2 = "log(2)"
_REC13 = ("The density (13) is lost, but App. A.2 prints its integral over s with the factor "
          "1/sqrt(2 sigma^2 pi) sqrt(1 - c^2) exp(-(1 - c^2) s^2/(2 sigma^2)), the stationary "
          "density of eq. (11) with variance sigma^2/(1 - c^2).")

TABLE: dict[str, Transcription] = {t.key: t for t in [
    # -- Sec. 2: the controller and the loop ---------------------------------------------
    _t("eq1", 132, "y = K (x) (1)", "K(x)", "prose",
       "y = K(x), K: R^n -> R^m (line 134)"),
    _t("eq1.conditions", 141, "ditions the controller must fulfill for physical reasons. On\nthe one hand, the controller outputs must be limited by\nthe maximum velocity the robot can realize. On the other\nhand, due to the directional symmetry of the robot used\nin the experiments, the controller should be invariant with\nrespect to inverting the input and output velocities simul-", None, "prose"),  # noqa: E501
    _t("eq2", 150, "yi = g (Ci1x1 + Ci2x2) (2)",
       "Matrix([g(C11*x_1 + C12*x_2), g(C21*x_1 + C22*x_2)])",
       note="i = 1, 2 (line 152): the two components"),
    _t("eq2.g", 156, "g (z) = tanh (z). Any other sigmoid function will produce", "tanh(z)"),
    _t("eq3", 168, "C =\n(\nc 0\n0 c\n\n)\n(3)", "Matrix([[c, 0], [0, c]])"),
    _t("eq4", 188, "xt+1 = F (xt, yt) + ξt+1 (4)", "F(x, y) + xi"),
    _t("eq4.A", 197, "xt+1 = Ayt where the matrix A is given by Aij = aδij", None, "prose"),
    _t("eq5", 202, "xt+1 = yt + ξt+1 (5)", "y + xi"),
    _t("eq6", 216, "xt+1 = ψ (xt) + ξt+1 (6)", "F(x, K(x)) + xi",
       note="with psi(x) = F(x, K(x)) of line 218"),
    _t("eq6.psi", 218, "where ψ (x) = F (x,K (x)). In the specific case of equa-",
       "F(x, K(x))"),
    _t("eq7", 221, "ψ (x) = G (Cx) (7)",
       "Matrix([tanh(C11*x_1 + C12*x_2), tanh(C21*x_1 + C22*x_2)])",
       note="G_i(z) = g(z_i) = tanh z_i, z_i = C_i1 x_1 + C_i2 x_2 (lines 223-224)"),
    _t("eq7.G", 223, "where G is the vector function G : R2 → R2, Gi (z) =\ng (zi) = tanh zi with zi = Ci1x1 + Ci2x2 for i = 1, 2 and", None, "prose"),  # noqa: E501
    _t("eq8", 227, "xt+1 = G (Cxt) + ξt+1 (8)",
       "Matrix([tanh(C11*x_1 + C12*x_2), tanh(C21*x_1 + C22*x_2)])",
       note="the noiseless part G(C x_t) with G of eq. (7); + xi_{t+1}"),
    _t("eq9", 246, "x = tanh (cx) . (9)", "tanh(c*x)", note="right-hand side; left: x"),
    _t("eq9.stability", 248, "Standard FP analysis shows that there is a stable FP\nx∗ = 0 for 0 < c < 1. With c > 1 the FP x∗ = 0 be-\ncomes unstable and there are two new, stable FPs x∗ = ±u", None, "prose"),  # noqa: E501
    _t("eq10.taylor", 252, "sion tanh z ≈ z − z3/3 in leading order the FP equation",
       "z - z**3/3"),
    _t("eq10.intermediate", 253, "x = cx− (cx/3)3 with solution", "c*x - (c*x/3)**3",
       "reconstruction",
       "Read literally: x = cx - (cx/3)^3.  The likely reading is x = cx - (cx)^3/3: the "
       "flattening turns a superscript 3 into '3' (as in 'z3/3' on line 252 for z^3/3), and "
       "(cx)^3/3 is what the Taylor expansion of line 252 gives; see reading_alt."),
    _t("eq10.intermediate.alt", 253, "x = cx− (cx/3)3 with solution", "c*x - (c*x)**3/3",
       "reconstruction", "The reading (cx)^3/3 of the same text."),
    _t("eq10", 255, "x∗ = ±\n√\n\n3\n(c− 1)\nc3", "sqrt(3*(c - 1)/c**3)",
       note="the positive root; the fraction bar under the root is lost"),
    # -- Sec. 3: the lost equations 11-14, 17-24 (reconstructions) -------------------------
    _t("eq11", 295, "Our system equation (11) obeys the Markov property.", "c*x + xi",
       "reconstruction",
       "Eq. (11) is lost; eq. (15) has the exponent (x_{t+1} - c x_t)^2, and the text "
       "linearises eq. (8) one channel at a time: x_{t+1} = c x_t + xi_{t+1}."),
    _t("eq12", 233, "will consider ξ as a random number (white Gaussian noise)",
       "exp(-xi**2/(2*sigma**2))/sqrt(2*pi*sigma**2)", "reconstruction",
       "Eq. (12) is lost; line 233 calls xi white Gaussian noise, and eq. (15) has the "
       "variance sigma^2 of the transition: xi ~ N(0, sigma^2)."),
    _t("eq13", 737, "1√\n2σ2π\n\n√\n(1 − c2) exp\n\n(\n−\n\n(\n1 − c2\n\n)\ns2\n\n2σ2\n\n)",
       "sqrt(1 - c**2)/sqrt(2*sigma**2*pi)*exp(-(1 - c**2)*x**2/(2*sigma**2))",
       "reconstruction", _REC13),
    _t("eq14", 263, " and equations (13) and (14) yield the joint probability in",
       "exp(-(x1 - c*x)**2/(2*sigma**2))/sqrt(2*pi*sigma**2)", "reconstruction",
       "Eq. (14) is lost; the joint (15) is the product of (13) and (14) (line 263), so (14) "
       "is (15)/(13) = N(c x_t, sigma^2)."),
    _t("eq15", 266, "p (xt+1, xt) =\n\n√\n(1 − c2)\n2σ2π\n\n× exp\n\n(\n− (xt+1 − cxt)\n\n2 +\n(\n1 − c2\n\n)\nx2\n\nt\n\n2σ2\n\n)\n.",  # noqa: E501
       "sqrt(1 - c**2)/(2*sigma**2*pi)*exp(-((x1 - c*x)**2 + (1 - c**2)*x**2)/(2*sigma**2))",
       note="the root covers (1 - c^2) only (over the whole fraction the density would not "
            "be normalised: checked in the row)"),
    _t("eq16", 300, "I (Xt+1;Xt) =\n〈\n\nlog2\n\np (xt+1, xt)\np (xt+1) p (xt)\n\n〉\n\n=\n〈\n\nlog2\n\np (xt+1|xt)\np (xt+1)\n\n〉\n\n=\n∫ ∫\n\np (x, s) log2\n\np (x|s)\np (x)\n\ndx ds. (16)", None, "prose"),  # noqa: E501
    _t("eq17", 792, "I (Xt+1;Xt) = 2H (Xt) −H (Xt+1;Xt)\n\n= −1\n2\n\nlog2\n\n(\n1 − c2\n\n)\n\nwhich is the result used in the main text. Note that this",  # noqa: E501
       "-log(1 - c**2, 2)/2", "reconstruction",
       "Eq. (17) is lost; App. A.2 ends with -1/2 log2(1 - c^2) 'which is the result used "
       "in the main text', and eq. (28) is eq. (17) with c_eff for c (line 390)."),
    _t("eq18", 876, "= 1 +\n1\n2\n\n+\n1\n2\n\nlog2\n\n(\n2π\n\nσ2\n\n1 − L2\n\n)",
       "log(2*pi*E*sigma**2/(1 - c**2), 2)/2", "reconstruction",
       "Eq. (18) is lost; App. A.3 prints the same entropy for one mode (+1 bit), with the "
       "constant 1/2 for log2(e)/2 (row A.3.line3): H(X) = 1/2 log2(2 pi e sigma^2/(1-c^2))."),
    _t("eq19", 528, " H(Xt|Xt-1 ) - experiment", "log(2*pi*E*sigma**2, 2)/2",
       "reconstruction",
       "Eq. (19) is lost; Fig. 3 plots H(X_t|X_{t-1}); for the channel (11) it is the "
       "entropy of the noise (12)."),
    _t("eq20", 774, "H (X,S) = log2\n\n(\n2πσ2\n\n) − 1\n2\n\nlog2\n\n(\n1 − c2\n\n)\n+ 1.",
       "log(2*pi*E*sigma**2, 2) - log(1 - c**2, 2)/2", "reconstruction",
       "Eq. (20) is lost; App. A.2 prints H(X,S) with '+1' for log2(e) (row "
       "A.2.joint_entropy); the reading is the bits form."),
    _t("eq21", 792, "I (Xt+1;Xt) = 2H (Xt) −H (Xt+1;Xt)", None, "reconstruction",
       "Eq. (21) is lost; the reading I = H(X_{t+1}) - H(X_{t+1}|X_t) is the standard "
       "identity the text's eq. (22) rewrites."),
    _t("eq22", 805, "result is obtained also more elegantly from the general\nexpression given by equation (22) using equation (32). In",  # noqa: E501
       None, "reconstruction",
       "Eq. (22) is lost; A.2 applies 'the general expression (22)' as I = 2H(X_t) - "
       "H(X_{t+1}, X_t) (line 792) and A.3 'using equation (22)' (line 845)."),
    _t("eq23", 807, "the linearized but still unimodal case we have to replace\nc with L.",
       "L*delta_x + xi", "reconstruction",
       "Eq. (23) is lost; 'replace c with L' in the linearised case means the channel "
       "delta x_{t+1} = L delta x_t + xi about the fixed point."),
    _t("eq24", 1007, "Using equation (24) we have, neglecting the dependence\nof the fixed point on c (see below),\n\n∂L\n\n∂c\n=\n\n∂\n\n∂c\n(cg′ (z)) = g′ (z) + cxg′′ (z) .",  # noqa: E501
       "c*Subs(Derivative(g(z), z), z, c*x_star)", "reconstruction",
       "Eq. (24) is lost; App. A.4 differentiates L = c g'(z) 'using equation (24)', and "
       "line 346 has L = c at x* = 0 since g'(0) = 1: L = c g'(c x*)."),
    # -- Sec. 3.3 ------------------------------------------------------------------------
    _t("eq25", 335, "I (Xt+1;Xt) = −1\n2\n\nlog2\n\n(\n1 − L2\n\n)\n(25)", "-log(1 - L**2, 2)/2"),
    _t("eq25.gain", 346, "where actually L = c since x∗ = 0 and g′ (0) = 1. Above", "c"),
    _t("eq26", 351, "I (Xt+1;Xt) = 1 − 1\n2\n\nlog2\n\n(\n1 − L2\n\n)\n. (26)",
       "1 - log(1 - L**2, 2)/2"),
    _t("eq27", 373, "xt+1 = tanh (cxt) + ξt+1 = γ (cxt) cxt + ξt+1", "tanh(z)/z", "prose",
       "gamma(z) = tanh(z)/z (lines 375-376), 'positive, even', < 1; 'c_eff = gamma(x)c' "
       "(line 383) is garbled: the average <gamma(cx)> is meant (line 378)"),
    _t("eq27.gamma", 375, "and note that the positive, even function γ (z) =\ntanh (z) /z < 1 acts as a reduction factor on the value", "tanh(z)/z"),  # noqa: E501
    _t("eq28", 393, "I (Xt+1;Xt) ≈ −1\n2\n\nlog2\n\n(\n1 − c2eff\n\n)\n(28)",
       "-log(1 - c_eff**2, 2)/2"),
    # -- Sec. 5: the learning rule --------------------------------------------------------
    _t("eq29", 604, "Δc = ε0\n∂I (Xt+1;Xt)\n\n∂c\n. (29)", None, "prose",
       "Delta c = eps0 dI(X_{t+1}; X_t)/dc: the rule is *defined* as gradient ascent"),
    _t("eq30", 616, "Δc = ε− 2εcxtyt (30)", "epsilon - 2*epsilon*c*x*y",
       note="x is x_t, y is y_t"),
    _t("eq30.stationary", 631, "(assuming the state is at the fixed point) 1 = 2cxy = 2cx2",
       "2*c*x**2"),
    _t("eq30.value", 635, "cal solution of these two equations yields c = 1.191 which",
       "1.191"),
    _t("eq30.anti_hebbian", 621, "ing speed, see Appendix A) and moreover, besides the con-\nstant driving term it has an anti-Hebbian structure. This", None, "prose"),  # noqa: E501
    # -- Appendix --------------------------------------------------------------------------
    _t("eq31", 295, "Our system equation (11) obeys the Markov property.\nHence, as shown in Appendix A.1, the full predictive in-\nformation, which relates the future to the past is given by\nthe one-step mutual information", None, "reconstruction",  # noqa: E501
       "Eq. (31) and App. A.1 are lost; the main text states their result: for the Markov "
       "chain (11) the full predictive information is the one-step MI."),
    _t("eq32", 805, "result is obtained also more elegantly from the general\nexpression given by equation (22) using equation (32). In",  # noqa: E501
       "log(2*pi*E*v, 2)/2", "reconstruction",
       "Eq. (32) is lost; used with (22) for the Gaussian channel it must be the entropy "
       "of a Gaussian, 1/2 log2(2 pi e v)."),
    _t("A.1", 296, "Hence, as shown in Appendix A.1, the full predictive in-\nformation, which relates the future to the past is given by\nthe one-step mutual information", None, "prose"),  # noqa: E501
    _t("A.2.quadratic_form", 711, "1\n2\n\n∫ ∫\ndx ds p (x, s)\n\n(\n(x− cs)2 +\n\n(\n1 − c2\n\n)\ns2\n\nσ2\n\n)",  # noqa: E501
       "((x1 - c*x)**2 + (1 - c**2)*x**2)/sigma**2/2",
       note="the integrand under p(x, s); x is s, x1 is x; its value is printed as 1"),
    _t("A.2.inner_integral", 730, "=\n1\n2\n\n∫\nds\n\n1√\n2σ2π\n\n√\n(1 − c2) exp\n\n(\n−\n\n(\n1 − c2\n\n)\ns2\n\n2σ2\n\n)\n\n×\n(\n\n1 +\n\n(\n1 − c2\n\n)\ns2\n\nσ2\n\n)\n= 1",  # noqa: E501
       "sqrt(1 - c**2)/sqrt(2*sigma**2*pi)*exp(-(1 - c**2)*x**2/(2*sigma**2))"
       "*(1 + (1 - c**2)*x**2/sigma**2)/2", note="the integrand in s (written x); = 1"),
    _t("A.2.joint_entropy", 774, "H (X,S) = log2\n\n(\n2πσ2\n\n) − 1\n2\n\nlog2\n\n(\n1 − c2\n\n)\n+ 1.",  # noqa: E501
       "log(2*pi*sigma**2, 2) - log(1 - c**2, 2)/2 + 1"),
    _t("A.2.mi", 792, "I (Xt+1;Xt) = 2H (Xt) −H (Xt+1;Xt)\n\n= −1\n2\n\nlog2\n\n(\n1 − c2\n\n)",
       "-log(1 - c**2, 2)/2"),
    _t("A.3.density", 823, "p± (x) =\n\n√\n1 − L2\n\n2πσ2\nexp\n\n(\n−\n\n(\n(x± |x∗|)2\n\n2σ2\n\n(\n1 − L2\n\n)))",  # noqa: E501
       "sqrt((1 - L**2)/(2*pi*sigma**2))*exp(-(x + u)**2/(2*sigma**2)*(1 - L**2))",
       note="p+ (sign +); u = |x*|; the root covers the whole fraction (normalisation)"),
    _t("A.3.mixture", 847, "H (X) = −\n∫ ∞\n\n−∞\np (x) log2 p (x)\n\n= −2\n∫ ∞\n\n−∞\n\np+ (x)\n2\n\nlog2\n\n(\np+ (x)\n\n2\n\n)", None, "prose"),  # noqa: E501
    _t("A.3.line2", 870, "= 1 +\n∫ ∞\n\n−∞\np+ (x) log2 p+ (x)", "1 + J",
       note="J = int p+ log2 p+ dx"),
    _t("A.3.line3", 876, "= 1 +\n1\n2\n\n+\n1\n2\n\nlog2\n\n(\n2π\n\nσ2\n\n1 − L2\n\n)",
       "1 + 1/2 + log(2*pi*sigma**2/(1 - L**2), 2)/2"),
    _t("A.3.monotone", 912, "The relations reveal that the MI increases when ap-\nproaching the bifurcation point both from below and", None, "prose"),  # noqa: E501
    _t("eq33.gprime", 917, "ing equation (10) and g′ (z) ≈ 1 − 3δ + O", "1 - 3*delta",
       note="+ O(delta^2)"),
    _t("eq33.gain", 925, "L = 1 − 2δ +O", "1 - 2*delta", note="+ O(delta^2)"),
    _t("eq33", 932, "I = − ln δ\n2 ln 2\n\n+O (δ) (33)", "-log(delta)/(2*log(2))",
       note="+ O(delta)"),
    _t("A.3.large_c_gprime", 939, "proximately g′ (z) = 4e−2|z| and z∗ ≈ c so that",
       "4*exp(-2*Abs(z))"),
    _t("A.3.large_c_gain", 941, "L = 4ce−2c", "4*c*exp(-2*c)"),
    _t("A.3.large_c_mi", 955, "≈ 1 +\n1\n\n2 ln 2\nL2 ≈ 1 +", "1 + L**2/(2*log(2))"),
    _t("A.3.large_c_mi.c", 959, "L2 ≈ 1 +\n\n8\nln 2\n\nc2e−4c.", "1 + 8*c**2*exp(-4*c)/log(2)"),
    _t("A.4", 974, "I (Xt+1;Xt) = θ + Ĩ (Xt+1;Xt) = θ − 1\n2\n\nlog2\n\n(\n1 − L2\n\n)",
       "theta - log(1 - L**2, 2)/2"),
    _t("A.4.dI_dL", 997, "L\n\n(1 − L2) ln 2", f"L/((1 - L**2)*{_LOG2})"),
    _t("A.4.dI_dL.exp", 1002, "1\nln 2\n\ne(2 ln 2)ĨL", f"exp(2*{_LOG2}*Itilde)*L/{_LOG2}"),
    _t("A.4.dL_dc", 1018, "(cg′ (z)) = g′ (z) + cxg′′ (z) .",
       "Derivative(g(z), z) + c*x*Derivative(g(z), z, 2)", note="z = c x"),
    _t("A.4.g_prime", 1020, "With g (z) = tanh z we get in particular g′ (z) = 1−g2 (z)",
       "1 - g(z)**2"),
    _t("A.4.g_second", 1021, "and g′′ (z) = −2g (z) g′ (z) so that",
       "-2*g(z)*Derivative(g(z), z)"),
    _t("A.4.dL_dc.line2", 1026, "= (1 − 2zg (z)) g′ (z)",
       "(1 - 2*z*g(z))*Derivative(g(z), z)"),
    _t("A.4.dI_dc", 1043, "Lg′ (z)\n\nln 2\ne(2 ln 2)Ĩ (1 − 2zg (z))",
       f"L*Derivative(g(z), z)/{_LOG2}*exp(2*{_LOG2}*Itilde)*(1 - 2*z*g(z))"),
    _t("eq34", 1051, "ε = ε0e\n(2 ln 2)Ĩ(Xt+1;Xt)\n\n(\n1 − g2 (z)\n\n)2\nc (34)",
       f"epsilon0*exp(2*{_LOG2}*Itilde)*(1 - g(z)**2)**2*c"),
    _t("eq35", 1063, "Δc = ε− 2εcxg (cx) (35)", "epsilon - 2*epsilon*c*x*g(c*x)"),
    _t("A.4.total_derivative", 1080, "plicit c dependence. Including the dependence of x on c\nthe gradient descent is seen to drive c to the BP at c = 1.", "1", "prose"),  # noqa: E501
]}

#: the transcriptions each derivation compares with (default: the entry of its own id)
USES: dict[str, tuple[str, ...]] = {
    "eq1": ("eq2", "eq2.g"),
    "eq2": ("eq2", "eq2.g"),
    "eq8.jacobian": ("eq7",),
    "eq8.symmetry": ("eq7",),
    "eq9.stability": ("eq9",),
    "eq10": ("eq10", "eq10.taylor"),
    "eq10.intermediate": ("eq10.intermediate", "eq10.intermediate.alt", "eq10.taylor",
                          "eq10"),
    "eq10.error": ("eq10",),
    "A.1.symbolic": ("A.1",),
    "eq25": ("eq25", "eq25.gain"),
    "eq33.gain": ("eq33.gprime", "eq33.gain", "eq10"),
    "A.3.line2": ("A.3.line2", "A.3.density"),
    "A.3.mixture_entropy": ("A.3.mixture",),
    "A.3.large_c_gain": ("A.3.large_c_gprime", "A.3.large_c_gain"),
    "A.3.large_c_mi": ("A.3.large_c_mi", "A.3.large_c_mi.c"),
    "A.4.dI_dL": ("A.4.dI_dL", "A.4.dI_dL.exp"),
    "A.4.dL_dc": ("A.4.dL_dc", "A.4.dL_dc.line2", "A.4.g_prime", "A.4.g_second", "eq2.g"),
    "A.4.dI_dc": ("A.4.dI_dc", "eq2.g"),
    "A.4": ("A.4", "A.4.dI_dc", "eq2.g"),
    "eq34": ("eq34", "eq2.g"),
    "eq35": ("eq35", "eq34", "eq2.g"),
    "eq30": ("eq30", "eq35", "eq34", "eq2.g"),
    "eq30.anti_hebbian": ("eq30", "eq30.anti_hebbian"),
    "eq30.stationary": ("eq30.stationary", "eq30.value", "eq30"),
    "A.2": ("eq18",),
    "A.2.mi": ("A.2.mi", "A.2.joint_entropy"),
    "A.3.line3": ("A.3.line3", "A.2.joint_entropy"),
    "A.3.joint": ("eq26",),
}


@cache
def parse(key: str):
    """Parse the reading of ``TABLE[key]`` with sympy (symbols of :mod:`predinfo_theory.symbols`).

    Raises
    ------
    ValueError
        ``key`` is not in the table, or the entry has no reading.
    """
    if key not in TABLE:
        raise ValueError(f"key must be one of the transcriptions, got {key!r}")
    t = TABLE[key]
    if t.reading is None:
        raise ValueError(f"transcription {key!r} has no formula reading (kind {t.kind})")
    expr = parse_expr(t.reading, local_dict=dict(LOCALS),
                      transformations=standard_transformations)
    if isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr)
    return expr


def printed_for(paper_id: str) -> dict:
    """The parsed transcriptions a derivation compares with: ``{key: expr or raw text}``."""
    keys = USES.get(paper_id, (paper_id,) if paper_id in TABLE else ())
    return {k: TABLE[k].expr() for k in keys}


def derive(paper_id: str):
    """Run the derivation ``paper_id`` against the transcribed printed form."""
    from predinfo_theory.derivations import derive as _derive

    return _derive(paper_id, printed=printed_for(paper_id))


def check_lines(path: Path | str = PAPER) -> list[str]:
    """Entries whose quoted text is not found at their line of ``path`` (empty: all found)."""
    lines = Path(path).read_text(encoding="utf-8").split("\n")
    bad = []
    for t in TABLE.values():
        first, last = t.lines
        if "\n".join(lines[first - 1:last]) != t.raw:
            bad.append(f"{t.key}: line {t.line} does not hold {t.raw!r}")
    return bad
