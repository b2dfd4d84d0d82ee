"""Closed-form references shared by the simulation tests."""

import numpy as np
from scipy.linalg import expm

from lgmodels.units import g0 as G


def linear_reference(m1, m2, k, c, kt, v, t):
    """Closed-form response of the linear two-mass drop (tyre in contact, strut in stroke).

    State ``(z1, v1, z2, v2, 1)`` of the sprung and unsprung masses from touchdown at sink
    speed ``v``: the matrix exponential of the linear system, gravity as the constant column.
    """
    a = np.array([[0, 1, 0, 0, 0],
                  [-k / m1, -c / m1, k / m1, c / m1, -G],
                  [0, 0, 0, 1, 0],
                  [k / m2, c / m2, -(k + kt) / m2, -c / m2, -G],
                  [0, 0, 0, 0, 0]])
    x0 = np.array([0.0, -v, 0.0, -v, 1.0])
    return np.array([expm(a * ti) @ x0 for ti in t])
