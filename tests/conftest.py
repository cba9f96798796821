"""Shared test configuration: hypothesis profiles (derandomised in CI)."""

import os

import matplotlib
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

settings.register_profile(
    "ci", derandomize=True, max_examples=40, deadline=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", max_examples=60, deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "dev"))


def pytest_collection_modifyitems(config, items):
    """Order the long tests: the paper-size check first, the docs after the notebooks.

    The paper-size check (tests/paper_checks/test_paper_size.py, ~5 min) starts first, so
    that one worker runs it while the others share the rest.  tests/test_docs.py renders
    the executed copies that tests/test_notebooks.py leaves in build/executed_notebooks/
    (docs/_ext/nbcache.py): scheduled after them, the docs build finds the notebooks
    executed (in parallel, one per worker) or waits for the one still running, instead of
    executing all of them itself; the browser tests of the built site follow it.
    """
    first = [i for i in items if i.name.startswith("test_every_paper_size_status")]
    docs = [i for i in items if i.name == "test_docs_build_with_warnings_as_errors"]
    docs += [i for i in items if i.nodeid.startswith("tests/test_docs_browser.py")]
    rest = [i for i in items if i not in docs and i not in first]
    runs = [k for k, i in enumerate(rest) if i.name.startswith("test_notebook_executes")]
    at = runs[-1] + 1 if runs else len(rest)
    items[:] = first + rest[:at] + docs + rest[at:]


def pytest_terminal_summary(terminalreporter):
    """Print the fuzz test's counts (issue 11), recorded as a user property by
    tests/fuzz/test_fuzz_api.py (also under pytest-xdist, whose reports carry them)."""
    for key in ("passed", "failed"):
        for rep in terminalreporter.stats.get(key, []):
            for name, value in getattr(rep, "user_properties", ()):
                if name == "fuzz_summary":
                    terminalreporter.write_line(value)
