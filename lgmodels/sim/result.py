"""Pieces shared by the simulation results: the result protocol, peaks, events, the energy audit.

Every simulation returns an object satisfying :class:`SimulationResult`
(python-control's ``TimeResponseData`` is the model): its time series as a
DataFrame with unit-suffixed columns, named peaks, events, an energy audit and
a figure. Peak and event code lives here, once.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ["Event", "Peak", "EnergyAudit", "SimulationResult", "peak_of", "first_crossing",
           "refined_peak", "TouchdownReport"]


@dataclass(frozen=True)
class Peak:
    """The largest value of a series: ``value`` [``unit``] at ``time`` [s].

    Attributes
    ----------
    name : str           what the peak is (``"peak ground load"``)
    value : float [``unit``]  the peak value, in ``unit``
    time : float [s]     when it happened
    unit : str           SI unit of ``value``, a pint spelling (``"N"``, ``"m"``)
    """

    name: str
    value: float
    time: float
    unit: str

    def __str__(self) -> str:
        return f"{self.name:<22s} {self.value:12.5g} {self.unit:<6s} at t = {self.time:.4f} s"


def peak_of(name: str, time, series, unit: str, *, absolute: bool = False,
            refine: bool = True) -> Peak:
    """The peak of ``series`` over ``time`` [s], refined between samples.

    The grid maximum is refined by the parabola through it and its two
    neighbours (exact for a smooth maximum to third order in the step), so the
    peak time is not quantised to the output step. A series with a jump at its
    maximum (a force that steps on at contact) is not smooth there: the parabola
    would overshoot the step, so pass ``refine=False`` for it.

    Parameters
    ----------
    name : str  what the peak is; time : array [s]; series : array [``unit``]
    unit : str  unit of ``series``
    absolute : bool  peak of ``|series|`` instead of ``series``
    refine : bool  refine between samples (smooth maxima only)
    """
    t = np.asarray(time, dtype=float)
    y = np.abs(np.asarray(series, dtype=float)) if absolute else np.asarray(series, dtype=float)
    if t.shape != y.shape or t.size == 0:
        raise ValueError(f"peak_of({name!r}): time and series must be equal, non-empty arrays")
    i = int(np.argmax(y))
    if refine and 0 < i < y.size - 1:
        t0, t1, t2 = t[i - 1:i + 2]
        y0, y1, y2 = y[i - 1:i + 2]
        denom = (t0 - t1) * (t0 - t2) * (t1 - t2)
        if denom != 0.0:
            a = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / denom
            b = (t2**2 * (y0 - y1) + t1**2 * (y2 - y0) + t0**2 * (y1 - y2)) / denom
            if a < 0.0:
                tv = -b / (2.0 * a)
                if t0 <= tv <= t2:
                    c = y1 - a * t1**2 - b * t1
                    return Peak(name, float(max(y1, a * tv**2 + b * tv + c)), float(tv), unit)
    return Peak(name, float(y[i]), float(t[i]), unit)


def first_crossing(time, series, level: float, *, downward: bool = False) -> float | None:
    """First time [s] ``series`` reaches ``level`` from below, interpolated between samples.

    Linear interpolation between the two samples that bracket the crossing
    (exact for a smooth series to second order in the step), so event times
    are not quantised to the output step. A series that starts at or beyond
    ``level`` crosses at ``time[0]``.

    Parameters
    ----------
    time : array [s]
    series : array [``level``]  a quantity in any unit
    level : float [``series``]  in the unit of ``series``
    downward : bool  the first time ``series`` falls to ``level`` instead

    Returns
    -------
    float [s] or None if the series never reaches ``level``
    """
    t = np.asarray(time, dtype=float)
    y = np.asarray(series, dtype=float)
    if t.shape != y.shape or t.size == 0:
        raise ValueError("first_crossing: time and series must be equal, non-empty arrays")
    if downward:
        y, level = -y, -level
    hit = np.flatnonzero(y >= level)
    if hit.size == 0:
        return None
    i = int(hit[0])
    if i == 0:
        return float(t[0])
    frac = (level - y[i - 1]) / (y[i] - y[i - 1])
    return float(t[i - 1] + frac * (t[i] - t[i - 1]))


def refined_peak(name: str, time, series, unit: str, window, *, absolute: bool = False) -> Peak:
    """The peak of ``series`` from the solution itself, not from the output grid.

    The grid maximum at sample ``i`` is re-resolved by ``window(lo, hi)``, which
    re-integrates the run between samples ``lo = i - 1`` and ``hi = i + 1`` on
    a fine grid and returns ``(fine_time, fine_series)``; the peak is then
    :func:`peak_of` on that fine series. A sharp peak (an end stop, a wheel
    spin-up) is found to the solver's accuracy instead of being cut by the
    grid or overshot by a parabola through a kink.

    Parameters
    ----------
    name : str; time : array [s]; series : array [``unit``]; unit : str
    window : callable ``(lo, hi) -> (fine_time [s], fine_series [unit])``
    absolute : bool  peak of ``|series|``
    """
    y = np.abs(np.asarray(series, dtype=float)) if absolute else np.asarray(series, dtype=float)
    if y.size < 2:
        return peak_of(name, time, series, unit, absolute=absolute)
    i = int(np.argmax(y))
    fine_t, fine_y = window(max(i - 1, 0), min(i + 1, y.size - 1))
    return peak_of(name, fine_t, fine_y, unit, absolute=absolute)


@runtime_checkable
class SimulationResult(Protocol):
    """What every simulation returns."""

    time: np.ndarray

    @property
    def peaks(self) -> dict:
        """Named :class:`Peak` values of the run."""

    @property
    def events(self) -> list:
        """:class:`Event` list in time order (touchdown, bottoming, ...)."""

    @property
    def audit(self) -> "EnergyAudit":
        """The run's :class:`EnergyAudit`."""

    def to_dataframe(self):
        """Time series as a DataFrame with unit-suffixed columns (``stroke_m``, ``force_N``)."""

    def plot(self, *args, **kwargs):
        """A matplotlib figure of the run."""


