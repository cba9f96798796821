"""The one sympy-at-numbers helper of the checks (issue 20 §4): ``evalf_at`` and
``printed_with_g``, used by the symbolic check modules.

May import: paper_checks, predinfo_theory, numpy, sympy.
"""

import math

import numpy as np
import sympy as sp

from paper_checks.checks._common import evalf_at, printed_with_g
from predinfo_theory import symbols as S


def test_scalar_at_named_symbols():
    # eq. 17: I = -1/2 log2(1 - c^2); at c = 0.5 that is -1/2 log2(0.75)
    expr = -sp.log(1 - S.c**2) / (2 * sp.log(2))
    value = evalf_at(expr, c=0.5)
    assert isinstance(value, float)
    assert math.isclose(value, -0.5 * math.log2(0.75), rel_tol=1e-15)


def test_matrix_gives_an_array_of_its_shape():
    value = evalf_at(sp.Matrix([[S.C11, S.C12], [S.x_1, S.x_2 * S.c]]), digits=20,
                     C11=1.0, C12=-2.0, x_1=0.25, x_2=3.0, c=0.5)
    assert isinstance(value, np.ndarray) and value.dtype == float
    assert np.array_equal(value, [[1.0, -2.0], [0.25, 1.5]])


def test_printed_controller_uses_tanh():
    # eq. 2 with the printed g (tanh): y_i = tanh(C_i1 x_1 + C_i2 x_2)
    C, x = np.array([[0.3, -1.2], [0.7, 2.0]]), np.array([0.4, -0.9])
    K = evalf_at(printed_with_g("eq2"), C11=C[0, 0], C12=C[0, 1], C21=C[1, 0],
                 C22=C[1, 1], x_1=x[0], x_2=x[1]).ravel()
    assert np.allclose(K, np.tanh(C @ x), rtol=0, atol=1e-15)
