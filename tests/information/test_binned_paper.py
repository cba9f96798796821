"""Issue 21 item 3: the paper's binning by name, ``Binned.paper()``."""

import predinfo_theory as P
from predinfo_theory import paper
from predinfo_theory.transfer import binned_quantities


def test_paper_preset_reads_the_paper_table():
    b = P.Binned.paper()
    assert b.bins == paper.value("n_bins") == 30
    assert b.value_range == tuple(paper.value("bin_range")) == (-1.0, 1.0)
    assert b.clamp and not b.miller_madow
    assert b == P.Binned(30, value_range=(-1, 1))
    assert P.Binned.paper(miller_madow=True).miller_madow


def test_paper_binning_converges_to_the_exact_30_bin_limit():
    # The exact infinite-sample limit of the paper's estimator at c = 0.9, sigma = 0.06 is
    # binned_quantities(...).mi = 1.0176 bit.  With 2e5 steps (mixing time ~10 steps) the
    # plug-in bias is ~ (occupied cells) / (2 N ln 2) ~ 1e-3 bit and the sampling sd of the
    # estimate ~ 3e-3 bit (seen over seeds), so 0.02 bit is > 5 sd.  Data-range binning puts
    # the 30 bins on [min, max] ~ [-0.6, 0.6] instead, i.e. finer bins: ~ 0.08 bit more.
    limit = binned_quantities(0.9, 0.06).mi
    x = P.simulate_map(0.9, 0.06, 200_000, burn_in=1000, rng=2008)[:, 0]
    paper_est = P.Binned.paper().estimate(x[:-1], x[1:])
    data_est = P.Binned().estimate(x[:-1], x[1:])
    assert abs(paper_est - limit) < 0.02
    assert abs(data_est - limit) > 0.05
    assert abs(paper_est - limit) < abs(data_est - limit) / 4