@dataclass(frozen=True)
class Event:
    """Something that happened in a run: ``name`` at ``time`` [s] with a ``value`` in ``unit``.

    Attributes
    ----------
    name : str           what happened (``"touchdown"``, ``"bottoming"``)
    time : float [s]     when it happened
    value : float [``unit``]  the quantity that marks it (a sink speed, a stroke)
    unit : str           SI unit of ``value``, a pint spelling
    note : str           a short explanation (may be empty)
    """

    name: str
    time: float
    value: float
    unit: str
    note: str = ""

    def __str__(self) -> str:
        extra = f" ({self.note})" if self.note else ""
        return f"{self.name:<16s} t = {self.time:8.4f} s   {self.value:12.5g} {self.unit}{extra}"


@dataclass(frozen=True)
class EnergyAudit:
    """Energy balance of a run; every term is a time series [J].

    ``input = kinetic0 + work_gravity + work_external`` must equal
    ``kinetic + stored + dissipated`` at every instant; ``residual`` is their
    difference and ``rel_error`` its largest magnitude over the largest input.

    Attributes
    ----------
    time : array [s]
    kinetic : array [J]         kinetic energy of the moving masses
    work_gravity : array [J]    work done by gravity since the start
    work_external : array [J]   work done by other external forces (lift...)
    stored : dict[str, array] [J]      elastic energy by element (``"strut"``, ``"tyre"``)
    dissipated : dict[str, array] [J]  energy dissipated by element
    """

    time: np.ndarray
    kinetic: np.ndarray
    work_gravity: np.ndarray
    work_external: np.ndarray
    stored: dict
    dissipated: dict

    @property
    def energy_in(self) -> np.ndarray:
        """Energy put in up to each instant [J]."""
        return self.kinetic[0] + self.work_gravity + self.work_external

    @property
    def residual(self) -> np.ndarray:
        """``energy_in - (kinetic + stored + dissipated)`` [J]."""
        held = self.kinetic + sum(self.stored.values()) + sum(self.dissipated.values())
        return self.energy_in - held

    @property
    def reference(self) -> float:
        """Largest energy put in during the run [J] (the scale of ``rel_error``)."""
        return float(np.max(np.abs(self.energy_in)))

    @property
    def rel_error(self) -> float:
        """Largest ``|residual|`` over :attr:`reference` [-]."""
        return float(np.max(np.abs(self.residual)) / self.reference)

    def final(self) -> dict:
        """Each term at the end of the run [J]."""
        out = {"kinetic_J": float(self.kinetic[-1]),
               "input_J": float(self.energy_in[-1])}
        out.update({f"stored_{k}_J": float(v[-1]) for k, v in self.stored.items()})
        out.update({f"dissipated_{k}_J": float(v[-1]) for k, v in self.dissipated.items()})
        out["residual_J"] = float(self.residual[-1])
        return out

    def __str__(self) -> str:
        rows = [f"  {k:<26s} {v:14.1f} J" for k, v in self.final().items()]
        return "\n".join(["energy audit (end of run)"] + rows
                         + [f"  {'max |residual| / input':<26s} {self.rel_error:14.2e}"])


