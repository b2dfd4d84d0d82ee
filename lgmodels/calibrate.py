"""Calibration of one scalar parameter to a target, with an honest 'unreachable'."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

__all__ = ["Calibration", "calibrate_scalar"]


@dataclass(frozen=True)
class Calibration:
    """Outcome of :func:`calibrate_scalar`.

    ``value`` is the parameter finally chosen: the root when the target is
    reachable, else the parameter of the closest approach; ``message`` says which.

    Attributes
    ----------
    parameter : str, the parameter's name; unit : str, its unit
    value : float [``unit``] the parameter chosen
    target, achieved : float [``response``] the target and the response at ``value``,
        in the unit of the calibrated response
    reachable : bool, whether the target was met within ``ftol``
    message : str, what was found, for the record
    scan : tuple [``unit``], [``response``] ``((parameter, response), ...)`` of the scan
    """

    parameter: str
    unit: str
    value: float
    target: float
    achieved: float
    reachable: bool
    message: str
    scan: tuple  # ((parameter, response), ...) of the bracketing scan


def calibrate_scalar(response, target: float, bounds: tuple, parameter: str, unit: str,
                     points: int = 9, log: bool = True, xtol: float = 1e-4,
                     prefer: str = "high", ftol: float = 1e-4) -> Calibration:
    """Find the parameter in ``bounds`` at which ``response(parameter) = target``.

    A scan of ``points`` values brackets the target. If no bracket exists the
    closest approach is refined with a bounded minimisation of
    ``|response - target|`` and returned with ``reachable = False``.

    Parameters
    ----------
    response : callable, parameter [``unit``] -> response value
    target : float [``response``] the value to match, in the response's unit
    bounds : tuple [``unit``] ``(low, high)``, low < high
    parameter, unit : str, names for messages
    points : int [-] scan size; log : bool, scan in log space
    xtol : float [-] relative tolerance on the parameter
    ftol : float [-] relative miss of the target still counted as reached
    prefer : str, ``"high"`` or ``"low"``: which root to keep when the scan brackets several

    Raises
    ------
    ValueError  if the bounds are empty or inverted
    """
    lo, hi = float(bounds[0]), float(bounds[1])
    if not lo < hi or (log and lo <= 0):
        need = "0 < low < high" if log else "low < high"
        raise ValueError(f"bounds of {parameter} = {bounds!r} [{unit}] must satisfy {need}")
    xs = np.geomspace(lo, hi, points) if log else np.linspace(lo, hi, points)
    ys = np.array([response(x) for x in xs])
    scan = tuple(zip(xs.tolist(), ys.tolist()))
    d = ys - target
    brackets = [i for i in range(points - 1) if d[i] == 0 or d[i] * d[i + 1] < 0]
    if brackets:
        i = brackets[-1] if prefer == "high" else brackets[0]
        x = brentq(lambda p: response(p) - target, xs[i], xs[i + 1], xtol=xtol * xs[i])
        y = response(x)
        return Calibration(parameter, unit, float(x), target, float(y), True,
                           f"{parameter} = {x:.5g} {unit} reaches the target {target:.5g}",
                           scan)
    j = int(np.argmin(np.abs(d)))
    a, b = xs[max(j - 1, 0)], xs[min(j + 1, points - 1)]
    opt = minimize_scalar(lambda p: abs(response(p) - target), bounds=(a, b),
                          method="bounded", options={"xatol": xtol * a})
    x = float(opt.x)
    y = float(response(x))
    if abs(y - target) <= ftol * abs(target):   # touched between scan points
        return Calibration(parameter, unit, x, target, y, True,
                           f"{parameter} = {x:.5g} {unit} reaches the target {target:.5g} "
                           "(at a turning point of the response)", scan)
    return Calibration(parameter, unit, x, target, y, False,
                       f"target {target:.5g} is not reachable with {parameter} in "
                       f"[{lo:.4g}, {hi:.4g}] {unit}: closest {y:.5g} at {x:.5g} {unit}",
                       scan)
