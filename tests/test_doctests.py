"""Every docstring example of the package runs as a doctest."""

import doctest
import importlib
import pkgutil

import pytest

import predinfo_theory

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(predinfo_theory.__path__, "predinfo_theory.")
)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    globs = {"np": importlib.import_module("numpy")}
    for test in finder.find(module, name, globs=globs):
        test.globs = dict(module.__dict__, **globs)
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} doctest(s) failed in {name}"