@dataclass(frozen=True)
class TouchdownReport:
    """The numbers an engineer reads first after a drop.

    Parameters
    ----------
    sink_speed : float [m/s]; peak_ground_load, peak_strut_force : float [N]
    reaction_factor : float [-]; max_stroke, stroke_max, max_tyre_deflection : float [m]
    efficiency : float [-]; energy_error : float [-]; bottomed : bool
    peak_drag : float or None [N]; drag_ratio : float or None [-]
    """

    sink_speed: float
    peak_ground_load: float
    peak_strut_force: float
    reaction_factor: float
    max_stroke: float
    stroke_max: float
    max_tyre_deflection: float
    efficiency: float
    energy_error: float
    bottomed: bool
    peak_drag: float | None
    drag_ratio: float | None

    def as_dict(self) -> dict:
        """Values with unit-suffixed keys."""
        return {"sink_speed_m_s": self.sink_speed, "peak_ground_load_N": self.peak_ground_load,
                "peak_strut_force_N": self.peak_strut_force,
                "reaction_factor": self.reaction_factor, "max_stroke_m": self.max_stroke,
                "max_tyre_deflection_m": self.max_tyre_deflection,
                "efficiency": self.efficiency, "energy_error": self.energy_error,
                "bottomed": self.bottomed, "peak_drag_N": self.peak_drag,
                "drag_ratio": self.drag_ratio}

    def __str__(self) -> str:
        lines = [
            "touchdown report",
            f"  sink speed               {self.sink_speed:10.3f} m/s",
            f"  peak ground load         {self.peak_ground_load / 1e3:10.1f} kN",
            f"  peak strut force         {self.peak_strut_force / 1e3:10.1f} kN",
            f"  reaction factor N        {self.reaction_factor:10.3f}",
            f"  maximum stroke           {self.max_stroke * 1e3:10.1f} mm of "
            f"{self.stroke_max * 1e3:.0f} mm",
            f"  maximum tyre deflection  {self.max_tyre_deflection * 1e3:10.1f} mm",
            f"  shock-absorber efficiency{self.efficiency:10.3f}",
            f"  energy audit error       {self.energy_error:10.2e}",
            f"  bottomed                 {'YES' if self.bottomed else 'no':>10s}",
        ]
        if self.peak_drag is not None:
            lines.append(f"  peak spin-up drag        {self.peak_drag / 1e3:10.1f} kN "
                         f"({self.drag_ratio:.2f} of peak vertical)")
        return "\n".join(lines)
