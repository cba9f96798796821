"""Every item of the paper that gets a row in the report.

``ITEMS`` maps a paper id to what the item states; every check id belongs to one item
(:func:`item_of`).  An item that no registered check covers gets a ``failed`` row from the
runner, so the report always shows the whole paper.  The numbers an item quotes come from
the paper's table, :mod:`predinfo_theory.paper`.

May import: the standard library, :mod:`predinfo_theory.paper`.
"""

from __future__ import annotations

import dataclasses
import math

from predinfo_theory import paper

_BINS = ", ".join(map(str, paper.value("n_bins.compared")))
_CONV = "-".join(f"1e{round(math.log10(n))}" for n in paper.value("convergence_steps"))


@dataclasses.dataclass(frozen=True)
class Item:
    id: str
    paper_ref: str
    kind: str
    what: str


def _eq(n: int, what: str, sec: str) -> Item:
    return Item(f"eq{n}", f"Eq. ({n}), {sec}", "equation", what)


ITEMS: dict[str, Item] = {
    it.id: it
    for it in [
        _eq(1, "reactive controller y = K(x)", "Sec. 2.1"),
        _eq(2, "y_i = g(C_i1 x_1 + C_i2 x_2), g = tanh, antisymmetric and monotonic", "Sec. 2.1"),
        _eq(3, "C = diag(c, c): one parameter", "Sec. 2.1"),
        _eq(4, "model x_{t+1} = F(x_t, y_t) + xi_{t+1}", "Sec. 2.2"),
        _eq(5, "x_{t+1} = y_t + xi_{t+1} (A = 1)", "Sec. 2.2"),
        _eq(6, "x_{t+1} = psi(x_t) + xi_{t+1}", "Sec. 2.2"),
        _eq(7, "psi(x) = G(Cx)", "Sec. 2.2"),
        _eq(8, "x_{t+1} = G(C x_t) + xi_{t+1}", "Sec. 2.2"),
        _eq(9, "fixed points x = tanh(cx); x*=0 stable for 0<c<1, +-u stable for c>1", "Sec. 2.3"),
        _eq(10, "small-u fixed point x* = +-sqrt(3 (c-1)/c^3)", "Sec. 2.3"),
        _eq(11, "(lost) linear channel x_{t+1} = c x_t + xi_{t+1}", "Sec. 3.1"),
        _eq(12, "(lost) noise xi ~ N(0, sigma^2), white", "Sec. 3.1"),
        _eq(13, "(lost) stationary density N(0, sigma^2/(1-c^2))", "Sec. 3.1"),
        _eq(14, "(lost) transition density N(c x_t, sigma^2)", "Sec. 3.1"),
        _eq(15, "stationary joint density p(x_{t+1}, x_t)", "Sec. 3.1"),
        _eq(16, "I(X_{t+1}; X_t) as expectation and double integral", "Sec. 3.2"),
        _eq(17, "(lost) I = -1/2 log2(1 - c^2)", "Sec. 3.2"),
        _eq(18, "(lost) entropy of the Gaussian channel: H(X)", "Sec. 3.2 / App. A"),
        _eq(19, "(lost) conditional entropy H(X_{t+1} | X_t)", "Sec. 3.2 / App. A"),
        _eq(20, "(lost) joint entropy H(X_{t+1}, X_t)", "Sec. 3.2 / App. A"),
        _eq(21, "(lost) I = H(X_{t+1}) - H(X_{t+1} | X_t)", "Sec. 3.2 / App. A"),
        _eq(22, "(lost) general expression I = 2H(X) - H(X_{t+1}, X_t)", "Sec. 3.2 / App. A"),
        _eq(23, "(lost) linearisation around a fixed point x*", "Sec. 3.3"),
        _eq(24, "(lost) delta x_{t+1} = L delta x_t + xi, L = c g'(c x*)", "Sec. 3.3"),
        _eq(25, "unimodal MI -1/2 log2(1 - L^2), L = c below the BP", "Sec. 3.3"),
        _eq(26, "bimodal MI 1 - 1/2 log2(1 - L^2)", "Sec. 3.3"),
        _eq(27, "mean field x_{t+1} = c_eff x_t + xi, c_eff = <gamma(cx)> c", "Sec. 3.3"),
        _eq(28, "I ~ -1/2 log2(1 - c_eff^2)", "Sec. 3.3"),
        _eq(29, "learning rule Delta c = eps0 dI/dc", "Sec. 5"),
        _eq(30, "Delta c = eps - 2 eps c x_t y_t; stationary point c = "
            f"{paper.value('c_learned')}", "Sec. 5"),
        _eq(31, "(lost) App. A.1: predictive information of a Markov chain", "App. A.1"),
        _eq(32, "(lost) entropy of a Gaussian", "App. A.1-A.2"),
        _eq(33, "near the BP (c = 1+delta): I = -ln(delta)/(2 ln 2) + O(delta)", "App. A.3"),
        _eq(34, "effective learning rate eps = eps0 e^{2 ln2 I~} (1-g^2)^2 c", "App. A.4"),
        _eq(35, "Delta c = eps - 2 eps c x g(cx)", "App. A.4"),
        Item("A.1", "App. A.1", "equation",
             "Markov chain: full predictive information = one-step MI"),
        Item("A.2", "App. A.2", "equation", "H(X), H(X,S) and I = 2H(X) - H(X,S)"),
        Item("A.3", "App. A.3", "equation",
             "bimodal regime: extra bit, near-BP and large-c asymptotics"),
        Item("A.4", "App. A.4", "equation", "derivative of I and the learning rule"),
        Item("sec4.2", "Sec. 4.2", "claim",
             f"MI estimation: {paper.value('n_bins')} bins ({_BINS} the same), convergence after "
             f"{_CONV} steps"),
        Item("sec4.3", "Sec. 4.3", "claim",
             "the faster decay of the empirical MI: the robot's large mass stabilizes "
             "rotational modes against being switched by the noise"),
        Item("sec5", "Sec. 5", "claim",
             "the rule drives c near the MI maximum; not correct for small noise"),
        Item("fig2", "Fig. 2", "figure", "the arena at start"),
        Item("fig3", "Fig. 3", "figure", "MI, entropies and spatial entropy against c"),
        Item("fig4", "Fig. 4", "figure", "trajectories for c = "
             + ", ".join(map(str, paper.value("fig4_gains")))),
    ]
}


def item_of(check_id: str) -> str | None:
    """The paper item a check id belongs to: the longest item id that prefixes it."""
    best = None
    for item in ITEMS:
        if check_id == item or check_id.startswith(item + "."):
            if best is None or len(item) > len(best):
                best = item
    return best
