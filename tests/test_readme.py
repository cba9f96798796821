"""The README's Python examples run as written (the API tour stays true)."""

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)


def test_readme_has_examples():
    assert len(BLOCKS) >= 2


@pytest.mark.slow
@pytest.mark.parametrize("i", range(len(BLOCKS)))
def test_readme_example_runs(i):
    exec(compile(BLOCKS[i], f"README.md python block {i}", "exec"), {})


def test_readme_commands_match_ci():
    text = README.read_text()
    ci = (README.parent / ".ci" / "run").read_text().strip().splitlines()[-1]
    bash = re.findall(r"```bash\n(.*?)\n```", text, re.S)
    assert ci in bash, "the README's test command and .ci/run differ"
    assert any(b.endswith("predinfo check") for b in bash)


def test_readme_check_flags_exist_and_the_modes_are_named():
    """Every ``--flag`` the README gives ``predinfo check`` exists, and the modes and the
    baseline's columns are named as the code names them (issue 18)."""
    from paper_checks.baseline import MODES
    from paper_checks.cli import build_parser

    text = README.read_text()
    parser = build_parser()
    check = next(a for a in parser._subparsers._group_actions[0].choices.items()
                 if a[0] == "check")[1]
    known = {o for a in check._actions for o in a.option_strings}
    para = text[text.index("`predinfo check` judges"):text.index("## What the report finds")]
    used = set(re.findall(r"(?<![\w-])(--[a-z][a-z-]+)", para))
    assert {"--quick", "--executor", "--full"} <= used
    assert used <= known | {"--help"}, used - known
    assert all(f"`{m}`" in para for m in MODES)
