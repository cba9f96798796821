"""show_derivation: one call derives a paper statement, displays it and returns it."""

import pytest

from predinfo_theory.derivations import derive
from predinfo_theory.display import show_derivation


def test_returns_the_derivation_it_displays(capsys):
    shown = show_derivation("eq17")
    out = capsys.readouterr().out
    plain = derive("eq17")
    assert (shown.id, shown.agrees, shown.erratum) == (plain.id, plain.agrees, plain.erratum)
    assert str(shown.derived) == str(plain.derived) and str(shown.printed) == str(plain.printed)
    assert list(shown.steps) == list(plain.steps)
    plain.show()
    assert out == capsys.readouterr().out  # the same display as Derivation.show
    # eq. (17) is lost from the text: its printed side is the library's reconstruction
    assert out.startswith("[eq17]  agrees with the reconstruction of the lost printed form: "
                          "True")
    assert "reconstruction (the library's reading; the text is lost):" in out


def test_a_printed_form_is_labelled_printed(capsys):
    d = show_derivation("A.2.joint_entropy")          # transcribed from the text
    out = capsys.readouterr().out
    assert not d.reconstruction
    assert out.startswith("[A.2.joint_entropy]  agrees with the printed form: False")
    assert derive("eq17").reconstruction and not derive("eq10.intermediate").reconstruction


def test_shows_a_wrong_printed_form_with_its_correction(capsys):
    d = show_derivation("A.2.joint_entropy")
    out = capsys.readouterr().out
    assert not d.agrees and d.corrected is not None
    assert "corrected form:" in out


def test_unknown_id_raises_before_displaying(capsys):
    with pytest.raises(ValueError, match=r"paper_id must be one of .*'eq99'"):
        show_derivation("eq99")
    assert capsys.readouterr().out == ""


def test_derivations_work_without_paper_checks():
    # the library owns the paper's table: derive and show_derivation never need the checks
    import subprocess
    import sys

    code = ("import sys; sys.modules['paper_checks'] = None\n"
            "from predinfo_theory.display import show_derivation\n"
            "d = show_derivation('eq10'); assert d.agrees, d\n"
            "loaded = {m.split('.')[0] for m, mod in sys.modules.items() if mod}\n"
            "assert 'paper_checks' not in loaded\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
