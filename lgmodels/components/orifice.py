"""Damping orifices: separate compression and recoil areas, optional metering pin."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lgmodels.laws import _xp as xp

from lgmodels.laws.hydraulics import orifice_pressure_drop, pressure_drop_coefficient
from lgmodels.validation import require_in_range, require_positive

__all__ = ["Orifice", "orifice_drop_scalar"]


def orifice_drop_scalar(flow, area_compression, area_recoil, k_s, density):
    """Pressure drop [Pa] of an orifice without a metering pin, on floats.

    :func:`lgmodels.laws.hydraulics.orifice_pressure_drop` with the area of
    the flow's direction; plain float code, run by the Python and the compiled
    right-hand sides alike.

    Parameters
    ----------
    flow : float [m^3/s]; area_compression, area_recoil : float [m^2]
    k_s : float [-]; density : float [kg/m^3]
    """
    return orifice_pressure_drop(flow, area_compression if flow >= 0.0 else area_recoil,
                                 density, k_s)


@dataclass(frozen=True)
class Orifice:
    """A damping orifice with direction-dependent area.

    Parameters
    ----------
    area_compression : float [m^2]  area for flow in compression (``Q > 0``)
    area_recoil : float [m^2]       area for flow in recoil (``Q < 0``);
                                    ``None`` means the same as in compression
    discharge_coefficient : float [-]  ``Cd``; ``k_s = 1/Cd^2``
    pin_stroke : tuple [m]          metering pin: strokes of a tabulated profile
    pin_factor : tuple [-]          metering pin: area multiplier at those strokes
                                    (applied in both directions)
    """

    area_compression: float
    area_recoil: float | None = None
    discharge_coefficient: float = 0.7
    pin_stroke: tuple = ()
    pin_factor: tuple = ()

    def __post_init__(self):
        require_positive("area_compression", self.area_compression, "m^2")
        if self.area_recoil is not None:
            require_positive("area_recoil", self.area_recoil, "m^2")
        require_in_range("discharge_coefficient", self.discharge_coefficient, "-", 0.0, 1.0,
                         low_open=True)
        if len(self.pin_stroke) != len(self.pin_factor):
            raise ValueError("pin_stroke and pin_factor [m, -] must have the same length")
        if self.pin_stroke:
            if np.any(np.diff(self.pin_stroke) <= 0):
                raise ValueError(f"pin_stroke = {self.pin_stroke!r} [m] must increase")
            for f in self.pin_factor:
                require_positive("pin_factor", f, "-")

    @property
    def k_s(self) -> float:
        """Pressure-drop coefficient ``1/Cd^2`` [-]."""
        return pressure_drop_coefficient(self.discharge_coefficient)

    def area(self, stroke, flow):
        """Open area [m^2] at ``stroke`` for the direction of ``flow``.

        stroke : float or array [m]; flow : float or array [m^3/s]
        """
        recoil = self.area_compression if self.area_recoil is None else self.area_recoil
        a = xp.where(flow >= 0.0, self.area_compression, recoil)
        if self.pin_stroke:
            a = a * np.interp(stroke, self.pin_stroke, self.pin_factor)
        return a

    def pressure_drop(self, flow, stroke, density):
        """Pressure drop [Pa] for ``flow`` at ``stroke``, signed like ``flow``.

        flow : float or array [m^3/s]; stroke : float or array [m]; density : float [kg/m^3]
        """
        return orifice_pressure_drop(flow, self.area(stroke, flow), density, self.k_s)

    def kernel_params(self) -> tuple:
        """``(area_compression [m^2], area_recoil [m^2], k_s [-])`` of
        :func:`orifice_drop_scalar` (the metering pin is not included)."""
        a_c = self.area_compression
        return (a_c, a_c if self.area_recoil is None else self.area_recoil, self.k_s)

    def scalar_pressure_drop(self, density: float):
        """A float-only ``(flow [m^3/s], stroke [m]) -> pressure drop [Pa]`` for an integrator.

        Same law as :meth:`pressure_drop` with the oil density bound.

        density : float [kg/m^3]
        """
        a_c, a_r, k_s = self.kernel_params()
        pin_s, pin_f = np.asarray(self.pin_stroke, float), np.asarray(self.pin_factor, float)
        law = orifice_pressure_drop
        if not self.pin_stroke:
            return lambda flow, stroke: orifice_drop_scalar(flow, a_c, a_r, k_s, density)

        def drop(flow, stroke):
            a = (a_c if flow >= 0.0 else a_r) * float(np.interp(stroke, pin_s, pin_f))
            return law(flow, a, density, k_s)

        return drop
