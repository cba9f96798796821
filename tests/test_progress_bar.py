"""The package's one progress bar: tqdm's text bar where ipywidgets is missing (tqdm.auto
would warn "IProgress not found" in every notebook, issue 21 item 6)."""

import sys
import warnings

import pytest

from predinfo_theory import _progress


def test_text_bar_without_ipywidgets(monkeypatch):
    import tqdm.std

    monkeypatch.setitem(sys.modules, "ipywidgets", None)   # import raises ImportError
    assert _progress._tqdm() is tqdm.std.tqdm
    with warnings.catch_warnings():
        warnings.simplefilter("error")                     # no TqdmWarning
        bar = _progress.progress_bar(True, 10, "test", delay=1e9)
        bar.update(10)
        bar.close()


def test_progress_flag_must_be_a_bool():
    with pytest.raises(ValueError, match="progress must be True or False"):
        _progress.progress_bar(1, 10, "test")
    _progress.progress_bar(False, 10, "test").update()     # the do-nothing bar
