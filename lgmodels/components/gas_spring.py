"""Gas springs of oleo-pneumatic struts: single chamber and two-stage."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from lgmodels.laws import gas
from lgmodels.validation import require_in_range, require_positive

__all__ = ["GasSpring", "TwoStageGasSpring", "gas_force_curve", "gas_pressures_scalar",
           "gas_energy_scalar", "gas_energy_at"]

#: ``kernel_params()`` of a gas spring: ``(p_low0 [Pa], v_low0 [m^3], p_high0 [Pa],
#: v_high0 [m^3], area [m^2], n [-], v_e [m^3], two_stage [0/1])``; a single chamber is a
#: low chamber whose second stage never engages (``v_e = -inf``).
GAS_PARAMS = 8


def gas_pressures_scalar(stroke, p_low0, v_low0, p_high0, v_high0, area, n, v_e, two_stage):
    """``(p_low, p_high)`` [Pa] of a gas spring at ``stroke`` [m], on floats.

    The branch of :func:`lgmodels.laws.gas.two_stage_pressures` taken with an
    ``if`` (a single chamber: ``v_e = -inf``, ``two_stage = 0``); plain float
    code, so the Python right-hand sides and the compiled ones
    (:mod:`lgmodels.sim.integrate`) run this one function. The arguments after
    ``stroke`` are :meth:`TwoStageGasSpring.kernel_params` (``GAS_PARAMS``).

    Parameters
    ----------
    stroke : float [m]
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0, v_high0 : float [m^3] initial gas volumes
    area : float [m^2]            pneumatic area
    n : float [-]                 polytropic exponent
    v_e : float [m^3]             low-chamber volume at which the second stage engages
                                  (``-inf`` for a single chamber)
    two_stage : float [-]         1.0 for a two-stage spring, 0.0 for a single chamber
    """
    v_low = v_low0 - area * stroke
    if v_low < v_e:
        p = gas.polytropic_pressure(p_high0, v_e + v_high0, v_low + v_high0, n)
        return p, p
    p = gas.polytropic_pressure(p_low0, v_low0, v_low, n)
    return p, (p_high0 if two_stage else p)


def gas_energy_scalar(stroke, p_low0, v_low0, p_high0, v_high0, area, n, v_e, two_stage):
    """Energy [J] stored from zero stroke to ``stroke``, on floats.

    :func:`gas_energy_at` with the pressure of :func:`gas_pressures_scalar`.

    Parameters
    ----------
    stroke : float [m]
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0, v_high0 : float [m^3] initial gas volumes
    area : float [m^2]            pneumatic area
    n : float [-]                 polytropic exponent
    v_e : float [m^3]             low-chamber volume at which the second stage engages
    two_stage : float [-]         1.0 for a two-stage spring, 0.0 for a single chamber
    """
    p = gas_pressures_scalar(stroke, p_low0, v_low0, p_high0, v_high0, area, n, v_e,
                             two_stage)[0]
    return gas_energy_at(stroke, p, p_low0, v_low0, p_high0, v_high0, area, n, v_e)


def gas_energy_at(stroke, p, p_low0, v_low0, p_high0, v_high0, area, n, v_e):
    """Energy [J] stored at ``stroke`` [m] where the low-chamber pressure is ``p`` [Pa].

    The branch of :func:`lgmodels.laws.gas.two_stage_energy` taken with an
    ``if`` (the second stage's work is exactly zero before it engages), each
    stage's work from the known pressure
    (:func:`~lgmodels.laws.gas.polytropic_work_at`): a simulation that has the
    pressure evaluates no second power (tested equal to the law).

    Parameters
    ----------
    stroke : float [m]
    p : float [Pa]                low-chamber pressure at ``stroke``
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0, v_high0 : float [m^3] initial gas volumes
    area : float [m^2]            pneumatic area
    n : float [-]                 polytropic exponent
    v_e : float [m^3]             low-chamber volume at which the second stage engages
    """
    v_low = v_low0 - area * stroke
    if v_low < v_e:
        return (gas.polytropic_work(p_low0, v_low0, v_e, n)
                + gas.polytropic_work_at(p_high0, v_e + v_high0, p, v_low + v_high0, n))
    return gas.polytropic_work_at(p_low0, v_low0, p, v_low, n)


class _GasSpringLaws:
    """What a gas spring derives from its ``pressures``, ``kernel_params`` and ``area``.

    The single chamber and the two-stage spring differ only in their pressure
    law (and its energy): the pressure on the pneumatic area, its force, its
    float-only form for an integrator and the static stroke are one code for both.
    """

    def _require_area_and_exponent(self):
        """The checks every gas spring makes: a positive pneumatic area [m^2] and a
        polytropic exponent from isothermal (1) to about an ideal gas's largest adiabatic
        one (5/3) [-]."""
        require_positive("area", self.area, "m^2")
        require_in_range("n", self.n, "-", 1.0, 1.67)

    def pressure(self, stroke):
        """Pressure [Pa] acting on the pneumatic area (a two-stage spring's low chamber).

        stroke : float or array [m]
        """
        return self.pressures(stroke)[0]

    def scalar_pressure(self):
        """A float-only ``stroke [m] -> low-chamber pressure [Pa]`` for an integrator.

        :func:`gas_pressures_scalar` on :meth:`kernel_params`: the branch of
        :func:`lgmodels.laws.gas.two_stage_pressures` taken with an ``if``
        instead of evaluating both stages (tested equal to it); a single
        chamber is a low chamber whose second stage never engages.
        """
        q = self.kernel_params()
        return lambda stroke: gas_pressures_scalar(stroke, *q)[0]

    def force(self, stroke):
        """Gas force ``P A`` [N] at ``stroke``.

        stroke : float or array [m]
        """
        return self.pressure(stroke) * self.area

    def static_stroke(self, load: float) -> float:
        """Stroke [m] at which the isothermal gas force equals ``load``.

        load : float [N]
        """
        return _solve_stroke(dataclasses.replace(self, n=1.0), load)


@dataclass(frozen=True)
class GasSpring(_GasSpringLaws):
    """Single-chamber polytropic gas spring, ``P V^n = P0 V0^n``.

    Parameters
    ----------
    p0 : float [Pa]        absolute pressure at zero stroke (fully extended)
    v0 : float [m^3]       gas volume at zero stroke
    area : float [m^2]     pneumatic area (gas volume swept per metre of stroke)
    n : float [-]          polytropic exponent (1 isothermal; 1.1-1.4 dynamic)
    """

    p0: float
    v0: float
    area: float
    n: float = 1.3

    def __post_init__(self):
        require_positive("p0", self.p0, "Pa")
        require_positive("v0", self.v0, "m^3")
        self._require_area_and_exponent()

    @property
    def max_stroke(self) -> float:
        """Stroke at which the gas volume would vanish [m]."""
        return self.v0 / self.area

    def pressures(self, stroke):
        """``(p_low, p_high)`` [Pa]; one chamber, so both are the same.

        stroke : float or array [m]
        """
        p = gas.polytropic_pressure(self.p0, self.v0, self.v0 - self.area * stroke, self.n)
        return p, p

    def kernel_params(self) -> tuple:
        """Parameters of :func:`gas_pressures_scalar` (a stage that never engages) [SI]."""
        return (self.p0, self.v0, self.p0, 0.0, self.area, self.n, -math.inf, 0.0)

    def energy(self, stroke):
        """Energy [J] stored from zero stroke to ``stroke``.

        stroke : float or array [m]
        """
        return gas.polytropic_work(self.p0, self.v0, self.v0 - self.area * stroke, self.n)


@dataclass(frozen=True)
class TwoStageGasSpring(_GasSpringLaws):
    """Two-stage gas spring: a high-pressure chamber behind a floating piston.

    The low chamber compresses alone until it reaches the high chamber's
    initial pressure; then the floating piston moves and both compress at one
    pressure (paper 004, section 4.1 and Table 3).

    Parameters
    ----------
    p_low0 : float [Pa]    first-stage initial pressure (fully extended)
    v_low0 : float [m^3]   first-stage gas volume, fully extended
    p_high0 : float [Pa]   second-stage initial pressure (> p_low0)
    v_high0 : float [m^3]  second-stage gas volume before engagement
    area : float [m^2]     pneumatic area
    n : float [-]          polytropic exponent
    """

    p_low0: float
    v_low0: float
    p_high0: float
    v_high0: float
    area: float
    n: float = 1.3

    def __post_init__(self):
        require_positive("p_low0", self.p_low0, "Pa")
        require_positive("v_low0", self.v_low0, "m^3")
        require_positive("p_high0", self.p_high0, "Pa")
        require_positive("v_high0", self.v_high0, "m^3")
        self._require_area_and_exponent()
        if self.p_high0 <= self.p_low0:
            raise ValueError(
                f"p_high0 = {self.p_high0!r} [Pa] must exceed p_low0 = {self.p_low0!r} [Pa]")

    @classmethod
    def from_sizing(cls, p_low0: float, p_high0: float, static_load: float,
                    p_static: float, static_stroke: float, p_max: float,
                    max_stroke: float, n: float = 1.3,
                    n_static: float = 1.0) -> "TwoStageGasSpring":
        """Chamber geometry from a sizing table like paper 004's Table 3.

        The pneumatic area carries ``static_load`` at ``p_static``; the two
        stage-2 points ``(static_stroke, p_static)`` and ``(max_stroke, p_max)``
        on the static (``n_static``) curve fix the total gas volume and the
        stage-2 constant; with ``p_low0`` and ``p_high0`` they give both volumes.

        Parameters
        ----------
        p_low0, p_high0 : [Pa]; static_load : [N] per strut; p_static : [Pa];
        static_stroke : [m]; p_max : [Pa] at ``max_stroke``; max_stroke : [m];
        n : [-] exponent of the returned (dynamic) spring;
        n_static : [-] exponent of the static curve the table describes

        Raises
        ------
        ValueError
            If the points are not in the second stage or give no positive volumes.
        """
        for name, v, unit in [("p_low0", p_low0, "Pa"), ("p_high0", p_high0, "Pa"),
                              ("static_load", static_load, "N"), ("p_static", p_static, "Pa"),
                              ("static_stroke", static_stroke, "m"), ("p_max", p_max, "Pa"),
                              ("max_stroke", max_stroke, "m")]:
            require_positive(name, v, unit)
        if not p_low0 < p_high0:
            raise ValueError(f"p_high0 = {p_high0!r} [Pa] must exceed p_low0 = {p_low0!r} [Pa] "
                             "(the second stage opens at a higher pressure)")
        if not p_high0 < p_static < p_max:
            raise ValueError(
                f"need p_high0 < p_static < p_max; got {p_high0!r}, {p_static!r}, {p_max!r} [Pa]")
        if not static_stroke < max_stroke:
            raise ValueError(f"static_stroke = {static_stroke!r} [m] must be below "
                             f"max_stroke = {max_stroke!r} [m]")
        area = static_load / p_static
        r = (p_static / p_max) ** (1.0 / n_static)
        v_total = area * (max_stroke - r * static_stroke) / (1.0 - r)
        # stage 2: C^(1/n) = p_max^(1/n) V_max = p_low0^(1/n) V_L0 + p_high0^(1/n) V_H0
        c = p_max ** (1.0 / n_static) * (v_total - area * max_stroke)
        a, b = p_low0 ** (1.0 / n_static), p_high0 ** (1.0 / n_static)
        v_low0 = (b * v_total - c) / (b - a)
        v_high0 = v_total - v_low0
        if v_low0 <= 0 or v_high0 <= 0:
            raise ValueError(
                f"sizing gives no positive chamber volumes (v_low0 = {v_low0:.4g} m^3, "
                f"v_high0 = {v_high0:.4g} m^3): the pressures and strokes are inconsistent")
        spring = cls(p_low0, v_low0, p_high0, v_high0, area, n_static)
        if spring.engagement_stroke >= static_stroke:
            raise ValueError(
                f"the second stage engages at {spring.engagement_stroke:.4g} m, beyond "
                f"static_stroke = {static_stroke!r} [m]: the static point is not in stage 2")
        return dataclasses.replace(spring, n=n)

    @property
    def engagement_stroke(self) -> float:
        """Stroke at which the second stage engages [m]."""
        v_e = gas.two_stage_engagement_volume(self.p_low0, self.v_low0, self.p_high0, self.n)
        return (self.v_low0 - v_e) / self.area

    @property
    def max_stroke(self) -> float:
        """Stroke at which the gas volume would vanish [m]."""
        return (self.v_low0 + self.v_high0) / self.area

    def pressures(self, stroke):
        """``(p_low, p_high)`` chamber pressures [Pa] at ``stroke``.

        stroke : float or array [m]
        """
        return gas.two_stage_pressures(self.area * stroke, self.p_low0, self.v_low0,
                                       self.p_high0, self.v_high0, self.n)

    def kernel_params(self) -> tuple:
        """Parameters of :func:`gas_pressures_scalar` [SI]."""
        v_e = gas.two_stage_engagement_volume(self.p_low0, self.v_low0, self.p_high0, self.n)
        return (self.p_low0, self.v_low0, self.p_high0, self.v_high0, self.area, self.n,
                v_e, 1.0)

    def energy(self, stroke):
        """Energy [J] stored from zero stroke to ``stroke``.

        stroke : float or array [m]
        """
        return gas.two_stage_energy(self.area * stroke, self.p_low0, self.v_low0,
                                    self.p_high0, self.v_high0, self.n)


def _solve_stroke(spring, load: float) -> float:
    """Stroke where a (monotonic) gas force equals ``load``; raise if out of range."""
    require_positive("load", load, "N")
    f0 = float(spring.force(0.0))
    if load <= f0:
        return 0.0
    hi = 0.999999 * spring.max_stroke
    if load >= float(spring.force(hi)):
        raise ValueError(f"load = {load!r} [N] exceeds the gas force at full compression")
    return float(brentq(lambda x: float(spring.force(x)) - load, 0.0, hi, xtol=1e-12))


def gas_force_curve(spring, stroke_max: float, points: int = 200):
    """Static curve ``(stroke [m], force [N])`` of a gas spring up to ``stroke_max``.

    Parameters
    ----------
    spring : GasSpring or TwoStageGasSpring
    stroke_max : float [m]
    points : int [-]  number of strokes, evenly spaced from zero
    """
    x = np.linspace(0.0, stroke_max, points)
    return x, spring.force(x)
