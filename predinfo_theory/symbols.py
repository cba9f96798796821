"""Every sympy symbol of the paper, defined once with its assumptions.

Derivations import their symbols from here so that assumptions (``c`` positive, ``x``
real, ...) are the same everywhere and ``simplify`` can use them.  A module that needs a
symbol with *different* assumptions for one step (for example ``c`` restricted to
``0 < c < 1``) substitutes it explicitly and says so.
"""

import sympy as sp

#: controller gain (eq. 3), positive
c = sp.Symbol("c", positive=True)
#: noise strength (eq. 12), positive
sigma = sp.Symbol("sigma", positive=True)
#: sensor value x_t (and x_{t+1} as ``x1``), real
x = sp.Symbol("x", real=True)
x1 = sp.Symbol("x1", real=True)
#: previous sensor value (the appendix's ``s``), real
s = sp.Symbol("s", real=True)
#: motor value y = g(cx), real
y = sp.Symbol("y", real=True)
#: argument of g, z = c x, real
z = sp.Symbol("z", real=True)
#: noise value xi, real
xi = sp.Symbol("xi", real=True)
#: linear gain L = c g'(c x*) (eq. 24), real
L = sp.Symbol("L", real=True)
#: fixed-point amplitude u (x* = +-u), positive
u = sp.Symbol("u", positive=True)
#: distance from the bifurcation point, c = 1 + delta (eq. 33), positive
delta = sp.Symbol("delta", positive=True)
#: learning rates eps (eq. 34) and eps0 (eq. 29), positive
eps = sp.Symbol("epsilon", positive=True)
eps0 = sp.Symbol("epsilon0", positive=True)
#: effective gain of the mean field (eq. 27), positive
c_eff = sp.Symbol("c_eff", positive=True)
#: a stationary variance, positive
var = sp.Symbol("v", positive=True)
#: block lengths of past and future (App. A.1), positive integers
k = sp.Symbol("k", integer=True, positive=True)
l = sp.Symbol("l", integer=True, positive=True)

#: the paper's sigmoid g = tanh (eq. 2)
g = sp.tanh

# -- symbols of single statements (kept here so every module uses the same objects) ------
#: components of the 2-D sensor vector (eq. 2); not x1, which is x_{t+1}
x_1, x_2 = sp.symbols("x_1 x_2", real=True)
#: entries of a generic controller matrix C (eq. 2)
C11, C12, C21, C22 = sp.symbols("C11 C12 C21 C22", real=True)
#: a fixed point x* of eq. (9), any real value, and the deviations from it (eq. 23)
xstar = sp.Symbol("x_star", real=True)
dx = sp.Symbol("delta_x", real=True)
dx1 = sp.Symbol("delta_x1", real=True)
#: the extra bit theta (0 below, 1 above the bifurcation point) and I~ of App. A.4
theta = sp.Symbol("theta", real=True)
Itilde = sp.Symbol("Itilde", real=True)
#: J = int p+ log2 p+ dx, the integral of App. A.3 (second line)
J = sp.Symbol("J", real=True)
#: undefined functions of the printed text: the sigmoid g, the model F and the controller K
g_f = sp.Function("g")
F_f = sp.Function("F")
K_f = sp.Function("K")
