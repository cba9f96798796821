"""Units of information: the one place that knows logarithm bases and their names.

Every information value the package returns is in the unit of a ``base=`` argument, bits
(base 2) by default.  Internally a computation works in bits or in nats; it converts once,
at the end, with :func:`from_bits` or :func:`from_nats` (one multiplication each, never
nats -> bits -> base in two steps), and a result type that carries its unit takes the name
from :func:`unit_name`.

* :func:`check_base`: a number ``> 0`` and ``!= 1`` or a unit name (``"bit"``, ``"nat"``,
  ``"ban"`` and the plural / synonym forms in :data:`BASE_NAMES`), as a float;
* :func:`unit_name`: the one name of a unit: ``"bit"`` (2), ``"nat"`` (e), ``"ban"`` (10,
  also called dit or hartley), else ``"log_<base>"``;
* :func:`from_bits`, :func:`from_nats`: a value (scalar or array) in the unit of ``base``.

May import: :mod:`predinfo_theory._validation`.
"""

from __future__ import annotations

import math

from ._validation import check_finite

__all__ = ["BASE_NAMES", "check_base", "from_bits", "from_nats", "unit_name"]

#: unit names accepted for ``base=`` (besides a number), singular and plural
BASE_NAMES = {"bit": 2.0, "bits": 2.0, "nat": math.e, "nats": math.e, "ban": 10.0,
              "bans": 10.0, "dit": 10.0, "dits": 10.0, "hartley": 10.0, "hartleys": 10.0}

_NAMES = {2.0: "bit", math.e: "nat", 10.0: "ban"}


def check_base(base, name: str = "base") -> float:
    """Validate a logarithm base and return it as a float.

    Parameters
    ----------
    base : float or str
        A number ``> 0`` and ``!= 1`` (``2`` for bits, ``math.e`` for nats) or a unit name
        from :data:`BASE_NAMES` (case-insensitive).
    name : str
        The argument's name in the error message.

    Raises
    ------
    ValueError
        Naming ``name`` and the value, for anything else.
    """
    if isinstance(base, str):
        if base.lower() not in BASE_NAMES:
            raise ValueError(f"{name} must be a number > 0 and != 1 or one of "
                             f"{sorted(BASE_NAMES)}, got {base!r}")
        return BASE_NAMES[base.lower()]
    b = check_finite(name, base)
    if b <= 0 or b == 1:
        raise ValueError(f"{name} must be > 0 and != 1, got {base!r}")
    return b


def unit_name(base) -> str:
    """The one name of the unit of logarithm base ``base``.

    ``"bit"`` for 2, ``"nat"`` for e, ``"ban"`` for 10 (the unit names are singular, as
    unit symbols are), else ``"log_<base>"`` (``"log_3"``).
    """
    b = check_base(base)
    return _NAMES.get(b, f"log_{b:g}")


def from_bits(value_bits, base=2):
    """An information value given in bits, in the unit of ``base`` (scalar or array)."""
    b = check_base(base)
    if b == 2:
        return value_bits
    return value_bits * (math.log(2) / math.log(b))


def from_nats(value_nats, base=2):
    """An information value given in nats, in the unit of ``base`` (scalar or array)."""
    b = check_base(base)
    if b == math.e:
        return value_nats
    return value_nats / math.log(b)
