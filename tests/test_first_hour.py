"""The docs' "first hour" page (issue 21): its code blocks run in order, in one namespace,
as a reader would paste them, and the page is in the site's table of contents."""

import re
from pathlib import Path

import pytest

PAGE = Path(__file__).resolve().parent.parent / "docs" / "first_hour.md"


def _blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", PAGE.read_text(), re.S)


def test_first_hour_page_is_in_the_toctree():
    index = (PAGE.parent / "index.md").read_text()
    toc = index[index.index("```{toctree}"):]
    assert "\nfirst_hour\n" in toc
    assert len(_blocks()) >= 8


@pytest.mark.slow
def test_first_hour_blocks_run_in_order(capsys):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    namespace: dict = {}
    try:
        for i, block in enumerate(_blocks()):
            exec(compile(block, f"docs/first_hour.md python block {i}", "exec"), namespace)
    finally:
        plt.close("all")
    out = capsys.readouterr().out
    assert "biased" in out and "nat" in out and "were c and sigma swapped" in out
