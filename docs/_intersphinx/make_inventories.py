"""Write the offline intersphinx inventories of Python, numpy, scipy and sympy used by docs/conf.py.

conf.py asks for each project's live ``objects.inv`` first and falls back to the file
written here, so ``sphinx-build -W`` passes without a network (as on the CI machines) and
still links the objects these docs name.  The table lists each object with its page in
the project's stable documentation; the full live inventory replaces it whenever the
network is up.  Rewrite the files with ``python docs/_intersphinx/make_inventories.py``;
with ``--download`` the complete live inventories are saved instead (needs a network).
"""

from __future__ import annotations

import sys
import urllib.request
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent

PROJECTS = {
    "python": ("Python", "https://docs.python.org/3/", {
        "bltin-boolean-values": ("std:label", "library/stdtypes.html"),
        "int": ("py:class", "library/functions.html"),
        "float": ("py:class", "library/functions.html"),
        "str": ("py:class", "library/stdtypes.html"),
        "list": ("py:class", "library/stdtypes.html"),
        "tuple": ("py:class", "library/stdtypes.html"),
        "dict": ("py:class", "library/stdtypes.html"),
        "None": ("py:data", "library/constants.html"),
        "True": ("py:data", "library/constants.html"),
        "False": ("py:data", "library/constants.html"),
        "iterable": ("std:term", "glossary.html#term-iterable"),
        "sequence": ("std:term", "glossary.html#term-sequence"),
        "generator": ("std:term", "glossary.html#term-generator"),
        "contextlib.contextmanager": ("py:function", "library/contextlib.html"),
        "collections.namedtuple": ("py:function", "library/collections.html"),
        "callable": ("py:function", "library/functions.html"),
        "pathlib.Path": ("py:class", "library/pathlib.html"),
        "concurrent.futures.Executor": ("py:class", "library/concurrent.futures.html"),
    }),
    "numpy": ("NumPy", "https://numpy.org/doc/stable/", {
        "array_like": ("std:term", "glossary.html#term-array_like"),
        "arrays.scalars": ("std:label", "reference/arrays.scalars.html#arrays-scalars"),
        "numpy.inf": ("py:data", "reference/constants.html"),
        "numpy.nan": ("py:data", "reference/constants.html"),
        "numpy": ("py:module", "reference/index.html#module-numpy"),
        "numpy.ndarray": ("py:class", "reference/generated/numpy.ndarray.html"),
        "numpy.random.Generator": ("py:class", "reference/random/generator.html"),
        "numpy.random.default_rng": ("py:function", "reference/random/generator.html"),
        "numpy.random.SeedSequence": (
            "py:class",
            "reference/random/bit_generators/generated/numpy.random.SeedSequence.html"),
        "numpy.histogram2d": ("py:function", "reference/generated/numpy.histogram2d.html"),
        "numpy.tanh": ("py:data", "reference/generated/numpy.tanh.html"),
    }),
    "scipy": ("SciPy", "https://docs.scipy.org/doc/scipy/", {
        "scipy.integrate.quad": ("py:function",
                                 "reference/generated/scipy.integrate.quad.html"),
        "scipy.optimize.brentq": ("py:function",
                                  "reference/generated/scipy.optimize.brentq.html"),
        "scipy.special.digamma": ("py:data", "reference/generated/scipy.special.digamma.html"),
        "scipy.sparse.linalg.eigs": ("py:function",
                                     "reference/generated/scipy.sparse.linalg.eigs.html"),
    }),
    "sympy": ("SymPy", "https://docs.sympy.org/latest/", {
        "sympy.core.expr.Expr": ("py:class", "modules/core.html"),
        "sympy.core.symbol.Symbol": ("py:class", "modules/core.html"),
        "sympy.simplify.simplify.simplify": ("py:function",
                                             "modules/simplify/simplify.html"),
        "sympy.utilities.lambdify.lambdify": ("py:function",
                                              "modules/utilities/lambdify.html"),
        "sympy.series.series.series": ("py:function", "modules/series/series.html"),
    }),
}


def inventory(project: str, objects: dict[str, tuple[str, str]]) -> bytes:
    """A Sphinx version-2 inventory: a plain header, then zlib-compressed entries."""
    header = (f"# Sphinx inventory version 2\n# Project: {project}\n# Version: stable\n"
              "# The remainder of this file is compressed using zlib.\n").encode()
    body = "".join(f"{name} {role} 1 {page if '#' in page else page + '#$'} -\n"
                   for name, (role, page) in sorted(objects.items()))
    return header + zlib.compress(body.encode())


def main(argv: list[str]) -> None:
    for key, (project, url, objects) in PROJECTS.items():
        path = HERE / f"{key}-objects.inv"
        if "--download" in argv:
            with urllib.request.urlopen(url + "objects.inv", timeout=30) as r:
                path.write_bytes(r.read())
        else:
            path.write_bytes(inventory(project, objects))
        print(f"wrote {path.relative_to(HERE.parent.parent)}")


if __name__ == "__main__":
    main(sys.argv[1:])
