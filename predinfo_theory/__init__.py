"""predinfo_theory: the mathematics of Ay et al. (2008), verified and executable.

N. Ay, N. Bertschinger, R. Der, F. Güttler, E. Olbrich, *Predictive information and
explorative behavior of autonomous robots*, Eur. Phys. J. B 63, 329-339 (2008).

The public API is imported lazily (SPEC 1, :mod:`lazy_loader`): ``import predinfo_theory``
is cheap (no sympy, no scipy) and each name loads its module on first use.  The stub
``__init__.pyi`` lists every public name with the module that defines it.

Information is in bits unless a ``base=`` argument says otherwise; time-series arrays
are time-first, ``(n_steps, ...)``; randomness enters only through an ``rng`` keyword.
"""

from __future__ import annotations

import lazy_loader as lazy

__version__ = "0.3.0"

__bibtex__ = """@article{ay2008predictive,
  author  = {Ay, Nihat and Bertschinger, Nils and Der, Ralf and G{\\"u}ttler, Frank
             and Olbrich, Eckehard},
  title   = {Predictive information and explorative behavior of autonomous robots},
  journal = {The European Physical Journal B},
  volume  = {63},
  number  = {3},
  pages   = {329--339},
  year    = {2008},
  doi     = {10.1140/epjb/e2008-00175-0},
}"""

# SPEC 1 lazy loading: the public names and the submodules are listed once, in
# ``__init__.pyi`` (which type checkers and IDEs read too); each loads its module on first use.
__getattr__, __dir__, __all__ = lazy.attach_stub(__name__, __file__)
__all__ = sorted([*__all__, "__version__", "__bibtex__"])
