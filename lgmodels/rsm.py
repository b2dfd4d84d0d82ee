"""Response surfaces: polynomial fits on scaled variables, and SLSQP on them."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from lgmodels.sweep import check_bounds

__all__ = ["ResponseSurface", "Optimum", "minimise"]


def _terms(n: int, order: int) -> list[tuple]:
    """Monomials as tuples of variable indices: () constant, (0,) x0, (0, 1) x0 x1..."""
    if order not in (1, 2):
        raise ValueError(f"order = {order!r}: use 1 or 2")
    terms = [()] + [(i,) for i in range(n)]
    if order == 2:
        terms += list(itertools.combinations_with_replacement(range(n), 2))
    return terms


def _matrix(z: np.ndarray, terms) -> np.ndarray:
    return np.column_stack([np.prod(z[:, list(t)], axis=1) if t else np.ones(len(z))
                            for t in terms])


@dataclass(frozen=True)
class ResponseSurface:
    """A fitted polynomial ``y(x)`` on variables scaled to [-1, 1] over ``bounds``.

    ``rank`` below the number of terms means the design cannot separate some
    terms (a one-factor-at-a-time design cannot see interactions): those
    coefficients are the least-squares minimum-norm ones and mean nothing alone.

    Attributes
    ----------
    names : tuple, the variables' names, in the order of ``bounds``
    bounds : dict [``names``] ``{name: (low, high)}`` in each variable's own unit
    order : int [-] polynomial order, 1 or 2
    terms : tuple, monomials as tuples of variable indices (``()`` is the constant)
    coefficients : array [``y``] one per term, in the response's unit (scaled variables)
    r2, adj_r2 : float [-] coefficient of determination, plain and adjusted
    rank : int [-] rank of the design matrix
    n_points : int [-] points fitted
    """

    names: tuple
    bounds: dict
    order: int
    terms: tuple
    coefficients: np.ndarray
    r2: float
    adj_r2: float
    rank: int
    n_points: int

    @classmethod
    def fit(cls, x, y, bounds: dict, order: int) -> "ResponseSurface":
        """Least-squares fit of ``y`` on ``x`` (columns ordered as ``bounds``).

        Parameters
        ----------
        x : array [``bounds``] ``(points, variables)`` in each variable's unit
        y : array [``y``] ``(points,)`` response, in any unit
        bounds : dict [``names``] ``{name: (low, high)}``; order : int [-] 1 or 2
        """
        b = check_bounds(bounds)
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if x.ndim != 2 or x.shape[1] != len(b) or len(y) != len(x):
            raise ValueError(f"x must be (points, {len(b)}) and y (points,); got {x.shape}, "
                             f"{y.shape}")
        if not np.all(np.isfinite(y)):
            raise ValueError(f"y has {int(np.sum(~np.isfinite(y)))} non-finite values: drop "
                             "failed runs before fitting")
        terms = _terms(len(b), order)
        a = _matrix(_scale(x, b), terms)
        coef, _, rank, _ = np.linalg.lstsq(a, y, rcond=None)
        resid = y - a @ coef
        ss_res, ss_tot = float(resid @ resid), float(((y - y.mean()) ** 2).sum())
        r2 = 1.0 - ss_res / ss_tot
        p = len(terms) - 1
        adj = 1.0 - (1.0 - r2) * (len(y) - 1) / (len(y) - p - 1) if len(y) > p + 1 else np.nan
        return cls(tuple(b), b, order, tuple(terms), coef, r2, adj, int(rank), len(y))

    def predict(self, x) -> np.ndarray:
        """Surface value at points ``x`` (rows) in the original units.

        Parameters
        ----------
        x : array [``bounds``] one point per row, in each variable's unit
        """
        x = np.atleast_2d(np.asarray(x, dtype=float))
        return _matrix(_scale(x, self.bounds), self.terms) @ self.coefficients

    def describe(self) -> str:
        """The polynomial in scaled variables ``z_i`` (one term per line)."""
        lines = [f"{'*'.join(f'z_{self.names[i]}' for i in t) or '1':>28s}  {c: .5g}"
                 for t, c in zip(self.terms, self.coefficients)]
        return "\n".join(lines)


def _scale(x: np.ndarray, bounds: dict) -> np.ndarray:
    lo = np.array([v[0] for v in bounds.values()])
    hi = np.array([v[1] for v in bounds.values()])
    return (2.0 * x - lo - hi) / (hi - lo)


@dataclass(frozen=True)
class Optimum:
    """Minimum found by SLSQP: point (original units), value, and solver outcome.

    Attributes
    ----------
    x : dict [``bounds``] ``{name: value}`` at the minimum, in each variable's unit
    value : float [``fun``] the objective there; success : bool; message : str, SLSQP's
    on_bounds : tuple, names of the variables at a bound
    """

    x: dict
    value: float
    success: bool
    message: str
    on_bounds: tuple


def minimise(fun, bounds: dict, starts: int = 5, seed: int = 0) -> Optimum:
    """Minimise ``fun(x)`` (x a vector in the order of ``bounds``) with SLSQP within bounds.

    Several seeded starts guard against a local minimum; the best converged one
    is returned.

    Parameters
    ----------
    fun : callable, vector [``bounds``] -> objective
    bounds : dict [``bounds``] ``{name: (low, high)}`` in each variable's unit
    starts : int [-] random starts besides the centre; seed : int [-] of the random starts
    """
    b = check_bounds(bounds)
    lo = np.array([v[0] for v in b.values()])
    hi = np.array([v[1] for v in b.values()])
    rng = np.random.default_rng(seed)

    def f(z):
        return float(np.squeeze(fun(lo + (z + 1) / 2 * (hi - lo))))

    # SLSQP on scaled variables and a scaled objective: the papers' variables differ by
    # 10^4 in size and an objective of 1e10 stalls its line search
    f_scale = max(abs(f(np.zeros(len(b)))), 1e-12)
    best = None
    for x0 in [0.5 * (lo + hi)] + [lo + rng.random(len(b)) * (hi - lo) for _ in range(starts)]:
        res = minimize(lambda z: f(z) / f_scale, (2 * x0 - lo - hi) / (hi - lo),
                       method="SLSQP", bounds=[(-1.0, 1.0)] * len(b))
        if best is None or (res.success and res.fun < best.fun) or (not best.success
                                                                      and res.success):
            best = res
    x = lo + (best.x + 1) / 2 * (hi - lo)
    on = tuple(name for name, z in zip(b, best.x) if abs(abs(z) - 1.0) < 1e-6)
    return Optimum(dict(zip(b, x.tolist())), float(best.fun) * f_scale, bool(best.success),
                   str(best.message), on)
